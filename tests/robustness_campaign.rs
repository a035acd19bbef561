//! The robustness campaign (`ringlab::validation::robustness`): seeded
//! random but plausible engines — speed 1000–9000 rpm, bore distortion
//! orders 2/3/4 up to 20/12/5 µm at random phases, σ 0.15–0.8 µm, η0 3–20
//! mPa·s, crown 2–20 µm, liner 90–180 °C at TDC, ξκσ 0.002–0.06, closed gap
//! 0.15–0.5 mm — on every round shipped preset with all three models, with
//! the surfaces' local elastic deflection on (docs/model.md §12.3): on a
//! distorted bore the ring rests on high spots, and a film between rigid
//! surfaces has a largest load there (§7.4), so the rigid-surface film is
//! not the model for such engines (`RINGLAB_CAMPAIGN_SURFACES=rigid` runs
//! the campaign between rigid surfaces; 56 of the 100 cases ran at stop 28).
//!
//! - `every_preset_and_model_runs_on_a_random_distorted_engine` (plain
//!   `cargo test`): cases 0–14, each preset with each model once, on three
//!   cycles; every one must run to the end.
//! - `full_campaign_runs_every_case_to_the_end_but_the_film_collapses`
//!   (`-- --ignored`, a step of `.ci/run`): cases 15–114. Measured: 98 of
//!   100 run to the end (about 33 min of CPU in all at stop 34; the
//!   longest, case 106, about 8 min). The other 2 stop where a high spot's
//!   film collapses onto its asperities
//!   (docs/validation.md §3): the station's load jumps between two films
//!   a nanometre of clearance apart, an EHL film held open by the
//!   deflection and a film collapsed into full contact, and no clearance
//!   balances the ring. Every failure must be that stop, reported as the
//!   load capacity at a crank angle (with the share left unbalanced, or no
//!   finite film below), or as the ring–film coupling not converging
//!   there, and there may be at most 3: any other error, or a fourth, fails
//!   the test.
//!   `RINGLAB_CAMPAIGN_CASES` and `RINGLAB_CAMPAIGN_SEED` change the count
//!   and the seed (the bound on collapses then scales with the count).

use rayon::prelude::*;
use ringlab::model::{solve, CycleStepper, SolveError};
use ringlab::validation::robustness::{case, Case};
use std::path::Path;

const SEED: u64 = 2026;

fn presets_dir() -> &'static Path {
    Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/presets"))
}

/// A case that did not run to the end.
struct Failure {
    /// Whether it stopped where a high spot's film collapses onto its
    /// asperities: the load capacity, with a share of the load unbalanced
    /// (the clearance bracket shrunk onto the station's load jump) or with
    /// no finite film below the last iterate (the rigid ring of case 15
    /// since stop 33: past the folds it now crosses, the tightest station's
    /// film solve fails below the collapsed film), or the ring–film
    /// coupling not converging on that jump (case 88; case 62 until stop 34).
    collapse: bool,
    /// The error and the command line that reruns the case.
    line: String,
}

/// Whether a solver error is the stop where a high spot's film collapses
/// (see [`Failure::collapse`]): the load capacity (with a share of the load
/// left unbalanced, or with no finite film below the last iterate), or the
/// ring–film coupling not converging.
fn is_collapse(e: &SolveError) -> bool {
    matches!(
        e,
        SolveError::LoadCapacity { .. } | SolveError::Coupling { .. }
    )
}

/// Runs the cases; returns the failures.
fn run_cases(cases: &[Case], extra: &[&str]) -> Vec<Failure> {
    let elastic = !std::env::var("RINGLAB_CAMPAIGN_SURFACES").is_ok_and(|v| v == "rigid");
    cases
        .par_iter()
        .filter_map(|c| {
            let mut c = c.clone();
            c.overrides.extend(extra.iter().map(|s| s.to_string()));
            if elastic {
                c.overrides.push("surface.elastic_deflection=true".into());
            }
            let started = std::time::Instant::now();
            // A preset error is never the collapse; the solver's error is
            // classified by its variant.
            let outcome = c
                .params(presets_dir())
                .map_err(|e| (e.to_string(), false))
                .and_then(|p| solve(p).map_err(|e| (e.to_string(), is_collapse(&e))));
            let secs = started.elapsed().as_secs_f64();
            match outcome {
                Ok(r) => {
                    let s = &r.summary;
                    eprintln!(
                        "case {:3} ok  {:5.1} s  {} cycles  P_f {:.2} W  h_min {:.4} µm  jumps {}  ({})",
                        c.index,
                        secs,
                        s.cycles,
                        s.mean_power_friction_W,
                        s.min_h_um,
                        s.steps_at_load_jump,
                        c.command_line()
                    );
                    None
                }
                Err((e, collapse)) => Some(Failure {
                    collapse,
                    line: format!(
                        "case {} ({secs:.1} s): {e}\n    {}",
                        c.index,
                        c.command_line()
                    ),
                }),
            }
        })
        .collect()
}

fn report(failures: &[Failure], total: usize) {
    assert!(
        failures.is_empty(),
        "{} of {total} robustness cases failed:\n{}",
        failures.len(),
        failures
            .iter()
            .map(|f| f.line.as_str())
            .collect::<Vec<_>>()
            .join("\n")
    );
}

#[test]
fn every_preset_and_model_runs_on_a_random_distorted_engine() {
    let cases: Vec<Case> = (0..15).map(|i| case(SEED, i)).collect();
    let failures = run_cases(&cases, &["numerics.max_cycles=3"]);
    report(&failures, cases.len());
}

#[test]
#[ignore = "the full campaign (100 cases, about 20 minutes on two cores): a step of .ci/run"]
fn full_campaign_runs_every_case_to_the_end_but_the_film_collapses() {
    let n: usize = std::env::var("RINGLAB_CAMPAIGN_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(100);
    let seed: u64 = std::env::var("RINGLAB_CAMPAIGN_SEED")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(SEED);
    let cases: Vec<Case> = (15..15 + n).map(|i| case(seed, i)).collect();
    let failures = run_cases(&cases, &[]);
    for f in &failures {
        eprintln!("stopped: {}", f.line);
    }
    let (collapses, others): (Vec<&Failure>, Vec<&Failure>) =
        failures.iter().partition(|f| f.collapse);
    // Measured on seed 2026: 2 of 100 (cases 15 and 88; 4 until stop 34).
    // The bound is the last full campaign's count (3: case 106 too, before
    // a last try accepted its stalled balance).
    let allowed = (3 * n).div_ceil(100);
    println!(
        "{} of {n} cases ran to the end; {} stopped where the film collapses (at most {allowed} allowed), {} otherwise",
        n - failures.len(),
        collapses.len(),
        others.len()
    );
    assert!(
        others.is_empty(),
        "{} of {n} cases failed otherwise than where the film collapses:\n{}",
        others.len(),
        others
            .iter()
            .map(|f| f.line.as_str())
            .collect::<Vec<_>>()
            .join("\n")
    );
    assert!(
        collapses.len() <= allowed,
        "{} of {n} cases stopped where the film collapses (at most {allowed}):\n{}",
        collapses.len(),
        collapses
            .iter()
            .map(|f| f.line.as_str())
            .collect::<Vec<_>>()
            .join("\n")
    );
}

#[test]
fn cases_are_a_pure_function_of_seed_and_index() {
    assert_eq!(case(7, 3), case(7, 3));
    assert_ne!(case(7, 3).overrides, case(8, 3).overrides);
    // Every preset × model pair appears in any 15 consecutive cases.
    let mut pairs: Vec<(String, String)> = (40..55)
        .map(|i| {
            let c = case(1, i);
            (c.preset.to_string(), c.model.as_str().to_string())
        })
        .collect();
    pairs.sort();
    pairs.dedup();
    assert_eq!(pairs.len(), 15);
}

/// Case 0 (the rigid ring, motored, orders 2/3/4 of 18.3/10.9/4.8 µm) lands
/// from the start clearance onto the bore's high spot within the first
/// steps: 20 µm at the tightest station, then 8.3, 2.2 and 0.6 µm. Its
/// second step used to be predicted by a log extrapolation of h_m, which on
/// this bore (h_m = c_min + 30 µm) put the tightest station at −0.7 µm
/// (floored to 10 nm), where the film has no finite pressure, and the run
/// stopped at −269.9°. The prediction now extrapolates the smallest
/// clearance (`History::predict_shifted`): the first 90 steps (to the
/// intake's BDC) run.
#[test]
fn a_rigid_ring_lands_on_a_heavily_distorted_bore() {
    let p = case(SEED, 0).params(presets_dir()).expect("case 0");
    let mut s = CycleStepper::new(p).expect("stepper");
    for i in 0..90 {
        if let Err(e) = s.step() {
            panic!("step {i}: {e}");
        }
    }
}

/// Case 1 (the rigid ring on the fired 3000 rpm preset at 8104 rpm, orders
/// 2/3/4 of 17.2/3.1/2.1 µm) with deflecting surfaces runs to the end, in
/// full (cases 0–14 above run three cycles). Between rigid surfaces it
/// stops at the film's load capacity. With EHL it stopped at −13.9° until
/// the load continuation held the film's own rate of change fixed along
/// its path (docs/model.md §12.3); with the arithmetic mean of the
/// viscosity at the faces it then closed its high spot into full contact
/// at firing TDC (0 µm, 454 MPa, 75–100 s on one core). With the
/// logarithmic mean of the fluidities (§4) the high spot's EHL film stays
/// open: measured 36.22 W, 0.0489 µm, 356 MPa, 4 s; 0.0458 µm at 161
/// nodes. Checked: a thin but open film (a contact film between 0.01 and
/// 0.2 µm, no step in full contact) and a peak pressure of an EHL contact
/// (100–1000 MPa).
#[test]
fn a_rigid_ring_on_a_distorted_fired_bore_runs_with_deflecting_surfaces() {
    let mut c = case(SEED, 1);
    c.overrides.push("surface.elastic_deflection=true".into());
    let r = solve(c.params(presets_dir()).expect("case 1")).expect("case 1 with EHL runs");
    let s = &r.summary;
    println!(
        "case 1 with EHL: {} cycles, P_f {:.2} W, h_min {:.4} µm, contact film {:.4} µm, p_max {:.0} MPa, full contact over {:.2} % of the cycle",
        s.cycles,
        s.mean_power_friction_W,
        s.min_h_um,
        s.min_contact_film_um,
        s.max_film_pressure_MPa,
        100.0 * s.fraction_full_contact
    );
    assert!(s.mean_power_friction_W > 0.0);
    assert!(s.min_contact_film_um > 0.01 && s.min_contact_film_um < 0.2);
    assert!(s.fraction_full_contact == 0.0);
    assert!(s.max_film_pressure_MPa > 100.0 && s.max_film_pressure_MPa < 1000.0);
}
