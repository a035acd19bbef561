//! The shipped distorted-bore preset (`presets/crf450r_motored_distorted.toml`,
//! docs/model.md §3.3 and §9): the flexible ring runs a periodic cycle in a
//! bore with orders 2/3/4 and thermal growth, deflects to follow it, and
//! keeps the radial force balance (§9, Σ_j ℓ_j (p_e b + P_back b − w_j) =
//! m' L d²h/dt²) within the coupling's tolerances at every step. The preset
//! has elastic surfaces (§12.3): with them the rigid ring, resting on the
//! high spots, runs too; between rigid surfaces it stops with the film's
//! load-capacity message (§7.4) instead of a numerical one.

use ringlab::model::{solve, CycleResult, Params, SolveError};
use ringlab::preset::{load_preset, to_params};
use std::sync::OnceLock;

fn preset(overrides: &[&str]) -> Params {
    let sets: Vec<String> = overrides.iter().map(|s| s.to_string()).collect();
    let lp = load_preset(
        concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/presets/crf450r_motored_distorted.toml"
        ),
        &sets,
    )
    .expect("preset");
    to_params(&lp).expect("params")
}

fn flexible() -> &'static CycleResult {
    static R: OnceLock<CycleResult> = OnceLock::new();
    R.get_or_init(|| solve(preset(&[])).expect("the flexible ring runs in the distorted bore"))
}

/// The flexible ring between rigid surfaces (the mass-conserving film's
/// reference: it keeps a quasi-static deflection, `deformation_rate`).
fn flexible_rigid_surfaces() -> &'static CycleResult {
    static R: OnceLock<CycleResult> = OnceLock::new();
    R.get_or_init(|| {
        solve(preset(&["surface.elastic_deflection=false"]))
            .expect("the flexible ring runs between rigid surfaces")
    })
}

#[test]
fn flexible_ring_follows_the_distorted_bore() {
    let r = flexible();
    assert_eq!(r.frames.len(), 720);
    // The bore's orders reach 8 + 5 + 3 µm at the top of the stroke: the
    // ring deflects by µm (a round bore and uniform ring: exactly 0).
    let dmax = r
        .frames
        .iter()
        .map(|f| f.deflection_max_m)
        .fold(0.0, f64::max);
    assert!(dmax > 5e-6 && dmax < 30e-6, "largest deflection {dmax:e} m");
    assert!(r.frames.iter().all(|f| f.ring_strain_energy_j > 0.0));
    // The smallest film round the ring is thinner than the round bore's
    // 0.139 µm (the ring cannot follow the bore exactly) but still a film.
    let s = &r.summary;
    assert!(
        s.min_h_um > 0.01 && s.min_h_um < 0.139,
        "min film {} µm",
        s.min_h_um
    );
}

#[test]
fn force_balance_holds_on_the_distorted_bore() {
    // Applied against carried load per step: the coupling holds the global
    // balance to COUPLING_TOL / 10 = 1e-5 of the load, or accepts a load
    // jump below JUMP_TOL = 1e-3 where the film's active set flips at the
    // root; the ring's inertia term m' L d²h/dt² is below 1e-6 of the load
    // here (9.5 g, film accelerations of mm/s²).
    let r = flexible();
    let mut rel: Vec<f64> = r
        .frames
        .iter()
        .map(|f| ((f.w_hydro_n + f.w_asperity_n - f.load_applied_n) / f.load_applied_n).abs())
        .collect();
    rel.sort_by(f64::total_cmp);
    let worst = rel[rel.len() - 1];
    let median = rel[rel.len() / 2];
    assert!(worst < 1e-3, "worst balance {worst:e}");
    assert!(median < 1e-4, "median balance {median:e}");
}

/// The rigid ring keeps its round shape, so the high spots of the bore
/// carry its whole load: with the surfaces deflecting, a piezo-viscous EHL
/// film there (hundreds of MPa, against the flexible ring's tens) carries it
/// over the whole cycle, periodic. Its smallest film is thinner than the
/// flexible ring's, which follows the bore (§12, the comparison).
#[test]
fn rigid_ring_runs_on_the_high_spots_with_deflecting_surfaces() {
    let r = solve(preset(&["model.kind=\"rigid\""])).expect("the rigid ring runs");
    let (s, f) = (&r.summary, &flexible().summary);
    println!(
        "rigid: p_max {:.1} MPa, min film {:.4} um; flexible: {:.1} MPa, {:.4} um",
        s.max_film_pressure_MPa, s.min_h_um, f.max_film_pressure_MPa, f.min_h_um
    );
    assert!(s.periodic, "not periodic");
    assert!(
        s.max_film_pressure_MPa > 100.0,
        "p_max {} MPa",
        s.max_film_pressure_MPa
    );
    assert!(s.max_film_pressure_MPa > 3.0 * f.max_film_pressure_MPa);
    assert!(s.min_h_um > 0.0 && s.min_h_um < f.min_h_um);
}

#[test]
fn rigid_ring_on_the_high_spots_reports_the_film_load_capacity() {
    let err = solve(preset(&[
        "model.kind=\"rigid\"",
        "surface.elastic_deflection=false",
    ]))
    .expect_err("the rigid ring cannot balance between rigid surfaces");
    match &err {
        SolveError::LoadCapacity {
            crank_deg,
            theta_deg,
            film_um,
            ..
        } => {
            assert!((-360.0..=360.0).contains(crank_deg));
            assert!((0.0..=360.0).contains(theta_deg));
            assert!(*film_um < 1.0, "film {film_um} µm at the high spot");
        }
        other => panic!("expected the load-capacity error, got {other}"),
    }
    let msg = err.to_string();
    assert!(msg.contains("crank angle") && msg.contains("surface.elastic_deflection"));
}

/// The mass-conserving film (docs/model.md §12.5) on the distorted bore,
/// flooded: the flexible ring runs a periodic cycle (before the coupling's
/// crossed-bracket and relaxation rules of §7 it stopped 2° after TDC, the
/// iterates in a two-cycle around the root), closes the cycle's oil
/// balance to round-off (1e−6, the campaign's bound; measured 1e−17), and
/// stays close to the Swift–Stieber cycle on the same bore: the friction
/// power within 15 % (measured 13.48 against 14.82 W: the mass-conserving
/// film ruptures and reforms where Swift–Stieber's is full) and the
/// smallest film within 15 % (0.079 against 0.083 µm).
#[test]
fn flexible_ring_runs_the_mass_conserving_film_on_the_distorted_bore() {
    let mc = solve(preset(&[
        "lubricant.cavitation_model=\"mass_conserving\"",
        "surface.elastic_deflection=false",
    ]))
    .expect("the mass-conserving film runs in the distorted bore");
    let (m, s) = (&mc.summary, &flexible_rigid_surfaces().summary);
    assert!(m.periodic, "not periodic");
    assert!(
        m.oil_mass_balance_error < 1e-6,
        "oil balance {}",
        m.oil_mass_balance_error
    );
    let rel = |a: f64, b: f64| (a - b).abs() / b;
    assert!(
        rel(m.mean_power_friction_W, s.mean_power_friction_W) < 0.15,
        "friction {} W against {} W",
        m.mean_power_friction_W,
        s.mean_power_friction_W
    );
    assert!(
        rel(m.min_h_um, s.min_h_um) < 0.15,
        "min film {} µm against {} µm",
        m.min_h_um,
        s.min_h_um
    );
}

/// The mass-conserving film on the distorted bore between rigid surfaces, starved (0.3 µm on the
/// liner, issue 15's starved case): the flexible ring runs a periodic
/// cycle (before the gas path through a zone open to both starved edges,
/// docs/model.md §12.5, it stopped at −94.9°, the load jumping where such
/// a zone split in two), closes the oil balance to round-off (1e−6;
/// measured 5e−18), is starved all cycle, and keeps a thinner smallest
/// film than the flooded ring on the same bore (measured 0.072 against
/// 0.079 µm), as on the round bore.
#[test]
fn a_starved_flexible_ring_runs_on_the_distorted_bore() {
    let mc = "lubricant.cavitation_model=\"mass_conserving\"";
    let rigid = "surface.elastic_deflection=false";
    let starved = solve(preset(&[mc, rigid, "lubricant.oil_supply_um=0.3"]))
        .expect("the starved film runs in the distorted bore");
    let flooded = solve(preset(&[mc, rigid])).expect("flooded");
    let (s, f) = (&starved.summary, &flooded.summary);
    assert!(s.periodic, "not periodic");
    assert!(
        s.oil_mass_balance_error < 1e-6,
        "oil balance {}",
        s.oil_mass_balance_error
    );
    assert!(s.starved_fraction > 0.5, "starved {}", s.starved_fraction);
    assert!(
        s.min_h_um < f.min_h_um,
        "starved {} µm, flooded {} µm",
        s.min_h_um,
        f.min_h_um
    );
}
