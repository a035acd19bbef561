//! The mass-conserving film in whole cycles (docs/model.md §12.5): the
//! motored preset runs with `lubricant.cavitation_model = "mass_conserving"`
//! flooded and starved (`lubricant.oil_supply_um = 0.3`) with the rigid and
//! the flexible ring; the starved ring has the thinner minimum film and a
//! starved inlet, and the cycle's oil balance closes (each step's node
//! equations telescope, so to round-off: 1e−6 leaves eight decades).

use ringlab::model::solve;
use ringlab::preset::{load_preset, to_params};

const PRESET: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/presets/crf450r_motored.toml");

fn run(model: &str, supply: Option<f64>) -> ringlab::model::Summary {
    let mut sets = vec![
        format!("model.kind=\"{model}\""),
        "lubricant.cavitation_model=\"mass_conserving\"".to_string(),
    ];
    if let Some(s) = supply {
        sets.push(format!("lubricant.oil_supply_um={s}"));
    }
    let p = to_params(&load_preset(PRESET, &sets).expect("preset")).expect("valid");
    solve(p).expect("runs to the end").summary
}

#[test]
fn motored_preset_flooded_and_starved_in_both_ring_models() {
    for model in ["rigid", "flexible"] {
        let flooded = run(model, None);
        let starved = run(model, Some(0.3));
        for s in [&flooded, &starved] {
            assert!(
                s.oil_mass_balance_error < 1e-6,
                "{model}: oil balance {}",
                s.oil_mass_balance_error
            );
            assert!(s.mean_power_friction_W.is_finite() && s.min_h_um > 0.0);
        }
        assert_eq!(flooded.starved_fraction, 0.0, "{model}: flooded inlet");
        assert!(starved.starved_fraction > 0.0, "{model}: a starved inlet");
        assert!(
            starved.min_h_um < flooded.min_h_um,
            "{model}: starved {} µm, flooded {} µm",
            starved.min_h_um,
            flooded.min_h_um
        );
        // The oil the ring leaves behind cannot exceed what it finds: the
        // inflow is the liner layer's U h_oil, so at most the supply.
        assert!(
            starved.mean_oil_left_um <= 0.3 * (1.0 + 1e-6),
            "{model}: leaves {} µm of 0.3",
            starved.mean_oil_left_um
        );
    }
}

/// A Swift–Stieber film has no oil balance: the summary says so (NaN), and
/// an oil supply without the mass-conserving film is refused.
#[test]
fn swift_stieber_has_no_oil_values_and_refuses_a_supply() {
    let p = to_params(&load_preset(PRESET, &[]).expect("preset")).expect("valid");
    let s = solve(p).expect("runs").summary;
    assert!(s.starved_fraction.is_nan() && s.oil_mass_balance_error.is_nan());
    let lp = load_preset(PRESET, &["lubricant.oil_supply_um=0.3".to_string()]).expect("parses");
    let e = to_params(&lp).expect_err("refused").to_string();
    assert!(
        e.contains("lubricant.oil_supply_um") && e.contains("mass_conserving"),
        "{e}"
    );
}

/// Oil transport (docs/model.md §12.5): the ring reads the liner's film
/// ahead and leaves its own behind; both ring models run the motored
/// preset with it, the cycle's oil balance closes, and the liner keeps a
/// film between nothing and the oil control ring's (1 µm by default: the
/// only source of oil once the start-up film is redistributed).
#[test]
fn motored_preset_with_oil_transport_in_both_ring_models() {
    for model in ["rigid", "flexible"] {
        let sets = [
            format!("model.kind=\"{model}\""),
            "lubricant.cavitation_model=\"mass_conserving\"".to_string(),
            "lubricant.oil_transport=true".to_string(),
            "numerics.max_cycles=4".to_string(),
        ];
        let p = to_params(&load_preset(PRESET, &sets).expect("preset")).expect("valid");
        let r = solve(p).expect("runs to the end");
        let s = &r.summary;
        assert!(
            s.oil_mass_balance_error < 1e-6,
            "{model}: {}",
            s.oil_mass_balance_error
        );
        assert!(
            s.mean_liner_oil_um > 0.0 && s.mean_liner_oil_um <= 1.0 + 1e-9,
            "{model}: liner film {} µm",
            s.mean_liner_oil_um
        );
        assert!(r.frames.iter().all(|f| f.oil_supply_m.is_finite()));
        assert!(s.starved_fraction > 0.0);
    }
}
