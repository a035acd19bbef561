//! The strongly distorted fired bore (docs/model.md §12): the fired
//! 4000 rpm preset with bore orders 2/3/4 of 18/12/5 µm (phases 0/20/45°
//! from the gap) and deflecting surfaces (§12.3). Between rigid surfaces
//! every model stops here at the film's load capacity (the rigid ring near
//! −40°, the flexible ring near firing TDC). With the surfaces deflecting,
//! the asperity contact continued past λ = 0 and the Reynolds film floored
//! where the mean planes approach (§5, §12.3), both rings run a periodic
//! cycle. The flexible ring deflects by micrometres to follow the bore and
//! keeps a thicker smallest film than the rigid ring, whose high spots
//! carry several times its peak pressure (measured: 0.0386 against
//! 0.0349 µm, 106 against 364 MPa, largest deflection 33 µm).

use ringlab::model::{solve, CycleResult};
use ringlab::preset::{load_preset, to_params};

fn run(model: &str) -> CycleResult {
    let sets: Vec<String> = [
        format!("model.kind=\"{model}\""),
        "liner.out_of_round_orders=[2, 3, 4]".into(),
        "liner.out_of_round_amplitudes_um=[18, 12, 5]".into(),
        "liner.out_of_round_phases_deg=[0, 20, 45]".into(),
        "surface.elastic_deflection=true".into(),
    ]
    .into();
    let lp = load_preset(
        concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/presets/crf450r_fired_4000.toml"
        ),
        &sets,
    )
    .expect("preset");
    solve(to_params(&lp).expect("params")).unwrap_or_else(|e| panic!("{model}: {e}"))
}

#[test]
fn both_rings_run_the_strongly_distorted_fired_bore() {
    let rigid = run("rigid");
    let flexible = run("flexible");
    let (r, f) = (&rigid.summary, &flexible.summary);
    let dmax = flexible
        .frames
        .iter()
        .map(|fr| fr.deflection_max_m)
        .fold(0.0, f64::max);
    println!(
        "rigid: {:.2} W, h_min {:.4} µm, p_max {:.0} MPa; flexible: {:.2} W, h_min {:.4} µm, \
         p_max {:.0} MPa, deflection {:.1} µm",
        r.mean_power_friction_W,
        r.min_h_um,
        r.max_film_pressure_MPa,
        f.mean_power_friction_W,
        f.min_h_um,
        f.max_film_pressure_MPa,
        dmax * 1e6
    );
    assert!(r.periodic && f.periodic, "not periodic");
    // The "done when": the flexible ring deflects by more than
    // 1 µm and keeps a thicker smallest film than the rigid ring.
    assert!(dmax > 1e-6, "deflection {dmax:e} m");
    assert!(
        f.min_h_um > r.min_h_um,
        "{} against {} µm",
        f.min_h_um,
        r.min_h_um
    );
    // The rigid ring rests on the high spots.
    assert!(r.max_film_pressure_MPa > 2.0 * f.max_film_pressure_MPa);
    assert!(f.min_h_um > 0.0 && r.min_h_um > 0.0);
}
