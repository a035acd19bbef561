//! A finished run as the explorer keeps it: parameters, preset text and
//! result, with the run's times. Export, the status and the views read it;
//! it depends on nothing in the app.

use crate::model::{CycleResult, Params};

/// A complete run: its parameters, preset and result.
pub struct RunResult {
    /// Parameters it ran.
    pub params: Params,
    /// The preset it ran (TOML).
    pub preset_text: String,
    /// The result (last cycle, every field).
    pub result: CycleResult,
    /// Wall time (s).
    pub wall_s: f64,
    /// The solver's own time (s; see [`super::job::RunMsg::Done`]).
    pub solver_s: f64,
}

impl RunResult {
    /// Composite roughness σ (µm).
    pub fn sigma_um(&self) -> f64 {
        self.params.sigma_m * 1e6
    }
}
