//! The Eyring shear law (`lubricant.shear_model = "eyring"`, docs/model.md
//! §6, `physics::shear`): τ_c = τ0 asinh(η U / (h τ0)) in place of the
//! Newtonian η U / h.
//!
//! - It changes only the viscous friction: the Reynolds film, and with it
//!   the ring's motion, is the same under both laws, so every frame's
//!   clearance, smallest film and loads are equal bit for bit.
//! - In the round-bore motored preset the Couette stress stays far below
//!   τ0 = 2 MPa, where the law is Newtonian to (ηU/(hτ0))²/6: the cycle's
//!   friction power agrees within 1 % (measured in the test's output).
//! - On a strongly distorted fired bore with deflecting surfaces the rigid
//!   ring's high spots carry a piezo-viscous film at hundreds of MPa; there
//!   the Eyring law bounds the Couette stress by τ0 ln(2ηU/(hτ0)): at every
//!   step the viscous friction moves against U (by several newtons at the
//!   high spots). The cycle's viscous *power* need not fall: after firing
//!   TDC the Poiseuille shear of the gas pressure across the face, which
//!   opposes U, dominates, and the Newtonian Couette shear of the high
//!   spots had cancelled part of it (measured: 15.75 W Newtonian, 17.35 W
//!   Eyring).
//! - A preset that asks for Eyring without an Eyring stress is refused
//!   with a message that names the key and the allowed range.

use ringlab::model::{solve, CycleResult};
use ringlab::preset::{load_preset, to_params};

fn run(preset: &str, extra: &[&str]) -> CycleResult {
    let sets: Vec<String> = extra.iter().map(|s| s.to_string()).collect();
    let path = format!("{}/presets/{preset}", env!("CARGO_MANIFEST_DIR"));
    let lp = load_preset(&path, &sets).expect("preset");
    solve(to_params(&lp).expect("params")).unwrap_or_else(|e| panic!("{preset}: {e}"))
}

/// Every frame's motion and loads agree bit for bit; returns the largest
/// |f_v| of each run.
fn same_motion(a: &CycleResult, b: &CycleResult) -> (f64, f64) {
    assert_eq!(a.frames.len(), b.frames.len());
    let (mut fa, mut fb) = (0.0_f64, 0.0_f64);
    for (x, y) in a.frames.iter().zip(&b.frames) {
        assert_eq!(x.h_m_m, y.h_m_m, "clearance at {}°", x.crank_deg);
        assert_eq!(x.h_min_m, y.h_min_m, "smallest film at {}°", x.crank_deg);
        assert_eq!(x.w_hydro_n, y.w_hydro_n, "film load at {}°", x.crank_deg);
        assert_eq!(
            x.w_asperity_n, y.w_asperity_n,
            "asperity load at {}°",
            x.crank_deg
        );
        assert_eq!(
            x.friction_boundary_n, y.friction_boundary_n,
            "boundary friction at {}°",
            x.crank_deg
        );
        fa = fa.max(x.friction_viscous_n.abs());
        fb = fb.max(y.friction_viscous_n.abs());
    }
    (fa, fb)
}

#[test]
fn eyring_leaves_the_round_bore_motion_alone_and_its_friction_within_1_percent() {
    for model in ["rigid", "flexible"] {
        let kind = format!("model.kind=\"{model}\"");
        let n = run("crf450r_motored.toml", &[&kind]);
        let e = run(
            "crf450r_motored.toml",
            &[&kind, "lubricant.shear_model=\"eyring\""],
        );
        same_motion(&n, &e);
        let (pn, pe) = (
            n.summary.mean_power_viscous_W,
            e.summary.mean_power_viscous_W,
        );
        let rel = (pe - pn).abs() / pn;
        println!("{model}: viscous power {pn:.4} W Newtonian, {pe:.4} W Eyring ({rel:.2e})");
        // asinh(s) < s: the Couette stress only falls, and here by little.
        assert!(pe <= pn, "{model}: {pe} > {pn}");
        assert!(rel < 0.01, "{model}: {rel}");
    }
}

#[test]
fn eyring_takes_off_the_high_spots_couette_shear_on_a_distorted_fired_bore() {
    let sets = [
        "model.kind=\"rigid\"",
        "liner.out_of_round_orders=[2, 3, 4]",
        "liner.out_of_round_amplitudes_um=[18, 12, 5]",
        "liner.out_of_round_phases_deg=[0, 20, 45]",
        "surface.elastic_deflection=true",
    ];
    let n = run("crf450r_fired_4000.toml", &sets);
    let mut with = sets.to_vec();
    with.push("lubricant.shear_model=\"eyring\"");
    let e = run("crf450r_fired_4000.toml", &with);
    same_motion(&n, &e);
    // On the same films the Eyring stress is below the Newtonian one at
    // every node (asinh s < s), in the direction of U: so is the viscous
    // friction at every step, whatever the Poiseuille part (the same in
    // both) does. Tolerance: round-off of the sums, 1e-9 of the force.
    let mut largest = (0.0_f64, 0.0_f64, 0.0_f64);
    for (a, b) in n.frames.iter().zip(&e.frames) {
        let u = a.sliding_velocity_m_s;
        let drop = u.signum() * (a.friction_viscous_n - b.friction_viscous_n);
        assert!(
            drop >= -1e-9 * (a.friction_viscous_n.abs() + 1e-3),
            "at {}°: Newtonian {} N, Eyring {} N, U = {u} m/s",
            a.crank_deg,
            a.friction_viscous_n,
            b.friction_viscous_n
        );
        if drop > largest.0 {
            largest = (drop, a.crank_deg, a.p_max_film_pa);
        }
    }
    let (pn, pe) = (
        n.summary.mean_power_viscous_W,
        e.summary.mean_power_viscous_W,
    );
    println!(
        "viscous power {pn:.3} W Newtonian, {pe:.3} W Eyring; largest drop of the Couette \
         friction {:.2} N at {}° ({:.0} MPa)",
        largest.0,
        largest.1,
        largest.2 * 1e-6
    );
    // Where it acts: the high spots' piezo-viscous film (measured 8.4 N at
    // 15° after firing TDC, 359 MPa), not the round part of the bore.
    assert!(largest.0 > 1.0, "{largest:?}");
    assert!(largest.2 > 200e6, "{largest:?}");
}

#[test]
fn eyring_without_an_eyring_stress_is_refused_by_name() {
    let path = format!(
        "{}/presets/crf450r_motored.toml",
        env!("CARGO_MANIFEST_DIR")
    );
    let sets = vec![
        "lubricant.shear_model=\"eyring\"".to_string(),
        "surface.eyring_stress_mpa=0".to_string(),
    ];
    let lp = load_preset(&path, &sets).expect("preset");
    let msg = to_params(&lp).expect_err("refused").to_string();
    assert!(msg.contains("surface.eyring_stress_mpa"), "{msg}");
    assert!(msg.contains("above 0 MPa"), "{msg}");
    let bad = vec!["lubricant.shear_model=\"powerlaw\"".to_string()];
    let lp = load_preset(&path, &bad).expect("preset");
    let msg = to_params(&lp).expect_err("refused").to_string();
    assert!(msg.contains("lubricant.shear_model"), "{msg}");
    assert!(msg.contains("eyring"), "{msg}");
}
