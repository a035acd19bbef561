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

use super::balance::LOAD_JUMP_ACCEPT;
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
use crate::physics::reynolds::DeformationRate;
use crate::physics::ring::{Closure, ModalRing, ModalState, RingGeometry, RingModel};
use stations::weighted_mean;
use workspace::Workspace;

mod coupling;
mod stations;
mod workspace;

pub use stations::SAME_STATE_TOL;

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

/// Where a step started, kept for its retries: the ring's modal state, its
/// clearance history, the mass-conserving films' fractions and the
/// elastic films' deflection histories.
struct StepStart {
    state: ModalState,
    history: History,
    films: Vec<Vec<f64>>,
    deformation: Vec<DeformationRate>,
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
    /// Largest residual, relative to the load, accepted where the bracket
    /// has collapsed onto a jump of the load: [`JUMP_TOL`], or
    /// [`LOAD_JUMP_ACCEPT`] for the last try of a step whose sub-steps
    /// all met such a jump.
    jump_accept: f64,
    /// Whether a rigid ring's step whose clearance bracket collapses onto
    /// a fold of a film's load is balanced by mixing the films on either
    /// side (`mix_across_fold`): the last try of [`FlexibleRing::step`].
    fold_mix: bool,
    /// Scratch space of the coupled step.
    work: Workspace,
    /// The step's rigid-body approach allowance H (m,
    /// [`super::approach::approach_per_load_m`]; 0 for rigid surfaces).
    approach_m: f64,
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
            p.friction,
        )
        .with_elastic_modulus(p.film_elastic_modulus_pa())
        .with_mass_conserving(
            p.cavitation == crate::model::params::CavitationModel::MassConserving,
            p.oil_supply_m,
        )
        .with_squeeze_sensitivity(true);
        let n = model.n_stations();
        let trib = model.tributary_lengths_m().to_vec();
        let total_len: f64 = trib.iter().sum();
        let state = modal.rest_state();
        let work = Workspace::new(n, &state, &modal);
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
            jump_accept: JUMP_TOL,
            fold_mix: false,
            work,
            approach_m: 0.0,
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

    /// The oil supply ahead of the ring (m), the same round the ring, oil
    /// transport.
    pub fn set_oil_supply(&mut self, supply_m: f64) {
        for s in &mut self.stations {
            s.set_oil_supply(Some(supply_m));
        }
    }

    /// Station angles θ (rad), θ = 0 at the middle of the end gap.
    pub fn stations_theta_rad(&self) -> &[f64] {
        &self.theta
    }

    /// The film loads at the stations after the last step (N/m, and their
    /// clearance derivatives).
    pub fn station_loads(&self) -> &[StationLoads] {
        &self.work.loads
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
        self.work
            .rep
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
        let mut frac = Vec::new();
        let mut starved = Vec::new();
        for &r in &self.work.rep {
            let s = &self.stations[r];
            h.extend(s.film_thickness_m().iter().map(|&v| v as f32));
            p.extend(s.film().pressure_pa().iter().map(|&v| v as f32));
            cav.extend_from_slice(s.film().cavitated());
            frac.extend(s.film().film_fraction().iter().map(|&v| v as f32));
            starved.extend(s.film().starved_nodes());
        }
        FieldFrame {
            crank_deg,
            h_m: h,
            p_pa: p,
            cavitated: cav,
            film_fraction: frac,
            starved,
            liner_oil_m: Vec::new(),
            deflection_m: self.work.delta.iter().map(|&v| v as f32).collect(),
        }
    }

    /// Advances one step. Should the coupled solve fail (no convergence,
    /// a film with no finite pressure at every iterate, a ring matrix that
    /// cannot be factorised), the step is taken again from its start in
    /// 2, 4, 8, … [`MAX_SUBSTEPS`] equal sub-steps, the engine state
    /// (crank angle, position, speed, pressures, temperature) interpolated
    /// linearly from the previous step: a shorter step changes the film
    /// less between iterates and makes the squeeze stiffer, both of which
    /// help the coupling. Should the step and its sub-steps meet a jump of
    /// the film's load (`SolveError::LoadJump`), the whole step is tried
    /// once more accepting a jump up to [`LOAD_JUMP_ACCEPT`] of the load,
    /// recorded in the frame. A rigid ring's step that still runs out of
    /// load capacity, or whose coupling does not converge, is tried once
    /// more balancing the ring across a fold of a film's load by mixing the
    /// films on either side (`mix_across_fold`, recorded in the frame).
    /// Only when that fails too does the error reach the caller.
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
        let mut met_jump = matches!(first, SolveError::LoadJump { .. });
        let start = StepStart {
            state: start_state,
            history: start_history,
            // The mass-conserving films' state at the start of the step: a
            // failed step commits nothing, so it is still theirs (kept only
            // now, off the path of a step that passes first time).
            films: self
                .stations
                .iter()
                .filter_map(|s| s.committed_film_fraction().map(<[f64]>::to_vec))
                .collect(),
            // And the elastic films' deflection history.
            deformation: self
                .stations
                .iter()
                .map(|s| s.committed_deformation().clone())
                .collect(),
        };
        // The first step has no previous one: its sub-steps hold its state.
        let (prev_ctx, prev_bc) = self.last_step.unwrap_or((*ctx, *bc));
        let mut last_err = first;
        let mut parts = 2;
        while parts <= MAX_SUBSTEPS {
            self.restore_step_start(&start);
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
                Err(e) if e.may_pass_with_smaller_steps() => {
                    met_jump |= matches!(e, SolveError::LoadJump { .. });
                    last_err = e;
                }
                Err(e) => return Err(e),
            }
            parts *= 2;
        }
        if met_jump {
            match self.retry_whole_step(
                &start,
                |r, on| r.jump_accept = if on { LOAD_JUMP_ACCEPT } else { JUMP_TOL },
                ctx,
                bc,
                frame,
            ) {
                Ok(()) => return Ok(()),
                Err(e) if e.may_pass_with_smaller_steps() => last_err = e,
                Err(e) => return Err(e),
            }
        }
        // The last try of a rigid ring's step that ran out of load
        // capacity, or whose coupling did not converge: the bracket may
        // have closed onto a fold of a film's load, across which the step
        // is balanced by mixing the films on either side
        // (`mix_across_fold`), recorded in the frame.
        if self.rigid
            && matches!(
                last_err,
                SolveError::LoadCapacity { .. } | SolveError::Coupling { .. }
            )
        {
            match self.retry_whole_step(&start, |r, on| r.fold_mix = on, ctx, bc, frame) {
                Ok(()) => return Ok(()),
                Err(e) if e.may_pass_with_smaller_steps() => last_err = e,
                Err(e) => return Err(e),
            }
        }
        self.restore_step_start(&start);
        Err(last_err)
    }

    /// The whole step once more from its start, with a last try's setting
    /// switched on by `set(self, true)` for it and off again after; on
    /// success the step is recorded as taken whole.
    fn retry_whole_step(
        &mut self,
        start: &StepStart,
        set: fn(&mut Self, bool),
        ctx: &StepContext,
        bc: &Boundary,
        frame: &mut Frame,
    ) -> Result<(), SolveError> {
        self.restore_step_start(start);
        set(self, true);
        let outcome = self.step_once(ctx, bc, frame);
        set(self, false);
        if outcome.is_ok() {
            frame.substeps = 1;
            self.last_step = Some((*ctx, *bc));
        }
        outcome
    }

    /// Puts the ring, its clearance history, the mass-conserving films and
    /// the elastic films' deflection histories back where they stood at the
    /// start of the step (for a retry, or after a step that failed).
    fn restore_step_start(&mut self, start: &StepStart) {
        self.state.clone_from(&start.state);
        for (s, theta) in self.stations.iter_mut().zip(&start.films) {
            s.set_committed_film_fraction(theta);
        }
        for (s, d) in self.stations.iter_mut().zip(&start.deformation) {
            s.set_committed_deformation(d);
        }
        self.history = start.history;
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
}
