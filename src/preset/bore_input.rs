//! The `[liner]` bore-distortion keys, validated into a
//! [`BoreDistortion`]: Fourier orders constant or tabulated along the
//! stroke, radial thermal growth, and a measured map from a CSV file.

use super::checker::{read_text, Checker, FileReader};
use super::error::PresetError;
use super::keys;
use super::load::LoadedPreset;
use super::schema::{LinerSection, PerOrder};
use crate::physics::bore::{BoreDistortion, DistortionMap, DistortionOrder};

/// Largest |amplitude| of one order, and of a map value (µm): ten times
/// the worst published fired-engine distortion.
pub(crate) const MAX_AMPLITUDE_UM: f64 = 200.0;

/// Largest |thermal growth| (µm).
pub(crate) const MAX_GROWTH_UM: f64 = 200.0;

/// Validates the bore keys of `[liner]`.
pub(super) fn bore_distortion(
    c: &Checker<'_>,
    lp: &LoadedPreset,
    reader: FileReader<'_>,
    li: &LinerSection,
    stroke_mm: f64,
) -> Result<BoreDistortion, PresetError> {
    let z_mm = &li.out_of_round_z_mm;
    for (k, &z) in z_mm.iter().enumerate() {
        c.real_in(&keys::LINER_OUT_OF_ROUND_Z_MM, z, 0.0, stroke_mm.max(0.0))?;
        if k > 0 && z <= z_mm[k - 1] {
            return Err(c.fail(
                &keys::LINER_OUT_OF_ROUND_Z_MM.path(),
                z,
                "strictly increasing axial stations",
            ));
        }
    }
    let n_z = z_mm.len();
    let n_terms = li.out_of_round_orders.len();
    let amps = rows(
        c,
        &keys::LINER_OUT_OF_ROUND_AMPLITUDES_UM.path(),
        &li.out_of_round_amplitudes_um,
        n_terms,
        n_z,
        false,
    )?;
    let phases = rows(
        c,
        &keys::LINER_OUT_OF_ROUND_PHASES_DEG.path(),
        &li.out_of_round_phases_deg,
        n_terms,
        n_z,
        true,
    )?;
    let mut orders = Vec::with_capacity(n_terms);
    for i in 0..n_terms {
        let n = li.out_of_round_orders[i];
        let n = c.int(&keys::LINER_OUT_OF_ROUND_ORDERS, n)?;
        if li.out_of_round_orders[..i].contains(&(n as i64)) {
            return Err(c.fail(
                &keys::LINER_OUT_OF_ROUND_ORDERS.path(),
                n,
                "each order at most once",
            ));
        }
        let mut amplitude_m = Vec::with_capacity(amps[i].len());
        for &a in &amps[i] {
            let a = c.real(&keys::LINER_OUT_OF_ROUND_AMPLITUDES_UM, a)?;
            amplitude_m.push(a * 1e-6);
        }
        let mut phase_rad = Vec::with_capacity(phases[i].len().max(1));
        for &ph in &phases[i] {
            let ph = c.real(&keys::LINER_OUT_OF_ROUND_PHASES_DEG, ph)?;
            phase_rad.push(ph.to_radians());
        }
        if phase_rad.is_empty() {
            phase_rad.push(0.0);
        }
        orders.push(DistortionOrder {
            order: n as u32,
            amplitude_m,
            phase_rad,
        });
    }
    let g = &li.thermal_growth_um;
    if !(g.len() <= 1 || g.len() == n_z) {
        return Err(c.fail(
            &keys::LINER_THERMAL_GROWTH_UM.path(),
            format!("{} values", g.len()),
            format!("none, one value, or one per entry of liner.out_of_round_z_mm ({n_z})"),
        ));
    }
    let mut growth_m = Vec::with_capacity(g.len());
    for &v in g {
        let v = c.real(&keys::LINER_THERMAL_GROWTH_UM, v)?;
        growth_m.push(v * 1e-6);
    }
    let mut bore = BoreDistortion {
        z_m: z_mm.iter().map(|z| z * 1e-3).collect(),
        orders,
        map: None,
        growth_m,
    };
    if let Some(rel) = &li.distortion_map_csv {
        let key = &keys::LINER_DISTORTION_MAP_CSV.path();
        let (shown, text) = read_text(lp, reader, key, rel)?;
        let (map, growth) = parse_map(&shown, &text, stroke_mm)?;
        if bore.has_growth() {
            return Err(c.fail(
                &keys::LINER_THERMAL_GROWTH_UM.path(),
                "(set)",
                "none when liner.distortion_map_csv is given (the map's mean is the growth)",
            ));
        }
        if !bore.z_m.is_empty() {
            return Err(c.fail(
                &keys::LINER_OUT_OF_ROUND_Z_MM.path(),
                "(set)",
                "none when liner.distortion_map_csv is given (the map has its own axial stations)",
            ));
        }
        bore.z_m = map.z_m.clone();
        // Constant orders add to the map; its mean per z is the growth.
        bore.growth_m = growth;
        bore.map = Some(map);
    }
    Ok(bore)
}

/// The rows of a per-order key: `n_terms` rows of one value (constant) or
/// `n_z` values (tabulated); `optional` allows the key to be empty.
fn rows(
    c: &Checker<'_>,
    key: &str,
    v: &PerOrder,
    n_terms: usize,
    n_z: usize,
    optional: bool,
) -> Result<Vec<Vec<f64>>, PresetError> {
    if v.is_empty() && (optional || n_terms == 0) {
        return Ok(vec![vec![]; n_terms]);
    }
    if v.len() != n_terms {
        return Err(c.fail(
            key,
            format!("{} entries", v.len()),
            format!(
                "{}one per entry of liner.out_of_round_orders ({n_terms})",
                if optional { "none, or " } else { "" }
            ),
        ));
    }
    match v {
        PerOrder::Constant(vals) => Ok(vals.iter().map(|&a| vec![a]).collect()),
        PerOrder::Tabulated(table) => {
            for row in table {
                if n_z == 0 {
                    return Err(c.fail(
                        key,
                        "a table",
                        "one value per order unless liner.out_of_round_z_mm gives axial stations",
                    ));
                }
                if row.len() != n_z && row.len() != 1 {
                    return Err(c.fail(
                        key,
                        format!("a row of {} values", row.len()),
                        format!("one value, or one per entry of liner.out_of_round_z_mm ({n_z})"),
                    ));
                }
            }
            Ok(table.clone())
        }
    }
}

/// Parses a measured map: CSV columns `theta_deg, z_mm, dr_um` (any order
/// of rows) on a full grid of distinct θ in [0, 360) and z in [0, stroke].
fn parse_map(
    shown: &str,
    text: &str,
    stroke_mm: f64,
) -> Result<(DistortionMap, Vec<f64>), PresetError> {
    let err = |line: usize, message: String| PresetError::DataFile {
        path: shown.to_string(),
        line,
        message,
        key: Some(keys::LINER_DISTORTION_MAP_CSV.path()),
    };
    let mut header = false;
    let mut pts: Vec<(f64, f64, f64, usize)> = Vec::new();
    for (i, raw) in text.lines().enumerate() {
        let line_no = i + 1;
        let line = raw.split('#').next().unwrap_or("").trim();
        if line.is_empty() {
            continue;
        }
        let cells: Vec<&str> = line.split([',', ';', '\t']).map(str::trim).collect();
        if cells.len() != 3 {
            return Err(err(
                line_no,
                format!("expected 3 columns, found {}", cells.len()),
            ));
        }
        if !header {
            if cells != ["theta_deg", "z_mm", "dr_um"] {
                return Err(err(
                    line_no,
                    format!(
                        "header '{}' must be 'theta_deg, z_mm, dr_um'",
                        cells.join(", ")
                    ),
                ));
            }
            header = true;
            continue;
        }
        let mut v = [0.0; 3];
        for (k, cell) in cells.iter().enumerate() {
            v[k] = match cell.parse::<f64>() {
                Ok(x) if x.is_finite() => x,
                _ => {
                    return Err(err(
                        line_no,
                        format!("column {}: '{cell}' is not a finite number", k + 1),
                    ))
                }
            };
        }
        if !(0.0..360.0).contains(&v[0]) {
            return Err(err(
                line_no,
                format!("theta_deg = {} is out of range: allowed [0, 360)", v[0]),
            ));
        }
        if !(0.0..=stroke_mm).contains(&v[1]) {
            return Err(err(
                line_no,
                format!(
                    "z_mm = {} is out of range: allowed [0, {stroke_mm}] (the stroke)",
                    v[1]
                ),
            ));
        }
        if v[2].abs() > MAX_AMPLITUDE_UM {
            return Err(err(
                line_no,
                format!(
                    "dr_um = {} is out of range: allowed [-{MAX_AMPLITUDE_UM}, {MAX_AMPLITUDE_UM}]",
                    v[2]
                ),
            ));
        }
        pts.push((v[0], v[1], v[2], line_no));
    }
    let distinct = |k: usize| {
        let mut v: Vec<f64> = pts.iter().map(|p| if k == 0 { p.0 } else { p.1 }).collect();
        v.sort_by(f64::total_cmp);
        v.dedup();
        v
    };
    let thetas = distinct(0);
    let zs = distinct(1);
    let last = pts.last().map_or(1, |p| p.3);
    if thetas.len() < 8 {
        return Err(err(
            last,
            format!(
                "{} distinct theta_deg values: at least 8 round the bore are needed",
                thetas.len()
            ),
        ));
    }
    let (nt, nz) = (thetas.len(), zs.len());
    let mut grid = vec![f64::NAN; nt * nz];
    for &(t, z, e, line) in &pts {
        let i = thetas.partition_point(|&v| v < t);
        let k = zs.partition_point(|&v| v < z);
        let cell = &mut grid[k * nt + i];
        if !cell.is_nan() {
            return Err(err(
                line,
                format!("theta_deg = {t}, z_mm = {z} is given twice"),
            ));
        }
        *cell = e * 1e-6;
    }
    if let Some(idx) = grid.iter().position(|v| v.is_nan()) {
        return Err(err(
            last,
            format!(
                "the grid is incomplete: no value at theta_deg = {}, z_mm = {} (every theta at every z is needed)",
                thetas[idx % nt],
                zs[idx / nt]
            ),
        ));
    }
    Ok(DistortionMap::new(
        thetas.iter().map(|t| t.to_radians()).collect(),
        zs.iter().map(|z| z * 1e-3).collect(),
        grid,
    ))
}
