//! Shared set-up of the GUI tests: the default preset made coarse
//! (4° steps, 41 face nodes) so a run takes a fraction of a second.

#![allow(dead_code)]

use egui_kittest::Harness;
use ringlab::app::ExplorerApp;
use ringlab::model::{CycleStepper, FieldCapture};

/// The explorer on the default preset with coarse numerics.
pub fn coarse_app() -> ExplorerApp {
    let mut app = ExplorerApp::default();
    app.editor.set_text("numerics.crank_step_deg", "4");
    app.editor.set_text("numerics.nodes_x", "41");
    assert!(app.editor.params().is_some(), "{:?}", app.editor.problem());
    app
}

/// The coarse app with a result already solved (fields of every step).
pub fn app_with_result() -> ExplorerApp {
    let mut app = coarse_app();
    let params = app.editor.params().cloned().expect("valid coarse preset");
    let mut st = CycleStepper::new(params.clone()).expect("stepper");
    st.set_field_capture(FieldCapture::All);
    let result = st
        .run_to_end(&std::sync::atomic::AtomicBool::new(false), |_| {})
        .expect("coarse run");
    app.set_result(params, result);
    app
}

/// A harness over the whole window.
pub fn window(app: ExplorerApp) -> Harness<'static, ExplorerApp> {
    Harness::builder()
        .with_size([1280.0, 800.0])
        .build_ui_state(|ui, app: &mut ExplorerApp| app.show(ui), app)
}

/// Steps the harness until the runner is idle (at most ~60 s).
pub fn wait_for_run(h: &mut Harness<'_, ExplorerApp>) {
    for _ in 0..6000 {
        h.step();
        if !h.state().runner.is_running() {
            h.step();
            return;
        }
        std::thread::sleep(std::time::Duration::from_millis(10));
    }
    panic!("the run did not finish in time");
}
