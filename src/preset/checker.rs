//! The range checks every preset key goes through, the data-file reader,
//! and the message of a failed check: the file, line (or `--set`), key,
//! value and allowed range.

use super::error::PresetError;
use super::load::LoadedPreset;
use super::locate::line_of;

/// Reads a data file named by a preset; the GUI and web builds supply
/// their own (embedded files, files dropped on the window).
pub type FileReader<'a> = &'a dyn Fn(&std::path::Path) -> Result<String, String>;

/// Reads from the file system.
pub fn read_fs(path: &std::path::Path) -> Result<String, String> {
    std::fs::read_to_string(path).map_err(|e| e.to_string())
}

/// A bound for a message: 10 significant figures, trailing zeros dropped.
pub(crate) fn num(v: f64) -> String {
    if v == 0.0 || !v.is_finite() {
        return format!("{v}");
    }
    let digits = (9 - v.abs().log10().floor() as i32).max(0) as usize;
    let s = format!("{v:.digits$}");
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    }
}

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

    /// lo < v ≤ hi (open below) or lo ≤ v ≤ hi (closed), finite. Bounds are
    /// printed to 10 significant figures (no binary round-off noise).
    pub(crate) fn range(
        &self,
        key: &str,
        v: f64,
        lo: f64,
        hi: f64,
        open_lo: bool,
        unit: &str,
    ) -> Result<f64, PresetError> {
        let ok_lo = if open_lo { v > lo } else { v >= lo };
        if v.is_finite() && ok_lo && v <= hi {
            Ok(v)
        } else {
            let b = if open_lo { "(" } else { "[" };
            Err(self.fail(
                key,
                v,
                format!("{b}{}, {}] {unit}", num(lo), num(hi))
                    .trim_end()
                    .to_string(),
            ))
        }
    }

    pub(crate) fn int_range(
        &self,
        key: &str,
        v: i64,
        lo: i64,
        hi: i64,
    ) -> Result<usize, PresetError> {
        if (lo..=hi).contains(&v) {
            Ok(v as usize)
        } else {
            Err(self.fail(key, v, format!("integers {lo} … {hi}")))
        }
    }

    pub(crate) fn choice<'s>(
        &self,
        key: &str,
        v: &str,
        allowed: &[&'s str],
    ) -> Result<&'s str, PresetError> {
        allowed.iter().find(|a| **a == v).copied().ok_or_else(|| {
            self.fail(
                key,
                format!("\"{v}\""),
                format!("one of {}", allowed.join(", ")),
            )
        })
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
    })?;
    Ok((shown, text))
}
