//! Reaching a clearance by continuation in the load (the load
//! prescribed, the clearance an unknown), the cold start, and the dense
//! solve's driver.

use super::*;

impl ReynoldsSolver {
    /// σ = dc'/d ln W (m) of the last load-prescribed solve (c' the trial
    /// clearance, the rigid-body approach), from its bordered LU:
    /// [J, ∂F/∂c'; wᵀ, 0] (dp, dc') = (0, dW). Negative: a larger load
    /// presses the bodies closer.
    pub(super) fn load_slope(&self, c: &mut Coupling) -> f64 {
        let m = c.free.len();
        let mut rhs = std::mem::take(&mut c.work2);
        rhs[..m].iter_mut().for_each(|v| *v = 0.0);
        rhs[m] = 1.0;
        c.lu.solve_transposed(&mut rhs[..m + 1]);
        let dc_dw = rhs[m];
        c.work2 = rhs;
        dc_dw * c.load_w
    }

    /// A load-prescribed solve at `w` from the current state (pressure and
    /// `c.shift`); on success sets `c.load_w` and `c.sigma`.
    pub(super) fn newton_at_load(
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
    /// `c.shift`, `c.load_w`, `c.sigma`) to the given clearance: the trial
    /// clearance c'(W) = c + shift of load-prescribed solutions is driven to
    /// c, by Newton steps on c'(ln W) with the slope σ of each solve (at
    /// most ×2 in W) until a load with c' < c is found, then by regula
    /// falsi (Illinois) inside the bracket; a step whose solve fails is
    /// halved. The clearance is insensitive to the load in the EHL regime
    /// (the film hardly thins, the bodies' approach grows as W ln W), which
    /// is what makes a solve at fixed clearance from far away fail and one
    /// at fixed load succeed.
    ///
    /// With the rigid-body approach as the clearance, c'(W) falls
    /// monotonically (pressing harder brings the bodies closer). Should no
    /// load within 10⁴ × the starting one reach c (or a solve fail for
    /// good), the clearance is reported as having no finite solution (a
    /// force balance then opens the film).
    pub(super) fn load_continuation(
        &mut self,
        prob: &FilmProblem<'_>,
        c: &mut Coupling,
        p_c: f64,
        scale: f64,
        steps: &mut usize,
    ) -> Result<(), FilmError> {
        let u_start = c.load_w.ln();
        // (ln W, c' − c) with g > 0 (lo) and g < 0 (hi).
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
            let g = c.shift;
            if g.abs() <= LOAD_CONTINUATION_TOL * c.sigma.abs() || g.abs() < 1e-9 * min_film(&c.h) {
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
                        None if c.sigma < 0.0 && c.sigma.is_finite() => {
                            u + (-g / c.sigma).clamp(-max_du, max_du)
                        }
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
    /// clearance (the rigid-body approach c').
    pub(in crate::physics::reynolds) fn solve_load(
        &mut self,
        prob: &FilmProblem<'_>,
        c: &mut Coupling,
        load: f64,
    ) -> Result<(FilmSummary, f64), FilmError> {
        let p_c = prob.effective_cavitation_pa();
        let scale = prob.p_top_pa.abs().max(prob.p_bot_pa.abs()).max(1.0);
        let c_given = min_film(prob.h_m);
        let mut steps = 0;
        c.blend = 1.0;
        c.whole_load = false;
        let mut started = false;
        if let Some(c_prev) = c.sol_c.filter(|_| c.sol_w > 0.0) {
            self.p.copy_from_slice(&c.sol_p);
            c.shift = c_prev - c_given;
            c.has_film = false;
            started = self
                .newton_at_load(prob, c, p_c, scale, c.kept_load(), &mut steps)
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
        if self.p.iter().any(|v| !v.is_finite()) {
            self.have_pressure = false;
            return Err(FilmError::NonFinite);
        }
        self.have_pressure = true;
        let clearance = c_given + c.shift;
        let summary = FilmSummary {
            rheology_iterations: steps,
            elastic_newton_steps: steps,
            rheology_change: c.last_step,
            load_n_per_m: self.integrate(&self.p),
            dload_dshift: c.load_w / c.sigma,
            p_max_pa: self.p.iter().copied().fold(f64::NEG_INFINITY, f64::max),
            cavitated_nodes: self.active.iter().filter(|&&a| a).count(),
            deflection_m: c.max_defl,
            ..FilmSummary::default()
        };
        let h = std::mem::take(&mut c.h);
        self.compute_film_fraction(prob, &h, p_c);
        c.h = h;
        c.dh_dc.iter_mut().for_each(|v| *v = 1.0);
        c.keep_solution(&self.p, clearance, summary.load_n_per_m, &self.wgt);
        Ok((summary, clearance))
    }

    /// A first coupled solution for the load continuation where none is
    /// kept: the weakly coupled (Picard) solve at clearances 2, 4, 8 … × c
    /// (from 1e−8 m should c not be positive: the bodies pressed into each
    /// other), where the deflection is smaller relative to the film, until
    /// one converges; then a load-prescribed solve at its load.
    pub(super) fn cold_start(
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
            let shift = if c_given > 0.0 {
                c_given * (2.0_f64.powi(k) - 1.0)
            } else {
                1e-8 * 2.0_f64.powi(k - 1) - c_given
            };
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
            let w = c.prescribed_load(film.load_n_per_m, &self.wgt);
            if self.newton_at_load(prob, c, p_c, scale, w, steps).is_ok() {
                return Ok(());
            }
        }
        Err(FilmError::NonFinite)
    }

    /// The coupled film solve by dense Newton (strong coupling): at the
    /// given clearance from the current pressure; should that fail, by load
    /// continuation from the last solution (or from a cold start) to the
    /// clearance, finished at the clearance itself.
    pub(in crate::physics::reynolds) fn solve_dense(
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
            let mut whole_slope = f64::NAN;
            if direct {
                slope = self.dense_sensitivity(prob, c);
                whole_slope = slope + c.asperity_load_slope(&self.wgt);
            }
            // The solution must lie on the branch that joins the thick,
            // lightly loaded film, where the station's load falls as the
            // clearance grows (dw/dc < 0, the hydrodynamic and the asperity
            // load together: in full contact the asperities carry most of
            // it, and the hydrodynamic share may grow with the clearance
            // as they unload); a solution on the thicker branch beyond the
            // minimum of c(W) is rejected.
            if !(direct && whole_slope < 0.0) {
                // The continuation's family holds the film's own rate of
                // change ∂h/∂t = ċ(c) + ∂d/∂t fixed as a function of the
                // film: the trial clearance c' = c + shift only splits the
                // film into approach and deflection (d = h − h_m − shift,
                // whose rate a d + history falls by a shift, made up here
                // by the squeeze slope a). It is only a path to the
                // solution at c, where it is the problem itself. Tied to
                // the trial clearance instead (d(∂h/∂t)/dc = 1.5/Δt, 4e5
                // 1/s in a sub-step), a trial clearance a micrometre away
                // would see a squeeze of 0.4 m/s, a film unlike the one
                // sought (cavitated by an opening squeeze, crushed by a
                // closing one), and the path failed where the solution at
                // c exists.
                let path = FilmProblem {
                    dsqueeze_dshift_1_s: self.deformation_rate_1_s(),
                    ..*prob
                };
                // The path holds the whole load w_h + w_a: the trial
                // clearance falls monotonically with it also where the
                // asperities carry most of it (the hydrodynamic load
                // alone may then fall as the bodies approach, and no
                // hydrodynamic load reached the clearance).
                c.whole_load = true;
                let mut started = false;
                if let Some(c_prev) = c.sol_c.filter(|_| c.sol_w > 0.0) {
                    self.p.copy_from_slice(&c.sol_p);
                    c.shift = c_prev - c_given;
                    c.has_film = false;
                    started = self
                        .newton_at_load(&path, c, p_c, scale, c.kept_load(), &mut steps)
                        .is_ok();
                }
                let reached = if started {
                    Ok(())
                } else {
                    self.cold_start(&path, c, p_c, scale, &mut steps)
                }
                .and_then(|()| self.load_continuation(&path, c, p_c, scale, &mut steps));
                c.whole_load = false;
                reached?;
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
                if !(slope + c.asperity_load_slope(&self.wgt) < 0.0) {
                    return Err(unbounded(steps));
                }
            }
            // Consistency of the held blend with the solution.
            let s = blend(c.ratio);
            if (s - c.blend).abs() <= 1e-9 {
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
        c.keep_solution(&self.p, c_given, summary.load_n_per_m, &self.wgt);
        Ok(summary)
    }
}
