//! Model (ii): the flexible ring (docs/model.md §3, §9; seed eqs. 24–25).
//!
//! The ring is the free–free curved beam of `physics::ring` (C¹ curved-beam
//! finite elements over the arc outside the end gap, modal superposition of
//! the 3 rigid-body and the lowest flexible modes, Newmark's method with a
//! little numerical dissipation, [`NEWMARK_DISSIPATION`]). The film is solved at every node ("station") of the ring
//! mesh, with the local clearance
//!
//! ```text
//! c(θ) = h_m + Δ(θ),   Δ = −(u − ū)   (u outward, ū its mean over the arc)
//! ```
//!
//! and the radial load per unit length f_R(θ) = (p_e(θ) + P_back) b − w_h − w_a
//! drives the ring. p_e(θ) = p̄_e (1 + Σ a_n cos n θ) is the installed
//! contact pressure of the ring's free shape (uniform for the
//! uniform-pressure ring, docs/model.md §7); the round installed ring is the
//! reference state, so its pre-stress balances p_e(θ) exactly in a rigid
//! round bore and only departures from that load deflect it. h_m follows from the global balance (the ring's mean
//! radial motion, with its inertia), the deflection from the ring's
//! dynamics.
//!
//! # Coupling at each crank step
//!
//! A joint Newton iteration: the films at all stations are solved at the
//! current (h_m, u); each returns its stiffness k_j = −∂(w_h + w_a)/∂c
//! (including the squeeze through Newmark's velocity update,
//! [`ModalRing::newmark_velocity`]).
//! h_m is corrected by the global Newton step, and the ring is re-stepped
//! from its start-of-step state with the loads linearised about the current
//! iterate (k_j as a restoring foundation). The step is accepted when the
//! global balance holds to the balance tolerance and the total load and the
//! deflection change by less than 1e−4 relative between iterations.

use super::error::SolveError;
use super::frame::{FieldFrame, Frame};
use super::history::History;
use super::params::Params;
use super::rigid::Boundary;
use super::ring_constants::RingConstants;
use super::step_context::StepContext;
use crate::physics::bore::BoreDistortion;
use crate::physics::conjunction::{Conjunction, StationLoads, StationState};
use crate::physics::lubricant::Lubricant;
use crate::physics::ring::{
    Closure, ModalRing, ModalState, ModalWorkspace, RingGeometry, RingModel,
};

/// Coupling tolerance on the relative change of load and deflection.
pub const COUPLING_TOL: f64 = 1e-4;
const MAX_COUPLING_ITERATIONS: u32 = 200;

/// Numerical dissipation α of the ring's Newmark integration (γ = ½ + α,
/// β = (1 + α)²/4). On the film the ring's modes sit at ≈ 9 kHz and above
/// (film stiffness ~1e8 N/m² over m' ≈ 0.03 kg/m) while a 1° crank step at
/// 2000 rpm resolves 6 kHz at most; average acceleration (α = 0) would keep
/// any oscillation of those modes — from the start-up or the coupling
/// iteration's tolerance — ringing step to step for ever (its spectral
/// radius tends to 1 as ω Δt → ∞) and the reported strain energy would
/// carry it. α = 0.1 damps them within a few tens of steps; the quasi-static
/// deflection, which is what the film sees, is unchanged.
pub const NEWMARK_DISSIPATION: f64 = 0.1;

/// The film stiffness handed to the ring is capped at this many composite
/// moduli E' (N/m² per unit length and clearance): an elastic line contact
/// is never stiffer than about E' (its compliance grows with the log of the
/// contact width), so a larger value can only come from a rigid-surface
/// piezo-viscous film near its singularity (values of 1e32 N/m² were seen)
/// and would wreck the conditioning of the ring's Newmark matrix.
pub const FOUNDATION_CAP_MODULI: f64 = 10.0;

/// The film clearance the ring starts from (m), at the start-up step in
/// mid-stroke: thicker than any mid-stroke film of the plausible engines
/// (a few µm), so that the first iterates close the film from the safe
/// side, where a piezo-viscous film has a finite pressure, instead of
/// starting inside the too-thin films whose pressure has none.
pub const START_CLEARANCE_M: f64 = 20e-6;

/// Smallest station clearance the coupling hands a film solve (m): 1 pm.
/// Films this thin appear only where a ring rests on a distorted bore's
/// high spot at a reversal with little asperity load capacity (small
/// ξκσ); there the squeeze film, growing as the film closes, carries the
/// load, and the floor must lie far below that root so that it never
/// cuts the residual off (a floor of 1 nm did, and the iteration stalled).
const CLEARANCE_FLOOR_M: f64 = 1e-12;

/// Largest residual, relative to the load, accepted where the clearance
/// bracket has collapsed onto a jump of the load (see the coupling loop):
/// 1e−3, ten times the coupling tolerance on the load and far below the
/// cycle's periodicity tolerance on h_m, which a load error of 1e−3 moves
/// by about 1e−3/3 (the film load varies as c^−1 … c^−3).
const JUMP_TOL: f64 = 1e-3;

/// Relative deflection change between coupling iterations below which the
/// ring's shape is taken as settled enough for a bracket of the clearance.
const BRACKET_RESET: f64 = 1e-2;

/// Finest split of a crank step into sub-steps when the coupled solve fails.
pub const MAX_SUBSTEPS: usize = 16;

/// Flexible modes retained in the modal model.
pub const RETAINED_FLEXIBLE_MODES: usize = 16;

/// Builds the ring model (free–free, with its closed end gap) from the
/// parameters.
pub fn ring_model(p: &Params) -> Result<RingModel, SolveError> {
    let r2 = p.ring.centroid_radius_m(p.engine.bore_m);
    let geom = RingGeometry {
        centroid_radius_m: r2,
        face_width_m: p.ring.face_width_m,
        radial_thickness_m: p.ring.radial_thickness_m,
        youngs_modulus_pa: p.ring.youngs_modulus_pa,
        density_kg_m3: p.ring.density_kg_m3,
        gap_angle_rad: (p.ring.closed_gap_m / r2).max(1e-6),
    };
    RingModel::new(geom, Closure::Gapped, p.numerics.nodes_theta).map_err(SolveError::Ring)
}

/// The flexible ring's state between steps.
pub struct FlexibleRing {
    /// A rigid ring (no deflection) in an out-of-round bore.
    rigid: bool,
    /// The bore's distortion along the stroke.
    bore: BoreDistortion,
    /// Bore radius deviation at the stations at the current step's axial
    /// position, mean removed (m).
    bore_gap: Vec<f64>,
    /// Its rate ∂e/∂t = (∂e/∂z) dz/dt at the stations, mean removed (m/s).
    bore_rate: Vec<f64>,
    /// Relative departure of the installed contact pressure from its mean
    /// at the stations, Σ a_n cos n θ_j − mean (−).
    shape_departure: Vec<f64>,
    /// Departure of the installed elastic load from its mean at the
    /// stations, p̄_e b (Σ a_n cos n θ_j − mean) (N/m), at the current
    /// step's p̄_e: zero for the uniform-pressure ring.
    elastic_extra: Vec<f64>,
    stations: Vec<Conjunction>,
    modal: ModalRing,
    state: ModalState,
    next: ModalState,
    ws: ModalWorkspace,
    theta: Vec<f64>,
    trib: Vec<f64>,
    total_len: f64,
    history: History,
    rc: RingConstants,
    /// The lubricant, for the rheology of interpolated sub-steps.
    lubricant: Lubricant,
    /// The engine state of the last accepted step (sub-steps interpolate
    /// from it).
    last_step: Option<(StepContext, Boundary)>,
    /// Largest film stiffness handed to the ring (N/m²), [`FOUNDATION_CAP_MODULI`] E'.
    k_cap: f64,
    u: Vec<f64>,
    u_old: Vec<f64>,
    udot_old: Vec<f64>,
    uddot_old: Vec<f64>,
    udot: Vec<f64>,
    u_good: Vec<f64>,
    u_new: Vec<f64>,
    k: Vec<f64>,
    load: Vec<f64>,
    zeros: Vec<f64>,
    loads: Vec<StationLoads>,
    states: Vec<StationState>,
    /// The station whose film solve each station shares (itself unless its
    /// state equals an earlier station's, [`SAME_STATE_TOL`]).
    rep: Vec<usize>,
    delta: Vec<f64>,
    /// Each station's last film solve time (s), for the parallel split.
    solve_cost_s: Vec<f64>,
}

impl FlexibleRing {
    /// A flexible ring at rest, film stations at the ring nodes; with
    /// `rigid` the ring does not deflect (model i in an out-of-round bore).
    pub fn new(p: &Params, rigid: bool) -> Result<Self, SolveError> {
        let model = ring_model(p)?;
        let n_flex = RETAINED_FLEXIBLE_MODES;
        let modes = model.lowest_modes(n_flex).map_err(SolveError::Ring)?;
        let modal = ModalRing::new(&model, &modes, n_flex, p.ring.modal_damping_ratio)
            .and_then(|m| m.with_numerical_dissipation(NEWMARK_DISSIPATION))
            .map(|m| m.without_mean_radial_motion())
            .map_err(SolveError::Ring)?;
        let base = Conjunction::new(
            p.numerics.nodes_x,
            p.ring.face_width_m,
            &p.ring.profile,
            p.asperity_model(),
            p.boundary,
        )
        .with_elastic_modulus(p.film_elastic_modulus_pa());
        let n = model.n_stations();
        let trib = model.tributary_lengths_m().to_vec();
        let total_len: f64 = trib.iter().sum();
        let state = modal.rest_state();
        let theta = model.stations();
        let shape: Vec<f64> = theta.iter().map(|&t| p.ring.pressure_shape(t)).collect();
        let mean_shape = weighted_mean(&shape, &trib, total_len);
        let shape_departure: Vec<f64> = shape.iter().map(|v| v - mean_shape).collect();
        let mut ring = Self {
            rigid,
            bore: p.bore.clone(),
            bore_gap: vec![0.0; n],
            bore_rate: vec![0.0; n],
            elastic_extra: vec![0.0; n],
            shape_departure,
            stations: vec![base; n],
            next: state.clone(),
            ws: modal.workspace(),
            state,
            modal,
            theta: model.stations().to_vec(),
            trib,
            total_len,
            history: History::default(),
            rc: RingConstants::new(p),
            lubricant: p.lubricant,
            last_step: None,
            k_cap: FOUNDATION_CAP_MODULI * p.asperity_model().composite_modulus_pa,
            u: vec![0.0; n],
            u_old: vec![0.0; n],
            udot_old: vec![0.0; n],
            uddot_old: vec![0.0; n],
            udot: vec![0.0; n],
            u_good: vec![0.0; n],
            u_new: vec![0.0; n],
            k: vec![0.0; n],
            load: vec![0.0; n],
            zeros: vec![0.0; n],
            loads: vec![StationLoads::default(); n],
            states: Vec::with_capacity(n),
            rep: (0..n).collect(),
            delta: vec![0.0; n],
            solve_cost_s: vec![0.0; n],
        };
        ring.set_position(
            0.0,
            0.0,
            p.elastic_pressure_at_pa(0.0) * p.ring.face_width_m,
        );
        Ok(ring)
    }

    /// The state the next step starts from, for the stepper's periodicity
    /// test, as groups of like quantities with the magnitude below which a
    /// group counts as zero: the clearance history (m), and the ring's
    /// radial displacement (m), velocity (m/s) and acceleration (m/s²) at
    /// the stations, which hold its modal state. A round ring's deflection
    /// is round-off, so each is measured against at least 1 nm (and 1 nm
    /// per step, per step²: `dt_s` the step).
    pub fn periodic_state(&self, dt_s: f64) -> Vec<(Vec<f64>, f64)> {
        let n = self.theta.len();
        let (mut u, mut v, mut a) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
        let read = self
            .modal
            .radial_displacement_into(&self.state, &mut u)
            .and_then(|()| self.modal.radial_velocity_into(&self.state, &mut v))
            .and_then(|()| self.modal.radial_acceleration_into(&self.state, &mut a));
        if read.is_err() {
            // Not comparable: the stepper then relies on the h_m test.
            return Vec::new();
        }
        const NM: f64 = 1e-9;
        vec![
            (self.history.values(), 0.0),
            (u, NM),
            (v, NM / dt_s),
            (a, NM / (dt_s * dt_s)),
        ]
    }

    /// Reads the bore at axial position z (m), travelling at dz/dt (m/s),
    /// and sets the elastic load departure for the mean line load p̄_e b
    /// (N/m) there.
    fn set_position(&mut self, z_m: f64, dz_dt_m_s: f64, pe_b: f64) {
        let n = self.theta.len();
        for j in 0..n {
            let (e, de_dz) = self.bore.deviation_and_slope(self.theta[j], z_m);
            self.bore_gap[j] = e;
            self.bore_rate[j] = de_dz * dz_dt_m_s;
            self.elastic_extra[j] = pe_b * self.shape_departure[j];
        }
        let mean_e = weighted_mean(&self.bore_gap, &self.trib, self.total_len);
        let mean_rate = weighted_mean(&self.bore_rate, &self.trib, self.total_len);
        for j in 0..n {
            self.bore_gap[j] -= mean_e;
            self.bore_rate[j] -= mean_rate;
        }
    }

    /// Station angles θ (rad), θ = 0 at the middle of the end gap.
    pub fn stations_theta_rad(&self) -> &[f64] {
        &self.theta
    }

    /// The film loads at the stations after the last step (N/m, and their
    /// clearance derivatives).
    pub fn station_loads(&self) -> &[StationLoads] {
        &self.loads
    }

    /// Circumferential length each station stands for (m).
    pub fn tributary_lengths_m(&self) -> &[f64] {
        &self.trib
    }

    /// Departure of the installed elastic load from its mean at the
    /// stations (N/m).
    pub fn elastic_load_departure_n_per_m(&self) -> &[f64] {
        &self.elastic_extra
    }

    /// The film of every station after the last step, with the
    /// circumferential length it stands for (m): stations that shared a
    /// film solve give their representative's film.
    pub fn station_films(&self) -> impl Iterator<Item = (f64, &Conjunction)> + '_ {
        self.rep
            .iter()
            .zip(&self.trib)
            .map(|(&r, &l)| (l, &self.stations[r]))
    }

    /// Face nodes (m).
    pub fn nodes_x_m(&self) -> Vec<f64> {
        self.stations[0].film().nodes_m().to_vec()
    }

    fn mean(&self, v: &[f64]) -> f64 {
        weighted_mean(v, &self.trib, self.total_len)
    }

    /// The fields of the last step.
    pub fn fields(&self, crank_deg: f64) -> FieldFrame {
        let mut h = Vec::new();
        let mut p = Vec::new();
        let mut cav = Vec::new();
        for &r in &self.rep {
            let s = &self.stations[r];
            h.extend(s.film_thickness_m().iter().map(|&v| v as f32));
            p.extend(s.film().pressure_pa().iter().map(|&v| v as f32));
            cav.extend_from_slice(s.film().cavitated());
        }
        FieldFrame {
            crank_deg,
            h_m: h,
            p_pa: p,
            cavitated: cav,
            deflection_m: self.delta.iter().map(|&v| v as f32).collect(),
        }
    }

    /// Advances one step. Should the coupled solve fail (no convergence,
    /// a film with no finite pressure at every iterate, a ring matrix that
    /// cannot be factorised), the step is taken again from its start in
    /// 2, 4, 8, … [`MAX_SUBSTEPS`] equal sub-steps, the engine state
    /// (crank angle, position, speed, pressures, temperature) interpolated
    /// linearly from the previous step: a shorter step changes the film
    /// less between iterates and makes the squeeze stiffer, both of which
    /// help the coupling. Only when the finest split fails too does the
    /// error reach the caller.
    pub fn step(
        &mut self,
        ctx: &StepContext,
        bc: &Boundary,
        frame: &mut Frame,
    ) -> Result<(), SolveError> {
        let start_state = self.state.clone();
        let start_history = self.history;
        let first = match self.step_once(ctx, bc, frame) {
            Ok(()) => {
                self.last_step = Some((*ctx, *bc));
                frame.substeps = 1;
                return Ok(());
            }
            Err(e) if e.may_pass_with_smaller_steps() => e,
            Err(e) => return Err(e),
        };
        // The first step has no previous one: its sub-steps hold its state.
        let (prev_ctx, prev_bc) = self.last_step.unwrap_or((*ctx, *bc));
        let mut last_err = first;
        let mut parts = 2;
        while parts <= MAX_SUBSTEPS {
            self.state.clone_from(&start_state);
            self.history = start_history;
            let mut iterations = 0;
            let mut outcome = Ok(());
            for k in 1..=parts {
                let t = k as f64 / parts as f64;
                let (c, b) = self.interpolate(&prev_ctx, ctx, &prev_bc, bc, t, parts);
                outcome = self.step_once(&c, &b, frame);
                iterations += frame.coupling_iterations;
                if outcome.is_err() {
                    break;
                }
            }
            match outcome {
                Ok(()) => {
                    frame.coupling_iterations = iterations;
                    frame.balance_iterations = iterations;
                    frame.substeps = parts as u32;
                    self.last_step = Some((*ctx, *bc));
                    return Ok(());
                }
                Err(e) if e.may_pass_with_smaller_steps() => last_err = e,
                Err(e) => return Err(e),
            }
            parts *= 2;
        }
        self.state = start_state;
        self.history = start_history;
        Err(last_err)
    }

    /// The engine state a fraction `t` of the way from the previous step to
    /// this one, for a sub-step of 1/`parts` of the step.
    fn interpolate(
        &self,
        a: &StepContext,
        b: &StepContext,
        ba: &Boundary,
        bb: &Boundary,
        t: f64,
        parts: usize,
    ) -> (StepContext, Boundary) {
        let mix = |x: f64, y: f64| x + t * (y - x);
        let temp_k = mix(a.temp_k, b.temp_k);
        (
            StepContext {
                crank_deg: mix(a.crank_deg, b.crank_deg),
                dt_s: b.dt_s / parts as f64,
                displacement_m: mix(a.displacement_m, b.displacement_m),
                elastic_pressure_pa: mix(a.elastic_pressure_pa, b.elastic_pressure_pa),
                sliding_m_s: mix(a.sliding_m_s, b.sliding_m_s),
                piston_acceleration_m_s2: mix(
                    a.piston_acceleration_m_s2,
                    b.piston_acceleration_m_s2,
                ),
                p_chamber_pa: mix(a.p_chamber_pa, b.p_chamber_pa),
                p_crankcase_pa: mix(a.p_crankcase_pa, b.p_crankcase_pa),
                temp_k,
                rheology: self.lubricant.at_temperature(temp_k),
            },
            Boundary {
                p_top_pa: mix(ba.p_top_pa, bb.p_top_pa),
                p_bot_pa: mix(ba.p_bot_pa, bb.p_bot_pa),
                p_back_pa: mix(ba.p_back_pa, bb.p_back_pa),
            },
        )
    }

    /// One coupled step of length `ctx.dt_s`.
    fn step_once(
        &mut self,
        ctx: &StepContext,
        bc: &Boundary,
        frame: &mut Frame,
    ) -> Result<(), SolveError> {
        // The bore where the ring is now (z = s, dz/dt = ds/dt = −U).
        self.set_position(
            ctx.displacement_m,
            -ctx.sliding_m_s,
            ctx.elastic_pressure_pa * self.rc.b_m,
        );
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
        let mut h = self.history.predict().unwrap_or(START_CLEARANCE_M);
        self.modal
            .radial_displacement_into(&self.state, &mut self.u_old)
            .map_err(SolveError::Ring)?;
        self.modal
            .radial_velocity_into(&self.state, &mut self.udot_old)
            .map_err(SolveError::Ring)?;
        self.modal
            .radial_acceleration_into(&self.state, &mut self.uddot_old)
            .map_err(SolveError::Ring)?;
        // Predict the deflection from the ring's velocity (first-order
        // extrapolation): fewer coupling iterations than starting from u_old.
        let n = self.u.len();
        for j in 0..n {
            self.u[j] = self.u_old[j] + dt * self.udot_old[j];
        }
        // Start from a clearance that leaves a film at the tightest station.
        let ubar0 = self.mean(&self.u);
        h = h.max(1e-8 - offset_of(&self.bore_gap, &self.u, ubar0));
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
        let mut du_prev = f64::INFINITY;
        // The last iterate whose films all solved: its h (its u in u_good).
        let mut last_good: Option<f64> = None;
        // Step length of the coupled Newton update: halved after an iterate
        // whose film had no finite pressure, regained after a good one.
        let mut damp: f64 = 1.0;
        let mut converged = false;
        let mut full_rheology = false;
        let mut iterations = 0;
        // Why the last iterate was not accepted: a film failure's message,
        // or the residuals (formatted only should the step fail).
        let mut last_film_failure: Option<String> = None;
        let mut last_residuals = (f64::NAN, f64::NAN, f64::NAN);
        // ∂u̇/∂u of Newmark's velocity update: the same for every station.
        let dudot_du = self.modal.newmark_velocity(dt, 0.0, 0.0, 0.0, 0.0).1;
        for it in 1..=MAX_COUPLING_ITERATIONS {
            iterations = it;
            let ubar = self.mean(&self.u);
            for j in 0..n {
                self.udot[j] = self
                    .modal
                    .newmark_velocity(
                        dt,
                        self.u[j],
                        self.u_old[j],
                        self.udot_old[j],
                        self.uddot_old[j],
                    )
                    .0;
            }
            let udotbar = self.mean(&self.udot);
            let lagged = it <= 8 && !full_rheology;
            self.states.clear();
            for j in 0..n {
                let c = (h - (self.u[j] - ubar) + self.bore_gap[j]).max(CLEARANCE_FLOOR_M);
                self.states.push(StationState {
                    clearance_m: c,
                    squeeze_m_s: rates.velocity(h) - (self.udot[j] - udotbar) + self.bore_rate[j],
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
            group_same_states(&self.states, dt, &mut self.rep);
            match solve_stations(
                &mut self.stations,
                &self.states,
                &self.rep,
                &mut self.loads,
                &mut self.solve_cost_s,
            ) {
                Ok(()) => {}
                Err(e) if e.is_unbounded_pressure() => {
                    // Some station's film has no finite pressure at this
                    // iterate: back off towards the last good iterate (or
                    // open the film) and try again.
                    damp = (0.5 * damp).max(1.0 / 64.0);
                    last_film_failure = Some(e.to_string());
                    if lagged {
                        // A lagged rheology update may fail where the
                        // converged one would not: converge it from now on.
                        full_rheology = true;
                    } else if self.rigid || du_prev < BRACKET_RESET {
                        // With the rheology converged, a film with no finite
                        // pressure is a film closed beyond the one that
                        // carries the load (the piezo-viscous pole): this
                        // smallest clearance is below the root.
                        let offset = offset_of(&self.bore_gap, &self.u, ubar);
                        let c_fail = (h + offset).max(CLEARANCE_FLOOR_M);
                        if bracket.0.is_none_or(|lo| c_fail > lo) {
                            bracket.0 = Some(c_fail);
                        }
                        if let (Some(lo), Some(hi)) = bracket {
                            if lo < hi {
                                h = (lo * hi).sqrt() - offset;
                                continue;
                            }
                        }
                    }
                    match last_good {
                        Some(h_ok) => {
                            h = 0.5 * (h + h_ok);
                            for j in 0..n {
                                self.u[j] = 0.5 * (self.u[j] + self.u_good[j]);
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
            self.u_good.copy_from_slice(&self.u);
            damp = (2.0 * damp).min(1.0);
            let mut r = 0.0;
            let mut dr = 0.0;
            let mut total = 0.0;
            let mut settled = true;
            for j in 0..n {
                let l = &self.loads[j];
                let w = l.w_hydro + l.w_asperity;
                self.k[j] = foundation_stiffness(-(l.dw_hydro + l.dw_asperity), self.k_cap);
                r += self.trib[j] * (applied + self.elastic_extra[j] - w);
                dr += self.trib[j] * self.k[j];
                total += self.trib[j] * w;
                settled &= l.film.rheology_change < 1e-6;
            }
            r += self.rc.m_per_len * self.total_len * rates.acceleration(h);
            dr += self.rc.m_per_len * self.total_len * rates.c;
            let scale = self.total_len * applied.abs().max(total / self.total_len);
            let dh = if dr > 0.0 { -r / dr } else { 0.0 };
            // Keep the smallest clearance positive: it may shrink at most 5×
            // (or grow 5×) in one iteration.
            let offset = offset_of(&self.bore_gap, &self.u, ubar);
            let c_min = (h + offset).max(CLEARANCE_FLOOR_M);
            // Only an evaluation with converged rheology bounds the root: a
            // lagged piezo-viscous update can overshoot the load by orders
            // of magnitude near a high spot and would poison the bracket.
            if settled {
                if self.rigid || du_prev < BRACKET_RESET {
                    if r < 0.0 {
                        bracket.0 = Some(c_min);
                    } else {
                        bracket.1 = Some(c_min);
                    }
                } else {
                    bracket = (None, None);
                }
            }
            let mut h_new = (h + dh).max(0.2 * c_min - offset).min(5.0 * c_min - offset);
            if let (Some(lo), Some(hi)) = bracket {
                let c_new = h_new + offset;
                if !(c_new > lo && c_new < hi) {
                    h_new = (lo * hi).sqrt() - offset;
                }
            }
            for j in 0..n {
                let f = applied + self.elastic_extra[j]
                    - self.loads[j].w_hydro
                    - self.loads[j].w_asperity;
                self.load[j] = f + self.k[j] * (h_new - h) + self.k[j] * self.u[j];
            }
            if self.rigid {
                self.u_new.iter_mut().for_each(|v| *v = 0.0);
            } else {
                self.modal
                    .step_into(
                        &self.state,
                        dt,
                        &self.load,
                        &self.k,
                        &self.zeros,
                        &mut self.ws,
                        &mut self.next,
                    )
                    .map_err(SolveError::Ring)?;
                self.modal
                    .radial_displacement_into(&self.next, &mut self.u_new)
                    .map_err(SolveError::Ring)?;
            }
            // Convergence of the deflection Δ = −(u − ū): the mean ū is
            // carried by h_m and does not reach the film.
            let ubar_new = self.mean(&self.u_new);
            let dmax = self
                .u_new
                .iter()
                .map(|v| (v - ubar_new).abs())
                .fold(0.0, f64::max);
            let du = self
                .u_new
                .iter()
                .zip(&self.u)
                .map(|(a, b)| ((a - ubar_new) - (b - ubar)).abs())
                .fold(0.0, f64::max);
            let du_rel = du / dmax.max(0.01 * h);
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
            if let (Some(lo), Some(hi)) = bracket {
                if hi - lo <= 1e-9 * hi && r.abs() <= JUMP_TOL * scale {
                    balanced = true;
                }
            }
            last_film_failure = None;
            last_residuals = (r.abs() / scale, dl_rel, du_rel);
            let coupled = balanced && du_rel < COUPLING_TOL && dl_rel < COUPLING_TOL;
            if coupled && settled {
                converged = true;
                break;
            }
            // Coupled but the lagged rheology still moving: converge it at
            // the next evaluation instead of one update per iteration.
            full_rheology |= coupled;
            prev_total = total;
            // Under-relax when the update would close any station's film by
            // more than 5× in one iteration (a violent first step, say).
            let ubar_cur = ubar;
            let mut alpha: f64 = damp;
            for j in 0..n {
                let c_now = h - (self.u[j] - ubar_cur) + self.bore_gap[j];
                let c_next = h_new - (self.u_new[j] - ubar_new) + self.bore_gap[j];
                if c_next < 0.2 * c_now {
                    alpha = alpha.min(0.8 * c_now / (c_now - c_next));
                }
            }
            h += alpha * (h_new - h);
            for j in 0..n {
                self.u[j] += alpha * (self.u_new[j] - self.u[j]);
            }
        }
        if !converged {
            // Out of load capacity: the balance's root lies where the
            // film has no finite pressure (bracket collapsed onto a film
            // failure, or film failures to the end), with the load short.
            let collapsed = matches!(bracket, (Some(lo), Some(hi)) if hi - lo <= 1e-6 * hi);
            if last_film_failure.is_some() || (collapsed && last_residuals.0 > JUMP_TOL) {
                let ubar = self.mean(&self.u);
                let (j_tight, c_tight) = (0..n)
                    .map(|j| (j, h - (self.u[j] - ubar) + self.bore_gap[j]))
                    .fold((0, f64::INFINITY), |a, b| if b.1 < a.1 { b } else { a });
                return Err(SolveError::LoadCapacity {
                    crank_deg: ctx.crank_deg,
                    theta_deg: self.theta[j_tight].to_degrees(),
                    film_um: c_tight.max(0.0) * 1e6,
                    unbalanced: last_film_failure.is_none().then_some(last_residuals.0),
                });
            }
            return Err(SolveError::Coupling {
                crank_deg: ctx.crank_deg,
                reason: match last_film_failure {
                    Some(e) => format!(
                        "after {iterations} iterations: a station's film pressure had no finite solution ({e})"
                    ),
                    None => format!(
                        "after {iterations} iterations: balance residual {:.2e} of the load, load change {:.2e}, deflection change {:.2e}",
                        last_residuals.0, last_residuals.1, last_residuals.2
                    ),
                },
            });
        }
        // Accept: the loads were evaluated at (h, u); the ring state from them.
        if !self.rigid {
            std::mem::swap(&mut self.state, &mut self.next);
        }
        self.history.push(h, dt);
        let ubar = self.mean(&self.u);
        let mut sums = StationLoads::default();
        let mut h_min = f64::INFINITY;
        let mut j_min = 0;
        for j in 0..n {
            self.delta[j] = -(self.u[j] - ubar);
            // A station sharing an earlier one's film shares its friction
            // (rep[j] < j, already computed into loads[rep[j]]).
            let r = self.rep[j];
            if r == j {
                self.stations[j].friction(&self.states[j], &mut self.loads[j]);
            } else {
                self.loads[j] = self.loads[r];
            }
            let l = self.loads[j];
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
        }
        frame.h_m_m = h;
        frame.h_min_m = h_min;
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
        frame.deflection_at_hmin_m = self.delta[j_min];
        frame.deflection_max_m = self.delta.iter().map(|v| v.abs()).fold(0.0, f64::max);
        Ok(())
    }
}

/// The smallest film's offset from the mean clearance h: min over the
/// stations of g_j − (u_j − ū) (m), so that c_min = h + offset.
fn offset_of(bore_gap: &[f64], u: &[f64], ubar: f64) -> f64 {
    bore_gap
        .iter()
        .zip(u)
        .map(|(g, v)| g - (v - ubar))
        .fold(f64::INFINITY, f64::min)
}

/// The film's restoring stiffness k = −∂(w_h + w_a)/∂c (N/m²) as the
/// ring's Newmark foundation: never negative or zero-crossing (a film whose
/// load falls as it closes — cavitation flipping, a lagged rheology — must
/// not destabilise the ring's matrix; the coupling iteration, not the
/// foundation, carries that load), never above `cap`, and 0 if not finite.
fn foundation_stiffness(k: f64, cap: f64) -> f64 {
    if k.is_finite() {
        k.clamp(0.0, cap)
    } else if k > 0.0 {
        cap
    } else {
        0.0
    }
}

/// Σ v_j ℓ_j / total: the mean over the arc of station values with
/// tributary lengths ℓ.
fn weighted_mean(v: &[f64], trib: &[f64], total: f64) -> f64 {
    v.iter().zip(trib).map(|(a, l)| a * l).sum::<f64>() / total
}

/// Relative clearance difference (and squeeze difference, relative to
/// clearance/Δt) below which two stations share one film solve. A film's
/// load varies at most as c⁻³ (squeeze), so a shared solve changes a
/// station's load by < 3e−9 relative: four decades under the coupling
/// tolerance and three under the balance tolerance. It makes a uniform ring
/// (round bore, uniform pressure: every station alike to round-off) cost
/// one film solve per iteration, and a ring symmetric about its gap half.
pub const SAME_STATE_TOL: f64 = 1e-9;

/// For each station, the first station with the same state (itself if
/// none): `rep[j] ≤ j`, `rep[rep[j]] == rep[j]`. Only clearance and
/// squeeze can differ: the other fields of a state are the step's, common
/// to all stations.
fn group_same_states(states: &[StationState], dt_s: f64, rep: &mut [usize]) {
    for j in 0..states.len() {
        let sj = &states[j];
        rep[j] = (0..j)
            .filter(|&k| rep[k] == k)
            .find(|&k| {
                let sk = &states[k];
                let c = sk.clearance_m;
                (sj.clearance_m - c).abs() <= SAME_STATE_TOL * c
                    && (sj.squeeze_m_s - sk.squeeze_m_s).abs() <= SAME_STATE_TOL * c / dt_s
            })
            .unwrap_or(j);
    }
}

/// Fewest distinct station solves worth spreading over threads.
#[cfg(not(target_arch = "wasm32"))]
const MIN_PARALLEL_SOLVES: usize = 4;

/// Solves the film at every station that is its own representative (in
/// parallel on native builds) and copies the loads to the others.
/// `cost_s` holds each station's last solve time (s): the parallel solves
/// split the stations into one contiguous block per thread of about equal
/// cost. (Equal numbers of stations would not do: a ring symmetric about
/// the gap has all its representatives in the first half, so one thread
/// did all the solves and two threads ran slower than one.)
#[cfg_attr(target_arch = "wasm32", allow(unused_variables))]
fn solve_stations(
    stations: &mut [Conjunction],
    states: &[StationState],
    rep: &[usize],
    out: &mut [StationLoads],
    cost_s: &mut [f64],
) -> Result<(), crate::physics::reynolds::FilmError> {
    // Threads pay only with several solves to share, and only in blocks:
    // one rayon task per ~5 µs warm solve cost 3× the serial time here
    // (the hand-off per iteration outweighs the solves).
    #[cfg(not(target_arch = "wasm32"))]
    if rep.iter().enumerate().filter(|(j, r)| j == *r).count() >= MIN_PARALLEL_SOLVES {
        use rayon::prelude::*;
        let bounds = balanced_blocks(cost_s, rep, rayon::current_num_threads());
        // The blocks as disjoint slices (explicit: rayon's `with_min_len`
        // refused to split 37 stations into 19 + 18 and ran them on one
        // thread; finer blocks measured slower).
        let mut parts = Vec::with_capacity(bounds.len());
        let (mut s_rest, mut o_rest, mut c_rest) = (stations, &mut out[..], &mut cost_s[..]);
        for w in bounds.windows(2) {
            let len = w[1] - w[0];
            let (s, sr) = std::mem::take(&mut s_rest).split_at_mut(len);
            let (o, or) = std::mem::take(&mut o_rest).split_at_mut(len);
            let (c, cr) = std::mem::take(&mut c_rest).split_at_mut(len);
            parts.push((w[0], s, o, c));
            (s_rest, o_rest, c_rest) = (sr, or, cr);
        }
        parts.into_par_iter().try_for_each(|(first, s, o, c)| {
            for i in 0..s.len() {
                let j = first + i;
                if rep[j] == j {
                    let t0 = std::time::Instant::now();
                    o[i] = s[i].loads(&states[j])?;
                    c[i] = t0.elapsed().as_secs_f64();
                }
            }
            Ok::<(), crate::physics::reynolds::FilmError>(())
        })?;
        copy_shared(rep, out);
        return Ok(());
    }
    for (j, (c, o)) in stations.iter_mut().zip(out.iter_mut()).enumerate() {
        if rep[j] == j {
            *o = c.loads(&states[j])?;
        }
    }
    copy_shared(rep, out);
    Ok(())
}

/// Block boundaries 0 = b₀ < b₁ < … < b_k = n (k ≤ `blocks`) that split the
/// stations into contiguous blocks of about equal cost: each solved
/// station costs its last solve time (at least 1 ns, so that unknown
/// costs split evenly), a station sharing another's solve nothing.
#[cfg(not(target_arch = "wasm32"))]
fn balanced_blocks(cost_s: &[f64], rep: &[usize], blocks: usize) -> Vec<usize> {
    let n = cost_s.len();
    let own = |j: usize| {
        if rep[j] == j {
            cost_s[j].max(1e-9)
        } else {
            0.0
        }
    };
    let total: f64 = (0..n).map(own).sum();
    let blocks = blocks.clamp(1, n.max(1));
    let mut bounds = vec![0];
    let mut acc = 0.0;
    for j in 0..n {
        acc += own(j);
        let next = bounds.len() as f64 * total / blocks as f64;
        if acc >= next && bounds.len() < blocks && j + 1 < n {
            bounds.push(j + 1);
        }
    }
    bounds.push(n);
    bounds.dedup();
    bounds
}

/// Gives each station that shares a solve its representative's loads.
fn copy_shared(rep: &[usize], out: &mut [StationLoads]) {
    for j in 0..out.len() {
        if rep[j] != j {
            out[j] = out[rep[j]];
        }
    }
}

#[cfg(all(test, not(target_arch = "wasm32")))]
mod tests {
    use super::balanced_blocks;

    /// A ring symmetric about its gap: stations 19–36 share the solves of
    /// 17–0, so an even split by cost puts the boundary near the middle of
    /// the representatives (station 9 or 10), not of the stations.
    #[test]
    fn blocks_balance_the_solves_not_the_stations() {
        let n = 37;
        let rep: Vec<usize> = (0..n).map(|j| if j > 18 { n - 1 - j } else { j }).collect();
        let cost = vec![5e-6; n];
        let b = balanced_blocks(&cost, &rep, 2);
        assert_eq!(b.len(), 3, "{b:?}");
        assert!((9..=11).contains(&b[1]), "{b:?}");
        // Unknown costs (zeros) split evenly; one block is the whole ring.
        assert_eq!(balanced_blocks(&[0.0; 4], &[0, 1, 2, 3], 2), vec![0, 2, 4]);
        assert_eq!(balanced_blocks(&[1.0; 4], &[0, 1, 2, 3], 1), vec![0, 4]);
        // A costly station gets a block of its own.
        let b = balanced_blocks(&[1.0, 1e-6, 1e-6, 1e-6], &[0, 1, 2, 3], 2);
        assert_eq!(b, vec![0, 1, 4]);
    }
}
