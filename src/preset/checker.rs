//! The range checks every preset key goes through, the data-file reader,
//! and the message of a failed check: the file, line (or `--set`), key,
//! value and allowed range.

use super::data_file::{parse_table2, Table2};
use super::error::PresetError;
use super::keys::{Key, Kind};
use super::load::LoadedPreset;
use super::locate::line_of;

/// Reads a data file named by a preset; the GUI and web builds supply
/// their own (embedded files, files dropped on the window).
pub type FileReader<'a> = &'a dyn Fn(&std::path::Path) -> Result<String, String>;

/// Reads from the file system.
pub fn read_fs(path: &std::path::Path) -> Result<String, String> {
    std::fs::read_to_string(path).map_err(|e| e.to_string())
}

pub(crate) use super::keys::num;

pub(crate) struct Checker<'a> {
    pub(crate) lp: &'a LoadedPreset,
}

impl Checker<'_> {
    pub(crate) fn location(&self, key: &str) -> String {
        if self.lp.overridden.iter().any(|k| k == key) {
            return format!("--set {key}");
        }
        let (section, field) = key.split_once('.').unwrap_or(("", key));
        match line_of(&self.lp.source, section, field) {
            Some(line) => format!("{}:{line}", self.lp.path),
            None => format!("{} (default value)", self.lp.path),
        }
    }

    pub(crate) fn fail(
        &self,
        key: &str,
        value: impl std::fmt::Display,
        allowed: impl Into<String>,
    ) -> PresetError {
        PresetError::OutOfRange {
            location: self.location(key),
            key: key.to_string(),
            value: value.to_string(),
            allowed: allowed.into(),
        }
    }

    /// A real value within the key's declared bounds (finite).
    pub(crate) fn real(&self, k: &Key, v: f64) -> Result<f64, PresetError> {
        let (lo, hi) = match k.kind {
            Kind::Real { lo, hi, .. } | Kind::Reals { lo, hi, .. } | Kind::Table { lo, hi, .. } => {
                (lo, hi)
            }
            _ => (f64::NEG_INFINITY, f64::INFINITY),
        };
        self.real_in(k, v, lo, hi)
    }

    /// A real value within `lo`, `hi`: the key's bounds as a cross-key rule
    /// narrows them (lo < v ≤ hi if the key's range is open below, else
    /// lo ≤ v ≤ hi; finite). The message quotes the key's unit and rule.
    pub(crate) fn real_in(&self, k: &Key, v: f64, lo: f64, hi: f64) -> Result<f64, PresetError> {
        let open_lo = matches!(
            k.kind,
            Kind::Real { open_lo: true, .. }
                | Kind::Reals { open_lo: true, .. }
                | Kind::Table { open_lo: true, .. }
        );
        let ok_lo = if open_lo { v > lo } else { v >= lo };
        if v.is_finite() && ok_lo && v <= hi {
            Ok(v)
        } else {
            Err(self.fail(&k.path(), v, k.allowed_real(lo, hi)))
        }
    }

    /// A whole number within the key's bounds.
    pub(crate) fn int(&self, k: &Key, v: i64) -> Result<usize, PresetError> {
        let (lo, hi) = match k.kind {
            Kind::Int { lo, hi } | Kind::Ints { lo, hi } => (lo, hi),
            _ => (0, i64::MAX),
        };
        if (lo..=hi).contains(&v) {
            Ok(v as usize)
        } else {
            Err(self.fail(&k.path(), v, k.allowed()))
        }
    }

    /// One of the key's choices.
    pub(crate) fn choice(&self, k: &Key, v: &str) -> Result<&'static str, PresetError> {
        let allowed = k.choices().unwrap_or(&[]);
        allowed
            .iter()
            .find(|a| **a == v)
            .copied()
            .ok_or_else(|| self.fail(&k.path(), format!("\"{v}\""), k.allowed()))
    }
}

pub(crate) fn read_text(
    lp: &LoadedPreset,
    reader: FileReader<'_>,
    key: &str,
    rel: &str,
) -> Result<(String, String), PresetError> {
    let path = lp.base_dir.join(rel);
    let shown = path.display().to_string();
    let text = reader(&path).map_err(|reason| PresetError::Io {
        path: format!("{shown} (named by {key})"),
        reason,
        key: Some(key.to_string()),
    })?;
    Ok((shown, text))
}

/// Reads the two-column data file `rel` named by `key` (relative to the
/// preset) and parses it; a parse error carries the key.
pub(super) fn read_data(
    lp: &LoadedPreset,
    reader: FileReader<'_>,
    key: &Key,
    rel: &str,
) -> Result<(String, Table2), PresetError> {
    let path = key.path();
    let (shown, text) = read_text(lp, reader, &path, rel)?;
    let t = parse_table2(&shown, &text).map_err(|e| match e {
        PresetError::DataFile {
            path: p,
            line,
            message,
            ..
        } => PresetError::DataFile {
            path: p,
            line,
            message,
            key: Some(path.clone()),
        },
        other => other,
    })?;
    Ok((shown, t))
}
