//! The coupled step: the films at every station and the ring's deflection
//! and mean clearance, solved together (see the module doc of
//! [`super`]).

use super::stations::{foundation_stiffness, group_same_states, offset_of, solve_stations};
use super::*;
use crate::model::error::CapacitySituation;
use crate::model::history::Rates;
use crate::physics::conjunction::StationLoads;
use crate::physics::reynolds::FilmError;

/// What a step starts from (phase 1).
struct StepStart {
    /// Step length (s).
    dt: f64,
    /// Backward differences of the clearance history.
    rates: Rates,
    /// Applied load per unit length (N/m).
    applied: f64,
    /// First iterate of the mean clearance h_m (m).
    h: f64,
}

/// Steps of the search for a fold's lower end (`mix_across_fold`): ×4
/// from 1e−6 of the clearance, to 26 % (and no further than
/// [`FOLD_WIDTH`] below the bracket).
const FOLD_SEARCH: i32 = 10;

/// Largest distance of a fold's ends from the bracket, in σ (the composite
/// roughness): a half, inside the asperities' reach, so that the films
/// that do not jump differ little between the ends (the balance then
/// interpolates between two nearby states of theirs). A quarter missed
/// the lower end of case 15's fold at 18°, 0.48 σ below the bracket.
const FOLD_WIDTH: f64 = 0.5;

/// One end of a fold of the ring's film load (`mix_across_fold`): a solved
/// iterate's smallest clearance c and ring clearance h (m), its balance
/// residual r and the residual's scale (N), and its stations' loads with
/// their friction.
struct FoldEnd {
    c: f64,
    h: f64,
    r: f64,
    scale: f64,
    loads: Vec<StationLoads>,
}

/// Where a step that did not converge ended (for its error).
struct StepEnd {
    /// The last iterate's h_m (m).
    h: f64,
    /// The clearance bracket of the smallest clearance (m).
    bracket: (Option<f64>, Option<f64>),
    /// Whether the bracket ever collapsed onto a film with no finite
    /// pressure.
    capacity_seen: bool,
    /// The last iterate's film failure, if it had one.
    last_film_failure: Option<String>,
    /// The last residuals: balance, load change, deflection change.
    last_residuals: (f64, f64, f64),
    /// Iterations used.
    iterations: u32,
}

/// Whether a station's loads come from a solved film: h_min = max(h_c, 0)
/// positive, or a contact film h_c below 0 (full contact); an unsolved
/// station's loads are all zero.
fn is_solved(l: &StationLoads) -> bool {
    l.h_min_m > 0.0 || l.h_contact_min_m < 0.0
}

/// Whether the bracket of the smallest clearance has shrunk to 10⁻⁶ of
/// itself: with a film failure below, the root lies where the film has no
/// finite pressure (the load capacity).
fn bracket_collapsed(bracket: (Option<f64>, Option<f64>)) -> bool {
    matches!(bracket, (Some(lo), Some(hi)) if hi - lo <= 1e-6 * hi)
}

/// Whether the bracket of the smallest clearance has shrunk to round-off,
/// 10⁻⁹ of itself: no iterate lies outside it, so a residual still above
/// the tolerance there is a jump of the load at the root.
fn bracket_closed(bracket: (Option<f64>, Option<f64>)) -> bool {
    matches!(bracket, (Some(lo), Some(hi)) if hi - lo <= 1e-9 * hi)
}

/// The global balance of an iterate (phase 4).
struct Residual {
    /// Residual (N), outward positive.
    r: f64,
    /// Its slope with h (N/m).
    dr: f64,
    /// Total film load (N).
    total: f64,
    /// Whether every station's rheology has settled.
    settled: bool,
}

impl FlexibleRing {
    /// One coupled step of length `ctx.dt_s`: the start (phase 1), then
    /// the joint iteration of station states (2), film solves (3), global
    /// balance (4) and ring update (5), safeguarded by a clearance bracket
    /// and damping, and the accepted step (6).
    pub(super) fn step_once(
        &mut self,
        ctx: &StepContext,
        bc: &Boundary,
        frame: &mut Frame,
    ) -> Result<(), SolveError> {
        let StepStart {
            dt,
            rates,
            applied,
            mut h,
        } = self.begin_step(ctx, bc)?;
        let n = self.work.u.len();
        let mut prev_total = f64::NAN;
        // Bracket of the smallest clearance c_min = h + offset: the global
        // residual rises with h (a thicker film carries less), so an
        // iterate with r < 0 is below the root and one with r > 0 above.
        // Newton steps that leave the bracket are replaced by its
        // geometric midpoint (a scalar Newton iteration on this residual
        // can otherwise fall into a two-cycle between a high spot's stiff
        // film and the soft films elsewhere). While the ring's shape still
        // moves (deflection change above BRACKET_RESET), the bracket is
        // forgotten: it belongs to a different shape.
        let mut bracket: (Option<f64>, Option<f64>) = (None, None);
        // The residual left where a collapsed bracket was accepted (0: none).
        let mut jump = 0.0;
        let mut du_prev = f64::INFINITY;
        // The last iterate whose films all solved: its h (its u in u_good).
        let mut last_good: Option<f64> = None;
        // Step length of the coupled Newton update: halved after an iterate
        // whose film had no finite pressure, regained after a good one.
        let mut damp: f64 = 1.0;
        // Relaxation of the coupled update against a two-cycle: halved each
        // time the balance residual changes sign without halving (the
        // joint update of h and the deflection overshooting the root from
        // both sides, where a station's load jumps as a meniscus crosses a
        // node), down to 1/16.
        let mut relax: f64 = 1.0;
        let mut prev_r = f64::NAN;
        let mut converged = false;
        let mut full_rheology = false;
        let mut iterations = 0;
        // Why the last iterate was not accepted: a film failure's message,
        // or the residuals (formatted only should the step fail).
        let mut last_film_failure: Option<String> = None;
        let mut last_residuals = (f64::NAN, f64::NAN, f64::NAN);
        // The last iterate, if it was solved and settled with its balance
        // within the coupling tolerance and the iterates no longer moving
        // (for the last try of a rigid ring's step, below).
        let mut stalled: Option<f64> = None;
        // Whether the bracket ever collapsed onto a film with no finite
        // pressure: the root lies where the film has none (the load
        // capacity), also if later iterates (a shape still moving) wander.
        let mut capacity_seen = false;
        // The films of the solved iterates closest to the root from either
        // side, kept only on a step's last try (`fold_mix`): the ends of a
        // fold the bracket may close onto.
        let mut fold_ends: [Option<FoldEnd>; 2] = [None, None];
        // |r| of the last settled iterate (N), for the last try's bisection.
        let mut prev_abs_r = f64::INFINITY;
        // ∂u̇/∂u of Newmark's velocity update: the same for every station.
        let dudot_du = self.modal.newmark_velocity(dt, 0.0, 0.0, 0.0, 0.0).1;
        for it in 1..=MAX_COUPLING_ITERATIONS {
            iterations = it;
            let ubar = self.mean(&self.work.u);
            let lagged = it <= 8 && !full_rheology;
            self.station_states(ctx, bc, &rates, h, dudot_du, lagged);
            match self.solve_films() {
                Ok(()) => {}
                Err(e) if e.is_unbounded_pressure() => {
                    // Some station's film has no finite pressure at this
                    // iterate: back off towards the last good iterate (or
                    // open the film) and try again.
                    damp = (0.5 * damp).max(1.0 / 64.0);
                    last_film_failure = Some(e.to_string());
                    stalled = None;
                    if lagged {
                        // A lagged rheology update may fail where the
                        // converged one would not: converge it from now on.
                        full_rheology = true;
                    } else if self.rigid || du_prev < BRACKET_RESET {
                        // With the rheology converged, a film with no finite
                        // pressure is a film closed beyond the one that
                        // carries the load (the piezo-viscous pole): this
                        // smallest clearance is below the root.
                        let offset =
                            offset_of(&self.bore_gap, &self.work.u, ubar) + self.approach_m;
                        let c_fail = (h + offset).max(CLEARANCE_FLOOR_M);
                        if bracket.0.is_none_or(|lo| c_fail > lo) {
                            bracket.0 = Some(c_fail);
                        }
                        capacity_seen |= bracket_collapsed(bracket);
                        // A rigid ring's bracket closed to round-off (or
                        // crossed) by a film failure: as below, no later
                        // iterate can do better.
                        if self.rigid && bracket_closed(bracket) {
                            break;
                        }
                        match bracket {
                            (Some(lo), Some(hi)) if lo < hi => {
                                h = (lo * hi).sqrt() - offset;
                                continue;
                            }
                            // No upper bound yet: the root lies above this
                            // failure, and above the last good iterate too
                            // if that one was no larger (a lagged rheology's
                            // film may solve where the converged one has no
                            // finite pressure): grow the smallest clearance.
                            (Some(lo), None)
                                if last_good.is_none_or(|h_ok| h_ok + offset <= lo) =>
                            {
                                h = 2.0 * lo - offset;
                                continue;
                            }
                            _ => {}
                        }
                    }
                    match last_good {
                        Some(h_ok) => {
                            h = 0.5 * (h + h_ok);
                            for j in 0..n {
                                self.work.u[j] = 0.5 * (self.work.u[j] + self.work.u_good[j]);
                            }
                        }
                        None => h += 0.5 * h.max(1e-8),
                    }
                    continue;
                }
                Err(cause) => {
                    return Err(SolveError::Film {
                        crank_deg: ctx.crank_deg,
                        cause,
                    })
                }
            }
            last_good = Some(h);
            self.work.u_good.copy_from_slice(&self.work.u);
            damp = (2.0 * damp).min(1.0);
            let Residual {
                r,
                dr,
                total,
                settled,
            } = self.balance(applied, h, &rates, dudot_du);
            let scale = self.total_len * applied.abs().max(total / self.total_len);
            let dh = if dr > 0.0 { -r / dr } else { 0.0 };
            // Keep the smallest clearance positive: it may shrink at most 5×
            // (or grow 5×) in one iteration. With elastic surfaces the
            // measure is c_min + H (the clearance is the rigid-body
            // approach, which may be negative: `approach::approach_per_load_m`).
            let offset = offset_of(&self.bore_gap, &self.work.u, ubar) + self.approach_m;
            let c_min = (h + offset).max(CLEARANCE_FLOOR_M);
            // Only an evaluation with converged rheology bounds the root: a
            // lagged piezo-viscous update can overshoot the load by orders
            // of magnitude near a high spot and would poison the bracket.
            if settled {
                if self.rigid || du_prev < BRACKET_RESET {
                    // The new bound replaces an opposite one it crosses: the
                    // smallest clearance of a slightly different shape (the
                    // deflection still moves within BRACKET_RESET) is not
                    // the same measure, and bisecting a crossed bracket
                    // held the iterates in a two-cycle around it.
                    if r < 0.0 {
                        bracket.0 = Some(c_min);
                        if bracket.1.is_some_and(|hi| hi <= c_min) {
                            bracket.1 = None;
                        }
                    } else {
                        bracket.1 = Some(c_min);
                        if bracket.0.is_some_and(|lo| lo >= c_min) {
                            bracket.0 = None;
                        }
                    }
                    if self.fold_mix && self.rigid {
                        fold_ends[usize::from(r >= 0.0)] = Some(self.fold_end(c_min, h, r, scale));
                    }
                } else {
                    bracket = (None, None);
                }
            }
            let mut h_new = (h + dh).max(0.2 * c_min - offset).min(5.0 * c_min - offset);
            if let (Some(lo), Some(hi)) = bracket {
                let c_new = h_new + offset;
                // On a step's last try, a Newton step that has not halved
                // the residual since the last one is replaced by bisection
                // too (safeguarded Newton): the balance's slope from the
                // films' tangents can overstate the secant many times
                // (where a station is near a fold of its film), and the
                // iterates then crawl inside the bracket until the
                // iterations are spent.
                let crawling = self.fold_mix && settled && r.abs() > 0.5 * prev_abs_r;
                if crawling || !(c_new > lo && c_new < hi) {
                    h_new = (lo * hi).sqrt() - offset;
                }
            }
            if settled {
                prev_abs_r = r.abs();
            }
            self.ring_update(dt, applied, h, h_new)?;
            // Convergence of the deflection Δ = −(u − ū): the mean ū is
            // carried by h_m and does not reach the film.
            let ubar_new = self.mean(&self.work.u_new);
            let dmax = self
                .work
                .u_new
                .iter()
                .map(|v| (v - ubar_new).abs())
                .fold(0.0, f64::max);
            let du = self
                .work
                .u_new
                .iter()
                .zip(&self.work.u)
                .map(|(a, b)| ((a - ubar_new) - (b - ubar)).abs())
                .fold(0.0, f64::max);
            let du_rel = du / dmax.max(0.01 * h.abs()).max(1e-15);
            du_prev = du_rel;
            let dl_rel = ((total - prev_total) / total).abs();
            // The joint iteration converges linearly; the global balance is
            // held to a tenth of the coupling tolerance (or the preset's
            // balance tolerance, if looser).
            let mut balanced = r.abs() <= self.rc.tol.max(0.1 * COUPLING_TOL) * scale;
            // A bracket shrunk to round-off with the residual still above
            // the tolerance: the load jumps at the root (a cavitation
            // active-set flip, a lagged rheology settling differently on
            // either side), so no clearance balances it better. Accepted
            // when the jump is below JUMP_TOL of the load.
            if bracket_closed(bracket) && r.abs() <= self.jump_accept * scale {
                balanced = true;
                jump = r / scale;
            }
            last_film_failure = None;
            if settled {
                let r_rel = r / scale;
                if r_rel * prev_r < 0.0 && r_rel.abs() > 0.5 * prev_r.abs() {
                    relax = (0.5 * relax).max(1.0 / 16.0);
                }
                prev_r = r_rel;
            }
            last_residuals = (r.abs() / scale, dl_rel, du_rel);
            stalled = (settled
                && r.abs() <= COUPLING_TOL * scale
                && dl_rel < COUPLING_TOL
                && du_rel < COUPLING_TOL)
                .then_some(h);
            let coupled = balanced && du_rel < COUPLING_TOL && dl_rel < COUPLING_TOL;
            if coupled && settled {
                converged = true;
                break;
            }
            // A rigid ring's bracket shrunk to round-off with the load
            // still jumping across it by more than it may: no later iterate
            // lies outside it, so none can do better. The try ends here
            // (the caller steps down, or mixes across the fold) instead of
            // spending the rest of its iterations inside the bracket.
            if self.rigid && settled && !balanced && bracket_closed(bracket) {
                break;
            }
            // Coupled but the lagged rheology still moving: converge it at
            // the next evaluation instead of one update per iteration.
            full_rheology |= coupled;
            prev_total = total;
            // A rigid ring's step inside a bracket (Newton's, or its
            // bisection) is taken whole: the relaxation that calms the
            // flexible ring's joint iteration only slowed the bisection
            // across a jump of the load to a sixteenth of the bracket per
            // iteration, and the bracket needed 150 iterations to close.
            let bracketed = matches!(bracket, (Some(_), Some(_)));
            let mut alpha: f64 = if self.rigid && bracketed {
                damp
            } else {
                damp * relax
            };
            // Under-relax when the update would close any station's film by
            // more than 5× in one iteration (a violent first step, say).
            let ubar_cur = ubar;
            for j in 0..n {
                let c_now = h - (self.work.u[j] - ubar_cur) + self.bore_gap[j] + self.approach_m;
                let c_next =
                    h_new - (self.work.u_new[j] - ubar_new) + self.bore_gap[j] + self.approach_m;
                if c_next < 0.2 * c_now {
                    alpha = alpha.min(0.8 * c_now / (c_now - c_next));
                }
            }
            h += alpha * (h_new - h);
            for j in 0..n {
                self.work.u[j] += alpha * (self.work.u_new[j] - self.work.u[j]);
            }
        }
        // The load's jump across a fold of a film, where the step was
        // balanced by mixing the films on either side (0: not so).
        let mut fold_jump = 0.0;
        if !converged {
            // On a rigid ring's last try, a balance that has stalled within
            // the coupling tolerance (campaign case 106 in its second cycle:
            // 1.2e−5 of the load left against the 1e−5 sought, with the
            // asperities carrying 98 % of the tightest station's load, whose
            // steep contact law leaves the films' load a little noise) is
            // accepted at its last solved iterate, as the flexible ring's
            // coupling would be.
            let mixed = if self.fold_mix {
                stalled.map(|h_last| (h_last, 0.0)).or_else(|| {
                    self.mix_across_fold(ctx, bc, &rates, dudot_du, applied, bracket, fold_ends)
                })
            } else {
                None
            };
            let Some((h_mixed, jump_size)) = mixed else {
                return Err(self.step_failure(
                    ctx,
                    &StepEnd {
                        h,
                        bracket,
                        capacity_seen,
                        last_film_failure,
                        last_residuals,
                        iterations,
                    },
                ));
            };
            h = h_mixed;
            fold_jump = jump_size;
            jump = 0.0;
        }
        self.accept_step(ctx, h, applied, iterations, fold_jump == 0.0, frame);
        // Recorded only beyond the coupling's own tolerance.
        frame.load_jump_fraction = if jump.abs() > JUMP_TOL { jump } else { 0.0 };
        frame.fold_jump_fraction = fold_jump;
        Ok(())
    }

    /// The rigid ring's balance across a fold of a film's load: the
    /// clearance bracket has shrunk to 1e−6 of itself and the ring's load
    /// jumps across it from too much (r < 0) to too little (r > 0). A film
    /// held open by its deflection on one side and collapsed onto its
    /// asperities on the other (two solutions at one clearance,
    /// docs/model.md §12.3): the balance's root lies on the branch between
    /// them, on which the load grows with the clearance and which a
    /// clearance-prescribed solve cannot reach. With the ring's stations
    /// each standing for an arc of it, the continuous ring would pass the
    /// fold one point of its arc at a time: so the stations are given the
    /// mix of the films at the two ends that balances the ring, a share
    /// φ = r_lo/(r_lo − r_hi) of their arc on the upper end's film
    /// ([`StationLoads::mixed`]; the stations that do not jump are the same
    /// film at both ends, to the ends' distance). The ends are the solved
    /// iterates `ends` nearest the bracket from below and above (`fold_end`);
    /// where the bracket's lower bound was a film with no finite pressure
    /// (the middle branch), the lower end is solved below it instead,
    /// [`FOLD_SEARCH`] steps ×4 from 1e−6 of the clearance, where only the
    /// film held open remains. Either end must lie within [`FOLD_WIDTH`] σ
    /// of the bracket. Swift–Stieber films only (a mass-conserving film's
    /// state is not a mix). Returns the ring's h and the jump
    /// (r_hi − r_lo, relative to the load), or None where the step's own
    /// error stands.
    #[allow(clippy::too_many_arguments)]
    fn mix_across_fold(
        &mut self,
        ctx: &StepContext,
        bc: &Boundary,
        rates: &Rates,
        dudot_du: f64,
        applied: f64,
        bracket: (Option<f64>, Option<f64>),
        ends: [Option<FoldEnd>; 2],
    ) -> Option<(f64, f64)> {
        let (Some(c_lo), Some(c_hi)) = bracket else {
            return None;
        };
        if !self.rigid
            || !bracket_collapsed(bracket)
            || self.stations.iter().any(|s| s.is_mass_conserving())
        {
            return None;
        }
        let width = FOLD_WIDTH * self.rc.sigma;
        let near = |e: &FoldEnd| (e.c - c_lo).abs().max((e.c - c_hi).abs()) <= width;
        let [lo, hi] = ends;
        let hi = hi.filter(|e| near(e) && e.r > 0.0)?;
        let lo = match lo.filter(|e| near(e) && e.r < 0.0) {
            Some(e) => e,
            None => self.fold_end_below(ctx, bc, rates, dudot_du, applied, c_lo, c_hi - width)?,
        };
        let share_hi = lo.r / (lo.r - hi.r);
        for j in 0..self.work.u.len() {
            self.work.loads[j] = StationLoads::mixed(&lo.loads[j], &hi.loads[j], share_hi);
        }
        let h = (1.0 - share_hi) * lo.h + share_hi * hi.h;
        Some((h, (hi.r - lo.r) / hi.scale))
    }

    /// The films of the iterate just solved and balanced, with their
    /// friction, as an end of a fold (see `mix_across_fold`): at smallest
    /// clearance `c` (m), ring clearance `h` (m), residual `r` and its
    /// scale (N).
    fn fold_end(&mut self, c: f64, h: f64, r: f64, scale: f64) -> FoldEnd {
        // The friction is not part of the balance: filling it in here
        // changes no iterate.
        self.station_frictions();
        FoldEnd {
            c,
            h,
            r,
            scale,
            loads: self.work.loads.clone(),
        }
    }

    /// A fold's lower end solved below the bracket's lower bound `c_lo`
    /// (m), down to `c_floor`: the first solved iterate with too much load
    /// (r < 0) of [`FOLD_SEARCH`] ×4 steps from 1e−6 of `c_lo`.
    #[allow(clippy::too_many_arguments)]
    fn fold_end_below(
        &mut self,
        ctx: &StepContext,
        bc: &Boundary,
        rates: &Rates,
        dudot_du: f64,
        applied: f64,
        c_lo: f64,
        c_floor: f64,
    ) -> Option<FoldEnd> {
        let ubar = self.mean(&self.work.u);
        let offset = offset_of(&self.bore_gap, &self.work.u, ubar) + self.approach_m;
        for a in 0..FOLD_SEARCH {
            let c = c_lo * (1.0 - 1e-6 * 4f64.powi(a));
            if c < c_floor {
                return None;
            }
            let h = c - offset;
            self.station_states(ctx, bc, rates, h, dudot_du, false);
            if self.solve_films().is_err() {
                continue;
            }
            let res = self.balance(applied, h, rates, dudot_du);
            if res.settled && res.r < 0.0 {
                let scale = self.total_len * applied.abs().max(res.total / self.total_len);
                return Some(self.fold_end(c, h, res.r, scale));
            }
        }
        None
    }

    /// Each station's friction (and contact length) from its film just
    /// solved, into its loads; a station sharing an earlier one's film
    /// (rep[j] < j) shares its loads.
    fn station_frictions(&mut self) {
        for j in 0..self.work.u.len() {
            let r = self.work.rep[j];
            if r == j {
                self.stations[j].friction(&self.work.states[j], &mut self.work.loads[j]);
            } else {
                self.work.loads[j] = self.work.loads[r];
            }
        }
    }

    /// Phase 1, the start of a step: the bore where the ring is now, the
    /// applied load, the ring's start-of-step motion at the stations, and
    /// the first iterate (the predicted clearance, the deflection
    /// extrapolated from the ring's velocity).
    fn begin_step(&mut self, ctx: &StepContext, bc: &Boundary) -> Result<StepStart, SolveError> {
        // The bore where the ring is now (z = s, dz/dt = ds/dt = −U).
        self.set_position(
            ctx.displacement_m,
            -ctx.sliding_m_s,
            ctx.elastic_pressure_pa * self.rc.b_m,
        );
        for s in &mut self.stations {
            s.set_time_step(ctx.dt_s);
        }
        // The bore's tightest point must start with a film too.
        let tightest = self.bore_gap.iter().copied().fold(0.0, f64::min);
        if self.history.h1.is_none() {
            self.history.push(START_CLEARANCE_M - tightest, ctx.dt_s);
        }
        let dt = ctx.dt_s;
        let rates = self.history.rates(dt);
        let applied = self
            .rc
            .applied_n_per_m(ctx.elastic_pressure_pa, bc.p_back_pa);
        // The whole ring's load on the station with the shortest arc.
        let min_trib = self.trib.iter().copied().fold(f64::INFINITY, f64::min);
        self.approach_m = self.rc.approach_per_load * applied.abs() * self.total_len / min_trib;
        self.modal
            .radial_displacement_into(&self.state, &mut self.work.u_old)
            .map_err(SolveError::Ring)?;
        self.modal
            .radial_velocity_into(&self.state, &mut self.work.udot_old)
            .map_err(SolveError::Ring)?;
        self.modal
            .radial_acceleration_into(&self.state, &mut self.work.uddot_old)
            .map_err(SolveError::Ring)?;
        // Predict the deflection from the ring's velocity (first-order
        // extrapolation): fewer coupling iterations than starting from u_old.
        let n = self.work.u.len();
        for j in 0..n {
            self.work.u[j] = self.work.u_old[j] + dt * self.work.udot_old[j];
        }
        // The predicted clearance, extrapolated as the smallest one
        // (`History::predict_shifted`), and at least one that leaves a film
        // at the tightest station.
        let ubar0 = self.mean(&self.work.u);
        let offset = offset_of(&self.bore_gap, &self.work.u, ubar0);
        let h = self
            .history
            .predict_shifted(offset + self.approach_m)
            .unwrap_or(START_CLEARANCE_M)
            .max(1e-8 - offset);
        Ok(StepStart {
            dt,
            rates,
            applied,
            h,
        })
    }

    /// Phase 2, the station states of an iterate (h, u): each station's
    /// clearance and squeeze (Newmark's velocity of u), and which stations
    /// share a film solve. `lagged`: one rheology update per solve.
    fn station_states(
        &mut self,
        ctx: &StepContext,
        bc: &Boundary,
        rates: &Rates,
        h: f64,
        dudot_du: f64,
        lagged: bool,
    ) {
        let (n, dt) = (self.work.u.len(), ctx.dt_s);
        let ubar = self.mean(&self.work.u);
        for j in 0..n {
            self.work.udot[j] = self
                .modal
                .newmark_velocity(
                    dt,
                    self.work.u[j],
                    self.work.u_old[j],
                    self.work.udot_old[j],
                    self.work.uddot_old[j],
                )
                .0;
        }
        let udotbar = self.mean(&self.work.udot);
        self.work.states.clear();
        for j in 0..n {
            let c = (h - (self.work.u[j] - ubar) + self.bore_gap[j])
                .max(CLEARANCE_FLOOR_M - self.approach_m);
            self.work.states.push(StationState {
                clearance_m: c,
                squeeze_m_s: rates.velocity(h) - (self.work.udot[j] - udotbar) + self.bore_rate[j],
                dsqueeze_dclearance_1_s: dudot_du,
                sliding_m_s: ctx.sliding_m_s,
                p_top_pa: bc.p_top_pa,
                p_bot_pa: bc.p_bot_pa,
                p_cav_pa: self.rc.p_cav,
                rheology: ctx.rheology,
                piezo: self.rc.piezo,
                // Lagged rheology (one Newton update per coupling
                // iteration); converged at every evaluation once the
                // coupling has converged, or should it linger (an
                // active-set flip-flop between lagged iterations).
                rheology_iterations: if lagged { 1 } else { 0 },
            });
        }
        group_same_states(&self.work.states, dt, &mut self.work.rep);
        // Mass-conserving films share a solve only with the same film
        // fraction to start from.
        for j in 0..n {
            let r = self.work.rep[j];
            if r != j {
                let same = match (
                    self.stations[j].committed_film_fraction(),
                    self.stations[r].committed_film_fraction(),
                ) {
                    (Some(a), Some(b)) => a == b,
                    _ => true,
                } && (!self.stations[j].committed_deformation().in_use()
                    || self.stations[j]
                        .committed_deformation()
                        .agrees_with(self.stations[r].committed_deformation(), SAME_STATE_TOL));
                if !same {
                    self.work.rep[j] = j;
                }
            }
        }
    }

    /// Phase 3, the films of the iterate at every station that is its own
    /// representative (in parallel), the loads copied to the others.
    fn solve_films(&mut self) -> Result<(), FilmError> {
        solve_stations(
            &mut self.stations,
            &self.work.states,
            &self.work.rep,
            &mut self.work.loads,
            &mut self.work.solve_cost_s,
        )
    }

    /// Phase 4, the global balance of the iterate: the residual
    /// r = Σ ℓ_j (applied + elastic departure − w_j) + m' L ḧ (N), its slope
    /// with h, the films' total load (N) and whether their rheology has
    /// settled; the films' stiffness k_j as the ring's foundation.
    ///
    /// The films are solved with their squeeze rate moving with the
    /// clearance at Newmark's ∂u̇/∂u (`dudot_du`), the rate at which a
    /// station's own deflection moves it, so that k_j is the foundation the
    /// ring's matrix needs. The slope of r with h is another: h moves every
    /// squeeze rate at the clearance history's rate ∂ḣ/∂h (`rates.a`), so
    /// each film's slope there is dw_j/dc + (rates.a − ∂u̇/∂u) dw_j/dq
    /// (`FilmSummary::dload_dsqueeze`, 0 where a film does not give it).
    /// With Newmark's ∂u̇/∂u = 2/Δt against BDF2's 3/(2Δt) the foundation
    /// overstated the slope of a squeeze-dominated film by about a quarter,
    /// and the update of h converged linearly (by about 0.2 per iteration).
    fn balance(&mut self, applied: f64, h: f64, rates: &Rates, dudot_du: f64) -> Residual {
        let n = self.work.u.len();
        let mut r = 0.0;
        let mut dr = 0.0;
        let mut total = 0.0;
        let mut settled = true;
        for j in 0..n {
            let l = &self.work.loads[j];
            let w = l.w_hydro + l.w_asperity;
            self.work.k[j] = foundation_stiffness(-(l.dw_hydro + l.dw_asperity), self.k_cap);
            let k_h = foundation_stiffness(
                -(l.dw_hydro + l.dw_asperity + (rates.a - dudot_du) * l.film.dload_dsqueeze),
                self.k_cap,
            );
            r += self.trib[j] * (applied + self.elastic_extra[j] - w);
            dr += self.trib[j] * k_h;
            total += self.trib[j] * w;
            settled &= l.film.rheology_change < 1e-6;
        }
        r += self.rc.m_per_len * self.total_len * rates.acceleration(h);
        dr += self.rc.m_per_len * self.total_len * rates.c;
        Residual {
            r,
            dr,
            total,
            settled,
        }
    }

    /// Phase 5, the ring's update: re-stepped from its start-of-step state
    /// under the films' loads linearised about the iterate (k_j as a
    /// restoring foundation), for the clearance `h_new`; into `u_new`.
    fn ring_update(&mut self, dt: f64, applied: f64, h: f64, h_new: f64) -> Result<(), SolveError> {
        let n = self.work.u.len();
        for j in 0..n {
            let f = applied + self.elastic_extra[j]
                - self.work.loads[j].w_hydro
                - self.work.loads[j].w_asperity;
            self.work.load[j] = f + self.work.k[j] * (h_new - h) + self.work.k[j] * self.work.u[j];
        }
        if self.rigid {
            self.work.u_new.iter_mut().for_each(|v| *v = 0.0);
        } else {
            self.modal
                .step_into(
                    &self.state,
                    dt,
                    &self.work.load,
                    &self.work.k,
                    &self.work.zeros,
                    &mut self.work.ws,
                    &mut self.work.next,
                )
                .map_err(SolveError::Ring)?;
            self.modal
                .radial_displacement_into(&self.work.next, &mut self.work.u_new)
                .map_err(SolveError::Ring)?;
        }
        Ok(())
    }

    /// Phase 6, the accepted step: the ring's new state, the clearance
    /// history, the stations' friction (`with_friction`; else already in
    /// the loads, as for a step mixed across a fold) and the frame's ring
    /// values.
    fn accept_step(
        &mut self,
        ctx: &StepContext,
        h: f64,
        applied: f64,
        iterations: u32,
        with_friction: bool,
        frame: &mut Frame,
    ) {
        let (n, dt) = (self.work.u.len(), ctx.dt_s);
        // Accept: the loads were evaluated at (h, u); the ring state from them.
        if !self.rigid {
            std::mem::swap(&mut self.state, &mut self.work.next);
        }
        self.history.push(h, dt);
        let ubar = self.mean(&self.work.u);
        let mut sums = StationLoads::default();
        let mut h_min = f64::INFINITY;
        let mut h_contact_min = f64::INFINITY;
        let mut j_min = 0;
        if with_friction {
            self.station_frictions();
        }
        for j in 0..n {
            self.work.delta[j] = -(self.work.u[j] - ubar);
            let l = self.work.loads[j];
            let w = self.trib[j] * self.rc.circ / self.total_len;
            sums.w_hydro += w * l.w_hydro;
            sums.w_asperity += w * l.w_asperity;
            sums.friction_viscous += w * l.friction_viscous;
            sums.friction_boundary += w * l.friction_boundary;
            sums.film.p_max_pa = sums.film.p_max_pa.max(l.film.p_max_pa);
            if l.h_min_m < h_min {
                h_min = l.h_min_m;
                j_min = j;
            }
            h_contact_min = h_contact_min.min(l.h_contact_min_m);
        }
        frame.h_m_m = h;
        frame.h_min_m = h_min;
        frame.h_contact_min_m = h_contact_min;
        frame.lambda_min = h_min / self.rc.sigma;
        frame.w_hydro_n = sums.w_hydro;
        frame.w_asperity_n = sums.w_asperity;
        frame.load_applied_n = applied * self.rc.circ;
        frame.friction_viscous_n = sums.friction_viscous;
        frame.friction_boundary_n = sums.friction_boundary;
        frame.p_max_film_pa = sums.film.p_max_pa;
        frame.balance_iterations = iterations;
        frame.coupling_iterations = iterations;
        frame.ring_strain_energy_j = if self.rigid {
            f64::NAN
        } else {
            self.modal.strain_energy_j(&self.state).unwrap_or(f64::NAN)
        };
        frame.deflection_at_hmin_m = self.work.delta[j_min];
        frame.deflection_max_m = self.work.delta.iter().map(|v| v.abs()).fold(0.0, f64::max);
        // The mass-conserving films: the oil values of the step, then each
        // station's film fraction (its representative's) to start the next.
        let scale = self.rc.circ / self.total_len;
        crate::model::oil_film::fill_oil_frame(
            self.work
                .rep
                .iter()
                .zip(&self.trib)
                .map(|(&r, &l)| (l * scale, &self.stations[r])),
            ctx.sliding_m_s,
            ctx.rheology.density_kg_m3(0.0),
            frame,
        );
        for j in 0..n {
            let r = self.work.rep[j];
            if r == j {
                self.stations[j].commit_step();
            } else {
                // rep[j] < j: its film fraction is already committed.
                let (done, rest) = self.stations.split_at_mut(j);
                if let Some(theta) = done[r].committed_film_fraction() {
                    rest[0].set_committed_film_fraction(theta);
                }
                if done[r].committed_deformation().in_use() {
                    rest[0].set_committed_deformation(done[r].committed_deformation());
                }
            }
        }
    }

    /// Why a step did not converge: out of load capacity where the
    /// balance's root lies where the film has no finite pressure (bracket
    /// collapsed onto a film failure at any iteration, `capacity_seen`, or
    /// film failures to the end), else
    /// the coupling's last residuals.
    fn step_failure(&self, ctx: &StepContext, end: &StepEnd) -> SolveError {
        let StepEnd {
            h,
            bracket,
            capacity_seen,
            ref last_film_failure,
            last_residuals,
            iterations,
        } = *end;
        let n = self.work.u.len();
        // Out of load capacity: the balance's root lies where the
        // film has no finite pressure (bracket collapsed onto a film
        // failure, or film failures to the end), with the load short.
        let collapsed = bracket_collapsed(bracket);
        let ubar = self.mean(&self.work.u);
        let tightest = (0..n)
            .map(|j| (j, h - (self.work.u[j] - ubar) + self.bore_gap[j]))
            .fold((0, f64::INFINITY), |a, b| if b.1 < a.1 { b } else { a });
        // A bracket shrunk to 1e−9 between two finite mass-conserving
        // films: the load jumps (two solutions of the discrete film). (Shrunk
        // only to 1e−6, the iterations spent, or with Swift–Stieber films,
        // the load rises steeply towards a rigid-surface film's largest
        // load: the load capacity below; on a finer grid such runs stop
        // there.)
        let mass_conserving = self.stations.iter().any(|s| s.is_mass_conserving());
        let jumped = mass_conserving && bracket_closed(bracket);
        if last_film_failure.is_none() && jumped && last_residuals.0 > self.jump_accept {
            return SolveError::LoadJump {
                crank_deg: ctx.crank_deg,
                film_um: tightest.1.max(0.0) * 1e6,
                unbalanced: last_residuals.0,
            };
        }
        if last_film_failure.is_some()
            || capacity_seen
            || (collapsed && last_residuals.0 > self.jump_accept)
        {
            let (j_tight, mut c_tight) = tightest;
            // With elastic surfaces the clearance is the rigid-body approach
            // (it may be negative, or far from the film where the iterate
            // was a bracket's bound): report the station's deformed film,
            // 0 where it is in full contact (h_min = max(h_c, 0)).
            if self.approach_m > 0.0 {
                if let Some(l) = self.work.loads.get(j_tight).filter(|l| is_solved(l)) {
                    c_tight = l.h_min_m;
                }
            }
            return SolveError::LoadCapacity {
                crank_deg: ctx.crank_deg,
                theta_deg: self.theta[j_tight].to_degrees(),
                film_um: c_tight.max(0.0) * 1e6,
                unbalanced: last_film_failure.is_none().then_some(last_residuals.0),
                situation: CapacitySituation {
                    elastic_surfaces: self.stations.iter().any(|s| s.is_elastic()),
                    flexible_ring: !self.rigid,
                    round_bore: self.bore_gap.iter().all(|&g| g == 0.0),
                    starved: self.stations.iter().any(|s| s.oil_supply_m().is_some()),
                },
            };
        }
        SolveError::Coupling {
            crank_deg: ctx.crank_deg,
            reason: match last_film_failure {
                Some(e) => format!(
                    "after {iterations} iterations: a station's film pressure had no finite solution ({e}){}",
                    self.thinnest_film_note()
                ),
                None => format!(
                    "after {iterations} iterations: balance residual {:.2e} of the load, load change {:.2e}, deflection change {:.2e}{}",
                    last_residuals.0,
                    last_residuals.1,
                    last_residuals.2,
                    self.thinnest_film_note()
                ),
            },
        }
    }

    /// Where the last iterate's films were thinnest, for a failed
    /// coupling's message: "; the thinnest film, at θ = 212° from the gap,
    /// is 0.0016 µm (λ = 0.004), the asperities carrying 10 % of its
    /// load", or, where the contact film (the mean planes' separation) is
    /// negative, that the surfaces are in full contact there and by how
    /// much their mean planes overlap. Empty where no station has a solved
    /// film ([`is_solved`]).
    pub(super) fn thinnest_film_note(&self) -> String {
        let Some((j, l)) = self
            .work
            .loads
            .iter()
            .enumerate()
            .filter(|(_, l)| l.h_contact_min_m.is_finite() && is_solved(l))
            .min_by(|a, b| a.1.h_contact_min_m.total_cmp(&b.1.h_contact_min_m))
        else {
            return String::new();
        };
        let total = l.w_hydro + l.w_asperity;
        let share = if total > 0.0 {
            format!(
                ", the asperities carrying {:.0} % of its load",
                100.0 * l.w_asperity / total
            )
        } else {
            String::new()
        };
        let theta = self.theta.get(j).map_or(f64::NAN, |t| t.to_degrees());
        let (hc, lambda) = (l.h_contact_min_m, l.h_contact_min_m / self.rc.sigma);
        if hc < 0.0 {
            format!(
                "; at θ = {theta:.0}° from the gap the surfaces are in full contact (their mean planes {:.4} µm past each other, λ = {lambda:.3}){share}",
                -hc * 1e6
            )
        } else {
            format!(
                "; the thinnest film, at θ = {theta:.0}° from the gap, is {:.4} µm (λ = {lambda:.3}){share}",
                hc * 1e6
            )
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ring() -> FlexibleRing {
        let text = include_str!("../../../presets/crf450r_motored.toml");
        let lp = crate::preset::parse_preset("crf450r_motored.toml", text, "presets".into(), &[])
            .expect("preset parses");
        let p = crate::preset::to_params(&lp).expect("preset is valid");
        FlexibleRing::new(&p, false).expect("ring")
    }

    /// A failed coupling's message names the station with the thinnest
    /// contact film, its λ = h_c/σ (σ = 0.4 µm in the preset) and the
    /// asperities' share of its load; past full contact it says so.
    #[test]
    fn the_failure_note_names_the_thinnest_film_and_its_asperity_share() {
        let mut r = ring();
        assert_eq!(r.thinnest_film_note(), "", "no films yet: no note");
        let n = r.theta.len();
        let film = |hc: f64, wh: f64, wa: f64| StationLoads {
            h_min_m: hc.max(0.0),
            h_contact_min_m: hc,
            w_hydro: wh,
            w_asperity: wa,
            ..StationLoads::default()
        };
        r.work.loads = (0..n).map(|_| film(1e-6, 1e3, 0.0)).collect();
        let j = n / 4;
        r.work.loads[j] = film(2e-8, 3e3, 1e3);
        let note = r.thinnest_film_note();
        let theta = r.theta[j].to_degrees();
        assert_eq!(
            note,
            format!(
                "; the thinnest film, at θ = {theta:.0}° from the gap, is 0.0200 µm (λ = 0.050), the asperities carrying 25 % of its load"
            )
        );
        r.work.loads[j] = film(-3.2e-7, 1e3, 3e3);
        let note = r.thinnest_film_note();
        assert!(
            note.contains("full contact (their mean planes 0.3200 µm past each other, λ = -0.800), the asperities carrying 75 %"),
            "{note}"
        );
    }
}
