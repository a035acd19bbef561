//! Safeguarded Newton iteration for a monotone scalar residual: the radial
//! force balance R(h) = F_applied − w_h(h) − w_a(h) + m' ḧ(h), which rises
//! monotonically with the clearance h (docs/model.md §7).
//!
//! Newton steps are taken while they stay inside the bracket found so far
//! and change h by at most a factor 10; otherwise the bracket is bisected
//! geometrically (h spans orders of magnitude), or expanded ×4 / ÷4 while
//! only one side is known. Once both sides are known, the slope is at
//! least the bracket's secant slope: a slope that understates the
//! residual's (a mass-conserving film's dw/dh holds the rheology, about
//! half the true stiffness of a heavily loaded piezo-viscous film) made
//! the Newton iterates alternate about the root, the residual shrinking
//! by only 2.5 % per step, and the iterations ran out.

/// Outcome of a converged solve.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Root {
    /// The root (m).
    pub h: f64,
    /// Residual evaluations used.
    pub iterations: u32,
}

/// Why a solve failed.
#[derive(Debug, Clone, PartialEq)]
pub enum RootFailure {
    /// The residual evaluation failed.
    Evaluation(String),
    /// No sign change was found between the bounds.
    NoBracket {
        h_lo: f64,
        h_hi: f64,
        r_lo: f64,
        r_hi: f64,
    },
    /// The iteration limit was reached.
    NotConverged { h: f64, residual: f64 },
    /// The bracket shrank to round-off around a jump of the residual.
    Collapsed { h: f64, residual: f64 },
}

/// Largest force-balance residual, relative to the load, with which a
/// step is accepted where the clearance bracket has collapsed (to 1e−9 of
/// the clearance) onto a jump of the film's load: 2 %. The discrete
/// mass-conserving film can have two solutions at one clearance (a starved
/// zone's partition, full or partly filled at a few nodes), so its load
/// is discontinuous there and no clearance balances the ring better; the
/// clearance itself is determined, and the one-sided residual is the
/// jump's share left over. The jumps met on the random campaigns were
/// 1.3 % at most and vanished with a finer face grid (121 nodes). The
/// models first try the step in sub-steps at their own, tight tolerance;
/// a step so accepted is recorded (`Frame::load_jump_fraction`, the
/// summary's `steps_at_load_jump`), and a larger jump stops the run with
/// [`super::error::SolveError::LoadJump`].
pub const LOAD_JUMP_ACCEPT: f64 = 2e-2;

/// Smallest and largest clearances searched (m).
pub const H_MIN_M: f64 = 1e-10;
/// Largest clearance searched (m).
pub const H_MAX_M: f64 = 1e-3;
const MAX_ITER: u32 = 100;

/// Finds h with |R(h)| ≤ `tol`; `eval` returns (R, dR/dh).
pub fn solve_monotone<F>(h0: f64, tol: f64, mut eval: F) -> Result<Root, RootFailure>
where
    F: FnMut(f64) -> Result<(f64, f64), String>,
{
    let mut lo: Option<(f64, f64)> = None;
    let mut hi: Option<(f64, f64)> = None;
    let mut h = h0.clamp(H_MIN_M, H_MAX_M);
    let mut last_r = f64::NAN;
    for it in 1..=MAX_ITER {
        let h_eval = h;
        let (r, dr) = eval(h).map_err(RootFailure::Evaluation)?;
        if !r.is_finite() {
            return Err(RootFailure::Evaluation(format!(
                "non-finite residual at h = {h:e} m"
            )));
        }
        if r.abs() <= tol {
            return Ok(Root { h, iterations: it });
        }
        last_r = r;
        if r < 0.0 {
            lo = Some((h, r));
        } else {
            hi = Some((h, r));
        }
        // The residual rises with h: across a bracket its secant slope is
        // positive, and no smaller than the slope near the root should the
        // given one understate it.
        let secant = match (lo, hi) {
            (Some((l, rl)), Some((u, ru))) if u > l => (ru - rl) / (u - l),
            _ => 0.0,
        };
        let slope = if dr.is_finite() {
            dr.max(secant)
        } else {
            secant
        };
        let newton = if slope > 0.0 && slope.is_finite() {
            Some(h - r / slope)
        } else {
            None
        };
        let inside = |x: f64| {
            x > 0.0
                && lo.is_none_or(|(l, _)| x > l)
                && hi.is_none_or(|(u, _)| x < u)
                && x < 10.0 * h
                && x > 0.1 * h
        };
        h = match (newton, lo, hi) {
            (Some(x), _, _) if inside(x) => x,
            (_, Some((l, _)), Some((u, _))) => (l * u).sqrt(),
            (_, Some(_), None) => 4.0 * h,
            (_, None, Some(_)) => 0.25 * h,
            (_, None, None) => h,
        };
        if let (Some((l, _)), Some((u, _))) = (lo, hi) {
            // The bracket has shrunk to round-off around a point where the
            // residual jumps: report it with the last evaluated point.
            if (u - l) <= 1e-14 * u {
                return Err(RootFailure::Collapsed {
                    h: h_eval,
                    residual: r,
                });
            }
        }
        if !(H_MIN_M..=H_MAX_M).contains(&h) {
            return Err(RootFailure::NoBracket {
                h_lo: lo.map_or(H_MIN_M, |v| v.0),
                h_hi: hi.map_or(H_MAX_M, |v| v.0),
                r_lo: lo.map_or(f64::NAN, |v| v.1),
                r_hi: hi.map_or(f64::NAN, |v| v.1),
            });
        }
    }
    Err(RootFailure::NotConverged {
        h,
        residual: last_r,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// R(h) = k (h − h*) with the slope reported as k/2 (a film's dw/dh
    /// that holds its rheology): plain Newton maps h to 2h* − h and
    /// alternates about the root for ever. With the bracket's secant slope
    /// the iteration must converge to 1e−12 of the load scale in a few
    /// steps.
    #[test]
    fn an_understated_slope_still_converges() {
        let (k, root) = (9.2e10, 4.7118e-7);
        let r = solve_monotone(4.0e-7, 1e-12 * k * root, |h| Ok((k * (h - root), 0.5 * k)))
            .expect("converges");
        assert!((r.h - root).abs() <= 1e-12 * root, "h = {:e}", r.h);
        assert!(r.iterations <= 8, "{} iterations", r.iterations);
    }

    /// A residual that jumps at h* (no root) collapses the bracket there.
    #[test]
    fn a_jump_collapses_the_bracket() {
        let root = 1e-6;
        let out = solve_monotone(3e-7, 0.0, |h| Ok((if h < root { -1.0 } else { 1.0 }, 1e6)));
        match out {
            Err(RootFailure::Collapsed { h, .. }) => assert!((h - root).abs() < 1e-12 * root),
            other => panic!("expected a collapsed bracket, got {other:?}"),
        }
    }
}
