//! Bad input (issue 2): each gets one clear message naming the file, line
//! and key with the allowed range, a non-zero exit, and no output in DIR.

use std::path::{Path, PathBuf};
mod common_cli;
use common_cli::{ringlab, PRESET};

fn write_preset(dir: &Path, name: &str, edit: impl Fn(String) -> String) -> PathBuf {
    let text = std::fs::read_to_string(PRESET).expect("preset");
    let p = dir.join(name);
    std::fs::write(&p, edit(text)).expect("write");
    p
}

/// Runs `ringlab run` expecting failure; checks the message contains every
/// fragment and that DIR stays empty.
fn expect_error(preset: &Path, extra: &[&str], fragments: &[&str]) {
    let tmp = tempfile::tempdir().expect("tmp");
    let out = tmp.path().join("out");
    let out_s = out.to_string_lossy().to_string();
    let preset_s = preset.to_string_lossy().to_string();
    let mut args = vec!["run", preset_s.as_str(), "--out", out_s.as_str(), "-q"];
    args.extend_from_slice(extra);
    let (ok, _, err) = ringlab(&args);
    println!("{err}");
    assert!(!ok, "expected failure");
    assert_eq!(
        err.lines().filter(|l| !l.trim().is_empty()).count(),
        1,
        "one message: {err}"
    );
    for f in fragments {
        assert!(err.contains(f), "message lacks '{f}': {err}");
    }
    assert!(
        !out.exists()
            || std::fs::read_dir(&out)
                .map(|mut d| d.next().is_none())
                .unwrap_or(true),
        "output left behind"
    );
}

#[test]
fn unknown_key_names_line() {
    let tmp = tempfile::tempdir().expect("tmp");
    let p = write_preset(tmp.path(), "bad.toml", |t| {
        t.replace("free_gap_mm = 10.5", "free_gap_mm = 10.5\nfree_gapp_mm = 3")
    });
    let line = std::fs::read_to_string(&p)
        .unwrap()
        .lines()
        .position(|l| l.starts_with("free_gapp_mm"))
        .unwrap()
        + 1;
    expect_error(
        &p,
        &[],
        &[
            "bad.toml",
            &format!(":{line}:"),
            "free_gapp_mm",
            "unknown field",
        ],
    );
}

#[test]
fn missing_file() {
    expect_error(
        Path::new("/nonexistent/preset.toml"),
        &[],
        &["/nonexistent/preset.toml", "cannot read"],
    );
}

#[test]
fn malformed_number() {
    let tmp = tempfile::tempdir().expect("tmp");
    let p = write_preset(tmp.path(), "bad.toml", |t| {
        t.replace("bore_mm = 96.0", "bore_mm = 96..0")
    });
    let line = std::fs::read_to_string(&p)
        .unwrap()
        .lines()
        .position(|l| l.starts_with("bore_mm"))
        .unwrap()
        + 1;
    expect_error(&p, &[], &["bad.toml", &format!(":{line}:")]);
}

#[test]
fn wrong_type() {
    let tmp = tempfile::tempdir().expect("tmp");
    let p = write_preset(tmp.path(), "bad.toml", |t| {
        t.replace("speed_rpm = 2000", "speed_rpm = \"fast\"")
    });
    expect_error(&p, &[], &["bad.toml", "invalid type", "f64"]);
}

#[test]
fn negative_width_out_of_range() {
    let tmp = tempfile::tempdir().expect("tmp");
    let p = write_preset(tmp.path(), "bad.toml", |t| {
        t.replace("face_width_mm = 1.15", "face_width_mm = -1.15")
    });
    let line = std::fs::read_to_string(&p)
        .unwrap()
        .lines()
        .position(|l| l.starts_with("face_width_mm"))
        .unwrap()
        + 1;
    expect_error(
        &p,
        &[],
        &[
            &format!("bad.toml:{line}"),
            "ring.face_width_mm = -1.15",
            "allowed (0.2, 10] mm",
        ],
    );
}

#[test]
fn closed_gap_not_below_free_gap() {
    expect_error(
        Path::new(PRESET),
        &["--set", "ring.free_gap_mm=0.2"],
        &[
            "--set ring.free_gap_mm",
            "ring.free_gap_mm = 0.2",
            "allowed (0.25, 96] mm (more than ring.closed_gap_mm)",
        ],
    );
}

#[test]
fn sigma_must_be_positive() {
    expect_error(
        Path::new(PRESET),
        &["--set", "surface.sigma_um=0"],
        &[
            "--set surface.sigma_um",
            "surface.sigma_um = 0",
            "allowed (0, 20] µm",
        ],
    );
}

#[test]
fn unknown_override_key() {
    expect_error(
        Path::new(PRESET),
        &["--set", "engine.speeed_rpm=4000"],
        &["--set engine.speeed_rpm=4000", "unknown field"],
    );
    expect_error(
        Path::new(PRESET),
        &["--set", "motor.speed_rpm=4000"],
        &["unknown section 'motor'"],
    );
    expect_error(
        Path::new(PRESET),
        &["--set", "speed"],
        &["expected key=value"],
    );
}

#[test]
fn bad_model_name() {
    expect_error(
        Path::new(PRESET),
        &["--model", "floppy"],
        &["model.kind", "one of rigid, flexible, blowby"],
    );
}

fn csv_preset(dir: &Path, csv: &str) -> PathBuf {
    std::fs::write(dir.join("trace.csv"), csv).expect("csv");
    write_preset(dir, "csvcase.toml", |t| {
        t.replace("kind = \"motored\"", "kind = \"csv\"\nfile = \"trace.csv\"")
    })
}

#[test]
fn pressure_csv_bad_number() {
    let tmp = tempfile::tempdir().expect("tmp");
    let p = csv_preset(
        tmp.path(),
        "crank_deg,pressure_bar\n-360,1.0\n-180,1.0\n0,abc\n180,1.0\n",
    );
    expect_error(&p, &[], &["trace.csv:4", "'abc' is not a finite number"]);
}

#[test]
fn pressure_csv_missing_unit() {
    let tmp = tempfile::tempdir().expect("tmp");
    let p = csv_preset(tmp.path(), "crank_deg,pressure\n-360,1.0\n0,20\n300,1.0\n");
    expect_error(
        &p,
        &[],
        &["trace.csv:1", "must name its unit", "pressure_bar"],
    );
}

#[test]
fn pressure_csv_not_increasing() {
    let tmp = tempfile::tempdir().expect("tmp");
    let p = csv_preset(
        tmp.path(),
        "crank_deg,pressure_bar\n-360,1.0\n0,20\n-10,19\n300,1.0\n",
    );
    expect_error(&p, &[], &["trace.csv:4", "must increase strictly"]);
}

#[test]
fn pressure_csv_missing_file() {
    let tmp = tempfile::tempdir().expect("tmp");
    let p = write_preset(tmp.path(), "csvcase.toml", |t| {
        t.replace("kind = \"motored\"", "kind = \"csv\"\nfile = \"nope.csv\"")
    });
    expect_error(
        &p,
        &[],
        &["nope.csv", "named by pressure.file", "cannot read"],
    );
}

#[test]
fn good_csv_trace_runs() {
    // A valid CSV trace (kPa) equal to a constant 1 bar runs and writes output.
    let tmp = tempfile::tempdir().expect("tmp");
    let p = csv_preset(
        tmp.path(),
        "# constant\ncrank_deg,pressure_kpa\n-360,100\n0,100\n359,100\n",
    );
    let out = tmp.path().join("o");
    let (ok, _, err) = ringlab(&[
        "run",
        &p.to_string_lossy(),
        "--out",
        &out.to_string_lossy(),
        "-q",
    ]);
    assert!(ok, "{err}");
    assert!(out.join("cycle.csv").exists() && out.join("summary.json").exists());
}

#[test]
fn reproduce_seed_without_a_presets_folder_fails_cleanly() {
    let tmp = tempfile::tempdir().expect("tmp");
    let out = tmp.path().join("out");
    let out_s = out.to_string_lossy().to_string();
    let missing = tmp.path().join("no-such-folder");
    let missing_s = missing.to_string_lossy().to_string();
    let (ok, _, err) = ringlab(&[
        "figures",
        "--reproduce-seed",
        "--presets",
        &missing_s,
        "--out",
        &out_s,
    ]);
    assert!(!ok, "expected failure");
    assert!(err.contains("not a folder of presets"), "{err}");
    assert!(err.contains(&missing_s), "names the folder: {err}");
    assert!(!out.exists(), "nothing written");
}

#[test]
fn figures_needs_an_input_or_reproduce_seed() {
    let tmp = tempfile::tempdir().expect("tmp");
    let out_s = tmp.path().join("out").to_string_lossy().to_string();
    let (ok, _, err) = ringlab(&["figures", "--out", &out_s]);
    assert!(!ok, "expected failure");
    assert!(err.contains("<INPUT>"), "{err}");
}

#[test]
fn reproduce_seed_with_a_readme_lacking_markers_fails_before_running() {
    let tmp = tempfile::tempdir().expect("tmp");
    let out = tmp.path().join("out");
    let out_s = out.to_string_lossy().to_string();
    let readme = tmp.path().join("README.md");
    std::fs::write(&readme, "# no table markers here\n").expect("write");
    let readme_s = readme.to_string_lossy().to_string();
    let (ok, _, err) = ringlab(&[
        "figures",
        "--reproduce-seed",
        "--readme",
        &readme_s,
        "--out",
        &out_s,
    ]);
    assert!(!ok, "expected failure");
    assert!(err.contains(&readme_s), "names the README: {err}");
    assert!(
        err.contains("headline-table:begin"),
        "names the marker: {err}"
    );
    assert!(!out.exists(), "nothing written");
    assert_eq!(
        std::fs::read_to_string(&readme).expect("read"),
        "# no table markers here\n",
        "the README is untouched"
    );
}

#[test]
fn ring_pressure_distribution_must_stay_positive() {
    let tmp = tempfile::tempdir().expect("tmp");
    let p = write_preset(tmp.path(), "pear.toml", |t| {
        t.replace(
            "modal_damping_ratio = 0.05",
            "modal_damping_ratio = 0.05\npressure_orders = [2, 3]\npressure_amplitudes = [0.9, 0.5]",
        )
    });
    let line = std::fs::read_to_string(&p)
        .unwrap()
        .lines()
        .position(|l| l.starts_with("pressure_amplitudes"))
        .unwrap()
        + 1;
    expect_error(
        &p,
        &[],
        &[
            &format!("pear.toml:{line}"),
            "ring.pressure_amplitudes = [0.9, 0.5]",
            "lowest pressure -0.14 of the mean",
            "1 + Σ a_n cos nθ ≥ 0.05 all round the ring",
        ],
    );
    expect_error(
        &p,
        &["--set", "ring.pressure_orders=[1, 3]"],
        &[
            "--set ring.pressure_orders",
            "ring.pressure_orders = 1",
            "allowed integers 2 … 12",
        ],
    );
}
