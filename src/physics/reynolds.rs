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
//! with `k = ρ̄ h̄³/(12 η_f)` and `(ρh)_{i+½}` from the arithmetic means of the
//! node values (central, second order on smooth grids). The face's
//! fluidity 1/η_f is the logarithmic mean of the nodes' fluidities,
//! L(a, b) = (a − b)/ln(a/b): the exact mean of 1/η over a linear pressure
//! between the nodes for an exponential piezo-viscosity (the face flux of
//! the reduced pressure, ∫ η0/η dp). Where the pressure is smooth every
//! mean agrees to second order. Across an EHL outlet, where η falls by
//! orders of magnitude from one node to the next, the arithmetic mean of
//! η (used before) let the solid-like node block the face: a one-node
//! pressure spike could stand there, and the coupled film's Newton
//! iteration left its basin on it. The logarithmic mean lets the fluid
//! side conduct (L ≈ a/ln(a/b) for a ≫ b). Near the rigid film's
//! piezo-viscous pole it stays accurate: the largest load of the squeezed
//! rigid film of `tests/ehl_heavy_load.rs` is 1.2615e4 N/m at 81 nodes
//! against 1.2807e4 at 641 (−1.5 %; the arithmetic mean of η +6.1 %, the
//! arithmetic mean of 1/η +59 %). Mass balance of the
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

mod deformation_rate;
pub use deformation_rate::DeformationRate;
mod elastic;
mod iteration;
pub mod mass_conserving;
mod mass_conserving_elastic;
mod warm_start;

pub use mass_conserving::MassConserving;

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

impl FilmProblem<'_> {
    /// The effective cavitation pressure min(p_cav, p_top, p_bot) (Pa,
    /// absolute): a film cannot hold its pressure above an edge's.
    pub fn effective_cavitation_pa(&self) -> f64 {
        self.p_cav_pa.min(self.p_top_pa).min(self.p_bot_pa)
    }
}

/// Scalar results of a film solve, per unit circumferential length.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct FilmSummary {
    /// Hydrodynamic load w_h = ∫ p dx (N/m, absolute pressure).
    pub load_n_per_m: f64,
    /// dw_h/dδ for a uniform shift δ of the film (N/m²), with the squeeze
    /// rate moving by the problem's `dsqueeze_dshift_1_s` per metre.
    pub dload_dshift: f64,
    /// dw_h/dq for a change of the squeeze rate q alone (N·s/m²): with it a
    /// caller whose squeeze rate moves with the clearance at another rate
    /// r has dw_h/dδ + (r − dsqueeze_dshift) dw_h/dq. Rigid-surface
    /// Swift–Stieber films; 0 (unknown) for the others.
    pub dload_dsqueeze: f64,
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
    /// ln(η/η0) at the nodes, up to a constant common to all (the
    /// viscosity's exponent; 0 where the film is isoviscous): the faces'
    /// logarithmic mean of the fluidities takes only its differences.
    ln_eta: Vec<f64>,
    deta: Vec<f64>,
    rho: Vec<f64>,
    drho: Vec<f64>,
    k_half: Vec<f64>,
    k_left: Vec<f64>,
    k_right: Vec<f64>,
    rhoh_half: Vec<f64>,
    /// The Couette (wedge) mass flux per unit speed at each face,
    /// (ρh)_f = (1 − w) ρ̄ h̄ + w (ρh)_up(f) (see `assemble`).
    couette_half: Vec<f64>,
    /// Its upwind weight w ∈ [0, 1]: the elastic coupling's compliance
    /// blend (`Coupling::wedge_weight`), 0 for rigid surfaces.
    wedge_upwind: f64,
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
    /// The pressure at the end of the last two committed time steps
    /// (`commit_pressure`), how many are kept (0–2), and whether the next
    /// solve starts from their linear extrapolation.
    p_step: Vec<f64>,
    p_step_prev: Vec<f64>,
    steps_kept: u8,
    extrapolate_next: bool,
    /// The last rigid-surface Swift–Stieber solve's film and its scalar
    /// data (sliding speed, edge and cavitation pressures, squeeze rate and
    /// its slope), whether they are valid, for the tangent start of the
    /// next solve (`tangent_start`).
    last_h_m: Vec<f64>,
    last_scalars: [f64; 6],
    /// dp/dq of the last rigid-surface Swift–Stieber solve (Pa·s/m),
    /// whether it is that solve's, and whether every solve computes it
    /// (`set_squeeze_sensitivity`; else only a tangent start that needs it).
    sens_q: Vec<f64>,
    sens_q_valid: bool,
    want_squeeze_sensitivity: bool,
    tangent_ok: bool,
    /// The deflection's committed history for its rate in the squeeze
    /// term (elastic surfaces, `deformation_rate`).
    deformation: deformation_rate::DeformationRate,
    /// The elastic coupling, when the surfaces deform.
    elastic: Option<Box<elastic::Coupling>>,
    /// Mass-conserving cavitation (its film-fraction state), instead of
    /// Swift–Stieber.
    mass_conserving: Option<Box<MassConserving>>,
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
            ln_eta: vec![0.0; n],
            deta: vec![0.0; n],
            rho: vec![0.0; n],
            drho: vec![0.0; n],
            k_half: vec![0.0; n - 1],
            k_left: vec![0.0; n - 1],
            k_right: vec![0.0; n - 1],
            rhoh_half: vec![0.0; n - 1],
            couette_half: vec![0.0; n - 1],
            wedge_upwind: 0.0,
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
            p_step: vec![0.0; n],
            p_step_prev: vec![0.0; n],
            deformation: Default::default(),
            steps_kept: 0,
            extrapolate_next: false,
            last_h_m: vec![0.0; n],
            last_scalars: [0.0; 6],
            sens_q: vec![0.0; n],
            sens_q_valid: false,
            want_squeeze_sensitivity: false,
            tangent_ok: false,
            elastic: None,
            mass_conserving: None,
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
        self.update_deformation_use();
        self.reset();
    }

    /// Whether every rigid-surface Swift–Stieber solve also reports
    /// dw_h/dq (`FilmSummary::dload_dsqueeze`), at one more tridiagonal
    /// solve each; off, it is 0.
    pub fn set_squeeze_sensitivity(&mut self, on: bool) {
        self.want_squeeze_sensitivity = on;
    }

    /// The elastic influence matrix, when the surfaces deform.
    pub fn elastic(&self) -> Option<&ElasticFilm> {
        self.elastic.as_ref().map(|c| &c.film)
    }

    /// The deformed film of the last solve (m), when the surfaces deform.
    pub fn deformed_film_m(&self) -> Option<&[f64]> {
        self.elastic.as_ref().map(|c| c.h.as_slice())
    }

    /// The contact film of the last solve (m), when the surfaces deform:
    /// the mean planes' separation, which the asperities see; negative
    /// where they interpenetrate (the deformed film is it floored).
    pub fn contact_film_m(&self) -> Option<&[f64]> {
        self.elastic.as_ref().map(|c| c.contact_film())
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

    /// Mass-conserving cavitation (Elrod–Adams, [`mass_conserving`]) with
    /// the oil supply `supply_m` on the liner ahead of the ring (None:
    /// flooded), starting from a full film; `on = false`: Swift–Stieber.
    /// With elastic surfaces ([`ReynoldsSolver::set_elastic`]) the film
    /// deforms (`mass_conserving_elastic`).
    pub fn set_mass_conserving(&mut self, on: bool, supply_m: Option<f64>) {
        self.mass_conserving = on.then(|| Box::new(MassConserving::new(self.n, supply_m)));
        self.update_deformation_use();
    }

    /// The nodes of a starved inlet's partly filled zone (the cavitated
    /// nodes from the inlet edge to the first full one) in the last
    /// mass-conserving solve; all false otherwise.
    pub fn starved_nodes(&self) -> Vec<bool> {
        let mut out = vec![false; self.n];
        if let Some(mc) = self.mass_conserving.as_deref() {
            if mc.inlet_fraction < 1.0 {
                let order: Vec<usize> = if mc.inlet_is_top {
                    (1..self.n - 1).collect()
                } else {
                    (1..self.n - 1).rev().collect()
                };
                for i in order {
                    if !self.active[i] {
                        break;
                    }
                    out[i] = true;
                }
            }
        }
        out
    }

    /// The mass-conserving film's state, if that model is on.
    pub fn mass_conserving(&self) -> Option<&MassConserving> {
        self.mass_conserving.as_deref()
    }

    /// The mass-conserving film's state, to set its time step or commit a
    /// step.
    pub fn mass_conserving_mut(&mut self) -> Option<&mut MassConserving> {
        self.mass_conserving.as_deref_mut()
    }

    /// Forgets the warm start (active set, last pressure and deflection)
    /// and the committed deflection history. (A cold retry of a failed warm
    /// solve so solves its film quasi-statically; keeping the history there
    /// was tried and made a held-still contact film fail to converge.)
    pub fn reset(&mut self) {
        self.active.iter_mut().for_each(|a| *a = false);
        self.have_pressure = false;
        self.steps_kept = 0;
        self.extrapolate_next = false;
        self.tangent_ok = false;
        self.deformation.reset();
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
            if !h.is_finite() {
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
        self.wedge_upwind = 0.0;
        if let Some(mut mc) = self.mass_conserving.take() {
            self.p[0] = prob.p_top_pa;
            self.p[self.n - 1] = prob.p_bot_pa;
            let warm = self.have_pressure;
            let mut r = self.solve_mass_conserving_any(prob, &mut mc);
            if r.is_err() {
                // Forget the warm start (a failed solve leaves no usable
                // pressure) and, if it was warm, try once from cold.
                self.have_pressure = false;
                mc.reset_partition();
                if warm {
                    r = self.solve_mass_conserving_any(prob, &mut mc);
                    if r.is_err() {
                        self.have_pressure = false;
                        mc.reset_partition();
                    }
                }
            }
            self.mass_conserving = Some(mc);
            return r;
        }
        let warm = self.have_pressure || self.active.iter().any(|&a| a);
        self.warm_start(prob);
        let r = self.solve_from_current(prob);
        if r.is_ok() {
            self.keep_for_tangent(prob);
        }
        match r {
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

    /// The mass-conserving film on rigid or, with the elastic coupling,
    /// elastic surfaces.
    fn solve_mass_conserving_any(
        &mut self,
        prob: &FilmProblem<'_>,
        mc: &mut MassConserving,
    ) -> Result<FilmSummary, FilmError> {
        if self.elastic.is_some() {
            self.solve_mass_conserving_elastic(prob, mc)
        } else {
            self.solve_mass_conserving(prob, mc)
        }
    }

    /// A film positive and finite at every node, or the first node where
    /// it is not. With elastic surfaces the rigid-body film only needs to
    /// be finite: where it is not positive the deflection keeps it open.
    fn check_film(&self, h: &[f64]) -> Result<(), FilmError> {
        let elastic = self.elastic.is_some();
        for (node, &v) in h.iter().enumerate().take(self.n) {
            if !((v > 0.0 || elastic) && v.is_finite()) {
                return Err(FilmError::NonPositiveFilm { node, h_m: v });
            }
        }
        Ok(())
    }

    /// Without a warm start, the linear field between the edge pressures.
    fn start_pressure(&mut self, prob: &FilmProblem<'_>) {
        if !self.have_pressure {
            let n = self.n;
            for i in 0..n {
                let t = i as f64 / (n - 1) as f64;
                self.p[i] = prob.p_top_pa + t * (prob.p_bot_pa - prob.p_top_pa);
            }
        }
    }

    fn solve_from_current(&mut self, prob: &FilmProblem<'_>) -> Result<FilmSummary, FilmError> {
        self.check_film(prob.h_m)?;
        let p_c = prob.effective_cavitation_pa();
        let scale = prob.p_top_pa.abs().max(prob.p_bot_pa.abs()).max(1.0);
        self.start_pressure(prob);
        match self.elastic.take() {
            None => self.iterate(prob, None, p_c, scale, true),
            Some(mut c) => {
                let r = self.iterate(prob, Some(&mut c), p_c, scale, true);
                self.elastic = Some(c);
                r
            }
        }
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
