//! Two-column numeric data files (pressure traces, face profiles): CSV with
//! a header naming each column and its unit, `#` comments allowed.

use super::error::PresetError;

/// A parsed two-column table with the unit suffixes of its header.
#[derive(Debug, Clone, PartialEq)]
pub struct Table2 {
    /// Header names (e.g. `crank_deg`, `pressure_bar`).
    pub headers: [String; 2],
    /// First column.
    pub a: Vec<f64>,
    /// Second column.
    pub b: Vec<f64>,
    /// The file's line number (from 1) of the header.
    pub header_line: usize,
    /// The file's line number of each data row.
    pub lines: Vec<usize>,
}

/// Reads a two-column CSV file.
pub fn read_table2(path: &str) -> Result<Table2, PresetError> {
    let text = std::fs::read_to_string(path).map_err(|e| PresetError::Io {
        path: path.to_string(),
        reason: e.to_string(),
        key: None,
    })?;
    parse_table2(path, &text)
}

/// Parses two-column CSV text; `path` is used in messages only.
pub fn parse_table2(path: &str, text: &str) -> Result<Table2, PresetError> {
    let err = |line: usize, message: String| PresetError::DataFile {
        path: path.to_string(),
        line,
        message,
        key: None,
    };
    let mut headers: Option<[String; 2]> = None;
    let mut a = Vec::new();
    let mut b = Vec::new();
    let mut lines = Vec::new();
    let mut header_line = 1;
    for (i, raw) in text.lines().enumerate() {
        let line_no = i + 1;
        let line = raw.split('#').next().unwrap_or("").trim();
        if line.is_empty() {
            continue;
        }
        let cells: Vec<&str> = line.split([',', ';', '\t']).map(str::trim).collect();
        if cells.len() != 2 {
            return Err(err(
                line_no,
                format!("expected 2 columns, found {}", cells.len()),
            ));
        }
        if headers.is_none() {
            headers = Some([cells[0].to_string(), cells[1].to_string()]);
            header_line = line_no;
            continue;
        }
        let parse = |s: &str, col: usize| -> Result<f64, PresetError> {
            match s.parse::<f64>() {
                Ok(v) if v.is_finite() => Ok(v),
                _ => Err(err(
                    line_no,
                    format!("column {col}: '{s}' is not a finite number"),
                )),
            }
        };
        a.push(parse(cells[0], 1)?);
        b.push(parse(cells[1], 2)?);
        lines.push(line_no);
    }
    let headers =
        headers.ok_or_else(|| err(1, "empty file: expected a header line and data".into()))?;
    if a.len() < 2 {
        return Err(err(
            text.lines().count().max(1),
            "need at least 2 data rows".into(),
        ));
    }
    Ok(Table2 {
        headers,
        a,
        b,
        header_line,
        lines,
    })
}
