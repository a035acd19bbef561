//! Where the explorer meets its platform: files (native dialogs, or the
//! browser's pick and download: [`files`], [`dialogs`]), the embedded
//! presets and data files ([`presets`]) and the browser start-up (`web`,
//! wasm32 only).

#[cfg(not(target_arch = "wasm32"))]
pub mod dialogs;
pub mod files;
pub mod presets;
#[cfg(target_arch = "wasm32")]
pub mod web;
