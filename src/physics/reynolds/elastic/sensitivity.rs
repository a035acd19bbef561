//! dw/dc of the coupled film: from the last dense LU, or by the same
//! linear system solved by fixed-point iteration (Picard).

use super::*;

impl ReynoldsSolver {
    /// dw_h/dc of the coupled system with the LU of the last Newton step
    /// at the clearance (its Jacobian differs from the solution's by the
    /// last, converged, step); sets `c.dh_dc`.
    pub(super) fn dense_sensitivity(&mut self, prob: &FilmProblem<'_>, c: &mut Coupling) -> f64 {
        let n = self.n;
        // B at the solution (the assembly is there); dh/dp, the asperity
        // block and the LU of the last step (the step was below the
        // tolerance).
        let h = std::mem::take(&mut c.h);
        self.film_slopes(prob, &h, c);
        c.h = h;
        // The asperity block of the last step's Jacobian, unless the line
        // search's film at the solution has other contact nodes: then the
        // film's Jacobian at the solution.
        let shifted = c.film_shift() || (c.film_jacobian(prob, &self.p) && c.film_shift());
        if !shifted {
            return f64::NAN;
        }
        let x = std::mem::take(&mut c.xs);
        let m = c.free.len();
        // ∂F/∂c at a fixed film (`deformation_rate`).
        let a_def = self.deformation_rate_1_s();
        let mut rhs = std::mem::take(&mut c.work2);
        for (fi, &i) in c.free.iter().enumerate() {
            rhs[fi] = -(c.bl[i] * x[i - 1]
                + c.bc[i] * x[i]
                + c.br[i] * x[i + 1]
                + self.wgt[i] * self.rho[i] * (prob.dsqueeze_dshift_1_s - a_def));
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
    pub(in crate::physics::reynolds) fn coupled_sensitivity(
        &mut self,
        prob: &FilmProblem<'_>,
        c: &mut Coupling,
    ) -> f64 {
        let n = self.n;
        let p_ref = prob.p_top_pa.min(prob.p_bot_pa);
        let h = std::mem::take(&mut c.h);
        self.film_slopes(prob, &h, c);
        c.h = h;
        let inv_e = c.blend / c.film.composite_modulus_pa();
        let asp = c.film.asperity().copied();
        let a_def = self.deformation_rate_1_s();
        let mut x = vec![1.0; n];
        let mut dp = vec![0.0; n];
        let mut rhs = vec![0.0; n];
        let mut load = 0.0;
        for _ in 0..50 {
            for i in 1..n - 1 {
                rhs[i] = -(c.bl[i] * x[i - 1]
                    + c.bc[i] * x[i]
                    + c.br[i] * x[i + 1]
                    + self.wgt[i] * self.rho[i] * (prob.dsqueeze_dshift_1_s - a_def));
            }
            self.thomas_reuse(&rhs, &mut dp);
            load = self.integrate(&dp);
            // dq = Q_p dp + Q_h x; x_new = 1 + C G dq.
            let (mut lo, mut hi) = (n, 0);
            for j in 0..n {
                let mut dq = if self.p[j] > p_ref { dp[j] } else { 0.0 };
                if let Some(a) = &asp {
                    dq += a.at(c.hc[j]).dpressure_dh * x[j];
                }
                c.q[j] = dq;
                if dq != 0.0 {
                    lo = lo.min(j);
                    hi = j;
                }
            }
            let mut diff = 0.0_f64;
            c.film.apply(&c.q, lo, hi, inv_e, &mut c.work);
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
    pub(in crate::physics::reynolds) fn thomas_reuse(&mut self, rhs: &[f64], out: &mut [f64]) {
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
