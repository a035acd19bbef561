//! The dense Newton iteration on the coupled film (semismooth
//! complementarity for cavitation, line search) at a given clearance or
//! load.

use super::*;

impl ReynoldsSolver {
    /// ∂F_i/∂h_{i−1}, ∂F_i/∂h_i, ∂F_i/∂h_{i+1} of the last assembly, with
    /// F_i = g_{i−½}(p_i − p_{i−1}) + g_{i+½}(p_i − p_{i+1})
    /// plus (U/2)((ρh)_{i+½} − (ρh)_{i−½}) + V_i ρ_i ∂h/∂t, g ∝ h̄³ and the
    /// wedge flux (ρh)_f = (1 − w) ρ̄ h̄ + w (ρh)_up(f) of `assemble`, and
    /// the row scales d_i = g_{i−½} + g_{i+½}.
    pub(super) fn film_slopes(&self, prob: &FilmProblem<'_>, h: &[f64], c: &mut Coupling) {
        let u2 = 0.5 * prob.sliding_m_s;
        let p = &self.p;
        let w = self.wedge_upwind;
        let a_def = self.deformation_rate_1_s();
        for i in 1..self.n - 1 {
            let hm = 0.5 * (h[i - 1] + h[i]);
            let hp = 0.5 * (h[i] + h[i + 1]);
            let km = self.k_half[i - 1];
            let kp = self.k_half[i];
            let rho_m = self.rhoh_half[i - 1] / hm;
            let rho_p = self.rhoh_half[i] / hp;
            let am = 1.5 * km / hm * (p[i] - p[i - 1]);
            let ap = 1.5 * kp / hp * (p[i] - p[i + 1]);
            let (rl, r0, rr) = (self.rho[i - 1], self.rho[i], self.rho[i + 1]);
            // Central part, weight 1 − w.
            c.bl[i] = am - (1.0 - w) * 0.5 * u2 * rho_m;
            c.bc[i] = am + ap + (1.0 - w) * 0.5 * u2 * (rho_p - rho_m);
            c.br[i] = ap + (1.0 - w) * 0.5 * u2 * rho_p;
            // Upwind part, weight w.
            if u2 >= 0.0 {
                c.bl[i] -= w * u2 * rl;
                c.bc[i] += w * u2 * r0;
            } else {
                c.bc[i] -= w * u2 * r0;
                c.br[i] += w * u2 * rr;
            }
            c.dscale[i] = km + kp;
            // The deflection's rate in the squeeze term (`deformation_rate`).
            c.bc[i] += self.wgt[i] * r0 * a_def;
        }
        // The slopes are the Reynolds film's; the Newton system moves the
        // contact film (dh/dp, dh/dc are its): the floor's slope between.
        let hf = c.floor_m();
        if hf > 0.0 {
            let s = |j: usize| floored(c.hc[j], hf).1;
            for i in 1..self.n - 1 {
                c.bl[i] *= s(i - 1);
                c.bc[i] *= s(i);
                c.br[i] *= s(i + 1);
            }
        }
    }

    /// ½|Φ|² (+ ½((∫p − W)/b)² for a prescribed load) from the residual of
    /// the last assembly, with the row scales `c.dscale` held (so that the
    /// Newton direction descends the merit along the line search).
    pub(super) fn merit_of_residual(&self, c: &Coupling, p_c: f64, mode: Mode) -> Option<f64> {
        let mut theta = 0.0;
        for i in 1..self.n - 1 {
            let phi = (self.p[i] - p_c).min(self.res[i] / c.dscale[i]);
            theta += phi * phi;
        }
        if let Mode::Load(w) = mode {
            let width = self.x[self.n - 1] - self.x[0];
            let e = (c.prescribed_load(self.integrate(&self.p), &self.wgt) - w) / width;
            theta += e * e;
        }
        (0.5 * theta).is_finite().then_some(0.5 * theta)
    }

    /// Film, rheology, Newton assembly and merit at the current pressure and
    /// clearance shift; None if the film is not positive or the merit not
    /// finite. `h0s` receives the undeformed film at the trial clearance.
    pub(super) fn eval_at(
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
        self.wedge_upwind = c.wedge_weight();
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
    pub(super) fn newton_dense(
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
        let r = self.newton_dense_inner(prob, c, &mut h0s, p_c, scale, mode, max_steps, steps);
        c.h0s = h0s;
        r
    }

    #[allow(clippy::too_many_arguments)]
    pub(super) fn newton_dense_inner(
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
        let mut prev_step = f64::INFINITY;
        let mut short = 0;
        for _ in 0..max_steps {
            *steps += 1;
            let squeeze_slope = prob.dsqueeze_dshift_1_s;
            // ∂F/∂c at a fixed film: the deflection d = h − c − h_s falls
            // as c rises (`deformation_rate`).
            let a_def = self.deformation_rate_1_s();
            let pr = FilmProblem {
                h_m: h0s,
                squeeze_m_s: prob.squeeze_m_s + squeeze_slope * shift,
                ..*prob
            };
            // Jacobian and row scales at the current point.
            let h = std::mem::take(&mut c.h);
            self.film_slopes(&pr, &h, c);
            c.h = h;
            if !c.film_jacobian(&pr, &self.p) || (load && !c.film_shift()) {
                return Err(FilmError::NonFinite);
            }
            // Row scales in pressure units: the Jacobian's diagonal where it
            // exceeds the Poiseuille conductance (in a heavily loaded
            // contact the viscosity all but stops the Poiseuille flow and
            // the film's response to the pressure, through the wedge term,
            // carries the row; scaled by the conductance alone those rows
            // would dominate the merit by orders of magnitude).
            for i in 1..n - 1 {
                let jii = self.diag[i]
                    + c.bl[i] * c.hmat[(i - 1) * n + i]
                    + c.bc[i] * c.hmat[i * n + i]
                    + c.br[i] * c.hmat[(i + 1) * n + i];
                c.dscale[i] = c.dscale[i].max(jii.abs());
            }
            let theta = self
                .merit_of_residual(c, p_c, mode)
                .ok_or(FilmError::NonFinite)?;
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
                // row ∫ dp dx (its column m), with the asperity load's
                // change through the film where the whole load is held.
                let x = &c.xs;
                for (fi, &i) in c.free.iter().enumerate() {
                    mat[fi * mb + m] = c.bl[i] * x[i - 1]
                        + c.bc[i] * x[i]
                        + c.br[i] * x[i + 1]
                        + self.wgt[i] * self.rho[i] * (squeeze_slope - a_def);
                }
                let mut lr = std::mem::take(&mut c.work);
                lr.resize(n, 0.0);
                if c.whole_load {
                    mat[m * mb + m] = c.whole_load_row(&self.wgt, &mut lr);
                } else {
                    lr.copy_from_slice(&self.wgt);
                }
                for (fj, &j) in c.free.iter().enumerate() {
                    mat[m * mb + fj] = lr[j];
                }
                let mut r = w - c.prescribed_load(self.integrate(&self.p), &self.wgt);
                for &j in &moved {
                    r -= lr[j] * c.dp[j];
                }
                c.work = lr;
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
            // The clearance step relative to the smallest (deformed) film.
            let full = (c.dp.iter().fold(0.0_f64, |a, &b| a.max(b.abs())) / pscale)
                .max(dshift.abs() / min_film(&c.h));
            // Backtracking line search on the merit, keeping the film
            // positive. A step below the round-off floor is
            // taken whole: there the merit cannot decrease any further (a
            // step of 1.6e−10, just above the tolerance, was refused for
            // want of a decrease and failed the solve), and the test below
            // ends the iteration once such steps stop shrinking.
            c.p_save.copy_from_slice(&self.p);
            c.h_save.copy_from_slice(&c.h);
            let shift_save = shift;
            let mut t = 1.0;
            let accepted = loop {
                for i in 1..n - 1 {
                    self.p[i] = c.p_save[i] + t * c.dp[i];
                }
                shift = shift_save + t * dshift;
                if let Some(th) = self.eval_at(prob, c, h0s, shift, p_c, mode) {
                    if full < NEWTON_FLOOR || th <= (1.0 - 1e-4 * t) * theta || th == 0.0 {
                        break true;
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
}
