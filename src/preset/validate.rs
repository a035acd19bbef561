//! Range checks and unit conversion: a [`LoadedPreset`] becomes SI
//! [`Params`], or one [`PresetError`] naming the file, line, key and the
//! allowed range.

use super::checker::Checker;
use super::checker::{num, read_data};
pub use super::checker::{read_fs, FileReader};
use super::data_file::Table2;
use super::error::PresetError;
use super::keys;
use super::load::LoadedPreset;
use crate::model::params::{
    CavitationModel, EngineParams, ModelKind, NumericsParams, OilTransport, Params, RingParams,
};
use crate::physics::asperity::GtFunctions;
use crate::physics::conjunction::FrictionLaw;
use crate::physics::cylinder_pressure::{CylinderPressure, Wiebe, WiebeTarget};
use crate::physics::face_profile::FaceProfile;
use crate::physics::liner_temperature::LinerTemperature;
use crate::physics::lubricant::Lubricant;
use crate::physics::ring_tension::elastic_pressure_pa;
use crate::physics::shear::ShearLaw;

const BAR: f64 = 1e5;
const C_TO_K: f64 = 273.15;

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
                key: Some(keys::PRESSURE_FILE.path()),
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
        key: Some(keys::PRESSURE_FILE.path()),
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
            &keys::RING_PRESSURE_AMPLITUDES.path(),
            format!("{} values", r.pressure_amplitudes.len()),
            format!("one amplitude per entry of ring.pressure_orders ({n_terms})"),
        ));
    }
    let mut terms = Vec::with_capacity(n_terms);
    for i in 0..n_terms {
        let n = c.int(&keys::RING_PRESSURE_ORDERS, r.pressure_orders[i])?;
        if terms.iter().any(|&(m, _)| m as usize == n) {
            return Err(c.fail(
                &keys::RING_PRESSURE_ORDERS.path(),
                n,
                "each order at most once",
            ));
        }
        let a = c.real(&keys::RING_PRESSURE_AMPLITUDES, r.pressure_amplitudes[i])?;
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
            &keys::RING_PRESSURE_AMPLITUDES.path(),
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
    let bore_mm = c.real(&keys::ENGINE_BORE_MM, e.bore_mm)?;
    let stroke_mm = c.real(&keys::ENGINE_STROKE_MM, e.stroke_mm)?;
    let conrod_mm = c.real_in(
        &keys::ENGINE_CONROD_MM,
        e.conrod_mm,
        0.75 * stroke_mm,
        3000.0,
    )?;
    let speed_rpm = c.real(&keys::ENGINE_SPEED_RPM, e.speed_rpm)?;
    let cr = c.real(&keys::ENGINE_COMPRESSION_RATIO, e.compression_ratio)?;
    let engine = EngineParams {
        bore_m: bore_mm * 1e-3,
        stroke_m: stroke_mm * 1e-3,
        conrod_m: conrod_mm * 1e-3,
        speed_rpm,
        compression_ratio: cr,
    };

    let r = &f.ring;
    let b_mm = c.real(&keys::RING_FACE_WIDTH_MM, r.face_width_mm)?;
    let d_mm = c.real_in(
        &keys::RING_RADIAL_THICKNESS_MM,
        r.radial_thickness_mm,
        0.3,
        0.25 * bore_mm,
    )?;
    let closed_mm = c.real_in(
        &keys::RING_CLOSED_GAP_MM,
        r.closed_gap_mm,
        0.0,
        0.1 * bore_mm,
    )?;
    let free_mm = c.real_in(&keys::RING_FREE_GAP_MM, r.free_gap_mm, closed_mm, bore_mm)?;
    let crown_um = c.real(&keys::RING_CROWN_HEIGHT_UM, r.crown_height_um)?;
    let half = 0.5 * b_mm;
    let offset_mm = c.real_in(
        &keys::RING_PROFILE_OFFSET_MM,
        r.profile_offset_mm,
        -half,
        half,
    )?;
    let e2 = c.real(&keys::RING_YOUNGS_MODULUS_GPA, r.youngs_modulus_gpa)? * 1e9;
    let nu2 = c.real(&keys::RING_POISSON, r.poisson)?;
    let rho2 = c.real(&keys::RING_DENSITY_KG_M3, r.density_kg_m3)?;
    let b_m = b_mm * 1e-3;
    let d_m = d_mm * 1e-3;
    let r2 = 0.5 * engine.bore_m - 0.5 * d_m;
    let p_e = match (r.elastic_pressure_mpa, r.tangential_tension_n) {
        (Some(pe), _) => c.real(&keys::RING_ELASTIC_PRESSURE_MPA, pe)? * 1e6,
        (None, Some(ft)) => {
            let ft = c.real(&keys::RING_TANGENTIAL_TENSION_N, ft)?;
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
            let (shown, t) = read_data(lp, reader, &keys::RING_PROFILE_CSV, rel)?;
            let at = |line: usize, message: String| PresetError::DataFile {
                path: shown.clone(),
                line,
                message,
                key: Some(keys::RING_PROFILE_CSV.path()),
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
        modal_damping_ratio: c.real(&keys::RING_MODAL_DAMPING_RATIO, r.modal_damping_ratio)?,
    };

    let e1 = c.real(&keys::LINER_YOUNGS_MODULUS_GPA, f.liner.youngs_modulus_gpa)? * 1e9;
    let nu1 = c.real(&keys::LINER_POISSON, f.liner.poisson)?;
    let bore = super::bore_input::bore_distortion(&c, lp, reader, &f.liner, f.engine.stroke_mm)?;

    let l = &f.lubricant;
    let eta0 = c.real(&keys::LUBRICANT_VISCOSITY_MPAS, l.viscosity_mpas)? * 1e-3;
    let rho0 = c.real(&keys::LUBRICANT_DENSITY_KG_M3, l.density_kg_m3)?;
    let t0_c = c.real(&keys::LUBRICANT_REFERENCE_TEMP_C, l.reference_temp_c)?;
    let alpha = c.real(
        &keys::LUBRICANT_PRESSURE_VISCOSITY_1_PA,
        l.pressure_viscosity_1_pa,
    )?;
    let beta = c.real(
        &keys::LUBRICANT_TEMPERATURE_VISCOSITY_1_K,
        l.temperature_viscosity_1_k,
    )?;
    let gamma = c.real(
        &keys::LUBRICANT_THERMAL_EXPANSION_1_K,
        l.thermal_expansion_1_k,
    )?;
    let p_cav = c.real(
        &keys::LUBRICANT_CAVITATION_PRESSURE_BAR,
        l.cavitation_pressure_bar,
    )? * BAR;
    let cavitation = match c.choice(&keys::LUBRICANT_CAVITATION_MODEL, &l.cavitation_model)? {
        "mass_conserving" => CavitationModel::MassConserving,
        _ => CavitationModel::SwiftStieber,
    };
    let oil_supply_m = match l.oil_supply_um {
        Some(v) => {
            let v = c.real(&keys::LUBRICANT_OIL_SUPPLY_UM, v)?;
            if cavitation != CavitationModel::MassConserving {
                return Err(c.fail(
                    &keys::LUBRICANT_OIL_SUPPLY_UM.path(),
                    v,
                    "only with lubricant.cavitation_model = \"mass_conserving\" (a Swift–Stieber film is flooded)",
                ));
            }
            Some(v * 1e-6)
        }
        None => None,
    };
    let oil_supply_profile = match &l.oil_supply_csv {
        None => None,
        Some(rel) => {
            let path = keys::LUBRICANT_OIL_SUPPLY_CSV.path();
            if cavitation != CavitationModel::MassConserving {
                return Err(c.fail(
                    &path,
                    rel,
                    "only with lubricant.cavitation_model = \"mass_conserving\" (a Swift–Stieber film is flooded)",
                ));
            }
            if oil_supply_m.is_some() {
                return Err(c.fail(
                    &path,
                    rel,
                    "only without lubricant.oil_supply_um (one supply: uniform or a profile)",
                ));
            }
            if l.oil_transport {
                return Err(c.fail(
                    &path,
                    rel,
                    "only without lubricant.oil_transport = true (the liner's film is then computed: set the oil control ring's film instead)",
                ));
            }
            Some(super::oil_supply_input::oil_supply_profile(
                lp,
                reader,
                rel,
                f.engine.stroke_mm,
            )?)
        }
    };
    let control_m = c.real(
        &keys::LUBRICANT_OIL_CONTROL_SUPPLY_UM,
        l.oil_control_supply_um,
    )? * 1e-6;
    let control_offset_m = c.real(
        &keys::LUBRICANT_OIL_CONTROL_OFFSET_MM,
        l.oil_control_offset_mm,
    )? * 1e-3;
    let oil_transport = if l.oil_transport {
        if cavitation != CavitationModel::MassConserving {
            return Err(c.fail(
                &keys::LUBRICANT_OIL_TRANSPORT.path(),
                "true",
                "only with lubricant.cavitation_model = \"mass_conserving\"",
            ));
        }
        Some(OilTransport {
            initial_m: oil_supply_m.unwrap_or(control_m),
            control_m,
            control_offset_m,
        })
    } else {
        None
    };
    let lubricant = Lubricant {
        viscosity_pa_s: eta0,
        density_kg_m3: rho0,
        reference_temp_k: t0_c + C_TO_K,
        pressure_viscosity_1_pa: alpha,
        temperature_viscosity_1_k: beta,
        thermal_expansion_1_k: gamma,
    };

    let t = &f.temperature;
    let t_tdc = c.real(&keys::TEMPERATURE_LINER_TDC_C, t.liner_tdc_c)?;
    let t_bdc = c.real(&keys::TEMPERATURE_LINER_BDC_C, t.liner_bdc_c)?;

    let s = &f.surface;
    let sigma = c.real(&keys::SURFACE_SIGMA_UM, s.sigma_um)? * 1e-6;
    let xks = c.real(&keys::SURFACE_XI_KAPPA_SIGMA, s.xi_kappa_sigma)?;
    let sok = c.real(&keys::SURFACE_SIGMA_OVER_KAPPA, s.sigma_over_kappa)?;
    let tau0 = c.real(&keys::SURFACE_EYRING_STRESS_MPA, s.eyring_stress_mpa)? * 1e6;
    let zeta = c.real(&keys::SURFACE_ASPERITY_SHEAR, s.asperity_shear)?;
    let shear = match c.choice(&keys::LUBRICANT_SHEAR_MODEL, &l.shear_model)? {
        "eyring" => {
            if tau0 <= 0.0 {
                return Err(c.fail(
                    &keys::SURFACE_EYRING_STRESS_MPA.path(),
                    s.eyring_stress_mpa,
                    "above 0 MPa with lubricant.shear_model = \"eyring\" (the Eyring shear law divides by it)",
                ));
            }
            ShearLaw::Eyring
        }
        _ => ShearLaw::Newtonian,
    };
    let gt = match c.choice(&keys::SURFACE_GT_FUNCTIONS, &s.gt_functions)? {
        "exact" => GtFunctions::Exact,
        _ => GtFunctions::Polynomial,
    };

    let p = &f.pressure;
    let p_in = c.real(&keys::PRESSURE_INTAKE_PRESSURE_BAR, p.intake_pressure_bar)? * BAR;
    let p_ex = c.real(&keys::PRESSURE_EXHAUST_PRESSURE_BAR, p.exhaust_pressure_bar)? * BAR;
    let p_cc = c.real(
        &keys::PRESSURE_CRANKCASE_PRESSURE_BAR,
        p.crankcase_pressure_bar,
    )? * BAR;
    let cylinder = engine.cylinder();
    let chamber = match c.choice(&keys::PRESSURE_KIND, &p.kind)? {
        "motored" => CylinderPressure::Motored {
            cylinder,
            intake_pa: p_in,
            exhaust_pa: p_ex,
            exponent: c.real(&keys::PRESSURE_POLYTROPIC_EXPONENT, p.polytropic_exponent)?,
        },
        "wiebe" => {
            let target = match p.wiebe_heat_input_j {
                Some(q) => WiebeTarget::HeatInputJ(c.real(&keys::PRESSURE_WIEBE_HEAT_INPUT_J, q)?),
                None => WiebeTarget::PeakPa(
                    c.real_in(
                        &keys::PRESSURE_WIEBE_PEAK_BAR,
                        p.wiebe_peak_bar,
                        p_in / BAR * cr.powf(1.0),
                        400.0,
                    )? * BAR,
                ),
            };
            let w = Wiebe {
                start_deg: c.real(&keys::PRESSURE_WIEBE_START_DEG, p.wiebe_start_deg)?,
                duration_deg: c.real(&keys::PRESSURE_WIEBE_DURATION_DEG, p.wiebe_duration_deg)?,
                shape: c.real(&keys::PRESSURE_WIEBE_SHAPE, p.wiebe_shape)?,
                efficiency: c.real(&keys::PRESSURE_WIEBE_EFFICIENCY, p.wiebe_efficiency)?,
                gamma: c.real(&keys::PRESSURE_WIEBE_GAMMA, p.wiebe_gamma)?,
                target,
            };
            CylinderPressure::wiebe(cylinder, p_in, p_ex, &w)
        }
        _ => {
            let rel = p.file.as_deref().ok_or_else(|| {
                c.fail(
                    &keys::PRESSURE_FILE.path(),
                    "(missing)",
                    "a CSV file path, required when pressure.kind = \"csv\"",
                )
            })?;
            let (shown, t) = read_data(lp, reader, &keys::PRESSURE_FILE, rel)?;
            pressure_trace_csv(&shown, &t)?
        }
    };

    let n = &f.numerics;
    let step = c.real(&keys::NUMERICS_CRANK_STEP_DEG, n.crank_step_deg)?;
    let per = 720.0 / step;
    if (per - per.round()).abs() > 1e-9 {
        return Err(c.fail(
            &keys::NUMERICS_CRANK_STEP_DEG.path(),
            step,
            "0.05 … 5 deg, dividing 720° into a whole number of steps",
        ));
    }
    let numerics = NumericsParams {
        crank_step_deg: step,
        nodes_x: c.int(&keys::NUMERICS_NODES_X, n.nodes_x)?,
        nodes_theta: c.int(&keys::NUMERICS_NODES_THETA, n.nodes_theta)?,
        max_cycles: c.int(&keys::NUMERICS_MAX_CYCLES, n.max_cycles)?,
        periodicity_tol: c.real(&keys::NUMERICS_PERIODICITY_TOL, n.periodicity_tol)?,
        balance_tol: c.real(&keys::NUMERICS_BALANCE_TOL, n.balance_tol)?,
    };
    let g = &f.gas;
    let tlc = c.real_in(
        &keys::GAS_TOP_LAND_CLEARANCE_MM,
        g.top_land_clearance_mm,
        0.0,
        0.9 * d_mm,
    )?;
    let slc = c.real_in(
        &keys::GAS_SECOND_LAND_CLEARANCE_MM,
        g.second_land_clearance_mm,
        0.0,
        0.9 * d_mm,
    )?;
    let gas = crate::physics::gas::GasGeometry {
        bore_m: engine.bore_m,
        ring_face_width_m: b_m,
        ring_radial_thickness_m: d_m,
        top_land_height_m: c.real(&keys::GAS_TOP_LAND_HEIGHT_MM, g.top_land_height_mm)? * 1e-3,
        top_land_clearance_m: tlc * 1e-3,
        side_clearance_m: c.real(&keys::GAS_SIDE_CLEARANCE_UM, g.side_clearance_um)? * 1e-6,
        flank_residual_height_m: c.real_in(
            &keys::GAS_FLANK_RESIDUAL_UM,
            g.flank_residual_um,
            0.0,
            0.5 * g.side_clearance_um.max(0.0),
        )? * 1e-6,
        upper_flank_length_m: (d_mm - tlc) * 1e-3,
        lower_flank_length_m: (d_mm - slc) * 1e-3,
        groove_back_clearance_m: c.real(
            &keys::GAS_GROOVE_BACK_CLEARANCE_MM,
            g.groove_back_clearance_mm,
        )? * 1e-3,
        second_land_height_m: c.real(&keys::GAS_SECOND_LAND_HEIGHT_MM, g.second_land_height_mm)?
            * 1e-3,
        second_land_clearance_m: slc * 1e-3,
        ring_gap_closed_m: closed_mm.max(1e-6) * 1e-3,
        ring_gap_depth_m: c.real_in(
            &keys::GAS_RING_GAP_DEPTH_MM,
            g.ring_gap_depth_mm,
            0.0,
            d_mm,
        )? * 1e-3,
        second_ring_gap_m: c.real(&keys::GAS_SECOND_RING_GAP_MM, g.second_ring_gap_mm)? * 1e-3,
        second_ring_gap_depth_m: c.real(
            &keys::GAS_SECOND_RING_GAP_DEPTH_MM,
            g.second_ring_gap_depth_mm,
        )? * 1e-3,
        top_land_temperature_k: c.real(&keys::GAS_TOP_LAND_TEMP_C, g.top_land_temp_c)? + C_TO_K,
        groove_temperature_k: c.real(&keys::GAS_GROOVE_TEMP_C, g.groove_temp_c)? + C_TO_K,
        second_land_temperature_k: c.real(&keys::GAS_SECOND_LAND_TEMP_C, g.second_land_temp_c)?
            + C_TO_K,
        crankcase_temperature_k: c.real(&keys::GAS_CRANKCASE_TEMP_C, g.crankcase_temp_c)? + C_TO_K,
        gamma: c.real(&keys::GAS_GAMMA, g.gamma)?,
        r_gas_j_per_kg_k: c.real(&keys::GAS_GAS_CONSTANT_J_KG_K, g.gas_constant_j_kg_k)?,
        viscosity: crate::physics::gas::Sutherland::AIR,
    };
    gas.validate()
        .map_err(|e| c.fail("gas", "(geometry)", e.to_string()))?;
    let model_name = c.choice(&keys::MODEL_KIND, &f.model.kind)?;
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
        cavitation,
        oil_supply_m,
        oil_supply_profile,
        oil_transport,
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
        friction: FrictionLaw {
            eyring_stress_pa: tau0,
            asperity_shear: zeta,
            shear,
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
                    &keys::LINER_THERMAL_GROWTH_UM.path(),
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
