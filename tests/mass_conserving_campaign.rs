//! A seeded random campaign of the mass-conserving film (docs/model.md
//! §12.5) on plausible round-bore engines: the campaign's ranges of
//! `ringlab::validation::robustness` (speed 1000–9000 rpm, σ 0.15–0.8 µm,
//! η0 3–20 mPa·s, crown 2–20 µm, liner 90–180 °C at TDC, ξκσ 0.002–0.06,
//! closed gap 0.15–0.5 mm) on every round-bore preset with all three
//! models, without the bore distortion (most distorted engines stop at
//! the rigid-surface load capacity of the robustness campaign, whatever
//! the film), and for each
//! case one of: a flooded inlet, a uniform supply of 0.2–2 µm, oil
//! transport (the oil control ring's film 0.5–2 µm), or a flooded film on
//! elastic surfaces. Every case must run to the end and close its cycle's
//! oil balance to 1e−6 (round-off: the node equations telescope), or stop
//! at a station's load capacity where the seed's Swift–Stieber film of
//! the same engine (flooded, same surfaces) stops too: the rigid-surface
//! limit of the robustness campaign, not this film's. The mass-conserving
//! film must be no less robust than the film it replaces.
//!
//! Both tests run in `cargo test` (about 2 s and 15 s on two cores). On
//! the seed 1515 all of the first 15 cases (every preset with every model,
//! two cycles each) and 59 of the next 60 (the presets' own settings) run
//! to the end, each with its oil balance closed to 2e−15 or better, and no
//! step accepted at a jump of the load. Case 57 (blow-by, ξκσ = 0.0034,
//! firing TDC) stops at a station's load capacity, the film 7 nm thin,
//! where the Swift–Stieber film stops too. (Before the Newton step for a
//! starved edge's pushed face, case 36 stopped 32° after firing TDC; before
//! the gas path through a zone open to both edges, docs/model.md §12.5, 13
//! of the first 15 and 52 of the 60 ran; before the lenient rule for a
//! starved edge's gas, 11 and 43.) `RINGLAB_CAMPAIGN_SEED` draws another
//! campaign.

use rayon::prelude::*;
use ringlab::model::{solve, SolveError};
use ringlab::validation::robustness::{case, Case};
use std::path::Path;

/// The campaign's seed; `RINGLAB_CAMPAIGN_SEED` draws another campaign.
fn seed() -> u64 {
    std::env::var("RINGLAB_CAMPAIGN_SEED")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(1515)
}

/// Case `i`: the robustness campaign's case without its distortion, with
/// the mass-conserving film and the i-th supply variant.
fn mc_case(i: usize) -> Case {
    let mut c = case(seed(), i);
    c.overrides.retain(|o| !o.starts_with("liner.out_of_round"));
    c.overrides
        .push("lubricant.cavitation_model=\"mass_conserving\"".into());
    // A fraction in [0, 1) from the index (the golden-ratio sequence).
    let f = (i as f64 * 0.618_033_988_75).fract();
    let supply = 0.2 + 1.8 * f;
    match (i + i / 15) % 4 {
        0 => {}
        1 => c
            .overrides
            .push(format!("lubricant.oil_supply_um={supply:.3}")),
        2 => {
            c.overrides.push("lubricant.oil_transport=true".into());
            c.overrides.push(format!(
                "lubricant.oil_control_supply_um={:.3}",
                0.5 + 1.5 * f
            ));
        }
        _ => c.overrides.push("surface.elastic_deflection=true".into()),
    }
    c
}

/// Why a case stopped: its error's message, and whether it is the load
/// capacity (`SolveError::LoadCapacity`).
struct Stop {
    at_capacity: bool,
    message: String,
}

fn run_cases(cases: &[Case], extra: &[&str]) -> Vec<String> {
    let dir = Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/presets"));
    let run = |c: &Case| -> Result<ringlab::model::Summary, Stop> {
        let p = c.params(dir).map_err(|e| Stop {
            at_capacity: false,
            message: e.to_string(),
        })?;
        solve(p).map(|r| r.summary).map_err(|e| Stop {
            at_capacity: matches!(e, SolveError::LoadCapacity { .. }),
            message: e.to_string(),
        })
    };
    cases
        .par_iter()
        .filter_map(|c| {
            let mut c = c.clone();
            c.overrides.extend(extra.iter().map(|s| s.to_string()));
            match run(&c) {
                Ok(s) => {
                    eprintln!(
                        "case {:3} ok  {} cycles  P_f {:.2} W  h_min {:.4} µm  oil balance {:.1e}  jumps {} ({:.1e})  ({})",
                        c.index,
                        s.cycles,
                        s.mean_power_friction_W,
                        s.min_h_um,
                        s.oil_mass_balance_error,
                        s.steps_at_load_jump,
                        s.max_load_jump_fraction,
                        c.command_line()
                    );
                    (s.oil_mass_balance_error >= 1e-6).then(|| {
                        format!(
                            "case {}: oil balance {}\n    {}",
                            c.index,
                            s.oil_mass_balance_error,
                            c.command_line()
                        )
                    })
                }
                // At the load capacity: accepted where the flooded
                // Swift–Stieber film of the same engine stops there too.
                Err(e) if e.at_capacity => {
                    let mut ss = c.clone();
                    ss.overrides.retain(|o| {
                        !o.starts_with("lubricant.cavitation_model")
                            && !o.starts_with("lubricant.oil_")
                    });
                    match run(&ss) {
                        Err(f) if f.at_capacity => {
                            eprintln!(
                                "case {:3} stops at the load capacity, as the Swift–Stieber film does  ({})",
                                c.index,
                                c.command_line()
                            );
                            None
                        }
                        other => Some(format!(
                            "case {}: {}\n    (the Swift–Stieber film: {})\n    {}",
                            c.index,
                            e.message,
                            match other {
                                Ok(_) => "runs".to_string(),
                                Err(f) => f.message,
                            },
                            c.command_line()
                        )),
                    }
                }
                Err(e) => Some(format!(
                    "case {}: {}\n    {}",
                    c.index,
                    e.message,
                    c.command_line()
                )),
            }
        })
        .collect()
}

fn report(failures: &[String], total: usize) {
    assert!(
        failures.is_empty(),
        "{} of {total} mass-conserving cases failed:\n{}",
        failures.len(),
        failures.join("\n")
    );
}

#[test]
fn every_preset_and_model_runs_with_the_mass_conserving_film() {
    let cases: Vec<Case> = (0..15).map(mc_case).collect();
    let failures = run_cases(&cases, &["numerics.max_cycles=2"]);
    report(&failures, cases.len());
}

#[test]
fn full_mass_conserving_campaign() {
    let cases: Vec<Case> = (15..75).map(mc_case).collect();
    let failures = run_cases(&cases, &[]);
    report(&failures, cases.len());
}

#[test]
fn mc_cases_drop_the_distortion_and_vary_the_supply() {
    let c = mc_case(1);
    assert!(c
        .overrides
        .iter()
        .all(|o| !o.starts_with("liner.out_of_round")));
    assert!(c.overrides.iter().any(|o| o.contains("mass_conserving")));
    let kinds: std::collections::BTreeSet<usize> = (0..15)
        .map(|i| {
            let o = mc_case(i).overrides;
            if o.iter().any(|s| s.starts_with("lubricant.oil_supply_um")) {
                1
            } else if o.iter().any(|s| s.starts_with("lubricant.oil_transport")) {
                2
            } else if o.iter().any(|s| s.starts_with("surface.elastic")) {
                3
            } else {
                0
            }
        })
        .collect();
    assert_eq!(
        kinds.len(),
        4,
        "all four supply variants among the first 15"
    );
}
