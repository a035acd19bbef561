//! PHYSICS.md §8 and §10 over an engine cycle (model iii on a fired
//! preset): the gas pressures stay between the crankcase and the chamber
//! peak, blow-by in the summary is the sum of the steps' crankcase inflow,
//! the gas power is Σ|ṁ|W_d ≥ 0, the seat is reported at every step, and
//! the ring sees P1 on its top edge, P3 on its bottom edge and P2 behind.

use ringlab::model::{solve, ModelKind};
use ringlab::preset::{load_preset, to_params};

#[test]
fn fired_blowby_cycle_bookkeeping() {
    let lp = load_preset(
        concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/presets/crf450r_fired_4000.toml"
        ),
        &[],
    )
    .expect("preset");
    let mut p = to_params(&lp).expect("params");
    assert_eq!(p.model, ModelKind::Blowby);
    // Coarse numerics keep the test quick; the bookkeeping does not depend on them.
    p.numerics.crank_step_deg = 2.0;
    p.numerics.nodes_theta = 12;
    p.numerics.nodes_x = 41;
    let r = solve(p.clone()).expect("solve");
    let s = &r.summary;
    let (p_peak, _) = p.chamber_pressure.peak();
    let p_cc = p.crankcase_pressure_pa;
    let mut blowby = 0.0;
    for f in &r.frames {
        for v in [f.p_topland_pa, f.p_behind_ring_pa, f.p_second_land_pa] {
            assert!(
                v > 0.5 * p_cc && v < 1.01 * p_peak,
                "{}°: pressure {v}",
                f.crank_deg
            );
        }
        assert!(f.power_gas_w >= 0.0 && f.power_gas_w.is_finite());
        assert!(f.ring_seat == 1.0 || f.ring_seat == -1.0);
        assert_eq!(f.p_top_pa, f.p_topland_pa);
        assert_eq!(f.p_bottom_pa, f.p_second_land_pa);
        assert_eq!(f.p_back_pa, f.p_behind_ring_pa);
        blowby += f.blowby_step_kg;
    }
    println!(
        "gas power {:.2} W, friction {:.2} W, ratio {:.2}, blow-by {:.3e} kg/cycle = {:.2} L/min, lower flank {:.0} %",
        s.mean_power_gas_W,
        s.mean_power_friction_W,
        s.gas_to_friction_ratio,
        s.blowby_kg_per_cycle,
        s.blowby_l_min,
        100.0 * s.fraction_lower_flank
    );
    assert!((blowby - s.blowby_kg_per_cycle).abs() <= 1e-12 * blowby.abs());
    // L/min at 101 325 Pa and 293.15 K, rpm/2 cycles a minute.
    let rho = 101_325.0 / (p.gas.r_gas_j_per_kg_k * 293.15);
    assert!((s.blowby_l_min - blowby / rho * 1e3 * 2000.0).abs() < 1e-9 * s.blowby_l_min);
    assert!(
        s.mean_power_gas_W > 0.0
            && (s.gas_to_friction_ratio - s.mean_power_gas_W / s.mean_power_friction_W).abs()
                < 1e-12
    );
    // Gas reaches the crankcase over the cycle (net positive blow-by).
    assert!(blowby > 0.0);
    // Near firing TDC the ring is pressed onto its lower flank by the gas.
    let tdc = r
        .frames
        .iter()
        .find(|f| f.crank_deg == 0.0)
        .expect("TDC frame");
    assert_eq!(tdc.ring_seat, 1.0);
}

/// The 6000 rpm blow-by preset settles into two alternating cycles (the
/// ring lifts to its upper flank about 10° earlier in one than in the
/// other): the run stops once a cycle repeats the one two back to the
/// periodicity tolerance, instead of running out its cycles, and says so.
#[test]
fn alternating_cycles_are_recognised() {
    let lp = load_preset(
        concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/presets/crf450r_fired_6000.toml"
        ),
        &[],
    )
    .expect("preset");
    let p = to_params(&lp).expect("params");
    let tol = p.numerics.periodicity_tol;
    let r = solve(p.clone()).expect("solve");
    let s = &r.summary;
    println!(
        "{} cycles: residual {:.3e} against the last, {:.3e} against two back",
        s.cycles, s.periodicity_residual, s.two_cycle_residual
    );
    assert_eq!(s.period_cycles, 2);
    assert!(!s.periodic && s.periodicity_residual > 10.0 * tol);
    assert!(s.two_cycle_residual < tol);
    assert!(s.cycles < p.numerics.max_cycles);
    assert!(s
        .periodicity_text()
        .starts_with("cycles alternate in pairs"));
}
