//! The keys of `[pressure]`, `[numerics]`, `[model]` and `[gas]`: the gas loads, the solver and the blow-by network.

use super::{Key, Kind, Start};

/// `pressure.kind`.
pub const PRESSURE_KIND: Key = Key {
    section: "pressure",
    name: "kind",
    label: "Trace",
    tooltip: "Motored (polytropic), fired (Wiebe heat release) or a CSV file.",
    unit: "",
    kind: Kind::Choice(&["motored", "wiebe", "csv"]),
    rule: None,
    optional: None,
};

/// `pressure.intake_pressure_bar`.
pub const PRESSURE_INTAKE_PRESSURE_BAR: Key = Key {
    section: "pressure",
    name: "intake_pressure_bar",
    label: "Intake pressure",
    tooltip: "Absolute pressure during intake.",
    unit: "bar",
    kind: Kind::Real {
        lo: 0.0,
        hi: 10.0,
        open_lo: true,
    },
    rule: None,
    optional: None,
};

/// `pressure.exhaust_pressure_bar`.
pub const PRESSURE_EXHAUST_PRESSURE_BAR: Key = Key {
    section: "pressure",
    name: "exhaust_pressure_bar",
    label: "Exhaust pressure",
    tooltip: "Absolute pressure during exhaust.",
    unit: "bar",
    kind: Kind::Real {
        lo: 0.0,
        hi: 10.0,
        open_lo: true,
    },
    rule: None,
    optional: None,
};

/// `pressure.crankcase_pressure_bar`.
pub const PRESSURE_CRANKCASE_PRESSURE_BAR: Key = Key {
    section: "pressure",
    name: "crankcase_pressure_bar",
    label: "Crankcase pressure",
    tooltip: "Absolute pressure below the ring.",
    unit: "bar",
    kind: Kind::Real {
        lo: 0.0,
        hi: 10.0,
        open_lo: true,
    },
    rule: None,
    optional: None,
};

/// `pressure.polytropic_exponent`.
pub const PRESSURE_POLYTROPIC_EXPONENT: Key = Key {
    section: "pressure",
    name: "polytropic_exponent",
    label: "Polytropic n",
    tooltip: "Motored: exponent of p V^n = const (−).",
    unit: "",
    kind: Kind::Real {
        lo: 1.0,
        hi: 1.67,
        open_lo: false,
    },
    rule: None,
    optional: None,
};

/// `pressure.file`.
pub const PRESSURE_FILE: Key = Key {
    section: "pressure",
    name: "file",
    label: "Trace CSV",
    tooltip: "Columns crank_deg, pressure_<unit>; relative to the preset.",
    unit: "",
    kind: Kind::File,
    rule: None,
    optional: Some(Start::Text("pressure.csv")),
};

/// `pressure.wiebe_start_deg`.
pub const PRESSURE_WIEBE_START_DEG: Key = Key {
    section: "pressure",
    name: "wiebe_start_deg",
    label: "Combustion start",
    tooltip: "Wiebe: start of heat release (crank angle).",
    unit: "°",
    kind: Kind::Real {
        lo: -90.0,
        hi: 60.0,
        open_lo: false,
    },
    rule: None,
    optional: None,
};

/// `pressure.wiebe_duration_deg`.
pub const PRESSURE_WIEBE_DURATION_DEG: Key = Key {
    section: "pressure",
    name: "wiebe_duration_deg",
    label: "Combustion duration",
    tooltip: "Wiebe: duration of heat release.",
    unit: "°",
    kind: Kind::Real {
        lo: 5.0,
        hi: 150.0,
        open_lo: false,
    },
    rule: None,
    optional: None,
};

/// `pressure.wiebe_shape`.
pub const PRESSURE_WIEBE_SHAPE: Key = Key {
    section: "pressure",
    name: "wiebe_shape",
    label: "Wiebe shape m",
    tooltip: "Wiebe shape factor (−).",
    unit: "",
    kind: Kind::Real {
        lo: 0.0,
        hi: 10.0,
        open_lo: false,
    },
    rule: None,
    optional: None,
};

/// `pressure.wiebe_efficiency`.
pub const PRESSURE_WIEBE_EFFICIENCY: Key = Key {
    section: "pressure",
    name: "wiebe_efficiency",
    label: "Wiebe efficiency a",
    tooltip: "Wiebe efficiency parameter (−).",
    unit: "",
    kind: Kind::Real {
        lo: 0.0,
        hi: 20.0,
        open_lo: true,
    },
    rule: None,
    optional: None,
};

/// `pressure.wiebe_gamma`.
pub const PRESSURE_WIEBE_GAMMA: Key = Key {
    section: "pressure",
    name: "wiebe_gamma",
    label: "Charge γ",
    tooltip: "Ratio of specific heats of the charge (−).",
    unit: "",
    kind: Kind::Real {
        lo: 1.0,
        hi: 1.67,
        open_lo: true,
    },
    rule: None,
    optional: None,
};

/// `pressure.wiebe_peak_bar`.
pub const PRESSURE_WIEBE_PEAK_BAR: Key = Key {
    section: "pressure",
    name: "wiebe_peak_bar",
    label: "Peak pressure",
    tooltip: "Wiebe: target peak pressure (unless heat input is set).",
    unit: "bar",
    kind: Kind::Real {
        lo: 1.0,
        hi: 400.0,
        open_lo: true,
    },
    rule: Some("above the compression pressure"),
    optional: None,
};

/// `pressure.wiebe_heat_input_j`.
pub const PRESSURE_WIEBE_HEAT_INPUT_J: Key = Key {
    section: "pressure",
    name: "wiebe_heat_input_j",
    label: "Heat input",
    tooltip: "Wiebe: heat released per cycle, instead of a peak.",
    unit: "J",
    kind: Kind::Real {
        lo: 0.0,
        hi: 1e5,
        open_lo: true,
    },
    rule: None,
    optional: Some(Start::Real(500.0)),
};

/// `numerics.crank_step_deg`.
pub const NUMERICS_CRANK_STEP_DEG: Key = Key {
    section: "numerics",
    name: "crank_step_deg",
    label: "Crank step",
    tooltip: "Crank-angle step; 720 must be a multiple of it.",
    unit: "°",
    kind: Kind::Real {
        lo: 0.05,
        hi: 5.0,
        open_lo: false,
    },
    rule: None,
    optional: None,
};

/// `numerics.nodes_x`.
pub const NUMERICS_NODES_X: Key = Key {
    section: "numerics",
    name: "nodes_x",
    label: "Face nodes",
    tooltip: "Grid nodes across the ring face (−).",
    unit: "",
    kind: Kind::Int { lo: 11, hi: 4001 },
    rule: None,
    optional: None,
};

/// `numerics.nodes_theta`.
pub const NUMERICS_NODES_THETA: Key = Key {
    section: "numerics",
    name: "nodes_theta",
    label: "Ring stations",
    tooltip: "Circumferential stations/elements of the flexible ring (−).",
    unit: "",
    kind: Kind::Int { lo: 12, hi: 720 },
    rule: None,
    optional: None,
};

/// `numerics.max_cycles`.
pub const NUMERICS_MAX_CYCLES: Key = Key {
    section: "numerics",
    name: "max_cycles",
    label: "Max cycles",
    tooltip: "Largest number of engine cycles before giving up on periodicity.",
    unit: "",
    kind: Kind::Int { lo: 2, hi: 100 },
    rule: None,
    optional: None,
};

/// `numerics.periodicity_tol`.
pub const NUMERICS_PERIODICITY_TOL: Key = Key {
    section: "numerics",
    name: "periodicity_tol",
    label: "Periodicity tolerance",
    tooltip: "Relative change of h_m between cycles that counts as periodic.",
    unit: "",
    kind: Kind::Real {
        lo: 0.0,
        hi: 0.1,
        open_lo: true,
    },
    rule: None,
    optional: None,
};

/// `numerics.balance_tol`.
pub const NUMERICS_BALANCE_TOL: Key = Key {
    section: "numerics",
    name: "balance_tol",
    label: "Balance tolerance",
    tooltip: "Force-balance tolerance, relative to the applied load.",
    unit: "",
    kind: Kind::Real {
        lo: 1e-12,
        hi: 1e-2,
        open_lo: false,
    },
    rule: None,
    optional: None,
};

/// `model.kind`.
pub const MODEL_KIND: Key = Key {
    section: "model",
    name: "kind",
    label: "Ring model",
    tooltip: "(i) rigid ring, (ii) flexible ring, (iii) flexible ring with gas blow-by.",
    unit: "",
    kind: Kind::Choice(&["rigid", "flexible", "blowby"]),
    rule: None,
    optional: None,
};

/// `gas.top_land_height_mm`.
pub const GAS_TOP_LAND_HEIGHT_MM: Key = Key {
    section: "gas",
    name: "top_land_height_mm",
    label: "Top land height",
    tooltip: "Axial height of the top land crevice V1 above the ring.",
    unit: "mm",
    kind: Kind::Real {
        lo: 0.0,
        hi: 50.0,
        open_lo: true,
    },
    rule: None,
    optional: None,
};

/// `gas.top_land_clearance_mm`.
pub const GAS_TOP_LAND_CLEARANCE_MM: Key = Key {
    section: "gas",
    name: "top_land_clearance_mm",
    label: "Top land clearance",
    tooltip: "Radial clearance between the piston's top land and the liner.",
    unit: "mm",
    kind: Kind::Real {
        lo: 0.0,
        hi: 112.5,
        open_lo: true,
    },
    rule: Some("less than the ring's radial thickness"),
    optional: None,
};

/// `gas.side_clearance_um`.
pub const GAS_SIDE_CLEARANCE_UM: Key = Key {
    section: "gas",
    name: "side_clearance_um",
    label: "Ring side clearance",
    tooltip: "Axial clearance of the ring in its groove: the open flank's channel height.",
    unit: "µm",
    kind: Kind::Real {
        lo: 0.0,
        hi: 500.0,
        open_lo: true,
    },
    rule: None,
    optional: None,
};

/// `gas.flank_residual_um`.
pub const GAS_FLANK_RESIDUAL_UM: Key = Key {
    section: "gas",
    name: "flank_residual_um",
    label: "Flank residual height",
    tooltip: "Channel height left on the flank the ring sits on (roughness).",
    unit: "µm",
    kind: Kind::Real {
        lo: 0.0,
        hi: 250.0,
        open_lo: true,
    },
    rule: Some("below half the side clearance"),
    optional: None,
};

/// `gas.groove_back_clearance_mm`.
pub const GAS_GROOVE_BACK_CLEARANCE_MM: Key = Key {
    section: "gas",
    name: "groove_back_clearance_mm",
    label: "Groove back clearance",
    tooltip: "Radial clearance behind the ring in its groove (volume V2).",
    unit: "mm",
    kind: Kind::Real {
        lo: 0.0,
        hi: 10.0,
        open_lo: true,
    },
    rule: None,
    optional: None,
};

/// `gas.second_land_height_mm`.
pub const GAS_SECOND_LAND_HEIGHT_MM: Key = Key {
    section: "gas",
    name: "second_land_height_mm",
    label: "Second land height",
    tooltip: "Axial height of the second land V3 between the top and second rings.",
    unit: "mm",
    kind: Kind::Real {
        lo: 0.0,
        hi: 50.0,
        open_lo: true,
    },
    rule: None,
    optional: None,
};

/// `gas.second_land_clearance_mm`.
pub const GAS_SECOND_LAND_CLEARANCE_MM: Key = Key {
    section: "gas",
    name: "second_land_clearance_mm",
    label: "Second land clearance",
    tooltip: "Radial clearance between the second land and the liner.",
    unit: "mm",
    kind: Kind::Real {
        lo: 0.0,
        hi: 112.5,
        open_lo: true,
    },
    rule: Some("less than the ring's radial thickness"),
    optional: None,
};

/// `gas.ring_gap_depth_mm`.
pub const GAS_RING_GAP_DEPTH_MM: Key = Key {
    section: "gas",
    name: "ring_gap_depth_mm",
    label: "Ring gap depth",
    tooltip: "Radial depth of the top ring's end-gap orifice (its area is the closed gap × this).",
    unit: "mm",
    kind: Kind::Real {
        lo: 0.0,
        hi: 125.0,
        open_lo: true,
    },
    rule: Some("up to the ring's radial thickness"),
    optional: None,
};

/// `gas.second_ring_gap_mm`.
pub const GAS_SECOND_RING_GAP_MM: Key = Key {
    section: "gas",
    name: "second_ring_gap_mm",
    label: "Second ring gap",
    tooltip: "Closed end gap of the second ring (orifice to the crankcase).",
    unit: "mm",
    kind: Kind::Real {
        lo: 0.0,
        hi: 10.0,
        open_lo: true,
    },
    rule: None,
    optional: None,
};

/// `gas.second_ring_gap_depth_mm`.
pub const GAS_SECOND_RING_GAP_DEPTH_MM: Key = Key {
    section: "gas",
    name: "second_ring_gap_depth_mm",
    label: "Second ring gap depth",
    tooltip: "Radial depth of the second ring's end-gap orifice.",
    unit: "mm",
    kind: Kind::Real {
        lo: 0.0,
        hi: 10.0,
        open_lo: true,
    },
    rule: None,
    optional: None,
};

/// `gas.top_land_temp_c`.
pub const GAS_TOP_LAND_TEMP_C: Key = Key {
    section: "gas",
    name: "top_land_temp_c",
    label: "Top land gas temperature",
    tooltip: "Gas temperature in V1 (isothermal).",
    unit: "°C",
    kind: Kind::Real {
        lo: -50.0,
        hi: 1000.0,
        open_lo: false,
    },
    rule: None,
    optional: None,
};

/// `gas.groove_temp_c`.
pub const GAS_GROOVE_TEMP_C: Key = Key {
    section: "gas",
    name: "groove_temp_c",
    label: "Groove gas temperature",
    tooltip: "Gas temperature behind the ring, V2.",
    unit: "°C",
    kind: Kind::Real {
        lo: -50.0,
        hi: 1000.0,
        open_lo: false,
    },
    rule: None,
    optional: None,
};

/// `gas.second_land_temp_c`.
pub const GAS_SECOND_LAND_TEMP_C: Key = Key {
    section: "gas",
    name: "second_land_temp_c",
    label: "Second land gas temperature",
    tooltip: "Gas temperature in V3.",
    unit: "°C",
    kind: Kind::Real {
        lo: -50.0,
        hi: 1000.0,
        open_lo: false,
    },
    rule: None,
    optional: None,
};

/// `gas.crankcase_temp_c`.
pub const GAS_CRANKCASE_TEMP_C: Key = Key {
    section: "gas",
    name: "crankcase_temp_c",
    label: "Crankcase gas temperature",
    tooltip: "Gas temperature of the crankcase reservoir.",
    unit: "°C",
    kind: Kind::Real {
        lo: -50.0,
        hi: 500.0,
        open_lo: false,
    },
    rule: None,
    optional: None,
};

/// `gas.gamma`.
pub const GAS_GAMMA: Key = Key {
    section: "gas",
    name: "gamma",
    label: "Heat capacity ratio γ",
    tooltip: "Isentropic exponent of the gas in the orifice flows (−).",
    unit: "",
    kind: Kind::Real {
        lo: 1.0,
        hi: 1.67,
        open_lo: true,
    },
    rule: None,
    optional: None,
};

/// `gas.gas_constant_j_kg_k`.
pub const GAS_GAS_CONSTANT_J_KG_K: Key = Key {
    section: "gas",
    name: "gas_constant_j_kg_k",
    label: "Gas constant R",
    tooltip: "Specific gas constant of the blow-by gas.",
    unit: "J/(kg·K)",
    kind: Kind::Real {
        lo: 50.0,
        hi: 5000.0,
        open_lo: false,
    },
    rule: None,
    optional: None,
};
