//! Numerical options of the network step, with their defaults and checks.

use super::error::GasError;
use super::orifice::DEFAULT_FM_BAND;

/// Numerical options of [`super::GasNetwork::step`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NetworkOptions {
    /// Half-width ε of the f_m regularisation band in 1 − r (see
    /// [`super::orifice`]); default 1e−6; 0 < ε ≤ 1e−3.
    pub fm_band: f64,
    /// Newton tolerance on max_i |F_i| / P_scale (dimensionless); default
    /// 1e−10; 1e−15 … 1e−3.
    pub newton_tolerance: f64,
    /// Newton iterations per (sub-)step before it counts as failed; default 40.
    pub max_newton_iterations: usize,
    /// How many times a sub-step whose Newton failed may be halved; default
    /// 12; at most 30.
    pub max_halvings: u32,
    /// Sub-step the steps that follow a seat change, to resolve the flank
    /// transient (see [`super::step`]); default true.
    pub resolve_transients: bool,
    /// Length of the window after a seat change that is sub-stepped (s);
    /// default 5e−4 s (about five flank time constants at 1 bar).
    pub transient_window_s: f64,
    /// Largest sub-step inside that window (s); the step is cut into 2^k
    /// equal parts no longer than this; default 1e−6 s.
    pub transient_max_substep_s: f64,
}

impl Default for NetworkOptions {
    fn default() -> Self {
        Self {
            fm_band: DEFAULT_FM_BAND,
            newton_tolerance: 1e-10,
            max_newton_iterations: 40,
            max_halvings: 12,
            resolve_transients: true,
            transient_window_s: 5e-4,
            transient_max_substep_s: 1e-6,
        }
    }
}

impl NetworkOptions {
    /// Checks every option is in its range; returns the first that is not.
    pub fn validate(&self) -> Result<(), GasError> {
        let bad = |field: &'static str, value: f64| Err(GasError::InvalidOption { field, value });
        if !(self.fm_band.is_finite() && self.fm_band > 0.0 && self.fm_band <= 1e-3) {
            return bad("fm_band", self.fm_band);
        }
        if !(self.newton_tolerance.is_finite() && (1e-15..=1e-3).contains(&self.newton_tolerance)) {
            return bad("newton_tolerance", self.newton_tolerance);
        }
        if self.max_newton_iterations == 0 || self.max_newton_iterations > 10_000 {
            return bad("max_newton_iterations", self.max_newton_iterations as f64);
        }
        if self.max_halvings > 30 {
            return bad("max_halvings", f64::from(self.max_halvings));
        }
        if !(self.transient_window_s.is_finite() && self.transient_window_s >= 0.0) {
            return bad("transient_window_s", self.transient_window_s);
        }
        if !(self.transient_max_substep_s.is_finite() && self.transient_max_substep_s > 0.0) {
            return bad("transient_max_substep_s", self.transient_max_substep_s);
        }
        Ok(())
    }
}
