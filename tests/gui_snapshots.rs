//! Image snapshots of the main views on one small fixed result (the
//! default preset at 4° steps and 41 face nodes), rendered by wgpu on the
//! software GL backend (`WGPU_BACKEND=gl`). Images: tests/snapshots/;
//! `UPDATE_SNAPSHOTS=1 cargo test --release --test gui_snapshots` rewrites
//! the failing ones after a deliberate change.

#![cfg(feature = "gui")]

mod gui_common;

use egui_kittest::{Harness, SnapshotResults};
use gui_common::app_with_result;
use ringlab::app::ExplorerApp;

fn view(
    app: ExplorerApp,
    size: [f32; 2],
    f: impl FnMut(&mut egui::Ui, &mut ExplorerApp) + 'static,
) -> Harness<'static, ExplorerApp> {
    let mut f = f;
    Harness::builder()
        .with_size(size)
        .build_ui_state(move |ui, app: &mut ExplorerApp| f(ui, app), app)
}

#[test]
fn main_views() {
    let mut results = SnapshotResults::new();
    let mut app = app_with_result();
    app.timeline.angle_deg = 8.0;
    assert!(app.keep_current("kept"));
    if let Some(k) = app.compare.kept.first_mut() {
        k.visible = false;
    }

    let mut h = window_of(app);
    h.run_steps(3);
    results.add(h.try_snapshot("main_window"));
    let app = h.into_state();

    let mut h = view(app, [900.0, 720.0], |ui, app| {
        egui::CentralPanel::default().show(ui, |ui| app.cycle_tab(ui));
    });
    h.run_steps(3);
    results.add(h.try_snapshot("cycle_plots"));
    let app = h.into_state();

    let mut h = view(app, [1000.0, 700.0], |ui, app| {
        egui::CentralPanel::default().show(ui, |ui| app.ring_film_tab(ui));
    });
    h.run_steps(3);
    results.add(h.try_snapshot("ring_and_film"));
    let app = h.into_state();

    let mut h = view(app, [380.0, 1100.0], |ui, app| {
        egui::CentralPanel::default().show(ui, |ui| app.editor.ui(ui));
    });
    h.run_steps(3);
    results.add(h.try_snapshot("parameters"));
    let mut app = h.into_state();

    app.tab = ringlab::app::Tab::Modes;
    app.modes_view.animate = false;
    let mut h = view(app, [900.0, 520.0], |ui, app| {
        egui::CentralPanel::default().show(ui, |ui| {
            let data = app
                .editor
                .params()
                .map(ringlab::app::views::modes::compute_modes);
            app.modes_view.ui(ui, data.as_ref(), 0.0);
        });
    });
    h.run_steps(3);
    results.add(h.try_snapshot("modes"));
    let mut app = h.into_state();

    app.editor.set_text("engine.speed_rpm", "not a number");
    let mut h = view(app, [380.0, 420.0], |ui, app| {
        egui::CentralPanel::default().show(ui, |ui| app.editor.ui(ui));
    });
    h.run_steps(3);
    results.add(h.try_snapshot("bad_value"));
}

fn window_of(app: ExplorerApp) -> Harness<'static, ExplorerApp> {
    gui_common::window(app)
}

/// The README's screenshots (`assets/screenshot.png`, the cycle plots, and
/// `assets/screenshot_ring_film.png`, the Ring & film tab): the whole
/// window on the default preset at its own resolution (1° steps, 81 face
/// nodes), solved to the end (about 10 s). A generator rather than a check:
/// `UPDATE_SNAPSHOTS=1 WGPU_BACKEND=gl cargo test --release --test
/// gui_snapshots -- --ignored readme_screenshot` rewrites it.
#[test]
#[ignore = "regenerates the README screenshot (UPDATE_SNAPSHOTS=1)"]
fn readme_screenshot() {
    use ringlab::model::CycleStepper;
    let mut app = ExplorerApp::default();
    let params = app.editor.params().cloned().expect("valid default preset");
    let mut st = CycleStepper::new(params.clone()).expect("stepper");
    st.set_field_capture(ringlab::model::FieldCapture::All);
    let result = st
        .run_to_end(&std::sync::atomic::AtomicBool::new(false), |_| {})
        .expect("the default preset runs");
    app.set_result(params, result);
    app.timeline.angle_deg = 8.0;
    let mut h = window_of(app);
    h.run_steps(3);
    let opts = egui_kittest::SnapshotOptions::new().output_path("assets");
    h.snapshot_options("screenshot", &opts);
    h.state_mut().tab = ringlab::app::Tab::RingFilm;
    h.run_steps(3);
    h.snapshot_options("screenshot_ring_film", &opts);
}
