//! The explorer (feature `gui`): an eframe app over the cycle stepper, on
//! the desktop and, built for wasm32, in the browser
//! (`platform::web`, wasm32 only). Data flows one way: the parameter panel builds
//! validated [`crate::model::Params`], the runner drives the stepper
//! ([`run`](crate::app::run)) on a background thread (on the web: in ~10 ms slices per
//! frame) and streams frames back, and the [`views`](crate::app::views) only read the results
//! they are given (no view calls the solver). [`platform`](crate::app::platform) opens and writes
//! files (native dialogs, or the browser's pick and download) and holds the
//! embedded presets; [`state`](crate::app::state) holds the app and its layout.
//!
//! Grouped by role: [`run`](crate::app::run) (job protocol, runner, results, status),
//! [`views`](crate::app::views) (one file per view), [`platform`](crate::app::platform) (files, presets, web) and
//! [`state`](crate::app::state) (the app).

pub mod platform;
pub mod run;
pub mod state;
pub mod views;

pub use run::run_result::RunResult;
pub use state::{ExplorerApp, Tab};

/// Opens the explorer window on the default preset (or the saved state).
#[cfg(not(target_arch = "wasm32"))]
pub fn run_native() -> eframe::Result<()> {
    let options = eframe::NativeOptions {
        viewport: egui::ViewportBuilder::default()
            .with_title("ringlab explorer")
            .with_inner_size([1280.0, 800.0])
            .with_min_inner_size([800.0, 500.0])
            .with_drag_and_drop(true),
        ..Default::default()
    };
    eframe::run_native(
        "ringlab",
        options,
        Box::new(|cc| Ok(Box::new(ExplorerApp::from_storage(cc.storage).with_3d(cc)))),
    )
}
