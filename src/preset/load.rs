//! Reading a preset: TOML text → [`PresetFile`] (syntax, type and
//! unknown-key errors with their line), then `--set key=value` overrides.

use super::error::PresetError;
use super::locate::line_col;
use super::schema::PresetFile;
use serde::Deserialize;

/// A parsed preset with where it came from.
#[derive(Debug, Clone, PartialEq)]
pub struct LoadedPreset {
    /// The file path (or a label such as `embedded:crf450r_motored.toml`).
    pub path: String,
    /// The TOML text as read (for locating keys).
    pub source: String,
    /// The directory that relative data-file paths start from.
    pub base_dir: std::path::PathBuf,
    /// The values after overrides.
    pub file: PresetFile,
    /// The dotted keys set by overrides, in order.
    pub overridden: Vec<String>,
}

/// Reads and parses a preset file, then applies the overrides.
pub fn load_preset(path: &str, overrides: &[String]) -> Result<LoadedPreset, PresetError> {
    let source = std::fs::read_to_string(path).map_err(|e| PresetError::Io {
        path: path.to_string(),
        reason: e.to_string(),
        key: None,
    })?;
    let base_dir = std::path::Path::new(path)
        .parent()
        .map(|p| p.to_path_buf())
        .unwrap_or_default();
    parse_preset(path, &source, base_dir, overrides)
}

/// Parses preset text (`label` names it in messages) and applies overrides.
pub fn parse_preset(
    label: &str,
    source: &str,
    base_dir: std::path::PathBuf,
    overrides: &[String],
) -> Result<LoadedPreset, PresetError> {
    let mut file: PresetFile = toml::from_str(source).map_err(|e| {
        let (line, column) = e.span().map_or((1, 1), |s| line_col(source, s.start));
        PresetError::Parse {
            path: label.to_string(),
            line,
            column,
            message: e.message().trim().to_string(),
        }
    })?;
    let mut overridden = Vec::new();
    for arg in overrides {
        let (key, _) = split_override(arg)?;
        file = apply_override(&file, arg)?;
        overridden.push(key.to_string());
    }
    Ok(LoadedPreset {
        path: label.to_string(),
        source: source.to_string(),
        base_dir,
        file,
        overridden,
    })
}

fn split_override(arg: &str) -> Result<(&str, &str), PresetError> {
    let bad = |m: &str| PresetError::Override {
        arg: arg.to_string(),
        message: m.to_string(),
    };
    let (key, value) = arg
        .split_once('=')
        .ok_or_else(|| bad("expected key=value, e.g. engine.speed_rpm=4000"))?;
    let key = key.trim();
    if key.split('.').count() != 2 || key.split('.').any(str::is_empty) {
        return Err(bad("the key must be section.key, e.g. ring.free_gap_mm"));
    }
    Ok((key, value.trim()))
}

/// Parses an override value as TOML (number, boolean, quoted string); any
/// other text is taken as a plain string.
fn parse_value(text: &str) -> toml::Value {
    toml::from_str::<toml::Table>(&format!("v = {text}"))
        .ok()
        .and_then(|mut t| t.remove("v"))
        .unwrap_or_else(|| toml::Value::String(text.to_string()))
}

/// Applies one `section.key=value` override.
pub fn apply_override(file: &PresetFile, arg: &str) -> Result<PresetFile, PresetError> {
    let (key, value) = split_override(arg)?;
    let bad = |m: String| PresetError::Override {
        arg: arg.to_string(),
        message: m,
    };
    let (section, field) = key
        .split_once('.')
        .ok_or_else(|| bad("missing section".into()))?;
    let mut table = toml::Table::try_from(file).map_err(|e| bad(e.to_string()))?;
    let sections: Vec<String> = table
        .iter()
        .filter(|(_, v)| v.is_table())
        .map(|(k, _)| k.clone())
        .collect();
    let sect = table
        .get_mut(section)
        .and_then(|v| v.as_table_mut())
        .ok_or_else(|| {
            bad(format!(
                "unknown section '{section}' (sections: {})",
                sections.join(", ")
            ))
        })?;
    sect.insert(field.to_string(), parse_value(value));
    PresetFile::deserialize(table).map_err(|e| bad(e.message().trim().to_string()))
}

/// The preset as TOML text (for saving).
pub fn to_toml(file: &PresetFile) -> Result<String, PresetError> {
    toml::to_string_pretty(file).map_err(|e| PresetError::Override {
        arg: "save".into(),
        message: e.to_string(),
    })
}
