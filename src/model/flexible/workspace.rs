//! The scratch space of the flexible ring's coupled step: per-station
//! vectors reused from step to step (no allocation in the stepping loop).

use crate::physics::conjunction::{StationLoads, StationState};
use crate::physics::ring::{ModalRing, ModalState, ModalWorkspace};

/// Per-station work arrays of one coupled step (n stations; u outward, m).
pub(super) struct Workspace {
    /// Radial displacement u of the current iterate (m).
    pub u: Vec<f64>,
    /// u, u̇, ü at the start of the step (m, m/s, m/s²).
    pub u_old: Vec<f64>,
    pub udot_old: Vec<f64>,
    pub uddot_old: Vec<f64>,
    /// u̇ of the current iterate by Newmark's velocity update (m/s).
    pub udot: Vec<f64>,
    /// u of the last iterate whose films all solved (m).
    pub u_good: Vec<f64>,
    /// u of the ring re-stepped under the linearised film loads (m).
    pub u_new: Vec<f64>,
    /// Film stiffness handed to the ring as its foundation (N/m²).
    pub k: Vec<f64>,
    /// Radial load of the linearised films on the ring (N/m).
    pub load: Vec<f64>,
    /// No tangential load (N/m).
    pub zeros: Vec<f64>,
    /// The stations' film loads of the current iterate.
    pub loads: Vec<StationLoads>,
    /// The stations' film states of the current iterate.
    pub states: Vec<StationState>,
    /// The station whose film solve each station shares (itself unless its
    /// state equals an earlier station's, [`super::SAME_STATE_TOL`]).
    pub rep: Vec<usize>,
    /// Deflection Δ = −(u − ū) of the accepted step (m).
    pub delta: Vec<f64>,
    /// Each station's last film solve time (s), for the parallel split.
    pub solve_cost_s: Vec<f64>,
    /// The ring's state re-stepped from the start of the step.
    pub next: ModalState,
    /// The modal integrator's work space.
    pub ws: ModalWorkspace,
}

impl Workspace {
    /// Work arrays for `n` stations of `modal`, `state` its rest state.
    pub fn new(n: usize, state: &ModalState, modal: &ModalRing) -> Self {
        Self {
            u: vec![0.0; n],
            u_old: vec![0.0; n],
            udot_old: vec![0.0; n],
            uddot_old: vec![0.0; n],
            udot: vec![0.0; n],
            u_good: vec![0.0; n],
            u_new: vec![0.0; n],
            k: vec![0.0; n],
            load: vec![0.0; n],
            zeros: vec![0.0; n],
            loads: vec![StationLoads::default(); n],
            states: Vec::with_capacity(n),
            rep: (0..n).collect(),
            delta: vec![0.0; n],
            solve_cost_s: vec![0.0; n],
            next: state.clone(),
            ws: modal.workspace(),
        }
    }
}
