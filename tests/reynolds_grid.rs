//! docs/model.md §4 grid convergence: at the default face grid (81 nodes
//! clustered at the apex, as the ring models use; the shipped presets'
//! `numerics.nodes_x`) the hydrodynamic load changes by
//! less than 0.5 % against 2N and 4N nodes, over the film range of a cycle
//! (0.2–5 µm), with piezo-viscosity and cavitation active.

use ringlab::physics::lubricant::Lubricant;
use ringlab::physics::reynolds::{FilmProblem, ReynoldsSolver};

const B: f64 = 1.15e-3;

fn load(n: usize, h0: f64, u: f64, squeeze: f64, p_top: f64) -> f64 {
    let mut s = ReynoldsSolver::clustered(n, B, 0.0);
    let h: Vec<f64> = s
        .nodes_m()
        .iter()
        .map(|x| h0 + 8e-6 * (x / (0.5 * B)).powi(2))
        .collect();
    let rheo = Lubricant::seed_table1().at_temperature(373.15);
    let r = s
        .solve(&FilmProblem {
            h_m: &h,
            squeeze_m_s: squeeze,
            dsqueeze_dshift_1_s: 0.0,
            sliding_m_s: u,
            p_top_pa: p_top,
            p_bot_pa: 1.01325e5,
            p_cav_pa: 0.0,
            rheology: rheo,
            piezo: true,
            rheology_iterations: 0,
        })
        .expect("solve");
    // The hydrodynamic part: subtract the edge-pressure baseline.
    r.load_n_per_m - 0.5 * (p_top + 1.01325e5) * B
}

#[test]
fn default_grid_is_converged() {
    let cases = [
        (5e-6, 6.5, 0.0, 1e5),       // mid-stroke, thick film
        (1e-6, 4.0, -1e-4, 10e5),    // approaching TDC
        (0.2e-6, 0.5, -2e-4, 25e5),  // near firing TDC, mixed regime
        (0.2e-6, -0.5, -2e-4, 25e5), // reversed sliding
    ];
    for (h0, u, sq, pt) in cases {
        let l1 = load(81, h0, u, sq, pt);
        let l2 = load(161, h0, u, sq, pt);
        let l4 = load(321, h0, u, sq, pt);
        let d2 = (l1 - l2) / l4;
        let d4 = (l1 - l4) / l4;
        println!("h0 = {h0:e} m, U = {u}: load {l1:.4} / {l2:.4} / {l4:.4} N/m (N, 2N, 4N): {:.3} %, {:.3} %", 100.0 * d2, 100.0 * d4);
        assert!(d2.abs() < 5e-3 && d4.abs() < 5e-3);
    }
}
