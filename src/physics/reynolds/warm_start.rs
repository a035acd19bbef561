//! Warm starts of the rigid-surface Swift–Stieber film between solves:
//! the first solve of a time step from the last two steps' pressures, the
//! later ones (a force balance's or a ring coupling's trial clearances) from
//! the last solve's pressure sensitivity. Only a start: the iteration
//! converges from it as from the last pressure, to the same tolerance, and
//! a start that fails is retried cold (`ReynoldsSolver::solve`).

use super::{FilmProblem, ReynoldsSolver};

impl ReynoldsSolver {
    /// Marks the last solve's pressure as the converged one of a time
    /// step. Once two steps are kept, the first solve of the next step
    /// starts from their linear extrapolation p = 2 p_n − p_(n−1) (a step of
    /// constant length, as the crank steps are) instead of p_n: a start
    /// about one Newton update closer to the new step's pressure, which
    /// saves one force-balance evaluation per step of a rigid ring. Used by
    /// the rigid-surface Swift–Stieber film only (the elastic and
    /// mass-conserving films keep their own warm starts).
    pub fn commit_pressure(&mut self) {
        if !self.have_pressure {
            self.steps_kept = 0;
            self.extrapolate_next = false;
            return;
        }
        std::mem::swap(&mut self.p_step, &mut self.p_step_prev);
        self.p_step.copy_from_slice(&self.p);
        self.steps_kept = (self.steps_kept + 1).min(2);
        self.extrapolate_next = self.steps_kept == 2;
        self.tangent_ok = false;
    }

    /// The scalar data of a problem that the tangent start compares.
    pub(super) fn scalars_of(prob: &FilmProblem<'_>) -> [f64; 6] {
        [
            prob.sliding_m_s,
            prob.p_top_pa,
            prob.p_bot_pa,
            prob.p_cav_pa,
            prob.squeeze_m_s,
            prob.dsqueeze_dshift_1_s,
        ]
    }

    /// Where `prob` is the last solved problem with its film shifted
    /// uniformly by Δ (and the squeeze rate moved with it, as a force
    /// balance's trial clearances are), the start p + (dp/dc) Δ from the
    /// last solve's sensitivity (first order in Δ, a Newton predictor of
    /// the pressure: the next iteration then only corrects the rheology's
    /// nonlinearity). Returns whether it applied.
    fn tangent_start(&mut self, prob: &FilmProblem<'_>) -> bool {
        if !(self.tangent_ok && self.have_pressure && prob.h_m.len() == self.n) {
            return false;
        }
        let old = self.last_scalars;
        let new = Self::scalars_of(prob);
        if old[0] != new[0] || old[1] != new[1] || old[2] != new[2] || old[3] != new[3] {
            return false;
        }
        let n = self.n;
        let shift = prob.h_m[0] - self.last_h_m[0];
        if !shift.is_finite() || (shift == 0.0 && new[4] == old[4]) {
            return false;
        }
        // A uniform shift to round-off of the films.
        let tol = 1e-9 * shift.abs() + 1e-15 * prob.h_m[0].abs();
        for i in 1..n {
            if ((prob.h_m[i] - self.last_h_m[i]) - shift).abs() > tol {
                return false;
            }
        }
        // The squeeze rate's change beyond the one `sens` includes
        // (dsqueeze/dc Δ): a ring's deflection rate moves it too. Its own
        // pressure response dp/dq solves the last elimination's system for
        // the squeeze term's derivative, −w_i ρ_i (as in `sensitivity`).
        let extra_squeeze = new[4] - (old[4] + old[5] * shift);
        let p_c = prob.effective_cavitation_pa();
        if extra_squeeze == 0.0 {
            for (p, &s) in self.p.iter_mut().zip(&self.sens) {
                *p = (*p + s * shift).max(p_c);
            }
            return true;
        }
        if !self.sens_q_valid {
            // The last elimination is still the last solve's.
            self.squeeze_sensitivity();
        }
        for ((p, &s), &q) in self.p.iter_mut().zip(&self.sens).zip(&self.sens_q) {
            *p = (*p + s * shift + q * extra_squeeze).max(p_c);
        }
        true
    }

    /// dp/dq of the last solve into `sens_q`, and dw_h/dq = ∫ dp/dq dx: the
    /// last elimination's system (same matrix and active set) for the
    /// squeeze term's derivative, −w_i ρ_i (as in `sensitivity`).
    pub(super) fn squeeze_sensitivity(&mut self) -> f64 {
        let n = self.n;
        let mut rhs = std::mem::take(&mut self.rhs);
        let mut dpq = std::mem::take(&mut self.sens_q);
        rhs[0] = 0.0;
        rhs[n - 1] = 0.0;
        for i in 1..n - 1 {
            rhs[i] = -self.wgt[i] * self.rho[i];
        }
        self.thomas_reuse(&rhs, &mut dpq);
        self.rhs = rhs;
        let w = self.integrate(&dpq);
        self.sens_q = dpq;
        self.sens_q_valid = true;
        w
    }

    /// Sets the start of the next rigid-surface solve: the extrapolation
    /// of the last two steps after a commit, else the tangent start.
    pub(super) fn warm_start(&mut self, prob: &FilmProblem<'_>) {
        if self.elastic.is_some() {
            return;
        }
        if std::mem::take(&mut self.extrapolate_next) && self.have_pressure {
            let p_c = prob.effective_cavitation_pa();
            for ((p, &a), &b) in self.p.iter_mut().zip(&self.p_step).zip(&self.p_step_prev) {
                *p = (2.0 * a - b).max(p_c);
            }
        } else {
            self.tangent_start(prob);
        }
        self.tangent_ok = false;
    }

    /// Keeps the problem just solved for the next solve's tangent start.
    pub(super) fn keep_for_tangent(&mut self, prob: &FilmProblem<'_>) {
        if self.elastic.is_none() && self.n == prob.h_m.len() {
            self.last_h_m.copy_from_slice(prob.h_m);
            self.last_scalars = Self::scalars_of(prob);
            self.tangent_ok = true;
        }
    }
}
