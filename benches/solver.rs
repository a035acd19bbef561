//! Benchmarks (divan): one Reynolds + contact solve at the default grid
//! (rigid surfaces, and elastic ones weakly and strongly coupled), and
//! one engine cycle of the rigid ring and of the flexible ring (uniform
//! pressure, as shipped, and with a non-uniform installed pressure) on the
//! shipped motored preset, and of the flexible ring on the distorted one.
//! Run with `cargo bench`.

use ringlab::model::bench_case::mid_stroke_station as station;
use ringlab::model::{CycleStepper, ModelKind, Params, StepStatus};
use ringlab::preset::{load_preset, to_params};

fn main() {
    divan::main();
}

fn params() -> Params {
    preset("crf450r_motored.toml")
}

fn preset(name: &str) -> Params {
    preset_with(name, &[])
}

fn preset_with(name: &str, sets: &[&str]) -> Params {
    let sets: Vec<String> = sets.iter().map(|s| s.to_string()).collect();
    let lp = load_preset(
        &format!("{}/presets/{name}", env!("CARGO_MANIFEST_DIR")),
        &sets,
    )
    .expect("preset");
    to_params(&lp).expect("params")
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

/// The warm film solve of `reynolds_solve_warm` with elastic ring face and
/// liner (the coupling is weak here: the Picard iteration on the
/// deflection, converged).
#[divan::bench]
fn reynolds_solve_warm_elastic(bencher: divan::Bencher) {
    let p = params();
    let (conj, st) = station(&p);
    let mut conj = conj.with_elastic_modulus(Some(p.asperity_model().composite_modulus_pa));
    bencher.bench_local(|| divan::black_box(conj.evaluate(&st).expect("solve")));
}

/// A strongly coupled elastic film, warm-started (dense Newton): the same
/// station at 0.7 µm, sliding at 10 m/s (≈ 27 kN/m, deflection ≈ 0.34 µm).
#[divan::bench]
fn reynolds_solve_warm_elastic_dense(bencher: divan::Bencher) {
    let p = params();
    let (conj, mut st) = station(&p);
    st.clearance_m = 7e-7;
    st.sliding_m_s = 10.0;
    let mut conj = conj.with_elastic_modulus(Some(p.asperity_model().composite_modulus_pa));
    bencher.bench_local(|| divan::black_box(conj.evaluate(&st).expect("solve")));
}

/// One periodic cycle (720 steps at 1°) of `p`, continuing from two
/// converged cycles.
fn cycle(bencher: divan::Bencher, mut p: Params) {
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

/// The rigid ring, model (i).
#[divan::bench(sample_count = 20)]
fn rigid_cycle(bencher: divan::Bencher) {
    cycle(bencher, params());
}

/// The flexible ring, model (ii), as shipped: uniform pressure in a round
/// bore, so all 37 stations share one film solve.
#[divan::bench(sample_count = 10)]
fn flexible_cycle(bencher: divan::Bencher) {
    let mut p = params();
    p.model = ModelKind::Flexible;
    cycle(bencher, p);
}

/// The flexible ring with a non-uniform installed pressure (orders 2, 3, 4
/// at 20, 10, 10 %): a distinct film at every station but its mirror image
/// across the gap.
#[divan::bench(sample_count = 3)]
fn flexible_cycle_pressure_distribution(bencher: divan::Bencher) {
    let mut p = params();
    p.model = ModelKind::Flexible;
    p.ring.pressure_fourier = vec![(2, 0.2), (3, 0.1), (4, 0.1)];
    cycle(bencher, p);
}

/// The flexible ring on the distorted motored preset (orders 2/3/4 of
/// 8/5/3 µm at TDC) between rigid surfaces: every station its own film,
/// solved on all cores.
#[divan::bench(sample_count = 3)]
fn flexible_cycle_distorted_bore(bencher: divan::Bencher) {
    cycle(
        bencher,
        preset_with(
            "crf450r_motored_distorted.toml",
            &["surface.elastic_deflection=false"],
        ),
    );
}

/// The same with the preset's deflecting surfaces (EHL).
#[divan::bench(sample_count = 2)]
fn flexible_cycle_distorted_bore_elastic(bencher: divan::Bencher) {
    cycle(bencher, preset("crf450r_motored_distorted.toml"));
}
