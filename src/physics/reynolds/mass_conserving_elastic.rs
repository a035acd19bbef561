//! The mass-conserving film (`mass_conserving`) on elastic surfaces
//! (docs/model.md §12.3 and §12.5).
//!
//! # Equations
//!
//! The Elrod–Adams equations of `mass_conserving` on the deformed film of
//! the `elastic` submodule,
//!
//! ```text
//! h_i = h_m,i + s (δ_i − δ_k) − (h_m,k − min h_m),   δ = (1/E') G q(p),
//! ```
//!
//! q the film pressure above the lower edge pressure plus the asperity
//! pressure. As in the Swift–Stieber coupling the deflection is
//! quasi-static: the storage term uses h⁰ = h − Δt ∂h/∂t with the uniform
//! ∂h/∂t of the clearance, so the oil balance of every step still closes
//! to round-off (the rate of change of δ relative to the thinnest node is
//! neglected, as there).
//!
//! # Solution
//!
//! A fixed point on the film: solve the mass-conserving film on the
//! current film, deform it by the new pressure, and repeat, accelerated by
//! Anderson mixing (depth 5; plain Picard steps halved down to 1/64 should
//! the change grow) until the film moves by less than 1e−11 of the
//! smallest film (or by less than 1e−7 and no longer halving: the floor
//! the inner rheology tolerance sets). Where the deflection is large
//! (r ≥ 0.15, the strongly coupled EHL regime) or the iteration from the
//! rigid film fails, it starts instead from the Swift–Stieber elastic
//! film (dense Newton and load continuation, `elastic`), solved with the
//! mass-conserving film's cavity pressure: where the film is full the two
//! agree, so the fixed point starts next to its answer. (So does a solve
//! whose rigid film has no finite pressure: between rigid surfaces past
//! its largest load, where the deflection matters most.) Past what either
//! reaches (where the rigid-surface piezo-viscous solves inside the
//! iteration have no finite solution) the solve reports that it did not
//! converge
//! (`FilmError::RheologyNotConverged`, which a force balance reads as
//! "this clearance carries more than the film can"). Where the deflection
//! is negligible (the coupling's own test, r < 1e−3 of the film) the rigid
//! solution is returned bit for bit.
//!
//! The load's slope dw/dc is the mass-conserving solve's on the deformed
//! film, without the deflection's own response (it overstates the
//! stiffness by O(r); a force balance converges on the load, not on the
//! slope).

use super::elastic::dense_lu::DenseLu;
use super::{FilmError, FilmProblem, FilmSummary, MassConserving, ReynoldsSolver};
use crate::physics::elastic_film::dot;

/// Film fixed-point iterations of one shape iteration.
const MAX_FILM_ITERATIONS: usize = 300;
/// Secant iterations on the smallest film (the outer level of the fixed
/// point).
const MAX_OUTER_ITERATIONS: usize = 30;
/// Convergence: the film moves by less than this fraction of the smallest
/// film.
const FILM_TOL: f64 = 1e-11;
/// Round-off floor of the fixed point (the mass-conserving solve's
/// rheology converges to 1e−9 of the pressure scale): below this a change
/// that has not halved in `FLOOR_STEPS` steps ends the iteration.
const FILM_FLOOR: f64 = 1e-7;
const FLOOR_STEPS: usize = 6;
/// Smallest mixing of the film's fixed point.
const MIN_MIXING: f64 = 1.0 / 64.0;
/// Depth of the Anderson acceleration (past steps kept).
const ANDERSON_DEPTH: usize = 5;

/// Anderson acceleration of the fixed point x = g(x) (type II, Walker and
/// Ni 2011, SIAM J. Numer. Anal. 49:1715): from the residuals f = g(x) − x
/// of the last few steps, the combination that least-squares cancels the
/// residual, mixed by β. Should the residual grow, the history is dropped
/// and β halved (down to 1/64): plain under-relaxed Picard steps.
struct Anderson {
    beta: f64,
    last_change: f64,
    x_prev: Vec<f64>,
    f_prev: Vec<f64>,
    f: Vec<f64>,
    dx: Vec<Vec<f64>>,
    df: Vec<Vec<f64>>,
    /// The factorisation of the least-squares normal equations.
    lu: DenseLu,
}

impl Anderson {
    fn new(n: usize) -> Self {
        Self {
            beta: 1.0,
            last_change: f64::INFINITY,
            x_prev: vec![0.0; n],
            f_prev: vec![0.0; n],
            f: vec![0.0; n],
            dx: Vec::new(),
            df: Vec::new(),
            lu: DenseLu::default(),
        }
    }

    /// Moves `x` towards the fixed point given g(x) = `g`; `change` is the
    /// size of the residual.
    fn step(&mut self, x: &mut [f64], g: &[f64], change: f64) {
        for ((f, &gi), &xi) in self.f.iter_mut().zip(g).zip(x.iter()) {
            *f = gi - xi;
        }
        if change > self.last_change {
            self.beta = (0.5 * self.beta).max(MIN_MIXING);
            self.dx.clear();
            self.df.clear();
        } else if self.last_change.is_finite() {
            if self.dx.len() == ANDERSON_DEPTH {
                self.dx.remove(0);
                self.df.remove(0);
            }
            self.dx
                .push(x.iter().zip(&self.x_prev).map(|(a, b)| a - b).collect());
            self.df.push(
                self.f
                    .iter()
                    .zip(&self.f_prev)
                    .map(|(a, b)| a - b)
                    .collect(),
            );
        }
        self.last_change = change;
        self.x_prev.copy_from_slice(x);
        self.f_prev.copy_from_slice(&self.f);
        let gamma = least_squares(&self.df, &self.f, &mut self.lu);
        for i in 0..x.len() {
            let mut v = x[i] + self.beta * self.f[i];
            for (k, &gk) in gamma.iter().enumerate() {
                v -= gk * (self.dx[k][i] + self.beta * self.df[k][i]);
            }
            // Keep the film positive: at most halve a node's film.
            x[i] = v.max(0.5 * x[i]);
        }
    }
}

/// γ minimising |f − Σ_k γ_k df_k| (normal equations, slightly
/// regularised, factorised by `lu`; empty without history or if singular).
fn least_squares(df: &[Vec<f64>], f: &[f64], lu: &mut DenseLu) -> Vec<f64> {
    let m = df.len();
    if m == 0 {
        return Vec::new();
    }
    lu.m = m;
    lu.a.clear();
    lu.a.resize(m * m, 0.0);
    for j in 0..m {
        for i in 0..m {
            lu.a[j * m + i] = dot(&df[i], &df[j]);
        }
        lu.a[j * m + j] *= 1.0 + 1e-10;
    }
    if !lu.factor() {
        return Vec::new();
    }
    let mut g: Vec<f64> = df.iter().map(|d| dot(d, f)).collect();
    lu.solve(&mut g);
    if g.iter().all(|v| v.is_finite()) {
        g
    } else {
        Vec::new()
    }
}

impl ReynoldsSolver {
    /// The mass-conserving film on elastic surfaces (see the module doc);
    /// `prob.h_m` is the undeformed film. Requires the elastic coupling.
    pub(super) fn solve_mass_conserving_elastic(
        &mut self,
        prob: &FilmProblem<'_>,
        mc: &mut MassConserving,
    ) -> Result<FilmSummary, FilmError> {
        // The rigid film first. Where it has no finite pressure (a film
        // between rigid surfaces past its largest load: the loads that
        // need the deflection most), or no film at all (the rigid-body
        // approach closes it: only the deflection opens it), straight to
        // the elastic start below.
        let closed = prob.h_m.iter().any(|&h| h <= 0.0);
        let rigid = if closed {
            None
        } else {
            match self.solve_mass_conserving(prob, mc) {
                Ok(first) => {
                    let (skipped, ratio) = self.refresh_film(prob)?;
                    if skipped {
                        return Ok(first);
                    }
                    Some((first, ratio))
                }
                Err(e) if e.is_unbounded_pressure() => None,
                Err(e) => return Err(e),
            }
        };
        let mut film = std::mem::take(&mut mc.film_m);
        film.clear();
        film.extend_from_slice(prob.h_m);
        let mut r = Err(FilmError::NonFinite);
        if let Some((first, ratio)) = rigid {
            if ratio < super::elastic::DENSE_RELATIVE_DEFLECTION {
                r = self.film_fixed_point(prob, mc, &mut film, first);
            }
        }
        if r.is_err() {
            // Strongly coupled, or the fixed point from the rigid film
            // failed: start it from the Swift–Stieber elastic film (dense
            // Newton, load continuation) with the mass-conserving film's
            // cavity pressure, which is the answer wherever the film is
            // full.
            let ss = FilmProblem {
                p_cav_pa: prob.p_top_pa.min(prob.p_bot_pa),
                ..*prob
            };
            r = self.solve_from_current(&ss).and_then(|_| {
                film.clear();
                film.extend_from_slice(self.deformed_film_m().unwrap_or(prob.h_m));
                self.set_wedge_from_coupling();
                let start = self.solve_mass_conserving(
                    &FilmProblem {
                        h_m: &film,
                        ..*prob
                    },
                    mc,
                )?;
                self.refresh_film(prob)?;
                self.film_fixed_point(prob, mc, &mut film, start)
            });
        }
        mc.film_m = film;
        r
    }

    /// The wedge flux's upwind weight of the deformed film: the coupling's
    /// compliance blend, as in the Swift–Stieber coupling (`assemble`), so
    /// that where the film is full both solve the same equations.
    fn set_wedge_from_coupling(&mut self) {
        self.wedge_upwind = self.elastic.as_ref().map_or(0.0, |c| c.wedge_weight());
    }

    /// Deforms the undeformed film of `prob` by the current pressure;
    /// (whether the deflection is negligible, its size relative to the
    /// film).
    fn refresh_film(&mut self, prob: &FilmProblem<'_>) -> Result<(bool, f64), FilmError> {
        let c = self.elastic.as_mut().ok_or(FilmError::NonFinite)?;
        c.refresh(prob, &self.p, &self.wgt);
        Ok((c.skipped(), c.ratio()))
    }

    /// The fixed point film = deform(p(film)) from `film`, whose pressure
    /// (summary `sum`) is in the solver and its deformation in the
    /// coupling.
    ///
    /// The clearance is the rigid-body approach, so the deformed film
    /// carries a uniform part of the deflection: a film thicker everywhere
    /// carries less load and deflects less, a mode the plain iteration
    /// resolves poorly on a heavily loaded film. So the fixed point is
    /// solved in two levels. Inside, at a given smallest film m, the mapped
    /// film is shifted uniformly so that its smallest value is m (the shape
    /// iteration, which contracts well); outside, m is found by the secant
    /// method so that the shift vanishes, φ(m) = min deform(p) − m = 0 (φ
    /// falls as m grows: a thicker film carries less and deflects less).
    fn film_fixed_point(
        &mut self,
        prob: &FilmProblem<'_>,
        mc: &mut MassConserving,
        film: &mut [f64],
        mut sum: FilmSummary,
    ) -> Result<FilmSummary, FilmError> {
        let mut iterations = sum.rheology_iterations;
        let mut m = super::elastic::min_film(film);
        // (m, φ) of the last two outer iterations.
        let mut prev: Option<(f64, f64)> = None;
        for _ in 0..MAX_OUTER_ITERATIONS {
            sum = self.film_shape_fixed_point(prob, mc, film, sum, m, &mut iterations)?;
            let c = self.elastic.as_ref().ok_or(FilmError::NonFinite)?;
            if c.skipped() {
                // The deflection became negligible: the rigid film.
                self.wedge_upwind = 0.0;
                return self.solve_mass_conserving(prob, mc);
            }
            let h_min = super::elastic::min_film(&c.h);
            let phi = h_min - m;
            if phi.abs() <= FILM_TOL * h_min.max(m) * 10.0 || phi.abs() <= 1e-16 {
                sum.deflection_m = c.max_deflection_m();
                sum.rheology_iterations = iterations;
                return Ok(sum);
            }
            let m_new = match prev {
                Some((m0, p0)) if (phi - p0).abs() > 0.0 && (m - m0).abs() > 0.0 => {
                    let slope = (phi - p0) / (m - m0);
                    if slope < 0.0 {
                        m - phi / slope
                    } else {
                        m + 0.5 * phi
                    }
                }
                // First step: the fixed-point step, halved.
                _ => m + 0.5 * phi,
            };
            prev = Some((m, phi));
            // A positive film, at most a factor 4 from the last.
            m = m_new.clamp(0.25 * m, 4.0 * m);
        }
        Err(FilmError::RheologyNotConverged {
            iterations,
            change: f64::NAN,
        })
    }

    /// The shape iteration of `film_fixed_point` at the smallest film
    /// `m`: film = deform(p(film)) shifted so that its smallest value is m,
    /// accelerated by Anderson mixing, until the film moves by less than
    /// `FILM_TOL` of m (or by less than `FILM_FLOOR` and no longer halving).
    fn film_shape_fixed_point(
        &mut self,
        prob: &FilmProblem<'_>,
        mc: &mut MassConserving,
        film: &mut [f64],
        mut sum: FilmSummary,
        m: f64,
        iterations: &mut usize,
    ) -> Result<FilmSummary, FilmError> {
        let mut anderson = Anderson::new(film.len());
        let (mut best, mut since_best) = (f64::INFINITY, 0);
        let mut change = f64::INFINITY;
        let mut g = std::mem::take(&mut mc.work_m);
        let mut steps = 0;
        let out = loop {
            steps += 1;
            if steps > MAX_FILM_ITERATIONS {
                break Err(FilmError::RheologyNotConverged {
                    iterations: *iterations,
                    change,
                });
            }
            let c = self.elastic.as_ref().ok_or(FilmError::NonFinite)?;
            if c.skipped() {
                break Ok(sum);
            }
            let lift = m - super::elastic::min_film(&c.h);
            g.clear();
            g.extend(c.h.iter().map(|v| v + lift));
            change = film
                .iter()
                .zip(&g)
                .map(|(a, b)| (a - b).abs())
                .fold(0.0, f64::max)
                / m;
            if !change.is_finite() {
                break Err(FilmError::NonFinite);
            }
            if change < 0.5 * best {
                best = change;
                since_best = 0;
            } else {
                since_best += 1;
            }
            if change < FILM_TOL || (change < FILM_FLOOR && since_best >= FLOOR_STEPS) {
                break Ok(sum);
            }
            anderson.step(film, &g, change);
            self.set_wedge_from_coupling();
            sum = match self.solve_mass_conserving(&FilmProblem { h_m: film, ..*prob }, mc) {
                Ok(s) => s,
                Err(e) => break Err(e),
            };
            *iterations += sum.rheology_iterations.max(1);
            if let Err(e) = self.refresh_film(prob) {
                break Err(e);
            }
        };
        mc.work_m = g;
        out
    }
}
