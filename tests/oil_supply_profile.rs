//! `lubricant.oil_supply_csv` (docs/model.md §12.5): the oil film on the
//! liner along the stroke as the ring's supply, and its file's errors.

use ringlab::model::{solve, Summary};
use ringlab::preset::{load_preset, to_params};
use std::path::{Path, PathBuf};

const PRESET: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/presets/crf450r_motored.toml");

/// The motored preset copied into `dir` next to `supply.csv` holding `csv`.
fn preset_with(dir: &Path, csv: &str) -> PathBuf {
    let p = dir.join("motored.toml");
    std::fs::copy(PRESET, &p).expect("copy preset");
    std::fs::write(dir.join("supply.csv"), csv).expect("csv");
    p
}

fn sets(extra: &[&str]) -> Vec<String> {
    let mut v = vec![
        "model.kind=\"rigid\"".to_string(),
        "lubricant.cavitation_model=\"mass_conserving\"".to_string(),
    ];
    v.extend(extra.iter().map(|s| s.to_string()));
    v
}

fn run(preset: &Path, extra: &[&str]) -> (Summary, Vec<(f64, f64)>) {
    let p = to_params(&load_preset(preset.to_str().expect("utf-8"), &sets(extra)).expect("preset"))
        .expect("valid");
    let r = solve(p).expect("runs to the end");
    let supply = r
        .frames
        .iter()
        .map(|f| (f.piston_displacement_m, f.oil_supply_m))
        .collect();
    (r.summary, supply)
}

fn error(preset: &Path, extra: &[&str]) -> String {
    let lp = load_preset(preset.to_str().expect("utf-8"), &sets(extra)).expect("preset");
    match to_params(&lp) {
        Ok(_) => panic!("expected an error"),
        Err(e) => e.to_string(),
    }
}

/// A profile that is 0.3 µm everywhere is the uniform 0.3 µm supply: the
/// same cycle to the last bit (the ring reads the same supply each step).
#[test]
fn a_flat_profile_is_the_uniform_supply() {
    let tmp = tempfile::tempdir().expect("tmp");
    let p = preset_with(tmp.path(), "z_mm,h_oil_um\n0,0.3\n70,0.3\n");
    let (profile, supply) = run(&p, &["lubricant.oil_supply_csv=\"supply.csv\""]);
    let (uniform, _) = run(&p, &["lubricant.oil_supply_um=0.3"]);
    assert_eq!(profile.mean_power_friction_W, uniform.mean_power_friction_W);
    assert_eq!(profile.min_h_um, uniform.min_h_um);
    assert_eq!(profile.starved_fraction, uniform.starved_fraction);
    assert!(supply.iter().all(|&(_, h)| h == 0.3e-6));
}

/// A liner wetted with 2 µm mid-stroke and 0.3 µm in the top 10 mm (the
/// dry zone near TDC): the ring reads the profile at its position (linear
/// between the points), and its friction lies between the uniform 0.3 and
/// 2 µm supplies' (monotone in the supply, the rows of docs/validation.md).
#[test]
fn the_ring_reads_the_profile_at_its_position() {
    let tmp = tempfile::tempdir().expect("tmp");
    let csv = "# dry near TDC\nz_mm,h_oil_um\n0,0.3\n10,0.3\n15,2\n70,2\n";
    let p = preset_with(tmp.path(), csv);
    let (s, supply) = run(&p, &["lubricant.oil_supply_csv=\"supply.csv\""]);
    for &(z, h) in &supply {
        let z_mm = z * 1e3;
        let want = if z_mm <= 10.0 {
            0.3
        } else if z_mm >= 15.0 {
            2.0
        } else {
            0.3 + (z_mm - 10.0) / 5.0 * 1.7
        };
        assert!((h * 1e6 - want).abs() < 1e-9, "z {z_mm} mm: {h}");
    }
    let (dry, _) = run(&p, &["lubricant.oil_supply_um=0.3"]);
    let (wet, _) = run(&p, &["lubricant.oil_supply_um=2"]);
    let pf = s.mean_power_friction_W;
    assert!(
        wet.mean_power_friction_W < pf && pf < dry.mean_power_friction_W,
        "{} < {pf} < {}",
        wet.mean_power_friction_W,
        dry.mean_power_friction_W
    );
    assert!(s.oil_mass_balance_error < 1e-6);
}

/// Each bad file or combination gets one message naming the file and line
/// (or the key) and what is allowed.
#[test]
fn bad_profiles_are_refused_with_file_and_line() {
    let tmp = tempfile::tempdir().expect("tmp");
    let key = ["lubricant.oil_supply_csv=\"supply.csv\""];
    let cases: [(&str, &[&str]); 4] = [
        ("z,h\n0,1\n70,1\n", &["supply.csv:1", "z_mm, h_oil_um"]),
        (
            "# a comment\nz_mm,h_oil_um\n0,1\n30,1\n20,1\n70,1\n",
            &["supply.csv:5", "increase strictly"],
        ),
        (
            "z_mm,h_oil_um\n0,1\n30,-2\n70,1\n",
            &["supply.csv:3", "[0, 1000] µm"],
        ),
        (
            "z_mm,h_oil_um\n0,1\n30,1\n",
            &["supply.csv:2", "span the stroke"],
        ),
    ];
    for (csv, fragments) in cases {
        let p = preset_with(tmp.path(), csv);
        let msg = error(&p, &key);
        for f in fragments {
            assert!(msg.contains(f), "'{f}' not in: {msg}");
        }
    }
    let p = preset_with(tmp.path(), "z_mm,h_oil_um\n0,1\n70,1\n");
    let both = error(&p, &[key[0], "lubricant.oil_supply_um=0.5"]);
    assert!(both.contains("lubricant.oil_supply_csv") && both.contains("oil_supply_um"));
    let transport = error(&p, &[key[0], "lubricant.oil_transport=true"]);
    assert!(transport.contains("oil_transport"), "{transport}");
    let lp = load_preset(
        p.to_str().expect("utf-8"),
        &["lubricant.oil_supply_csv=\"supply.csv\"".to_string()],
    )
    .expect("preset");
    let ss = to_params(&lp)
        .err()
        .map(|e| e.to_string())
        .unwrap_or_default();
    assert!(ss.contains("mass_conserving"), "{ss}");
}
