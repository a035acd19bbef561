//! The preset file schema: TOML sections and keys with their units in the
//! key names. Every key is optional; a missing key takes the default shown
//! here (the Honda CRF450R motored case, see `presets/crf450r_motored.toml`
//! for the sources). Unknown keys are rejected.

use serde::{Deserialize, Serialize};

/// A whole preset file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
#[serde(default, deny_unknown_fields)]
pub struct PresetFile {
    /// Free text shown by the tools.
    pub description: String,
    pub engine: EngineSection,
    pub ring: RingSection,
    pub liner: LinerSection,
    pub lubricant: LubricantSection,
    pub temperature: TemperatureSection,
    pub surface: SurfaceSection,
    pub pressure: PressureSection,
    pub numerics: NumericsSection,
    pub model: ModelSection,
    pub gas: GasSection,
}

/// `[engine]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct EngineSection {
    pub bore_mm: f64,
    pub stroke_mm: f64,
    pub conrod_mm: f64,
    pub speed_rpm: f64,
    pub compression_ratio: f64,
}

impl Default for EngineSection {
    fn default() -> Self {
        Self {
            bore_mm: 96.0,
            stroke_mm: 62.1,
            conrod_mm: 107.0,
            speed_rpm: 2000.0,
            compression_ratio: 12.0,
        }
    }
}

/// `[ring]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct RingSection {
    pub face_width_mm: f64,
    pub radial_thickness_mm: f64,
    pub free_gap_mm: f64,
    pub closed_gap_mm: f64,
    pub crown_height_um: f64,
    pub profile_offset_mm: f64,
    /// Optional measured face profile: CSV with columns `x_mm, h_um`,
    /// relative to the preset file.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub profile_csv: Option<String>,
    pub youngs_modulus_gpa: f64,
    pub poisson: f64,
    pub density_kg_m3: f64,
    /// Modal damping ratio of the ring's flexible modes (flexible models).
    pub modal_damping_ratio: f64,
    /// Optional: set the elastic pressure directly instead of from the gaps.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub elastic_pressure_mpa: Option<f64>,
    /// Optional: set the tangential tension F_t (p_e = 2 F_t / (B b)).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub tangential_tension_n: Option<f64>,
    /// Installed contact-pressure distribution of the ring's free shape:
    /// Fourier orders n of p_e(θ) = p̄_e (1 + Σ a_n cos n θ), θ from the
    /// gap (empty: the uniform-pressure ring).
    pub pressure_orders: Vec<i64>,
    /// Their relative amplitudes a_n (−, fractions of the mean p̄_e).
    pub pressure_amplitudes: Vec<f64>,
}

impl Default for RingSection {
    fn default() -> Self {
        Self {
            face_width_mm: 1.15,
            radial_thickness_mm: 3.5,
            free_gap_mm: 10.5,
            closed_gap_mm: 0.25,
            crown_height_um: 8.0,
            profile_offset_mm: 0.0,
            profile_csv: None,
            youngs_modulus_gpa: 203.0,
            poisson: 0.3,
            density_kg_m3: 7850.0,
            modal_damping_ratio: 0.05,
            elastic_pressure_mpa: None,
            tangential_tension_n: None,
            pressure_orders: vec![],
            pressure_amplitudes: vec![],
        }
    }
}

/// A per-order list: one value per order (constant along the stroke), or
/// one row per order with one value per axial station
/// (`liner.out_of_round_z_mm`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum PerOrder {
    /// One value per order.
    Constant(Vec<f64>),
    /// One row per order, one column per axial station.
    Tabulated(Vec<Vec<f64>>),
}

impl Default for PerOrder {
    fn default() -> Self {
        Self::Constant(vec![])
    }
}

impl PerOrder {
    /// Number of orders given.
    pub fn len(&self) -> usize {
        match self {
            Self::Constant(v) => v.len(),
            Self::Tabulated(v) => v.len(),
        }
    }

    /// Whether no order is given.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

impl From<Vec<f64>> for PerOrder {
    fn from(v: Vec<f64>) -> Self {
        Self::Constant(v)
    }
}

/// `[liner]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct LinerSection {
    pub youngs_modulus_gpa: f64,
    pub poisson: f64,
    /// Bore distortion: Fourier orders n (2…12) of the bore radius
    /// deviation Σ a_n cos(n (θ − φ_n)), θ from the ring gap.
    pub out_of_round_orders: Vec<i64>,
    /// Their amplitudes a_n (µm, radius): one per order, or one row per
    /// order over the axial stations `out_of_round_z_mm`.
    pub out_of_round_amplitudes_um: PerOrder,
    /// Their phases φ_n (deg): none, one per order, or one row per order
    /// over the axial stations.
    pub out_of_round_phases_deg: PerOrder,
    /// Axial stations (mm below the ring's TDC position) of tabulated
    /// amplitudes, phases and growth; empty: constant along the stroke.
    pub out_of_round_z_mm: Vec<f64>,
    /// Radial thermal growth of the bore (order 0, µm): none, one value,
    /// or one per axial station.
    pub thermal_growth_um: Vec<f64>,
    /// Optional measured distortion map: CSV with columns `theta_deg, z_mm,
    /// dr_um` on a full θ × z grid, relative to the preset file; its mean
    /// at each z is taken as thermal growth, its first harmonic dropped.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub distortion_map_csv: Option<String>,
}

impl Default for LinerSection {
    fn default() -> Self {
        Self {
            youngs_modulus_gpa: 203.0,
            poisson: 0.3,
            out_of_round_orders: vec![],
            out_of_round_amplitudes_um: PerOrder::default(),
            out_of_round_phases_deg: PerOrder::default(),
            out_of_round_z_mm: vec![],
            thermal_growth_um: vec![],
            distortion_map_csv: None,
        }
    }
}

/// `[lubricant]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct LubricantSection {
    pub viscosity_mpas: f64,
    pub density_kg_m3: f64,
    pub reference_temp_c: f64,
    pub pressure_viscosity_1_pa: f64,
    pub temperature_viscosity_1_k: f64,
    pub thermal_expansion_1_k: f64,
    pub cavitation_pressure_bar: f64,
    pub piezo_viscous: bool,
    /// Couette shear law: "newtonian" (seed eq. 16) or "eyring".
    pub shear_model: String,
    /// "swift_stieber" or "mass_conserving" (Elrod–Adams / JFO).
    pub cavitation_model: String,
    /// Oil film on the liner ahead of the ring (µm), mass-conserving film
    /// only; absent: a fully flooded inlet.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub oil_supply_um: Option<f64>,
    /// Oil film on the liner along the stroke (CSV z_mm, h_oil_um), instead
    /// of `oil_supply_um`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub oil_supply_csv: Option<String>,
    /// Oil transport along the liner (mass-conserving film): the ring reads
    /// the liner's film ahead and leaves its own behind.
    pub oil_transport: bool,
    /// Film the oil control ring leaves on the liner wherever it passes
    /// (µm), with oil transport.
    pub oil_control_supply_um: f64,
    /// Distance of the oil control ring below the top ring (mm), with oil
    /// transport.
    pub oil_control_offset_mm: f64,
}

impl Default for LubricantSection {
    fn default() -> Self {
        Self {
            viscosity_mpas: 10.0,
            density_kg_m3: 806.0,
            reference_temp_c: 110.0,
            pressure_viscosity_1_pa: 2e-8,
            temperature_viscosity_1_k: 0.04,
            thermal_expansion_1_k: 6.4e-4,
            cavitation_pressure_bar: 0.0,
            piezo_viscous: true,
            shear_model: "newtonian".into(),
            cavitation_model: "swift_stieber".into(),
            oil_supply_um: None,
            oil_supply_csv: None,
            oil_transport: false,
            oil_control_supply_um: 1.0,
            oil_control_offset_mm: 7.0,
        }
    }
}

/// `[temperature]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct TemperatureSection {
    pub liner_tdc_c: f64,
    pub liner_bdc_c: f64,
}

impl Default for TemperatureSection {
    fn default() -> Self {
        Self {
            liner_tdc_c: 110.0,
            liner_bdc_c: 90.0,
        }
    }
}

/// `[surface]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SurfaceSection {
    pub sigma_um: f64,
    pub xi_kappa_sigma: f64,
    pub sigma_over_kappa: f64,
    pub eyring_stress_mpa: f64,
    pub asperity_shear: f64,
    /// "polynomial" (seed eqs. 9, 14) or "exact".
    pub gt_functions: String,
    /// Local elastic deflection of ring face and liner under the film and
    /// asperity pressure (elastohydrodynamics); false: rigid surfaces.
    pub elastic_deflection: bool,
}

impl Default for SurfaceSection {
    fn default() -> Self {
        Self {
            sigma_um: 0.4,
            xi_kappa_sigma: 0.00369,
            sigma_over_kappa: 0.0854,
            eyring_stress_mpa: 2.0,
            asperity_shear: 0.17,
            gt_functions: "polynomial".into(),
            elastic_deflection: false,
        }
    }
}

/// `[pressure]`: the chamber pressure trace.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct PressureSection {
    /// "motored", "wiebe" or "csv".
    pub kind: String,
    pub intake_pressure_bar: f64,
    pub exhaust_pressure_bar: f64,
    pub crankcase_pressure_bar: f64,
    /// Motored: polytropic exponent n.
    pub polytropic_exponent: f64,
    /// csv: file with `crank_deg` and `pressure_<unit>` columns, relative
    /// to the preset.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub file: Option<String>,
    /// Wiebe: start of combustion (deg).
    pub wiebe_start_deg: f64,
    /// Wiebe: duration (deg).
    pub wiebe_duration_deg: f64,
    /// Wiebe: shape factor m.
    pub wiebe_shape: f64,
    /// Wiebe: efficiency parameter a.
    pub wiebe_efficiency: f64,
    /// Wiebe: ratio of specific heats of the charge.
    pub wiebe_gamma: f64,
    /// Wiebe: target peak pressure (bar); used unless heat input is set.
    pub wiebe_peak_bar: f64,
    /// Wiebe: heat released per cycle (J), instead of a peak.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub wiebe_heat_input_j: Option<f64>,
}

impl Default for PressureSection {
    fn default() -> Self {
        Self {
            kind: "motored".into(),
            intake_pressure_bar: 1.0,
            exhaust_pressure_bar: 1.0,
            crankcase_pressure_bar: 1.01325,
            polytropic_exponent: 1.3,
            file: None,
            wiebe_start_deg: -15.0,
            wiebe_duration_deg: 50.0,
            wiebe_shape: 2.0,
            wiebe_efficiency: 5.0,
            wiebe_gamma: 1.32,
            wiebe_peak_bar: 60.0,
            wiebe_heat_input_j: None,
        }
    }
}

/// `[numerics]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct NumericsSection {
    pub crank_step_deg: f64,
    pub nodes_x: i64,
    pub nodes_theta: i64,
    pub max_cycles: i64,
    pub periodicity_tol: f64,
    pub balance_tol: f64,
}

impl Default for NumericsSection {
    fn default() -> Self {
        Self {
            crank_step_deg: 1.0,
            nodes_x: 81,
            nodes_theta: 36,
            max_cycles: 8,
            periodicity_tol: 1e-3,
            balance_tol: 1e-6,
        }
    }
}

/// `[model]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ModelSection {
    /// "rigid", "flexible" or "blowby".
    pub kind: String,
}

impl Default for ModelSection {
    fn default() -> Self {
        Self {
            kind: "rigid".into(),
        }
    }
}

/// `[gas]`: the crevice network of the blow-by model (iii). Bore, ring
/// face width, radial thickness and closed gap come from `[engine]` and
/// `[ring]`; the flank path lengths follow from the ring's radial thickness
/// less the land clearance.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct GasSection {
    pub top_land_height_mm: f64,
    pub top_land_clearance_mm: f64,
    /// Axial side clearance of the ring in its groove (µm).
    pub side_clearance_um: f64,
    /// Residual height of a flank the ring sits on (roughness) (µm).
    pub flank_residual_um: f64,
    pub groove_back_clearance_mm: f64,
    pub second_land_height_mm: f64,
    pub second_land_clearance_mm: f64,
    /// Radial depth of the top ring's end-gap orifice (mm).
    pub ring_gap_depth_mm: f64,
    pub second_ring_gap_mm: f64,
    pub second_ring_gap_depth_mm: f64,
    pub top_land_temp_c: f64,
    pub groove_temp_c: f64,
    pub second_land_temp_c: f64,
    pub crankcase_temp_c: f64,
    pub gamma: f64,
    pub gas_constant_j_kg_k: f64,
}

impl Default for GasSection {
    fn default() -> Self {
        Self {
            top_land_height_mm: 4.5,
            top_land_clearance_mm: 0.40,
            side_clearance_um: 40.0,
            flank_residual_um: 1.0,
            groove_back_clearance_mm: 0.5,
            second_land_height_mm: 4.0,
            second_land_clearance_mm: 0.30,
            ring_gap_depth_mm: 0.40,
            second_ring_gap_mm: 0.30,
            second_ring_gap_depth_mm: 0.30,
            top_land_temp_c: 226.85,
            groove_temp_c: 206.85,
            second_land_temp_c: 176.85,
            crankcase_temp_c: 96.85,
            gamma: 1.4,
            gas_constant_j_kg_k: 287.05,
        }
    }
}
