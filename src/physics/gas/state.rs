//! The network's state and the result of one step.

use super::path::{GasPath, RingSeat, PATH_COUNT};

/// Gas state at one time level: the pressures [P1, P2, P3] (Pa) of V1 (top
/// land), V2 (groove behind the ring), V3 (second land), the boundary
/// pressures that held at that same instant (Pa), and the ring seat of the
/// step that led here.
///
/// Masses follow from `m_i = P_i V_i/(R T_i)` ([`super::GasNetwork::masses_kg`]).
/// The boundary pressures let [`super::GasNetwork::step`] interpolate the
/// chamber and crankcase pressures linearly inside a step when it sub-steps;
/// the seat lets it see a flank opening ([`super::step`]).
/// [`super::GasNetwork::initial_state`] and every step output fill them in.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GasState {
    /// [P1, P2, P3] (Pa).
    pub pressure_pa: [f64; 3],
    /// Chamber pressure at this time level (Pa).
    pub chamber_pa: f64,
    /// Crankcase pressure at this time level (Pa).
    pub crankcase_pa: f64,
    /// Seat of the ring during the step that ended at this state; `None` for
    /// a state not produced by a step (then no seat change is detected).
    pub seat: Option<RingSeat>,
    /// Time left (s) of the sub-stepped window that follows a seat change
    /// ([`super::NetworkOptions::transient_window_s`]); 0 outside it.
    pub transient_left_s: f64,
}

impl GasState {
    /// A state from node pressures [P1, P2, P3] and the chamber and crankcase
    /// pressures at the same instant (all Pa), seat unknown (`None`).
    /// Checked when stepped.
    pub fn new(pressure_pa: [f64; 3], chamber_pa: f64, crankcase_pa: f64) -> Self {
        Self {
            pressure_pa,
            chamber_pa,
            crankcase_pa,
            seat: None,
            transient_left_s: 0.0,
        }
    }
}

/// Result of one [`super::GasNetwork::step`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GasStepOutput {
    /// State at the new time level (its boundary fields are the step's
    /// `p_chamber_pa`, `p_crankcase_pa`, its seat the step's).
    pub state: GasState,
    /// Mass flow of each path (kg/s, signed, positive first-named → second,
    /// order [`GasPath::ALL`]): at the new time level for a single
    /// backward-Euler step, the mean over the step when it was sub-stepped.
    /// Either way `Δt · ṁ_k` is exactly the mass the state update moved.
    pub mass_flow_kg_s: [f64; PATH_COUNT],
    /// Gas power loss of each path |ṁ_k| W_d,k (W, seed eqs. 22–23), at the
    /// new level, or the mean over the sub-steps (energy / Δt).
    pub power_w: [f64; PATH_COUNT],
    /// Total gas power loss Σ_k |ṁ_k| W_d,k (W).
    pub power_gas_w: f64,
    /// Mass that entered V1 from the chamber this step, Δt · ṁ_TopLand (kg;
    /// negative when gas returned to the chamber).
    pub mass_from_chamber_kg: f64,
    /// Mass that left V3 into the crankcase this step, Δt · ṁ_SecondRingGap
    /// (kg; negative for back-flow from the crankcase). Summed over a cycle
    /// this is the blow-by.
    pub mass_to_crankcase_kg: f64,
    /// Newton iterations used, all attempts and sub-steps together.
    pub newton_iterations: usize,
    /// Backward-Euler sub-steps taken (1 for a plain step).
    pub substeps: usize,
    /// Whether the step lay in the sub-stepped window after a seat change
    /// (see [`super::step`]).
    pub transient_resolved: bool,
}

impl GasStepOutput {
    /// Mass flow of `path` (kg/s, signed as [`GasPath`] says).
    pub fn mass_flow(&self, path: GasPath) -> f64 {
        self.mass_flow_kg_s[path.index()]
    }

    /// Gas power loss of `path` (W).
    pub fn power(&self, path: GasPath) -> f64 {
        self.power_w[path.index()]
    }
}
