//! The robustness campaign (`ringlab::validation::robustness`): seeded
//! random but plausible engines — speed 1000–9000 rpm, bore distortion
//! orders 2/3/4 up to 20/12/5 µm at random phases, σ 0.15–0.8 µm, η0 3–20
//! mPa·s, crown 2–20 µm, liner 90–180 °C at TDC, ξκσ 0.002–0.06, closed gap
//! 0.15–0.5 mm — on every shipped preset with all three models. Every case
//! must run to the end without an error.
//!
//! **Not yet passing, so not run by `cargo test`:** on the seed 2026, 9 of
//! the first 15 cases run to the end. The other six (the rigid ring on
//! every preset, and the flexible ring at 6000 rpm near firing TDC) stop
//! with the film's load-capacity error (docs/model.md §7.4): a ring resting
//! on a distorted bore's high spots asks more of a film between rigid
//! surfaces than it can carry; of the next 100, 56 run. With the elastic
//! deflection of §12.3 on (`surface.elastic_deflection = true`, or
//! `RINGLAB_CAMPAIGN_ELASTIC=1` for these tests; one core each, 300 s
//! limit) 84 of those 100 run: every flexible ring (35) and blow-by run
//! (30), and 19 of the 35 rigid rings; 13 rigid rings stop within 20° of
//! firing TDC on a high spot, where the film solver's Newton iteration
//! cannot reach the film at the clearance the balance asks for (films on
//! both sides of it solve), and 3 take longer than 300 s (docs/validation.md
//! §3). Ten of the flexible and blow-by cases run with EHL in every `cargo
//! test` (below). Run the campaign
//! with `cargo test --release --test robustness_campaign -- --ignored`: the
//! first 15 cases (each preset with each model once) on three cycles, then
//! 100 more at the presets' own settings (`RINGLAB_CAMPAIGN_CASES` and
//! `RINGLAB_CAMPAIGN_SEED` change the count and the seed).

use rayon::prelude::*;
use ringlab::model::{solve, CycleStepper};
use ringlab::validation::robustness::{case, Case};
use std::path::Path;

const SEED: u64 = 2026;

fn presets_dir() -> &'static Path {
    Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/presets"))
}

/// Runs the cases; returns one line per failure.
fn run_cases(cases: &[Case], extra: &[&str]) -> Vec<String> {
    let elastic = std::env::var("RINGLAB_CAMPAIGN_ELASTIC").is_ok_and(|v| v == "1");
    cases
        .par_iter()
        .filter_map(|c| {
            let mut c = c.clone();
            c.overrides.extend(extra.iter().map(|s| s.to_string()));
            if elastic {
                c.overrides.push("surface.elastic_deflection=true".into());
            }
            let started = std::time::Instant::now();
            let outcome = c
                .params(presets_dir())
                .map_err(|e| e.to_string())
                .and_then(|p| solve(p).map_err(|e| e.to_string()));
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
                Err(e) => Some(format!("case {}: {e}\n    {}", c.index, c.command_line())),
            }
        })
        .collect()
}

fn report(failures: &[String], total: usize) {
    assert!(
        failures.is_empty(),
        "{} of {total} robustness cases failed:\n{}",
        failures.len(),
        failures.join("\n")
    );
}

#[test]
#[ignore = "9 of these 15 cases pass today; the rest stop at the film load capacity (see the module doc)"]
fn every_preset_and_model_runs_on_a_random_distorted_engine() {
    let cases: Vec<Case> = (0..15).map(|i| case(SEED, i)).collect();
    let failures = run_cases(&cases, &["numerics.max_cycles=3"]);
    report(&failures, cases.len());
}

#[test]
#[ignore = "the full campaign (100 cases, several minutes); not yet passing (see the module doc)"]
fn full_campaign_runs_every_case_to_the_end() {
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
    report(&failures, cases.len());
}

/// With deflecting surfaces (docs/model.md §12.3) the flexible ring, with
/// and without the gas network, ran every campaign case tried (the module
/// doc); cases 20–29 of the seed (each preset with each of the two models,
/// orders 2/3/4 up to 17.8/11.3/4.5 µm, 2700–8000 rpm) run here on every
/// `cargo test`: 4–117 s each, 200 s on one core in all. The rigid ring is not among
/// them: on such bores it stops in some cases (the module doc).
#[test]
fn the_flexible_ring_runs_random_distorted_engines_with_deflecting_surfaces() {
    let cases: Vec<Case> = (20..30).map(|i| case(SEED, i)).collect();
    assert!(cases.iter().all(|c| c.model.as_str() != "rigid"));
    let failures = run_cases(&cases, &["surface.elastic_deflection=true"]);
    report(&failures, cases.len());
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
/// 2/3/4 of 17.2/3.1/2.1 µm) with deflecting surfaces runs to the end
/// (75–100 s on one core). Between rigid surfaces it stops at the film's load
/// capacity; with EHL it stopped at −13.9° until the load continuation held
/// the film's own rate of change fixed along its path (docs/model.md §12.3),
/// and its high spot now closes at firing TDC, carried by the asperities
/// past full contact (measured: 36.6 W, 454 MPa).
#[test]
fn a_rigid_ring_on_a_distorted_fired_bore_runs_with_deflecting_surfaces() {
    let mut c = case(SEED, 1);
    c.overrides.push("surface.elastic_deflection=true".into());
    let r = solve(c.params(presets_dir()).expect("case 1")).expect("case 1 with EHL runs");
    let s = &r.summary;
    println!(
        "case 1 with EHL: {} cycles, P_f {:.2} W, h_min {:.4} µm, p_max {:.0} MPa",
        s.cycles, s.mean_power_friction_W, s.min_h_um, s.max_film_pressure_MPa
    );
    // Its high spot is in full contact at firing TDC: the mean planes
    // meet (the reported smallest film is the contact film floored at 0,
    // docs/model.md §12.3), the asperities carrying the load past λ = 0.
    assert!(s.min_h_um >= 0.0 && s.max_film_pressure_MPa.is_finite());
    assert!(s.mean_power_friction_W > 0.0);
    // The contact film says how far: negative (the asperities
    // interpenetrate; measured 0.113 µm at one step of 720), the smallest
    // film reported as 0 there, and the share of such steps small.
    println!(
        "contact film {:.4} µm, mean planes in contact over {:.2} % of the cycle",
        s.min_contact_film_um,
        100.0 * s.fraction_full_contact
    );
    assert!(s.min_contact_film_um < 0.0 && s.min_h_um == 0.0);
    assert!(s.fraction_full_contact > 0.0 && s.fraction_full_contact < 0.1);
}
