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
    run_with(model, supply, &[])
}

fn run_with(model: &str, supply: Option<f64>, extra: &[&str]) -> ringlab::model::Summary {
    let mut sets = vec![
        format!("model.kind=\"{model}\""),
        "lubricant.cavitation_model=\"mass_conserving\"".to_string(),
    ];
    sets.extend(extra.iter().map(|s| s.to_string()));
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
/// ahead and leaves its own behind, and the oil control ring (1 µm, 7 mm
/// below by default) leads it on the downstroke. Both ring models run the
/// motored preset until the liner film is periodic too, the cycle's oil
/// balance closes, and the supply is what the model says it is: the oil
/// control ring's film mid-downstroke (exactly), the top ring's own
/// deposit mid-upstroke (less: the inlet takes U h_oil and the leading
/// edge sheds the rest), and least at the top of the stroke, which only
/// the top ring reaches (its film there thins pass after pass, apart from
/// what it dumps at the reversal: the starvation near TDC that a flooded
/// inlet hides).
#[test]
fn motored_preset_with_oil_transport_in_both_ring_models() {
    for model in ["rigid", "flexible"] {
        let sets = [
            format!("model.kind=\"{model}\""),
            "lubricant.cavitation_model=\"mass_conserving\"".to_string(),
            "lubricant.oil_transport=true".to_string(),
            "numerics.max_cycles=40".to_string(),
        ];
        let p = to_params(&load_preset(PRESET, &sets).expect("preset")).expect("valid");
        let r = solve(p).expect("runs to the end");
        let s = &r.summary;
        assert!(s.periodic, "{model}: the liner film settles");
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
        let supply_at = |deg: f64| {
            r.frames
                .iter()
                .min_by(|a, b| {
                    (a.crank_deg - deg)
                        .abs()
                        .total_cmp(&(b.crank_deg - deg).abs())
                })
                .map(|f| f.oil_supply_m)
                .expect("frames")
        };
        assert_eq!(supply_at(90.0), 1e-6, "{model}: mid-downstroke");
        let up = supply_at(-90.0);
        assert!(up < 1e-6 && up > 0.5e-6, "{model}: mid-upstroke {up}");
        let driest = r
            .frames
            .iter()
            .filter(|f| f.oil_supply_m.is_finite())
            .min_by(|a, b| a.oil_supply_m.total_cmp(&b.oil_supply_m))
            .expect("frames");
        assert!(
            driest.oil_supply_m < 0.6 * up && driest.piston_displacement_m < 7e-3,
            "{model}: driest supply {} at s = {} m",
            driest.oil_supply_m,
            driest.piston_displacement_m
        );
    }
}

/// The mass-conserving film on elastic surfaces (`surface.elastic_deflection
/// = true`, docs/model.md §12.3 and §12.5) in whole cycles: the motored
/// preset runs flooded and starved with both ring models, the oil balance
/// closes (1e−6, as above), the surfaces deform (the smallest film differs
/// from the rigid ring's: the contact flattens), and starving still thins
/// the film and raises the friction.
#[test]
fn motored_preset_on_elastic_surfaces_in_both_ring_models() {
    let elastic = ["surface.elastic_deflection=true"];
    for model in ["rigid", "flexible"] {
        let rigid = run(model, None);
        let flooded = run_with(model, None, &elastic);
        let starved = run_with(model, Some(0.3), &elastic);
        for s in [&flooded, &starved] {
            assert!(
                s.oil_mass_balance_error < 1e-6,
                "{model}: {}",
                s.oil_mass_balance_error
            );
        }
        assert!(
            (flooded.min_h_um - rigid.min_h_um).abs() > 1e-3 * rigid.min_h_um,
            "{model}: elastic {} against rigid {} µm",
            flooded.min_h_um,
            rigid.min_h_um
        );
        assert!(starved.min_h_um < flooded.min_h_um, "{model}: starved film");
        assert!(starved.mean_power_friction_W > flooded.mean_power_friction_W);
        assert!(starved.starved_fraction > 0.0 && flooded.starved_fraction == 0.0);
    }
}
