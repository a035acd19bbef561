//! The shipped fired presets in their distorted bore
//! (`presets/crf450r_fired_{3000,4000,5000,6000}_distorted.toml`: orders
//! 2/3/4 of 15/9/4 µm at the top of the stroke fading to 4/2.5/1 µm at
//! BDC, 20/12/6 µm thermal growth, elastic surfaces; docs/model.md §12).
//!
//! - Every preset runs its flexible ring to a periodic cycle, and the ring
//!   deflects by more than 1 µm to follow the bore (docs/model.md §12:
//!   measured 24.2 µm at every speed; the bore is 30 µm out of round at
//!   the top of the stroke).
//! - At every speed the flexible ring keeps a thicker smallest film than
//!   the rigid ring, which rests on the high spots: the rigid ring's film
//!   there carries several times the flexible ring's peak pressure
//!   (measured 0.030/0.041/0.049/0.059 against 0.019/0.035/0.042/0.047 µm,
//!   about 390 against 80–90 MPa). Checked as an inequality of the two
//!   models' results (each converged to its own tolerances), and the
//!   pressures as a factor of at least 2.
//! - The blow-by model runs the 4000 rpm preset (the presets' own model),
//!   with blow-by between 1 and 5 L/min (2.75 measured): the realistic bore
//!   leaves the ring sealing, unlike the order-4
//!   wave of docs/model.md §12.4 that the ring cannot follow.

use ringlab::model::{solve, CycleResult, ModelKind};
use ringlab::preset::{load_preset, to_params};

fn run(speed_rpm: u32, model: ModelKind) -> CycleResult {
    let path = format!(
        "{}/presets/crf450r_fired_{speed_rpm}_distorted.toml",
        env!("CARGO_MANIFEST_DIR")
    );
    let lp = load_preset(&path, &[]).expect("preset");
    let mut p = to_params(&lp).expect("params");
    assert!(p.bore_out_of_round(), "{path}: the bore must be distorted");
    p.model = model;
    solve(p).unwrap_or_else(|e| panic!("{path} ({model:?}): {e}"))
}

fn largest_deflection_um(r: &CycleResult) -> f64 {
    r.frames
        .iter()
        .map(|f| f.deflection_max_m * 1e6)
        .fold(0.0, f64::max)
}

fn flexible_against_rigid(speed_rpm: u32) {
    let flex = run(speed_rpm, ModelKind::Flexible);
    let rigid = run(speed_rpm, ModelKind::Rigid);
    let (f, r) = (&flex.summary, &rigid.summary);
    let defl = largest_deflection_um(&flex);
    println!(
        "{speed_rpm} rpm: flexible {:.3} W, h_min {:.4} µm, {:.1} MPa, deflection {defl:.1} µm; rigid {:.3} W, h_min {:.4} µm, {:.1} MPa",
        f.mean_power_friction_W,
        f.min_h_um,
        f.max_film_pressure_MPa,
        r.mean_power_friction_W,
        r.min_h_um,
        r.max_film_pressure_MPa
    );
    assert!(f.periodic && r.periodic, "{speed_rpm} rpm: periodic cycles");
    assert!(
        defl > 1.0,
        "{speed_rpm} rpm: the ring deflects by {defl} µm"
    );
    assert!(
        f.min_h_um > r.min_h_um,
        "{speed_rpm} rpm: flexible film {} µm against rigid {} µm",
        f.min_h_um,
        r.min_h_um
    );
    assert!(
        r.max_film_pressure_MPa > 2.0 * f.max_film_pressure_MPa,
        "{speed_rpm} rpm: rigid {} MPa against flexible {} MPa",
        r.max_film_pressure_MPa,
        f.max_film_pressure_MPa
    );
}

#[test]
fn fired_3000_distorted_flexible_ring_follows_the_bore() {
    flexible_against_rigid(3000);
}

#[test]
fn fired_4000_distorted_flexible_ring_follows_the_bore() {
    flexible_against_rigid(4000);
}

#[test]
fn fired_5000_distorted_flexible_ring_follows_the_bore() {
    flexible_against_rigid(5000);
}

#[test]
fn fired_6000_distorted_flexible_ring_follows_the_bore() {
    flexible_against_rigid(6000);
}

#[test]
fn fired_4000_distorted_blowby_runs_and_seals() {
    let r = run(4000, ModelKind::Blowby);
    let s = &r.summary;
    println!(
        "blow-by {:.3} L/min, face share {:.2e}, {} cycles",
        s.blowby_l_min, s.face_leak_share, s.cycles
    );
    assert!(s.periodic, "periodic cycle");
    assert!(
        s.blowby_l_min > 1.0 && s.blowby_l_min < 5.0,
        "blow-by {} L/min",
        s.blowby_l_min
    );
}
