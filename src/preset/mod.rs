//! Preset files: the TOML schema (units in the key names), loading with
//! `--set` overrides, and validation into SI [`crate::model::Params`].

mod bore_input;
mod checker;
pub mod data_file;
pub mod error;
pub mod keys;
pub mod load;
pub mod locate;
mod oil_supply_input;
pub mod schema;
pub mod validate;

pub use error::PresetError;
pub use load::{apply_override, load_preset, parse_preset, to_toml, LoadedPreset};
pub use schema::PresetFile;
pub use validate::{to_params, to_params_with};
