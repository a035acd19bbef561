//! docs/model.md §4 (the film's warm starts): the start of a rigid-surface
//! Swift–Stieber solve from the last solve's pressure sensitivity (a trial
//! clearance of a force balance, with the squeeze rate moving with it and
//! by a deflection rate of its own) and from the last two steps' pressures
//! (the first solve of a step) changes the iterations, not the answer: the
//! converged pressure equals a cold solve's to the rheology tolerance, and
//! a one-update (lagged) solve from the tangent start lands closer to the
//! converged film than one from the last pressure. And the squeeze-rate
//! sensitivity dw_h/dq that the tangent start and the flexible ring's
//! coupling use against finite differences.

mod common_film;

use ringlab::physics::reynolds::{FilmProblem, ReynoldsSolver};

const N: usize = 81;
const B: f64 = 1.15e-3;

/// A barrel face (crown 8 µm) at clearance `c`.
fn film(c: f64) -> Vec<f64> {
    (0..N)
        .map(|i| {
            let x = -0.5 * B + B * i as f64 / (N - 1) as f64;
            c + 8e-6 * (2.0 * x / B).powi(2)
        })
        .collect()
}

/// Piezo-viscous, compressible, sliding and squeezing, with the squeeze
/// rate tied to the clearance as in a BDF step (dq/dc = 3/(2 dt)).
fn problem(h: &[f64], c: f64, extra_squeeze: f64, iterations: usize) -> FilmProblem<'_> {
    let dqdc = 1.5 / 2.0e-5;
    let mut p = common_film::problem(h, 6.0, 0.0, 30e5, 1.5e5, 0.0);
    p.piezo = true;
    p.squeeze_m_s = dqdc * (c - 0.5e-6) + extra_squeeze;
    p.dsqueeze_dshift_1_s = dqdc;
    p.rheology_iterations = iterations;
    p
}

fn max_rel_diff(a: &[f64], b: &[f64]) -> f64 {
    let scale = b.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
    a.iter()
        .zip(b)
        .fold(0.0_f64, |m, (x, y)| m.max((x - y).abs()))
        / scale
}

#[test]
fn tangent_start_changes_the_iterations_not_the_answer() {
    let (c0, c1) = (0.45e-6, 0.452e-6);
    let (h0, h1) = (film(c0), film(c1));
    let extra = -2e-6; // a deflection rate of 2 µm/s on top
                       // Cold reference at c1.
    let mut cold = ReynoldsSolver::new(N, B);
    let reference = cold.solve(&problem(&h1, c1, extra, 0)).expect("cold solve");
    let p_ref = cold.pressure_pa().to_vec();
    // Converged at c0, then converged at c1 from the tangent start.
    let mut warm = ReynoldsSolver::new(N, B);
    warm.solve(&problem(&h0, c0, 0.0, 0)).expect("solve at c0");
    let s = warm.solve(&problem(&h1, c1, extra, 0)).expect("warm solve");
    // Both converged to the rheology tolerance (1e−9 of the pressure scale):
    // the fields agree to a few times that.
    let d = max_rel_diff(warm.pressure_pa(), &p_ref);
    assert!(d < 1e-8, "warm vs cold pressure: {d:e}");
    assert!((s.load_n_per_m / reference.load_n_per_m - 1.0).abs() < 1e-8);
    // One update from the tangent start against one from the last pressure
    // (the same start with the tangent defeated by a changed sliding speed,
    // then restored: the state is otherwise identical).
    let mut tangent = ReynoldsSolver::new(N, B);
    tangent
        .solve(&problem(&h0, c0, 0.0, 0))
        .expect("solve at c0");
    tangent.solve(&problem(&h1, c1, extra, 1)).expect("lagged");
    let mut plain = ReynoldsSolver::new(N, B);
    plain.solve(&problem(&h0, c0, 0.0, 0)).expect("solve at c0");
    let mut defeated = problem(&h1, c1, extra, 1);
    defeated.sliding_m_s = 6.0 * (1.0 + 1e-15);
    plain.solve(&defeated).expect("lagged, no tangent");
    let e_tangent = max_rel_diff(tangent.pressure_pa(), &p_ref);
    let e_plain = max_rel_diff(plain.pressure_pa(), &p_ref);
    assert!(
        e_tangent < 0.1 * e_plain,
        "one update: tangent start {e_tangent:e}, last pressure {e_plain:e}"
    );
}

#[test]
fn step_extrapolation_changes_the_iterations_not_the_answer() {
    // Three steps of a closing film; the third starts from 2 p2 − p1.
    let cs = [0.50e-6, 0.49e-6, 0.48e-6];
    let mut warm = ReynoldsSolver::new(N, B);
    for &c in &cs[..2] {
        let h = film(c);
        warm.solve(&problem(&h, c, 0.0, 0)).expect("step");
        warm.commit_pressure();
    }
    let h = film(cs[2]);
    let s = warm.solve(&problem(&h, cs[2], 0.0, 0)).expect("third step");
    let mut cold = ReynoldsSolver::new(N, B);
    let r = cold.solve(&problem(&h, cs[2], 0.0, 0)).expect("cold");
    let d = max_rel_diff(warm.pressure_pa(), cold.pressure_pa());
    assert!(d < 1e-8, "extrapolated vs cold pressure: {d:e}");
    assert!((s.load_n_per_m / r.load_n_per_m - 1.0).abs() < 1e-8);
}

/// dw_h/dq (`FilmSummary::dload_dsqueeze`) against a central difference of
/// converged loads in the squeeze rate (step 1e−4 of the rate: the
/// difference's truncation error is O(step²), its round-off ~1e−9/1e−4 of
/// the load's tolerance), and dw_h/dc at a fixed squeeze rate recovered
/// from the tied one as dw/dc − (dq/dc) dw/dq. Tolerance 1e−4 relative.
#[test]
fn squeeze_sensitivity_matches_a_finite_difference() {
    let c = 0.45e-6;
    let h = film(c);
    let mut solver = ReynoldsSolver::new(N, B);
    solver.set_squeeze_sensitivity(true);
    let base = problem(&h, c, 0.0, 0);
    let s = solver.solve(&base).expect("solve");
    let dq = 1e-4 * base.squeeze_m_s.abs();
    let load_at = |extra: f64| {
        let mut cold = ReynoldsSolver::new(N, B);
        cold.solve(&problem(&h, c, extra, 0))
            .expect("solve")
            .load_n_per_m
    };
    let fd = (load_at(dq) - load_at(-dq)) / (2.0 * dq);
    assert!(
        (s.dload_dsqueeze / fd - 1.0).abs() < 1e-4,
        "dw/dq {:e} vs difference {fd:e}",
        s.dload_dsqueeze
    );
    // dw/dc at a fixed squeeze rate: the film shifted, q held.
    let dc = 1e-4 * c;
    let load_c = |shift: f64| {
        let hs: Vec<f64> = h.iter().map(|v| v + shift).collect();
        let mut p = problem(&hs, c, 0.0, 0);
        p.squeeze_m_s = base.squeeze_m_s;
        let mut cold = ReynoldsSolver::new(N, B);
        cold.solve(&p).expect("solve").load_n_per_m
    };
    let fd_c = (load_c(dc) - load_c(-dc)) / (2.0 * dc);
    let fixed_q = s.dload_dshift - base.dsqueeze_dshift_1_s * s.dload_dsqueeze;
    assert!(
        (fixed_q / fd_c - 1.0).abs() < 1e-4,
        "dw/dc at fixed q {fixed_q:e} vs difference {fd_c:e}"
    );
}
