//! Range checks and unit conversion: a [`LoadedPreset`] becomes SI
//! [`Params`], or one [`PresetError`] naming the file, line, key and the
//! allowed range.

use super::checker::Checker;
use super::checker::{num, read_text};
pub use super::checker::{read_fs, FileReader};
use super::data_file::{parse_table2, Table2};
use super::error::PresetError;
use super::load::LoadedPreset;
use crate::model::params::{
    CavitationModel, EngineParams, ModelKind, NumericsParams, Params, RingParams,
};
use crate::physics::asperity::GtFunctions;
use crate::physics::conjunction::BoundaryFriction;
use crate::physics::cylinder_pressure::{CylinderPressure, Wiebe, WiebeTarget};
use crate::physics::face_profile::FaceProfile;
use crate::physics::liner_temperature::LinerTemperature;
use crate::physics::lubricant::{Lubricant, ETA_INF_PA_S};
use crate::physics::ring_tension::elastic_pressure_pa;

const BAR: f64 = 1e5;
const C_TO_K: f64 = 273.15;

fn read_data(
    lp: &LoadedPreset,
    reader: FileReader<'_>,
    key: &str,
    rel: &str,
) -> Result<(String, Table2), PresetError> {
    let (shown, text) = read_text(lp, reader, key, rel)?;
    let t = parse_table2(&shown, &text)?;
    Ok((shown, t))
}

fn pressure_scale(shown: &str, header: &str) -> Result<f64, PresetError> {
    Ok(match header {
        "pressure_pa" => 1.0,
        "pressure_kpa" => 1e3,
        "pressure_bar" => BAR,
        "pressure_mpa" => 1e6,
        "pressure_psi" => 6894.757,
        other => {
            return Err(PresetError::DataFile {
                path: shown.to_string(),
                line: 1,
                message: format!(
                    "second column '{other}' must name its unit: pressure_pa, pressure_kpa, pressure_bar, pressure_mpa or pressure_psi"
                ),
            })
        }
    })
}

fn pressure_trace_csv(shown: &str, t: &Table2) -> Result<CylinderPressure, PresetError> {
    let at = |row: usize, message: String| PresetError::DataFile {
        path: shown.to_string(),
        line: row,
        message,
    };
    if t.headers[0] != "crank_deg" {
        return Err(at(
            1,
            format!("first column '{}' must be crank_deg", t.headers[0]),
        ));
    }
    let scale = pressure_scale(shown, &t.headers[1])?;
    // Data rows start after the header; find their line numbers by order.
    for i in 1..t.a.len() {
        if t.a[i] <= t.a[i - 1] {
            return Err(at(
                i + 2,
                format!(
                    "crank_deg must increase strictly ({} after {})",
                    t.a[i],
                    t.a[i - 1]
                ),
            ));
        }
    }
    let span = t.a[t.a.len() - 1] - t.a[0];
    if span >= 720.0 {
        return Err(at(
            t.a.len() + 1,
            format!("the trace spans {span}°: it must cover less than one 720° cycle"),
        ));
    }
    if span < 360.0 {
        return Err(at(
            t.a.len() + 1,
            format!("the trace spans only {span}°: give the whole 720° cycle"),
        ));
    }
    for (i, &p) in t.b.iter().enumerate() {
        if p.is_nan() || p <= 0.0 {
            return Err(at(
                i + 2,
                format!("pressure {p} must be positive (absolute)"),
            ));
        }
    }
    Ok(CylinderPressure::Table {
        crank_deg: t.a.clone(),
        pressure_pa: t.b.iter().map(|p| p * scale).collect(),
    })
}

/// Validates a loaded preset and converts it to SI parameters, reading data
/// files through `reader`.
/// `ring.pressure_orders` / `ring.pressure_amplitudes`: the Fourier terms
/// (order, relative amplitude) of the installed contact-pressure
/// distribution p_e(θ) = p̄_e (1 + Σ a_n cos n θ). Orders 2…12 (order 1
/// would be a net radial force on a ring held only by the bore); the
/// distribution must stay positive over the ring's arc (a ring face that
/// lifts off the bore has no contact pressure to give).
fn pressure_distribution(
    c: &Checker<'_>,
    r: &crate::preset::schema::RingSection,
    gap_angle_rad: f64,
) -> Result<Vec<(u32, f64)>, PresetError> {
    let n_terms = r.pressure_orders.len();
    if r.pressure_amplitudes.len() != n_terms {
        return Err(c.fail(
            "ring.pressure_amplitudes",
            format!("{} values", r.pressure_amplitudes.len()),
            format!("one amplitude per entry of ring.pressure_orders ({n_terms})"),
        ));
    }
    let mut terms = Vec::with_capacity(n_terms);
    for i in 0..n_terms {
        let n = c.int_range("ring.pressure_orders", r.pressure_orders[i], 2, 12)?;
        if terms.iter().any(|&(m, _)| m as usize == n) {
            return Err(c.fail("ring.pressure_orders", n, "each order at most once"));
        }
        let a = c.range(
            "ring.pressure_amplitudes",
            r.pressure_amplitudes[i],
            -0.9,
            0.9,
            false,
            "(fraction of the mean pressure)",
        )?;
        terms.push((n as u32, a));
    }
    // Positive over the arc θ_g/2 … 2π − θ_g/2, checked on a grid far finer
    // than order 12 varies.
    let lo = 0.5 * gap_angle_rad;
    let hi = 2.0 * std::f64::consts::PI - lo;
    let samples = 2000;
    let min = (0..=samples)
        .map(|k| {
            let t = lo + (hi - lo) * k as f64 / samples as f64;
            1.0 + terms
                .iter()
                .map(|&(n, a)| a * (n as f64 * t).cos())
                .sum::<f64>()
        })
        .fold(f64::INFINITY, f64::min);
    if min < 0.05 {
        return Err(c.fail(
            "ring.pressure_amplitudes",
            format!(
                "{:?} (lowest pressure {:.2} of the mean)",
                r.pressure_amplitudes, min
            ),
            "amplitudes that keep 1 + Σ a_n cos nθ ≥ 0.05 all round the ring",
        ));
    }
    Ok(terms)
}

pub fn to_params_with(lp: &LoadedPreset, reader: FileReader<'_>) -> Result<Params, PresetError> {
    let c = Checker { lp };
    let f = &lp.file;
    let e = &f.engine;
    let bore_mm = c.range("engine.bore_mm", e.bore_mm, 20.0, 500.0, true, "mm")?;
    let stroke_mm = c.range("engine.stroke_mm", e.stroke_mm, 10.0, 600.0, true, "mm")?;
    let conrod_mm = c.range(
        "engine.conrod_mm",
        e.conrod_mm,
        0.75 * stroke_mm,
        3000.0,
        true,
        "mm (more than 1.5 × the crank radius)",
    )?;
    let speed_rpm = c.range(
        "engine.speed_rpm",
        e.speed_rpm,
        100.0,
        20000.0,
        false,
        "rpm",
    )?;
    let cr = c.range(
        "engine.compression_ratio",
        e.compression_ratio,
        1.5,
        30.0,
        true,
        "",
    )?;
    let engine = EngineParams {
        bore_m: bore_mm * 1e-3,
        stroke_m: stroke_mm * 1e-3,
        conrod_m: conrod_mm * 1e-3,
        speed_rpm,
        compression_ratio: cr,
    };

    let r = &f.ring;
    let b_mm = c.range("ring.face_width_mm", r.face_width_mm, 0.2, 10.0, true, "mm")?;
    let d_mm = c.range(
        "ring.radial_thickness_mm",
        r.radial_thickness_mm,
        0.3,
        0.25 * bore_mm,
        true,
        "mm (up to a quarter of the bore)",
    )?;
    let closed_mm = c.range(
        "ring.closed_gap_mm",
        r.closed_gap_mm,
        0.0,
        0.1 * bore_mm,
        false,
        "mm",
    )?;
    let free_mm = c.range(
        "ring.free_gap_mm",
        r.free_gap_mm,
        closed_mm,
        bore_mm,
        true,
        "mm (more than ring.closed_gap_mm)",
    )?;
    let crown_um = c.range(
        "ring.crown_height_um",
        r.crown_height_um,
        0.0,
        200.0,
        false,
        "µm",
    )?;
    let half = 0.5 * b_mm;
    let offset_mm = c.range(
        "ring.profile_offset_mm",
        r.profile_offset_mm,
        -half,
        half,
        false,
        "mm (within the face width)",
    )?;
    let e2 = c.range(
        "ring.youngs_modulus_gpa",
        r.youngs_modulus_gpa,
        10.0,
        1000.0,
        true,
        "GPa",
    )? * 1e9;
    let nu2 = c.range("ring.poisson", r.poisson, 0.0, 0.499, false, "")?;
    let rho2 = c.range(
        "ring.density_kg_m3",
        r.density_kg_m3,
        500.0,
        25000.0,
        true,
        "kg/m³",
    )?;
    let b_m = b_mm * 1e-3;
    let d_m = d_mm * 1e-3;
    let r2 = 0.5 * engine.bore_m - 0.5 * d_m;
    let p_e = match (r.elastic_pressure_mpa, r.tangential_tension_n) {
        (Some(pe), _) => c.range("ring.elastic_pressure_mpa", pe, 0.0, 10.0, true, "MPa")? * 1e6,
        (None, Some(ft)) => {
            let ft = c.range("ring.tangential_tension_n", ft, 0.0, 1000.0, true, "N")?;
            2.0 * ft / (engine.bore_m * b_m)
        }
        (None, None) => elastic_pressure_pa(e2, b_m, d_m, r2, free_mm * 1e-3, closed_mm * 1e-3),
    };
    let profile = match &r.profile_csv {
        None => FaceProfile::Parabolic {
            crown_m: crown_um * 1e-6,
            offset_m: offset_mm * 1e-3,
            face_width_m: b_m,
        },
        Some(rel) => {
            let (shown, t) = read_data(lp, reader, "ring.profile_csv", rel)?;
            let at = |line: usize, message: String| PresetError::DataFile {
                path: shown.clone(),
                line,
                message,
            };
            if t.headers[0] != "x_mm" || t.headers[1] != "h_um" {
                return Err(at(
                    1,
                    format!(
                        "header must be 'x_mm, h_um', found '{}, {}'",
                        t.headers[0], t.headers[1]
                    ),
                ));
            }
            for i in 1..t.a.len() {
                if t.a[i] <= t.a[i - 1] {
                    return Err(at(i + 2, "x_mm must increase strictly".into()));
                }
            }
            let tol = 0.02 * b_mm;
            if t.a[0] > -half + tol || t.a[t.a.len() - 1] < half - tol {
                return Err(at(
                    2,
                    format!(
                        "the profile covers {} … {} mm: it must span the face, −{half} … {half} mm",
                        t.a[0],
                        t.a[t.a.len() - 1]
                    ),
                ));
            }
            FaceProfile::Points {
                x_m: t.a.iter().map(|x| x * 1e-3).collect(),
                h_m: t.b.iter().map(|h| h * 1e-6).collect(),
            }
        }
    };
    let pressure_fourier = pressure_distribution(&c, r, closed_mm * 1e-3 / r2)?;
    let ring = RingParams {
        face_width_m: b_m,
        radial_thickness_m: d_m,
        free_gap_m: free_mm * 1e-3,
        closed_gap_m: closed_mm * 1e-3,
        profile,
        youngs_modulus_pa: e2,
        poisson: nu2,
        density_kg_m3: rho2,
        elastic_pressure_pa: p_e,
        pressure_fourier,
        modal_damping_ratio: c.range(
            "ring.modal_damping_ratio",
            r.modal_damping_ratio,
            0.0,
            1.0,
            false,
            "",
        )?,
    };

    let e1 = c.range(
        "liner.youngs_modulus_gpa",
        f.liner.youngs_modulus_gpa,
        10.0,
        1000.0,
        true,
        "GPa",
    )? * 1e9;
    let nu1 = c.range("liner.poisson", f.liner.poisson, 0.0, 0.499, false, "")?;
    let bore = super::bore_input::bore_distortion(&c, lp, reader, &f.liner, f.engine.stroke_mm)?;

    let l = &f.lubricant;
    let eta0 = c.range(
        "lubricant.viscosity_mpas",
        l.viscosity_mpas,
        ETA_INF_PA_S * 1e3 * 1.01,
        1e5,
        true,
        "mPa·s (above Houpert's η∞ = 0.0631 mPa·s)",
    )? * 1e-3;
    let rho0 = c.range(
        "lubricant.density_kg_m3",
        l.density_kg_m3,
        300.0,
        2000.0,
        true,
        "kg/m³",
    )?;
    let t0_c = c.range(
        "lubricant.reference_temp_c",
        l.reference_temp_c,
        -40.0,
        300.0,
        false,
        "°C",
    )?;
    let alpha = c.range(
        "lubricant.pressure_viscosity_1_pa",
        l.pressure_viscosity_1_pa,
        0.0,
        1e-7,
        false,
        "1/Pa",
    )?;
    let beta = c.range(
        "lubricant.temperature_viscosity_1_k",
        l.temperature_viscosity_1_k,
        0.0,
        0.2,
        false,
        "1/K",
    )?;
    let gamma = c.range(
        "lubricant.thermal_expansion_1_k",
        l.thermal_expansion_1_k,
        0.0,
        0.01,
        false,
        "1/K",
    )?;
    let p_cav = c.range(
        "lubricant.cavitation_pressure_bar",
        l.cavitation_pressure_bar,
        0.0,
        5.0,
        false,
        "bar (absolute)",
    )? * BAR;
    c.choice(
        "lubricant.cavitation_model",
        &l.cavitation_model,
        &["swift_stieber"],
    )?;
    let lubricant = Lubricant {
        viscosity_pa_s: eta0,
        density_kg_m3: rho0,
        reference_temp_k: t0_c + C_TO_K,
        pressure_viscosity_1_pa: alpha,
        temperature_viscosity_1_k: beta,
        thermal_expansion_1_k: gamma,
    };

    let t = &f.temperature;
    let t_tdc = c.range(
        "temperature.liner_tdc_c",
        t.liner_tdc_c,
        -40.0,
        350.0,
        false,
        "°C",
    )?;
    let t_bdc = c.range(
        "temperature.liner_bdc_c",
        t.liner_bdc_c,
        -40.0,
        350.0,
        false,
        "°C",
    )?;

    let s = &f.surface;
    let sigma = c.range("surface.sigma_um", s.sigma_um, 0.0, 20.0, true, "µm")? * 1e-6;
    let xks = c.range(
        "surface.xi_kappa_sigma",
        s.xi_kappa_sigma,
        0.0,
        1.0,
        true,
        "",
    )?;
    let sok = c.range(
        "surface.sigma_over_kappa",
        s.sigma_over_kappa,
        0.0,
        1.0,
        true,
        "",
    )?;
    let tau0 = c.range(
        "surface.eyring_stress_mpa",
        s.eyring_stress_mpa,
        0.0,
        200.0,
        false,
        "MPa",
    )? * 1e6;
    let zeta = c.range(
        "surface.asperity_shear",
        s.asperity_shear,
        0.0,
        1.0,
        false,
        "",
    )?;
    let gt = match c.choice(
        "surface.gt_functions",
        &s.gt_functions,
        &["polynomial", "exact"],
    )? {
        "exact" => GtFunctions::Exact,
        _ => GtFunctions::Polynomial,
    };

    let p = &f.pressure;
    let p_in = c.range(
        "pressure.intake_pressure_bar",
        p.intake_pressure_bar,
        0.0,
        10.0,
        true,
        "bar",
    )? * BAR;
    let p_ex = c.range(
        "pressure.exhaust_pressure_bar",
        p.exhaust_pressure_bar,
        0.0,
        10.0,
        true,
        "bar",
    )? * BAR;
    let p_cc = c.range(
        "pressure.crankcase_pressure_bar",
        p.crankcase_pressure_bar,
        0.0,
        10.0,
        true,
        "bar",
    )? * BAR;
    let cylinder = engine.cylinder();
    let chamber = match c.choice("pressure.kind", &p.kind, &["motored", "wiebe", "csv"])? {
        "motored" => CylinderPressure::Motored {
            cylinder,
            intake_pa: p_in,
            exhaust_pa: p_ex,
            exponent: c.range(
                "pressure.polytropic_exponent",
                p.polytropic_exponent,
                1.0,
                1.67,
                false,
                "",
            )?,
        },
        "wiebe" => {
            let target = match p.wiebe_heat_input_j {
                Some(q) => WiebeTarget::HeatInputJ(c.range(
                    "pressure.wiebe_heat_input_j",
                    q,
                    0.0,
                    1e5,
                    true,
                    "J",
                )?),
                None => WiebeTarget::PeakPa(
                    c.range(
                        "pressure.wiebe_peak_bar",
                        p.wiebe_peak_bar,
                        p_in / BAR * cr.powf(1.0),
                        400.0,
                        true,
                        "bar (above the compression pressure)",
                    )? * BAR,
                ),
            };
            let w = Wiebe {
                start_deg: c.range(
                    "pressure.wiebe_start_deg",
                    p.wiebe_start_deg,
                    -90.0,
                    60.0,
                    false,
                    "deg",
                )?,
                duration_deg: c.range(
                    "pressure.wiebe_duration_deg",
                    p.wiebe_duration_deg,
                    5.0,
                    150.0,
                    false,
                    "deg",
                )?,
                shape: c.range("pressure.wiebe_shape", p.wiebe_shape, 0.0, 10.0, false, "")?,
                efficiency: c.range(
                    "pressure.wiebe_efficiency",
                    p.wiebe_efficiency,
                    0.0,
                    20.0,
                    true,
                    "",
                )?,
                gamma: c.range("pressure.wiebe_gamma", p.wiebe_gamma, 1.0, 1.67, true, "")?,
                target,
            };
            CylinderPressure::wiebe(cylinder, p_in, p_ex, &w)
        }
        _ => {
            let rel = p.file.as_deref().ok_or_else(|| {
                c.fail(
                    "pressure.file",
                    "(missing)",
                    "a CSV file path, required when pressure.kind = \"csv\"",
                )
            })?;
            let (shown, t) = read_data(lp, reader, "pressure.file", rel)?;
            pressure_trace_csv(&shown, &t)?
        }
    };

    let n = &f.numerics;
    let step = c.range(
        "numerics.crank_step_deg",
        n.crank_step_deg,
        0.05,
        5.0,
        false,
        "deg",
    )?;
    let per = 720.0 / step;
    if (per - per.round()).abs() > 1e-9 {
        return Err(c.fail(
            "numerics.crank_step_deg",
            step,
            "0.05 … 5 deg, dividing 720° into a whole number of steps",
        ));
    }
    let numerics = NumericsParams {
        crank_step_deg: step,
        nodes_x: c.int_range("numerics.nodes_x", n.nodes_x, 11, 4001)?,
        nodes_theta: c.int_range("numerics.nodes_theta", n.nodes_theta, 12, 720)?,
        max_cycles: c.int_range("numerics.max_cycles", n.max_cycles, 2, 100)?,
        periodicity_tol: c.range(
            "numerics.periodicity_tol",
            n.periodicity_tol,
            0.0,
            0.1,
            true,
            "",
        )?,
        balance_tol: c.range(
            "numerics.balance_tol",
            n.balance_tol,
            1e-12,
            1e-2,
            false,
            "",
        )?,
    };
    let g = &f.gas;
    let tlc = c.range(
        "gas.top_land_clearance_mm",
        g.top_land_clearance_mm,
        0.0,
        0.9 * d_mm,
        true,
        "mm (less than the ring's radial thickness)",
    )?;
    let slc = c.range(
        "gas.second_land_clearance_mm",
        g.second_land_clearance_mm,
        0.0,
        0.9 * d_mm,
        true,
        "mm (less than the ring's radial thickness)",
    )?;
    let gas = crate::physics::gas::GasGeometry {
        bore_m: engine.bore_m,
        ring_face_width_m: b_m,
        ring_radial_thickness_m: d_m,
        top_land_height_m: c.range(
            "gas.top_land_height_mm",
            g.top_land_height_mm,
            0.0,
            50.0,
            true,
            "mm",
        )? * 1e-3,
        top_land_clearance_m: tlc * 1e-3,
        side_clearance_m: c.range(
            "gas.side_clearance_um",
            g.side_clearance_um,
            0.0,
            500.0,
            true,
            "µm",
        )? * 1e-6,
        flank_residual_height_m: c.range(
            "gas.flank_residual_um",
            g.flank_residual_um,
            0.0,
            0.5 * g.side_clearance_um.max(0.0),
            true,
            "µm (below half the side clearance)",
        )? * 1e-6,
        upper_flank_length_m: (d_mm - tlc) * 1e-3,
        lower_flank_length_m: (d_mm - slc) * 1e-3,
        groove_back_clearance_m: c.range(
            "gas.groove_back_clearance_mm",
            g.groove_back_clearance_mm,
            0.0,
            10.0,
            true,
            "mm",
        )? * 1e-3,
        second_land_height_m: c.range(
            "gas.second_land_height_mm",
            g.second_land_height_mm,
            0.0,
            50.0,
            true,
            "mm",
        )? * 1e-3,
        second_land_clearance_m: slc * 1e-3,
        ring_gap_closed_m: closed_mm.max(1e-6) * 1e-3,
        ring_gap_depth_m: c.range(
            "gas.ring_gap_depth_mm",
            g.ring_gap_depth_mm,
            0.0,
            d_mm,
            true,
            "mm (up to the ring's radial thickness)",
        )? * 1e-3,
        second_ring_gap_m: c.range(
            "gas.second_ring_gap_mm",
            g.second_ring_gap_mm,
            0.0,
            10.0,
            true,
            "mm",
        )? * 1e-3,
        second_ring_gap_depth_m: c.range(
            "gas.second_ring_gap_depth_mm",
            g.second_ring_gap_depth_mm,
            0.0,
            10.0,
            true,
            "mm",
        )? * 1e-3,
        top_land_temperature_k: c.range(
            "gas.top_land_temp_c",
            g.top_land_temp_c,
            -50.0,
            1000.0,
            false,
            "°C",
        )? + C_TO_K,
        groove_temperature_k: c.range(
            "gas.groove_temp_c",
            g.groove_temp_c,
            -50.0,
            1000.0,
            false,
            "°C",
        )? + C_TO_K,
        second_land_temperature_k: c.range(
            "gas.second_land_temp_c",
            g.second_land_temp_c,
            -50.0,
            1000.0,
            false,
            "°C",
        )? + C_TO_K,
        crankcase_temperature_k: c.range(
            "gas.crankcase_temp_c",
            g.crankcase_temp_c,
            -50.0,
            500.0,
            false,
            "°C",
        )? + C_TO_K,
        gamma: c.range("gas.gamma", g.gamma, 1.0, 1.67, true, "")?,
        r_gas_j_per_kg_k: c.range(
            "gas.gas_constant_j_kg_k",
            g.gas_constant_j_kg_k,
            50.0,
            5000.0,
            false,
            "J/(kg·K)",
        )?,
        viscosity: crate::physics::gas::Sutherland::AIR,
    };
    gas.validate()
        .map_err(|e| c.fail("gas", "(geometry)", e.to_string()))?;
    let model_name = c.choice(
        "model.kind",
        &f.model.kind,
        &["rigid", "flexible", "blowby"],
    )?;
    let model = ModelKind::parse(model_name).unwrap_or_default();

    let params = Params {
        engine,
        ring,
        liner_youngs_modulus_pa: e1,
        liner_poisson: nu1,
        bore,
        lubricant,
        piezo_viscous: l.piezo_viscous,
        cavitation_pressure_pa: p_cav,
        cavitation: CavitationModel::SwiftStieber,
        liner_temperature: LinerTemperature::Linear {
            tdc_k: t_tdc + C_TO_K,
            bdc_k: t_bdc + C_TO_K,
            stroke_m: engine.stroke_m,
        },
        sigma_m: sigma,
        xi_kappa_sigma: xks,
        sigma_over_kappa: sok,
        gt_functions: gt,
        elastic_deflection: f.surface.elastic_deflection,
        boundary: BoundaryFriction {
            eyring_stress_pa: tau0,
            asperity_shear: zeta,
        },
        chamber_pressure: chamber,
        crankcase_pressure_pa: p_cc,
        numerics,
        model,
        gas,
    };
    // Radial thermal growth opens the ring and lowers its elastic pressure
    // (physics::bore, order 0): it must keep pressing on the bore.
    if params.bore.has_growth() {
        let p_e = params.ring.elastic_pressure_pa;
        let stroke = params.engine.stroke_m;
        for k in 0..=32 {
            let z = stroke * k as f64 / 32.0;
            let pz = params.elastic_pressure_at_pa(z);
            if pz < 0.05 * p_e {
                let g = params.bore.growth_at_m(z) * 1e6;
                return Err(c.fail(
                    "liner.thermal_growth_um",
                    num(g),
                    format!(
                        "a growth that leaves the ring at least 5 % of its installed elastic pressure ({} MPa); at {:.1} mm it would fall to {} MPa",
                        num(p_e / 1e6),
                        z * 1e3,
                        num(pz / 1e6)
                    ),
                ));
            }
        }
    }
    Ok(params)
}

/// Validates with data files read from the file system.
pub fn to_params(lp: &LoadedPreset) -> Result<Params, PresetError> {
    to_params_with(lp, &read_fs)
}
