//! The keys of `[lubricant]`, `[temperature]` and `[surface]`: the oil film and the surfaces.

use super::{Key, Kind, Start};
use crate::physics::lubricant::ETA_INF_PA_S;

/// `lubricant.viscosity_mpas`.
pub const LUBRICANT_VISCOSITY_MPAS: Key = Key {
    section: "lubricant",
    name: "viscosity_mpas",
    label: "Viscosity η0",
    tooltip: "Dynamic viscosity at the reference temperature and atmospheric pressure.",
    unit: "mPa·s",
    kind: Kind::Real {
        lo: ETA_INF_PA_S * 1e3 * 1.01,
        hi: 1e5,
        open_lo: true,
    },
    rule: Some("above Houpert's η∞ = 0.0631 mPa·s"),
    optional: None,
};

/// `lubricant.density_kg_m3`.
pub const LUBRICANT_DENSITY_KG_M3: Key = Key {
    section: "lubricant",
    name: "density_kg_m3",
    label: "Density ρ0",
    tooltip: "Lubricant density at the reference state.",
    unit: "kg/m³",
    kind: Kind::Real {
        lo: 300.0,
        hi: 2000.0,
        open_lo: true,
    },
    rule: None,
    optional: None,
};

/// `lubricant.reference_temp_c`.
pub const LUBRICANT_REFERENCE_TEMP_C: Key = Key {
    section: "lubricant",
    name: "reference_temp_c",
    label: "Reference temperature",
    tooltip: "Temperature at which η0 and ρ0 are given.",
    unit: "°C",
    kind: Kind::Real {
        lo: -40.0,
        hi: 300.0,
        open_lo: false,
    },
    rule: None,
    optional: None,
};

/// `lubricant.pressure_viscosity_1_pa`.
pub const LUBRICANT_PRESSURE_VISCOSITY_1_PA: Key = Key {
    section: "lubricant",
    name: "pressure_viscosity_1_pa",
    label: "Pressure–viscosity α0",
    tooltip: "Barus/Houpert pressure–viscosity coefficient.",
    unit: "1/Pa",
    kind: Kind::Real {
        lo: 0.0,
        hi: 1e-7,
        open_lo: false,
    },
    rule: None,
    optional: None,
};

/// `lubricant.temperature_viscosity_1_k`.
pub const LUBRICANT_TEMPERATURE_VISCOSITY_1_K: Key = Key {
    section: "lubricant",
    name: "temperature_viscosity_1_k",
    label: "Temperature–viscosity β0",
    tooltip: "Viscosity–temperature coefficient.",
    unit: "1/K",
    kind: Kind::Real {
        lo: 0.0,
        hi: 0.2,
        open_lo: false,
    },
    rule: None,
    optional: None,
};

/// `lubricant.thermal_expansion_1_k`.
pub const LUBRICANT_THERMAL_EXPANSION_1_K: Key = Key {
    section: "lubricant",
    name: "thermal_expansion_1_k",
    label: "Thermal expansion γ",
    tooltip: "Volumetric thermal expansion of the lubricant.",
    unit: "1/K",
    kind: Kind::Real {
        lo: 0.0,
        hi: 0.01,
        open_lo: false,
    },
    rule: None,
    optional: None,
};

/// `lubricant.cavitation_pressure_bar`.
pub const LUBRICANT_CAVITATION_PRESSURE_BAR: Key = Key {
    section: "lubricant",
    name: "cavitation_pressure_bar",
    label: "Cavitation pressure",
    tooltip: "Absolute pressure at which the film cavitates.",
    unit: "bar",
    kind: Kind::Real {
        lo: 0.0,
        hi: 5.0,
        open_lo: false,
    },
    rule: Some("absolute"),
    optional: None,
};

/// `lubricant.piezo_viscous`.
pub const LUBRICANT_PIEZO_VISCOUS: Key = Key {
    section: "lubricant",
    name: "piezo_viscous",
    label: "Piezo-viscous film",
    tooltip: "Compressible, pressure-dependent viscosity; off: isoviscous, incompressible.",
    unit: "",
    kind: Kind::Flag,
    rule: None,
    optional: None,
};

/// `lubricant.shear_model`.
pub const LUBRICANT_SHEAR_MODEL: Key = Key {
    section: "lubricant",
    name: "shear_model",
    label: "Shear law",
    tooltip: "Couette shear of the film: Newtonian ηU/h (the seed's), or Eyring τ0·asinh(ηU/(hτ0)) with τ0 = surface.eyring_stress_mpa, which bounds the shear of a piezo-viscous film at high pressure.",
    unit: "",
    kind: Kind::Choice(&["newtonian", "eyring"]),
    rule: Some("eyring needs surface.eyring_stress_mpa above 0"),
    optional: None,
};

/// `lubricant.cavitation_model`.
pub const LUBRICANT_CAVITATION_MODEL: Key = Key {
    section: "lubricant",
    name: "cavitation_model",
    label: "Cavitation model",
    tooltip: "Swift–Stieber (Reynolds) exit condition, or the mass-conserving Elrod–Adams film (rupture and reformation, starvation).",
    unit: "",
    kind: Kind::Choice(&["swift_stieber", "mass_conserving"]),
    rule: None,
    optional: None,
};

/// `lubricant.oil_supply_um`.
pub const LUBRICANT_OIL_SUPPLY_UM: Key = Key {
    section: "lubricant",
    name: "oil_supply_um",
    label: "Oil supply",
    tooltip: "Optional: oil film on the liner ahead of the ring (mass-conserving film); not set: a fully flooded inlet.",
    unit: "µm",
    kind: Kind::Real {
        lo: 0.0,
        hi: 1000.0,
        open_lo: true,
    },
    rule: None,
    optional: Some(Start::Real(0.3)),
};

/// `lubricant.oil_supply_csv`.
pub const LUBRICANT_OIL_SUPPLY_CSV: Key = Key {
    section: "lubricant",
    name: "oil_supply_csv",
    label: "Oil supply profile CSV",
    tooltip: "Optional: the oil film on the liner along the stroke (columns z_mm, h_oil_um; z from the ring's TDC position to BDC, h_oil 0 … 1000 µm), relative to the preset, instead of a uniform oil_supply_um (mass-conserving film, without oil transport).",
    unit: "",
    kind: Kind::File,
    rule: None,
    optional: Some(Start::Text("oil_supply.csv")),
};

/// `lubricant.oil_transport`.
pub const LUBRICANT_OIL_TRANSPORT: Key = Key {
    section: "lubricant",
    name: "oil_transport",
    label: "Oil transport",
    tooltip: "Mass-conserving film: the liner carries an oil film along the stroke; the ring reads it ahead and leaves its own behind, cycle after cycle (starting from the oil supply, or the oil control ring's film).",
    unit: "",
    kind: Kind::Flag,
    rule: None,
    optional: None,
};

/// `lubricant.oil_control_supply_um`.
pub const LUBRICANT_OIL_CONTROL_SUPPLY_UM: Key = Key {
    section: "lubricant",
    name: "oil_control_supply_um",
    label: "Oil control ring film",
    tooltip: "With oil transport: the film the oil control ring leaves on the liner wherever it passes (assumed).",
    unit: "µm",
    kind: Kind::Real {
        lo: 0.0,
        hi: 1000.0,
        open_lo: true,
    },
    rule: None,
    optional: None,
};

/// `temperature.liner_tdc_c`.
pub const TEMPERATURE_LINER_TDC_C: Key = Key {
    section: "temperature",
    name: "liner_tdc_c",
    label: "Liner at TDC",
    tooltip: "Liner (film) temperature at top dead centre; linear along the stroke.",
    unit: "°C",
    kind: Kind::Real {
        lo: -40.0,
        hi: 350.0,
        open_lo: false,
    },
    rule: None,
    optional: None,
};

/// `temperature.liner_bdc_c`.
pub const TEMPERATURE_LINER_BDC_C: Key = Key {
    section: "temperature",
    name: "liner_bdc_c",
    label: "Liner at BDC",
    tooltip: "Liner (film) temperature at bottom dead centre.",
    unit: "°C",
    kind: Kind::Real {
        lo: -40.0,
        hi: 350.0,
        open_lo: false,
    },
    rule: None,
    optional: None,
};

/// `surface.sigma_um`.
pub const SURFACE_SIGMA_UM: Key = Key {
    section: "surface",
    name: "sigma_um",
    label: "Roughness σ",
    tooltip: "Composite RMS roughness of ring and liner; λ = h/σ.",
    unit: "µm",
    kind: Kind::Real {
        lo: 0.0,
        hi: 20.0,
        open_lo: true,
    },
    rule: None,
    optional: None,
};

/// `surface.xi_kappa_sigma`.
pub const SURFACE_XI_KAPPA_SIGMA: Key = Key {
    section: "surface",
    name: "xi_kappa_sigma",
    label: "Roughness ξκσ",
    tooltip: "Asperity density × radius × σ (Greenwood–Tripp, −).",
    unit: "",
    kind: Kind::Real {
        lo: 0.0,
        hi: 1.0,
        open_lo: true,
    },
    rule: None,
    optional: None,
};

/// `surface.sigma_over_kappa`.
pub const SURFACE_SIGMA_OVER_KAPPA: Key = Key {
    section: "surface",
    name: "sigma_over_kappa",
    label: "Slope σ/κ",
    tooltip: "Roughness over asperity radius (−).",
    unit: "",
    kind: Kind::Real {
        lo: 0.0,
        hi: 1.0,
        open_lo: true,
    },
    rule: None,
    optional: None,
};

/// `surface.eyring_stress_mpa`.
pub const SURFACE_EYRING_STRESS_MPA: Key = Key {
    section: "surface",
    name: "eyring_stress_mpa",
    label: "Eyring stress τ0",
    tooltip: "Limiting shear stress of the lubricant.",
    unit: "MPa",
    kind: Kind::Real {
        lo: 0.0,
        hi: 200.0,
        open_lo: false,
    },
    rule: None,
    optional: None,
};

/// `surface.asperity_shear`.
pub const SURFACE_ASPERITY_SHEAR: Key = Key {
    section: "surface",
    name: "asperity_shear",
    label: "Asperity shear ζ",
    tooltip: "Pressure coefficient of boundary shear strength (−).",
    unit: "",
    kind: Kind::Real {
        lo: 0.0,
        hi: 1.0,
        open_lo: false,
    },
    rule: None,
    optional: None,
};

/// `surface.gt_functions`.
pub const SURFACE_GT_FUNCTIONS: Key = Key {
    section: "surface",
    name: "gt_functions",
    label: "Greenwood–Tripp F",
    tooltip: "Polynomial fits (seed eqs. 9, 14) or the exact integrals.",
    unit: "",
    kind: Kind::Choice(&["polynomial", "exact"]),
    rule: None,
    optional: None,
};

/// `surface.elastic_deflection`.
pub const SURFACE_ELASTIC_DEFLECTION: Key = Key {
    section: "surface",
    name: "elastic_deflection",
    label: "Elastic deflection (EHL)",
    tooltip: "Local elastic deflection of ring face and liner across the face (EHL); off: rigid surfaces.",
    unit: "",
    kind: Kind::Flag,
    rule: None,
    optional: None,
};

/// `lubricant.oil_control_offset_mm`.
pub const LUBRICANT_OIL_CONTROL_OFFSET_MM: Key = Key {
    section: "lubricant",
    name: "oil_control_offset_mm",
    label: "Oil control ring offset",
    tooltip: "With oil transport: how far the oil control ring sits below the top ring. It leads on the downstroke and lays its film ahead of the top ring, except over the top ring's first offset of travel below TDC, which only the top ring reaches.",
    unit: "mm",
    kind: Kind::Real {
        lo: 0.0,
        hi: 100.0,
        open_lo: true,
    },
    rule: None,
    optional: None,
};
