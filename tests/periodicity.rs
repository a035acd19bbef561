//! docs/model.md §10, the cycle's periodicity test: a run stops once the
//! state the next cycle would start from equals the one the last cycle
//! started from (to `numerics.periodicity_tol`), because the model is
//! deterministic and such a cycle repeats itself. The proof is by
//! experiment: with the tolerance so tight that neither test can pass, the
//! run goes on to `numerics.max_cycles`, and its last cycle must be the one
//! the early stop returned.

use ringlab::model::{solve, ModelKind, Params};
use ringlab::preset::{load_preset, to_params};

fn preset(name: &str, model: ModelKind) -> Params {
    let lp = load_preset(
        &format!("{}/presets/{name}", env!("CARGO_MANIFEST_DIR")),
        &[],
    )
    .expect("preset");
    let mut p = to_params(&lp).expect("params");
    p.model = model;
    p
}

/// The early stop against two more cycles of the same run, for one model.
fn early_stop_is_the_periodic_cycle(name: &str, model: ModelKind) {
    let p = preset(name, model);
    let early = solve(p.clone()).expect("solve");
    assert!(early.summary.periodic, "{name} {model:?}: periodic");
    let mut longer = p.clone();
    longer.numerics.periodicity_tol = 1e-300;
    longer.numerics.max_cycles = early.summary.cycles + 2;
    let late = solve(longer).expect("solve");
    assert_eq!(late.summary.cycles, early.summary.cycles + 2);
    // The cycles two and four apart agree to the solvers' tolerances (the
    // force balance and coupling converge to 1e−6 … 1e−4 of the load, and
    // the films are warm-started differently), far below what a cycle that
    // had not settled would differ by (the start-up cycle differs from the
    // next by order 1: 2.25 on the distorted preset).
    let (a, b) = (&early.frames, &late.frames);
    assert_eq!(a.len(), b.len());
    let worst = a
        .iter()
        .zip(b)
        .map(|(x, y)| ((x.h_min_m - y.h_min_m) / y.h_min_m).abs())
        .fold(0.0_f64, f64::max);
    assert!(
        worst < 1e-6,
        "{name} {model:?}: h_min differs by {worst:.2e}"
    );
    let (pa, pb) = (
        early.summary.mean_power_friction_W,
        late.summary.mean_power_friction_W,
    );
    assert!(
        ((pa - pb) / pb).abs() < 1e-6,
        "{name} {model:?}: P_f {pa} vs {pb}"
    );
}

#[test]
fn rigid_ring_stops_on_its_periodic_cycle() {
    let mut p = preset("crf450r_motored.toml", ModelKind::Rigid);
    p.bore = Default::default();
    let r = solve(p).expect("solve");
    // The start-up cycle forgets its guessed clearance within the cycle,
    // so the state test passes after the second cycle: one cycle fewer
    // than the h_m curves alone need.
    assert_eq!(
        r.summary.cycles, 2,
        "residual {:.2e}",
        r.summary.periodicity_residual
    );
    early_stop_is_the_periodic_cycle("crf450r_motored.toml", ModelKind::Rigid);
}

#[test]
fn flexible_ring_on_a_distorted_bore_stops_on_its_periodic_cycle() {
    early_stop_is_the_periodic_cycle("crf450r_motored_distorted.toml", ModelKind::Flexible);
}

#[test]
fn blowby_stops_on_its_periodic_cycle() {
    early_stop_is_the_periodic_cycle("crf450r_motored.toml", ModelKind::Blowby);
}
