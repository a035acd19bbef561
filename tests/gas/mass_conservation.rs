//! Mass conservation of the network (PHYSICS.md §8 test 1).
//!
//! Invariant: I(t) = Σ_i m_i(t) − M_in,chamber(t) + M_out,crankcase(t) is
//! constant, where m_i = P_i V_i/(R T_i) and M are the masses that crossed the
//! chamber and crankcase boundaries (Σ of `mass_from_chamber_kg`,
//! `mass_to_crankcase_kg`). Checked over the full synthetic cycle at 1°,
//! both seats, to 1e−9 relative to the largest gas mass held in the volumes,
//! and again with Newton crippled (3 iterations) so that the adaptive
//! sub-steps do the work.

use super::common;

use common::{run_after_warm_up, CycleRun};
use ringlab::physics::gas::{GasError, GasGeometry, GasNetwork, NetworkOptions, RingSeat};

/// Largest |I(t) − I(0)| over the cycle relative to max_t Σ m_i(t).
fn drift(net: &GasNetwork, run: &CycleRun) -> (f64, f64) {
    let m0 = net.total_mass_kg(&run.start);
    let (mut crossed_in, mut crossed_out) = (0.0, 0.0);
    let (mut worst, mut m_max) = (0.0_f64, m0);
    for r in &run.records {
        crossed_in += r.out.mass_from_chamber_kg;
        crossed_out += r.out.mass_to_crankcase_kg;
        let m = net.total_mass_kg(&r.out.state);
        m_max = m_max.max(m);
        worst = worst.max((m - crossed_in + crossed_out - m0).abs());
    }
    (worst / m_max, m_max)
}

#[test]
fn mass_is_conserved_over_a_cycle_with_both_seats() -> Result<(), GasError> {
    let net = GasNetwork::new(GasGeometry::crf450r_default())?;
    let run = run_after_warm_up(&net, 0, 720)?;
    let lower = run
        .records
        .iter()
        .filter(|r| r.seat == RingSeat::Lower)
        .count();
    let upper = run.records.len() - lower;
    let (rel, m_max) = drift(&net, &run);
    println!(
        "lower-seat steps {lower}, upper-seat steps {upper}; max gas mass {m_max:.4e} kg; \
         relative drift {rel:.3e}; blow-by {:.4e} kg",
        run.tally.blow_by_kg
    );
    assert!(
        lower > 0 && upper > 0,
        "both seats must be exercised: {lower} / {upper}"
    );
    // Tolerance 1e−9 (PHYSICS.md §8). The update is m^{n+1} = m^n + Δt Σ ṁ
    // with the reported ṁ, so only rounding (≈ 1e−16 per step) remains.
    assert!(rel < 1e-9, "relative mass drift {rel:.3e} ≥ 1e−9");
    Ok(())
}

#[test]
fn mass_is_conserved_through_adaptive_substeps() -> Result<(), GasError> {
    let options = NetworkOptions {
        max_newton_iterations: 3,
        ..NetworkOptions::default()
    };
    let net = GasNetwork::with_options(GasGeometry::crf450r_default(), options)?;
    let run = run_after_warm_up(&net, 0, 720)?;
    let (rel, _) = drift(&net, &run);
    println!(
        "with 3 Newton iterations allowed: {} sub-steps for {} steps; relative drift {rel:.3e}",
        run.tally.substeps, run.tally.steps
    );
    assert!(
        run.tally.substeps > run.tally.steps,
        "sub-stepping was not exercised"
    );
    // Same 1e−9 bound: every sub-step updates mass from its own flows.
    assert!(rel < 1e-9, "relative mass drift {rel:.3e} ≥ 1e−9");
    Ok(())
}
