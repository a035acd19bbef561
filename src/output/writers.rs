//! Text writers for the cycle table (CSV), the fields (long-format CSV) and
//! the summary (JSON), and an atomic file write (temporary file + rename).

use super::columns::columns_for;
use crate::model::{CycleResult, ModelKind, Summary};
use std::fmt::Write as _;
use std::io::Write as _;
use std::path::Path;

/// The cycle table as CSV text, one row per crank step.
pub fn cycle_csv(result: &CycleResult, model: ModelKind) -> String {
    let cols: Vec<_> = columns_for(model, &result.frames).collect();
    let mut s = String::with_capacity(result.frames.len() * cols.len() * 12);
    let header: Vec<&str> = cols.iter().map(|c| c.name).collect();
    s.push_str(&header.join(","));
    s.push('\n');
    for f in &result.frames {
        for (i, c) in cols.iter().enumerate() {
            if i > 0 {
                s.push(',');
            }
            let v = (c.get)(f);
            if v.is_finite() {
                let _ = write!(s, "{v:.6e}");
            } else {
                s.push_str("nan");
            }
        }
        s.push('\n');
    }
    s
}

/// The captured fields as long-format CSV:
/// `crank_deg, theta_deg, x_mm, h_um, p_MPa, cavitated`.
pub fn fields_csv(result: &CycleResult) -> String {
    let mut s = String::from("crank_deg,theta_deg,x_mm,h_um,p_MPa,cavitated\n");
    let nx = result.nodes_x_m.len();
    for fr in &result.fields {
        for (j, th) in result.stations_theta_rad.iter().enumerate() {
            for (i, x) in result.nodes_x_m.iter().enumerate() {
                let k = j * nx + i;
                if k >= fr.h_m.len() {
                    continue;
                }
                let _ = writeln!(
                    s,
                    "{:.3},{:.3},{:.6},{:.6e},{:.6e},{}",
                    fr.crank_deg,
                    th.to_degrees(),
                    x * 1e3,
                    fr.h_m[k] as f64 * 1e6,
                    fr.p_pa[k] as f64 / 1e6,
                    u8::from(fr.cavitated[k])
                );
            }
        }
    }
    s
}

/// The summary as pretty JSON (non-finite values become `null`).
pub fn summary_json(summary: &Summary) -> String {
    serde_json::to_string_pretty(summary).unwrap_or_else(|e| format!("{{\"error\": \"{e}\"}}"))
}

/// Writes `contents` to `path` atomically: a temporary file beside it, then
/// a rename, so a reader never sees a half-written file.
pub fn write_atomic(path: &Path, contents: &[u8]) -> std::io::Result<()> {
    let dir = path
        .parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().to_string())
        .unwrap_or_default();
    let tmp = dir.join(format!(".{name}.tmp{}", std::process::id()));
    let res = (|| {
        let mut f = std::fs::File::create(&tmp)?;
        f.write_all(contents)?;
        f.sync_all()?;
        std::fs::rename(&tmp, path)
    })();
    if res.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    res
}
