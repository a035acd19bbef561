//! `ringlab run` and `ringlab sweep` on the shipped preset: the files, their
//! columns and the summary keys the issue names.

mod common_cli;
use common_cli::{ringlab, PRESET};

#[test]
fn run_writes_cycle_and_summary() {
    let tmp = tempfile::tempdir().expect("tmp");
    let out = tmp.path().join("run");
    let (ok, stdout, err) = ringlab(&[
        "run",
        PRESET,
        "--out",
        &out.to_string_lossy(),
        "--fields",
        "-30,0,30",
    ]);
    assert!(ok, "{err}");
    assert!(stdout.contains("mean friction power"), "{stdout}");
    let csv = std::fs::read_to_string(out.join("cycle.csv")).expect("cycle.csv");
    let header: Vec<&str> = csv.lines().next().unwrap().split(',').collect();
    for col in [
        "crank_deg",
        "time_s",
        "piston_velocity_m_s",
        "p_chamber_bar",
        "h_min_um",
        "lambda_min",
        "w_hydro_N",
        "w_asperity_N",
        "load_applied_N",
        "friction_viscous_N",
        "friction_boundary_N",
        "friction_total_N",
        "power_friction_W",
    ] {
        assert!(header.contains(&col), "missing column {col}");
    }
    assert_eq!(csv.lines().count(), 721, "header + 720 steps");
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    for key in [
        "mean_power_friction_W",
        "mean_power_viscous_W",
        "mean_power_boundary_W",
        "energy_friction_J",
        "fmep_friction_kPa",
        "min_h_um",
        "min_h_crank_deg",
        "mean_abs_friction_m45_45_N",
        "mean_abs_friction_m45_0_N",
        "mean_abs_friction_0_45_N",
        "cycles",
        "periodicity_residual",
        "steps",
        "wall_time_s",
    ] {
        assert!(
            json.get(key).map(|v| v.is_number()).unwrap_or(false),
            "summary lacks numeric {key}"
        );
    }
    let fields = std::fs::read_to_string(out.join("fields.csv")).expect("fields.csv");
    assert!(fields.starts_with("crank_deg,theta_deg,x_mm,h_um,p_MPa"));
    assert_eq!(fields.lines().count(), 1 + 3 * 81);
}

#[test]
fn sweep_writes_one_row_per_case() {
    let tmp = tempfile::tempdir().expect("tmp");
    let out = tmp.path().join("sweep");
    let (ok, stdout, err) = ringlab(&[
        "sweep",
        PRESET,
        "--vary",
        "engine.speed_rpm=1500,3000",
        "--out",
        &out.to_string_lossy(),
    ]);
    assert!(ok, "{err}");
    let csv = std::fs::read_to_string(out.join("sweep.csv")).expect("sweep.csv");
    assert_eq!(csv.lines().count(), 3, "{csv}");
    assert!(csv.starts_with("engine.speed_rpm,mean_power_friction_W"));
    println!("{stdout}");
    // Friction power rises with speed.
    let p: Vec<f64> = csv
        .lines()
        .skip(1)
        .map(|l| l.split(',').nth(1).unwrap().parse().unwrap())
        .collect();
    assert!(p[1] > p[0]);
}

#[test]
fn sweep_rejects_bad_case_before_running() {
    let tmp = tempfile::tempdir().expect("tmp");
    let out = tmp.path().join("sweep");
    let (ok, _, err) = ringlab(&[
        "sweep",
        PRESET,
        "--vary",
        "engine.speed_rpm=3000,-5",
        "--out",
        &out.to_string_lossy(),
    ]);
    assert!(!ok);
    assert!(err.contains("engine.speed_rpm = -5"), "{err}");
    assert!(!out.exists());
}

#[test]
fn modes_prints_and_writes_frequencies() {
    let tmp = tempfile::tempdir().expect("tmp");
    let out = tmp.path().join("modes");
    let (ok, stdout, err) = ringlab(&[
        "modes",
        PRESET,
        "--count",
        "4",
        "--out",
        &out.to_string_lossy(),
    ]);
    assert!(ok, "{err}");
    assert!(
        stdout.contains("rigid body") && stdout.contains("flexible"),
        "{stdout}"
    );
    let csv = std::fs::read_to_string(out.join("modes.csv")).expect("modes.csv");
    // 3 rigid + 4 flexible modes, 37 stations each, plus the header.
    assert_eq!(csv.lines().count(), 1 + 7 * 37);
    // The lowest flexible mode of the gapped ring lies in the 100–300 Hz band
    // (the ring-model tests pin it to 167.5 Hz and prove its convergence).
    let f: f64 = csv
        .lines()
        .find(|l| l.starts_with("3,"))
        .unwrap()
        .split(',')
        .nth(1)
        .unwrap()
        .parse()
        .unwrap();
    assert!(f > 100.0 && f < 300.0, "{f}");
}

#[test]
fn figures_of_a_run_and_a_sweep() {
    let tmp = tempfile::tempdir().expect("tmp");
    let run = tmp.path().join("run");
    let (ok, _, err) = ringlab(&[
        "run",
        PRESET,
        "--out",
        &run.to_string_lossy(),
        "-q",
        "--set",
        "numerics.crank_step_deg=4",
    ]);
    assert!(ok, "{err}");
    let figs = tmp.path().join("figs");
    let (ok, stdout, err) = ringlab(&[
        "figures",
        &run.to_string_lossy(),
        "--out",
        &figs.to_string_lossy(),
        "--scale",
        "1",
    ]);
    assert!(ok, "{err}");
    println!("{stdout}");
    for name in [
        "cycle_film",
        "cycle_friction",
        "cycle_power",
        "cycle_pressure",
    ] {
        let svg = std::fs::read_to_string(figs.join(format!("{name}.svg"))).expect("svg");
        assert!(
            svg.starts_with("<svg") && svg.contains("crank angle φ (°)"),
            "{name}.svg"
        );
        let png = std::fs::read(figs.join(format!("{name}.png"))).expect("png");
        assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n", "{name}.png signature");
        // 900 × 540 at scale 1: width and height in the IHDR chunk.
        assert_eq!(
            u32::from_be_bytes([png[16], png[17], png[18], png[19]]),
            900
        );
        assert_eq!(
            u32::from_be_bytes([png[20], png[21], png[22], png[23]]),
            540
        );
    }
    let sweep = tmp.path().join("sweep");
    let (ok, _, err) = ringlab(&[
        "sweep",
        PRESET,
        "--vary",
        "engine.speed_rpm=1500,3000",
        "--set",
        "numerics.crank_step_deg=4",
        "--out",
        &sweep.to_string_lossy(),
    ]);
    assert!(ok, "{err}");
    let (ok, _, err) = ringlab(&[
        "figures",
        &sweep.join("sweep.csv").to_string_lossy(),
        "--out",
        &figs.to_string_lossy(),
        "--scale",
        "1",
    ]);
    assert!(ok, "{err}");
    let svg = std::fs::read_to_string(figs.join("losses.svg")).expect("losses.svg");
    assert!(svg.contains("mean power loss (W)") && svg.matches("<rect").count() >= 4);
}
