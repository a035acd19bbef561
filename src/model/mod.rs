//! The cycle solver: parameters, the three ring models and the resumable
//! stepper that drives them over the engine cycle.

pub mod approach;
pub mod balance;
pub mod bench_case;
pub mod conform;
pub mod error;
pub mod flexible;
pub mod frame;
pub mod history;
pub mod liner_oil;
pub mod oil_film;
pub mod params;
pub mod rigid;
pub mod ring_constants;
pub mod step_context;
pub mod stepper;
pub mod summary;

pub use error::{CapacitySituation, SolveError};
pub use frame::{FieldFrame, Frame};
pub use params::{ModelKind, Params};
pub use stepper::{solve, CycleResult, CycleStepper, FieldCapture, Progress, StepStatus};
pub use summary::Summary;
