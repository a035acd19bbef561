//! One-dimensional compressible, piezo-viscous Reynolds equation across the
//! ring face with squeeze and Swift–Stieber cavitation (seed eq. 1;
//! docs/model.md §4).
//!
//! At one circumferential station, side leakage ignored:
//!
//! ```text
//! ∂/∂x( ρ h³/(12 η) ∂p/∂x ) = (U/2) ∂(ρ h)/∂x + ρ ∂h/∂t
//! ```
//!
//! The term h ∂ρ/∂t of ∂(ρh)/∂t is dropped: at ring pressures (≤ 100 MPa)
//! the density changes by at most a few per cent over a crank step, orders of
//! magnitude less than the film's own squeeze.
//!
//! # Discretisation
//!
//! Conservative finite volumes on `n` nodes over x ∈ [−b/2, b/2] (uniform,
//! or clustered smoothly around the profile apex): the mass flux between
//! nodes i and i+1 is `q = −k (p_{i+1} − p_i)/Δx_{i+½} + (U/2)(ρh)_{i+½}`
//! with `k = ρh³/(12η)` and `(ρh)_{i+½}` from the arithmetic means of the
//! node values (central, second order on smooth grids). Mass balance of the
//! control volume V_i = (Δx_{i−½} + Δx_{i+½})/2 gives, with the conductances
//! g = k/Δx, the operator `(Lp)_i = g_{i−½}(p_i − p_{i−1}) + g_{i+½}(p_i − p_{i+1})`
//! (a symmetric M-matrix) and `Lp = f`,
//! `f_i = −(U/2)((ρh)_{i+½} − (ρh)_{i−½}) − V_i ρ_i ∂h/∂t`.
//!
//! # Cavitation as a complementarity problem
//!
//! Swift–Stieber (Reynolds) cavitation is the obstacle problem
//!
//! ```text
//! p ≥ p_c,   Lp − f ≥ 0,   (p − p_c)(Lp − f) = 0,
//! ```
//!
//! solved exactly (to round-off) by a primal–dual active-set iteration
//! (Hintermüller, Ito & Kunisch 2003), which terminates in finitely many
//! steps for an M-matrix; each step is one Thomas solve. The rupture point
//! and the condition p = p_c, ∂p/∂x = 0 there come out of the solution; the
//! active set is kept between calls as a warm start, so a sequence of nearby
//! solves usually needs one or two active-set steps.
//!
//! Piezo-viscosity and compressibility make `k` and `ρ` depend on `p`: the
//! nonlinear equations are solved by Newton's method (the Jacobian is
//! tridiagonal; each Newton step is itself an obstacle problem solved as
//! above) until the largest pressure change is below `1e−9` of the pressure
//! scale. Should a Newton step break the M-matrix property or stop
//! contracting, the iteration continues with Picard steps (rheology frozen
//! at the last pressure).
//!
//! # Sensitivity
//!
//! For Newton iterations on the film clearance the solver also returns the
//! derivative of the load `w_h = ∫ p dx` with respect to a uniform shift δ of
//! the film (h → h + δ), with rheology and active set frozen: one more Thomas
//! solve with the same matrix, `L dp = df/dδ − (dL/dδ) p`.
//!
//! # Elastic surfaces
//!
//! With [`ReynoldsSolver::set_elastic`] the film also carries the local
//! elastic deflection of ring face and liner, h = h_m + δ(p) + const, the
//! constant keeping the smallest film min h_m,
//! solved together with the pressure: see the `elastic` submodule (and
//! [`super::elastic_film`] for the influence matrix). Without it the solver
//! is exactly the rigid-surface one described above.

mod elastic;

use super::asperity::PreparedAsperity;
use super::elastic_film::ElasticFilm;
use super::lubricant::RheologyAt;
use thiserror::Error;

/// Failure of a film solve.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum FilmError {
    /// A film thickness was not positive and finite.
    #[error("film thickness {h_m:e} m at node {node} is not positive")]
    NonPositiveFilm { node: usize, h_m: f64 },
    /// The piezo-viscous fixed point did not converge.
    #[error("piezo-viscous iteration did not converge in {iterations} iterations (last change {change:e} of the pressure scale)")]
    RheologyNotConverged { iterations: usize, change: f64 },
    /// The active-set iteration did not terminate.
    #[error("cavitation active-set iteration did not terminate in {iterations} steps")]
    ActiveSetNotConverged { iterations: usize },
    /// A non-finite pressure appeared.
    #[error("non-finite pressure in the film solution")]
    NonFinite,
}

impl FilmError {
    /// Whether the failure means the film cannot carry the imposed squeeze
    /// at this clearance: the piezo-viscous pressure has no finite solution
    /// (it grows faster than the load it creates — the rigid-surface
    /// piezo-viscous limit, which the elastic deflection of
    /// [`ReynoldsSolver::set_elastic`] removes). A force balance then needs a
    /// larger clearance.
    pub fn is_unbounded_pressure(&self) -> bool {
        matches!(self, Self::NonFinite | Self::RheologyNotConverged { .. })
    }
}

/// The data of one film solve at one station.
#[derive(Debug, Clone, Copy)]
pub struct FilmProblem<'a> {
    /// Film thickness at the nodes (m), all > 0: with elastic surfaces
    /// ([`ReynoldsSolver::set_elastic`]) the undeformed film c + h_s(x), to
    /// which the solver adds the deflection.
    pub h_m: &'a [f64],
    /// ∂h/∂t, uniform across the face (m/s); negative while the film closes.
    pub squeeze_m_s: f64,
    /// d(∂h/∂t)/dδ for a uniform shift δ of the film (1/s): the implicit
    /// time-discretisation coefficient, used only for the sensitivity.
    pub dsqueeze_dshift_1_s: f64,
    /// Sliding velocity U of the liner relative to the ring (m/s).
    pub sliding_m_s: f64,
    /// Pressure at the top edge x = −b/2 (Pa, absolute).
    pub p_top_pa: f64,
    /// Pressure at the bottom edge x = +b/2 (Pa, absolute).
    pub p_bot_pa: f64,
    /// Cavitation pressure (Pa, absolute); the effective value is
    /// min(p_cav, p_top, p_bot).
    pub p_cav_pa: f64,
    /// Lubricant rheology at the film temperature.
    pub rheology: RheologyAt,
    /// Whether η and ρ follow the pressure (false: isoviscous, incompressible
    /// at the ambient values).
    pub piezo: bool,
    /// Rheology fixed-point iterations allowed: 0 iterates to convergence;
    /// `k > 0` stops after k (lagged rheology: an outer iteration, such as the
    /// force balance, continues from the pressure kept in the solver and
    /// checks [`FilmSummary::rheology_change`]).
    pub rheology_iterations: usize,
}

/// Scalar results of a film solve, per unit circumferential length.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct FilmSummary {
    /// Hydrodynamic load w_h = ∫ p dx (N/m, absolute pressure).
    pub load_n_per_m: f64,
    /// dw_h/dδ for a uniform shift δ of the film (N/m²).
    pub dload_dshift: f64,
    /// Largest pressure (Pa).
    pub p_max_pa: f64,
    /// Number of cavitated nodes.
    pub cavitated_nodes: usize,
    /// Active-set steps used (summed over the rheology iterations).
    pub active_set_steps: usize,
    /// Rheology fixed-point iterations used.
    pub rheology_iterations: usize,
    /// Largest pressure change of the last rheology iteration, relative to
    /// the pressure scale (0 for an isoviscous film).
    pub rheology_change: f64,
    /// Largest change of the film by the elastic deflection (m); 0 for
    /// rigid surfaces and where the coupling was skipped as negligible.
    pub deflection_m: f64,
    /// Dense Newton steps of the elastic coupling (0: none were needed).
    pub elastic_newton_steps: usize,
}

/// A reusable 1D Reynolds solver with its work arrays.
#[derive(Debug, Clone)]
pub struct ReynoldsSolver {
    n: usize,
    x: Vec<f64>,
    /// Interval lengths x_{i+1} − x_i (m).
    dxh: Vec<f64>,
    /// 1 / (x_{i+1} − x_i) (1/m).
    inv_dxh: Vec<f64>,
    /// Control-volume (trapezoid) weights (m).
    wgt: Vec<f64>,
    p: Vec<f64>,
    p_old: Vec<f64>,
    eta: Vec<f64>,
    deta: Vec<f64>,
    rho: Vec<f64>,
    drho: Vec<f64>,
    k_half: Vec<f64>,
    k_left: Vec<f64>,
    k_right: Vec<f64>,
    rhoh_half: Vec<f64>,
    rhs: Vec<f64>,
    lower: Vec<f64>,
    diag: Vec<f64>,
    upper: Vec<f64>,
    active: Vec<bool>,
    new_active: Vec<bool>,
    cprime: Vec<f64>,
    dprime: Vec<f64>,
    /// 1/m of the last Thomas elimination (reused by the sensitivity solve,
    /// which has the same matrix and active set).
    minv: Vec<f64>,
    sens: Vec<f64>,
    film_fraction: Vec<f64>,
    /// Residual F(p) of the last Newton assembly (interior rows).
    res: Vec<f64>,
    have_pressure: bool,
    /// The elastic coupling, when the surfaces deform.
    elastic: Option<Box<elastic::Coupling>>,
}

/// Largest number of primal–dual active-set steps per linear solve.
const MAX_ACTIVE_SET_STEPS: usize = 200;
/// Largest number of piezo-viscous fixed-point iterations.
const MAX_RHEOLOGY_ITERATIONS: usize = 100;
/// Convergence of the rheology fixed point (relative to the pressure scale).
const RHEOLOGY_TOL: f64 = 1e-9;
/// Looser acceptance after the iteration budget is half spent: slowly
/// contracting Picard steps at GPa pressures, whose remaining change is far
/// below any load tolerance.
const RHEOLOGY_TOL_LATE: f64 = 1e-7;

impl ReynoldsSolver {
    /// A solver on `n ≥ 3` equally spaced nodes across a face of width `b_m`.
    pub fn new(n: usize, b_m: f64) -> Self {
        let n = n.max(3);
        let dx = b_m / (n - 1) as f64;
        let x = (0..n).map(|i| -0.5 * b_m + i as f64 * dx).collect();
        Self::with_nodes(x)
    }

    /// A solver on nodes clustered smoothly around `centre_m` (the profile's
    /// apex, where the film is thinnest and the pressure peaks): the node
    /// density is 1 + a exp(−((x − x_c)/(b/6))²) with a = 3 (4× denser at the
    /// apex), nodes equidistributed in its integral. Adjacent intervals
    /// differ by a few per cent, so the scheme stays second order.
    pub fn clustered(n: usize, b_m: f64, centre_m: f64) -> Self {
        let n = n.max(3);
        let m = 4000;
        let a = 3.0;
        let l = b_m / 6.0;
        let xs: Vec<f64> = (0..=m)
            .map(|k| -0.5 * b_m + b_m * k as f64 / m as f64)
            .collect();
        let dens = |x: f64| 1.0 + a * (-((x - centre_m) / l).powi(2)).exp();
        let mut cum = vec![0.0; m + 1];
        for k in 1..=m {
            cum[k] = cum[k - 1] + 0.5 * (dens(xs[k - 1]) + dens(xs[k])) * (xs[k] - xs[k - 1]);
        }
        let total = cum[m];
        let x = (0..n)
            .map(|i| {
                if i == 0 {
                    return -0.5 * b_m;
                }
                if i == n - 1 {
                    return 0.5 * b_m;
                }
                let target = total * i as f64 / (n - 1) as f64;
                let k = cum.partition_point(|&c| c < target).clamp(1, m);
                let t = (target - cum[k - 1]) / (cum[k] - cum[k - 1]);
                xs[k - 1] + t * (xs[k] - xs[k - 1])
            })
            .collect();
        Self::with_nodes(x)
    }

    /// A solver on the given strictly increasing nodes (m).
    pub fn with_nodes(x: Vec<f64>) -> Self {
        let n = x.len().max(3);
        let dxh: Vec<f64> = x.windows(2).map(|w| w[1] - w[0]).collect();
        let mut wgt = vec![0.0; n];
        for (i, d) in dxh.iter().enumerate() {
            wgt[i] += 0.5 * d;
            wgt[i + 1] += 0.5 * d;
        }
        Self {
            n,
            x,
            inv_dxh: dxh.iter().map(|d| 1.0 / d).collect(),
            dxh,
            wgt,
            p: vec![0.0; n],
            p_old: vec![0.0; n],
            eta: vec![0.0; n],
            deta: vec![0.0; n],
            rho: vec![0.0; n],
            drho: vec![0.0; n],
            k_half: vec![0.0; n - 1],
            k_left: vec![0.0; n - 1],
            k_right: vec![0.0; n - 1],
            rhoh_half: vec![0.0; n - 1],
            rhs: vec![0.0; n],
            lower: vec![0.0; n],
            diag: vec![0.0; n],
            upper: vec![0.0; n],
            active: vec![false; n],
            new_active: vec![false; n],
            cprime: vec![0.0; n],
            dprime: vec![0.0; n],
            minv: vec![1.0; n],
            sens: vec![0.0; n],
            film_fraction: vec![1.0; n],
            res: vec![0.0; n],
            have_pressure: false,
            elastic: None,
        }
    }

    /// Elastic surfaces: the film carries δ, the plane-strain half-space
    /// deflection under the film pressure in excess of min(P_top, P_bot)
    /// and (if given) the asperity pressure, composite modulus
    /// `composite_modulus_pa` (Pa), its constant chosen so that the
    /// smallest film stays min `h_m` (`elastic` submodule); `apex_node`
    /// only fixes the node the influence matrix is measured from. `None`
    /// (or a non-positive or NaN modulus): rigid surfaces. Forgets the warm
    /// start.
    pub fn set_elastic(
        &mut self,
        composite_modulus_pa: Option<f64>,
        apex_node: usize,
        asperity: Option<PreparedAsperity>,
    ) {
        self.elastic = composite_modulus_pa
            .filter(|e| *e > 0.0 && !e.is_nan())
            .map(|e| {
                Box::new(elastic::Coupling::new(ElasticFilm::new(
                    &self.x, apex_node, e, asperity,
                )))
            });
        self.reset();
    }

    /// The elastic influence matrix, when the surfaces deform.
    pub fn elastic(&self) -> Option<&ElasticFilm> {
        self.elastic.as_ref().map(|c| &c.film)
    }

    /// The deformed film of the last solve (m), when the surfaces deform.
    pub fn deformed_film_m(&self) -> Option<&[f64]> {
        self.elastic.as_ref().map(|c| c.h.as_slice())
    }

    /// dh_i/dc of the last solve (−), when the surfaces deform: the change of
    /// the deformed film at each node with the clearance (1 for rigid
    /// surfaces).
    pub fn film_sensitivity(&self) -> Option<&[f64]> {
        self.elastic.as_ref().map(|c| c.dh_dc.as_slice())
    }

    /// Node positions x (m), x = 0 at the face centre.
    pub fn nodes_m(&self) -> &[f64] {
        &self.x
    }

    /// Trapezoidal integration weights of the nodes (m).
    pub fn weights_m(&self) -> &[f64] {
        &self.wgt
    }

    /// Largest node spacing (m).
    pub fn max_spacing_m(&self) -> f64 {
        self.dxh.iter().copied().fold(0.0, f64::max)
    }

    /// Pressure at the nodes from the last solve (Pa).
    pub fn pressure_pa(&self) -> &[f64] {
        &self.p
    }

    /// Viscosity at the nodes from the last solve (Pa·s).
    pub fn viscosity_pa_s(&self) -> &[f64] {
        &self.eta
    }

    /// Cavitated nodes from the last solve.
    pub fn cavitated(&self) -> &[bool] {
        &self.active
    }

    /// Lubricant-filled fraction of the gap at the nodes from the last solve:
    /// 1 in the full film; h_rupture/h in a cavitated zone (Swift–Stieber:
    /// the Couette flux through the zone equals the flux at its upstream,
    /// rupture boundary, located between nodes to second order).
    pub fn film_fraction(&self) -> &[f64] {
        &self.film_fraction
    }

    /// Forgets the warm start (active set, last pressure and deflection).
    pub fn reset(&mut self) {
        self.active.iter_mut().for_each(|a| *a = false);
        self.have_pressure = false;
        if let Some(c) = self.elastic.as_deref_mut() {
            c.reset();
        }
    }

    /// Solves the film with elastic surfaces at a prescribed load
    /// `load_n_per_m` = ∫ p dx (N/m, absolute pressure) instead of a
    /// prescribed clearance: the clearance (the smallest film) is an
    /// unknown, returned with the summary. `prob.h_m` is the undeformed film
    /// at any trial clearance (its shape is kept, shifted uniformly);
    /// `prob.squeeze_m_s` is taken at that trial clearance and varies with
    /// the clearance at `prob.dsqueeze_dshift_1_s`. This is the classical
    /// EHL formulation: unlike the film at a given clearance it has a
    /// solution at any load, also where the load carried at a fixed
    /// squeeze rate is not a monotone function of the clearance (see the
    /// `elastic` submodule). Requires [`ReynoldsSolver::set_elastic`]
    /// (otherwise `NonFinite`).
    pub fn solve_at_load(
        &mut self,
        prob: &FilmProblem<'_>,
        load_n_per_m: f64,
    ) -> Result<(FilmSummary, f64), FilmError> {
        for (node, &h) in prob.h_m.iter().enumerate().take(self.n) {
            if !(h > 0.0 && h.is_finite()) {
                return Err(FilmError::NonPositiveFilm { node, h_m: h });
            }
        }
        let Some(mut c) = self.elastic.take() else {
            return Err(FilmError::NonFinite);
        };
        let r = self.solve_load(prob, &mut c, load_n_per_m);
        self.elastic = Some(c);
        r
    }

    /// Solves the film problem; the pressure field stays in the solver.
    pub fn solve(&mut self, prob: &FilmProblem<'_>) -> Result<FilmSummary, FilmError> {
        let warm = self.have_pressure || self.active.iter().any(|&a| a);
        match self.solve_from_current(prob) {
            Ok(s) => Ok(s),
            Err(FilmError::NonPositiveFilm { node, h_m }) => {
                Err(FilmError::NonPositiveFilm { node, h_m })
            }
            Err(_) if warm => {
                // A warm start far from the answer (a pressure field from a
                // much more heavily loaded film) can send the piezo-viscous
                // Newton iteration astray: start again cold, to convergence.
                self.reset();
                let cold = FilmProblem {
                    rheology_iterations: 0,
                    ..*prob
                };
                self.solve_from_current(&cold)
            }
            Err(e) => Err(e),
        }
    }

    fn solve_from_current(&mut self, prob: &FilmProblem<'_>) -> Result<FilmSummary, FilmError> {
        let n = self.n;
        for (node, &h) in prob.h_m.iter().enumerate().take(n) {
            if !(h > 0.0 && h.is_finite()) {
                return Err(FilmError::NonPositiveFilm { node, h_m: h });
            }
        }
        let p_c = prob.p_cav_pa.min(prob.p_top_pa).min(prob.p_bot_pa);
        let scale = prob.p_top_pa.abs().max(prob.p_bot_pa.abs()).max(1.0);
        if !self.have_pressure {
            // Linear initial field between the edge pressures.
            for i in 0..n {
                let t = i as f64 / (n - 1) as f64;
                self.p[i] = prob.p_top_pa + t * (prob.p_bot_pa - prob.p_top_pa);
            }
        }
        match self.elastic.take() {
            None => self.iterate(prob, None, p_c, scale, true),
            Some(mut c) => {
                let r = self.iterate(prob, Some(&mut c), p_c, scale, true);
                self.elastic = Some(c);
                r
            }
        }
    }

    /// The rheology (and, with elastic surfaces, deflection) iteration from
    /// the current pressure. With `el`, the film is refreshed from the
    /// current pressure before every step (a Picard iteration on δ, which
    /// contracts by about the relative deflection per step); where the
    /// deflection is large, the dense Newton solve of the coupled system
    /// takes over (`elastic` submodule), unless `allow_dense` is false
    /// (then such a film is an error).
    fn iterate(
        &mut self,
        prob: &FilmProblem<'_>,
        mut el: Option<&mut elastic::Coupling>,
        p_c: f64,
        scale: f64,
        allow_dense: bool,
    ) -> Result<FilmSummary, FilmError> {
        let strong_err = FilmError::RheologyNotConverged {
            iterations: 0,
            change: f64::INFINITY,
        };
        let coupled = el.is_some();
        let nonlinear = prob.piezo || coupled;
        let mut summary = FilmSummary::default();
        let mut last_change = f64::INFINITY;
        let mut max_iter = match (nonlinear, prob.rheology_iterations) {
            (false, _) => 1,
            (true, 0) => MAX_RHEOLOGY_ITERATIONS,
            (true, k) => k,
        };
        let lagged = nonlinear && prob.rheology_iterations > 0;
        let mut converge_here = false;
        let mut converged = false;
        let mut newton = prob.piezo;
        let mut growing = 0;
        let mut slow = 0;
        let mut it = 0;
        while it < max_iter {
            it += 1;
            if let Some(c) = el.as_deref_mut() {
                if c.refresh(prob, &self.p, &self.wgt) {
                    if !allow_dense {
                        return Err(strong_err);
                    }
                    return self.solve_dense(prob, c, p_c, scale);
                }
                if lagged && it == 1 && c.ratio() >= elastic::LAGGED_RELATIVE_DEFLECTION {
                    // Too strongly coupled for the outer iteration to
                    // converge the deflection: converge it here.
                    max_iter = MAX_RHEOLOGY_ITERATIONS;
                    converge_here = true;
                }
            }
            let h: &[f64] = match el.as_deref() {
                Some(c) => &c.h,
                None => prob.h_m,
            };
            self.update_rheology(prob);
            self.assemble(prob, h, newton);
            if nonlinear {
                self.p_old.copy_from_slice(&self.p);
            }
            match self.solve_lcp(p_c, scale) {
                Ok(k) => summary.active_set_steps += k,
                Err(_) if newton => {
                    // The Newton matrix lost the M-matrix property here:
                    // continue with Picard steps from the last pressure.
                    newton = false;
                    self.p.copy_from_slice(&self.p_old);
                    // The failed step does not count against the budget.
                    max_iter += 1;
                    continue;
                }
                Err(e) => return Err(e),
            }
            summary.rheology_iterations = it;
            if nonlinear {
                let pmax = self.p.iter().fold(scale, |a, &b| a.max(b.abs()));
                let change = self
                    .p
                    .iter()
                    .zip(&self.p_old)
                    .fold(0.0_f64, |a, (p, q)| a.max((p - q).abs()))
                    / pmax;
                if newton && change > last_change && last_change.is_finite() {
                    growing += 1;
                    if growing >= 3 {
                        newton = false;
                    }
                }
                if let Some(c) = el.as_deref_mut() {
                    // A linear film with the deflection still negligible
                    // at the new pressure: the rigid solution, exactly.
                    if !prob.piezo && c.skipped() && c.skips_at(prob, &self.p, &self.wgt) {
                        last_change = 0.0;
                        converged = true;
                        break;
                    }
                    // The deflection iteration contracts too slowly (strong
                    // coupling): solve the coupled system by Newton.
                    if !c.skipped() && it >= 3 && change > 0.5 * last_change {
                        slow += 1;
                        if slow >= 2 {
                            if !allow_dense {
                                return Err(strong_err);
                            }
                            return self.solve_dense(prob, c, p_c, scale);
                        }
                    }
                }
                last_change = change;
                let tol = if it > MAX_RHEOLOGY_ITERATIONS / 2 {
                    RHEOLOGY_TOL_LATE
                } else {
                    RHEOLOGY_TOL
                };
                if change < tol || (lagged && !converge_here && it == max_iter) {
                    converged = true;
                    break;
                }
            } else {
                last_change = 0.0;
                converged = true;
            }
        }
        if !converged {
            if let Some(c) = el.filter(|_| allow_dense) {
                return self.solve_dense(prob, c, p_c, scale);
            }
            return Err(FilmError::RheologyNotConverged {
                iterations: max_iter,
                change: last_change,
            });
        }
        if self.p.iter().any(|v| !v.is_finite()) {
            self.have_pressure = false;
            return Err(FilmError::NonFinite);
        }
        self.have_pressure = true;
        summary.rheology_change = last_change;
        summary.load_n_per_m = self.integrate(&self.p);
        summary.p_max_pa = self.p.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        summary.cavitated_nodes = self.active.iter().filter(|&&a| a).count();
        match el {
            None => {
                summary.dload_dshift = self.sensitivity(prob, prob.h_m);
                self.compute_film_fraction(prob, prob.h_m, p_c);
            }
            Some(c) => {
                summary.deflection_m = c.max_deflection_m();
                summary.dload_dshift = if c.skipped() || (lagged && !converge_here) {
                    // Rigid film, or a lagged evaluation: the deflection is
                    // held (its change with c is of the relative order of
                    // the deflection itself, below LAGGED_RELATIVE_DEFLECTION).
                    c.dh_dc.iter_mut().for_each(|v| *v = 1.0);
                    self.sensitivity(prob, &c.h)
                } else {
                    self.coupled_sensitivity(prob, c)
                };
                self.compute_film_fraction(prob, &c.h, p_c);
                c.keep_solution(&self.p, elastic::min_film(prob.h_m), summary.load_n_per_m);
            }
        }
        Ok(summary)
    }

    fn update_rheology(&mut self, prob: &FilmProblem<'_>) {
        if prob.piezo {
            // Below the reference pressure both relations are clamped: one
            // evaluation serves every such node (cavitated zones included).
            let ambient = prob.rheology.with_slopes(super::lubricant::P_REF_PA);
            for i in 0..self.n {
                let (eta, deta, rho, drho) = if self.p[i] <= super::lubricant::P_REF_PA {
                    ambient
                } else {
                    prob.rheology.with_slopes(self.p[i])
                };
                self.eta[i] = eta;
                self.deta[i] = deta;
                self.rho[i] = rho;
                self.drho[i] = drho;
            }
        } else {
            let eta = prob.rheology.ambient_viscosity_pa_s();
            let rho = prob.rheology.density_kg_m3(0.0);
            self.eta.iter_mut().for_each(|v| *v = eta);
            self.rho.iter_mut().for_each(|v| *v = rho);
            self.deta.iter_mut().for_each(|v| *v = 0.0);
            self.drho.iter_mut().for_each(|v| *v = 0.0);
        }
    }

    /// Assembles the linearised problem `J p_new = J p − F(p)` at the current
    /// pressure: the Newton step of the nonlinear (piezo-viscous,
    /// compressible) equations when `newton`, else the Picard step with the
    /// rheology frozen (`J = L`).
    fn assemble(&mut self, prob: &FilmProblem<'_>, h: &[f64], newton: bool) {
        for i in 0..self.n - 1 {
            let hm = 0.5 * (h[i] + h[i + 1]);
            let rho = 0.5 * (self.rho[i] + self.rho[i + 1]);
            let eta = 0.5 * (self.eta[i] + self.eta[i + 1]);
            // Conductance of the interval: k / (x_{i+1} − x_i).
            let (half_inv_rho, inv_eta) = (0.5 / rho, 1.0 / eta);
            let k = rho * hm * hm * hm * (1.0 / 12.0) * inv_eta * self.inv_dxh[i];
            self.k_half[i] = k;
            self.rhoh_half[i] = rho * hm;
            if newton {
                let half_inv_eta = 0.5 * inv_eta;
                self.k_left[i] = k * (self.drho[i] * half_inv_rho - self.deta[i] * half_inv_eta);
                self.k_right[i] =
                    k * (self.drho[i + 1] * half_inv_rho - self.deta[i + 1] * half_inv_eta);
            }
        }
        let u2 = 0.5 * prob.sliding_m_s;
        for i in 1..self.n - 1 {
            let km = self.k_half[i - 1];
            let kp = self.k_half[i];
            let vol = self.wgt[i];
            let rhs = -u2 * (self.rhoh_half[i] - self.rhoh_half[i - 1])
                - vol * self.rho[i] * prob.squeeze_m_s;
            if newton {
                let p = &self.p;
                let h_m = 0.5 * (h[i - 1] + h[i]);
                let h_p = 0.5 * (h[i] + h[i + 1]);
                let drhs_l = u2 * h_m * 0.5 * self.drho[i - 1];
                let drhs_c =
                    -u2 * (h_p - h_m) * 0.5 * self.drho[i] - vol * self.drho[i] * prob.squeeze_m_s;
                let drhs_r = -u2 * h_p * 0.5 * self.drho[i + 1];
                let a = self.k_left[i - 1] * (p[i] - p[i - 1]) - km - drhs_l;
                let b = self.k_right[i - 1] * (p[i] - p[i - 1])
                    + km
                    + self.k_left[i] * (p[i] - p[i + 1])
                    + kp
                    - drhs_c;
                let c = self.k_right[i] * (p[i] - p[i + 1]) - kp - drhs_r;
                let fi = km * (p[i] - p[i - 1]) + kp * (p[i] - p[i + 1]) - rhs;
                self.lower[i] = a;
                self.diag[i] = b;
                self.upper[i] = c;
                self.rhs[i] = a * p[i - 1] + b * p[i] + c * p[i + 1] - fi;
                self.res[i] = fi;
            } else {
                self.lower[i] = -km;
                self.diag[i] = km + kp;
                self.upper[i] = -kp;
                self.rhs[i] = rhs;
            }
        }
        let last = self.n - 1;
        self.rhs[0] = prob.p_top_pa;
        self.rhs[last] = prob.p_bot_pa;
    }

    /// Primal–dual active-set solution of the obstacle problem with the
    /// assembled operator; returns the number of steps.
    fn solve_lcp(&mut self, p_c: f64, scale: f64) -> Result<usize, FilmError> {
        let n = self.n;
        let tol_p = 1e-12 * scale;
        for step in 1..=MAX_ACTIVE_SET_STEPS {
            self.thomas_with_active(p_c);
            let mut changed = false;
            for i in 1..n - 1 {
                let now = if self.active[i] {
                    let lam = self.lower[i] * self.p[i - 1]
                        + self.diag[i] * self.p[i]
                        + self.upper[i] * self.p[i + 1]
                        - self.rhs[i];
                    let tol_l = 1e-12 * (self.rhs[i].abs() + self.diag[i] * scale);
                    lam > -tol_l
                } else {
                    self.p[i] < p_c - tol_p
                };
                self.new_active[i] = now;
                changed |= now != self.active[i];
            }
            if !changed {
                return Ok(step);
            }
            std::mem::swap(&mut self.active, &mut self.new_active);
        }
        Err(FilmError::ActiveSetNotConverged {
            iterations: MAX_ACTIVE_SET_STEPS,
        })
    }

    /// Thomas algorithm on the tridiagonal system with Dirichlet rows at the
    /// edges and at the active (cavitated) nodes, p = p_c there.
    fn thomas_with_active(&mut self, p_c: f64) {
        let n = self.n;
        // Row 0 is Dirichlet: p0 = rhs0.
        self.cprime[0] = 0.0;
        self.dprime[0] = self.rhs[0];
        for i in 1..n {
            let (a, b, c, d) = if i == n - 1 {
                (0.0, 1.0, 0.0, self.rhs[i])
            } else if self.active[i] {
                (0.0, 1.0, 0.0, p_c)
            } else {
                (self.lower[i], self.diag[i], self.upper[i], self.rhs[i])
            };
            let minv = 1.0 / (b - a * self.cprime[i - 1]);
            self.minv[i] = minv;
            self.cprime[i] = c * minv;
            self.dprime[i] = (d - a * self.dprime[i - 1]) * minv;
        }
        self.p[n - 1] = self.dprime[n - 1];
        for i in (0..n - 1).rev() {
            self.p[i] = self.dprime[i] - self.cprime[i] * self.p[i + 1];
        }
    }

    /// dw_h/dδ with frozen rheology and active set (see module doc).
    fn sensitivity(&mut self, prob: &FilmProblem<'_>, h: &[f64]) -> f64 {
        let n = self.n;
        let u2 = 0.5 * prob.sliding_m_s;
        // Reuse rhs for the sensitivity right-hand side; the pressure stays.
        let mut rhs_s = std::mem::take(&mut self.rhs);
        for i in 1..n - 1 {
            let hm_minus = 0.5 * (h[i - 1] + h[i]);
            let hm_plus = 0.5 * (h[i] + h[i + 1]);
            let dk_m = 3.0 * self.k_half[i - 1] / hm_minus;
            let dk_p = 3.0 * self.k_half[i] / hm_plus;
            let rho_m = self.rhoh_half[i - 1] / hm_minus;
            let rho_p = self.rhoh_half[i] / hm_plus;
            let df = -u2 * (rho_p - rho_m) - self.wgt[i] * self.rho[i] * prob.dsqueeze_dshift_1_s;
            let dlp = dk_m * (self.p[i] - self.p[i - 1]) + dk_p * (self.p[i] - self.p[i + 1]);
            rhs_s[i] = df - dlp;
        }
        rhs_s[0] = 0.0;
        rhs_s[n - 1] = 0.0;
        // Solve L s = rhs_s with s = 0 on the Dirichlet rows, reusing the
        // elimination (cprime, 1/m) of the last pressure solve: same matrix,
        // same active set.
        self.dprime[0] = 0.0;
        for i in 1..n {
            self.dprime[i] = if i == n - 1 || self.active[i] {
                0.0
            } else {
                (rhs_s[i] - self.lower[i] * self.dprime[i - 1]) * self.minv[i]
            };
        }
        self.sens[n - 1] = self.dprime[n - 1];
        for i in (0..n - 1).rev() {
            self.sens[i] = self.dprime[i] - self.cprime[i] * self.sens[i + 1];
        }
        self.rhs = rhs_s;
        let s = std::mem::take(&mut self.sens);
        let v = self.integrate(&s);
        self.sens = s;
        v
    }

    /// Film at the rupture point between the last full-film node `f` and the
    /// first cavitated node `c` (`g` the node before `f`, upstream): with
    /// p = p_c and ∂p/∂x = 0 there, p − p_c ≈ ½ p'' (x − x_r)², so the two
    /// upstream pressures locate x_r to second order; the film there is
    /// interpolated linearly between f and c.
    fn rupture_film(&self, h: &[f64], g: Option<usize>, f: usize, c: usize, p_c: f64) -> f64 {
        let (x, p) = (&self.x, &self.p);
        let Some(g) = g else { return h[f] };
        let (df, dg) = (p[f] - p_c, p[g] - p_c);
        if !(df > 0.0 && dg > df) {
            return h[f];
        }
        let r = (dg / df).sqrt();
        let xr = ((r * x[f] - x[g]) / (r - 1.0)).clamp(x[f].min(x[c]), x[f].max(x[c]));
        let t = (xr - x[f]) / (x[c] - x[f]);
        h[f] + t * (h[c] - h[f])
    }

    fn compute_film_fraction(&mut self, prob: &FilmProblem<'_>, h: &[f64], p_c: f64) {
        let n = self.n;
        let mut frac = std::mem::take(&mut self.film_fraction);
        frac.iter_mut().for_each(|v| *v = 1.0);
        let u = prob.sliding_m_s;
        if u != 0.0 {
            // Flow runs towards +x for U > 0: each cavitated zone ruptures at
            // its upstream end.
            let order = |k: usize| if u > 0.0 { k } else { n - 1 - k };
            let mut h_rup: Option<f64> = None;
            for k in 0..n {
                let i = order(k);
                if self.active[i] {
                    let hr = match h_rup {
                        Some(v) => v,
                        None => {
                            let v = if k >= 1 {
                                let g = if k >= 2 { Some(order(k - 2)) } else { None };
                                self.rupture_film(h, g, order(k - 1), i, p_c)
                            } else {
                                h[i]
                            };
                            h_rup = Some(v);
                            v
                        }
                    };
                    frac[i] = (hr / h[i]).min(1.0);
                } else {
                    h_rup = None;
                }
            }
        }
        self.film_fraction = frac;
    }

    /// Trapezoidal ∫ v dx over the face.
    pub fn integrate(&self, v: &[f64]) -> f64 {
        v.iter().zip(&self.wgt).map(|(a, w)| a * w).sum()
    }

    /// Central-difference ∂p/∂x at node i (one-sided at the edges) (Pa/m).
    pub fn pressure_gradient_pa_m(&self, i: usize) -> f64 {
        let n = self.n;
        let x = &self.x;
        if i == 0 {
            (self.p[1] - self.p[0]) / (x[1] - x[0])
        } else if i == n - 1 {
            (self.p[n - 1] - self.p[n - 2]) / (x[n - 1] - x[n - 2])
        } else {
            (self.p[i + 1] - self.p[i - 1]) / (x[i + 1] - x[i - 1])
        }
    }
}
