//! `lubricant.oil_supply_csv`: the oil film on the liner along the stroke,
//! validated into a [`SupplyProfile`].

use super::checker::{read_data, FileReader};
use super::error::PresetError;
use super::keys;
use super::load::LoadedPreset;
use crate::model::params::SupplyProfile;

/// Largest oil film of a profile (µm), as `lubricant.oil_supply_um`.
const MAX_SUPPLY_UM: f64 = 1000.0;

/// Reads and checks the profile file `rel` (columns `z_mm, h_oil_um`): z
/// strictly increasing from the ring's TDC position (within 2 % of the
/// stroke) to its BDC position, h_oil in [0, 1000] µm.
pub(super) fn oil_supply_profile(
    lp: &LoadedPreset,
    reader: FileReader<'_>,
    rel: &str,
    stroke_mm: f64,
) -> Result<SupplyProfile, PresetError> {
    let (shown, t) = read_data(lp, reader, &keys::LUBRICANT_OIL_SUPPLY_CSV, rel)?;
    let at = |line: usize, message: String| PresetError::DataFile {
        path: shown.clone(),
        line,
        message,
        key: Some(keys::LUBRICANT_OIL_SUPPLY_CSV.path()),
    };
    if t.headers[0] != "z_mm" || t.headers[1] != "h_oil_um" {
        return Err(at(
            t.header_line,
            format!(
                "header must be 'z_mm, h_oil_um', found '{}, {}'",
                t.headers[0], t.headers[1]
            ),
        ));
    }
    for i in 0..t.a.len() {
        if i > 0 && t.a[i] <= t.a[i - 1] {
            return Err(at(t.lines[i], "z_mm must increase strictly".into()));
        }
        if !(0.0..=MAX_SUPPLY_UM).contains(&t.b[i]) {
            return Err(at(
                t.lines[i],
                format!(
                    "h_oil_um = {} is outside the allowed range [0, {MAX_SUPPLY_UM}] µm",
                    t.b[i]
                ),
            ));
        }
    }
    let tol = 0.02 * stroke_mm;
    let (first, last) = (t.a[0], t.a[t.a.len() - 1]);
    if first > tol || last < stroke_mm - tol {
        return Err(at(
            t.lines[0],
            format!(
                "the profile covers z = {first} … {last} mm: it must span the stroke, 0 … {stroke_mm} mm"
            ),
        ));
    }
    Ok(SupplyProfile {
        z_m: t.a.iter().map(|z| z * 1e-3).collect(),
        h_m: t.b.iter().map(|h| h * 1e-6).collect(),
    })
}
