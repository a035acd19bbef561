//! The cycle table's columns: name with unit, which models have it, and how
//! to read it from a [`Frame`] (converting SI to the named unit).
//!
//! Blow-by model: `mdot_<path>_kg_s` is each gas path's mass flow, signed
//! from its first-named end (topland: chamber→V1, upper_flank: V1→V2,
//! lower_flank: V2→V3, ring_gap: V1→V3 through the end gap,
//! second_ring_gap: V3→crankcase, ring_face: V1→V3 between ring face and
//! liner where the film does not seal); `face_open_fraction` is the share of
//! the circumference open to that face flow (from the previous step's
//! films).

use crate::model::{Frame, ModelKind};

/// One output column.
pub struct Column {
    /// Header, with the unit as suffix.
    pub name: &'static str,
    /// Reads the value in the header's unit.
    pub get: fn(&Frame) -> f64,
    /// Whether the rigid model computes it (flexible and blow-by have all
    /// rigid columns plus their own).
    pub rigid: bool,
    /// Whether only the blow-by model computes it.
    pub blowby_only: bool,
    /// Whether only the mass-conserving film computes it (any model).
    pub mass_conserving_only: bool,
}

macro_rules! col {
    ($name:literal, $rigid:expr, $bb:expr, |$f:ident| $e:expr) => {
        Column {
            name: $name,
            get: |$f: &Frame| $e,
            rigid: $rigid,
            blowby_only: $bb,
            mass_conserving_only: false,
        }
    };
}

/// A column of the mass-conserving film (every model).
macro_rules! oil_col {
    ($name:literal, |$f:ident| $e:expr) => {
        Column {
            name: $name,
            get: |$f: &Frame| $e,
            rigid: true,
            blowby_only: false,
            mass_conserving_only: true,
        }
    };
}

/// Every column, in output order.
pub const COLUMNS: &[Column] = &[
    col!("crank_deg", true, false, |f| f.crank_deg),
    col!("time_s", true, false, |f| f.time_s),
    col!("piston_displacement_mm", true, false, |f| f
        .piston_displacement_m
        * 1e3),
    col!("piston_velocity_m_s", true, false, |f| f
        .piston_velocity_m_s),
    col!("sliding_velocity_m_s", true, false, |f| f
        .sliding_velocity_m_s),
    col!("p_chamber_bar", true, false, |f| f.p_chamber_pa / 1e5),
    col!("p_face_top_bar", true, false, |f| f.p_top_pa / 1e5),
    col!("p_face_bottom_bar", true, false, |f| f.p_bottom_pa / 1e5),
    col!("p_back_bar", true, false, |f| f.p_back_pa / 1e5),
    col!("liner_temp_c", true, false, |f| f.liner_temp_k - 273.15),
    col!("h_m_um", true, false, |f| f.h_m_m * 1e6),
    col!("h_min_um", true, false, |f| f.h_min_m * 1e6),
    col!("lambda_min", true, false, |f| f.lambda_min),
    col!("h_contact_min_um", true, false, |f| f.h_contact_min_m * 1e6),
    col!("w_hydro_N", true, false, |f| f.w_hydro_n),
    col!("w_asperity_N", true, false, |f| f.w_asperity_n),
    col!("load_applied_N", true, false, |f| f.load_applied_n),
    col!("friction_viscous_N", true, false, |f| f.friction_viscous_n),
    col!("friction_boundary_N", true, false, |f| f
        .friction_boundary_n),
    col!("friction_total_N", true, false, |f| f.friction_total_n),
    col!("power_friction_W", true, false, |f| f.power_friction_w),
    col!("power_viscous_W", true, false, |f| f.power_viscous_w),
    col!("power_boundary_W", true, false, |f| f.power_boundary_w),
    col!("p_max_film_MPa", true, false, |f| f.p_max_film_pa / 1e6),
    col!("balance_iterations", true, false, |f| f.balance_iterations
        as f64),
    col!("ring_strain_energy_J", false, false, |f| f
        .ring_strain_energy_j),
    col!("deflection_at_hmin_um", false, false, |f| f
        .deflection_at_hmin_m
        * 1e6),
    col!("deflection_max_um", false, false, |f| f.deflection_max_m
        * 1e6),
    col!(
        "coupling_iterations",
        false,
        false,
        |f| f.coupling_iterations as f64
    ),
    col!("p_topland_bar", false, true, |f| f.p_topland_pa / 1e5),
    col!("p_behind_ring_bar", false, true, |f| f.p_behind_ring_pa
        / 1e5),
    col!("p_second_land_bar", false, true, |f| f.p_second_land_pa
        / 1e5),
    col!("mdot_topland_kg_s", false, true, |f| f.mdot_kg_s[0]),
    col!("mdot_upper_flank_kg_s", false, true, |f| f.mdot_kg_s[1]),
    col!("mdot_lower_flank_kg_s", false, true, |f| f.mdot_kg_s[2]),
    col!("mdot_ring_gap_kg_s", false, true, |f| f.mdot_kg_s[3]),
    col!("mdot_second_ring_gap_kg_s", false, true, |f| f.mdot_kg_s[4]),
    col!("mdot_ring_face_kg_s", false, true, |f| f.mdot_kg_s[5]),
    col!("face_open_fraction", false, true, |f| f.face_open_fraction),
    col!("power_gas_W", false, true, |f| f.power_gas_w),
    col!("blowby_step_kg", false, true, |f| f.blowby_step_kg),
    col!("ring_seat", false, true, |f| f.ring_seat),
    col!("axial_force_N", false, true, |f| f.axial_force_n),
    oil_col!("inlet_film_fraction", |f| f.inlet_film_fraction),
    oil_col!("outlet_film_fraction", |f| f.outlet_film_fraction),
    oil_col!("oil_left_um", |f| f.oil_left_m * 1e6),
    oil_col!("oil_supply_um", |f| f.oil_supply_m * 1e6),
    oil_col!("liner_mean_oil_um", |f| f.liner_mean_oil_m * 1e6),
    oil_col!("oil_flow_top_kg_s", |f| f.oil_flow_top_kg_s),
    oil_col!("oil_flow_bottom_kg_s", |f| f.oil_flow_bottom_kg_s),
    oil_col!("oil_storage_kg_s", |f| f.oil_storage_kg_s),
];

/// The columns a model writes for these frames: the mass-conserving
/// film's only where the frames have them (`inlet_film_fraction` finite).
pub fn columns_for(model: ModelKind, frames: &[Frame]) -> impl Iterator<Item = &'static Column> {
    let oil = frames.iter().any(|f| f.inlet_film_fraction.is_finite());
    COLUMNS.iter().filter(move |c| {
        (oil || !c.mass_conserving_only)
            && match model {
                ModelKind::Rigid => c.rigid,
                ModelKind::Flexible => !c.blowby_only,
                ModelKind::Blowby => true,
            }
    })
}
