//! Elastic surfaces in the film solve (elastohydrodynamics): the local
//! deflection δ of ring face and liner, solved together with the
//! piezo-viscous Reynolds equation and Swift–Stieber cavitation.
//!
//! # Equations
//!
//! ```text
//! δ_i = (1/E') Σ_j G_ij q_j ≥ 0    (plane-strain half-spaces, datum at L = b)
//! h_i = c + h_s,i + s δ_i
//! q   = max(p − p_ref, 0) + p_a(h),   p_ref = min(P_top, P_bot)
//! ```
//!
//! with G the influence matrix of the half-space kernel ([`ElasticFilm`],
//! Johnson, *Contact Mechanics*, §2.2): δ is the approach of each surface
//! point to the points a face width b from the load, which move with the
//! bodies. The clearance c is **the rigid-body approach** of the
//! undeformed surfaces (a rigid film's clearance; negative where only the
//! deflection keeps the film open), h_s the face profile, h_m = c + h_s
//! the undeformed film and s ∈ [0, 1] the compliance blend below. So
//! defined, c keeps falling as the load rises, also in a heavily loaded
//! contact whose smallest film hardly changes with the load (docs/model.md
//! §12.3). The deforming pressure q is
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
//! The squeeze term is the film's own local rate, ∂h_i/∂t = ċ + ∂(s δ_i)/∂t:
//! the clearance's (uniform) plus the deflection's, by the same backward
//! difference from the last two committed steps
//! (`reynolds::deformation_rate`). The mass-conserving film keeps the
//! clearance's uniform rate (quasi-static deflection).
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
//! J = ∂F/∂p + (∂F/∂h) (dh/dp),   dh/dp = (I − C G Q_h)⁻¹ C G Q_p,   C = s/E'
//! ```
//!
//! ∂F/∂p the tridiagonal Newton matrix of the rigid solver (piezo-viscous
//! and compressibility slopes included), ∂F/∂h tridiagonal,
//! Q_p = diag(1 if p_j > p_ref), Q_h =
//! diag(dp_a/dh) ≤ 0 (only the asperity-contact nodes: a small dense block).
//! Cavitation is the complementarity p ≥ p_c, F ≥ 0, (p − p_c) F = 0,
//! solved by semismooth Newton on Φ_i = min(p_i − p_c, F_i/d_i) (d_i the
//! larger of the node's Poiseuille conductance and |J_ii|, held along the
//! step, which gives F pressure units and keeps its weight where the
//! Poiseuille flow vanishes in a contact): each step fixes p = p_c where p − p_c ≤ F/d and solves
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
//! clearance 2ᵏ c; the last step is a Newton solve at c itself. A
//! load-prescribed solve's squeeze term at its trial clearance c' is
//! ∂h/∂t + (c' − c) d(∂h/∂t)/dc (exact for the implicit time
//! discretisations, linear in c). The continuation towards a clearance
//! instead holds the film's own rate fixed as a function of the film (its
//! squeeze slope is the deflection's rate coefficient a, which makes up for
//! the deflection d = h − h_m − (c' − c) falling with the shift): c' then
//! only re-splits the film into approach and deflection, and at c' = c the
//! family is the problem itself. With the physical slope (1.5/Δt, 4e5 1/s
//! in a sub-step) a trial clearance a micrometre away saw 0.4 m/s of
//! squeeze, a film unlike the one sought, and the path failed where the
//! solution exists. Only solutions with
//! dw/dc < 0 are returned at a fixed clearance, w the station's whole load
//! w_h + w_a (in full contact the asperities carry most of it, and as they
//! unload with a growing clearance the hydrodynamic share w_h may grow:
//! judged on w_h alone, such films were refused at every clearance below
//! a high spot's collapsed film, and the ring's balance had nowhere to
//! go): with the squeeze rate tied
//! to the clearance the load can pass through a maximum as the contact
//! widens (its squeeze film then stands thicker), beyond which a load has
//! a solution only at a larger clearance, on a branch where dw/dc > 0; a
//! clearance-driven force balance cannot use that branch, a
//! load-prescribed solve can. Over a cycle that branch was mostly an
//! artefact of a squeeze term that counted the whole approach rate ċ as a
//! thinning film; with the deflection's rate in it (`deformation_rate`)
//! the film's own rate is what the squeeze sees.
//!
//! The wedge term's face flux is upwinded with the weight of the
//! compliance blend (`ReynoldsSolver::assemble`): central differences,
//! the rigid solver's exactly, where the film is rigid; first-order
//! upwind on deforming surfaces, where central differences would decouple
//! neighbouring nodes in a contact without Poiseuille flow and stall the
//! Newton iteration (Venner & Lubrecht, §5.3).
//!
//! # Sensitivity
//!
//! dw_h/dc of the coupled system: J dp = −∂F/∂c with the film's own change
//! dh/dc = (I − C G Q_h)⁻¹ 1 + (dh/dp) dp (dense: the LU of the last,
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
use crate::physics::elastic_film::{dot, ElasticFilm};
use dense_lu::DenseLu;
use faer::linalg::matmul::matmul;
use faer::{Accum, MatMut, MatRef, Par};

mod continuation;
pub(super) mod dense_lu;
mod film;
mod newton;
mod sensitivity;

/// Relative film change below which the coupling is skipped (see the
/// module doc).
pub(super) const SKIP_RELATIVE_DEFLECTION: f64 = 1e-3;
/// Largest relative deflection for which a lagged solve advances the
/// Picard iteration by one step only (it contracts by about 1–3× this per
/// outer iteration); above it a lagged solve converges the deflection.
pub(super) const LAGGED_RELATIVE_DEFLECTION: f64 = 5e-2;
/// Relative deflection from which the coupled system is solved by dense
/// Newton (the Picard iteration contracts by ≳ 0.3 per step there).
pub(super) const DENSE_RELATIVE_DEFLECTION: f64 = 0.15;
/// Newton steps of a dense solve at the clearance from the current
/// pressure before the load continuation takes over.
const MAX_DIRECT_STEPS: usize = 15;
/// Newton steps of the final dense solve at the clearance.
const MAX_NEWTON_STEPS: usize = 60;
/// Newton steps per load step of the continuation before it is shortened.
const MAX_STAGE_STEPS: usize = 25;
/// The load continuation ends once the trial clearance c' is this close to
/// the clearance in the load's terms, |c' − c| ≤ tol · |dc'/d ln W| (the
/// load within about 1e−4 of the one at c); a Newton solve at the
/// clearance itself finishes (with the rigid-body approach as the
/// clearance, dw/dc is moderate, so that Newton step starts well inside
/// its basin).
const LOAD_CONTINUATION_TOL: f64 = 1e-4;
/// Convergence of the dense Newton iteration: the last full step, relative
/// to the pressure scale.
const NEWTON_TOL: f64 = 1e-10;
/// Round-off floor: a step below this that no longer shrinks by 3× ends
/// the iteration (the LU of an ill-conditioned EHL Jacobian stops there).
const NEWTON_FLOOR: f64 = 1e-8;
/// Tolerance of the implicit asperity film (relative to the smallest film).
const FILM_TOL: f64 = 1e-12;

/// Smallest local coupling `C G_jj |dp_a/dh|_j` (−) of a node's asperity
/// stiffness with its own deflection for the node to join the asperity
/// block of the film's Newton solves (`film_at`, `film_jacobian`). The
/// Greenwood–Tripp pressure falls like a Gaussian tail with λ, so nodes
/// far from the contact (roughly λ above 5.5, by an estimate for
/// engineering surfaces) add nothing to the block but its cost (m³ for its
/// LU). A node left out still has its asperity pressure in the deflection
/// (every node's pressure is applied); only the linearisation drops it:
/// its diagonal entry of C G Q_h is below 1e-9, below the Newton
/// tolerances, which test the residual itself. Measured: 12 % off the slowest rigid campaign case
/// (its face in contact nearly all across), no change on the fired 4000
/// rpm preset's distorted runs, the same summaries to the printed digits.
const ASPERITY_BLOCK_MIN: f64 = 1e-9;

/// The smallest film (m): the clearance, kept by the deflection.
pub(super) fn min_film(h: &[f64]) -> f64 {
    h.iter().copied().fold(f64::INFINITY, f64::min)
}

/// Smoothstep blend of the compliance: 0 for r ≤ ε, 1 for r ≥ 2ε.
fn blend(r: f64) -> f64 {
    let t = ((r - SKIP_RELATIVE_DEFLECTION) / SKIP_RELATIVE_DEFLECTION).clamp(0.0, 1.0);
    t * t * (3.0 - 2.0 * t)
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
    /// Full-compliance deflection δ_i of the last refresh (m).
    delta: Vec<f64>,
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
    /// The asperity nodes of the last `film_jacobian` (its Zᵀ's columns):
    /// `film_at` rebuilds `asp_nodes` at each film, so after a Newton step
    /// they may differ, and `film_shift` must then not combine the two.
    jac_nodes: Vec<usize>,
    dp: Vec<f64>,
    p_save: Vec<f64>,
    h_save: Vec<f64>,
    /// The contact film: the mean planes' separation c + h_s + s δ (m),
    /// negative where the surfaces' asperities interpenetrate (λ < 0); the
    /// asperity pressure's argument. `h`, the Reynolds film, equals it
    /// above 2 h_f and is floored (C¹) at h_f = `FILM_FLOOR_SIGMA` σ below
    /// (`floored`).
    hc: Vec<f64>,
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
    /// The asperity load ∫ p_a(h_c) dx of that solution (N/m).
    sol_wa: f64,
    /// Whether a load-prescribed solve prescribes the whole load
    /// ∫ (p + p_a(h_c)) dx (`Mode::Load` then holds it) instead of the
    /// hydrodynamic ∫ p dx alone.
    whole_load: bool,
}

/// The Reynolds film's floor as a fraction of σ: the film equation sees
/// h = h_c above 2 h_f, and below it h = h_f + h_f e^((h_c − 2h_f)/h_f), a
/// C¹ floor at h_f (value and slope continuous at 2 h_f, the slope falling
/// to 0 as the contact film h_c, the mean planes' separation, falls below
/// zero), so that the film equation stays defined while the asperities, at
/// h_c, carry the load past λ = 0. Films thicker than 2 h_f (0.1 σ) are
/// the contact film itself, exactly.
pub(super) const FILM_FLOOR_SIGMA: f64 = 0.05;

/// The floored Reynolds film of contact film `hc` with floor `hf` (m) and
/// its slope dh/dh_c; no floor (hf = 0): the contact film itself.
#[inline]
pub(super) fn floored(hc: f64, hf: f64) -> (f64, f64) {
    if hf <= 0.0 || hc >= 2.0 * hf {
        return (hc, 1.0);
    }
    let e = ((hc - 2.0 * hf) / hf).exp();
    (hf * (1.0 + e), e)
}

/// What a dense Newton solve holds fixed: the clearance (the problem as
/// given), or the load, with the clearance an unknown (`Coupling::shift`):
/// the hydrodynamic load ∫ p dx, or with `Coupling::whole_load` the
/// hydrodynamic and asperity load together.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) enum Mode {
    Clearance,
    Load(f64),
}

#[cfg(test)]
mod tests {
    use super::floored;

    /// The Reynolds film's floor: the contact film itself from 2 h_f up
    /// (bit for bit), C¹ at 2 h_f, above h_f and tending to it (with a
    /// vanishing slope) as the contact film falls far below zero.
    #[test]
    fn the_film_floor_is_c1_and_exact_above_twice_the_floor() {
        let hf = 2e-8;
        for k in 0..100 {
            let hc = 2.0 * hf * (1.0 + 0.37 * k as f64);
            assert_eq!(floored(hc, hf), (hc, 1.0));
        }
        let (below, above) = (floored(2.0 * hf * (1.0 - 1e-12), hf), floored(2.0 * hf, hf));
        assert!((below.0 - above.0).abs() < 1e-9 * hf);
        assert!((below.1 - above.1).abs() < 1e-9);
        let mut last = floored(2.0 * hf, hf).0;
        for k in 1..400 {
            let hc = 2.0 * hf - 1e-9 * k as f64;
            let (h, s) = floored(hc, hf);
            assert!(h > hf && h < last && s > 0.0 && s < 1.0, "at {hc}");
            // Its slope is the derivative of its value.
            let e = 1e-14;
            let fd = (floored(hc + e, hf).0 - floored(hc - e, hf).0) / (2.0 * e);
            assert!((fd - s).abs() < 1e-5, "slope {s} against {fd}");
            last = h;
        }
        assert!(floored(-1e-6, hf).0 - hf < 1e-20);
        // No asperity model, no floor.
        assert_eq!(floored(-1e-7, 0.0), (-1e-7, 1.0));
    }
}
