//! Model (i): the rigid ring (docs/model.md §7).
//!
//! Per unit circumferential length, outward positive:
//!
//! ```text
//! m' d²(−h_m)/dt² = (p_e + P_back) b − w_h − w_a
//! ```
//!
//! solved for h_m at every step with the squeeze (BDF2) and inertia
//! discretised implicitly (see `history`), by the safeguarded Newton
//! iteration of `balance` on R(h) = (p_e + P_back) b − w_h − w_a + m' ḧ, to
//! |R| ≤ tol · max(applied, w_h + w_a). The film's piezo-viscous rheology is
//! updated once per evaluation (lagged) and the iteration continues until it
//! has settled too, so the balance and the rheology converge together.

use super::balance::{solve_monotone, Root, RootFailure, LOAD_JUMP_ACCEPT};
use super::error::{CapacitySituation, SolveError};
use super::frame::Frame;
use super::history::History;
use super::params::Params;
use super::ring_constants::RingConstants;
use super::step_context::StepContext;
use crate::physics::conjunction::{Conjunction, StationLoads, StationState};

/// The lagged rheology (one Newton update per balance evaluation) has
/// settled when the pressure field changes by less than this fraction of the
/// pressure scale: the load then moves by less than 1e−7 of itself, a tenth
/// of the default balance tolerance (1e−6).
pub const RHEOLOGY_SETTLED: f64 = 1e-7;

/// Residual reported for a trial clearance at which the film pressure has
/// no finite solution (N/m): larger than any load the ring can apply.
pub const UNBOUNDED_RESIDUAL: f64 = 1e30;

/// Initial guess of the clearance before any history exists (m).
pub const INITIAL_CLEARANCE_M: f64 = 2e-6;

/// Boundary pressures and the applied load of one step.
#[derive(Debug, Clone, Copy)]
pub struct Boundary {
    /// Top-edge pressure (Pa).
    pub p_top_pa: f64,
    /// Bottom-edge pressure (Pa).
    pub p_bot_pa: f64,
    /// Pressure behind the ring (Pa).
    pub p_back_pa: f64,
}

/// The rigid ring's state between steps.
#[derive(Debug, Clone)]
pub struct RigidRing {
    conj: Conjunction,
    history: History,
    rc: RingConstants,
}

impl RigidRing {
    /// A rigid ring for these parameters.
    pub fn new(p: &Params) -> Self {
        let conj = Conjunction::new(
            p.numerics.nodes_x,
            p.ring.face_width_m,
            &p.ring.profile,
            p.asperity_model(),
            p.friction,
        )
        .with_elastic_modulus(p.film_elastic_modulus_pa())
        .with_mass_conserving(
            p.cavitation == super::params::CavitationModel::MassConserving,
            p.oil_supply_m,
        );
        Self {
            conj,
            history: History::default(),
            rc: RingConstants::new(p),
        }
    }

    /// The conjunction (fields of the last step).
    pub fn conjunction(&self) -> &Conjunction {
        &self.conj
    }

    /// The film after the last step, with the circumferential length it
    /// stands for (the whole bore circumference, m).
    pub fn station_films(&self) -> impl Iterator<Item = (f64, &Conjunction)> + '_ {
        std::iter::once((self.rc.circ, &self.conj))
    }

    /// The oil supply ahead of the ring (m), oil transport.
    pub fn set_oil_supply(&mut self, supply_m: f64) {
        self.conj.set_oil_supply(Some(supply_m));
    }

    /// The clearance history.
    pub fn history(&self) -> &History {
        &self.history
    }

    /// Advances one step; returns the frame's ring values.
    pub fn step(
        &mut self,
        ctx: &StepContext,
        bc: &Boundary,
        frame: &mut Frame,
    ) -> Result<StationLoads, SolveError> {
        // Before any history the film is started from a guessed clearance at
        // rest, so that the squeeze term exists (the cycle starts at a TDC,
        // where U = 0 and a steady film carries no load).
        if self.history.h1.is_none() {
            self.history.push(INITIAL_CLEARANCE_M, ctx.dt_s);
        }
        let rates = self.history.rates(ctx.dt_s);
        self.conj.set_time_step(ctx.dt_s);
        let applied = self
            .rc
            .applied_n_per_m(ctx.elastic_pressure_pa, bc.p_back_pa);
        let h0 = self.history.predict().unwrap_or(INITIAL_CLEARANCE_M);
        let mut last: Option<(StationLoads, StationState)> = None;
        let mut last_err: Option<crate::physics::reynolds::FilmError> = None;
        let conj = &mut self.conj;
        let (m, piezo, p_cav, tol) = (self.rc.m_per_len, self.rc.piezo, self.rc.p_cav, self.rc.tol);
        let mut used = 0;
        // With elastic surfaces the clearance is the rigid-body approach,
        // which may be negative: the balance (a multiplicative search)
        // works on h + H (`approach::approach_per_load_m`, here with the
        // load spread evenly round the bore).
        let he = self.rc.approach_per_load * applied.abs();
        // First with the lagged rheology (fast); should the bracket collapse
        // or the iterations run out (the lag makes the residual depend on
        // the iteration history), again with the rheology converged at
        // every evaluation, where the residual is a continuous function of h.
        let mut outcome = Err(RootFailure::Evaluation(String::new()));
        for (pass, rheology_iterations) in [1usize, 0].into_iter().enumerate() {
            let start = if pass == 0 {
                h0
            } else {
                last.as_ref().map_or(h0, |(_, s)| s.clearance_m)
            };
            outcome = solve_monotone(start + he, 0.0, |h_shifted| {
                let h = h_shifted - he;
                let st = StationState {
                    clearance_m: h,
                    squeeze_m_s: rates.velocity(h),
                    dsqueeze_dclearance_1_s: rates.a,
                    sliding_m_s: ctx.sliding_m_s,
                    p_top_pa: bc.p_top_pa,
                    p_bot_pa: bc.p_bot_pa,
                    p_cav_pa: p_cav,
                    rheology: ctx.rheology,
                    piezo,
                    rheology_iterations,
                };
                match conj.loads(&st) {
                    Ok(l) => {
                        let r = applied - l.w_hydro - l.w_asperity + m * rates.acceleration(h);
                        let dr = -l.dw_hydro - l.dw_asperity + m * rates.c;
                        let scale = applied.abs().max(l.w_hydro.abs() + l.w_asperity.abs());
                        let settled =
                            rheology_iterations == 0 || l.film.rheology_change < RHEOLOGY_SETTLED;
                        last = Some((l, st));
                        // Converged when the balance holds and the rheology
                        // has settled; reported as exactly zero.
                        if r.abs() <= tol * scale && settled {
                            Ok((0.0, dr))
                        } else {
                            Ok((r, dr))
                        }
                    }
                    // No finite film at this trial clearance: the load it
                    // would carry is unbounded, so the clearance must grow.
                    Err(e) if e.is_unbounded_pressure() => Ok((-UNBOUNDED_RESIDUAL, 0.0)),
                    Err(e) => {
                        last_err = Some(e.clone());
                        Err(e.to_string())
                    }
                }
            });
            used += match &outcome {
                Ok(r) => r.iterations,
                Err(_) => 0,
            };
            if !matches!(
                outcome,
                Err(RootFailure::Collapsed { .. } | RootFailure::NotConverged { .. })
            ) {
                break;
            }
        }
        // A bracket collapsed between two evaluations. Onto a trial
        // clearance with no finite film: the root lies where the film's
        // pressure has none, past its largest load. Onto a jump of a
        // mass-conserving film's load (two film solutions, one on either
        // side; `LOAD_JUMP_ACCEPT`): accepted at the last evaluation, its
        // residual recorded, if the jump is small.
        let mut jump = 0.0;
        if let (Err(RootFailure::Collapsed { h, residual }), Some((l, st))) = (&outcome, &last) {
            if residual.abs() >= 0.5 * UNBOUNDED_RESIDUAL {
                return Err(SolveError::LoadCapacity {
                    crank_deg: ctx.crank_deg,
                    theta_deg: 180.0,
                    film_um: l.h_min_m.min(*h - he) * 1e6,
                    unbalanced: None,
                    situation: CapacitySituation {
                        elastic_surfaces: conj.is_elastic(),
                        flexible_ring: false,
                        round_bore: true,
                        starved: conj.oil_supply_m().is_some(),
                    },
                });
            }
            if conj.is_mass_conserving() && st.clearance_m == *h - he {
                let scale = applied.abs().max(l.w_hydro.abs() + l.w_asperity.abs());
                let frac = residual / scale;
                if frac.abs() > LOAD_JUMP_ACCEPT {
                    return Err(SolveError::LoadJump {
                        crank_deg: ctx.crank_deg,
                        film_um: l.h_min_m * 1e6,
                        unbalanced: frac.abs(),
                    });
                }
                jump = frac;
                outcome = Ok(Root {
                    h: *h,
                    iterations: used,
                });
                // (h is shifted by H like every root of the search.)
            }
        }
        let root = outcome.map_err(|f| match (f, last_err.take()) {
            (RootFailure::Evaluation(_), Some(cause)) => SolveError::Film {
                crank_deg: ctx.crank_deg,
                cause,
            },
            (f, _) => SolveError::Balance {
                crank_deg: ctx.crank_deg,
                reason: describe(&unshifted(f, he)),
            },
        })?;
        let root = Root {
            h: root.h - he,
            iterations: root.iterations.max(used),
        };
        let (mut loads, st) = last.ok_or(SolveError::Balance {
            crank_deg: ctx.crank_deg,
            reason: "no evaluation".into(),
        })?;
        self.conj.friction(&st, &mut loads);
        super::oil_film::fill_oil_frame(
            self.station_films(),
            ctx.sliding_m_s,
            ctx.rheology.density_kg_m3(0.0),
            frame,
        );
        self.conj.commit_step();
        self.history.push(root.h, ctx.dt_s);
        let c = self.rc.circ;
        frame.h_m_m = root.h;
        frame.h_min_m = loads.h_min_m;
        frame.h_contact_min_m = loads.h_contact_min_m;
        frame.lambda_min = loads.h_min_m / self.rc.sigma;
        frame.w_hydro_n = loads.w_hydro * c;
        frame.w_asperity_n = loads.w_asperity * c;
        frame.load_applied_n = applied * c;
        frame.friction_viscous_n = loads.friction_viscous * c;
        frame.friction_boundary_n = loads.friction_boundary * c;
        frame.p_max_film_pa = loads.film.p_max_pa;
        frame.balance_iterations = root.iterations;
        frame.load_jump_fraction = jump;
        Ok(loads)
    }
}

/// The failure with its clearances back in the model's terms (the search
/// ran on h + H, elastic surfaces).
fn unshifted(f: RootFailure, he: f64) -> RootFailure {
    match f {
        RootFailure::NoBracket {
            h_lo,
            h_hi,
            r_lo,
            r_hi,
        } => RootFailure::NoBracket {
            h_lo: h_lo - he,
            h_hi: h_hi - he,
            r_lo,
            r_hi,
        },
        RootFailure::NotConverged { h, residual } => RootFailure::NotConverged {
            h: h - he,
            residual,
        },
        RootFailure::Collapsed { h, residual } => RootFailure::Collapsed {
            h: h - he,
            residual,
        },
        other => other,
    }
}

fn describe(f: &RootFailure) -> String {
    match f {
        RootFailure::Evaluation(s) => s.clone(),
        RootFailure::NoBracket { h_lo, h_hi, r_lo, r_hi } => format!(
            "no clearance between {:.3e} m and {:.3e} m balances the load (residuals {:.3e} and {:.3e} N/m)",
            h_lo, h_hi, r_lo, r_hi
        ),
        RootFailure::NotConverged { h, residual } => {
            format!("iteration limit reached at h = {h:.3e} m (residual {residual:.3e} N/m)")
        }
        RootFailure::Collapsed { h, residual } => format!(
            "the residual jumps at h = {h:.3e} m (residual {residual:.3e} N/m remains): no clearance balances the load"
        ),
    }
}
