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
    /// ring resting on a high spot of the bore, or a starved ring near a
    /// reversal, can find no balance. The message offers only the remedies
    /// the run does not already use (`situation`).
    #[error(
        "the film cannot carry the ring's load at crank angle {crank_deg:.2}°: at θ = {theta_deg:.0}° from the gap ({}) {} and {}; {}",
        if situation.round_bore { "the station with the thinnest film" } else { "the tightest point of the bore" },
        if *film_um > 0.0 { format!("the film is {film_um:.3} µm thin") } else { "the surfaces are in full contact (no film left)".to_string() },
        match unbalanced { Some(r) => format!("{:.1} % of the load is left unbalanced", 100.0 * r), None => "its pressure has no finite value at any thinner film".to_string() },
        situation.advice()
    )]
    LoadCapacity {
        crank_deg: f64,
        theta_deg: f64,
        film_um: f64,
        unbalanced: Option<f64>,
        situation: CapacitySituation,
    },
    /// The film's load jumps at the clearance the balance needs by more
    /// than [`super::balance::LOAD_JUMP_ACCEPT`] of the ring load: the
    /// clearance bracket has shrunk to 1e−9 of itself between two film
    /// solutions, one on either side (a mass-conserving film's partition,
    /// full or partly filled at a few nodes).
    #[error(
        "the film's load jumps at crank angle {crank_deg:.2}°: at a film of {film_um:.3} µm its two solutions, one on either side, leave {:.1} % of the ring's load unbalanced, and no film between them balances it; a finer face grid (numerics.nodes_x) or a shorter crank step (numerics.crank_step_deg) may pass",
        100.0 * unbalanced
    )]
    LoadJump {
        crank_deg: f64,
        film_um: f64,
        unbalanced: f64,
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

/// What a run that ran out of film load capacity already uses, so that
/// its message suggests only what is left to change.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct CapacitySituation {
    /// `surface.elastic_deflection` is on.
    pub elastic_surfaces: bool,
    /// The ring model is the flexible one (it conforms to the bore).
    pub flexible_ring: bool,
    /// The bore is round (no distortion, no thermal growth).
    pub round_bore: bool,
    /// The mass-conserving film has a finite oil supply (starved inlet).
    pub starved: bool,
}

impl CapacitySituation {
    /// The cause and the remedies left, as one sentence.
    pub fn advice(&self) -> String {
        let cause = if self.elastic_surfaces {
            "even with the surfaces deflecting, the film solve finds no thickness that carries the load"
        } else {
            "between rigid surfaces a piezo-viscous film has a largest load and the asperities' pressure is bounded at full contact"
        };
        let mut remedies = Vec::new();
        if !self.elastic_surfaces {
            remedies.push("let the surfaces deflect (surface.elastic_deflection = true)");
        }
        if !self.flexible_ring {
            remedies.push("let the ring conform (--model flexible)");
        }
        if self.starved {
            remedies.push("raise the oil supply (lubricant.oil_supply_um, or the oil control ring's lubricant.oil_control_supply_um)");
        }
        if !self.round_bore {
            remedies.push("reduce the bore distortion");
        }
        let mut s = cause.to_string();
        if let Some((last, rest)) = remedies.split_last() {
            s.push_str(". ");
            let list = if rest.is_empty() {
                last.to_string()
            } else {
                format!("{}, or {last}", rest.join(", "))
            };
            let mut chars = list.chars();
            if let Some(first) = chars.next() {
                s.extend(first.to_uppercase());
                s.push_str(chars.as_str());
            }
        }
        s
    }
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
                | Self::LoadJump { .. }
                | Self::Ring(_)
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn load_capacity_advice_offers_only_what_the_run_does_not_use() {
        let rigid_distorted = CapacitySituation::default().advice();
        assert!(rigid_distorted.contains("surface.elastic_deflection = true"));
        assert!(rigid_distorted.contains("--model flexible"));
        assert!(rigid_distorted.contains("reduce the bore distortion"));
        assert!(!rigid_distorted.contains("oil_supply_um"));
        let all_on = CapacitySituation {
            elastic_surfaces: true,
            flexible_ring: true,
            round_bore: true,
            starved: false,
        }
        .advice();
        assert!(!all_on.contains("elastic_deflection = true"), "{all_on}");
        assert!(!all_on.contains("--model flexible"), "{all_on}");
        assert!(!all_on.contains("distortion"), "{all_on}");
        assert!(all_on.starts_with("even with the surfaces deflecting"));
        let starved = CapacitySituation {
            elastic_surfaces: false,
            flexible_ring: true,
            round_bore: true,
            starved: true,
        }
        .advice();
        assert!(starved.contains("lubricant.oil_supply_um"), "{starved}");
        assert!(starved.contains(", or raise the oil supply"), "{starved}");
    }

    /// The load-capacity message gives the film's thickness, or says that
    /// the surfaces are in full contact where none is left.
    #[test]
    fn a_load_capacity_message_says_where_the_film_is_gone() {
        let e = |film_um: f64| {
            SolveError::LoadCapacity {
                crank_deg: -12.94,
                theta_deg: 150.0,
                film_um,
                unbalanced: Some(0.153),
                situation: CapacitySituation {
                    elastic_surfaces: true,
                    ..CapacitySituation::default()
                },
            }
            .to_string()
        };
        let thin = e(0.0242);
        assert!(
            thin.contains("-12.94°") && thin.contains("θ = 150°"),
            "{thin}"
        );
        assert!(
            thin.contains("the film is 0.024 µm thin and 15.3 % of the load"),
            "{thin}"
        );
        let gone = e(0.0);
        assert!(
            gone.contains("the surfaces are in full contact (no film left) and 15.3 %"),
            "{gone}"
        );
    }

    #[test]
    fn a_load_jump_names_its_size_and_the_remedies() {
        let e = SolveError::LoadJump {
            crank_deg: 31.38,
            film_um: 0.997,
            unbalanced: 0.0263,
        };
        let msg = e.to_string();
        assert!(msg.contains("31.38°") && msg.contains("0.997 µm"), "{msg}");
        assert!(msg.contains("2.6 %"), "{msg}");
        assert!(msg.contains("numerics.nodes_x") && msg.contains("numerics.crank_step_deg"));
        assert!(e.may_pass_with_smaller_steps());
    }
}
