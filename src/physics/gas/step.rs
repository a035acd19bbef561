//! The implicit time step of the network: backward Euler with Newton, exact
//! mass bookkeeping, and sub-steps where needed.
//!
//! # Scheme: backward Euler
//!
//! The volumes are tiny and the channels wide: the chamber ↔ V1 time constant
//! is about 1e−8 s and an open flank's 1e−5…1e−4 s (shorter at high
//! pressure), against a 1° step of 4.2e−5 s at 4000 rpm, while V3 relaxes
//! over hundreds of degrees. The
//! system is very stiff, so the step is backward Euler (L-stable: fast modes
//! are damped, not ringing; pressures stay positive), boundary pressures
//! taken at the new time level, solved by Newton ([`super::newton`]) with the
//! analytic Jacobian ([`super::network`]).
//!
//! After Newton converges to P*, the new masses are formed from the reported
//! flows, `m_i^{n+1} = m_i^n + Δt Σ_k B_ik ṁ_k(P*)`, so mass is conserved to
//! rounding whatever the residual (which moves P^{n+1} from P* by at most
//! tol · P_scale). BDF2 was not chosen: its update mixes two old levels, so
//! the mass crossing each boundary in a step is no longer a function of that
//! step's own flows, and its error constant buys little next to the
//! transient resolution below. Backward Euler is first order; test
//! `step_halving` shows it.
//!
//! # Sub-steps
//!
//! Inside a step the chamber and crankcase pressures are interpolated
//! linearly between the state's values ([`super::GasState::chamber_pa`], …)
//! and the step's; each sub-step is a backward-Euler step to its own end.
//! The reported flows and powers are then means over the step (mass and
//! energy per path divided by Δt), still exactly consistent with the mass
//! update, and `substeps` counts them.
//!
//! - **Newton rescue.** If Newton fails (iteration limit, singular Jacobian,
//!   stalled line search, a non-positive pressure), the (sub-)step is halved,
//!   recursively, at most [`super::NetworkOptions::max_halvings`] times; then
//!   [`super::GasError::NewtonDidNotConverge`] reports why.
//! - **Flank-opening transients.** When the seat changes, the flank that
//!   opens lets the groove equalise with its neighbour: a fast start (tens of
//!   µs while the pressure difference is bars) and a tail with time constant
//!   `C_2 / (2 k P)` ≈ 1e−4 s at 1 bar, i.e. about one 1° step at 4000 rpm.
//!   Plain backward Euler at 1° gets the end state right but under-counts the
//!   energy dissipated on the way (it sees only the end-of-step pressure
//!   difference): the cycle-mean gas power came out 2 % low, and step halving
//!   was pre-asymptotic (difference ratios 1.3, 1.5, 1.7, 1.8 instead of 2).
//!   So every step that starts within [`super::NetworkOptions::transient_window_s`]
//!   (default 0.5 ms) of a seat change ([`super::GasState::seat`] differs
//!   from the step's seat) is cut into 2^k equal sub-steps no longer than
//!   [`super::NetworkOptions::transient_max_substep_s`] (default 1 µs). The
//!   sub-step is then the same at every outer step size that is a power-of-two
//!   division of another, so the transient's small error cancels in step
//!   halving and the global error is first order. Other jumps (a state far
//!   from equilibrium, a chamber pressure jump) are integrated stably but not
//!   specially resolved.

use super::error::GasError;
use super::face_leak::{FaceChannel, FaceLeak};
use super::network::{check_pressure, Boundary, GasNetwork};
use super::newton::{NewtonFailure, SubStep};
use super::path::{GasPath, RingSeat, PATH_COUNT};
use super::state::{GasState, GasStepOutput};

/// Boundary at the step start and end, the seat's flank conductances and
/// the face path's open stations (held through the step).
#[derive(Debug, Clone, Copy)]
struct StepPlan<'a> {
    dt: f64,
    start: (f64, f64),
    end: (f64, f64),
    k_upper: f64,
    k_lower: f64,
    face: &'a [FaceChannel],
}

impl<'a> StepPlan<'a> {
    /// Boundary at fraction `s` ∈ [0, 1] of the step (linear in time).
    fn boundary_at(&self, s: f64) -> Boundary<'a> {
        let lerp = |a: f64, b: f64| if s >= 1.0 { b } else { a + s * (b - a) };
        Boundary {
            p_ch: lerp(self.start.0, self.end.0),
            p_cc: lerp(self.start.1, self.end.1),
            k_upper: self.k_upper,
            k_lower: self.k_lower,
            face: self.face,
        }
    }
}

/// A part [s0, s1] of a step, as fractions of Δt, and how often it was halved.
#[derive(Debug, Clone, Copy)]
struct Span {
    s0: f64,
    s1: f64,
    halvings: u32,
}

impl Span {
    const WHOLE: Span = Span {
        s0: 0.0,
        s1: 1.0,
        halvings: 0,
    };

    fn split(self) -> (Span, Span) {
        let mid = 0.5 * (self.s0 + self.s1);
        let halvings = self.halvings + 1;
        (
            Span {
                s0: self.s0,
                s1: mid,
                halvings,
            },
            Span {
                s0: mid,
                s1: self.s1,
                halvings,
            },
        )
    }
}

/// Running sums over the sub-steps of one step.
#[derive(Debug, Clone, Copy, Default)]
struct StepSums {
    path_mass_kg: [f64; PATH_COUNT],
    path_energy_j: [f64; PATH_COUNT],
    iterations: usize,
    substeps: usize,
}

impl GasNetwork {
    /// One step of `dt_s` (s) from `state` to the new time level, with the
    /// chamber and crankcase at `p_chamber_pa`, `p_crankcase_pa` (Pa) at the
    /// new level, the ring on `seat` throughout the step (see [`RingSeat`])
    /// and the ring-face path `face` open where it says, held through the
    /// step ([`face_leak`](mod@super::face_leak); [`FaceLeak::sealed`] leaves the network
    /// exactly as without the path). Backward Euler + Newton, sub-stepped
    /// where needed (module docs). Errors: a non-positive or non-finite
    /// `dt_s` or pressure, or [`GasError::NewtonDidNotConverge`] with the
    /// residual, iterations and sub-step size of the last attempt.
    pub fn step(
        &self,
        state: &GasState,
        dt_s: f64,
        p_chamber_pa: f64,
        p_crankcase_pa: f64,
        seat: RingSeat,
        face: &FaceLeak,
    ) -> Result<GasStepOutput, GasError> {
        if !(dt_s.is_finite() && dt_s > 0.0) {
            return Err(GasError::InvalidTimeStep { value: dt_s });
        }
        self.check_state(state)?;
        check_pressure("chamber pressure", p_chamber_pa)?;
        check_pressure("crankcase pressure", p_crankcase_pa)?;
        let (k_upper, k_lower) = self.flank_conductances(seat);
        let plan = StepPlan {
            dt: dt_s,
            start: (state.chamber_pa, state.crankcase_pa),
            end: (p_chamber_pa, p_crankcase_pa),
            k_upper,
            k_lower,
            face: face.channels(),
        };
        let p0 = state.pressure_pa;
        let b_end = plan.boundary_at(1.0);
        let mut sums = StepSums::default();
        let window_left = if state.seat.is_some_and(|s| s != seat) {
            self.options.transient_window_s
        } else {
            state.transient_left_s.max(0.0)
        };
        let in_window = self.options.resolve_transients && window_left > 0.0;
        let p_new = if in_window {
            self.uniform_substeps(p0, &plan, &mut sums)?
        } else {
            match self.newton(&p0, dt_s, &b_end) {
                Ok(sub) => match self.commit(&p0, dt_s, &b_end, &sub, &mut sums) {
                    Some(p) => p,
                    None => self.halve(
                        p0,
                        Span::WHOLE,
                        &plan,
                        &mut sums,
                        non_positive(sub.iterations),
                    )?,
                },
                Err(fail) => self.halve(p0, Span::WHOLE, &plan, &mut sums, fail)?,
            }
        };
        let inv_dt = 1.0 / dt_s;
        let mass_flow_kg_s = sums.path_mass_kg.map(|m| m * inv_dt);
        let power_w = sums.path_energy_j.map(|e| e * inv_dt);
        Ok(GasStepOutput {
            state: GasState {
                pressure_pa: p_new,
                chamber_pa: p_chamber_pa,
                crankcase_pa: p_crankcase_pa,
                seat: Some(seat),
                transient_left_s: if in_window {
                    (window_left - dt_s).max(0.0)
                } else {
                    0.0
                },
            },
            mass_flow_kg_s,
            power_w,
            power_gas_w: power_w.iter().sum(),
            mass_from_chamber_kg: sums.path_mass_kg[GasPath::TopLand.index()],
            mass_to_crankcase_kg: sums.path_mass_kg[GasPath::SecondRingGap.index()],
            newton_iterations: sums.iterations,
            substeps: sums.substeps,
            transient_resolved: in_window,
        })
    }

    /// Accepts a converged sub-step of length `h`: forms the new pressures from
    /// the mass update and adds its masses and energies to `sums`. `None` if a
    /// new pressure would not be positive.
    fn commit(
        &self,
        p_old: &[f64; 3],
        h: f64,
        b: &Boundary<'_>,
        sub: &SubStep,
        sums: &mut StepSums,
    ) -> Option<[f64; 3]> {
        let q = Self::net_mass_flow(&sub.mass_flow_kg_s);
        let mut p_new = [0.0; 3];
        for (i, pn) in p_new.iter_mut().enumerate() {
            // m^{n+1} = m^n + h Σ_k B_ik ṁ_k: exact mass conservation.
            *pn = (self.capacity[i] * p_old[i] + h * q[i]) / self.capacity[i];
        }
        if p_new.iter().any(|v| !(v.is_finite() && *v > 0.0)) {
            return None;
        }
        let powers = self.path_powers(&sub.pressure_pa, b, &sub.mass_flow_kg_s);
        for ((mass, energy), (mk, pk)) in sums
            .path_mass_kg
            .iter_mut()
            .zip(sums.path_energy_j.iter_mut())
            .zip(sub.mass_flow_kg_s.iter().zip(powers))
        {
            *mass += h * mk;
            *energy += h * pk;
        }
        sums.iterations += sub.iterations;
        sums.substeps += 1;
        Some(p_new)
    }

    /// Backward Euler over `span` of the step, halving on failure.
    fn advance(
        &self,
        p_old: [f64; 3],
        span: Span,
        plan: &StepPlan<'_>,
        sums: &mut StepSums,
    ) -> Result<[f64; 3], GasError> {
        let h = (span.s1 - span.s0) * plan.dt;
        let b = plan.boundary_at(span.s1);
        match self.newton(&p_old, h, &b) {
            Ok(sub) => match self.commit(&p_old, h, &b, &sub, sums) {
                Some(p) => Ok(p),
                None => self.halve(p_old, span, plan, sums, non_positive(sub.iterations)),
            },
            Err(fail) => self.halve(p_old, span, plan, sums, fail),
        }
    }

    /// Splits `span` in two after `fail`, or gives up with its reason.
    fn halve(
        &self,
        p_old: [f64; 3],
        span: Span,
        plan: &StepPlan<'_>,
        sums: &mut StepSums,
        fail: NewtonFailure,
    ) -> Result<[f64; 3], GasError> {
        sums.iterations += fail.iterations;
        if span.halvings >= self.options.max_halvings {
            return Err(GasError::NewtonDidNotConverge {
                reason: fail.reason,
                residual: fail.residual,
                tolerance: self.options.newton_tolerance,
                iterations: fail.iterations,
                dt_s: (span.s1 - span.s0) * plan.dt,
                halvings: span.halvings,
            });
        }
        let (first, second) = span.split();
        let p_mid = self.advance(p_old, first, plan, sums)?;
        self.advance(p_mid, second, plan, sums)
    }

    /// The step cut into 2^k equal sub-steps of at most
    /// `transient_max_substep_s` (k ≤ 20).
    fn uniform_substeps(
        &self,
        p0: [f64; 3],
        plan: &StepPlan<'_>,
        sums: &mut StepSums,
    ) -> Result<[f64; 3], GasError> {
        let ratio = plan.dt / self.options.transient_max_substep_s;
        let k = if ratio > 1.0 {
            ratio.log2().ceil().min(20.0)
        } else {
            0.0
        };
        // k ≤ 20 is an exact small integer.
        let parts = (k.exp2()) as u32;
        let mut p = p0;
        for j in 0..parts {
            let s0 = f64::from(j) / f64::from(parts);
            let s1 = if j + 1 == parts {
                1.0
            } else {
                f64::from(j + 1) / f64::from(parts)
            };
            p = self.advance(
                p,
                Span {
                    s0,
                    s1,
                    halvings: 0,
                },
                plan,
                sums,
            )?;
        }
        Ok(p)
    }
}

fn non_positive(iterations: usize) -> NewtonFailure {
    NewtonFailure {
        reason: "non-positive pressure",
        residual: f64::NAN,
        iterations,
    }
}
