//! The resumable cycle stepper: one crank-angle step per call, so that the
//! command line, a GUI's background thread and a web build's time slicer
//! all drive the same solver, show progress and can stop between steps.
//!
//! Each step: kinematics → chamber pressure → liner temperature →
//! ring–film balance → friction and power. Cycles φ ∈ [−360°, 360°) repeat
//! until h_m over a cycle changes by less than the periodicity tolerance
//! from the previous cycle, or the cycle limit is reached; the last complete
//! cycle is the result.

use super::error::SolveError;
use super::flexible::FlexibleRing;
use super::frame::{FieldFrame, Frame};
use super::liner_oil::LinerOil;
use super::params::{ModelKind, Params};
use super::rigid::{Boundary, RigidRing};
use super::step_context::StepContext;
use super::summary::{summarize, Summary, SummaryContext};
use crate::physics::conjunction::Conjunction;
use crate::physics::cylinder_pressure::Cylinder;
use crate::physics::gas::{
    face_leak, FaceFilm, FaceGas, FaceLeak, GasError, GasNetwork, GasState, RingSeat,
    DEFAULT_SEAL_MARGIN,
};
use crate::physics::kinematics::Kinematics;
use std::sync::atomic::{AtomicBool, Ordering};

/// Where the first (start-up) cycle starts (deg): mid-stroke of the intake
/// stroke, where the liner slides fastest, the chamber pressure is low and
/// a hydrodynamic film of a few µm forms within a step from any guess. A
/// start at TDC, where U = 0, would ask a squeeze film to catch a ring
/// released from rest in one step — in a distorted bore, an impulsive
/// start that no film carries. The start-up cycle runs from here to
/// 360°; every later cycle is the whole −360…360°.
pub const START_CRANK_DEG: f64 = -270.0;

/// The step index of [`START_CRANK_DEG`] within a cycle.
fn start_step(p: &Params) -> usize {
    ((START_CRANK_DEG + 360.0) / p.numerics.crank_step_deg).round() as usize
}

/// Which steps keep their h(x, θ), p(x, θ) fields.
#[derive(Debug, Clone, PartialEq, Default)]
pub enum FieldCapture {
    /// None (smallest memory).
    #[default]
    None,
    /// Every step of the cycle.
    All,
    /// Only the steps nearest these crank angles (deg).
    At(Vec<f64>),
}

/// Where the stepper stands.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Progress {
    /// Current cycle (1-based).
    pub cycle: usize,
    /// Steps done in the current cycle.
    pub step_in_cycle: usize,
    /// Steps per cycle.
    pub steps_per_cycle: usize,
    /// Cycle limit.
    pub max_cycles: usize,
    /// Periodicity residual of the last complete cycle (NaN before the second).
    pub last_residual: f64,
    /// Estimated fraction done, assuming periodicity after two cycles (the
    /// start-up cycle and one whole one: the shipped presets' rigid and
    /// flexible runs).
    pub fraction: f64,
}

/// What one call to [`CycleStepper::step`] did.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum StepStatus {
    /// A step inside a cycle.
    Stepped,
    /// A cycle completed and another follows.
    CycleDone { cycle: usize, residual: f64 },
    /// The run is complete; the result is available.
    Finished,
}

/// The complete result of a run: the last cycle.
#[derive(Debug, Clone)]
pub struct CycleResult {
    /// Per-step frames of the last cycle.
    pub frames: Vec<Frame>,
    /// Captured fields of the last cycle.
    pub fields: Vec<FieldFrame>,
    /// Face node positions x (m).
    pub nodes_x_m: Vec<f64>,
    /// Station angles θ (rad); one station (θ = π) for the rigid ring.
    pub stations_theta_rad: Vec<f64>,
    /// Cycle summary.
    pub summary: Summary,
}

enum RingState {
    Rigid(Box<RigidRing>),
    Flexible(Box<FlexibleRing>),
}

/// The blow-by network's state between steps (model iii).
struct GasRun {
    net: GasNetwork,
    state: GasState,
    /// Total friction on the ring at the last step (N, towards the crankcase).
    last_friction_n: f64,
    /// Ring flank area π B d (m²) the gas pressures act on axially.
    flank_area_m2: f64,
    /// Ring mass (kg).
    ring_mass_kg: f64,
    /// The gas of the ring-face channel (μ_g, R at the ring temperature T2).
    face_gas: FaceGas,
    /// Bore circumference πB (m) the face stations' lengths are scaled to.
    circumference_m: f64,
}

impl GasRun {
    /// The seat the ring takes: the net axial force towards the crankcase,
    /// (P1 − P3) π B d + f_t − m a_piston, from the pressures and friction of
    /// the last step (explicit by one step), pushes it onto the lower flank
    /// when positive, else onto the upper flank.
    fn seat(&self, piston_acceleration_m_s2: f64) -> (RingSeat, f64) {
        let [p1, _, p3] = self.state.pressure_pa;
        let f = (p1 - p3) * self.flank_area_m2 + self.last_friction_n
            - self.ring_mass_kg * piston_acceleration_m_s2;
        (
            if f >= 0.0 {
                RingSeat::Lower
            } else {
                RingSeat::Upper
            },
            f,
        )
    }

    /// The ring-face path for the coming step: the sealing rule and the
    /// gaps of `physics::gas::face_leak` applied to the ring's films after
    /// its last step, at the gas pressures those films were solved with
    /// (explicit by one step, like the seat). Sealed before the ring's first
    /// step (no film yet).
    fn face(&self, ring: &RingState, ring_stepped: bool) -> Result<FaceLeak, GasError> {
        if !ring_stepped {
            return Ok(FaceLeak::sealed());
        }
        let [p1, _, p3] = self.state.pressure_pa;
        fn film((length_m, c): (f64, &Conjunction)) -> FaceFilm<'_> {
            FaceFilm {
                length_m,
                nodes_m: c.film().nodes_m(),
                gap_m: c.film_thickness_m(),
                pressure_pa: c.film().pressure_pa(),
            }
        }
        let leak = |films: &mut dyn Iterator<Item = FaceFilm<'_>>| {
            face_leak(
                films,
                self.circumference_m,
                p1,
                p3,
                &self.face_gas,
                DEFAULT_SEAL_MARGIN,
            )
        };
        match ring {
            RingState::Rigid(r) => leak(&mut r.station_films().map(film)),
            RingState::Flexible(r) => leak(&mut r.station_films().map(film)),
        }
    }
}

/// The resumable engine-cycle solver.
pub struct CycleStepper {
    gas: Option<GasRun>,
    params: Params,
    kin: Kinematics,
    cylinder: Cylinder,
    ring: RingState,
    steps_per_cycle: usize,
    dt_s: f64,
    cycle: usize,
    step: usize,
    total_steps: usize,
    frames: Vec<Frame>,
    fields: Vec<FieldFrame>,
    prev_h: Vec<f64>,
    /// The state the last cycle ended in (see [`CycleStepper::cycle_state`]).
    prev_state: Vec<(Vec<f64>, f64)>,
    /// h_m over the cycle before the previous one (period-2 check).
    prev2_h: Vec<f64>,
    /// The periodicity residuals of the last two cycles.
    residual_last: f64,
    residual_two_back: f64,
    last_residual: f64,
    capture: FieldCapture,
    result: Option<CycleResult>,
    /// The last complete cycle while the run goes on.
    last_complete: Option<CycleResult>,
    /// The oil film on the liner (oil transport), and the ring's position
    /// at the last step (m).
    liner_oil: Option<LinerOil>,
    last_z_m: f64,
}

impl CycleStepper {
    /// A stepper at the start of the first cycle.
    pub fn new(params: Params) -> Result<Self, SolveError> {
        let kin = params.engine.kinematics();
        let steps_per_cycle = params.steps_per_cycle();
        let dt_s = params.numerics.crank_step_deg.to_radians() / kin.omega_rad_s;
        let ring = match params.model {
            // A rigid ring in a round bore sees the same film all round: one station.
            ModelKind::Rigid if !params.bore_out_of_round() => {
                RingState::Rigid(Box::new(RigidRing::new(&params)))
            }
            ModelKind::Rigid => RingState::Flexible(Box::new(FlexibleRing::new(&params, true)?)),
            ModelKind::Flexible | ModelKind::Blowby => {
                RingState::Flexible(Box::new(FlexibleRing::new(&params, false)?))
            }
        };
        let gas = if params.model == ModelKind::Blowby {
            let gas_err = |cause: crate::physics::gas::GasError| SolveError::Gas {
                crank_deg: -360.0,
                cause,
            };
            let net = GasNetwork::new(params.gas).map_err(gas_err)?;
            let state = net
                .initial_state(
                    params.chamber_pressure.at(START_CRANK_DEG),
                    params.crankcase_pressure_pa,
                )
                .map_err(gas_err)?;
            Some(GasRun {
                net,
                state,
                last_friction_n: 0.0,
                flank_area_m2: std::f64::consts::PI
                    * params.engine.bore_m
                    * params.ring.radial_thickness_m,
                ring_mass_kg: params.ring.mass_per_length_kg_m() * params.circumference_m(),
                face_gas: FaceGas::at_ring_temperature(&params.gas),
                circumference_m: params.circumference_m(),
            })
        } else {
            None
        };
        Ok(Self {
            gas,
            cylinder: params.engine.cylinder(),
            kin,
            ring,
            steps_per_cycle,
            dt_s,
            cycle: 1,
            step: start_step(&params),
            total_steps: 0,
            frames: Vec::with_capacity(steps_per_cycle),
            fields: Vec::new(),
            prev_h: Vec::new(),
            prev_state: Vec::new(),
            prev2_h: Vec::new(),
            residual_last: f64::NAN,
            residual_two_back: f64::NAN,
            last_residual: f64::NAN,
            capture: FieldCapture::None,
            result: None,
            last_complete: None,
            liner_oil: params
                .oil_transport
                .map(|t| LinerOil::new(params.engine.stroke_m, &t)),
            last_z_m: f64::NAN,
            params,
        })
    }

    /// Chooses which steps keep their fields (before or during a run; applies
    /// from the next cycle).
    pub fn set_field_capture(&mut self, capture: FieldCapture) {
        self.capture = capture;
    }

    /// The parameters being solved.
    pub fn params(&self) -> &Params {
        &self.params
    }

    /// Frames of the cycle in progress.
    pub fn current_frames(&self) -> &[Frame] {
        &self.frames
    }

    /// The result, once finished.
    pub fn result(&self) -> Option<&CycleResult> {
        self.result.as_ref()
    }

    /// The last complete cycle before the one in progress (none during the
    /// first): what a run that cannot go on still has to show. Its summary
    /// says it is not periodic unless it was.
    pub fn last_complete_cycle(&self) -> Option<&CycleResult> {
        self.last_complete.as_ref()
    }

    /// Takes the result, once finished.
    pub fn into_result(self) -> Option<CycleResult> {
        self.result
    }

    /// Whether the run is complete.
    pub fn is_finished(&self) -> bool {
        self.result.is_some()
    }

    /// Progress of the run.
    pub fn progress(&self) -> Progress {
        let max_cycles = self.params.numerics.max_cycles;
        let expected = 2.0_f64.min(max_cycles as f64).max(self.cycle as f64);
        let done = (self.cycle - 1) as f64 + self.step as f64 / self.steps_per_cycle as f64;
        Progress {
            cycle: self.cycle,
            step_in_cycle: self.step,
            steps_per_cycle: self.steps_per_cycle,
            max_cycles,
            last_residual: self.last_residual,
            fraction: if self.is_finished() {
                1.0
            } else {
                (done / expected).min(0.99)
            },
        }
    }

    fn crank_deg(&self, step: usize) -> f64 {
        -360.0 + step as f64 * self.params.numerics.crank_step_deg
    }

    fn wants_fields(&self, crank_deg: f64) -> bool {
        match &self.capture {
            FieldCapture::None => false,
            FieldCapture::All => true,
            FieldCapture::At(list) => {
                let half = 0.5 * self.params.numerics.crank_step_deg;
                list.iter().any(|&a| {
                    let d = (crank_deg - a + 360.0).rem_euclid(720.0) - 360.0;
                    d > -half - 1e-9 && d <= half - 1e-9
                })
            }
        }
    }

    /// Advances one crank step.
    pub fn step(&mut self) -> Result<StepStatus, SolveError> {
        if self.is_finished() {
            return Ok(StepStatus::Finished);
        }
        let crank_deg = self.crank_deg(self.step);
        let phi = crank_deg.to_radians();
        let s = self.kin.displacement_m(phi);
        let u = self.kin.sliding_velocity_m_s(phi);
        let temp_k = self.params.liner_temperature.at(s);
        let ctx = StepContext {
            crank_deg,
            dt_s: self.dt_s,
            displacement_m: s,
            elastic_pressure_pa: self.params.elastic_pressure_at_pa(s),
            sliding_m_s: u,
            piston_acceleration_m_s2: self.kin.piston_acceleration_m_s2(phi),
            p_chamber_pa: self.params.chamber_pressure.at(crank_deg),
            p_crankcase_pa: self.params.crankcase_pressure_pa,
            temp_k,
            rheology: self.params.lubricant.at_temperature(temp_k),
        };
        let mut frame = Frame::empty(crank_deg);
        frame.time_s = self.step as f64 * self.dt_s;
        frame.piston_displacement_m = s;
        frame.piston_velocity_m_s = -u;
        frame.sliding_velocity_m_s = u;
        frame.p_chamber_pa = ctx.p_chamber_pa;
        frame.liner_temp_k = temp_k;
        let want_fields = self.wants_fields(crank_deg);
        let mut bc = Boundary {
            p_top_pa: ctx.p_chamber_pa,
            p_bot_pa: ctx.p_crankcase_pa,
            p_back_pa: ctx.p_chamber_pa,
        };
        if let Some(g) = &mut self.gas {
            let gas_err = |cause: GasError| SolveError::Gas { crank_deg, cause };
            let (seat, axial) = g.seat(ctx.piston_acceleration_m_s2);
            let face = g.face(&self.ring, self.total_steps > 0).map_err(gas_err)?;
            let out = g
                .net
                .step(
                    &g.state,
                    ctx.dt_s,
                    ctx.p_chamber_pa,
                    ctx.p_crankcase_pa,
                    seat,
                    &face,
                )
                .map_err(gas_err)?;
            g.state = out.state;
            let [p1, p2, p3] = g.state.pressure_pa;
            bc = Boundary {
                p_top_pa: p1,
                p_bot_pa: p3,
                p_back_pa: p2,
            };
            frame.p_topland_pa = p1;
            frame.p_behind_ring_pa = p2;
            frame.p_second_land_pa = p3;
            frame.mdot_kg_s = out.mass_flow_kg_s;
            frame.power_gas_w = out.power_gas_w;
            frame.blowby_step_kg = out.mass_to_crankcase_kg;
            frame.face_open_fraction = face.open_fraction();
            frame.ring_seat = if seat == RingSeat::Lower { 1.0 } else { -1.0 };
            frame.axial_force_n = axial;
        }
        frame.p_top_pa = bc.p_top_pa;
        frame.p_bottom_pa = bc.p_bot_pa;
        frame.p_back_pa = bc.p_back_pa;
        // Oil transport: the ring's supply is the liner's film just ahead
        // (it travels at ds/dt = −U).
        // A profile along the stroke: the film at the ring's position.
        let supply = match (&self.liner_oil, &self.params.oil_supply_profile) {
            (Some(lo), _) => Some(lo.ahead(s, -u)),
            (None, Some(profile)) => Some(profile.at(s)),
            (None, None) => None,
        };
        if let Some(ahead) = supply {
            frame.oil_supply_m = ahead;
            match &mut self.ring {
                RingState::Flexible(ring) => ring.set_oil_supply(ahead),
                RingState::Rigid(ring) => ring.set_oil_supply(ahead),
            }
        } else if let Some(v) = self.params.oil_supply_m {
            frame.oil_supply_m = v;
        }
        let field = match &mut self.ring {
            RingState::Flexible(ring) => {
                ring.step(&ctx, &bc, &mut frame)?;
                want_fields.then(|| ring.fields(crank_deg))
            }
            RingState::Rigid(ring) => {
                ring.step(&ctx, &bc, &mut frame)?;
                want_fields.then(|| {
                    let c = ring.conjunction();
                    FieldFrame {
                        crank_deg,
                        h_m: c.film_thickness_m().iter().map(|&v| v as f32).collect(),
                        p_pa: c.film().pressure_pa().iter().map(|&v| v as f32).collect(),
                        cavitated: c.film().cavitated().to_vec(),
                        film_fraction: c.film().film_fraction().iter().map(|&v| v as f32).collect(),
                        starved: c.film().starved_nodes(),
                        liner_oil_m: Vec::new(),
                        deflection_m: vec![0.0],
                    }
                })
            }
        };
        if let Some(lo) = &mut self.liner_oil {
            if self.last_z_m.is_finite() {
                lo.deposit(self.last_z_m, s, frame.oil_left_m);
            }
            frame.liner_mean_oil_m = lo.mean_m();
        }
        let field = field.map(|mut f| {
            if let Some(lo) = &self.liner_oil {
                f.liner_oil_m = lo.values().iter().map(|&v| v as f32).collect();
            }
            f
        });
        self.last_z_m = s;
        frame.friction_total_n = frame.friction_viscous_n + frame.friction_boundary_n;
        if let Some(g) = &mut self.gas {
            g.last_friction_n = frame.friction_total_n;
        }
        frame.power_friction_w = (frame.friction_total_n * u).abs();
        frame.power_viscous_w = (frame.friction_viscous_n * u).abs();
        frame.power_boundary_w = (frame.friction_boundary_n * u).abs();
        self.frames.push(frame);
        if let Some(f) = field {
            self.fields.push(f);
        }
        self.step += 1;
        self.total_steps += 1;
        if self.step < self.steps_per_cycle {
            return Ok(StepStatus::Stepped);
        }
        self.end_cycle()
    }

    /// The state the next step starts from, in groups of like quantities:
    /// the ring's (clearance history, and for the flexible ring its modal
    /// coordinates, velocities and accelerations) and the blow-by
    /// network's (gas pressures, the last friction, the ring's seat and
    /// the transient window left). The films' warm starts are left out:
    /// they change only the solver's path, not its answer.
    fn cycle_state(&self) -> Vec<(Vec<f64>, f64)> {
        let dt_s = self.dt_s;
        let mut groups = match &self.ring {
            RingState::Rigid(r) => vec![(r.history().values(), 0.0)],
            RingState::Flexible(r) => r.periodic_state(dt_s),
        };
        if groups.is_empty() {
            return groups;
        }
        if let Some(g) = &self.gas {
            groups.push((g.state.pressure_pa.to_vec(), 1.0));
            groups.push((vec![g.last_friction_n], 1e-6));
            let seat = match g.state.seat {
                None => 0.0,
                Some(crate::physics::gas::RingSeat::Upper) => 1.0,
                Some(crate::physics::gas::RingSeat::Lower) => 2.0,
            };
            groups.push((vec![seat], 1.0));
            groups.push((vec![g.state.transient_left_s], dt_s));
        }
        // The liner's oil film (oil transport), against 1 nm.
        if let Some(lo) = &self.liner_oil {
            groups.push((lo.values().to_vec(), 1e-9));
        }
        groups
    }

    fn end_cycle(&mut self) -> Result<StepStatus, SolveError> {
        let h: Vec<f64> = self.frames.iter().map(|f| f.h_m_m).collect();
        let against = |prev: &[f64]| {
            // The start-up cycle is shorter (it starts at START_CRANK_DEG):
            // compare the steps both cycles have.
            if !prev.is_empty() && prev.len() <= h.len() {
                h[h.len() - prev.len()..]
                    .iter()
                    .zip(prev)
                    .map(|(a, b)| ((a - b) / a).abs())
                    .fold(0.0, f64::max)
            } else {
                f64::NAN
            }
        };
        // Two tests of periodicity, the cycle taken as periodic when either
        // holds: h_m over this cycle against the last one; and the state
        // the next cycle starts from against the one this cycle started
        // from. The model is deterministic, so a cycle that starts where
        // the last one did repeats it: when the state is within the
        // tolerance, so is the next cycle (the start-up cycle usually
        // forgets its guessed start within the cycle, so this saves the
        // third cycle that the first test needs to see it).
        let state = self.cycle_state();
        let state_residual = state_change(&state, &self.prev_state);
        self.prev_state = state;
        let curve_residual = against(&self.prev_h);
        let residual = curve_residual.min(state_residual);
        // A cycle that repeats the one two back but not the last: the run
        // has settled into an alternation of two cycles (flank switching
        // with the blow-by network can do this); more cycles change nothing.
        let two_cycle_residual = against(&self.prev2_h);
        self.last_residual = residual;
        let tol = self.params.numerics.periodicity_tol;
        let periodic = residual < tol;
        // The alternation test below keeps to the h_m curves.
        // Told apart from an alternation that is still dying away (which
        // would shrink the residual against the last cycle by q² every two
        // cycles): that residual must have held within 5 % over two cycles.
        let steady = self.residual_two_back.is_finite()
            && (curve_residual - self.residual_two_back).abs() < 0.05 * curve_residual;
        let alternating = two_cycle_residual < tol && steady;
        self.residual_two_back = std::mem::replace(&mut self.residual_last, curve_residual);
        let cycle = self.cycle;
        let last = periodic || alternating || cycle >= self.params.numerics.max_cycles;
        {
            let frames = std::mem::take(&mut self.frames);
            let fields = std::mem::take(&mut self.fields);
            let ctx = SummaryContext {
                model: self.params.model.as_str(),
                speed_rpm: self.params.engine.speed_rpm,
                cycle_time_s: 2.0 * self.kin.revolution_time_s(),
                displaced_volume_m3: self.cylinder.displaced_volume_m3(),
                cycles: cycle,
                periodicity_residual: residual,
                periodic,
                two_cycle_residual,
                alternating,
                steps: self.total_steps,
                gas_constant_j_kg_k: self.params.gas.r_gas_j_per_kg_k,
            };
            let summary = summarize(&frames, &ctx);
            let (nodes_x_m, stations) = match &self.ring {
                RingState::Rigid(r) => (
                    r.conjunction().film().nodes_m().to_vec(),
                    vec![std::f64::consts::PI],
                ),
                RingState::Flexible(r) => (r.nodes_x_m(), r.stations_theta_rad().to_vec()),
            };
            let result = CycleResult {
                frames,
                fields,
                nodes_x_m,
                stations_theta_rad: stations,
                summary,
            };
            if last {
                self.result = Some(result);
                return Ok(StepStatus::Finished);
            }
            self.last_complete = Some(result);
        }
        self.prev2_h = std::mem::replace(&mut self.prev_h, h);
        self.frames = Vec::with_capacity(self.steps_per_cycle);
        self.cycle += 1;
        self.step = 0;
        Ok(StepStatus::CycleDone { cycle, residual })
    }

    /// Runs to the end, calling `on_progress` after every step and stopping
    /// with [`SolveError::Cancelled`] as soon as `cancel` is set.
    pub fn run_to_end(
        mut self,
        cancel: &AtomicBool,
        mut on_progress: impl FnMut(&Progress),
    ) -> Result<CycleResult, SolveError> {
        loop {
            if cancel.load(Ordering::Relaxed) {
                return Err(SolveError::Cancelled);
            }
            let st = self.step()?;
            on_progress(&self.progress());
            if st == StepStatus::Finished {
                break;
            }
        }
        self.result.ok_or(SolveError::Cancelled)
    }
}

/// Runs a whole solve without progress reporting.
pub fn solve(params: Params) -> Result<CycleResult, SolveError> {
    CycleStepper::new(params)?.run_to_end(&AtomicBool::new(false), |_| {})
}

/// How far `state` is from `prev` (both from [`CycleStepper::cycle_state`]):
/// the largest change in any group relative to that group's largest
/// magnitude, or its floor if that is larger (so each group is measured on
/// its own scale, and noise below the floor counts as zero); NaN when there
/// is nothing to compare against.
fn state_change(state: &[(Vec<f64>, f64)], prev: &[(Vec<f64>, f64)]) -> f64 {
    if prev.len() != state.len() || prev.is_empty() {
        return f64::NAN;
    }
    let mut worst: f64 = 0.0;
    for ((a, floor), (b, _)) in state.iter().zip(prev) {
        // A non-finite value makes the state not comparable.
        if a.len() != b.len() || a.iter().chain(b).any(|v| !v.is_finite()) {
            return f64::NAN;
        }
        let scale = a.iter().chain(b).fold(*floor, |m, v| m.max(v.abs()));
        if scale == 0.0 {
            continue;
        }
        let d = a
            .iter()
            .zip(b)
            .fold(0.0_f64, |m, (x, y)| m.max((x - y).abs()));
        // NaN-safe: a NaN change makes the state not comparable.
        worst = if d.is_nan() {
            f64::NAN
        } else {
            worst.max(d / scale)
        };
        if worst.is_nan() {
            return f64::NAN;
        }
    }
    worst
}

#[cfg(test)]
mod tests {
    use super::state_change;

    /// Each group is measured on its own scale, noise below a group's
    /// floor counts as zero, and a missing or mismatched state is not
    /// comparable (NaN).
    #[test]
    fn state_change_per_group() {
        let a = vec![(vec![1e-6, 2e-6], 0.0), (vec![1e5, 2e5], 1.0)];
        let b = vec![(vec![1.001e-6, 2e-6], 0.0), (vec![1e5, 2.0002e5], 1.0)];
        let d = state_change(&a, &b);
        assert!((d - 1e-9 / 2e-6).abs() < 1e-12, "{d}");
        // Round-off of a round ring's deflection against a 1 nm floor.
        let n = vec![(vec![3e-24, -1e-23], 1e-9)];
        let m = vec![(vec![-2e-24, 4e-24], 1e-9)];
        assert!(state_change(&n, &m) < 1e-13);
        assert!(state_change(&a, &[]).is_nan());
        assert!(state_change(&a, &n).is_nan());
        let nan = vec![(vec![f64::NAN, 2e-6], 0.0), (vec![1e5, 2e5], 1.0)];
        assert!(state_change(&nan, &a).is_nan());
    }
}
