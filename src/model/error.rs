//! Typed errors of the cycle solver.

use crate::physics::gas::GasError;
use crate::physics::reynolds::FilmError;
use crate::physics::ring::RingError;
use thiserror::Error;

/// A failure while stepping the engine cycle.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum SolveError {
    /// The film solve failed.
    #[error("film solve failed at crank angle {crank_deg:.2}°: {cause}")]
    Film { crank_deg: f64, cause: FilmError },
    /// The radial force balance found no root or did not converge.
    #[error("radial force balance did not converge at crank angle {crank_deg:.2}°: {reason}")]
    Balance { crank_deg: f64, reason: String },
    /// The ring–film coupling did not converge.
    #[error("film–ring coupling did not converge at crank angle {crank_deg:.2}°: {reason}")]
    Coupling { crank_deg: f64, reason: String },
    /// The film at the ring's tightest station cannot carry its share of
    /// the ring load: between rigid surfaces a piezo-viscous film has a
    /// largest load (its pressure has no finite value beyond it) and the
    /// Greenwood–Tripp asperity pressure is bounded at full contact, so a
    /// ring resting on a high spot of the bore can find no balance.
    #[error(
        "the film cannot carry the ring's load at crank angle {crank_deg:.2}°: at θ = {theta_deg:.0}° from the gap (the tightest point of the bore) the film is {film_um:.3} µm thin and {}; between rigid surfaces a piezo-viscous film has a largest load and the asperities' pressure is bounded at full contact. Let the surfaces deflect (surface.elastic_deflection = true), let the ring conform (--model flexible), or reduce the bore distortion",
        match unbalanced { Some(r) => format!("{:.1} % of the load is left unbalanced", 100.0 * r), None => "its pressure has no finite value at any thinner film".to_string() }
    )]
    LoadCapacity {
        crank_deg: f64,
        theta_deg: f64,
        film_um: f64,
        unbalanced: Option<f64>,
    },
    /// The gas network failed.
    #[error("gas network failed at crank angle {crank_deg:.2}°: {cause}")]
    Gas { crank_deg: f64, cause: GasError },
    /// The ring model could not be built or stepped.
    #[error("ring model: {0}")]
    Ring(#[from] RingError),
    /// The run was cancelled.
    #[error("cancelled")]
    Cancelled,
}

impl SolveError {
    /// Whether the failure is one of the coupled solve's iterations (not of
    /// the input or the set-up), which a shorter step may get past.
    pub fn may_pass_with_smaller_steps(&self) -> bool {
        matches!(
            self,
            Self::Film { .. }
                | Self::Balance { .. }
                | Self::Coupling { .. }
                | Self::LoadCapacity { .. }
                | Self::Ring(_)
        )
    }
}
