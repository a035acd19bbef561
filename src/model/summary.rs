//! Cycle integrals and statistics (docs/model.md §6, §10).
//!
//! With uniform crank steps the cycle mean of a quantity is the mean of its
//! step values (the periodic trapezoidal rule). P̄_f = (1/T)∮|f_t U| dt,
//! E_f = P̄_f T, FMEP share = E_f / V_d; "mean friction over a window" is
//! the mean of |f_t| over the steps inside it.

use super::frame::Frame;
use crate::physics::gas::GasPath;
use serde::Serialize;

/// The per-cycle summary written to `summary.json` (keys carry their unit).
#[derive(Debug, Clone, PartialEq, Serialize)]
#[allow(non_snake_case)]
pub struct Summary {
    /// Model that ran.
    pub model: String,
    /// Engine speed (rpm).
    pub speed_rpm: f64,
    /// Cycle-mean friction power loss (W).
    pub mean_power_friction_W: f64,
    /// Cycle-mean viscous share |f_v U| (W).
    pub mean_power_viscous_W: f64,
    /// Cycle-mean boundary share |f_b U| (W).
    pub mean_power_boundary_W: f64,
    /// Boundary share of the friction power (−).
    pub boundary_share: f64,
    /// Friction energy per cycle (J).
    pub energy_friction_J: f64,
    /// Friction mean effective pressure of the top ring (kPa).
    pub fmep_friction_kPa: f64,
    /// Smallest film over the cycle (µm).
    pub min_h_um: f64,
    /// Where the smallest film occurs (deg).
    pub min_h_crank_deg: f64,
    /// Smallest film ratio λ over the cycle (−).
    pub min_lambda: f64,
    /// Fraction of the cycle in mixed or boundary lubrication, λ < 3 (−).
    pub fraction_mixed: f64,
    /// Smallest contact film over the cycle (µm): the mean planes'
    /// separation, negative where the asperities interpenetrate past full
    /// contact (elastic surfaces); the smallest film between rigid ones.
    pub min_contact_film_um: f64,
    /// Share of the cycle's steps with the mean planes in contact
    /// somewhere (contact film ≤ 0) (−).
    pub fraction_full_contact: f64,
    /// Mean |f_t| over −45…45° (N).
    pub mean_abs_friction_m45_45_N: f64,
    /// Mean |f_t| over −45…0° (N).
    pub mean_abs_friction_m45_0_N: f64,
    /// Mean |f_t| over 0…45° (N).
    pub mean_abs_friction_0_45_N: f64,
    /// Largest |f_t| (N).
    pub max_abs_friction_N: f64,
    /// Largest film pressure (MPa).
    pub max_film_pressure_MPa: f64,
    /// Engine cycles run.
    pub cycles: usize,
    /// Largest relative change of h_m between the last two cycles (−).
    pub periodicity_residual: f64,
    /// Whether the periodicity tolerance was met.
    pub periodic: bool,
    /// Largest relative change of h_m against the cycle two back (−; NaN
    /// before the third cycle).
    pub two_cycle_residual: f64,
    /// The period the run settled into, in cycles: 1 (every cycle alike),
    /// 2 (cycles alternate in pairs: the tolerance is met against the cycle
    /// two back while the residual against the last one holds steady; the
    /// last cycle is the one reported) or 0 (neither within the cycles
    /// allowed).
    pub period_cycles: u32,
    /// Crank steps per cycle.
    pub steps_per_cycle: usize,
    /// Crank steps computed in all.
    pub steps: usize,
    /// Mean force-balance iterations per step (last cycle).
    pub mean_balance_iterations: f64,
    /// Largest force-balance iterations at one step (last cycle).
    pub max_balance_iterations: u32,
    /// Cycle-mean ring strain energy (J), flexible models (NaN otherwise).
    pub mean_strain_energy_J: f64,
    /// Mean film–ring coupling iterations per step (NaN for rigid).
    pub mean_coupling_iterations: f64,
    /// Largest film–ring coupling iterations (0 for rigid).
    pub max_coupling_iterations: u32,
    /// Steps of the cycle accepted at a jump of the film's load (the
    /// clearance found to 1e−9, the load discontinuous there: two film
    /// solutions, one on either side), and the largest force-balance
    /// residual so accepted, relative to the load (0 if none).
    pub steps_at_load_jump: usize,
    pub max_load_jump_fraction: f64,
    /// Steps of the cycle at which a rigid ring's film load jumped across
    /// a fold of a film (two solutions at one clearance: held open by the
    /// deflection, or collapsed onto the asperities) and the step was
    /// balanced by mixing the films on either side, and the largest such
    /// jump relative to the load (0 if none; docs/model.md §12.3).
    pub steps_mixed_at_fold: usize,
    pub max_fold_jump_fraction: f64,
    /// Cycle-mean gas power loss (W), blow-by model (NaN otherwise).
    pub mean_power_gas_W: f64,
    /// Mean gas power / mean friction power (−).
    pub gas_to_friction_ratio: f64,
    /// Gas mass into the crankcase per cycle (kg).
    pub blowby_kg_per_cycle: f64,
    /// Blow-by volume flow at 101 325 Pa and 293.15 K (L/min).
    pub blowby_l_min: f64,
    /// Share of the cycle the ring sits on its lower flank (−).
    pub fraction_lower_flank: f64,
    /// Net gas mass per cycle from the top land to the second land past the
    /// ring face, where the film does not seal (kg).
    pub face_leak_kg_per_cycle: f64,
    /// Share of the cycle's net leakage into the second land (V3) — over
    /// the lower flank, through the end gap and past the face — that went
    /// past the face (−). Over a periodic cycle that leakage is the blow-by
    /// into the crankcase. NaN when the net leakage is not positive.
    pub face_leak_share: f64,
    /// Cycle-mean share of the circumference open to the face flow (−).
    pub mean_face_open_fraction: f64,
    /// Gas that crossed the top ring into the second land (V3) per cycle,
    /// by any of its three paths (lower flank, end gap, face):
    /// `Σ_paths Σ_steps Δt max(ṁ_path, 0)` (kg).
    pub top_ring_forward_kg_per_cycle: f64,
    /// Reverse blow-by: gas that went back from the second land past the top
    /// ring, `Σ_paths Σ_steps Δt max(−ṁ_path, 0)` (kg). Over a periodic
    /// cycle forward − reverse is the blow-by into the crankcase.
    pub top_ring_reverse_kg_per_cycle: f64,
    /// [`Self::top_ring_forward_kg_per_cycle`] as a volume flow at
    /// 101 325 Pa and 293.15 K (L/min).
    pub top_ring_forward_l_min: f64,
    /// [`Self::top_ring_reverse_kg_per_cycle`] at 101 325 Pa, 293.15 K (L/min).
    pub top_ring_reverse_l_min: f64,
    /// Face path alone: gas past the face into the second land per cycle,
    /// `Σ Δt max(ṁ_face, 0)`, and back, `Σ Δt max(−ṁ_face, 0)` (kg).
    pub face_forward_kg_per_cycle: f64,
    pub face_reverse_kg_per_cycle: f64,
    /// Mass-conserving film: the share of the cycle's steps with a starved
    /// inlet (inlet film fraction below 1) (−); NaN for Swift–Stieber.
    pub starved_fraction: f64,
    /// Mass-conserving film: the relative closure of the cycle's oil
    /// balance, |Σ (in − out − storage)| / Σ (|in| + |out| + |storage|)
    /// over the steps (−); NaN for Swift–Stieber.
    pub oil_mass_balance_error: f64,
    /// Mass-conserving film: the cycle-mean oil film the ring leaves on the
    /// liner, q_out/|U| (µm; reversals left out); NaN for Swift–Stieber.
    pub mean_oil_left_um: f64,
    /// Oil transport: the cycle-mean film on the liner over the ring's
    /// travel (µm); NaN without transport.
    pub mean_liner_oil_um: f64,
    /// Wall time of the run (s), filled in by the caller that measured it.
    pub wall_time_s: f64,
}

impl Summary {
    /// How the run settled, in words: "periodic, residual …", "cycles
    /// alternate in pairs …" or "NOT periodic, residual …".
    pub fn periodicity_text(&self) -> String {
        match self.period_cycles {
            1 => format!("periodic, residual {:.2e}", self.periodicity_residual),
            2 => format!(
                "cycles alternate in pairs: periodic over two cycles (residual {:.2e}), \
                 the last one reported; residual against the one before {:.2e}",
                self.two_cycle_residual, self.periodicity_residual
            ),
            _ => format!("NOT periodic, residual {:.2e}", self.periodicity_residual),
        }
    }
}

fn mean_over<F: Fn(&Frame) -> f64>(frames: &[Frame], lo: f64, hi: f64, f: F) -> f64 {
    let (s, n) = frames
        .iter()
        .filter(|fr| fr.crank_deg >= lo - 1e-9 && fr.crank_deg <= hi + 1e-9)
        .fold((0.0, 0usize), |(s, n), fr| (s + f(fr), n + 1));
    if n == 0 {
        f64::NAN
    } else {
        s / n as f64
    }
}

fn mean<F: Fn(&Frame) -> f64>(frames: &[Frame], f: F) -> f64 {
    if frames.is_empty() {
        return f64::NAN;
    }
    frames.iter().map(f).sum::<f64>() / frames.len() as f64
}

/// Mean over the frames where the value is finite (NaN if none is).
fn finite_mean<F: Fn(&Frame) -> f64>(frames: &[Frame], f: F) -> f64 {
    let (sum, k) = frames
        .iter()
        .map(f)
        .filter(|v| v.is_finite())
        .fold((0.0, 0usize), |(s, k), v| (s + v, k + 1));
    if k == 0 {
        f64::NAN
    } else {
        sum / k as f64
    }
}

/// Share of the steps whose inlet film fraction is below 1 (by more than
/// 1e−9, the linear solve's round-off); NaN without a mass-conserving film.
fn starved_fraction(frames: &[Frame]) -> f64 {
    let with: Vec<f64> = frames
        .iter()
        .map(|f| f.inlet_film_fraction)
        .filter(|v| v.is_finite())
        .collect();
    if with.is_empty() {
        return f64::NAN;
    }
    with.iter().filter(|&&v| v < 1.0 - 1e-9).count() as f64 / with.len() as f64
}

/// |Σ (in − out − storage)| / Σ (|in| + |out| + |storage|) over the steps
/// (uniform steps: the time step cancels); NaN without a mass-conserving
/// film.
fn oil_balance_error(frames: &[Frame]) -> f64 {
    let (mut net, mut scale) = (0.0, 0.0);
    for f in frames {
        let (a, b, c) = (
            f.oil_flow_top_kg_s,
            f.oil_flow_bottom_kg_s,
            f.oil_storage_kg_s,
        );
        if a.is_finite() && b.is_finite() && c.is_finite() {
            net += a - b - c;
            scale += a.abs() + b.abs() + c.abs();
        }
    }
    if scale > 0.0 {
        (net / scale).abs()
    } else {
        f64::NAN
    }
}

/// Inputs of the summary that are not in the frames.
#[derive(Debug, Clone, Copy)]
pub struct SummaryContext<'a> {
    /// Model name.
    pub model: &'a str,
    /// Speed (rpm).
    pub speed_rpm: f64,
    /// Cycle period (s) = 2 revolutions.
    pub cycle_time_s: f64,
    /// Displaced volume (m³).
    pub displaced_volume_m3: f64,
    /// Cycles run.
    pub cycles: usize,
    /// Periodicity residual.
    pub periodicity_residual: f64,
    /// Whether it met the tolerance.
    pub periodic: bool,
    /// Residual against the cycle two back (NaN before the third cycle).
    pub two_cycle_residual: f64,
    /// Whether the cycles settled into alternating pairs.
    pub alternating: bool,
    /// Steps computed in all.
    pub steps: usize,
    /// Gas constant of the blow-by gas (J/(kg·K)), for the L/min conversion.
    pub gas_constant_j_kg_k: f64,
}

/// Computes the summary of one complete cycle.
pub fn summarize(frames: &[Frame], ctx: &SummaryContext<'_>) -> Summary {
    let p_f = mean(frames, |f| f.power_friction_w);
    let p_v = mean(frames, |f| f.power_viscous_w);
    let p_b = mean(frames, |f| f.power_boundary_w);
    let e_f = p_f * ctx.cycle_time_s;
    let (min_h, min_h_deg) = frames.iter().fold((f64::INFINITY, f64::NAN), |acc, f| {
        if f.h_min_m < acc.0 {
            (f.h_min_m, f.crank_deg)
        } else {
            acc
        }
    });
    let min_lambda = frames
        .iter()
        .map(|f| f.lambda_min)
        .fold(f64::INFINITY, f64::min);
    let mixed =
        frames.iter().filter(|f| f.lambda_min < 3.0).count() as f64 / frames.len().max(1) as f64;
    let n = frames.len().max(1) as f64;
    let p_gas = mean(frames, |f| f.power_gas_w);
    let blowby: f64 = frames.iter().map(|f| f.blowby_step_kg).sum();
    // L/min at 101 325 Pa, 293.15 K; a four-stroke runs rpm/2 cycles a minute.
    let rho_std = 101_325.0 / (ctx.gas_constant_j_kg_k * 293.15);
    let l_min = |kg_per_cycle: f64| kg_per_cycle / rho_std * 1e3 * ctx.speed_rpm / 2.0;
    let blowby_l_min = l_min(blowby);
    // Net mass per cycle of a path: Σ ṁ Δt, the step-mean flows times the
    // uniform step.
    let dt = ctx.cycle_time_s / n;
    let path_mass =
        |path: GasPath| -> f64 { frames.iter().map(|f| f.mdot_kg_s[path.index()] * dt).sum() };
    let face_kg = path_mass(GasPath::RingFace);
    let into_v3 = path_mass(GasPath::LowerFlank) + path_mass(GasPath::TopRingGap) + face_kg;
    // The signed parts of a path's flow, Σ Δt max(±ṁ, 0) (kg): NaN for
    // the models without the gas network (their flows are NaN).
    let split = |path: GasPath| -> (f64, f64) {
        let flows = frames.iter().map(|f| f.mdot_kg_s[path.index()]);
        if !flows.clone().any(f64::is_finite) {
            return (f64::NAN, f64::NAN);
        }
        flows
            .filter(|m| m.is_finite())
            .fold((0.0, 0.0), |(fwd, rev), m| {
                (fwd + m.max(0.0) * dt, rev + (-m).max(0.0) * dt)
            })
    };
    let (flank_fwd, flank_rev) = split(GasPath::LowerFlank);
    let (gap_fwd, gap_rev) = split(GasPath::TopRingGap);
    let (face_fwd, face_rev) = split(GasPath::RingFace);
    let (top_fwd, top_rev) = (
        flank_fwd + gap_fwd + face_fwd,
        flank_rev + gap_rev + face_rev,
    );
    Summary {
        mean_power_gas_W: p_gas,
        gas_to_friction_ratio: p_gas / p_f,
        blowby_kg_per_cycle: blowby,
        blowby_l_min,
        face_leak_kg_per_cycle: face_kg,
        face_leak_share: if into_v3 > 0.0 {
            face_kg / into_v3
        } else {
            f64::NAN
        },
        mean_face_open_fraction: mean(frames, |f| f.face_open_fraction),
        top_ring_forward_kg_per_cycle: top_fwd,
        top_ring_reverse_kg_per_cycle: top_rev,
        top_ring_forward_l_min: l_min(top_fwd),
        top_ring_reverse_l_min: l_min(top_rev),
        face_forward_kg_per_cycle: face_fwd,
        face_reverse_kg_per_cycle: face_rev,
        starved_fraction: starved_fraction(frames),
        oil_mass_balance_error: oil_balance_error(frames),
        mean_oil_left_um: finite_mean(frames, |f| f.oil_left_m) * 1e6,
        mean_liner_oil_um: finite_mean(frames, |f| f.liner_mean_oil_m) * 1e6,
        fraction_lower_flank: mean(frames, |f| {
            if f.ring_seat > 0.0 {
                1.0
            } else if f.ring_seat < 0.0 {
                0.0
            } else {
                f64::NAN
            }
        }),
        model: ctx.model.to_string(),
        speed_rpm: ctx.speed_rpm,
        mean_power_friction_W: p_f,
        mean_power_viscous_W: p_v,
        mean_power_boundary_W: p_b,
        boundary_share: if p_v + p_b > 0.0 {
            p_b / (p_v + p_b)
        } else {
            0.0
        },
        energy_friction_J: e_f,
        fmep_friction_kPa: e_f / ctx.displaced_volume_m3 / 1e3,
        min_h_um: min_h * 1e6,
        min_h_crank_deg: min_h_deg,
        min_lambda,
        fraction_mixed: mixed,
        min_contact_film_um: frames
            .iter()
            .map(|f| f.h_contact_min_m)
            .fold(f64::INFINITY, f64::min)
            * 1e6,
        fraction_full_contact: frames.iter().filter(|f| f.h_contact_min_m <= 0.0).count() as f64
            / n,
        mean_abs_friction_m45_45_N: mean_over(frames, -45.0, 45.0, |f| f.friction_total_n.abs()),
        mean_abs_friction_m45_0_N: mean_over(frames, -45.0, 0.0, |f| f.friction_total_n.abs()),
        mean_abs_friction_0_45_N: mean_over(frames, 0.0, 45.0, |f| f.friction_total_n.abs()),
        max_abs_friction_N: frames
            .iter()
            .map(|f| f.friction_total_n.abs())
            .fold(0.0, f64::max),
        max_film_pressure_MPa: frames.iter().map(|f| f.p_max_film_pa).fold(0.0, f64::max) / 1e6,
        cycles: ctx.cycles,
        periodicity_residual: ctx.periodicity_residual,
        periodic: ctx.periodic,
        two_cycle_residual: ctx.two_cycle_residual,
        period_cycles: if ctx.periodic {
            1
        } else if ctx.alternating {
            2
        } else {
            0
        },
        steps_per_cycle: frames.len(),
        steps: ctx.steps,
        mean_balance_iterations: frames
            .iter()
            .map(|f| f.balance_iterations as f64)
            .sum::<f64>()
            / n,
        max_balance_iterations: frames
            .iter()
            .map(|f| f.balance_iterations)
            .max()
            .unwrap_or(0),
        mean_strain_energy_J: mean(frames, |f| f.ring_strain_energy_j),
        mean_coupling_iterations: mean(frames, |f| f.coupling_iterations as f64),
        max_coupling_iterations: frames
            .iter()
            .map(|f| f.coupling_iterations)
            .max()
            .unwrap_or(0),
        steps_at_load_jump: frames
            .iter()
            .filter(|f| f.load_jump_fraction != 0.0)
            .count(),
        max_load_jump_fraction: frames
            .iter()
            .map(|f| f.load_jump_fraction.abs())
            .fold(0.0, f64::max),
        steps_mixed_at_fold: frames
            .iter()
            .filter(|f| f.fold_jump_fraction != 0.0)
            .count(),
        max_fold_jump_fraction: frames
            .iter()
            .map(|f| f.fold_jump_fraction.abs())
            .fold(0.0, f64::max),
        wall_time_s: f64::NAN,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ctx() -> SummaryContext<'static> {
        SummaryContext {
            model: "blowby",
            speed_rpm: 3000.0,
            cycle_time_s: 0.04,
            displaced_volume_m3: 4.5e-4,
            cycles: 2,
            periodicity_residual: 0.0,
            periodic: true,
            two_cycle_residual: f64::NAN,
            alternating: false,
            steps: 4,
            gas_constant_j_kg_k: 287.0,
        }
    }

    /// Four steps of Δt = 0.01 s with each path's flow given: the forward
    /// and reverse parts are each path's own positive and negative parts,
    /// summed (docs/model.md §12.4), and forward − reverse is the net.
    #[test]
    fn gas_past_the_top_ring_is_split_by_path_and_sign() {
        let flows = [
            // (lower flank, end gap, face) in kg/s
            (2.0, 1.0, 0.5),
            (-1.0, 3.0, -2.0),
            (0.0, -4.0, 0.0),
            (1.0, 0.0, -0.5),
        ];
        let frames: Vec<Frame> = flows
            .iter()
            .enumerate()
            .map(|(i, &(fl, gap, face))| {
                let mut f = Frame::empty(i as f64 * 180.0 - 360.0);
                f.mdot_kg_s[GasPath::LowerFlank.index()] = fl;
                f.mdot_kg_s[GasPath::TopRingGap.index()] = gap;
                f.mdot_kg_s[GasPath::RingFace.index()] = face;
                f.h_min_m = 1e-7;
                f.h_contact_min_m = if i == 2 { -2e-8 } else { 1e-7 };
                f
            })
            .collect();
        let s = summarize(&frames, &ctx());
        let dt = 0.01;
        // forward: 2 + 1 + 0.5 + 3 + 1; reverse: 1 + 2 + 4 + 0.5 (kg/s · Δt)
        assert!((s.top_ring_forward_kg_per_cycle - 7.5 * dt).abs() < 1e-15);
        assert!((s.top_ring_reverse_kg_per_cycle - 7.5 * dt).abs() < 1e-15);
        assert!((s.face_forward_kg_per_cycle - 0.5 * dt).abs() < 1e-15);
        assert!((s.face_reverse_kg_per_cycle - 2.5 * dt).abs() < 1e-15);
        assert!((s.face_leak_kg_per_cycle + 2.0 * dt).abs() < 1e-15);
        // L/min at 101 325 Pa, 293.15 K, rpm/2 cycles a minute.
        let rho = 101_325.0 / (287.0 * 293.15);
        let l_min = 7.5 * dt / rho * 1e3 * 1500.0;
        assert!((s.top_ring_forward_l_min - l_min).abs() < 1e-12 * l_min);
        // One step of four with the mean planes in contact, 0.02 µm deep.
        assert!((s.min_contact_film_um + 0.02).abs() < 1e-12);
        assert_eq!(s.fraction_full_contact, 0.25);
    }

    /// Without the gas network (NaN flows) the gas figures are NaN, not 0.
    #[test]
    fn no_gas_network_gives_no_gas_figures() {
        let frames: Vec<Frame> = (0..4).map(|i| Frame::empty(i as f64)).collect();
        let s = summarize(&frames, &ctx());
        assert!(s.top_ring_forward_kg_per_cycle.is_nan());
        assert!(s.top_ring_reverse_l_min.is_nan());
        assert!(s.face_forward_kg_per_cycle.is_nan());
    }
}
