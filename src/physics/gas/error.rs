//! Typed errors of the gas blow-by network.

use thiserror::Error;

/// Everything that can go wrong in the gas network, each with the data that
/// says why. Nothing in this module panics on user input; it returns one of
/// these instead.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum GasError {
    /// A geometry or gas-property field is zero, negative, NaN or infinite.
    #[error("gas geometry: `{field}` must be positive and finite, got {value}")]
    InvalidGeometry {
        /// Name of the offending field (as spelled in [`super::GasGeometry`]).
        field: &'static str,
        /// The value it had (SI units of that field).
        value: f64,
    },
    /// A geometric relation between fields is violated (e.g. γ ≤ 1, or the
    /// sealed flank height is not smaller than the open side clearance).
    #[error("gas geometry: {reason}")]
    InconsistentGeometry {
        /// Which relation failed, in words, with the values.
        reason: String,
    },
    /// A numerical option is out of its range.
    #[error("gas network option `{field}` is out of range: {value}")]
    InvalidOption {
        /// Name of the option field (as spelled in [`super::NetworkOptions`]).
        field: &'static str,
        /// The value it had.
        value: f64,
    },
    /// A pressure handed in (boundary or state) is not positive and finite.
    #[error("{what} must be positive and finite, got {value} Pa")]
    InvalidPressure {
        /// Which pressure (e.g. "chamber pressure", "state pressure P2").
        what: &'static str,
        /// The value it had (Pa).
        value: f64,
    },
    /// The time step is not positive and finite.
    #[error("time step must be positive and finite, got {value} s")]
    InvalidTimeStep {
        /// The value it had (s).
        value: f64,
    },
    /// An engine speed is not positive and finite.
    #[error("engine speed must be positive and finite, got {value} rpm")]
    InvalidSpeed {
        /// The value it had (rpm).
        value: f64,
    },
    /// A mass handed to a cycle helper is not finite.
    #[error("{what} must be finite, got {value} kg")]
    InvalidMass {
        /// Which mass.
        what: &'static str,
        /// The value it had (kg).
        value: f64,
    },
    /// A station film handed to the face-leak path is malformed, or an input
    /// of it is out of range ([`face_leak`](mod@super::face_leak)).
    #[error("ring face leak: {reason}")]
    InvalidFaceFilm {
        /// What is wrong, in words, with the values.
        reason: String,
    },
    /// Newton's method on the three node pressures failed, even after the
    /// allowed number of step halvings.
    #[error(
        "gas network Newton iteration did not converge ({reason}): scaled residual \
         {residual:.3e} > tolerance {tolerance:.1e} after {iterations} iterations, \
         sub-step {dt_s:.3e} s after {halvings} halvings"
    )]
    NewtonDidNotConverge {
        /// Why the last attempt stopped: "iteration limit", "singular Jacobian",
        /// "non-finite residual", "line search stalled" or "non-positive pressure".
        reason: &'static str,
        /// Max-norm of the residual divided by the pressure scale of the step
        /// (dimensionless) at the last iterate.
        residual: f64,
        /// The convergence tolerance on that scaled residual.
        tolerance: f64,
        /// Newton iterations used in the last attempt.
        iterations: usize,
        /// Size of the (sub-)step that failed last (s).
        dt_s: f64,
        /// How many times the step had been halved when it gave up.
        halvings: u32,
    },
}
