//! One figure pipeline: the explorer's cycle plots (specs from the run's
//! frames, written by `figures::plot_svg`) and `ringlab figures` on the
//! same run's cycle.csv (specs from the CSV's columns, the same writer)
//! carry the same series, point for point.

use ringlab::figures::cycle_spec::{cycle_specs, Source};
use ringlab::figures::plot_svg::plot_svg;
use ringlab::model::solve;
use ringlab::output::writers::cycle_csv;
use ringlab::preset::{load_preset, to_params};

/// The `<path d="…">` data of an SVG's lines, and its legend texts.
fn lines_of(svg: &str) -> (Vec<String>, Vec<String>) {
    let paths = svg
        .split("<path ")
        .skip(1)
        .filter_map(|p| p.split("d=\"").nth(1))
        .filter_map(|p| p.split('"').next())
        .map(str::to_string)
        .collect();
    let texts = svg
        .split("<text ")
        .skip(1)
        .filter_map(|t| t.split('>').nth(1))
        .filter_map(|t| t.split('<').next())
        .map(str::to_string)
        .collect();
    (paths, texts)
}

/// The numbers of an SVG path's data.
fn numbers(d: &str) -> Vec<f64> {
    d.split(|c: char| !(c.is_ascii_digit() || c == '.' || c == '-'))
        .filter_map(|v| v.parse().ok())
        .collect()
}

#[test]
fn explorer_and_command_line_draw_the_same_cycle_plots() {
    let preset = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/presets/crf450r_fired_4000.toml"
    );
    let sets = [
        "model.kind=\"blowby\"".to_string(),
        "numerics.crank_step_deg=4".into(),
        "numerics.nodes_x=41".into(),
    ];
    let lp = load_preset(preset, &sets).expect("preset");
    let p = to_params(&lp).expect("valid");
    let sigma_um = p.sigma_m * 1e6;
    let model = p.model;
    let r = solve(p).expect("runs");
    // The explorer's specs, from the frames.
    let ours = cycle_specs(
        &[Source {
            name: "",
            table: &r.frames,
            dashed: false,
            color: None,
        }],
        sigma_um,
    );
    assert_eq!(
        ours.len(),
        6,
        "film, friction, power, pressure, blow-by, strain"
    );
    // The command line's, from cycle.csv.
    let tmp = tempfile::tempdir().expect("tmp");
    let run = tmp.path().join("run");
    std::fs::create_dir_all(&run).expect("dir");
    std::fs::write(run.join("cycle.csv"), cycle_csv(&r, model)).expect("csv");
    let figs = tmp.path().join("figs");
    ringlab::cli::run_cli([
        "ringlab",
        "figures",
        &run.to_string_lossy(),
        "--out",
        &figs.to_string_lossy(),
        "--scale",
        "1",
    ])
    .expect("figures");
    for spec in &ours {
        let theirs = std::fs::read_to_string(figs.join(format!("cycle_{}.svg", spec.id)))
            .unwrap_or_else(|e| panic!("cycle_{}.svg: {e}", spec.id));
        let (p_ours, t_ours) = lines_of(&plot_svg(spec, 900, 540, None));
        let (p_theirs, t_theirs) = lines_of(&theirs);
        assert_eq!(t_ours, t_theirs, "{}: titles, labels and legend", spec.id);
        assert_eq!(p_ours.len(), p_theirs.len(), "{}: number of lines", spec.id);
        for (a, b) in p_ours.iter().zip(&p_theirs) {
            // cycle.csv keeps 10 significant figures: the same pixels to
            // the SVG's 0.01 px, but a coordinate on a rounding edge may
            // differ in its last digit.
            let (na, nb) = (numbers(a), numbers(b));
            assert_eq!(na.len(), nb.len(), "{}: points", spec.id);
            let worst = na
                .iter()
                .zip(&nb)
                .map(|(x, y)| (x - y).abs())
                .fold(0.0, f64::max);
            assert!(worst <= 0.011, "{}: a point moved {worst} px", spec.id);
        }
    }
}
