//! ringlab: piston compression ring tribodynamics.
//!
//! - [`physics`]: the relations of the ring–liner model (no UI dependency);
//! - [`model`]: parameters, ring models and the resumable cycle stepper;
//! - [`preset`]: preset files and their validation;
//! - [`output`]: CSV and JSON writers of results;
//! - `cli`: the command line (native only);
//! - `validation`: the seed's figures and headline numbers (native only).

// Index loops over neighbouring nodes (i−1, i, i+1) are the clearest form
// of the stencils in the numerical kernels.
#![allow(clippy::needless_range_loop)]

pub mod figures;
pub mod model;
pub mod output;
pub mod physics;
pub mod preset;

#[cfg(not(target_arch = "wasm32"))]
pub mod cli;

/// The seed's results reproduced from the shipped presets (native only).
#[cfg(not(target_arch = "wasm32"))]
pub mod validation;

/// The explorer (feature `gui`): desktop, or the web on wasm32.
#[cfg(feature = "gui")]
pub mod app;
