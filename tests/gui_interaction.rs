//! The explorer driven through its accessibility tree (no renderer):
//! editing a value (a bad one is marked and never run), running to
//! completion, playing the timeline, keeping a run, exporting files, and
//! the state that persists between launches.

#![cfg(feature = "gui")]

mod gui_common;

use egui::accesskit::Role;
use egui_kittest::kittest::Queryable;
use gui_common::{coarse_app, wait_for_run, window};
use ringlab::app::{ExplorerApp, Tab};

#[test]
fn a_bad_value_is_marked_and_never_run() {
    let mut h = window(coarse_app());
    h.run_steps(2);
    h.get_by_role_and_label(Role::TextInput, "Speed")
        .set_text_value_accesskit("abc");
    h.run_steps(2);
    assert!(h.state().editor.params().is_none());
    assert!(
        h.query_all_by_label_contains("is not a number").count() >= 1,
        "the parse error is shown next to the field"
    );
    h.get_by_role_and_label(Role::TextInput, "Speed")
        .set_text_value_accesskit("50");
    h.run_steps(2);
    let problem = h.state().editor.problem().unwrap_or_default();
    assert!(problem.contains("engine.speed_rpm"), "{problem}");
    assert!(
        h.query_all_by_label_contains("out of range: allowed [100, 20000] rpm")
            .count()
            >= 1,
        "the core's range message is shown next to the field"
    );
    h.get_by_label("Run").click();
    h.run_steps(2);
    assert!(!h.state().runner.is_running(), "a bad value must not run");
    assert!(!h.state_mut().start_run(None));
    assert!(h.state().status.error);
    assert!(
        h.state().status.text.contains("not run"),
        "{}",
        h.state().status.text
    );
    h.get_by_role_and_label(Role::TextInput, "Speed")
        .set_text_value_accesskit("3000");
    h.run_steps(2);
    let p = h.state().editor.params().expect("valid again");
    assert_eq!(p.engine.speed_rpm, 3000.0);
}

#[test]
fn load_a_preset_and_reset_it() {
    let text = ringlab::app::platform::presets::EMBEDDED[0]
        .1
        .replace("speed_rpm = 2000", "speed_rpm = 3500");
    let app = ExplorerApp::with_preset("custom.toml", &text, "presets".into()).expect("parses");
    let mut h = window(app);
    h.run_steps(2);
    let v = h.get_by_role_and_label(Role::TextInput, "Speed").value();
    assert_eq!(v.as_deref(), Some("3500"));
    h.get_by_role_and_label(Role::TextInput, "Speed")
        .set_text_value_accesskit("4200");
    h.run_steps(2);
    assert_eq!(
        h.state().editor.params().map(|p| p.engine.speed_rpm),
        Some(4200.0)
    );
    h.get_by_label("Reset").click();
    h.run_steps(3);
    assert_eq!(
        h.state().editor.params().map(|p| p.engine.speed_rpm),
        Some(3500.0)
    );
    // A preset that does not parse changes nothing and says where.
    let err = h
        .state_mut()
        .editor
        .load_text(
            "broken.toml",
            "[engine]\nbore_mm = \"wide\"\n",
            "presets".into(),
        )
        .expect_err("a string bore is rejected");
    assert!(err.contains("broken.toml:2"), "{err}");
    assert_eq!(
        h.state().editor.params().map(|p| p.engine.speed_rpm),
        Some(3500.0)
    );
}

#[test]
fn run_play_keep_and_export() {
    let mut h = window(coarse_app());
    h.run_steps(2);
    h.get_by_label("Run").click();
    h.step();
    assert!(h.state().runner.is_running());
    wait_for_run(&mut h);
    let n = h.state().result.as_ref().map(|r| r.result.frames.len());
    assert_eq!(n, Some(180), "720° in 4° steps");
    assert!(
        h.state().status.text.starts_with("done in"),
        "{}",
        h.state().status.text
    );
    let fields = h
        .state()
        .result
        .as_ref()
        .map_or(0, |r| r.result.fields.len());
    assert_eq!(fields, 180, "every step keeps its fields for the animation");

    // A second run keeps the first result on screen until it is done.
    h.get_by_label("Run").click();
    h.step();
    assert!(h.state().result.is_some());
    wait_for_run(&mut h);

    // Play the timeline.
    let before = h.state().timeline.angle_deg;
    h.get_by_label("Play").click();
    h.run_steps(20);
    let after = h.state().timeline.angle_deg;
    assert!(
        after != before,
        "the timeline advanced ({before} → {after})"
    );
    h.get_by_label("Pause").click();
    h.run_steps(2);
    assert!(!h.state().timeline.playing);

    // Every view draws from the result.
    for tab in ["Ring & film", "Modes", "Cycle plots"] {
        h.get_by_label(tab).click();
        h.run_steps(3);
    }

    // Keep the run.
    h.get_by_label("Compare").click();
    h.run_steps(2);
    h.get_by_role_and_label(Role::TextInput, "Name")
        .set_text_value_accesskit("coarse 2000 rpm");
    h.run_steps(1);
    h.get_by_label("Keep run").click();
    h.run_steps(2);
    assert_eq!(h.state().compare.kept.len(), 1);
    assert_eq!(h.state().compare.kept[0].name, "coarse 2000 rpm");

    // Export into a temporary directory.
    let dir = tempfile::tempdir().expect("tempdir");
    h.state_mut().export.dir = dir.path().display().to_string();
    h.state_mut().timeline.angle_deg = 0.0;
    h.get_by_label("Export").click();
    h.run_steps(2);
    h.state_mut().export.width = 640;
    h.state_mut().export.height = 300;
    for b in [
        "film PNG",
        "Cycle CSV",
        "Summary JSON",
        "Fields CSV",
        "Compare CSV",
        "film SVG",
    ] {
        h.get_by_label(b).click();
        h.run_steps(2);
        assert!(!h.state().status.error, "{b}: {}", h.state().status.text);
    }
    let read = |name: &str| std::fs::read_to_string(dir.path().join(name)).unwrap_or_default();
    assert!(read("cycle.csv").starts_with("crank_deg,time_s,"));
    assert_eq!(read("cycle.csv").lines().count(), 181);
    assert!(read("summary.json").contains("\"mean_power_friction_W\""));
    assert!(read("fields_at_0deg.csv").starts_with("crank_deg,theta_deg,x_mm,h_um,p_MPa,cavitated"));
    // The default preset's flexible ring: 41 face nodes at each of its 37
    // stations (36 intervals, both ends of the gap).
    assert_eq!(read("fields_at_0deg.csv").lines().count(), 1 + 41 * 37);
    assert!(read("compare.csv").contains("coarse 2000 rpm"));
    let png = std::fs::read(dir.path().join("film.png")).unwrap_or_default();
    assert!(png.starts_with(b"\x89PNG"), "film.png is a PNG");
    let dim = |o: usize| u32::from_be_bytes([png[o], png[o + 1], png[o + 2], png[o + 3]]);
    assert_eq!((dim(16), dim(20)), (640, 300), "at the chosen size");
    let svg = read("film.svg");
    assert!(
        svg.starts_with("<svg") && svg.contains("h_min (µm)") && svg.contains("crank angle φ (°)")
    );
    assert!(svg.contains("compression") && svg.contains("mixed 1 &lt; λ &lt; 3"));
}

#[test]
fn cancel_stops_the_run_and_keeps_the_last_result() {
    let mut app = coarse_app();
    app.editor.set_text("numerics.crank_step_deg", "0.25");
    app.editor.set_text("numerics.nodes_x", "81");
    let mut h = window(app);
    h.run_steps(2);
    h.get_by_label("Run").click();
    h.step();
    assert!(h.state().runner.is_running());
    h.get_by_label("Cancel").click();
    h.run_steps(2);
    assert!(!h.state().runner.is_running());
    assert!(h.state().result.is_none());
    assert_eq!(h.state().status.text, "cancelled");
}

#[test]
fn a_failed_write_says_why() {
    let mut app = gui_common::app_with_result();
    let dir = tempfile::tempdir().expect("tempdir");
    let file = dir.path().join("not_a_dir");
    std::fs::write(&file, "x").expect("write");
    app.export.dir = file.join("sub").display().to_string();
    app.tab = Tab::Export;
    let mut h = window(app);
    h.run_steps(2);
    h.get_by_label("Cycle CSV").click();
    h.run_steps(2);
    assert!(h.state().status.error);
    assert!(
        h.state().status.text.starts_with("cannot create"),
        "{}",
        h.state().status.text
    );
}

#[test]
fn state_persists_between_launches() {
    let mut app = gui_common::app_with_result();
    app.editor.set_text("engine.speed_rpm", "2500");
    assert!(app.keep_current("kept a"));
    app.tab = Tab::Compare;
    app.exaggeration = 5000.0;
    let saved = serde_json::to_string(&app.to_save()).expect("serialises");
    let back: ringlab::app::state::AppSave = serde_json::from_str(&saved).expect("deserialises");
    let app2 = ExplorerApp::from_save(back);
    assert_eq!(
        app2.editor.params().map(|p| p.engine.speed_rpm),
        Some(2500.0)
    );
    assert_eq!(app2.editor.params().map(|p| p.numerics.nodes_x), Some(41));
    assert_eq!(app2.compare.kept.len(), 1);
    assert_eq!(app2.compare.kept[0].name, "kept a");
    assert_eq!(app2.tab, Tab::Compare);
    assert_eq!(app2.exaggeration, 5000.0);
    // Old or partial saves load with defaults (serde(default)).
    let partial: ringlab::app::state::AppSave =
        serde_json::from_str("{\"auto_run\": true}").expect("partial");
    let app3 = ExplorerApp::from_save(partial);
    assert!(app3.auto_run);
    assert!(app3.editor.params().is_some());
}

#[test]
fn importing_a_pressure_trace_switches_to_it() {
    let mut app = coarse_app();
    let mut csv = String::from("crank_deg,pressure_bar\n");
    for i in 0..72 {
        let a = -360.0 + 10.0 * i as f64;
        let p = 1.0 + 20.0 * (-(a / 40.0) * (a / 40.0)).exp();
        csv.push_str(&format!("{a},{p}\n"));
    }
    app.import_pressure("trace.csv", csv);
    assert!(!app.status.error, "{}", app.status.text);
    let p = app.editor.params().expect("valid with the trace");
    assert!((p.chamber_pressure.at(0.0) - 21e5).abs() < 1e3);
    app.import_pressure("bad.csv", "crank_deg,pressure_bar\n0,1\n-5,1\n".into());
    assert!(app.status.error);
    assert!(
        app.editor.params().is_none(),
        "a bad trace is marked and not run"
    );
}

#[test]
fn a_sweep_runs_each_value_on_the_runner_thread() {
    let mut app = coarse_app();
    app.compare.sweep.key = "engine.speed_rpm".into();
    app.compare.sweep.values_text = "1500, 3000".into();
    app.tab = Tab::Compare;
    let mut h = window(app);
    h.run_steps(2);
    h.get_by_label("Run sweep").click();
    h.step();
    assert!(h.state().runner.is_running());
    wait_for_run(&mut h);
    let pts: Vec<(f64, f64)> = h
        .state()
        .compare
        .sweep
        .points
        .iter()
        .map(|(v, s)| (*v, s.speed_rpm))
        .collect();
    assert_eq!(pts, vec![(1500.0, 1500.0), (3000.0, 3000.0)]);
    assert!(
        h.state().status.text.starts_with("sweep done"),
        "{}",
        h.state().status.text
    );
    // A bad value in the list is refused before anything runs.
    h.state_mut().compare.sweep.values_text = "1500, 50".into();
    h.get_by_label("Run sweep").click();
    h.run_steps(2);
    assert!(!h.state().runner.is_running());
    let err = h.state().compare.sweep.error.clone().unwrap_or_default();
    assert!(err.contains("engine.speed_rpm = 50"), "{err}");
}

#[test]
fn auto_rerun_starts_after_a_pause_in_editing() {
    let mut h = window(coarse_app());
    h.run_steps(2);
    h.state_mut().auto_run = true;
    h.get_by_role_and_label(Role::TextInput, "Speed")
        .set_text_value_accesskit("2500");
    h.step();
    assert!(!h.state().runner.is_running(), "debounced: not at once");
    let mut started = false;
    for _ in 0..120 {
        h.step();
        if h.state().runner.is_running() || h.state().result.is_some() {
            started = true;
            break;
        }
    }
    assert!(started, "auto re-run started after the pause");
    wait_for_run(&mut h);
    assert_eq!(
        h.state().result.as_ref().map(|r| r.params.engine.speed_rpm),
        Some(2500.0)
    );
}

#[test]
fn plots_hide_what_a_model_does_not_compute() {
    use ringlab::figures::cycle_spec::{cycle_specs, Source};
    use ringlab::model::Frame;
    let frames: Vec<Frame> = (0..8)
        .map(|i| {
            let mut f = Frame::empty(-360.0 + 90.0 * i as f64);
            f.h_min_m = 1e-6;
            f.p_chamber_pa = 1e5;
            f
        })
        .collect();
    fn src(frames: &Vec<Frame>) -> Source<'_> {
        Source {
            name: "",
            table: frames,
            dashed: false,
            color: None,
        }
    }
    let ids = |specs: &[ringlab::figures::cycle_spec::PlotSpec]| -> Vec<&str> {
        specs
            .iter()
            .filter(|s| !s.series.is_empty())
            .map(|s| s.id)
            .collect()
    };
    let rigid = cycle_specs(&[src(&frames)], 0.4);
    assert_eq!(ids(&rigid), vec!["film", "pressure"], "NaN columns hidden");
    assert_eq!(rigid[0].bands.len(), 2, "λ = 1 and λ = 3 bands");
    assert_eq!(
        (rigid[0].bands[0].hi, rigid[0].bands[1].hi),
        (0.4, 1.2000000000000002)
    );
    let mut gas = frames.clone();
    for f in &mut gas {
        f.p_behind_ring_pa = 2e5;
        f.power_gas_w = 3.0;
        f.ring_strain_energy_j = 1e-4;
    }
    let bb = cycle_specs(&[src(&gas)], 0.4);
    assert_eq!(ids(&bb), vec!["film", "pressure", "blowby", "strain"]);
    let p = bb
        .iter()
        .find(|s| s.id == "pressure")
        .map(|s| s.title.as_str());
    assert_eq!(p, Some("Gas pressures"));
}

/// The panel is built from the key registry: every key has its field,
/// under its label, once all sections are open (the registry itself is
/// checked against the schema and the validation in key_registry.rs).
#[test]
fn every_registry_key_has_a_field_in_the_panel() {
    use ringlab::preset::keys;
    let mut h = window(coarse_app());
    h.run_steps(2);
    // One section open at a time (the panel scrolls; fields out of view
    // are not in the tree).
    for title in ["Engine", "Ring", "Model"] {
        h.get_by_label(title).click();
        h.run_steps(2);
    }
    let mut missing = Vec::new();
    for (section, title) in keys::SECTIONS {
        h.get_by_label(title).click();
        h.run_steps(2);
        missing.extend(
            keys::KEYS
                .iter()
                .filter(|k| k.section == *section)
                .filter(|k| h.query_all_by_label(k.label).count() == 0)
                .map(|k| format!("{} ({})", k.path(), k.label)),
        );
        h.get_by_label(title).click();
        h.run_steps(2);
    }
    assert!(missing.is_empty(), "no field for {missing:?}");
}

/// The cycle plots are built once per result (not every frame) and
/// rebuilt when what they show changes.
#[test]
fn plot_specs_are_cached_per_result() {
    let mut h = window(coarse_app());
    h.run_steps(2);
    h.get_by_label("Run").click();
    h.run_steps(1);
    wait_for_run(&mut h);
    let a = h.state().plot_specs();
    h.run_steps(3);
    let b = h.state().plot_specs();
    assert!(
        std::sync::Arc::ptr_eq(&a, &b),
        "the same result: the same specs"
    );
    assert!(a.iter().any(|s| !s.series.is_empty()));
    h.get_by_label("Run").click();
    h.run_steps(1);
    wait_for_run(&mut h);
    let c = h.state().plot_specs();
    assert!(!std::sync::Arc::ptr_eq(&a, &c), "a new result: new specs");
}
