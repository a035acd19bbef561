//! ringlab: piston compression ring tribodynamics.
//!
//! - [`physics`]: the relations of the ring–liner model (no UI dependency);
//! - [`model`]: parameters, ring models and the resumable cycle stepper;
//! - [`preset`]: preset files and their validation;
//! - [`output`]: CSV and JSON writers of results.

pub mod model;
pub mod output;
pub mod physics;
pub mod preset;
#[cfg(not(target_arch = "wasm32"))]
pub mod cli;
