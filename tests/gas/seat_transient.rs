//! Resolution of the flank-opening transient after a seat change (`step`
//! module docs): with the sub-stepped window, the 1° cycle-mean gas power is
//! close to the converged value; with it off, backward Euler at 1° misses
//! part of the energy dissipated while the groove equalises.
//!
//! Reference: Richardson extrapolation 2 Q(Δt/2) − Q(Δt) of the windowed
//! runs at 1/8° and 1/16° (first order, shown in `step_halving`).

use super::common;

use common::run_after_warm_up;
use ringlab::physics::gas::{GasError, GasGeometry, GasNetwork, NetworkOptions};

#[test]
fn window_brings_one_degree_power_close_to_converged() -> Result<(), GasError> {
    let on = GasNetwork::new(GasGeometry::crf450r_default())?;
    let off = GasNetwork::with_options(
        GasGeometry::crf450r_default(),
        NetworkOptions {
            resolve_transients: false,
            ..NetworkOptions::default()
        },
    )?;
    let fine = run_after_warm_up(&on, 2, 5760)?.tally.mean_power_gas_w();
    let finer = run_after_warm_up(&on, 2, 11520)?.tally.mean_power_gas_w();
    let reference = 2.0 * finer - fine;
    let run_on = run_after_warm_up(&on, 2, 720)?;
    let run_off = run_after_warm_up(&off, 2, 720)?;
    let windowed: Vec<f64> = run_on
        .records
        .iter()
        .filter(|r| r.out.transient_resolved)
        .map(|r| r.phi_deg)
        .collect();
    let err_on = (run_on.tally.mean_power_gas_w() - reference).abs() / reference;
    let err_off = (run_off.tally.mean_power_gas_w() - reference).abs() / reference;
    println!(
        "reference {reference:.6} W; 1° with window {:.6} W (err {err_on:.2e}, {} sub-steps), without {:.6} W (err {err_off:.2e}); \
         windowed steps end at {windowed:?} deg",
        run_on.tally.mean_power_gas_w(),
        run_on.tally.substeps,
        run_off.tally.mean_power_gas_w()
    );
    // The seat changes at −180° and 180°; 0.5 ms is 12° at 4000 rpm.
    assert!(
        windowed.len() >= 24 && windowed.len() <= 26,
        "windowed steps: {}",
        windowed.len()
    );
    // With the window the 1° error is the smooth BE error (0.2 % seen);
    // without it the unresolved transient adds ≈ 1.8 % (2.0 % seen).
    // Bounds: < 0.5 % and > 1 %.
    assert!(err_on < 5e-3, "1° power error with the window {err_on:.3e}");
    assert!(
        err_off > 1e-2,
        "expected the un-windowed 1° run to be visibly worse: {err_off:.3e}"
    );
    Ok(())
}
