//! Preset sources: the files in `presets/` next to the working directory,
//! with the shipped presets embedded as a fallback (so the app works from
//! any directory, and in the browser, where there is no file system), and
//! a reader for data files named by a preset (files imported or dropped in
//! the app first, then embedded ones, then disk).

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// The default preset's name.
pub const DEFAULT_PRESET: &str = "crf450r_motored_distorted.toml";

/// Presets compiled into the binary (all of `presets/`; the web build has
/// no other): (file name, text), the default first.
pub const EMBEDDED: &[(&str, &str)] = &[
    (
        "crf450r_motored_distorted.toml",
        include_str!("../../../presets/crf450r_motored_distorted.toml"),
    ),
    (
        "crf450r_motored.toml",
        include_str!("../../../presets/crf450r_motored.toml"),
    ),
    (
        "crf450r_fired_3000.toml",
        include_str!("../../../presets/crf450r_fired_3000.toml"),
    ),
    (
        "crf450r_fired_3000_distorted.toml",
        include_str!("../../../presets/crf450r_fired_3000_distorted.toml"),
    ),
    (
        "crf450r_fired_4000.toml",
        include_str!("../../../presets/crf450r_fired_4000.toml"),
    ),
    (
        "crf450r_fired_4000_distorted.toml",
        include_str!("../../../presets/crf450r_fired_4000_distorted.toml"),
    ),
    (
        "crf450r_fired_5000.toml",
        include_str!("../../../presets/crf450r_fired_5000.toml"),
    ),
    (
        "crf450r_fired_5000_distorted.toml",
        include_str!("../../../presets/crf450r_fired_5000_distorted.toml"),
    ),
    (
        "crf450r_fired_6000.toml",
        include_str!("../../../presets/crf450r_fired_6000.toml"),
    ),
    (
        "crf450r_fired_6000_distorted.toml",
        include_str!("../../../presets/crf450r_fired_6000_distorted.toml"),
    ),
];

/// One preset the picker offers.
#[derive(Debug, Clone, PartialEq)]
pub struct PresetEntry {
    /// File name shown in the picker.
    pub name: String,
    /// Where it was found (None: embedded).
    pub path: Option<PathBuf>,
    /// The TOML text.
    pub text: String,
}

impl PresetEntry {
    /// The directory relative data files start from.
    pub fn base_dir(&self) -> PathBuf {
        match &self.path {
            Some(p) => p.parent().map(Path::to_path_buf).unwrap_or_default(),
            None => PathBuf::from("presets"),
        }
    }

    /// The label used in messages.
    pub fn label(&self) -> String {
        match &self.path {
            Some(p) => p.display().to_string(),
            None => format!("embedded:{}", self.name),
        }
    }
}

/// presets/*.toml on disk (sorted), then embedded ones not found on disk.
pub fn list_presets(dir: &Path) -> Vec<PresetEntry> {
    let mut out: Vec<PresetEntry> = Vec::new();
    if let Ok(rd) = std::fs::read_dir(dir) {
        let mut paths: Vec<PathBuf> = rd
            .filter_map(|e| e.ok().map(|e| e.path()))
            .filter(|p| p.extension().is_some_and(|e| e == "toml"))
            .collect();
        paths.sort();
        for p in paths {
            if let Ok(text) = std::fs::read_to_string(&p) {
                let name = p
                    .file_name()
                    .map(|n| n.to_string_lossy().to_string())
                    .unwrap_or_default();
                out.push(PresetEntry {
                    name,
                    path: Some(p),
                    text,
                });
            }
        }
    }
    for (name, text) in EMBEDDED {
        if !out.iter().any(|e| e.name == *name) {
            out.push(PresetEntry {
                name: (*name).to_string(),
                path: None,
                text: (*text).to_string(),
            });
        }
    }
    out
}

/// The embedded default preset.
pub fn default_entry() -> PresetEntry {
    PresetEntry {
        name: DEFAULT_PRESET.to_string(),
        path: None,
        text: EMBEDDED[0].1.to_string(),
    }
}

/// Reads a data file: imported/dropped files first, then the disk (none on
/// the web).
pub fn read_data_file(imported: &BTreeMap<String, String>, path: &Path) -> Result<String, String> {
    let key = path.display().to_string();
    if let Some(t) = imported.get(&key) {
        return Ok(t.clone());
    }
    if let Some(name) = path.file_name().map(|n| n.to_string_lossy().to_string()) {
        if let Some(t) = imported.get(&name) {
            return Ok(t.clone());
        }
    }
    read_disk(path)
}

#[cfg(not(target_arch = "wasm32"))]
fn read_disk(path: &Path) -> Result<String, String> {
    std::fs::read_to_string(path).map_err(|e| e.to_string())
}

#[cfg(target_arch = "wasm32")]
fn read_disk(path: &Path) -> Result<String, String> {
    Err(format!(
        "{}: the browser has no file system (a pressure trace can be \
         imported: Import pressure CSV…)",
        path.display()
    ))
}
