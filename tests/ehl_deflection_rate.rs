//! The deflection's rate in the squeeze term of elastic surfaces
//! (docs/model.md §12.3, `physics::reynolds::deformation_rate`), over whole
//! cycles: the fired 4000 rpm preset in its round bore with
//! `surface.elastic_deflection = true`, where the deflection matters near
//! firing TDC.
//!
//! - The flexible ring under a uniform ring pressure in a round bore must
//!   stay round (Δ ≡ 0, model ii equal to model i): its 37 stations share
//!   one film solve, and so they must share its deflection history. (When
//!   only the solving station kept it, the others started their next
//!   solves from no history, the ring lost its symmetry, strain energy
//!   4.4e-15 J, and the cycle was not periodic in 8 cycles.)
//! - It must then equal the rigid ring (one station) to the coupling's
//!   tolerance: friction power and smallest film within 1e−5 (the coupling
//!   converges the load to 1e−4 per step, measured 4e−7).
//! - The rate changes the film where the load changes fast: the smallest
//!   film (at firing TDC) differs from the quasi-static one. Measured
//!   0.0586 against 0.0685 µm; checked only to lie between the rigid
//!   surfaces' 0.0457 µm and 0.0685 µm (the quasi-static squeeze counted
//!   the whole approach ċ, most of which is deflection, as thinning film).

use ringlab::model::{solve, CycleResult, ModelKind};
use ringlab::preset::{load_preset, to_params};

fn run(model: ModelKind) -> CycleResult {
    let lp = load_preset(
        concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/presets/crf450r_fired_4000.toml"
        ),
        &["surface.elastic_deflection=true".to_string()],
    )
    .expect("preset");
    let mut p = to_params(&lp).expect("params");
    p.model = model;
    solve(p).expect("the cycle runs")
}

#[test]
fn elastic_flexible_ring_stays_round_and_equals_the_rigid_ring() {
    let flex = run(ModelKind::Flexible);
    let rigid = run(ModelKind::Rigid);
    let (f, r) = (&flex.summary, &rigid.summary);
    println!(
        "flexible: {} cycles, P_f {:.6} W, h_min {:.6} µm; rigid: {} cycles, P_f {:.6} W, h_min {:.6} µm",
        f.cycles, f.mean_power_friction_W, f.min_h_um, r.cycles, r.mean_power_friction_W, r.min_h_um
    );
    assert!(
        f.cycles <= 3,
        "flexible ring periodic in {} cycles",
        f.cycles
    );
    let dmax = flex
        .frames
        .iter()
        .map(|fr| fr.deflection_max_m)
        .fold(0.0, f64::max);
    assert!(
        dmax < 1e-12,
        "the ring deflected by {dmax:e} m in a round bore"
    );
    let rel = |a: f64, b: f64| (a / b - 1.0).abs();
    assert!(rel(f.mean_power_friction_W, r.mean_power_friction_W) < 1e-5);
    assert!(rel(f.min_h_um, r.min_h_um) < 1e-5);
    assert!(
        r.min_h_um > 0.0457 && r.min_h_um < 0.0685,
        "smallest film {} µm",
        r.min_h_um
    );
}
