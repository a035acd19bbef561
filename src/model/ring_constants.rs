//! The per-run constants both ring models need, read once from the
//! parameters (SI, per unit circumferential length where it applies).

use super::params::Params;

/// Constants of the radial force balance and its reporting.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RingConstants {
    /// Face width b (m).
    pub b_m: f64,
    /// Elastic (tension) pressure p_e (Pa).
    pub p_e: f64,
    /// Ring mass per unit length m' (kg/m).
    pub m_per_len: f64,
    /// Cavitation pressure (Pa).
    pub p_cav: f64,
    /// Piezo-viscous, compressible film.
    pub piezo: bool,
    /// Force-balance tolerance (relative).
    pub tol: f64,
    /// Composite roughness σ (m), for λ.
    pub sigma: f64,
    /// Bore circumference πB (m): whole-ring values are per-length × this.
    pub circ: f64,
    /// The force balance's rigid-body approach allowance per unit line
    /// load (m per N/m; [`super::approach::approach_per_load_m`], 0 for
    /// rigid surfaces).
    pub approach_per_load: f64,
}

impl RingConstants {
    /// Reads the constants from the parameters.
    pub fn new(p: &Params) -> Self {
        Self {
            b_m: p.ring.face_width_m,
            p_e: p.ring.elastic_pressure_pa,
            m_per_len: p.ring.mass_per_length_kg_m(),
            p_cav: p.cavitation_pressure_pa,
            piezo: p.piezo_viscous,
            tol: p.numerics.balance_tol,
            sigma: p.sigma_m,
            circ: p.circumference_m(),
            approach_per_load: super::approach::approach_per_load_m(
                p.film_elastic_modulus_pa(),
                p.numerics.nodes_x,
            ),
        }
    }

    /// Applied load per unit length (p_e + P_back) b (N/m), docs/model.md §7,
    /// with the step's elastic pressure p_e (Pa; the installed value unless
    /// the bore grows, see [`crate::model::params::Params::elastic_pressure_at_pa`]).
    pub fn applied_n_per_m(&self, p_e_pa: f64, p_back_pa: f64) -> f64 {
        (p_e_pa + p_back_pa) * self.b_m
    }
}
