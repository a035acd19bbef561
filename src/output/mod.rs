//! Result writers: CSV of the cycle and the fields, JSON of the summary.

pub mod columns;
pub mod format;
pub mod writers;

pub use columns::{columns_for, Column, COLUMNS};
pub use format::{fixed_trimmed, sig};
pub use writers::{cycle_csv, fields_csv, summary_json, write_atomic};
