//! The coupling's film: the deforming pressure, the deformed film and its
//! reference node, the Picard refresh, the implicit asperity film, and the
//! film's Jacobian dh/dp for the dense Newton steps.

use super::*;

impl Coupling {
    /// dw_a/dc (N/m²) of the asperity load w_a = ∫ p_a(h_c) dx at the
    /// solution, after `dense_sensitivity` (its dh/dc): Σ wᵢ (dp_a/dh_c)ᵢ
    /// (dh/dc)ᵢ with the trapezoid weights `wgt` (m); ≤ 0. With the
    /// hydrodynamic dw_h/dc it gives the slope of the station's whole load,
    /// the one a clearance-driven balance sees. 0 without asperities.
    pub(super) fn asperity_load_slope(&self, wgt: &[f64]) -> f64 {
        let Some(asp) = self.film.asperity().copied() else {
            return 0.0;
        };
        self.hc
            .iter()
            .zip(&self.dh_dc)
            .zip(wgt)
            .map(|((&hc, &d), &w)| w * asp.at(hc).dpressure_dh * d)
            .sum()
    }

    pub(in crate::physics::reynolds) fn new(film: ElasticFilm) -> Self {
        let n = film.len();
        Self {
            film,
            h: vec![0.0; n],
            dh_dc: vec![1.0; n],
            delta: vec![0.0; n],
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
            jac_nodes: Vec::with_capacity(n),
            dp: vec![0.0; n],
            p_save: vec![0.0; n],
            h_save: vec![0.0; n],
            hc: vec![0.0; n],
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
            sol_wa: 0.0,
            whole_load: false,
        }
    }

    /// w_a = ∫ p_a(h_c) dx (N/m), the asperity load of the current contact
    /// film, with the trapezoid weights `wgt` (m); 0 without asperities.
    pub(super) fn asperity_load(&self, wgt: &[f64]) -> f64 {
        let Some(asp) = self.film.asperity().copied() else {
            return 0.0;
        };
        self.hc
            .iter()
            .zip(wgt)
            .map(|(&hc, &w)| w * asp.at(hc).pressure_pa)
            .sum()
    }

    /// The whole load's row of a load-prescribed Newton system at the
    /// current film (after `film_jacobian` and `film_shift`): into `row`,
    /// ∂(w_h + w_a)/∂p_j = wgt_j + Σᵢ wgtᵢ (dp_a/dh_c)ᵢ (dh_c/dp)ᵢⱼ, and
    /// returned, ∂w_a/∂c' = Σᵢ wgtᵢ (dp_a/dh_c)ᵢ xᵢ (x = dh_c/dc' at fixed
    /// pressure). Without asperities the row is the weights and the
    /// corner 0: the hydrodynamic load's.
    pub(super) fn whole_load_row(&self, wgt: &[f64], row: &mut [f64]) -> f64 {
        let n = self.film.len();
        row[..n].copy_from_slice(&wgt[..n]);
        let Some(asp) = self.film.asperity().copied() else {
            return 0.0;
        };
        let mut corner = 0.0;
        for i in 0..n {
            let ws = wgt[i] * asp.at(self.hc[i]).dpressure_dh;
            if ws == 0.0 {
                continue;
            }
            corner += ws * self.xs[i];
            let h = &self.hmat[i * n..(i + 1) * n];
            for (r, &hij) in row[..n].iter_mut().zip(h) {
                *r += ws * hij;
            }
        }
        corner
    }

    /// The load a load-prescribed solve holds at the current state with
    /// hydrodynamic load `w_h` (N/m): w_h, or w_h + w_a with `whole_load`.
    pub(super) fn prescribed_load(&self, w_h: f64, wgt: &[f64]) -> f64 {
        if self.whole_load {
            w_h + self.asperity_load(wgt)
        } else {
            w_h
        }
    }

    /// Keeps the solution just found (pressure `p`, clearance, hydrodynamic
    /// load, and the asperity load of the current contact film) for the
    /// warm start of a later load continuation.
    pub(in crate::physics::reynolds) fn keep_solution(
        &mut self,
        p: &[f64],
        clearance_m: f64,
        load_n_per_m: f64,
        wgt: &[f64],
    ) {
        self.sol_p.copy_from_slice(p);
        self.sol_c = Some(clearance_m);
        self.sol_w = load_n_per_m;
        self.sol_wa = self.asperity_load(wgt);
    }

    /// The kept solution's load as a load-prescribed solve holds it.
    pub(super) fn kept_load(&self) -> f64 {
        if self.whole_load {
            self.sol_w + self.sol_wa
        } else {
            self.sol_w
        }
    }

    pub(in crate::physics::reynolds) fn reset(&mut self) {
        self.has_film = false;
        self.sol_c = None;
        self.skipped = true;
        self.blend = 0.0;
        self.ratio = 0.0;
        self.max_defl = 0.0;
        self.dh_dc.iter_mut().for_each(|v| *v = 1.0);
    }

    /// r = max |δ_i| / h_m,i of the last refresh.
    pub(in crate::physics::reynolds) fn ratio(&self) -> f64 {
        self.ratio
    }

    /// The upwind weight of the wedge flux for the film in use
    /// (`assemble`): the compliance blend s, 0 where the film is rigid.
    pub(in crate::physics::reynolds) fn wedge_weight(&self) -> f64 {
        if self.skipped {
            0.0
        } else {
            self.blend
        }
    }

    /// The Reynolds film's departure from the undeformed film at each
    /// node, h_i − h_m,i = s δ_i + (h_i − h_c,i) (m; 0 where the film is
    /// rigid): the deflection in use plus the floor's lift where the mean
    /// planes have met (`floored`). It is what the deflection's rate
    /// differentiates (`deformation_rate_at` takes a (h − h_m)), so it is
    /// what a step commits: with s δ alone committed, a node past full
    /// contact saw the lift as a film opening at a (h − h_c) per second
    /// (0.08 m/s for a 0.5 µm lift in a 10 µs sub-step) and lost its
    /// squeeze pressure.
    pub(in crate::physics::reynolds) fn departure_in_use(&self) -> impl Iterator<Item = f64> + '_ {
        let s = if self.skipped { 0.0 } else { self.blend };
        self.delta
            .iter()
            .zip(self.h.iter().zip(&self.hc))
            .map(move |(&v, (&h, &hc))| s * v + (h - hc))
    }

    /// Whether the last refresh left the film rigid.
    pub(in crate::physics::reynolds) fn skipped(&self) -> bool {
        self.skipped
    }

    /// Largest |s δ_i| of the film in use (m).
    pub(in crate::physics::reynolds) fn max_deflection_m(&self) -> f64 {
        self.max_defl
    }

    pub(super) fn set_rigid(&mut self, h0: &[f64], ratio: f64) {
        self.h.copy_from_slice(h0);
        self.hc.copy_from_slice(h0);
        self.blend = 0.0;
        self.ratio = ratio;
        self.max_defl = 0.0;
        self.skipped = true;
        self.has_film = true;
    }

    /// The deforming pressure at `p` with the asperity part at the last
    /// film; returns (∫ q dx, max q, first and last loaded node).
    pub(super) fn load_at(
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
    pub(in crate::physics::reynolds) fn skips_at(
        &mut self,
        prob: &FilmProblem<'_>,
        p: &[f64],
        wgt: &[f64],
    ) -> bool {
        let (w, qmax, _, _) = self.load_at(prob, p, wgt, true);
        let h0_min = prob.h_m.iter().copied().fold(f64::INFINITY, f64::min);
        !(self.film.variation_bound_m(w, qmax) >= SKIP_RELATIVE_DEFLECTION * h0_min)
    }

    /// The deformed film from `delta` (full compliance) and the blend s:
    /// h_i = h_m,i + s δ_i, h_m = c + h_s the rigid-body film (c the
    /// rigid-body approach, which may be negative). Sets `h`, `max_defl`;
    /// false if the film is not positive and finite.
    pub(super) fn deform(&mut self, h0: &[f64]) -> bool {
        let n = self.film.len();
        let s = self.blend;
        let hf = self.floor_m();
        let mut feasible = true;
        let mut dmax = 0.0_f64;
        for i in 0..n {
            let d = s * self.delta[i];
            let v = h0[i] + d;
            self.hc[i] = v;
            self.h[i] = floored(v, hf).0;
            dmax = dmax.max(d.abs());
            feasible &= v.is_finite() && (hf > 0.0 || v > 0.0);
        }
        self.max_defl = dmax;
        feasible
    }

    /// The Reynolds film's floor h_f (m): `FILM_FLOOR_SIGMA` σ with
    /// asperity contact, 0 (none) without.
    pub(super) fn floor_m(&self) -> f64 {
        self.film
            .asperity()
            .map_or(0.0, |a| FILM_FLOOR_SIGMA * a.sigma_m())
    }

    /// The contact film (mean-plane separation) of the last refresh (m).
    pub(in crate::physics::reynolds) fn contact_film(&self) -> &[f64] {
        &self.hc
    }

    /// r = max_i δ_i / h_m,i, the deflection relative to the rigid-body
    /// film (infinite where that film is not positive: only the
    /// deflection keeps it open).
    pub(super) fn relative_deflection(&self, h0: &[f64]) -> f64 {
        let mut r = 0.0_f64;
        for (d, &h) in self.delta.iter().zip(h0) {
            r = r.max(if h > 0.0 { d.abs() / h } else { f64::INFINITY });
        }
        r
    }

    /// Picard refresh: the film from the deflection of pressure `p` (the
    /// asperity part at the last film). Returns true where the coupling is
    /// strong (dense Newton needed): r ≥ 5 % or a film not positive.
    pub(in crate::physics::reynolds) fn refresh(
        &mut self,
        prob: &FilmProblem<'_>,
        p: &[f64],
        wgt: &[f64],
    ) -> bool {
        let h0 = prob.h_m;
        let (w, qmax, lo, hi) = self.load_at(prob, p, wgt, true);
        let h0_min = h0.iter().copied().fold(f64::INFINITY, f64::min);
        if !(self.film.variation_bound_m(w, qmax) >= SKIP_RELATIVE_DEFLECTION * h0_min) {
            self.set_rigid(h0, 0.0);
            return false;
        }
        let inv_e = 1.0 / self.film.composite_modulus_pa();
        self.film.apply(&self.q, lo, hi, inv_e, &mut self.delta);
        let r = self.relative_deflection(h0);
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
    /// held. Sets `h`, `delta`, `ratio`, `max_defl`; false if
    /// the film is not positive and finite.
    pub(super) fn film_at(&mut self, prob: &FilmProblem<'_>, p: &[f64]) -> bool {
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
        let feasible = match self.film.asperity().copied() {
            None => {
                self.delta.copy_from_slice(&self.work);
                self.deform(h0)
            }
            Some(asp) => {
                // x = film(h0, s (work + (1/E') G a(x))).
                if !(self.has_film && self.hc.iter().all(|&v| v.is_finite())) {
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
                        let pt = asp.at(self.hc[j]);
                        self.q[j] = pt.pressure_pa;
                        if pt.pressure_pa > 0.0 || pt.dpressure_dh != 0.0 {
                            alo = alo.min(j);
                            ahi = j;
                            if self.in_asperity_block(c, j, pt.dpressure_dh) {
                                self.asp_nodes.push(j);
                                self.asp_slope.push(pt.dpressure_dh);
                            }
                        }
                    }
                    self.film.apply(&self.q, alo, ahi, inv_e, &mut self.delta);
                    for i in 0..n {
                        self.delta[i] += self.work[i];
                    }
                    // The film this deflection gives, and the residual.
                    self.h_save.copy_from_slice(&self.hc);
                    if !self.deform(h0) {
                        // Keep iterating from the new film only if finite.
                        if !self.hc.iter().all(|v| v.is_finite()) {
                            return false;
                        }
                    }
                    let mut res_max = 0.0_f64;
                    for i in 0..n {
                        let r = self.h_save[i] - self.hc[i];
                        self.work2[i] = r;
                        res_max = res_max.max(r.abs());
                    }
                    if !res_max.is_finite() {
                        return false;
                    }
                    // Relative to the smallest film (the deformed one: the
                    // rigid-body film may be negative).
                    let h_scale = min_film(&self.h);
                    if res_max <= FILM_TOL * h_scale {
                        converged = true;
                        break;
                    }
                    use_newton |= res_max > 0.3 * prev_res;
                    prev_res = res_max;
                    // Newton: (I − C G Q_h) Δx = −R from the old film x,
                    // on the contact nodes A and extended:
                    // Δx = −R + C G_{:,A} Q_A Δx_A.
                    let m = self.asp_nodes.len();
                    if use_newton && m > 0 && c > 0.0 {
                        let nodes = std::mem::take(&mut self.asp_nodes);
                        let slope = std::mem::take(&mut self.asp_slope);
                        let mut mat = std::mem::take(&mut self.asp_lu.a);
                        mat.clear();
                        mat.resize(m * m, 0.0);
                        for (bi, &i) in nodes.iter().enumerate() {
                            let row = self.film.row(i);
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
                            // The contact nodes are usually one run of
                            // neighbours: then a contiguous dot product.
                            let run = nodes[m - 1] - nodes[0] + 1 == m;
                            for i in 0..n {
                                let row = self.film.row(i);
                                let acc = if run {
                                    dot(&row[nodes[0]..nodes[0] + m], &ya)
                                } else {
                                    nodes.iter().zip(&ya).map(|(&j, &y)| row[j] * y).sum()
                                };
                                self.hc[i] = self.h_save[i] - self.work2[i] + c * acc;
                            }
                            let hf = self.floor_m();
                            for i in 0..n {
                                self.h[i] = floored(self.hc[i], hf).0;
                            }
                        }
                        self.asp_nodes = nodes;
                        self.asp_slope = slope;
                        if !ok {
                            return false;
                        }
                    }
                    if !self.hc.iter().all(|&v| v.is_finite()) {
                        return false;
                    }
                }
                if !converged {
                    return false;
                }
                let hf = self.floor_m();
                self.hc
                    .iter()
                    .all(|&v| v.is_finite() && (hf > 0.0 || v > 0.0))
            }
        };
        self.ratio = self.relative_deflection(h0);
        self.skipped = false;
        self.has_film = true;
        feasible
    }

    /// Whether node `j`, with asperity slope `dp_dh` (Pa/m) and compliance
    /// `c` (m/Pa per unit kernel), joins the asperity block of the Newton
    /// solves: C G_jj |dp_a/dh| ≥ [`ASPERITY_BLOCK_MIN`]. `film_at` and
    /// `film_jacobian` must pick the same nodes at the same film.
    fn in_asperity_block(&self, c: f64, j: usize, dp_dh: f64) -> bool {
        c * self.film.row(j)[j] * dp_dh.abs() >= ASPERITY_BLOCK_MIN
    }

    /// dh/dp (row-major n × n) at the current film: C G Q_p corrected on
    /// the asperity nodes A, (I − C G Q_h)⁻¹ C G Q_p
    /// = C G Q_p + Z Y with Z = C G_{:,A} Q_A and Y = (I − C G_AA Q_A)⁻¹
    /// (C G Q_p)_A (the rows A of dh/dp). Columns j with p_j ≤ p_ref are zero.
    pub(super) fn film_jacobian(&mut self, prob: &FilmProblem<'_>, p: &[f64]) -> bool {
        let n = self.film.len();
        let p_ref = prob.p_top_pa.min(prob.p_bot_pa);
        let c = self.blend / self.film.composite_modulus_pa();
        let mut hmat = std::mem::take(&mut self.hmat);
        for i in 0..n {
            let row = self.film.row(i);
            let out = &mut hmat[i * n..(i + 1) * n];
            for j in 0..n {
                out[j] = if p[j] > p_ref { c * row[j] } else { 0.0 };
            }
        }
        self.hmat = hmat;
        self.asp_nodes.clear();
        self.asp_slope.clear();
        self.jac_nodes.clear();
        let Some(asp) = self.film.asperity().copied() else {
            return true;
        };
        for j in 0..n {
            let d = asp.at(self.hc[j]).dpressure_dh;
            if d != 0.0 && self.in_asperity_block(c, j, d) {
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
        // Zᵀ (m × n, column-major): Z_ik = C G_{i,A_k} Q_k.
        let mut zt = vec![0.0; m * n];
        for i in 0..n {
            let row = self.film.row(i);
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
        self.jac_nodes.extend_from_slice(&nodes);
        self.asp_nodes = nodes;
        self.asp_slope = slope;
        if !self.asp_lu.factor() {
            return false;
        }
        // Y (m × n, column-major) from the rows A of C G Q_p.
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

    /// x = (I − C G Q_h)⁻¹ 1: the film's direct change with the clearance
    /// at fixed pressure (1 without asperity contact), into `xs`
    /// (after `film_jacobian`, whose asperity LU and Zᵀ it uses). False,
    /// with nothing computed, where a `film_at` since then has changed the
    /// asperity nodes (a Newton step's line search evaluates the film at
    /// the new pressure): the caller rebuilds the Jacobian first.
    pub(super) fn film_shift(&mut self) -> bool {
        let n = self.film.len();
        self.xs.iter_mut().for_each(|v| *v = 1.0);
        let m = self.asp_nodes.len();
        if m == 0 || self.blend == 0.0 {
            return true;
        }
        if self.asp_nodes != self.jac_nodes || self.zt.len() != m * n || self.asp_lu.m != m {
            return false;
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::physics::asperity::{AsperityModel, GtFunctions};
    use crate::physics::lubricant::Lubricant;

    /// The tests' film: 41 nodes across a 1.15 mm steel-on-steel face, a
    /// parabolic undeformed film 8 µm high at the edges with `clearance_m`
    /// at the middle, rough surfaces (σ = 0.4 µm, ξκσ = 0.04); returns the
    /// nodes, the coupling (fully blended) and the undeformed film.
    fn mixed_film(clearance_m: f64) -> (Vec<f64>, Coupling, Vec<f64>) {
        let n = 41;
        let b = 1.15e-3;
        let e = 1.115e11;
        let x: Vec<f64> = (0..n)
            .map(|i| -0.5 * b + b * i as f64 / (n - 1) as f64)
            .collect();
        let asp = AsperityModel {
            sigma_m: 0.4e-6,
            xi_kappa_sigma: 0.04,
            sigma_over_kappa: 0.0854,
            composite_modulus_pa: e,
            functions: GtFunctions::Polynomial,
        }
        .prepared();
        let mut c = Coupling::new(ElasticFilm::new(&x, n / 2, e, Some(asp)));
        c.blend = 1.0;
        let hm = x
            .iter()
            .map(|&v| clearance_m + 8e-6 * (2.0 * v / b).powi(2))
            .collect();
        (x, c, hm)
    }

    /// A slow, isoviscous, steady film over `hm` at ambient pressure.
    fn ambient_problem(hm: &[f64]) -> FilmProblem<'_> {
        let pa = 101_325.0;
        FilmProblem {
            h_m: hm,
            squeeze_m_s: 0.0,
            dsqueeze_dshift_1_s: 0.0,
            sliding_m_s: 1.0,
            p_top_pa: pa,
            p_bot_pa: pa,
            p_cav_pa: pa,
            rheology: Lubricant::seed_table1().at_temperature(383.15),
            piezo: false,
            rheology_iterations: 0,
        }
    }

    /// `film_shift` combines the asperity block (LU and Zᵀ) of the last
    /// `film_jacobian` with the current contact nodes; where a `film_at`
    /// since then has moved the contact (a Newton step's line search), it
    /// must refuse (false) rather than mix the two (an index past Zᵀ's end
    /// panicked before), and a fresh Jacobian makes it work again, giving
    /// x = (I − C G Q_h)⁻¹ 1 in (0, 1] (Q_h ≤ 0: as the clearance opens,
    /// the asperity pressure falls and the surfaces spring back, so the
    /// film opens by less than the clearance, least at the contact).
    #[test]
    fn the_film_shift_refuses_a_jacobian_of_other_contact_nodes() {
        let (x, mut c, hm) = mixed_film(0.3e-6);
        let (n, b) = (x.len(), 1.15e-3);
        let prob = ambient_problem(&hm);
        let pa = prob.p_top_pa;
        // A contact film λ < 2 at the middle nodes only.
        c.hc.copy_from_slice(&hm);
        c.h.copy_from_slice(&hm);
        let p: Vec<f64> = x
            .iter()
            .map(|&v| pa + 2e7 * (1.0 - (2.0 * v / b).powi(2)).max(0.0))
            .collect();
        assert!(c.film_jacobian(&prob, &p));
        assert!(
            !c.jac_nodes.is_empty() && c.jac_nodes.len() < n,
            "{:?}",
            c.jac_nodes
        );
        assert!(c.film_shift());
        assert!(
            c.xs.iter().all(|&v| v > 0.0 && v <= 1.0 + 1e-12),
            "{:?}",
            c.xs
        );
        assert!(c.xs[n / 2] < c.xs[0], "least at the contact: {:?}", c.xs);
        let first = c.xs.clone();
        // Another film's contact nodes (one more at each side).
        let (lo, hi) = (c.jac_nodes[0], *c.jac_nodes.last().unwrap_or(&0));
        c.asp_nodes = (lo.saturating_sub(1)..=(hi + 1).min(n - 1)).collect();
        assert!(!c.film_shift(), "a Jacobian of other nodes is refused");
        // Rebuilt at that film: accepted again, the same x.
        assert!(c.film_jacobian(&prob, &p) && c.film_shift());
        assert_eq!(c.xs, first);
    }

    /// The whole load's row of the load-prescribed Newton system
    /// (`whole_load_row`): ∂(w_h + w_a)/∂p_j and ∂w_a/∂c' against central
    /// differences of w_h + w_a over the implicit film (`film_at`, the
    /// asperity pressure at the film it deflects). A film in mixed
    /// lubrication, λ ≈ 0.6 at the middle, so that the asperities carry a
    /// real share (3.6 kN/m, its term 30 % of the row) and deflect the
    /// surfaces. Tolerance 10⁻⁵ of the row's largest asperity term (and of
    /// the corner): the differences' O(ε²) error with ε = 10⁻⁴ of the
    /// pressure is about 10⁻⁸, and here every contact node is in the
    /// implicit asperity block (`film_jacobian` treats those below
    /// `ASPERITY_BLOCK_MIN` explicitly); measured agreement 10⁻⁹.
    #[test]
    fn the_whole_load_row_is_the_derivative_of_the_whole_load() {
        let (x, mut c, hm) = mixed_film(0.25e-6);
        let (n, b) = (x.len(), 1.15e-3);
        let mut wgt = vec![0.0; n];
        for i in 0..n - 1 {
            let d = x[i + 1] - x[i];
            wgt[i] += 0.5 * d;
            wgt[i + 1] += 0.5 * d;
        }
        let prob = ambient_problem(&hm);
        let pa = prob.p_top_pa;
        let p: Vec<f64> = x
            .iter()
            .map(|&v| pa + 5e6 * (1.0 - (2.0 * v / b).powi(2)).max(0.0))
            .collect();
        let whole = |c: &mut Coupling, pr: &FilmProblem<'_>, p: &[f64]| -> f64 {
            assert!(c.film_at(pr, p));
            let w_h: f64 = p.iter().zip(&wgt).map(|(&v, &w)| w * v).sum();
            w_h + c.asperity_load(&wgt)
        };
        whole(&mut c, &prob, &p);
        assert!(c.asperity_load(&wgt) > 1e3, "the asperities carry load");
        assert!(c.film_jacobian(&prob, &p) && c.film_shift());
        let mut row = vec![0.0; n];
        let corner = c.whole_load_row(&wgt, &mut row);
        let scale = row
            .iter()
            .zip(&wgt)
            .map(|(r, w)| (r - w).abs())
            .fold(0.0, f64::max);
        assert!(
            scale > 0.2 * wgt[n / 2],
            "the asperity term is not negligible"
        );
        for j in (n / 2 - 8..=n / 2 + 8).step_by(4) {
            let dp = 1e-4 * (p[j] - pa);
            let (mut up, mut dn) = (p.clone(), p.clone());
            up[j] += dp;
            dn[j] -= dp;
            let fd = (whole(&mut c, &prob, &up) - whole(&mut c, &prob, &dn)) / (2.0 * dp);
            assert!(
                (fd - row[j]).abs() <= 1e-5 * scale,
                "node {j}: row {} against {fd} (scale {scale})",
                row[j]
            );
        }
        // ∂w_a/∂c' at fixed pressure: the undeformed film shifted.
        let eps = 1e-10;
        let shifted = |d: f64| hm.iter().map(|&h| h + d).collect::<Vec<f64>>();
        let (hp, hn) = (shifted(eps), shifted(-eps));
        let w_up = whole(&mut c, &FilmProblem { h_m: &hp, ..prob }, &p);
        let w_dn = whole(&mut c, &FilmProblem { h_m: &hn, ..prob }, &p);
        let fd = (w_up - w_dn) / (2.0 * eps);
        assert!(corner < 0.0, "the asperities unload as the clearance opens");
        assert!(
            (fd - corner).abs() <= 1e-5 * corner.abs(),
            "corner {corner} against {fd}"
        );
    }
}
