//! The explorer (feature `gui`): an eframe app over the cycle stepper, on
//! the desktop and, built for wasm32, in the browser ([`web`]). Data flows
//! one way: the parameter panel builds validated
//! [`crate::model::Params`], the [`runner`] drives the stepper ([`job`]) on
//! a background thread (on the web: in ~10 ms slices per frame) and streams
//! frames back, and the views only read the results they are given (no view
//! calls the solver). [`files`] opens and writes files (native dialogs, or
//! the browser's pick and download); [`status`] is the app's state as JSON.
//!
//! One file per view: [`params_panel`], [`runner`], [`cycle_plots`],
//! [`timeline`], [`schematic`], [`polar`], [`fields`], [`modes`],
//! [`compare`], [`export`], [`ring3d`] (the 3D ring, wgpu),
//! [`conform_plot`] (the ring's static fit to the bore); [`state`] holds
//! the app and its layout.

pub mod colormap;
pub mod compare;
pub mod conform_plot;
pub mod cycle_plots;
#[cfg(not(target_arch = "wasm32"))]
pub mod dialogs;
pub mod export;
pub mod fields;
pub mod files;
pub mod job;
pub mod modes;
pub mod params_panel;
pub mod polar;
pub mod presets;
pub mod ring3d;
pub mod run_result;
pub mod runner;
pub mod schematic;
pub mod state;
pub mod status;
pub mod timeline;
#[cfg(target_arch = "wasm32")]
pub mod web;

pub use run_result::RunResult;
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
