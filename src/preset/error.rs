//! Typed preset errors. Each names the file (or the `--set` argument), the
//! line where it can, the key, and the allowed range or form.

use thiserror::Error;

/// A problem with a preset, an override or a file it refers to.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum PresetError {
    /// The file could not be read.
    #[error("{path}: cannot read the file: {reason}")]
    Io {
        path: String,
        reason: String,
        /// The preset key that names the file (None: the preset itself).
        key: Option<String>,
    },
    /// TOML syntax, type or unknown-key error.
    #[error("{path}:{line}:{column}: {message}")]
    Parse {
        path: String,
        line: usize,
        column: usize,
        message: String,
    },
    /// A value out of its allowed range.
    #[error("{location}: {key} = {value} is out of range: allowed {allowed}")]
    OutOfRange {
        location: String,
        key: String,
        value: String,
        allowed: String,
    },
    /// A malformed or unknown `--set key=value`.
    #[error("--set {arg}: {message}")]
    Override { arg: String, message: String },
    /// A data file (pressure trace, profile) with a bad line.
    #[error("{path}:{line}: {message}")]
    DataFile {
        path: String,
        line: usize,
        message: String,
        /// The preset key that names the file (None where the file was
        /// read on its own).
        key: Option<String>,
    },
}
