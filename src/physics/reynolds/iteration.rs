//! The rigid-surface film iteration: the piezo-viscous rheology
//! (lagged or converged), the assembly of the finite-volume equations, the
//! cavitation complementarity (active set with the Thomas algorithm), the
//! clearance sensitivity dw/dc and the film fraction past rupture.

use super::*;

impl ReynoldsSolver {
    /// The rheology (and, with elastic surfaces, deflection) iteration from
    /// the current pressure. With `el`, the film is refreshed from the
    /// current pressure before every step (a Picard iteration on δ, which
    /// contracts by about the relative deflection per step); where the
    /// deflection is large, the dense Newton solve of the coupled system
    /// takes over (`elastic` submodule), unless `allow_dense` is false
    /// (then such a film is an error).
    pub(super) fn iterate(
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
            self.wedge_upwind = el.as_deref().map_or(0.0, |c| c.wedge_weight());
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
                self.sens_q_valid = false;
                if self.want_squeeze_sensitivity {
                    summary.dload_dsqueeze = self.squeeze_sensitivity();
                }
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
                c.keep_solution(
                    &self.p,
                    elastic::min_film(prob.h_m),
                    summary.load_n_per_m,
                    &self.wgt,
                );
            }
        }
        Ok(summary)
    }

    pub(super) fn update_rheology(&mut self, prob: &FilmProblem<'_>) {
        if prob.piezo {
            // Below the reference pressure both relations are clamped: one
            // evaluation serves every such node (cavitated zones included).
            let ambient = prob
                .rheology
                .with_slopes_and_log(crate::physics::lubricant::P_REF_PA);
            for i in 0..self.n {
                let (eta, deta, rho, drho, ln_eta) =
                    if self.p[i] <= crate::physics::lubricant::P_REF_PA {
                        ambient
                    } else {
                        prob.rheology.with_slopes_and_log(self.p[i])
                    };
                self.eta[i] = eta;
                self.ln_eta[i] = ln_eta;
                self.deta[i] = deta;
                self.rho[i] = rho;
                self.drho[i] = drho;
            }
        } else {
            let eta = prob.rheology.ambient_viscosity_pa_s();
            let rho = prob.rheology.density_kg_m3(0.0);
            self.eta.iter_mut().for_each(|v| *v = eta);
            self.ln_eta.iter_mut().for_each(|v| *v = 0.0);
            self.rho.iter_mut().for_each(|v| *v = rho);
            self.deta.iter_mut().for_each(|v| *v = 0.0);
            self.drho.iter_mut().for_each(|v| *v = 0.0);
        }
    }

    /// Assembles the linearised problem `J p_new = J p − F(p)` at the current
    /// pressure: the Newton step of the nonlinear (piezo-viscous,
    /// compressible) equations when `newton`, else the Picard step with the
    /// rheology frozen (`J = L`).
    ///
    /// The wedge term's face flux is
    ///
    /// ```text
    /// (ρh)_f = (1 − w) ρ̄_f h̄_f + w (ρh)_up(f),
    /// ```
    ///
    /// up(f) the node the liner's velocity comes from and w the elastic
    /// coupling's compliance blend (`wedge_upwind`): for rigid surfaces
    /// (w = 0) the central, second-order flux of the seed's solver,
    /// exactly; on deforming surfaces first-order upwind. In a heavily
    /// loaded EHL contact the Poiseuille flow vanishes and the equation
    /// reduces to d(ρh)/dx = 0 there; with ρ and h depending on the pressure
    /// (δ), central differences would couple each node only to its
    /// neighbours' neighbours (odd–even decoupling: the coupled Newton
    /// iteration stalls), which the upwind flux removes (Venner & Lubrecht,
    /// *Multilevel Methods in Lubrication*, 2000, §5.3). Upwinding the whole
    /// film, not only its deflection, keeps the flux's truncation error
    /// O(Δx h′), small in the contact, where the film is nearly flat and
    /// the deflection steep.
    pub(super) fn assemble(&mut self, prob: &FilmProblem<'_>, h: &[f64], newton: bool) {
        // The deflection's rate (elastic surfaces) in its own instance, so
        // that the rigid films' loop stays as it was (a per-node branch
        // there cost 6 % of a rigid cycle).
        if self.deformation_rate_1_s() == 0.0 {
            self.assemble_with::<false>(prob, h, newton);
        } else {
            self.assemble_with::<true>(prob, h, newton);
        }
    }

    fn assemble_with<const DEFLECTION_RATE: bool>(
        &mut self,
        prob: &FilmProblem<'_>,
        h: &[f64],
        newton: bool,
    ) {
        let u2 = 0.5 * prob.sliding_m_s;
        for i in 0..self.n - 1 {
            let hm = 0.5 * (h[i] + h[i + 1]);
            let rho = 0.5 * (self.rho[i] + self.rho[i + 1]);
            // The face's fluidity is the logarithmic mean of its nodes'
            // (exact for an exponential piezo-viscosity along a linear
            // pressure; see the module doc of `reynolds`):
            // 1/η_f = sinhc(y)/√(η_i η_{i+1}), y = ½ ln(η_{i+1}/η_i).
            let (eta_l, eta_r) = (self.eta[i], self.eta[i + 1]);
            let dl = self.ln_eta[i + 1] - self.ln_eta[i];
            let (sh, g) = if dl == 0.0 {
                (1.0, 0.0)
            } else {
                log_mean_factors(0.5 * dl)
            };
            let inv_eta = sh / (eta_l * eta_r).sqrt();
            // Conductance of the interval: k / (x_{i+1} − x_i).
            let half_inv_rho = 0.5 / rho;
            let k = rho * hm * hm * hm * (1.0 / 12.0) * inv_eta * self.inv_dxh[i];
            self.k_half[i] = k;
            self.rhoh_half[i] = rho * hm;
            let up = if u2 >= 0.0 { i } else { i + 1 };
            let w = self.wedge_upwind;
            self.couette_half[i] = if w == 0.0 {
                rho * hm
            } else {
                (1.0 - w) * rho * hm + w * self.rho[up] * h[up]
            };
            if newton {
                // d ln(1/η_f)/d ln η_i = −½ (1 + g), d/d ln η_{i+1} = −½ (1 − g),
                // g = coth y − 1/y (→ 1 as η_{i+1}/η_i → ∞: the fluid node's
                // fluidity carries the face).
                self.k_left[i] =
                    k * (self.drho[i] * half_inv_rho - 0.5 * (1.0 + g) * self.deta[i] / eta_l);
                self.k_right[i] = k
                    * (self.drho[i + 1] * half_inv_rho
                        - 0.5 * (1.0 - g) * self.deta[i + 1] / eta_r);
            }
        }
        // ∂(ρh)_f/∂p at the face's left and right node (face f between
        // nodes f and f + 1).
        let w = self.wedge_upwind;
        let dflux = |s: &Self, f: usize| -> (f64, f64) {
            let hm = 0.5 * (h[f] + h[f + 1]);
            let (mut dl, mut dr) = (
                (1.0 - w) * 0.5 * s.drho[f] * hm,
                (1.0 - w) * 0.5 * s.drho[f + 1] * hm,
            );
            if u2 >= 0.0 {
                dl += w * s.drho[f] * h[f];
            } else {
                dr += w * s.drho[f + 1] * h[f + 1];
            }
            (dl, dr)
        };
        for i in 1..self.n - 1 {
            let km = self.k_half[i - 1];
            let kp = self.k_half[i];
            let vol = self.wgt[i];
            // The film's local rate: the clearance's plus the deflection's
            // (`deformation_rate`; 0 for rigid surfaces).
            let squeeze = if !DEFLECTION_RATE {
                prob.squeeze_m_s
            } else {
                prob.squeeze_m_s + self.deformation_rate_at(i, h[i], prob.h_m[i])
            };
            let rhs = -u2 * (self.couette_half[i] - self.couette_half[i - 1])
                - vol * self.rho[i] * squeeze;
            if newton {
                let p = &self.p;
                let (dm_l, dm_r) = dflux(self, i - 1);
                let (dp_l, dp_r) = dflux(self, i);
                let drhs_l = u2 * dm_l;
                let drhs_c = -u2 * (dp_l - dm_r) - vol * self.drho[i] * squeeze;
                let drhs_r = -u2 * dp_r;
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
    pub(super) fn solve_lcp(&mut self, p_c: f64, scale: f64) -> Result<usize, FilmError> {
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
    pub(super) fn thomas_with_active(&mut self, p_c: f64) {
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
    pub(super) fn sensitivity(&mut self, prob: &FilmProblem<'_>, h: &[f64]) -> f64 {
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
    pub(super) fn rupture_film(
        &self,
        h: &[f64],
        g: Option<usize>,
        f: usize,
        c: usize,
        p_c: f64,
    ) -> f64 {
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

    pub(super) fn compute_film_fraction(&mut self, prob: &FilmProblem<'_>, h: &[f64], p_c: f64) {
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
}

/// sinh(y)/y and coth(y) − 1/y, by their series where |y| is small (the
/// first omitted terms, y⁸/9! and y⁷/4725, are below 3e−14 and 3e−11 for
/// |y| < 0.1): the factors of the logarithmic mean of two fluidities
/// L(a, b) = √(ab) sinh(y)/y, y = ½ ln(a/b), and of its slope.
#[inline]
pub(super) fn log_mean_factors(y: f64) -> (f64, f64) {
    let y2 = y * y;
    if y2 < 1e-2 {
        (
            1.0 + y2 * (1.0 / 6.0 + y2 * (1.0 / 120.0 + y2 / 5040.0)),
            y * (1.0 / 3.0 - y2 * (1.0 / 45.0 - y2 * (2.0 / 945.0))),
        )
    } else {
        // (Adjacent viscosities of f64 differ by less than e^710: |y| ≤
        // 355; clamped where sinh would overflow.)
        let y = y.clamp(-300.0, 300.0);
        let e = y.exp();
        let (sinh, cosh) = (0.5 * (e - 1.0 / e), 0.5 * (e + 1.0 / e));
        (sinh / y, cosh / sinh - 1.0 / y)
    }
}

#[cfg(test)]
mod tests {
    use super::log_mean_factors;

    /// The logarithmic mean (a − b)/(ln a − ln b) and its slope in ln a
    /// from the factors, on both sides of the series' switch (|y| = 0.1)
    /// and far out, against the direct formula (relative 1e−12; it loses
    /// about 1e−16/|ln(a/b)| to cancellation, 1e−13 for the closest pair)
    /// and central differences of ln L in ln a (step 1e−6: truncation
    /// ~1e−12, round-off ~1e−10; tolerance 1e−7).
    #[test]
    fn log_mean_factors_give_the_logarithmic_mean() {
        for &(a, b) in &[
            (1.0_f64, 1.001_f64),
            (1.0, 1.15),
            (1.0, 1.25),
            (2.0, 0.3),
            (1e-3, 1e7),
            (5.0, 5e-40),
        ] {
            let y = 0.5 * (a / b).ln();
            let (sh, g) = log_mean_factors(y);
            let l = (a * b).sqrt() * sh;
            let direct = if a == b { a } else { (a - b) / (a / b).ln() };
            assert!(
                (l / direct - 1.0).abs() < 1e-12,
                "L({a}, {b}) = {l} against {direct}"
            );
            // d ln L / d ln a = ½ (1 + g), by central differences in ln a.
            let e = 1e-6;
            let lm = |x: f64| {
                let (aa, y) = (x.exp(), 0.5 * (x - b.ln()));
                ((aa * b).sqrt() * log_mean_factors(y).0).ln()
            };
            let fd = (lm(a.ln() + e) - lm(a.ln() - e)) / (2.0 * e);
            assert!(
                (fd - 0.5 * (1.0 + g)).abs() < 1e-7,
                "slope {} against {fd}",
                0.5 * (1.0 + g)
            );
        }
    }
}
