//! The key registry (`ringlab::preset::keys`) is the one declaration of
//! every preset key: the schema holds exactly its keys, in its order, and
//! validation enforces exactly its declared ranges, quoting them as
//! declared. (The explorer's panel is checked against it in
//! `gui_interaction.rs`.)

use ringlab::preset::keys::{self, Key, Kind, Start};
use ringlab::preset::{parse_preset, to_params, PresetError, PresetFile};
use std::path::PathBuf;

const PRESET: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/presets/crf450r_motored.toml");

fn base() -> (String, PathBuf) {
    let text = std::fs::read_to_string(PRESET).expect("preset");
    (
        text,
        PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/presets")),
    )
}

/// A value of the key's type inside its declared range, as `--set` text.
fn inside(k: &Key) -> String {
    match (k.kind, k.optional) {
        (_, Some(Start::Real(v))) => format!("{v}"),
        (_, Some(Start::Text(t))) => format!("\"{t}\""),
        (Kind::Real { lo, hi, .. }, _) => format!("{}", 0.5 * (lo + hi)),
        (Kind::Reals { lo, hi, .. } | Kind::Table { lo, hi, .. }, _) => {
            format!("[{}]", 0.5 * (lo + hi))
        }
        (Kind::Int { lo, .. }, _) => format!("{lo}"),
        (Kind::Ints { lo, .. }, _) => format!("[{lo}]"),
        (Kind::Choice(c), _) => format!("\"{}\"", c[0]),
        (Kind::Flag, _) => "true".into(),
        (Kind::File, _) => "\"x.csv\"".into(),
    }
}

#[test]
fn the_schema_holds_exactly_the_registry_keys_in_its_order() {
    // Keys the default file writes (optional keys are absent by default).
    let text = toml::to_string(&PresetFile::default()).expect("serialises");
    let table: toml::Table = toml::from_str(&text).expect("parses");
    let mut written = Vec::new();
    for (s, _) in keys::SECTIONS {
        let sect = table.get(*s).and_then(|v| v.as_table()).expect("section");
        for k in sect.keys() {
            written.push(format!("{s}.{k}"));
        }
    }
    let required: Vec<String> = keys::KEYS
        .iter()
        .filter(|k| k.optional.is_none())
        .map(Key::path)
        .collect();
    let mut w = written.clone();
    w.sort();
    let mut r = required.clone();
    r.sort();
    assert_eq!(w, r, "required keys: schema against registry");
    // The registry's sections come in the order of SECTIONS, its keys
    // once each.
    let mut seen = std::collections::BTreeSet::new();
    let mut last_section = 0;
    for k in keys::KEYS {
        assert!(seen.insert(k.path()), "{} declared twice", k.path());
        let s = keys::SECTIONS
            .iter()
            .position(|(s, _)| *s == k.section)
            .expect("known section");
        assert!(s >= last_section, "{} out of section order", k.path());
        last_section = s;
        assert!(!k.label.is_empty() && !k.tooltip.is_empty(), "{}", k.path());
        assert_eq!(keys::find(&k.path()), Some(k));
    }
    // Every key, optional ones included, is accepted by the schema with a
    // value of its kind.
    let (text, dir) = base();
    for k in keys::KEYS {
        let arg = format!("{}={}", k.path(), inside(k));
        parse_preset(PRESET, &text, dir.clone(), std::slice::from_ref(&arg))
            .unwrap_or_else(|e| panic!("--set {arg}: {e}"));
    }
}

/// The context a key is checked in (its section's switch).
fn context(k: &Key) -> Vec<String> {
    let mut v = vec!["model.kind=\"blowby\"".to_string()];
    if k.name == "oil_supply_um" {
        v.push("lubricant.cavitation_model=\"mass_conserving\"".into());
    }
    if k.name.starts_with("wiebe_") {
        v.push("pressure.kind=\"wiebe\"".into());
    }
    if k.section == "ring" && k.name.starts_with("pressure_") {
        v.push("ring.pressure_orders=[2]".into());
        v.push("ring.pressure_amplitudes=[0.1]".into());
    }
    if k.section == "liner" && k.name.starts_with("out_of_round") {
        v.push("liner.out_of_round_orders=[2]".into());
        v.push("liner.out_of_round_amplitudes_um=[1]".into());
        v.push("liner.out_of_round_phases_deg=[0]".into());
    }
    v
}

fn error_of(k: &Key, value: String) -> Option<PresetError> {
    let (text, dir) = base();
    let mut set = context(k);
    let value = match k.kind {
        Kind::Reals { .. } | Kind::Table { .. } | Kind::Ints { .. } => format!("[{value}]"),
        _ => value,
    };
    set.push(format!("{}={value}", k.path()));
    let lp = parse_preset(PRESET, &text, dir, &set).expect("the schema accepts the type");
    to_params(&lp).err()
}

fn assert_rejected(k: &Key, value: String) {
    match error_of(k, value.clone()) {
        Some(PresetError::OutOfRange { key, allowed, .. }) => {
            assert_eq!(key, k.path(), "{} = {value} blamed on {key}", k.path());
            assert_eq!(allowed, k.allowed(), "{}", k.path());
        }
        other => panic!(
            "{} = {value}: expected its range error, got {other:?}",
            k.path()
        ),
    }
}

#[test]
fn validation_enforces_the_declared_ranges_and_quotes_them() {
    let mut checked = 0;
    for k in keys::KEYS {
        match k.kind {
            // A rule narrows these bounds: checked in tests/cli_errors.rs.
            Kind::Real { .. } | Kind::Reals { .. } | Kind::Table { .. } if k.rule.is_some() => {
                continue
            }
            Kind::Real { lo, hi, open_lo }
            | Kind::Reals { lo, hi, open_lo }
            | Kind::Table { lo, hi, open_lo } => {
                assert_rejected(k, format!("{}", hi + hi.abs().max(1.0)));
                let below = if open_lo { lo } else { lo - lo.abs().max(1.0) };
                assert_rejected(k, format!("{below}"));
                if k.section != "liner" {
                    assert!(
                        !matches!(
                            error_of(k, format!("{hi}")),
                            Some(PresetError::OutOfRange { key, .. }) if key == k.path()
                        ),
                        "{} = {hi} (its upper bound) must pass",
                        k.path()
                    );
                }
            }
            Kind::Int { lo, hi } | Kind::Ints { lo, hi } => {
                assert_rejected(k, format!("{}", hi + 1));
                assert_rejected(k, format!("{}", lo - 1));
            }
            Kind::Choice(_) => assert_rejected(k, "\"no such choice\"".into()),
            Kind::Flag | Kind::File => continue,
        }
        checked += 1;
    }
    assert!(checked >= 60, "only {checked} keys checked");
}

/// docs/keys.md is `ringlab keys`, so the key reference cannot drift from
/// the registry (regenerate: `cargo run --release -- keys > docs/keys.md`).
#[test]
fn the_key_reference_is_the_registry() {
    let doc = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/docs/keys.md"))
        .expect("docs/keys.md");
    assert_eq!(
        doc,
        ringlab::cli::keys::markdown(),
        "docs/keys.md is stale: run `cargo run --release -- keys > docs/keys.md`"
    );
}
