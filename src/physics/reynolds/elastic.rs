//! Elastic surfaces in the film solve (elastohydrodynamics): the local
//! deflection δ of ring face and liner, solved together with the
//! piezo-viscous Reynolds equation and Swift–Stieber cavitation.
//!
//! # Equations
//!
//! ```text
//! δ_i = (1/E') Σ_j G_ij q_j        (δ(x_i) − δ(x_apex), plane-strain half-spaces)
//! h_i = h_m,i + s (δ_i − δ_k) − (h_m,k − min h_m),   k = argmin (h_m + s δ)
//! q   = max(p − p_ref, 0) + p_a(h),   p_ref = min(P_top, P_bot)
//! ```
//!
//! with G the influence matrix of the half-space kernel ([`ElasticFilm`],
//! Johnson, *Contact Mechanics*, §2.2), h_m = c + h_s the undeformed film
//! and s ∈ [0, 1] the compliance blend below. The additive constant of δ
//! is taken into the clearance so that **the smallest film stays c** (the
//! film at the profile's apex for rigid surfaces, where both coincide).
//! Not the film at the apex: under load the contact flattens and the apex
//! film is no longer the thinnest (a squeeze film forms a dimple; a
//! sliding one its exit constriction); computed along a load sweep the apex
//! film passes through a minimum and thickens again (an 81-node ring film
//! at 0.146 m/s and a fixed squeeze rate: 1.03e−7 m at ≈ 7.5 kN/m), so a
//! given apex film would carry two loads or none, while the smallest film
//! falls with the load far further. The deforming pressure q is
//! - the film pressure in excess of the lower edge pressure (the elastic
//!   pressure reference): the gas at min(P_top, P_bot) surrounds the ring
//!   and loads the liner beyond the face too, and a uniform load on a
//!   half-space moves its surface uniformly, which the clearance absorbs
//!   (the part of P_top − P_bot acting beyond the face is not modelled);
//!   clamped at zero where the film has cavitated below it;
//! - plus the Greenwood–Tripp asperity pressure at the local deformed film,
//!   so that as λ → 0 the asperities carry their share of the load and
//!   deform the surfaces too (load sharing).
//!
//! The squeeze term keeps the uniform ∂h/∂t of the clearance: the rate of
//! change of the deflection relative to the thinnest node is neglected
//! (quasi-static deflection).
//!
//! # When the deflection is negligible
//!
//! The film enters the Reynolds equation through h³ and the Couette flux
//! U h/2, so the pressure responds to the *relative* change of the local
//! film: if r = max_i |δ_i|/h_m,i < ε the load moves by at most ~3ε (h³).
//! With ε = 1e−3 (`SKIP_RELATIVE_DEFLECTION`) that is ≤ 0.3 %, below the
//! discretisation error of the default grid (the film-grid criterion is
//! 0.5 % from N to 2N nodes), so the coupling is skipped and the rigid
//! solution returned unchanged, bit for bit. The cheap test comes first:
//! the bound [`ElasticFilm::variation_bound_m`] (from ∫q dx and max q,
//! O(n)) against ε · min h_m; only if it fails is δ computed (O(n²), the
//! loaded columns only). Between ε and 2ε the compliance is blended in by a
//! smoothstep s(r) (0 below ε, 1 above 2ε), so that the load stays a
//! continuous function of the clearance (a jump would trap a force
//! balance); the blend's own slope ds/dc is left out of dw/dc (a relative
//! error of order 10 ε, only there).
//!
//! # Weak coupling: Picard iteration on δ
//!
//! Where r < `DENSE_RELATIVE_DEFLECTION` (0.15) the film is refreshed from
//! the current pressure before every Newton step of the rigid-surface
//! solver (tridiagonal, with the primal–dual active set for cavitation).
//! The iteration contracts by about 1–3 r per step on the ring films. A
//! lagged solve (`rheology_iterations = k`) advances the deflection with
//! the rheology, k steps, for the outer force balance to converge them
//! together, while r < `LAGGED_RELATIVE_DEFLECTION` (0.05); above it the
//! deflection is converged within the call. Should the iteration contract
//! by less than ½ per step, or the film not stay positive, the dense
//! Newton takes over.
//!
//! # Strong coupling: dense Newton
//!
//! Newton's method on the coupled system with the full Jacobian (Houpert
//! & Hamrock, 1986, J. Tribol. 108:411–420, for line contacts):
//!
//! ```text
//! J = ∂F/∂p + (∂F/∂h) (dh/dp),   dh/dp = (I − C G̃ Q_h)⁻¹ C G̃ Q_p,   C = s/E'
//! ```
//!
//! ∂F/∂p the tridiagonal Newton matrix of the rigid solver (piezo-viscous
//! and compressibility slopes included), ∂F/∂h tridiagonal, G̃ = G − 1 G_k
//! (the deflection relative to the thinnest node k, held within one Newton
//! solve so that its equations stay smooth, and the solve repeated should
//! the thinnest node have moved), Q_p = diag(1 if p_j > p_ref), Q_h =
//! diag(dp_a/dh) ≤ 0 (only the asperity-contact nodes: a small dense block).
//! Cavitation is the complementarity p ≥ p_c, F ≥ 0, (p − p_c) F = 0,
//! solved by semismooth Newton on Φ_i = min(p_i − p_c, F_i/d_i) (d_i the
//! node's Poiseuille conductance, held along the step, which gives F
//! pressure units): each step fixes p = p_c where p − p_c ≤ F/d and solves
//! the dense system on the other nodes (faer's partial-pivot LU), with a
//! backtracking line search on ½|Φ|² that also keeps the film positive.
//!
//! At a fixed clearance this iteration has a small basin in the EHL regime,
//! where the film hardly depends on the load (h_min ∝ W^−0.128): the
//! pressure is extremely sensitive to c. Where Newton from the current
//! pressure fails, the clearance is reached by continuation in the load:
//! Newton on the bordered system with the load ∫p dx = W prescribed and the
//! clearance an unknown (the classical EHL formulation, well conditioned;
//! also offered directly, [`ReynoldsSolver::solve_at_load`]), W stepped so
//! that the smallest film reaches c (see `load_continuation`), started from
//! the last solution or, cold, from the weakly coupled solution at a
//! clearance 2ᵏ c; the last step is a Newton solve at c itself. The squeeze
//! term at a trial clearance c' is ∂h/∂t + (c' − c) d(∂h/∂t)/dc (exact for
//! the implicit time discretisations, linear in c). Only solutions with
//! dw/dc < 0 are returned at a fixed clearance: with the squeeze rate tied
//! to the clearance the load can pass through a maximum as the contact
//! widens (its squeeze film then stands thicker, a physical effect of
//! squeeze EHL), beyond which a load has a solution only at a larger
//! clearance, on a branch where dw/dc > 0; a clearance-driven force balance
//! cannot use that branch, a load-prescribed solve can.
//!
//! Limit: the wedge term keeps the rigid solver's central differences. In a
//! contact where the Poiseuille flow vanishes (Hertz pressure ≳ 0.4 GPa
//! for the EHL line contact of `tests/ehl_pan_hamrock.rs`) they decouple
//! neighbouring nodes and the Newton iteration stalls; such films are
//! reported as having no finite solution. Venner & Lubrecht's second-order
//! upstream scheme would remove the limit (not done: it changes the rigid
//! results).
//!
//! # Sensitivity
//!
//! dw_h/dc of the coupled system: J dp = −∂F/∂c with the film's own change
//! dh/dc = (I − C G̃ Q_h)⁻¹ 1 + (dh/dp) dp (dense: the LU of the last,
//! converged, step; Picard: the same linear system by fixed-point
//! iteration with the tridiagonal matrix). A lagged weak solve holds the
//! deflection instead (an O(r) error of the slope, r < 5 %, which the
//! outer iteration tolerates). dh/dc per node is kept
//! ([`ReynoldsSolver::film_sensitivity`]) for the asperity load's slope.
//!
//! Sources: Johnson, *Contact Mechanics* (1985), §2.2 (half-space kernel);
//! Hamrock, Schmid & Jacobson, *Fundamentals of Fluid Film Lubrication*
//! (2004), ch. 17–18, and Pan & Hamrock (1989), J. Tribol. 111:246–251
//! (EHL line contact); Venner & Lubrecht, *Multilevel Methods in
//! Lubrication* (2000), ch. 4–5 (EHL numerics: the coupled line contact,
//! exact kernel integration over pressure elements, upstream wedge term).

// Negated comparisons are deliberate here: `!(a >= b)` also holds when a
// value is NaN, which must take the safe branch. The dense Newton step
// takes the solver state it updates in place as arguments.
#![allow(clippy::neg_cmp_op_on_partial_ord)]
#![allow(clippy::too_many_arguments)]
#![allow(clippy::type_complexity)]

use super::{FilmError, FilmProblem, FilmSummary, ReynoldsSolver};
use crate::physics::elastic_film::{apply_rows, dot, ElasticFilm};
use faer::dyn_stack::{MemBuffer, MemStack};
use faer::linalg::lu::partial_pivoting::{factor, solve};
use faer::linalg::matmul::matmul;
use faer::perm::PermRef;
use faer::{Accum, MatMut, MatRef, Par};

/// Relative film change below which the coupling is skipped (see the
/// module doc).
pub(super) const SKIP_RELATIVE_DEFLECTION: f64 = 1e-3;
/// Largest relative deflection for which a lagged solve advances the
/// Picard iteration by one step only (it contracts by about 1–3× this per
/// outer iteration); above it a lagged solve converges the deflection.
pub(super) const LAGGED_RELATIVE_DEFLECTION: f64 = 5e-2;
/// Relative deflection from which the coupled system is solved by dense
/// Newton (the Picard iteration contracts by ≳ 0.3 per step there).
const DENSE_RELATIVE_DEFLECTION: f64 = 0.15;
/// Newton steps of a dense solve at the clearance from the current
/// pressure before the load continuation takes over.
const MAX_DIRECT_STEPS: usize = 15;
/// Newton steps of the final dense solve at the clearance.
const MAX_NEWTON_STEPS: usize = 60;
/// Newton steps per load step of the continuation before it is shortened.
const MAX_STAGE_STEPS: usize = 25;
/// The load continuation ends this close to the clearance (|ln c'/c|);
/// a Newton solve at the clearance itself finishes.
const LOAD_CONTINUATION_TOL: f64 = 1e-7;
/// Convergence of the dense Newton iteration: the last full step, relative
/// to the pressure scale.
const NEWTON_TOL: f64 = 1e-10;
/// Round-off floor: a step below this that no longer shrinks by 3× ends
/// the iteration (the LU of an ill-conditioned EHL Jacobian stops there).
const NEWTON_FLOOR: f64 = 1e-8;
/// Tolerance of the implicit asperity film (relative to the smallest film).
const FILM_TOL: f64 = 1e-12;

/// The smallest film (m): the clearance, kept by the deflection.
pub(super) fn min_film(h: &[f64]) -> f64 {
    h.iter().copied().fold(f64::INFINITY, f64::min)
}

/// Smoothstep blend of the compliance: 0 for r ≤ ε, 1 for r ≥ 2ε.
fn blend(r: f64) -> f64 {
    let t = ((r - SKIP_RELATIVE_DEFLECTION) / SKIP_RELATIVE_DEFLECTION).clamp(0.0, 1.0);
    t * t * (3.0 - 2.0 * t)
}

/// A dense LU factorisation with partial pivoting (faer), column-major.
#[derive(Debug, Clone, Default)]
struct DenseLu {
    a: Vec<f64>,
    fwd: Vec<usize>,
    inv: Vec<usize>,
    m: usize,
}

impl DenseLu {
    /// Factorises in place; false if a pivot is zero or not finite.
    fn factor(&mut self) -> bool {
        let m = self.m;
        if m == 0 {
            return true;
        }
        self.fwd.resize(m, 0);
        self.inv.resize(m, 0);
        let req = factor::lu_in_place_scratch::<usize, f64>(m, m, Par::Seq, Default::default());
        let mut mem = MemBuffer::new(req);
        let mat = MatMut::from_column_major_slice_mut(&mut self.a[..m * m], m, m);
        let _ = factor::lu_in_place(
            mat,
            &mut self.fwd,
            &mut self.inv,
            Par::Seq,
            MemStack::new(&mut mem),
            Default::default(),
        );
        (0..m).all(|k| {
            let d = self.a[k * m + k];
            d.is_finite() && d != 0.0
        })
    }

    /// Solves in place with the last factorisation.
    fn solve(&self, rhs: &mut [f64]) {
        self.solve_many(rhs, 1);
    }

    /// Solves Aᵀ x = b in place with the last factorisation of A.
    fn solve_transposed(&self, rhs: &mut [f64]) {
        let m = self.m;
        if m == 0 {
            return;
        }
        let lu = MatRef::from_column_major_slice(&self.a[..m * m], m, m);
        let perm = PermRef::new_checked(&self.fwd[..m], &self.inv[..m], m);
        let req = solve::solve_transpose_in_place_scratch::<usize, f64>(m, 1, Par::Seq);
        let mut mem = MemBuffer::new(req);
        let b = MatMut::from_column_major_slice_mut(&mut rhs[..m], m, 1);
        solve::solve_transpose_in_place(lu, lu, perm, b, Par::Seq, MemStack::new(&mut mem));
    }

    /// Solves in place for `k` right-hand sides (m × k, column-major).
    fn solve_many(&self, rhs: &mut [f64], k: usize) {
        let m = self.m;
        if m == 0 || k == 0 {
            return;
        }
        let lu = MatRef::from_column_major_slice(&self.a[..m * m], m, m);
        let perm = PermRef::new_checked(&self.fwd[..m], &self.inv[..m], m);
        let req = solve::solve_in_place_scratch::<usize, f64>(m, k, Par::Seq);
        let mut mem = MemBuffer::new(req);
        let b = MatMut::from_column_major_slice_mut(&mut rhs[..m * k], m, k);
        solve::solve_in_place(lu, lu, perm, b, Par::Seq, MemStack::new(&mut mem));
    }
}

/// The elastic state of one solver: influence matrix, deformed film and the
/// work arrays of the coupled solve.
#[derive(Debug, Clone)]
pub(super) struct Coupling {
    pub(super) film: ElasticFilm,
    /// Deformed film of the last step (m).
    pub(super) h: Vec<f64>,
    /// dh_i/dc of the last solve (−).
    pub(super) dh_dc: Vec<f64>,
    /// Full-compliance deflection δ_i − δ_apex of the last refresh (m).
    delta: Vec<f64>,
    /// Reference node k*: where the deformed film is thinnest.
    ref_node: usize,
    /// Hold k* (within one Newton solve, whose equations must stay smooth:
    /// the thinnest node may hop as the pressure changes).
    hold_ref: bool,
    /// G̃ = G − 1 G_{k*} (row-major n × n) for `gref_node`.
    gref: Vec<f64>,
    gref_node: usize,
    /// Deforming pressure q (Pa).
    q: Vec<f64>,
    /// Compliance blend s ∈ [0, 1].
    blend: f64,
    /// r = max |δ_i| / h_m,i of the last refresh.
    ratio: f64,
    /// max |s δ_i| of the last refresh (m).
    max_defl: f64,
    /// Whether the last refresh left the film rigid.
    skipped: bool,
    /// Whether `h` holds a film (warm start of the asperity pressure).
    has_film: bool,
    /// Relative size of the last dense Newton step.
    last_step: f64,
    // Dense Newton work.
    /// dh/dp, row-major n × n.
    hmat: Vec<f64>,
    /// ∂F_i/∂h_{i−1}, ∂F_i/∂h_i, ∂F_i/∂h_{i+1}.
    bl: Vec<f64>,
    bc: Vec<f64>,
    br: Vec<f64>,
    /// Poiseuille conductance of each row (scales F to pressure).
    dscale: Vec<f64>,
    /// Cavitated (p = p_c) rows of the current Newton step.
    act: Vec<bool>,
    /// Free rows (interior, not cavitated), and each node's index among them.
    free: Vec<usize>,
    loc: Vec<usize>,
    lu: DenseLu,
    /// Asperity-contact nodes and the LU of I − C G_AA Q_h on them.
    asp_nodes: Vec<usize>,
    asp_slope: Vec<f64>,
    asp_lu: DenseLu,
    dp: Vec<f64>,
    p_save: Vec<f64>,
    h_save: Vec<f64>,
    work: Vec<f64>,
    work2: Vec<f64>,
    /// Zᵀ of the last `film_jacobian` (asperity nodes × n).
    zt: Vec<f64>,
    /// One row of the dense Jacobian.
    jrow: Vec<f64>,
    /// dh/dc at fixed pressure of the last `film_shift`.
    xs: Vec<f64>,
    /// Undeformed film at the trial clearance of a load-prescribed solve.
    h0s: Vec<f64>,
    /// Trial clearance minus the given one (m), load-prescribed solves.
    shift: f64,
    /// Prescribed load of the last load-prescribed solve (N/m) and
    /// d ln c/d ln W there.
    load_w: f64,
    sigma: f64,
    /// The last solution: pressure, clearance and load (warm start of the
    /// load continuation).
    sol_p: Vec<f64>,
    sol_c: Option<f64>,
    sol_w: f64,
}

impl Coupling {
    pub(super) fn new(film: ElasticFilm) -> Self {
        let n = film.len();
        Self {
            film,
            h: vec![0.0; n],
            dh_dc: vec![1.0; n],
            delta: vec![0.0; n],
            ref_node: 0,
            hold_ref: false,
            gref: Vec::new(),
            gref_node: usize::MAX,
            q: vec![0.0; n],
            blend: 0.0,
            ratio: 0.0,
            max_defl: 0.0,
            skipped: true,
            has_film: false,
            last_step: 0.0,
            hmat: vec![0.0; n * n],
            bl: vec![0.0; n],
            bc: vec![0.0; n],
            br: vec![0.0; n],
            dscale: vec![1.0; n],
            act: vec![false; n],
            free: Vec::with_capacity(n),
            loc: vec![usize::MAX; n],
            lu: DenseLu::default(),
            asp_nodes: Vec::with_capacity(n),
            asp_slope: Vec::with_capacity(n),
            asp_lu: DenseLu::default(),
            dp: vec![0.0; n],
            p_save: vec![0.0; n],
            h_save: vec![0.0; n],
            work: vec![0.0; n],
            work2: vec![0.0; n + 1],
            zt: Vec::new(),
            jrow: vec![0.0; n],
            xs: vec![1.0; n],
            h0s: vec![0.0; n],
            shift: 0.0,
            load_w: 0.0,
            sigma: f64::NAN,
            sol_p: vec![0.0; n],
            sol_c: None,
            sol_w: 0.0,
        }
    }

    /// Keeps the solution just found (pressure `p`, clearance, load) for the
    /// warm start of a later load continuation.
    pub(super) fn keep_solution(&mut self, p: &[f64], clearance_m: f64, load_n_per_m: f64) {
        self.sol_p.copy_from_slice(p);
        self.sol_c = Some(clearance_m);
        self.sol_w = load_n_per_m;
    }

    pub(super) fn reset(&mut self) {
        self.has_film = false;
        self.sol_c = None;
        self.skipped = true;
        self.blend = 0.0;
        self.ratio = 0.0;
        self.max_defl = 0.0;
        self.dh_dc.iter_mut().for_each(|v| *v = 1.0);
    }

    /// r = max |δ_i| / h_m,i of the last refresh.
    pub(super) fn ratio(&self) -> f64 {
        self.ratio
    }

    /// Whether the last refresh left the film rigid.
    pub(super) fn skipped(&self) -> bool {
        self.skipped
    }

    /// Largest |s δ_i| of the film in use (m).
    pub(super) fn max_deflection_m(&self) -> f64 {
        self.max_defl
    }

    fn set_rigid(&mut self, h0: &[f64], ratio: f64) {
        self.h.copy_from_slice(h0);
        self.blend = 0.0;
        self.ratio = ratio;
        self.max_defl = 0.0;
        self.skipped = true;
        self.has_film = true;
    }

    /// The deforming pressure at `p` with the asperity part at the last
    /// film; returns (∫ q dx, max q, first and last loaded node).
    fn load_at(
        &mut self,
        prob: &FilmProblem<'_>,
        p: &[f64],
        wgt: &[f64],
        with_asperity: bool,
    ) -> (f64, f64, usize, usize) {
        let n = self.film.len();
        let p_ref = prob.p_top_pa.min(prob.p_bot_pa);
        let asp = if with_asperity {
            self.film.asperity().copied()
        } else {
            None
        };
        let hq: &[f64] = if self.has_film { &self.h } else { prob.h_m };
        let (mut w, mut qmax, mut lo, mut hi) = (0.0, 0.0_f64, n, 0);
        for j in 0..n {
            let mut q = (p[j] - p_ref).max(0.0);
            if let Some(a) = &asp {
                q += a.at(hq[j]).pressure_pa;
            }
            self.q[j] = q;
            w += wgt[j] * q;
            if q > 0.0 {
                qmax = qmax.max(q);
                lo = lo.min(j);
                hi = j;
            }
        }
        (w, qmax, lo, hi)
    }

    /// Whether the cheap bound says the deflection of pressure `p` is
    /// negligible (O(n)).
    pub(super) fn skips_at(&mut self, prob: &FilmProblem<'_>, p: &[f64], wgt: &[f64]) -> bool {
        let (w, qmax, _, _) = self.load_at(prob, p, wgt, true);
        let h0_min = prob.h_m.iter().copied().fold(f64::INFINITY, f64::min);
        !(self.film.variation_bound_m(w, qmax) >= SKIP_RELATIVE_DEFLECTION * h0_min)
    }

    /// The deformed film from `delta` (full compliance, apex-relative) and
    /// the blend s: h_i = h_m,i + s (δ_i − δ_k*) − (h_m,k* − min h_m), k*
    /// the node where h_m + s δ is least (or the held one), so that the
    /// smallest film stays the clearance (the undeformed smallest film).
    /// Sets `h`, `ref_node`, `max_defl`; false if the film is not positive
    /// and finite.
    fn deform(&mut self, h0: &[f64]) -> bool {
        let n = self.film.len();
        let s = self.blend;
        let (mut k, mut best) = (0, f64::INFINITY);
        let mut h0_min = f64::INFINITY;
        for i in 0..n {
            let g = h0[i] + s * self.delta[i];
            if g < best {
                best = g;
                k = i;
            }
            h0_min = h0_min.min(h0[i]);
        }
        if self.hold_ref {
            k = self.ref_node;
            best = h0[k] + s * self.delta[k];
        }
        self.ref_node = k;
        let lift = h0[k] - h0_min;
        let dk = self.delta[k];
        let mut feasible = best.is_finite();
        let mut dmax = 0.0_f64;
        for i in 0..n {
            let d = s * (self.delta[i] - dk) - lift;
            let v = h0[i] + d;
            self.h[i] = v;
            dmax = dmax.max(d.abs());
            feasible &= v > 0.0 && v.is_finite();
        }
        self.max_defl = dmax;
        feasible
    }

    /// Row i of G̃ = G − 1 G_{k*} (k* = `ref_node`): the deflection relative
    /// to the reference node, which the film's slopes follow.
    fn gref_row(&mut self, i: usize) -> &[f64] {
        let n = self.film.len();
        if self.gref_node != self.ref_node {
            self.gref.resize(n * n, 0.0);
            let k = self.ref_node;
            for r in 0..n {
                for j in 0..n {
                    self.gref[r * n + j] = self.film.row(r)[j] - self.film.row(k)[j];
                }
            }
            self.gref_node = k;
        }
        &self.gref[i * n..(i + 1) * n]
    }

    /// Picard refresh: the film from the deflection of pressure `p` (the
    /// asperity part at the last film). Returns true where the coupling is
    /// strong (dense Newton needed): r ≥ 5 % or a film not positive.
    pub(super) fn refresh(&mut self, prob: &FilmProblem<'_>, p: &[f64], wgt: &[f64]) -> bool {
        let n = self.film.len();
        let h0 = prob.h_m;
        let (w, qmax, lo, hi) = self.load_at(prob, p, wgt, true);
        let h0_min = h0.iter().copied().fold(f64::INFINITY, f64::min);
        if !(self.film.variation_bound_m(w, qmax) >= SKIP_RELATIVE_DEFLECTION * h0_min) {
            self.set_rigid(h0, 0.0);
            return false;
        }
        let inv_e = 1.0 / self.film.composite_modulus_pa();
        self.film.apply(&self.q, lo, hi, inv_e, &mut self.delta);
        let mut r = 0.0_f64;
        for i in 0..n {
            r = r.max(self.delta[i].abs() / h0[i]);
        }
        let s = blend(r);
        if s == 0.0 {
            self.set_rigid(h0, r);
            return false;
        }
        self.blend = s;
        self.ratio = r;
        self.skipped = false;
        self.has_film = true;
        let feasible = self.deform(h0);
        !feasible || r >= DENSE_RELATIVE_DEFLECTION || !r.is_finite()
    }

    /// The film at pressure `p` with the asperity pressure at that same
    /// film (implicit: fixed-point iteration, Newton on the asperity-contact
    /// nodes should it contract slowly), compliance s/E' with the blend s
    /// held. Sets `h`, `delta`, `ref_node`, `ratio`, `max_defl`; false if
    /// the film is not positive and finite.
    fn film_at(&mut self, prob: &FilmProblem<'_>, p: &[f64]) -> bool {
        let n = self.film.len();
        let h0 = prob.h_m;
        let p_ref = prob.p_top_pa.min(prob.p_bot_pa);
        let inv_e = 1.0 / self.film.composite_modulus_pa();
        let c = self.blend * inv_e;
        let (mut lo, mut hi) = (n, 0);
        for j in 0..n {
            let q = (p[j] - p_ref).max(0.0);
            self.q[j] = q;
            if q > 0.0 {
                lo = lo.min(j);
                hi = j;
            }
        }
        // work = (1/E') G q_p: the film-pressure deflection.
        self.film.apply(&self.q, lo, hi, inv_e, &mut self.work);
        let h0_min = h0.iter().copied().fold(f64::INFINITY, f64::min);
        let feasible = match self.film.asperity().copied() {
            None => {
                self.delta.copy_from_slice(&self.work);
                self.deform(h0)
            }
            Some(asp) => {
                // x = film(h0, s (work + (1/E') G a(x))).
                if !(self.has_film && self.h.iter().all(|&v| v > 0.0 && v.is_finite())) {
                    self.delta.copy_from_slice(&self.work);
                    self.deform(h0);
                }
                // Fixed-point iteration (it contracts by the asperity
                // stiffness times the compliance, ~1e-2 for engineering
                // surfaces); Newton on the contact nodes should it
                // contract slowly.
                let mut converged = false;
                let mut use_newton = false;
                let mut prev_res = f64::INFINITY;
                for _ in 0..40 {
                    let (mut alo, mut ahi) = (n, 0);
                    self.asp_nodes.clear();
                    self.asp_slope.clear();
                    for j in 0..n {
                        let pt = asp.at(self.h[j].max(0.0));
                        self.q[j] = pt.pressure_pa;
                        if pt.pressure_pa > 0.0 || pt.dpressure_dh != 0.0 {
                            alo = alo.min(j);
                            ahi = j;
                            self.asp_nodes.push(j);
                            self.asp_slope.push(pt.dpressure_dh);
                        }
                    }
                    self.film.apply(&self.q, alo, ahi, inv_e, &mut self.delta);
                    for i in 0..n {
                        self.delta[i] += self.work[i];
                    }
                    // The film this deflection gives, and the residual.
                    self.h_save.copy_from_slice(&self.h);
                    if !self.deform(h0) {
                        // Keep iterating from the new film only if finite.
                        if !self.h.iter().all(|v| v.is_finite()) {
                            return false;
                        }
                    }
                    let mut res_max = 0.0_f64;
                    for i in 0..n {
                        let r = self.h_save[i] - self.h[i];
                        self.work2[i] = r;
                        res_max = res_max.max(r.abs());
                    }
                    if !res_max.is_finite() {
                        return false;
                    }
                    if res_max <= FILM_TOL * h0_min {
                        converged = true;
                        break;
                    }
                    use_newton |= res_max > 0.3 * prev_res;
                    prev_res = res_max;
                    // Newton: (I − C G̃ Q_h) Δx = −R from the old film x,
                    // on the contact nodes A and extended:
                    // Δx = −R + C G̃_{:,A} Q_A Δx_A.
                    let m = self.asp_nodes.len();
                    if use_newton && m > 0 && c > 0.0 {
                        let nodes = std::mem::take(&mut self.asp_nodes);
                        let slope = std::mem::take(&mut self.asp_slope);
                        let mut mat = std::mem::take(&mut self.asp_lu.a);
                        mat.clear();
                        mat.resize(m * m, 0.0);
                        for (bi, &i) in nodes.iter().enumerate() {
                            let row = self.gref_row(i);
                            for (bj, &j) in nodes.iter().enumerate() {
                                mat[bj * m + bi] =
                                    f64::from(u8::from(bi == bj)) - c * row[j] * slope[bj];
                            }
                        }
                        self.asp_lu.a = mat;
                        self.asp_lu.m = m;
                        let ok = self.asp_lu.factor();
                        if ok {
                            let mut ya: Vec<f64> = nodes.iter().map(|&i| -self.work2[i]).collect();
                            self.asp_lu.solve(&mut ya);
                            for (v, &d) in ya.iter_mut().zip(&slope) {
                                *v *= d;
                            }
                            for i in 0..n {
                                let row = self.gref_row(i);
                                let mut acc = 0.0;
                                for (k, &j) in nodes.iter().enumerate() {
                                    acc += row[j] * ya[k];
                                }
                                self.h[i] = self.h_save[i] - self.work2[i] + c * acc;
                            }
                        }
                        self.asp_nodes = nodes;
                        self.asp_slope = slope;
                        if !ok {
                            return false;
                        }
                    }
                    if !self.h.iter().all(|&v| v.is_finite()) {
                        return false;
                    }
                }
                if !converged {
                    return false;
                }
                self.h.iter().all(|&v| v > 0.0 && v.is_finite())
            }
        };
        let mut r = 0.0_f64;
        for i in 0..n {
            r = r.max(self.delta[i].abs() / h0[i]);
        }
        self.ratio = r;
        self.skipped = false;
        self.has_film = true;
        feasible
    }

    /// dh/dp (row-major n × n) at the current film: C G̃ Q_p corrected on
    /// the asperity nodes A, (I − C G̃ Q_h)⁻¹ C G̃ Q_p
    /// = C G̃ Q_p + Z Y with Z = C G̃_{:,A} Q_A and Y = (I − C G̃_AA Q_A)⁻¹
    /// (C G̃ Q_p)_A (the rows A of dh/dp); G̃ the influence matrix relative
    /// to the reference node. Columns j with p_j ≤ p_ref are zero.
    fn film_jacobian(&mut self, prob: &FilmProblem<'_>, p: &[f64]) -> bool {
        let n = self.film.len();
        let p_ref = prob.p_top_pa.min(prob.p_bot_pa);
        let c = self.blend / self.film.composite_modulus_pa();
        let mut hmat = std::mem::take(&mut self.hmat);
        for i in 0..n {
            let row = self.gref_row(i);
            let out = &mut hmat[i * n..(i + 1) * n];
            for j in 0..n {
                out[j] = if p[j] > p_ref { c * row[j] } else { 0.0 };
            }
        }
        self.hmat = hmat;
        self.asp_nodes.clear();
        self.asp_slope.clear();
        let Some(asp) = self.film.asperity().copied() else {
            return true;
        };
        for j in 0..n {
            let d = asp.at(self.h[j]).dpressure_dh;
            if d != 0.0 {
                self.asp_nodes.push(j);
                self.asp_slope.push(d);
            }
        }
        let m = self.asp_nodes.len();
        if m == 0 || c == 0.0 {
            self.asp_nodes.clear();
            return true;
        }
        let nodes = std::mem::take(&mut self.asp_nodes);
        let slope = std::mem::take(&mut self.asp_slope);
        let mut mat = std::mem::take(&mut self.asp_lu.a);
        mat.clear();
        mat.resize(m * m, 0.0);
        // Zᵀ (m × n, column-major): Z_ik = C G̃_{i,A_k} Q_k.
        let mut zt = vec![0.0; m * n];
        for i in 0..n {
            let row = self.gref_row(i);
            for (k, &l) in nodes.iter().enumerate() {
                zt[i * m + k] = c * row[l] * slope[k];
            }
        }
        for (bi, &i) in nodes.iter().enumerate() {
            for bj in 0..m {
                mat[bj * m + bi] = f64::from(u8::from(bi == bj)) - zt[i * m + bj];
            }
        }
        self.asp_lu.a = mat;
        self.asp_lu.m = m;
        self.asp_nodes = nodes;
        self.asp_slope = slope;
        if !self.asp_lu.factor() {
            return false;
        }
        // Y (m × n, column-major) from the rows A of C G̃ Q_p.
        let mut y = vec![0.0; m * n];
        for j in 0..n {
            for (k, &i) in self.asp_nodes.iter().enumerate() {
                y[j * m + k] = self.hmat[i * n + j];
            }
        }
        self.asp_lu.solve_many(&mut y, n);
        // The row-major dh/dp is its transpose column-major: Hᵀ += Yᵀ Zᵀ.
        let ht = MatMut::from_column_major_slice_mut(&mut self.hmat[..n * n], n, n);
        let yt = MatRef::from_column_major_slice(&y, m, n).transpose();
        let ztm = MatRef::from_column_major_slice(&zt, m, n);
        matmul(ht, Accum::Add, yt, ztm, 1.0, Par::Seq);
        self.xs.resize(n, 0.0);
        // Keep Zᵀ for the film shift.
        self.zt = zt;
        true
    }

    /// x = (I − C G̃ Q_h)⁻¹ 1: the film's direct change with the clearance
    /// at fixed pressure (1 without asperity contact), into `xs`
    /// (after `film_jacobian`, whose asperity LU and Zᵀ it uses).
    fn film_shift(&mut self) -> bool {
        let n = self.film.len();
        self.xs.iter_mut().for_each(|v| *v = 1.0);
        let m = self.asp_nodes.len();
        if m == 0 || self.blend == 0.0 {
            return true;
        }
        // x = 1 + Z x_A, (I − Z_AA) x_A = 1_A.
        let mut xa = vec![1.0; m];
        self.asp_lu.solve(&mut xa);
        for i in 0..n {
            let z = &self.zt[i * m..(i + 1) * m];
            self.xs[i] = 1.0 + dot(z, &xa);
        }
        true
    }
}

/// What a dense Newton solve holds fixed: the clearance (the problem as
/// given), or the load, with the clearance an unknown (`Coupling::shift`).
#[derive(Debug, Clone, Copy, PartialEq)]
enum Mode {
    Clearance,
    Load(f64),
}

impl ReynoldsSolver {
    /// ∂F_i/∂h_{i−1}, ∂F_i/∂h_i, ∂F_i/∂h_{i+1} of the last assembly, with
    /// F_i = g_{i−½}(p_i − p_{i−1}) + g_{i+½}(p_i − p_{i+1})
    /// plus (U/2)((ρh)_{i+½} − (ρh)_{i−½}) + V_i ρ_i ∂h/∂t and g ∝ h̄³, and
    /// the row scales d_i = g_{i−½} + g_{i+½}.
    fn film_slopes(&self, prob: &FilmProblem<'_>, h: &[f64], c: &mut Coupling) {
        let u2 = 0.5 * prob.sliding_m_s;
        let p = &self.p;
        for i in 1..self.n - 1 {
            let hm = 0.5 * (h[i - 1] + h[i]);
            let hp = 0.5 * (h[i] + h[i + 1]);
            let km = self.k_half[i - 1];
            let kp = self.k_half[i];
            let rho_m = self.rhoh_half[i - 1] / hm;
            let rho_p = self.rhoh_half[i] / hp;
            let am = 1.5 * km / hm * (p[i] - p[i - 1]);
            let ap = 1.5 * kp / hp * (p[i] - p[i + 1]);
            c.bl[i] = am - 0.5 * u2 * rho_m;
            c.bc[i] = am + ap + 0.5 * u2 * (rho_p - rho_m);
            c.br[i] = ap + 0.5 * u2 * rho_p;
            c.dscale[i] = km + kp;
        }
    }

    /// ½|Φ|² (+ ½((∫p − W)/b)² for a prescribed load) from the residual of
    /// the last assembly, with the row scales `c.dscale` held (so that the
    /// Newton direction descends the merit along the line search).
    fn merit_of_residual(&self, c: &Coupling, p_c: f64, mode: Mode) -> Option<f64> {
        let mut theta = 0.0;
        for i in 1..self.n - 1 {
            let phi = (self.p[i] - p_c).min(self.res[i] / c.dscale[i]);
            theta += phi * phi;
        }
        if let Mode::Load(w) = mode {
            let width = self.x[self.n - 1] - self.x[0];
            let e = (self.integrate(&self.p) - w) / width;
            theta += e * e;
        }
        (0.5 * theta).is_finite().then_some(0.5 * theta)
    }

    /// Film, rheology, Newton assembly and merit at the current pressure and
    /// clearance shift; None if the film is not positive or the merit not
    /// finite. `h0s` receives the undeformed film at the trial clearance.
    fn eval_at(
        &mut self,
        prob: &FilmProblem<'_>,
        c: &mut Coupling,
        h0s: &mut [f64],
        shift: f64,
        p_c: f64,
        mode: Mode,
    ) -> Option<f64> {
        for (v, &h) in h0s.iter_mut().zip(prob.h_m) {
            *v = h + shift;
        }
        let pr = FilmProblem {
            h_m: h0s,
            squeeze_m_s: prob.squeeze_m_s + prob.dsqueeze_dshift_1_s * shift,
            ..*prob
        };
        if !c.film_at(&pr, &self.p) {
            return None;
        }
        self.update_rheology(&pr);
        let h = std::mem::take(&mut c.h);
        self.assemble(&pr, &h, true);
        c.h = h;
        self.merit_of_residual(c, p_c, mode)
    }

    /// Semismooth Newton on the coupled system from the current pressure
    /// (and, for a prescribed load, from the clearance shift `c.shift`),
    /// blend `c.blend` held. Leaves the assembly at the solution and the LU
    /// of the last step in `c.lu` (bordered by the clearance column and the
    /// load row for a prescribed load).
    fn newton_dense(
        &mut self,
        prob: &FilmProblem<'_>,
        c: &mut Coupling,
        p_c: f64,
        scale: f64,
        mode: Mode,
        max_steps: usize,
        steps: &mut usize,
    ) -> Result<(), FilmError> {
        let mut h0s = std::mem::take(&mut c.h0s);
        c.hold_ref = false;
        let r = self.newton_dense_inner(prob, c, &mut h0s, p_c, scale, mode, max_steps, steps);
        c.hold_ref = false;
        c.h0s = h0s;
        r
    }

    #[allow(clippy::too_many_arguments)]
    fn newton_dense_inner(
        &mut self,
        prob: &FilmProblem<'_>,
        c: &mut Coupling,
        h0s: &mut [f64],
        p_c: f64,
        scale: f64,
        mode: Mode,
        max_steps: usize,
        steps: &mut usize,
    ) -> Result<(), FilmError> {
        let n = self.n;
        let p_ref = prob.p_top_pa.min(prob.p_bot_pa);
        let c_given = min_film(prob.h_m);
        let load = matches!(mode, Mode::Load(_));
        let mut shift = if load { c.shift } else { 0.0 };
        self.p[0] = prob.p_top_pa;
        self.p[n - 1] = prob.p_bot_pa;
        // A start whose film is not positive: relax the pressure towards
        // the reference (less deflection) until it is.
        let mut tries = 0;
        while self.eval_at(prob, c, h0s, shift, p_c, mode).is_none() {
            tries += 1;
            if tries > 40 {
                return Err(FilmError::NonFinite);
            }
            for i in 1..n - 1 {
                self.p[i] = p_ref + 0.5 * (self.p[i] - p_ref);
            }
        }
        // The thinnest node of the start is held for this solve.
        c.hold_ref = true;
        let mut prev_step = f64::INFINITY;
        let mut short = 0;
        for _ in 0..max_steps {
            *steps += 1;
            let squeeze_slope = prob.dsqueeze_dshift_1_s;
            let pr = FilmProblem {
                h_m: h0s,
                squeeze_m_s: prob.squeeze_m_s + squeeze_slope * shift,
                ..*prob
            };
            // Jacobian and row scales at the current point.
            let h = std::mem::take(&mut c.h);
            self.film_slopes(&pr, &h, c);
            c.h = h;
            let theta = self
                .merit_of_residual(c, p_c, mode)
                .ok_or(FilmError::NonFinite)?;
            if !c.film_jacobian(&pr, &self.p) || (load && !c.film_shift()) {
                return Err(FilmError::NonFinite);
            }
            // Active set: p = p_c where p − p_c ≤ F/d.
            c.free.clear();
            for i in 0..n {
                c.loc[i] = usize::MAX;
                c.act[i] = false;
                c.dp[i] = 0.0;
            }
            for i in 1..n - 1 {
                if self.p[i] - p_c <= self.res[i] / c.dscale[i] {
                    c.act[i] = true;
                    c.dp[i] = p_c - self.p[i];
                } else {
                    c.loc[i] = c.free.len();
                    c.free.push(i);
                }
            }
            let m = c.free.len();
            let mb = m + usize::from(load);
            // The system is assembled transposed (row i of J is a
            // contiguous combination of three rows of dh/dp, stored as
            // column i) and solved with the transposed LU.
            // J_ij = T_ij + bl_i H_{i−1,j} + bc_i H_ij + br_i H_{i+1,j}.
            let mut rhs = std::mem::take(&mut c.work2);
            rhs.resize(n + 1, 0.0);
            let mut jr = std::mem::take(&mut c.jrow);
            jr.resize(n, 0.0);
            let moved: Vec<usize> = (1..n - 1).filter(|&j| c.act[j] && c.dp[j] != 0.0).collect();
            let mut mat = std::mem::take(&mut c.lu.a);
            mat.clear();
            mat.resize(mb * mb, 0.0);
            {
                let hm = &c.hmat;
                for (fi, &i) in c.free.iter().enumerate() {
                    let (rm, r0, rp) = (
                        &hm[(i - 1) * n..i * n],
                        &hm[i * n..(i + 1) * n],
                        &hm[(i + 1) * n..(i + 2) * n],
                    );
                    let (a, b, d) = (c.bl[i], c.bc[i], c.br[i]);
                    for j in 0..n {
                        jr[j] = a * rm[j] + b * r0[j] + d * rp[j];
                    }
                    jr[i - 1] += self.lower[i];
                    jr[i] += self.diag[i];
                    jr[i + 1] += self.upper[i];
                    let col = &mut mat[fi * mb..fi * mb + m];
                    for (fj, &j) in c.free.iter().enumerate() {
                        col[fj] = jr[j];
                    }
                    let mut r = -self.res[i];
                    for &j in &moved {
                        r -= jr[j] * c.dp[j];
                    }
                    rhs[fi] = r;
                }
            }
            c.jrow = jr;
            if let Mode::Load(w) = mode {
                // Clearance column ∂F/∂c' = B x + V ρ ∂(∂h/∂t)/∂c, x = dh/dc'
                // at fixed pressure (row m of the transposed matrix); load
                // row ∫ dp dx (its column m).
                let x = &c.xs;
                for (fi, &i) in c.free.iter().enumerate() {
                    mat[fi * mb + m] = c.bl[i] * x[i - 1]
                        + c.bc[i] * x[i]
                        + c.br[i] * x[i + 1]
                        + self.wgt[i] * self.rho[i] * squeeze_slope;
                }
                for (fj, &j) in c.free.iter().enumerate() {
                    mat[m * mb + fj] = self.wgt[j];
                }
                let mut r = w - self.integrate(&self.p);
                for &j in &moved {
                    r -= self.wgt[j] * c.dp[j];
                }
                rhs[m] = r;
            }
            c.lu.a = mat;
            c.lu.m = mb;
            if !c.lu.factor() {
                c.work2 = rhs;
                return Err(FilmError::NonFinite);
            }
            c.lu.solve_transposed(&mut rhs[..mb]);
            for (fi, &i) in c.free.iter().enumerate() {
                c.dp[i] = rhs[fi];
            }
            let dshift = if load { rhs[m] } else { 0.0 };
            c.work2 = rhs;
            let pscale = self.p.iter().fold(scale, |a, &b| a.max(b.abs()));
            let c_now = c_given + shift;
            let full = (c.dp.iter().fold(0.0_f64, |a, &b| a.max(b.abs())) / pscale)
                .max(dshift.abs() / c_now);
            // Backtracking line search on the merit, keeping the film and
            // the clearance positive. A step below the tolerance is taken
            // whole (at round-off the merit cannot decrease any further).
            c.p_save.copy_from_slice(&self.p);
            c.h_save.copy_from_slice(&c.h);
            let shift_save = shift;
            let mut t = 1.0;
            let accepted = loop {
                for i in 1..n - 1 {
                    self.p[i] = c.p_save[i] + t * c.dp[i];
                }
                shift = shift_save + t * dshift;
                if c_given + shift > 0.0 {
                    if let Some(th) = self.eval_at(prob, c, h0s, shift, p_c, mode) {
                        if full < NEWTON_TOL || th <= (1.0 - 1e-4 * t) * theta || th == 0.0 {
                            break true;
                        }
                    }
                }
                t *= 0.5;
                if t < 1e-4 {
                    break false;
                }
            };
            if !accepted {
                self.p.copy_from_slice(&c.p_save);
                c.h.copy_from_slice(&c.h_save);
                if load {
                    c.shift = shift_save;
                }
                return Err(FilmError::RheologyNotConverged {
                    iterations: *steps,
                    change: full,
                });
            }
            let step = t * full;
            c.last_step = step;
            // Three heavily damped steps in a row: the start is outside
            // Newton's basin here; let the caller try another way.
            short = if t < 1.0 / 32.0 { short + 1 } else { 0 };
            if short >= 3 {
                return Err(FilmError::RheologyNotConverged {
                    iterations: *steps,
                    change: full,
                });
            }
            if load {
                c.shift = shift;
            }
            if (t == 1.0 && full < NEWTON_TOL)
                || (t == 1.0 && step < NEWTON_FLOOR && step > prev_step / 3.0)
            {
                // Converged (or stagnating at the round-off floor of the LU).
                self.active.copy_from_slice(&c.act);
                return Ok(());
            }
            prev_step = step;
        }
        Err(FilmError::RheologyNotConverged {
            iterations: *steps,
            change: prev_step,
        })
    }

    /// σ = d ln h_min/d ln W of the last load-prescribed solve, from its
    /// bordered LU: [J, ∂F/∂c'; wᵀ, 0] (dp, dc') = (0, dW), and the change
    /// of the film at its thinnest node k, dh_k = x_k dc' + (dh/dp)_k · dp
    /// (the held reference node, whose film is c', may differ from k).
    fn load_slope(&self, c: &mut Coupling) -> f64 {
        let n = self.n;
        let m = c.free.len();
        let mut rhs = std::mem::take(&mut c.work2);
        rhs[..m].iter_mut().for_each(|v| *v = 0.0);
        rhs[m] = 1.0;
        c.lu.solve_transposed(&mut rhs[..m + 1]);
        let dc_dw = rhs[m];
        let (k, h_min) =
            c.h.iter().enumerate().fold(
                (0, f64::INFINITY),
                |a, (i, &v)| if v < a.1 { (i, v) } else { a },
            );
        let row = &c.hmat[k * n..(k + 1) * n];
        let mut dh = c.xs[k] * dc_dw;
        for (fi, &i) in c.free.iter().enumerate() {
            dh += row[i] * rhs[fi];
        }
        c.work2 = rhs;
        dh * c.load_w / h_min
    }

    /// A load-prescribed solve at `w` from the current state (pressure and
    /// `c.shift`); on success sets `c.load_w` and `c.sigma`.
    fn newton_at_load(
        &mut self,
        prob: &FilmProblem<'_>,
        c: &mut Coupling,
        p_c: f64,
        scale: f64,
        w: f64,
        steps: &mut usize,
    ) -> Result<(), FilmError> {
        self.newton_dense(prob, c, p_c, scale, Mode::Load(w), MAX_STAGE_STEPS, steps)?;
        c.load_w = w;
        c.sigma = self.load_slope(c);
        Ok(())
    }

    /// Continuation in the load from a load-prescribed solution (pressure,
    /// `c.shift`, `c.load_w`, `c.sigma`) to the given clearance: the
    /// smallest film h_min(W) of load-prescribed solutions is driven to c,
    /// by Newton steps on ln h_min(ln W) with the slope σ of each solve (at
    /// most ×2 in W) until a load with h_min < c is found, then by
    /// regula falsi (Illinois) inside the bracket; a step whose solve fails
    /// is halved. The clearance is insensitive to the load in the EHL
    /// regime (σ ≈ −0.1), which is what makes a solve at fixed clearance
    /// from far away fail and one at fixed load succeed.
    ///
    /// h_min(W) need not be monotone: with the squeeze rate given, a
    /// growing load flattens a wider contact, whose squeeze film then stands
    /// thicker, and on a coarse grid the smallest film wanders between
    /// nodes. Until a bracket exists the load keeps growing (σ ≥ 0 steps
    /// ×2); if no film as thin as c appears within 10⁴ × the starting load
    /// (or a solve fails for good), the clearance is reported as having no
    /// finite solution (a force balance then opens the film).
    fn load_continuation(
        &mut self,
        prob: &FilmProblem<'_>,
        c: &mut Coupling,
        p_c: f64,
        scale: f64,
        steps: &mut usize,
    ) -> Result<(), FilmError> {
        let c_given = min_film(prob.h_m);
        let target = c_given.ln();
        let u_start = c.load_w.ln();
        // (ln W, ln h_min − ln c) with g > 0 (lo) and g < 0 (hi).
        let (mut lo, mut hi): (Option<(f64, f64)>, Option<(f64, f64)>) = (None, None);
        let mut side = 0i8;
        let max_du = std::f64::consts::LN_2;
        let mut save_p = self.p.clone();
        let mut save_h = c.h.clone();
        let no_solution = |g: f64, steps: usize| FilmError::RheologyNotConverged {
            iterations: steps,
            change: g,
        };
        for _ in 0..60 {
            let u = c.load_w.ln();
            // The smallest film of the load-prescribed solution (its shape
            // does not depend on the reference node, only the label c' of
            // the held node does).
            let h_min = c.h.iter().copied().fold(f64::INFINITY, f64::min);
            let g = h_min.ln() - target;
            if g.abs() < LOAD_CONTINUATION_TOL {
                return Ok(());
            }
            let mut un = match (g > 0.0, hi) {
                (true, None) => {
                    lo = Some((u, g));
                    if u - u_start > 4.0 * std::f64::consts::LN_10 {
                        return Err(no_solution(g, *steps));
                    }
                    if c.sigma < 0.0 && c.sigma.is_finite() {
                        u + (-g / c.sigma).clamp(-max_du, max_du)
                    } else {
                        u + max_du
                    }
                }
                (true, Some(_)) => {
                    if lo.is_none_or(|(l, _)| u > l) {
                        lo = Some((u, g));
                    }
                    if side == 1 {
                        hi = hi.map(|(h, gh)| (h, 0.5 * gh));
                    }
                    side = 1;
                    f64::NAN
                }
                (false, _) => {
                    if hi.is_none_or(|(h, _)| u < h) {
                        hi = Some((u, g));
                    }
                    if side == -1 {
                        lo = lo.map(|(l, gl)| (l, 0.5 * gl));
                    }
                    side = -1;
                    match lo {
                        Some(_) => f64::NAN,
                        None => u - max_du,
                    }
                }
            };
            if un.is_nan() {
                // Regula falsi (Illinois) inside the bracket.
                let ((l, gl), (h, gh)) = (lo.unwrap_or((u, g)), hi.unwrap_or((u, g)));
                if h - l < 1e-12 {
                    return Err(no_solution(g, *steps));
                }
                un = (l * gh - h * gl) / (gh - gl);
                if !(un > l && un < h) {
                    un = 0.5 * (l + h);
                }
            }
            save_p.copy_from_slice(&self.p);
            save_h.copy_from_slice(&c.h);
            let (shift0, w0, s0) = (c.shift, c.load_w, c.sigma);
            let mut ok = false;
            for _ in 0..6 {
                match self.newton_at_load(prob, c, p_c, scale, un.exp(), steps) {
                    Ok(()) => {
                        ok = true;
                        break;
                    }
                    Err(_) => {
                        self.p.copy_from_slice(&save_p);
                        c.h.copy_from_slice(&save_h);
                        c.shift = shift0;
                        c.load_w = w0;
                        c.sigma = s0;
                        un = 0.5 * (u + un);
                    }
                }
            }
            if !ok {
                return Err(no_solution(g, *steps));
            }
        }
        Err(no_solution(f64::NAN, *steps))
    }

    /// The coupled film with the load ∫ p dx = `load` prescribed and the
    /// clearance an unknown (the classical EHL formulation): from the last
    /// solution (or a cold start), Newton on the bordered system, stepping
    /// the load geometrically (at most ×2, halved on failure) to `load`.
    /// Returns the summary (`dload_dshift` = dw/dc of the solution) and the
    /// clearance (its smallest film).
    pub(super) fn solve_load(
        &mut self,
        prob: &FilmProblem<'_>,
        c: &mut Coupling,
        load: f64,
    ) -> Result<(FilmSummary, f64), FilmError> {
        let n = self.n;
        let p_c = prob.p_cav_pa.min(prob.p_top_pa).min(prob.p_bot_pa);
        let scale = prob.p_top_pa.abs().max(prob.p_bot_pa.abs()).max(1.0);
        let c_given = min_film(prob.h_m);
        let mut steps = 0;
        c.blend = 1.0;
        let mut started = false;
        if let Some(c_prev) = c.sol_c.filter(|v| *v > 0.0 && c.sol_w > 0.0) {
            self.p.copy_from_slice(&c.sol_p);
            c.shift = c_prev - c_given;
            c.has_film = false;
            started = self
                .newton_at_load(prob, c, p_c, scale, c.sol_w, &mut steps)
                .is_ok();
        }
        if !started {
            self.cold_start(prob, c, p_c, scale, &mut steps)?;
        }
        let target = load.ln();
        let mut save_p = self.p.clone();
        let mut save_h = c.h.clone();
        for _ in 0..200 {
            let u = c.load_w.ln();
            if (u - target).abs() < 1e-14 {
                break;
            }
            let mut un = u + (target - u).clamp(-std::f64::consts::LN_2, std::f64::consts::LN_2);
            save_p.copy_from_slice(&self.p);
            save_h.copy_from_slice(&c.h);
            let (shift0, w0, s0) = (c.shift, c.load_w, c.sigma);
            let mut ok = false;
            for _ in 0..8 {
                let w = if (un - target).abs() < 1e-14 {
                    load
                } else {
                    un.exp()
                };
                if self
                    .newton_at_load(prob, c, p_c, scale, w, &mut steps)
                    .is_ok()
                {
                    ok = true;
                    break;
                }
                self.p.copy_from_slice(&save_p);
                c.h.copy_from_slice(&save_h);
                c.shift = shift0;
                c.load_w = w0;
                c.sigma = s0;
                un = 0.5 * (u + un);
            }
            if !ok {
                return Err(FilmError::RheologyNotConverged {
                    iterations: steps,
                    change: (u - target).abs(),
                });
            }
        }
        // The clearance (for the squeeze rate) is the film at the held
        // reference node: solve again until that node is the thinnest.
        for _ in 0..4 {
            let h_ref = c.h[c.ref_node];
            if !c.h.iter().any(|&v| v < h_ref * (1.0 - 1e-12)) {
                break;
            }
            self.newton_at_load(prob, c, p_c, scale, load, &mut steps)?;
        }
        if self.p.iter().any(|v| !v.is_finite()) {
            self.have_pressure = false;
            return Err(FilmError::NonFinite);
        }
        self.have_pressure = true;
        let h_min = c.h.iter().copied().fold(f64::INFINITY, f64::min);
        let summary = FilmSummary {
            rheology_iterations: steps,
            elastic_newton_steps: steps,
            rheology_change: c.last_step,
            load_n_per_m: self.integrate(&self.p),
            dload_dshift: c.load_w / (c.sigma * h_min),
            p_max_pa: self.p.iter().copied().fold(f64::NEG_INFINITY, f64::max),
            cavitated_nodes: self.active.iter().filter(|&&a| a).count(),
            deflection_m: c.max_defl,
            ..FilmSummary::default()
        };
        let h = std::mem::take(&mut c.h);
        self.compute_film_fraction(prob, &h, p_c);
        c.h = h;
        c.dh_dc.iter_mut().for_each(|v| *v = 1.0);
        c.keep_solution(&self.p, h_min, summary.load_n_per_m);
        let _ = n;
        Ok((summary, h_min))
    }

    /// A first coupled solution for the load continuation where none is
    /// kept: the weakly coupled (Picard) solve at clearances 2, 4, 8 … × c,
    /// where the deflection is smaller relative to the film, until one
    /// converges; then a load-prescribed solve at its load.
    fn cold_start(
        &mut self,
        prob: &FilmProblem<'_>,
        c: &mut Coupling,
        p_c: f64,
        scale: f64,
        steps: &mut usize,
    ) -> Result<(), FilmError> {
        let n = self.n;
        let c_given = min_film(prob.h_m);
        let mut h0s = vec![0.0; n];
        for k in 1..=20 {
            let shift = c_given * (2.0_f64.powi(k) - 1.0);
            for (v, &h) in h0s.iter_mut().zip(prob.h_m) {
                *v = h + shift;
            }
            let pr = FilmProblem {
                h_m: &h0s,
                squeeze_m_s: prob.squeeze_m_s + prob.dsqueeze_dshift_1_s * shift,
                rheology_iterations: 0,
                ..*prob
            };
            for i in 0..n {
                let t = i as f64 / (n - 1) as f64;
                self.p[i] = prob.p_top_pa + t * (prob.p_bot_pa - prob.p_top_pa);
                self.active[i] = false;
            }
            c.has_film = false;
            let Ok(film) = self.iterate(&pr, Some(&mut *c), p_c, scale, false) else {
                continue;
            };
            c.shift = shift;
            c.blend = 1.0;
            if self
                .newton_at_load(prob, c, p_c, scale, film.load_n_per_m, steps)
                .is_ok()
            {
                return Ok(());
            }
        }
        Err(FilmError::NonFinite)
    }

    /// The coupled film solve by dense Newton (strong coupling): at the
    /// given clearance from the current pressure; should that fail, by load
    /// continuation from the last solution (or from a cold start) to the
    /// clearance, finished at the clearance itself.
    pub(super) fn solve_dense(
        &mut self,
        prob: &FilmProblem<'_>,
        c: &mut Coupling,
        p_c: f64,
        scale: f64,
    ) -> Result<FilmSummary, FilmError> {
        let mut steps = 0;
        let c_given = min_film(prob.h_m);
        let unbounded = |steps: usize| FilmError::RheologyNotConverged {
            iterations: steps,
            change: f64::INFINITY,
        };
        // The blend is held during a Newton solve and updated from the
        // solution (it is 1 wherever this path is taken, r ≥ 5 % ≫ 2ε).
        c.blend = 1.0;
        let mut slope = f64::NAN;
        for _ in 0..4 {
            let direct = self
                .newton_dense(
                    prob,
                    c,
                    p_c,
                    scale,
                    Mode::Clearance,
                    MAX_DIRECT_STEPS,
                    &mut steps,
                )
                .is_ok();
            if direct {
                slope = self.dense_sensitivity(prob, c);
            }
            // The solution must lie on the branch that joins the thick,
            // lightly loaded film, where the load falls as the clearance
            // grows (dw/dc < 0); a solution on the thicker branch beyond the
            // minimum of c(W) is rejected.
            if !(direct && slope < 0.0) {
                let mut started = false;
                if let Some(c_prev) = c.sol_c.filter(|v| *v > 0.0 && c.sol_w > 0.0) {
                    self.p.copy_from_slice(&c.sol_p);
                    c.shift = c_prev - c_given;
                    c.has_film = false;
                    started = self
                        .newton_at_load(prob, c, p_c, scale, c.sol_w, &mut steps)
                        .is_ok();
                }
                if !started {
                    self.cold_start(prob, c, p_c, scale, &mut steps)?;
                }
                self.load_continuation(prob, c, p_c, scale, &mut steps)?;
                self.newton_dense(
                    prob,
                    c,
                    p_c,
                    scale,
                    Mode::Clearance,
                    MAX_NEWTON_STEPS,
                    &mut steps,
                )?;
                slope = self.dense_sensitivity(prob, c);
                if !(slope < 0.0) {
                    return Err(unbounded(steps));
                }
            }
            // Consistency of the held quantities with the solution: the
            // blend, and the reference node (still the thinnest?).
            let s = blend(c.ratio);
            let h_ref = c.h[c.ref_node];
            let hopped = c.h.iter().any(|&v| v < h_ref * (1.0 - 1e-12));
            if (s - c.blend).abs() <= 1e-9 && !hopped {
                break;
            }
            c.blend = s;
        }
        if self.p.iter().any(|v| !v.is_finite()) {
            self.have_pressure = false;
            return Err(FilmError::NonFinite);
        }
        self.have_pressure = true;
        let summary = FilmSummary {
            rheology_iterations: steps,
            elastic_newton_steps: steps,
            rheology_change: c.last_step,
            load_n_per_m: self.integrate(&self.p),
            dload_dshift: slope,
            p_max_pa: self.p.iter().copied().fold(f64::NEG_INFINITY, f64::max),
            cavitated_nodes: self.active.iter().filter(|&&a| a).count(),
            deflection_m: c.max_defl,
            ..FilmSummary::default()
        };
        let h = std::mem::take(&mut c.h);
        self.compute_film_fraction(prob, &h, p_c);
        c.h = h;
        c.keep_solution(&self.p, c_given, summary.load_n_per_m);
        Ok(summary)
    }

    /// dw_h/dc of the coupled system with the LU of the last Newton step
    /// at the clearance (its Jacobian differs from the solution's by the
    /// last, converged, step); sets `c.dh_dc`.
    fn dense_sensitivity(&mut self, prob: &FilmProblem<'_>, c: &mut Coupling) -> f64 {
        let n = self.n;
        // B at the solution (the assembly is there); dh/dp, the asperity
        // block and the LU of the last step (the step was below the
        // tolerance).
        let h = std::mem::take(&mut c.h);
        self.film_slopes(prob, &h, c);
        c.h = h;
        if !c.film_shift() {
            return f64::NAN;
        }
        let x = std::mem::take(&mut c.xs);
        let m = c.free.len();
        let mut rhs = std::mem::take(&mut c.work2);
        for (fi, &i) in c.free.iter().enumerate() {
            rhs[fi] = -(c.bl[i] * x[i - 1]
                + c.bc[i] * x[i]
                + c.br[i] * x[i + 1]
                + self.wgt[i] * self.rho[i] * prob.dsqueeze_dshift_1_s);
        }
        c.lu.solve_transposed(&mut rhs[..m]);
        c.dp.iter_mut().for_each(|v| *v = 0.0);
        for (fi, &i) in c.free.iter().enumerate() {
            c.dp[i] = rhs[fi];
        }
        for k in 0..n {
            let row = &c.hmat[k * n..(k + 1) * n];
            c.dh_dc[k] = x[k] + dot(row, &c.dp);
        }
        c.xs = x;
        c.work2 = rhs;
        self.integrate(&c.dp)
    }

    /// dw_h/dc of the coupled system after a Picard (weak) solve: the
    /// linear system (T + B dh/dp) dp = −∂F/∂c by fixed-point iteration
    /// on the film change x = dh/dc with the last tridiagonal elimination
    /// (it contracts like the Picard iteration itself); sets `c.dh_dc`.
    pub(super) fn coupled_sensitivity(&mut self, prob: &FilmProblem<'_>, c: &mut Coupling) -> f64 {
        let n = self.n;
        let p_ref = prob.p_top_pa.min(prob.p_bot_pa);
        let h = std::mem::take(&mut c.h);
        self.film_slopes(prob, &h, c);
        c.h = h;
        let inv_e = c.blend / c.film.composite_modulus_pa();
        let asp = c.film.asperity().copied();
        let mut x = vec![1.0; n];
        let mut dp = vec![0.0; n];
        let mut rhs = vec![0.0; n];
        let mut load = 0.0;
        for _ in 0..50 {
            for i in 1..n - 1 {
                rhs[i] = -(c.bl[i] * x[i - 1]
                    + c.bc[i] * x[i]
                    + c.br[i] * x[i + 1]
                    + self.wgt[i] * self.rho[i] * prob.dsqueeze_dshift_1_s);
            }
            self.thomas_reuse(&rhs, &mut dp);
            load = self.integrate(&dp);
            // dq = Q_p dp + Q_h x; x_new = 1 + C G dq.
            let (mut lo, mut hi) = (n, 0);
            for j in 0..n {
                let mut dq = if self.p[j] > p_ref { dp[j] } else { 0.0 };
                if let Some(a) = &asp {
                    dq += a.at(c.h[j]).dpressure_dh * x[j];
                }
                c.q[j] = dq;
                if dq != 0.0 {
                    lo = lo.min(j);
                    hi = j;
                }
            }
            let mut diff = 0.0_f64;
            let _ = c.gref_row(0);
            apply_rows(&c.gref, n, &c.q, lo, hi, inv_e, &mut c.work);
            for i in 0..n {
                let v = 1.0 + c.work[i];
                diff = diff.max((v - x[i]).abs());
                x[i] = v;
            }
            if diff < 1e-10 {
                break;
            }
        }
        c.dh_dc.copy_from_slice(&x);
        load
    }

    /// Solves the last eliminated tridiagonal system (same matrix and
    /// active set as the last pressure solve) for `rhs`, zero on the
    /// Dirichlet and cavitated rows.
    fn thomas_reuse(&mut self, rhs: &[f64], out: &mut [f64]) {
        let n = self.n;
        self.dprime[0] = 0.0;
        for i in 1..n {
            self.dprime[i] = if i == n - 1 || self.active[i] {
                0.0
            } else {
                (rhs[i] - self.lower[i] * self.dprime[i - 1]) * self.minv[i]
            };
        }
        out[n - 1] = self.dprime[n - 1];
        for i in (0..n - 1).rev() {
            out[i] = self.dprime[i] - self.cprime[i] * out[i + 1];
        }
    }
}
