//! The keys of `[engine]`, `[ring]` and `[liner]`: the engine, the ring and the bore.

use super::{Key, Kind, Start};
use crate::preset::bore_input::{MAX_AMPLITUDE_UM, MAX_GROWTH_UM};

/// `engine.bore_mm`.
pub const ENGINE_BORE_MM: Key = Key {
    section: "engine",
    name: "bore_mm",
    label: "Bore",
    tooltip: "Cylinder bore diameter B.",
    unit: "mm",
    kind: Kind::Real {
        lo: 20.0,
        hi: 500.0,
        open_lo: true,
    },
    rule: None,
    optional: None,
};

/// `engine.stroke_mm`.
pub const ENGINE_STROKE_MM: Key = Key {
    section: "engine",
    name: "stroke_mm",
    label: "Stroke",
    tooltip: "Piston stroke (twice the crank radius).",
    unit: "mm",
    kind: Kind::Real {
        lo: 10.0,
        hi: 600.0,
        open_lo: true,
    },
    rule: None,
    optional: None,
};

/// `engine.conrod_mm`.
pub const ENGINE_CONROD_MM: Key = Key {
    section: "engine",
    name: "conrod_mm",
    label: "Con-rod length",
    tooltip: "Connecting-rod length, centre to centre.",
    unit: "mm",
    kind: Kind::Real {
        lo: 0.0,
        hi: 3000.0,
        open_lo: true,
    },
    rule: Some("more than 1.5 × the crank radius"),
    optional: None,
};

/// `engine.speed_rpm`.
pub const ENGINE_SPEED_RPM: Key = Key {
    section: "engine",
    name: "speed_rpm",
    label: "Speed",
    tooltip: "Crankshaft speed.",
    unit: "rpm",
    kind: Kind::Real {
        lo: 100.0,
        hi: 20000.0,
        open_lo: false,
    },
    rule: None,
    optional: None,
};

/// `engine.compression_ratio`.
pub const ENGINE_COMPRESSION_RATIO: Key = Key {
    section: "engine",
    name: "compression_ratio",
    label: "Compression ratio",
    tooltip: "Geometric compression ratio (−).",
    unit: "",
    kind: Kind::Real {
        lo: 1.5,
        hi: 30.0,
        open_lo: true,
    },
    rule: None,
    optional: None,
};

/// `ring.face_width_mm`.
pub const RING_FACE_WIDTH_MM: Key = Key {
    section: "ring",
    name: "face_width_mm",
    label: "Face width b",
    tooltip: "Axial height of the ring face.",
    unit: "mm",
    kind: Kind::Real {
        lo: 0.2,
        hi: 10.0,
        open_lo: true,
    },
    rule: None,
    optional: None,
};

/// `ring.radial_thickness_mm`.
pub const RING_RADIAL_THICKNESS_MM: Key = Key {
    section: "ring",
    name: "radial_thickness_mm",
    label: "Radial thickness d",
    tooltip: "Radial wall thickness of the ring.",
    unit: "mm",
    kind: Kind::Real {
        lo: 0.3,
        hi: 125.0,
        open_lo: true,
    },
    rule: Some("up to a quarter of the bore"),
    optional: None,
};

/// `ring.free_gap_mm`.
pub const RING_FREE_GAP_MM: Key = Key {
    section: "ring",
    name: "free_gap_mm",
    label: "Free end gap",
    tooltip: "End gap of the uninstalled ring; with the closed gap it sets the elastic pressure.",
    unit: "mm",
    kind: Kind::Real {
        lo: 0.0,
        hi: 500.0,
        open_lo: true,
    },
    rule: Some("more than ring.closed_gap_mm"),
    optional: None,
};

/// `ring.closed_gap_mm`.
pub const RING_CLOSED_GAP_MM: Key = Key {
    section: "ring",
    name: "closed_gap_mm",
    label: "Closed end gap",
    tooltip: "End gap of the ring installed in the bore.",
    unit: "mm",
    kind: Kind::Real {
        lo: 0.0,
        hi: 50.0,
        open_lo: false,
    },
    rule: Some("up to a tenth of the bore"),
    optional: None,
};

/// `ring.crown_height_um`.
pub const RING_CROWN_HEIGHT_UM: Key = Key {
    section: "ring",
    name: "crown_height_um",
    label: "Crown height",
    tooltip: "Barrel crown of the face profile over half the face width.",
    unit: "µm",
    kind: Kind::Real {
        lo: 0.0,
        hi: 200.0,
        open_lo: false,
    },
    rule: None,
    optional: None,
};

/// `ring.profile_offset_mm`.
pub const RING_PROFILE_OFFSET_MM: Key = Key {
    section: "ring",
    name: "profile_offset_mm",
    label: "Profile offset",
    tooltip: "Axial offset of the crown from the face centre.",
    unit: "mm",
    kind: Kind::Real {
        lo: -5.0,
        hi: 5.0,
        open_lo: false,
    },
    rule: Some("within the face width"),
    optional: None,
};

/// `ring.profile_csv`.
pub const RING_PROFILE_CSV: Key = Key {
    section: "ring",
    name: "profile_csv",
    label: "Measured profile CSV",
    tooltip: "Optional measured face profile (columns x_mm, h_um), relative to the preset.",
    unit: "",
    kind: Kind::File,
    rule: None,
    optional: Some(Start::Text("profile.csv")),
};

/// `ring.youngs_modulus_gpa`.
pub const RING_YOUNGS_MODULUS_GPA: Key = Key {
    section: "ring",
    name: "youngs_modulus_gpa",
    label: "Ring Young's modulus",
    tooltip: "Elastic modulus E2 of the ring.",
    unit: "GPa",
    kind: Kind::Real {
        lo: 10.0,
        hi: 1000.0,
        open_lo: true,
    },
    rule: None,
    optional: None,
};

/// `ring.poisson`.
pub const RING_POISSON: Key = Key {
    section: "ring",
    name: "poisson",
    label: "Ring Poisson's ratio",
    tooltip: "Poisson's ratio ν2 of the ring (−).",
    unit: "",
    kind: Kind::Real {
        lo: 0.0,
        hi: 0.499,
        open_lo: false,
    },
    rule: None,
    optional: None,
};

/// `ring.density_kg_m3`.
pub const RING_DENSITY_KG_M3: Key = Key {
    section: "ring",
    name: "density_kg_m3",
    label: "Ring density",
    tooltip: "Density ρ2 of the ring material.",
    unit: "kg/m³",
    kind: Kind::Real {
        lo: 500.0,
        hi: 25000.0,
        open_lo: true,
    },
    rule: None,
    optional: None,
};

/// `ring.modal_damping_ratio`.
pub const RING_MODAL_DAMPING_RATIO: Key = Key {
    section: "ring",
    name: "modal_damping_ratio",
    label: "Modal damping",
    tooltip: "Damping ratio of the flexible ring modes (−).",
    unit: "",
    kind: Kind::Real {
        lo: 0.0,
        hi: 1.0,
        open_lo: false,
    },
    rule: None,
    optional: None,
};

/// `ring.elastic_pressure_mpa`.
pub const RING_ELASTIC_PRESSURE_MPA: Key = Key {
    section: "ring",
    name: "elastic_pressure_mpa",
    label: "Elastic pressure",
    tooltip: "Optional: the ring's elastic (tension) pressure p_e, instead of from the gaps.",
    unit: "MPa",
    kind: Kind::Real {
        lo: 0.0,
        hi: 10.0,
        open_lo: true,
    },
    rule: None,
    optional: Some(Start::Real(0.2)),
};

/// `ring.tangential_tension_n`.
pub const RING_TANGENTIAL_TENSION_N: Key = Key {
    section: "ring",
    name: "tangential_tension_n",
    label: "Tangential tension",
    tooltip: "Optional: tangential tension F_t; p_e = 2 F_t / (B b).",
    unit: "N",
    kind: Kind::Real {
        lo: 0.0,
        hi: 1000.0,
        open_lo: true,
    },
    rule: None,
    optional: Some(Start::Real(10.0)),
};

/// `ring.pressure_orders`.
pub const RING_PRESSURE_ORDERS: Key = Key {
    section: "ring",
    name: "pressure_orders",
    label: "Pressure orders n",
    tooltip: "Fourier orders (2…12) of the installed contact pressure p_e(θ) = p̄_e (1 + Σ a_n cos nθ), θ from the gap; empty: uniform pressure. Only the flexible ring resolves it.",
    unit: "",
    kind: Kind::Ints { lo: 2, hi: 12 },
    rule: None,
    optional: None,
};

/// `ring.pressure_amplitudes`.
pub const RING_PRESSURE_AMPLITUDES: Key = Key {
    section: "ring",
    name: "pressure_amplitudes",
    label: "Pressure amplitudes a_n",
    tooltip: "Relative amplitudes a_n (fractions of the mean p̄_e), one per order; 1 + Σ a_n cos nθ must stay ≥ 0.05.",
    unit: "",
    kind: Kind::Reals { lo: -0.9, hi: 0.9, open_lo: false },
    rule: Some("fraction of the mean pressure"),
    optional: None,
};

/// `liner.youngs_modulus_gpa`.
pub const LINER_YOUNGS_MODULUS_GPA: Key = Key {
    section: "liner",
    name: "youngs_modulus_gpa",
    label: "Liner Young's modulus",
    tooltip: "Elastic modulus E1 of the liner.",
    unit: "GPa",
    kind: Kind::Real {
        lo: 10.0,
        hi: 1000.0,
        open_lo: true,
    },
    rule: None,
    optional: None,
};

/// `liner.poisson`.
pub const LINER_POISSON: Key = Key {
    section: "liner",
    name: "poisson",
    label: "Liner Poisson's ratio",
    tooltip: "Poisson's ratio ν1 of the liner (−).",
    unit: "",
    kind: Kind::Real {
        lo: 0.0,
        hi: 0.499,
        open_lo: false,
    },
    rule: None,
    optional: None,
};

/// `liner.out_of_round_orders`.
pub const LINER_OUT_OF_ROUND_ORDERS: Key = Key {
    section: "liner",
    name: "out_of_round_orders",
    label: "Distortion orders n",
    tooltip: "Fourier orders (2…12) of the bore radius deviation Σ a_n cos(n(θ − φ_n)), θ from the ring gap. Order 1 (a shift of the bore axis) is followed by the floating ring; order 0 is the thermal growth.",
    unit: "",
    kind: Kind::Ints { lo: 2, hi: 12 },
    rule: Some("order 1 is a shift of the bore axis, which the floating ring follows; order 0 is liner.thermal_growth_um"),
    optional: None,
};

/// `liner.out_of_round_amplitudes_um`.
pub const LINER_OUT_OF_ROUND_AMPLITUDES_UM: Key = Key {
    section: "liner",
    name: "out_of_round_amplitudes_um",
    label: "Distortion amplitudes",
    tooltip: "Radius amplitudes a_n: one per order (constant along the stroke), or one row per order over the axial stations, e.g. [18, 9], [12, 6], [5, 2].",
    unit: "µm",
    kind: Kind::Table { lo: -MAX_AMPLITUDE_UM, hi: MAX_AMPLITUDE_UM, open_lo: false },
    rule: None,
    optional: None,
};

/// `liner.out_of_round_phases_deg`.
pub const LINER_OUT_OF_ROUND_PHASES_DEG: Key = Key {
    section: "liner",
    name: "out_of_round_phases_deg",
    label: "Distortion phases",
    tooltip:
        "Phases φ_n: none (all zero), one per order, or one row per order over the axial stations.",
    unit: "°",
    kind: Kind::Table {
        lo: -360.0,
        hi: 360.0,
        open_lo: false,
    },
    rule: None,
    optional: None,
};

/// `liner.out_of_round_z_mm`.
pub const LINER_OUT_OF_ROUND_Z_MM: Key = Key {
    section: "liner",
    name: "out_of_round_z_mm",
    label: "Distortion stations z",
    tooltip: "Axial stations (ring travel below its TDC position) of tabulated amplitudes, phases and growth; linear between them, constant beyond. Empty: constant along the stroke.",
    unit: "mm",
    kind: Kind::Reals { lo: 0.0, hi: 600.0, open_lo: false },
    rule: Some("the ring's travel below its TDC position, up to the stroke"),
    optional: None,
};

/// `liner.thermal_growth_um`.
pub const LINER_THERMAL_GROWTH_UM: Key = Key {
    section: "liner",
    name: "thermal_growth_um",
    label: "Thermal growth",
    tooltip: "Radial growth of the bore (order 0): none, one value or one per axial station. It opens the ring and lowers its elastic pressure by 2 E I g₀/(3 b R⁴).",
    unit: "µm",
    kind: Kind::Reals { lo: -MAX_GROWTH_UM, hi: MAX_GROWTH_UM, open_lo: false },
    rule: None,
    optional: None,
};

/// `liner.distortion_map_csv`.
pub const LINER_DISTORTION_MAP_CSV: Key = Key {
    section: "liner",
    name: "distortion_map_csv",
    label: "Distortion map CSV",
    tooltip: "Optional measured map (columns theta_deg, z_mm, dr_um on a full grid), relative to the preset; its mean at each z is the thermal growth, its first harmonic is dropped.",
    unit: "",
    kind: Kind::File,
    rule: None,
    optional: Some(Start::Text("distortion.csv")),
};
