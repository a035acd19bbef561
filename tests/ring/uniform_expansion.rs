//! Uniform outward load f on the complete ring: pure hoop stress. In Lang's
//! model uniform u has κ = 0 and ε = u/R, so N = E A u/R = f R and
//!   u = f R²/(E A)
//! exactly (thin-ring membrane solution, Timoshenko & Goodier; the
//! element represents a constant u exactly, so only round-off remains).

use super::common;

use common::{complete_ring, COMPLETE};
use ringlab::physics::ring::RingModel;

#[test]
fn uniform_load_expands_complete_ring_by_f_r2_over_ea() {
    let g = complete_ring();
    let model = RingModel::new(g, COMPLETE, 72).expect("valid ring");
    let f = 200.0; // N/m outward
    let sol = model
        .static_solve(&vec![f; model.n_stations()])
        .expect("static solve");
    let exact = f * g.centroid_radius_m.powi(2) / (g.youngs_modulus_pa * g.area_m2());
    let (umin, umax) = sol
        .radial_m
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &u| {
            (a.min(u), b.max(u))
        });
    let wmax = sol
        .tangential_m
        .iter()
        .fold(0.0_f64, |a, &w| a.max(w.abs()));
    println!("u in [{umin:.9e}, {umax:.9e}] m, exact {exact:.9e} m, max |w| {wmax:.3e} m");
    // Round-off on a 292-DOF Cholesky solve with cond(K) ~ 1e9: 1e-9.
    assert!((umin / exact - 1.0).abs() < 1e-9 && (umax / exact - 1.0).abs() < 1e-9);
    assert!(wmax < 1e-9 * exact, "tangential displacement {wmax}");
}
