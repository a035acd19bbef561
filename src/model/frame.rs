//! One crank-angle step of results, and the fields kept for animation.

use crate::physics::gas::PATH_COUNT;

/// Per-step results of the whole ring (forces × the bore circumference).
/// Values a model does not compute are NaN.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Frame {
    /// Crank angle φ (deg), 0 at firing TDC.
    pub crank_deg: f64,
    /// Time since the start of the cycle (s).
    pub time_s: f64,
    /// Piston displacement from TDC s (m).
    pub piston_displacement_m: f64,
    /// Piston velocity ds/dt (m/s), positive towards BDC.
    pub piston_velocity_m_s: f64,
    /// Sliding velocity of the liner relative to the ring U = −ds/dt (m/s).
    pub sliding_velocity_m_s: f64,
    /// Chamber pressure (Pa).
    pub p_chamber_pa: f64,
    /// Pressure at the face's top edge (Pa).
    pub p_top_pa: f64,
    /// Pressure behind the ring (Pa).
    pub p_back_pa: f64,
    /// Pressure at the face's bottom edge (Pa).
    pub p_bottom_pa: f64,
    /// Film (liner) temperature (K).
    pub liner_temp_k: f64,
    /// Minimum clearance of the undeformed ring h_m (m).
    pub h_m_m: f64,
    /// Smallest film over the face and circumference (m).
    pub h_min_m: f64,
    /// Smallest film ratio λ = h/σ (−).
    pub lambda_min: f64,
    /// Smallest contact film over the face and circumference (m): the mean
    /// planes' separation, negative where the asperities interpenetrate
    /// (elastic surfaces past full contact); h_min between rigid surfaces.
    pub h_contact_min_m: f64,
    /// Hydrodynamic load of the whole ring W_h (N).
    pub w_hydro_n: f64,
    /// Asperity load W_a (N).
    pub w_asperity_n: f64,
    /// Applied (elastic + gas) load (p_e + P_back) b πB (N).
    pub load_applied_n: f64,
    /// Viscous friction (N, signed along x, positive towards the crankcase).
    pub friction_viscous_n: f64,
    /// Boundary friction (N, signed).
    pub friction_boundary_n: f64,
    /// Total friction (N, signed).
    pub friction_total_n: f64,
    /// Friction power loss |f_t U| (W).
    pub power_friction_w: f64,
    /// Viscous share |f_v U| (W).
    pub power_viscous_w: f64,
    /// Boundary share |f_b U| (W).
    pub power_boundary_w: f64,
    /// Largest film pressure (Pa).
    pub p_max_film_pa: f64,
    /// Force-balance iterations used at this step.
    pub balance_iterations: u32,
    /// Ring strain energy (J), flexible models.
    pub ring_strain_energy_j: f64,
    /// Ring deflection Δ at the station of the smallest film (m), flexible models.
    pub deflection_at_hmin_m: f64,
    /// Largest |Δ| around the ring (m), flexible models.
    pub deflection_max_m: f64,
    /// Film–ring coupling iterations, flexible models.
    pub coupling_iterations: u32,
    /// Sub-steps the ring–film solve split this crank step into (1: none).
    pub substeps: u32,
    /// The force-balance residual, relative to the load, with which the
    /// step was accepted at a jump of the film's load (the clearance found
    /// to 1e−9, the film's load discontinuous there; see
    /// `balance::LOAD_JUMP_ACCEPT`); 0 where the balance holds to its
    /// tolerance.
    pub load_jump_fraction: f64,
    /// The jump of the ring's film load, relative to the load, across a
    /// fold of a film at which the rigid ring's step was balanced by mixing
    /// the films on either side (docs/model.md §12.3); 0 where not so.
    pub fold_jump_fraction: f64,
    /// Top-land pressure P1 (Pa), blow-by model.
    pub p_topland_pa: f64,
    /// Groove pressure behind the ring P2 (Pa), blow-by model.
    pub p_behind_ring_pa: f64,
    /// Second-land pressure P3 (Pa), blow-by model.
    pub p_second_land_pa: f64,
    /// Mass flows (kg/s), signed from the first-named end: chamber→top land,
    /// top land→groove (upper flank), groove→second land (lower flank), top
    /// land→second land (end gap), second land→crankcase (second ring gap),
    /// top land→second land past the ring face (where the film does not
    /// seal); the order of `physics::gas::GasPath::ALL`.
    pub mdot_kg_s: [f64; PATH_COUNT],
    /// Share of the circumference where the ring face does not seal and gas
    /// passes between face and liner (−), from the previous step's films.
    pub face_open_fraction: f64,
    /// Gas power loss Σ|ṁ| W_d (W).
    pub power_gas_w: f64,
    /// Mass into the crankcase this step (kg).
    pub blowby_step_kg: f64,
    /// Ring seat: +1 on the lower flank, −1 on the upper flank.
    pub ring_seat: f64,
    /// Net axial force on the ring towards the crankcase (N).
    pub axial_force_n: f64,
    /// Mass-conserving film: the inlet edge's film fraction (−; < 1: a
    /// starved inlet), circumferential mean.
    pub inlet_film_fraction: f64,
    /// Mass-conserving film: the film fraction next to the outlet edge (−).
    pub outlet_film_fraction: f64,
    /// Mass-conserving film: oil flow into the film at the top edge and
    /// out at the bottom edge, and the rate of change of the oil the film
    /// holds, whole ring (kg/s).
    pub oil_flow_top_kg_s: f64,
    pub oil_flow_bottom_kg_s: f64,
    pub oil_storage_kg_s: f64,
    /// Mass-conserving film: the oil film the ring leaves on the liner,
    /// h_left = q_out/|U| (m); NaN at a reversal.
    pub oil_left_m: f64,
    /// Oil transport: the liner's film just ahead of the ring, its supply
    /// (m), and the mean film on the liner over the ring's travel (m).
    pub oil_supply_m: f64,
    pub liner_mean_oil_m: f64,
}

impl Frame {
    /// A frame with every value NaN (or zero for counters).
    pub fn empty(crank_deg: f64) -> Self {
        let nan = f64::NAN;
        Self {
            crank_deg,
            time_s: nan,
            piston_displacement_m: nan,
            piston_velocity_m_s: nan,
            sliding_velocity_m_s: nan,
            p_chamber_pa: nan,
            p_top_pa: nan,
            p_back_pa: nan,
            p_bottom_pa: nan,
            liner_temp_k: nan,
            h_m_m: nan,
            h_min_m: nan,
            h_contact_min_m: nan,
            lambda_min: nan,
            w_hydro_n: nan,
            w_asperity_n: nan,
            load_applied_n: nan,
            friction_viscous_n: nan,
            friction_boundary_n: nan,
            friction_total_n: nan,
            power_friction_w: nan,
            power_viscous_w: nan,
            power_boundary_w: nan,
            p_max_film_pa: nan,
            balance_iterations: 0,
            ring_strain_energy_j: nan,
            deflection_at_hmin_m: nan,
            deflection_max_m: nan,
            coupling_iterations: 0,
            substeps: 1,
            load_jump_fraction: 0.0,
            fold_jump_fraction: 0.0,
            p_topland_pa: nan,
            p_behind_ring_pa: nan,
            p_second_land_pa: nan,
            mdot_kg_s: [nan; PATH_COUNT],
            face_open_fraction: nan,
            power_gas_w: nan,
            blowby_step_kg: nan,
            ring_seat: nan,
            axial_force_n: nan,
            inlet_film_fraction: nan,
            outlet_film_fraction: nan,
            oil_flow_top_kg_s: nan,
            oil_flow_bottom_kg_s: nan,
            oil_storage_kg_s: nan,
            oil_left_m: nan,
            oil_supply_m: nan,
            liner_mean_oil_m: nan,
        }
    }
}

/// Film and pressure fields at one step: `h[j * nodes_x + i]` at station j,
/// face node i (row-major by station).
#[derive(Debug, Clone, PartialEq)]
pub struct FieldFrame {
    /// Crank angle (deg).
    pub crank_deg: f64,
    /// Film thickness (m).
    pub h_m: Vec<f32>,
    /// Film pressure (Pa).
    pub p_pa: Vec<f32>,
    /// Cavitated nodes.
    pub cavitated: Vec<bool>,
    /// Film fraction θ at the nodes (−): 1 in a full film.
    pub film_fraction: Vec<f32>,
    /// Nodes of a starved inlet's partly filled zone (mass-conserving
    /// film), as against a cavity behind the film.
    pub starved: Vec<bool>,
    /// Oil transport: the liner's oil film on equal intervals over the
    /// ring's travel, TDC to BDC position (m); empty without transport.
    pub liner_oil_m: Vec<f32>,
    /// Ring deflection Δ at the stations (m).
    pub deflection_m: Vec<f32>,
}
