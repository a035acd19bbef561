//! `ringlab bench`: wall-clock figures of the solver on this machine: one
//! Reynolds solve at the preset's grid, and whole cycles per model.

use crate::model::params::Params;
use crate::model::{CycleStepper, ModelKind, StepStatus};
use clap::Args;
use std::time::Instant;

/// Arguments of `ringlab bench`.
#[derive(Debug, Args)]
pub struct BenchArgs {
    /// Preset file (TOML).
    #[arg(default_value = "presets/crf450r_motored.toml")]
    pub preset: String,
    /// Repetitions of each whole-run measurement.
    #[arg(long, default_value_t = 5)]
    pub repeat: usize,
    /// Override a preset key (repeatable).
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub sets: Vec<String>,
}

/// `ringlab bench`.
pub fn bench(a: &BenchArgs) -> anyhow::Result<()> {
    let (_, params) = super::load_params(&a.preset, None, &a.sets)?;
    // One film solve at mid-stroke (φ = −90°, h_m = 1 µm, piezo-viscous).
    let (mut conj, st) = crate::model::bench_case::mid_stroke_station(&params);
    let n = 20_000;
    // Cold solves (warm start forgotten) and warm solves (as inside a step).
    let t0 = Instant::now();
    for _ in 0..n {
        conj.reset();
        std::hint::black_box(conj.evaluate(&st)?);
    }
    let cold_us = t0.elapsed().as_secs_f64() / n as f64 * 1e6;
    let t0 = Instant::now();
    for _ in 0..n {
        std::hint::black_box(conj.evaluate(&st)?);
    }
    let warm_us = t0.elapsed().as_secs_f64() / n as f64 * 1e6;
    println!(
        "Reynolds + contact + friction at one station, {} nodes: {:.2} µs cold, {:.2} µs warm-started",
        params.numerics.nodes_x, cold_us, warm_us
    );
    let threads = rayon::current_num_threads();
    let one = rayon::ThreadPoolBuilder::new().num_threads(1).build()?;
    for model in [ModelKind::Rigid, ModelKind::Flexible, ModelKind::Blowby] {
        let mut p = params.clone();
        p.model = model;
        let serial = match time_runs(&p, a.repeat, Some(&one)) {
            Ok(t) => t,
            // A model that cannot run this preset (the rigid ring in a
            // distorted bore, say) is reported and the others still timed.
            Err(e) => {
                println!("{} cycle: not timed, the run stops: {e}", model.as_str());
                continue;
            }
        };
        let parallel = time_runs(&p, a.repeat, None)?;
        println!(
            "{} cycle at {}° steps ({} cycles to converge; median of {} runs):",
            model.as_str(),
            p.numerics.crank_step_deg,
            serial.cycles,
            a.repeat.max(1),
        );
        for (label, t) in [
            ("1 core", &serial),
            (&format!("{threads} cores"), &parallel),
        ] {
            println!(
                "  {label:>8}: {:8.2} ms per cycle, first cycle after {:8.2} ms, converged after {:8.2} ms",
                t.per_cycle_ms, t.first_cycle_ms, t.converged_ms
            );
        }
        println!(
            "  speed-up on {threads} cores: {:.2}× (per cycle)",
            serial.per_cycle_ms / parallel.per_cycle_ms
        );
    }
    Ok(())
}

/// Medians of repeated whole runs.
struct Timing {
    per_cycle_ms: f64,
    first_cycle_ms: f64,
    converged_ms: f64,
    cycles: usize,
}

/// Runs the preset `repeat` times, on `pool` if given (else on the global
/// pool): the time to the first complete cycle (when the explorer streams
/// its first plots) and to the converged result, and the time per cycle.
fn time_runs(
    p: &Params,
    repeat: usize,
    pool: Option<&rayon::ThreadPool>,
) -> anyhow::Result<Timing> {
    let (mut first, mut total, mut per_cycle, mut cycles) = (Vec::new(), Vec::new(), Vec::new(), 0);
    // A whole cycle's steps (the start-up cycle is shorter).
    let steps_per_cycle = (720.0 / p.numerics.crank_step_deg).round().max(1.0);
    for _ in 0..repeat.max(1) {
        let stepper = CycleStepper::new(p.clone())?;
        let (f, t, c, steps) = match pool {
            Some(pool) => pool.install(|| run_timed(stepper))?,
            None => run_timed(stepper)?,
        };
        first.push(f * 1e3);
        total.push(t * 1e3);
        per_cycle.push(t * 1e3 * steps_per_cycle / steps.max(1) as f64);
        cycles = c;
    }
    let median = |v: &mut Vec<f64>| {
        v.sort_by(|x, y| x.total_cmp(y));
        v[v.len() / 2]
    };
    let converged_ms = median(&mut total);
    Ok(Timing {
        per_cycle_ms: median(&mut per_cycle),
        first_cycle_ms: median(&mut first),
        converged_ms,
        cycles,
    })
}

/// One run to the end: (s to the first complete cycle, s to the end,
/// cycles, steps).
fn run_timed(mut stepper: CycleStepper) -> anyhow::Result<(f64, f64, usize, usize)> {
    let t0 = Instant::now();
    let mut first = None;
    loop {
        match stepper.step()? {
            StepStatus::Stepped => {}
            StepStatus::CycleDone { .. } => {
                first.get_or_insert(t0.elapsed().as_secs_f64());
            }
            StepStatus::Finished => break,
        }
    }
    let total = t0.elapsed().as_secs_f64();
    let cycles = stepper.result().map_or(1, |r| r.summary.cycles);
    let steps = stepper.result().map_or(1, |r| r.summary.steps);
    Ok((first.unwrap_or(total), total, cycles, steps))
}
