//! Benchmarks (divan): one Reynolds + contact solve at the default grid, and
//! one rigid-ring engine cycle on the shipped motored preset.
//! Run with `cargo bench`.

use ringlab::model::{CycleStepper, Params, StepStatus};
use ringlab::physics::conjunction::{Conjunction, StationState};
use ringlab::preset::{load_preset, to_params};

fn main() {
    divan::main();
}

fn params() -> Params {
    let lp = load_preset(
        concat!(env!("CARGO_MANIFEST_DIR"), "/presets/crf450r_motored.toml"),
        &[],
    )
    .expect("preset");
    to_params(&lp).expect("params")
}

fn station(p: &Params) -> (Conjunction, StationState) {
    let kin = p.engine.kinematics();
    let phi = (-90.0_f64).to_radians();
    let conj = Conjunction::new(
        p.numerics.nodes_x,
        p.ring.face_width_m,
        &p.ring.profile,
        p.asperity_model(),
        p.boundary,
    );
    let st = StationState {
        clearance_m: 1e-6,
        squeeze_m_s: -1e-4,
        dsqueeze_dclearance_1_s: 1e4,
        sliding_m_s: kin.sliding_velocity_m_s(phi),
        p_top_pa: p.chamber_pressure.at(-90.0),
        p_bot_pa: p.crankcase_pressure_pa,
        p_cav_pa: p.cavitation_pressure_pa,
        rheology: p
            .lubricant
            .at_temperature(p.liner_temperature.at(kin.displacement_m(phi))),
        piezo: true,
        rheology_iterations: 0,
    };
    (conj, st)
}

/// One film solve from scratch (no warm start) at mid-stroke, 81 nodes.
#[divan::bench]
fn reynolds_solve_cold(bencher: divan::Bencher) {
    let p = params();
    let (mut conj, st) = station(&p);
    bencher.bench_local(|| {
        conj.reset();
        divan::black_box(conj.evaluate(&st).expect("solve"))
    });
}

/// One film solve warm-started from the previous solution, as in a step.
#[divan::bench]
fn reynolds_solve_warm(bencher: divan::Bencher) {
    let p = params();
    let (mut conj, st) = station(&p);
    bencher.bench_local(|| divan::black_box(conj.evaluate(&st).expect("solve")));
}

/// One periodic rigid-ring cycle (720 steps at 1°), continuing from a
/// converged cycle.
#[divan::bench(sample_count = 20)]
fn rigid_cycle(bencher: divan::Bencher) {
    let mut p = params();
    p.numerics.max_cycles = 1000;
    p.numerics.periodicity_tol = 1e-300;
    let mut stepper = CycleStepper::new(p).expect("stepper");
    for _ in 0..1440 {
        stepper.step().expect("step");
    }
    bencher.bench_local(|| {
        for _ in 0..720 {
            if stepper.step().expect("step") == StepStatus::Finished {
                break;
            }
        }
    });
}
