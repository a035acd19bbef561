//! The film-solve benchmark case shared by `cargo bench` and `ringlab bench`:
//! one station at mid-stroke (φ = −90°, clearance 1 µm, closing at
//! 0.1 mm/s), piezo-viscous, rheology iterated to convergence.

use super::params::Params;
use crate::physics::conjunction::{Conjunction, StationState};

/// A fresh conjunction on the preset's grid and the mid-stroke state.
pub fn mid_stroke_station(p: &Params) -> (Conjunction, StationState) {
    let kin = p.engine.kinematics();
    let phi = (-90.0_f64).to_radians();
    let conj = Conjunction::new(
        p.numerics.nodes_x,
        p.ring.face_width_m,
        &p.ring.profile,
        p.asperity_model(),
        p.friction,
    );
    let st = StationState {
        clearance_m: 1e-6,
        squeeze_m_s: -1e-4,
        dsqueeze_dclearance_1_s: 1e4,
        sliding_m_s: kin.sliding_velocity_m_s(phi),
        p_top_pa: p.chamber_pressure.at(-90.0),
        p_bot_pa: p.crankcase_pressure_pa,
        p_cav_pa: p.cavitation_pressure_pa,
        rheology: p
            .lubricant
            .at_temperature(p.liner_temperature.at(kin.displacement_m(phi))),
        piezo: p.piezo_viscous,
        rheology_iterations: 0,
    };
    (conj, st)
}
