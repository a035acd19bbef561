//! Elastohydrodynamic line contact: the minimum film against Pan & Hamrock's
//! (1989, J. Tribol. 111:246–251) curve fit of full isothermal EHL
//! solutions (Roelands viscosity, Dowson–Higginson density: ringlab's
//! Houpert/Roelands and density relations are the same), in Hamrock's
//! variables (E_H = 2E', ũ = |U|/2, R_x the radius of the parabolic face):
//!
//! ```text
//! h_min/R_x = 1.714 W^−0.128 Ũ^0.694 G^0.568,
//! W = w'/(E_H R_x),  Ũ = η0 ũ/(E_H R_x),  G = α E_H
//! ```
//!
//! G = 4683 (steel, α0 = 2.1e−8 1/Pa); a decade of load W = 1e−6 … 1e−5 at
//! Ũ = 1e−11 and a decade of speed Ũ = 1e−11 … 1e−10 at W = 1e−5; the
//! curve fit's stated accuracy is a few per cent, the test allows 15 %
//! (the brief's tolerance for a fit). Fully flooded: the face extends ±6a
//! (a the Hertz half-width), the pressure is ambient at its edges and the
//! film cavitates at ambient pressure (Reynolds exit condition, as the fit's
//! solutions). The load is prescribed (`ReynoldsSolver::solve_at_load`); the
//! smallest film is the clearance it returns.
//!
//! The grid: nodes equidistributed in a density 1 + 12 in the contact
//! (−1.3a … 1.15a) + a Gaussian 25× peak at the exit constriction (0.98a,
//! width 0.08a) + a broad inlet bump; 300 nodes (smallest spacing a/190).
//! Grid convergence is shown at 600 nodes.
//!
//! Loads above W ≈ 1.5e−5 (Hertz pressure ≈ 0.4 GPa) are not reached: the
//! central differencing of the wedge term decouples the pressure from node
//! to node where the Poiseuille flow vanishes (Venner & Lubrecht,
//! *Multilevel Methods in Lubrication*, ch. 5, use an upstream scheme
//! there), and the Newton iteration stalls.

mod common_film;

use ringlab::physics::lubricant::Lubricant;
use ringlab::physics::reynolds::{FilmProblem, ReynoldsSolver};
use std::f64::consts::PI;

const PA: f64 = 101_325.0;
/// Composite modulus (steel on steel), Pa.
const E: f64 = 111.5e9;
const R: f64 = 0.01;
const ALPHA: f64 = 2.1e-8;
const ETA0: f64 = 0.04;

/// Nodes on [−6a, 6a] equidistributed in the density of the module doc.
fn grid(a: f64, n: usize) -> Vec<f64> {
    let half = 6.0 * a;
    let m = 20_000;
    let dens = |x: f64| {
        let core = if x > -1.3 * a && x < 1.15 * a {
            12.0
        } else {
            0.0
        };
        let exit = 25.0 * (-((x - 0.98 * a) / (0.08 * a)).powi(2)).exp();
        let inlet = 4.0 * (-((x + 2.0 * a) / (2.0 * a)).powi(2)).exp();
        1.0 + core + exit + inlet
    };
    let xs: Vec<f64> = (0..=m)
        .map(|k| -half + 2.0 * half * k as f64 / m as f64)
        .collect();
    let mut cum = vec![0.0; m + 1];
    for k in 1..=m {
        cum[k] = cum[k - 1] + 0.5 * (dens(xs[k - 1]) + dens(xs[k])) * (xs[k] - xs[k - 1]);
    }
    (0..n)
        .map(|i| {
            if i == 0 {
                return -half;
            }
            if i == n - 1 {
                return half;
            }
            let t = cum[m] * i as f64 / (n - 1) as f64;
            let k = cum.partition_point(|&c| c < t).clamp(1, m);
            let f = (t - cum[k - 1]) / (cum[k] - cum[k - 1]);
            xs[k - 1] + f * (xs[k] - xs[k - 1])
        })
        .collect()
}

/// The computed and the fitted minimum film (m) at (W, Ũ) on `n` nodes.
fn min_film(w_dim: f64, u_dim: f64, n: usize) -> (f64, f64) {
    let eh = 2.0 * E;
    let g = ALPHA * eh;
    let w = w_dim * eh * R;
    let u_mean = u_dim * eh * R / ETA0;
    let a = R * (8.0 * w_dim / PI).sqrt();
    let x = grid(a, n);
    let apex = (0..n).fold(0, |k, i| if x[i].abs() < x[k].abs() { i } else { k });
    let mut s = ReynoldsSolver::with_nodes(x.clone());
    s.set_elastic(Some(E), apex, None);
    let rheology = Lubricant {
        viscosity_pa_s: ETA0,
        density_kg_m3: 870.0,
        reference_temp_k: 313.15,
        pressure_viscosity_1_pa: ALPHA,
        temperature_viscosity_1_k: 0.03,
        thermal_expansion_1_k: 6.4e-4,
    }
    .at_temperature(313.15);
    let fit = R * 1.714 * w_dim.powf(-0.128) * u_dim.powf(0.694) * g.powf(0.568);
    // Undeformed parabola at a trial clearance (the fit's film).
    let h: Vec<f64> = x
        .iter()
        .map(|&v| fit + (v * v - x[apex] * x[apex]) / (2.0 * R))
        .collect();
    let prob = FilmProblem {
        h_m: &h,
        squeeze_m_s: 0.0,
        dsqueeze_dshift_1_s: 0.0,
        sliding_m_s: 2.0 * u_mean,
        p_top_pa: PA,
        p_bot_pa: PA,
        p_cav_pa: PA,
        rheology,
        piezo: true,
        rheology_iterations: 0,
    };
    let width = x[n - 1] - x[0];
    let (film, _approach) = s
        .solve_at_load(&prob, w + PA * width)
        .expect("load-prescribed EHL film");
    assert!(s.pressure_pa().iter().all(|p| p.is_finite()));
    assert!(((film.load_n_per_m - PA * width) / w - 1.0).abs() < 1e-9);
    let h_min = common_film::min_deformed_film(&s);
    (h_min, fit)
}

#[test]
fn minimum_film_follows_pan_hamrock() {
    let cases = [
        (1e-6, 1e-11),
        (3e-6, 1e-11),
        (1e-5, 1e-11),
        (1e-5, 3e-11),
        (1e-5, 1e-10),
    ];
    for (w, u) in cases {
        let (h, fit) = min_film(w, u, 300);
        let err = h / fit - 1.0;
        println!(
            "W {w:.0e}, U {u:.0e}: h_min {h:.4e} m, Pan–Hamrock {fit:.4e} m ({:+.1} %)",
            100.0 * err
        );
        assert!(err.abs() < 0.15, "W {w}, U {u}: {err}");
    }
}

/// The film at 300 nodes is grid-converged: 600 nodes move it by less than
/// 2 % (a tenth of the comparison's tolerance).
#[test]
fn minimum_film_is_grid_converged() {
    for (w, u) in [(1e-5, 1e-11), (1e-6, 1e-11)] {
        let (h1, _) = min_film(w, u, 300);
        let (h2, _) = min_film(w, u, 600);
        let d = h2 / h1 - 1.0;
        println!(
            "W {w:.0e}, U {u:.0e}: h_min {h1:.5e} (300 nodes), {h2:.5e} (600) ({:+.2} %)",
            100.0 * d
        );
        assert!(d.abs() < 0.02, "{d}");
    }
}
