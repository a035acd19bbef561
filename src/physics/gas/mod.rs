//! Gas blow-by through the piston ring pack (model iii; docs/model.md §8; seed
//! eqs. 17–23, Fig. 1b).
//!
//! Three isothermal control volumes, V1 top land, V2 groove behind the ring,
//! V3 second land, between the chamber and the crankcase, joined by laminar
//! narrow channels (seed eq. 17, viscosity by Sutherland, eq. 18) and
//! isentropic orifices for the ring end gaps (eqs. 19–21, f_m corrected as
//! docs/model.md §8 says), stepped implicitly (backward Euler + Newton). The gas
//! power loss is Σ |ṁ| W_d (eqs. 22–23). SI inside: Pa, K, kg, m, s, W.
//!
//! A sixth path, V1 → V3 past the ring face where the oil film does not
//! seal, is laminar in series with an orifice, its open
//! stations handed to each step from the ring's films ([`face_leak`](mod@face_leak)).
//!
//! Sign convention: a path's mass flow is positive from the first-named end
//! to the second ([`GasPath`]): chamber→V1, V1→V2, V2→V3, V1→V3 (end gap),
//! V3→crankcase, V1→V3 (face).
//!
//! Files: [`geometry`] (inputs, derived volumes and areas), [`viscosity`]
//! (eq. 18), [`channel`] (eq. 17), [`orifice`] (eqs. 19–21), [`work`]
//! (eqs. 22–23), [`path`] (paths, seat), [`state`] (state, step output),
//! [`options`], [`network`] (constants, residual), [`newton`], [`step`]
//! (time step, sub-steps), [`cycle`] (blow-by per cycle, L/min),
//! [`face_leak`](mod@face_leak) (the ring-face path: sealing rule, conductance), [`error`].

pub mod channel;
pub mod cycle;
pub mod error;
pub mod face_leak;
pub mod geometry;
mod linear3;
pub mod network;
pub mod newton;
pub mod options;
pub mod orifice;
pub mod path;
pub mod state;
pub mod step;
pub mod viscosity;
pub mod work;

pub use channel::{
    laminar_channel_mass_flow, laminar_mass_flow, laminar_mass_flow_linearised, LaminarChannel,
};
pub use cycle::{
    blow_by_l_per_min, four_stroke_cycles_per_minute, gaussian_chamber_pressure_pa, CycleTally,
    BLOW_BY_REFERENCE_PRESSURE_PA, BLOW_BY_REFERENCE_TEMPERATURE_K,
};
pub use error::GasError;
pub use face_leak::{
    face_leak, inverse_cube_integral, seals, FaceChannel, FaceFilm, FaceGas, FaceLeak,
    DEFAULT_SEAL_MARGIN,
};
pub use geometry::GasGeometry;
pub use network::GasNetwork;
pub use options::NetworkOptions;
pub use orifice::{
    compressibility_factor, critical_pressure_ratio, discharge_coefficient, fm_choked, fm_subsonic,
    CompressibilityFactor, Orifice, DEFAULT_FM_BAND,
};
pub use path::{GasPath, RingSeat, PATH_COUNT};
pub use state::{GasState, GasStepOutput};
pub use viscosity::Sutherland;
pub use work::{path_power_w, specific_work_j_per_kg};

/// A path's mass flow and its partial derivatives with respect to the
/// pressures at its two ends a and b (flow positive a → b).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct FlowLinearisation {
    /// ṁ (kg/s), positive from a to b.
    pub mass_flow_kg_s: f64,
    /// ∂ṁ/∂P_a (kg/(s·Pa)).
    pub d_dp_a: f64,
    /// ∂ṁ/∂P_b (kg/(s·Pa)).
    pub d_dp_b: f64,
}
