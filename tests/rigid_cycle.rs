//! docs/model.md §7 and §10 on the shipped motored preset: the radial force
//! balance m' d²(−h_m)/dt² = (p_e + P_back) b − w_h − w_a holds at every
//! step to the solver tolerance, the cycle is periodic, p_e follows from the
//! gaps, and the film is plausible (µm at mid-stroke, mixed near firing TDC).

use ringlab::model::{solve, CycleResult, Params};
use ringlab::physics::ring_tension::elastic_pressure_pa;
use ringlab::preset::{load_preset, to_params};
use std::sync::OnceLock;

fn preset() -> Params {
    let lp = load_preset(
        concat!(env!("CARGO_MANIFEST_DIR"), "/presets/crf450r_motored.toml"),
        &[],
    )
    .expect("preset");
    let mut p = to_params(&lp).expect("params");
    // The seed's round bore: the one-station rigid ring (the shipped preset
    // is distorted; the distorted bore has its own tests).
    p.bore = Default::default();
    p
}

fn result() -> &'static (Params, CycleResult) {
    static R: OnceLock<(Params, CycleResult)> = OnceLock::new();
    R.get_or_init(|| {
        let p = preset();
        let r = solve(p.clone()).expect("solve");
        (p, r)
    })
}

#[test]
fn elastic_pressure_from_gaps() {
    // p_e = E I (g_free − g_closed) / (3π b R⁴), I = b d³/12, R = B/2 − d/2.
    let (e, b, d, r): (f64, f64, f64, f64) = (203e9, 1.15e-3, 3.5e-3, 0.048 - 0.00175);
    let i = b * d * d * d / 12.0;
    let expect = e * i * (10.5e-3 - 0.25e-3) / (3.0 * std::f64::consts::PI * b * r.powi(4));
    let got = elastic_pressure_pa(e, b, d, r, 10.5e-3, 0.25e-3);
    assert!((got - expect).abs() < 1e-9 * expect);
    assert!((preset().ring.elastic_pressure_pa - expect).abs() < 1e-9 * expect);
    println!("p_e = {:.4} MPa", expect / 1e6);
}

#[test]
fn force_balance_holds_every_step() {
    let (p, r) = result();
    let m = p.ring.mass_per_length_kg_m() * p.circumference_m();
    let dt = r.frames[1].time_s - r.frames[0].time_s;
    let f = &r.frames;
    let mut worst = 0.0_f64;
    for k in 2..f.len() {
        // The inertia term with the solver's own backward difference.
        let acc = (f[k].h_m_m - 2.0 * f[k - 1].h_m_m + f[k - 2].h_m_m) / (dt * dt);
        let resid = f[k].load_applied_n - f[k].w_hydro_n - f[k].w_asperity_n + m * acc;
        let scale = f[k]
            .load_applied_n
            .abs()
            .max(f[k].w_hydro_n + f[k].w_asperity_n);
        if resid.abs() / scale > 1e-6 {
            println!(
                "{}°: residual {:.2e}, iterations {}",
                f[k].crank_deg,
                resid / scale,
                f[k].balance_iterations
            );
        }
        worst = worst.max(resid.abs() / scale);
    }
    println!("largest relative force-balance residual over the cycle: {worst:.2e}");
    // Solver tolerance 1e−6 of the load; CSV-free (frames are f64).
    assert!(worst < 1.01e-6, "{worst}");
}

#[test]
fn periodic_within_a_few_cycles() {
    let (_, r) = result();
    let s = &r.summary;
    println!(
        "cycles {}, residual {:.2e}",
        s.cycles, s.periodicity_residual
    );
    assert!(s.periodic && s.periodicity_residual < 1e-3 && s.cycles <= 4);
}

#[test]
fn plausible_film_and_losses() {
    let (_, r) = result();
    let mid: Vec<_> = r
        .frames
        .iter()
        .filter(|f| {
            (f.crank_deg.abs() - 90.0).abs() < 20.0 || (f.crank_deg.abs() - 270.0).abs() < 20.0
        })
        .collect();
    let hmid = mid.iter().map(|f| f.h_min_m).fold(f64::INFINITY, f64::min);
    assert!(hmid > 1e-6 && hmid < 20e-6, "mid-stroke film {hmid}");
    let tdc = r
        .frames
        .iter()
        .filter(|f| f.crank_deg.abs() < 10.0)
        .map(|f| f.lambda_min)
        .fold(f64::INFINITY, f64::min);
    assert!(tdc < 3.0, "λ near firing TDC {tdc}");
    let s = &r.summary;
    assert!(s.mean_power_friction_W > 1.0 && s.mean_power_friction_W < 500.0);
    // Between rigid surfaces the contact film is the film itself (no
    // interpenetration past λ = 0, docs/model.md §12.3).
    assert!(r.frames.iter().all(|f| f.h_contact_min_m == f.h_min_m));
    assert_eq!(s.min_contact_film_um, s.min_h_um);
    assert_eq!(s.fraction_full_contact, 0.0);
    assert!(
        (s.mean_power_viscous_W + s.mean_power_boundary_W - s.mean_power_friction_W).abs()
            < 1e-6 * s.mean_power_friction_W
    );
    // Friction opposes the relative motion: f_t U ≥ 0 when |U| is not tiny.
    for f in &r.frames {
        if f.sliding_velocity_m_s.abs() > 0.5 {
            assert!(
                f.friction_total_n * f.sliding_velocity_m_s > 0.0,
                "{}°",
                f.crank_deg
            );
        }
    }
}

#[test]
fn cycle_grid_convergence() {
    // Cycle quantities at the default 81 face nodes against 4× finer: within
    // 0.5 % (the grid-converged default).
    let base = result();
    let mut p = preset();
    p.numerics.nodes_x = 321;
    let fine = solve(p).expect("fine");
    for (name, a, b) in [
        (
            "mean friction power",
            base.1.summary.mean_power_friction_W,
            fine.summary.mean_power_friction_W,
        ),
        ("min film", base.1.summary.min_h_um, fine.summary.min_h_um),
        (
            "mean |f| −45…45°",
            base.1.summary.mean_abs_friction_m45_45_N,
            fine.summary.mean_abs_friction_m45_45_N,
        ),
    ] {
        let rel = (a - b) / b;
        println!("{name}: {a:.5} vs {b:.5} ({:.3} %)", 100.0 * rel);
        assert!(rel.abs() < 5e-3);
    }
}
