//! The blow-by network (model iii) over an engine cycle on a fired preset:
//! the gas pressures stay between the crankcase and the chamber peak,
//! blow-by in the summary is the sum of the steps' crankcase inflow, the gas
//! power is Σ|ṁ|W_d ≥ 0, the seat is reported at every step, and the ring
//! sees P1 on its top edge, P3 on its bottom edge and P2 behind. The ring
//! face: in the round bore the film seals it all cycle (its peak exceeds
//! P_back ≈ P1), so the face path carries exactly nothing; in a bore whose
//! order-4 distortion the ring cannot follow it opens at the low spots near
//! firing TDC and carries part of the leakage.

use ringlab::model::{solve, ModelKind};
use ringlab::physics::gas::GasPath;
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
    // The seed's round bore (the shipped preset is distorted).
    p.bore = Default::default();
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
        // Round bore: the film seals the face at every step.
        assert_eq!(f.face_open_fraction, 0.0, "{}°", f.crank_deg);
        assert_eq!(f.mdot_kg_s[GasPath::RingFace.index()], 0.0);
        blowby += f.blowby_step_kg;
    }
    assert_eq!(s.face_leak_kg_per_cycle, 0.0);
    assert_eq!(s.face_leak_share, 0.0);
    assert_eq!(s.mean_face_open_fraction, 0.0);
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
    let mut p = to_params(&lp).expect("params");
    // The round bore the alternation was found in (the shipped preset is
    // distorted).
    p.bore = Default::default();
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

/// The shipped distorted motored bore (orders 2/3/4 of 8/5/3 µm at the top
/// of the stroke) with the blow-by network: the flexible ring conforms to
/// order 2 far better than to order 4 (its conformability limit
/// E I a (n² − 1)²/R⁴ grows as n⁴), so just after TDC, where U → 0 and the
/// film builds little pressure of its own while P1 is at its peak, a low
/// spot's film no longer holds the gas back and gas passes between face
/// and liner (docs/model.md §12.4). The face's mass flow is the summary's,
/// step by step.
#[test]
fn distorted_bore_opens_the_ring_face_near_tdc() {
    let lp = load_preset(
        concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/presets/crf450r_motored_distorted.toml"
        ),
        &["model.kind=blowby".to_string()],
    )
    .expect("preset");
    let p = to_params(&lp).expect("params");
    let r = solve(p.clone()).expect("solve");
    let s = &r.summary;
    let face = GasPath::RingFace.index();
    let dt = 2.0 * 60.0 / p.engine.speed_rpm / r.frames.len() as f64;
    let mut face_kg = 0.0;
    let mut peak = (0.0_f64, f64::NAN);
    for f in &r.frames {
        let m = f.mdot_kg_s[face];
        assert!(
            (0.0..=1.0).contains(&f.face_open_fraction),
            "{}°",
            f.crank_deg
        );
        if f.face_open_fraction == 0.0 {
            assert_eq!(m, 0.0, "{}°: a sealed face carried gas", f.crank_deg);
        }
        if m.abs() > peak.0 {
            peak = (m.abs(), f.crank_deg);
        }
        face_kg += m * dt;
    }
    let open_steps = r
        .frames
        .iter()
        .filter(|f| f.face_open_fraction > 0.0)
        .count();
    println!(
        "face: {open_steps} open steps of {}, mean open share {:.3e}, largest flow {:.3e} kg/s at {}°, \
         {:.3e} kg/cycle = {:.1} % of the leakage into V3; blow-by {:.2} L/min",
        r.frames.len(),
        s.mean_face_open_fraction,
        peak.0,
        peak.1,
        s.face_leak_kg_per_cycle,
        100.0 * s.face_leak_share,
        s.blowby_l_min
    );
    assert!(open_steps > 0, "the face never opened");
    assert!(s.face_leak_kg_per_cycle > 0.0 && s.face_leak_share > 0.0);
    // The summary's mass is Σ ṁ Δt over the same frames.
    assert!((s.face_leak_kg_per_cycle - face_kg).abs() <= 1e-12 * face_kg);
    // Forward and reverse parts (docs/model.md §12.4): the face's two parts
    // net to its mass exactly (the same sums, split by sign) ...
    let face_net = s.face_forward_kg_per_cycle - s.face_reverse_kg_per_cycle;
    assert!(s.face_forward_kg_per_cycle > 0.0 && s.face_reverse_kg_per_cycle >= 0.0);
    assert!((face_net - face_kg).abs() <= 1e-12 * s.face_forward_kg_per_cycle);
    // ... and the top ring's net into the second land is the blow-by over a
    // periodic cycle, up to the change of the mass held in V3 from one
    // cycle to the next. The cycle is periodic to 1e-4 of the state here,
    // and V3 holds less than the cycle's blow-by: 1 % bounds it.
    let top_net = s.top_ring_forward_kg_per_cycle - s.top_ring_reverse_kg_per_cycle;
    println!(
        "top ring: {:.3e} kg forward, {:.3e} kg back, net {:.3e} kg; blow-by {:.3e} kg",
        s.top_ring_forward_kg_per_cycle,
        s.top_ring_reverse_kg_per_cycle,
        top_net,
        s.blowby_kg_per_cycle
    );
    assert!(
        s.top_ring_reverse_kg_per_cycle > 0.0,
        "the motored cycle sent no gas back past the top ring"
    );
    assert!(
        (top_net - s.blowby_kg_per_cycle).abs() <= 0.01 * s.blowby_kg_per_cycle,
        "net {top_net:.4e} kg against blow-by {:.4e} kg",
        s.blowby_kg_per_cycle
    );
    assert!(s.top_ring_forward_l_min > s.blowby_l_min);
    // Where the face leaks most: around TDC (U → 0, P1 high).
    assert!(
        peak.1.abs() <= 90.0,
        "largest face flow at {}°, not near TDC",
        peak.1
    );
}
