//! `ringlab bench`: wall-clock figures of the solver on this machine: one
//! Reynolds solve at the preset's grid, and whole cycles per model.

use crate::model::{CycleStepper, ModelKind};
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
    for model in [ModelKind::Rigid, ModelKind::Flexible, ModelKind::Blowby] {
        let mut p = params.clone();
        p.model = model;
        let mut per_cycle = Vec::new();
        let mut cycles = 0;
        let mut stopped = None;
        for _ in 0..a.repeat.max(1) {
            let stepper = CycleStepper::new(p.clone())?;
            let t0 = Instant::now();
            // A model that cannot run this preset (the rigid ring in a
            // distorted bore, say) is reported and the others still timed.
            let r = match super::run::solve_verbose(stepper, true) {
                Ok(r) => r,
                Err(e) => {
                    stopped = Some(e);
                    break;
                }
            };
            let dt = t0.elapsed().as_secs_f64();
            cycles = r.summary.cycles;
            per_cycle.push(dt / r.summary.cycles as f64 * 1e3);
        }
        if let Some(e) = stopped {
            println!("{} cycle: not timed, the run stops: {e}", model.as_str());
            continue;
        }
        per_cycle.sort_by(|x, y| x.total_cmp(y));
        let med = per_cycle[per_cycle.len() / 2];
        println!(
            "{} cycle at {}° steps: median {:.2} ms per cycle (min {:.2}, max {:.2}; {} runs of {} cycles; {})",
            model.as_str(),
            p.numerics.crank_step_deg,
            med,
            per_cycle[0],
            per_cycle[per_cycle.len() - 1],
            per_cycle.len(),
            cycles,
            if model == ModelKind::Rigid {
                "one core"
            } else {
                "stations alike to 1e-9 share a film solve; 4 or more distinct ones split in one block per thread"
            }
        );
    }
    Ok(())
}
