//! The one registry of preset keys: each key is declared once, with its
//! section and name, its label and tooltip, its display unit, its allowed
//! range (or choices), the cross-key rule that narrows the range where
//! there is one, and, for an optional key, the value it starts from when a
//! user switches it on.
//!
//! Everything else reads it: the range checks of `validate` (which look up
//! the bounds and the unit here, so a message always quotes them as
//! declared), the explorer's parameter panel (labels, tooltips, units,
//! choice boxes, optional keys, sections), and the key reference of
//! `docs/usage.md` (`ringlab keys`). Cross-key rules (a con-rod longer than
//! the crank radius, say) stay as code in `validate`, which passes the
//! narrowed bounds; the registry then holds the widest bounds and the
//! rule's wording.

mod film;
mod geometry;
mod run;

pub use film::*;
pub use geometry::*;
pub use run::*;

/// What values a key takes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Kind {
    /// A real number in [lo, hi], or (lo, hi] if `open_lo`.
    Real { lo: f64, hi: f64, open_lo: bool },
    /// A list of real numbers, each in the range.
    Reals { lo: f64, hi: f64, open_lo: bool },
    /// One real number per Fourier order, or one row of them per axial
    /// position (`liner.out_of_round_*`), each in the range.
    Table { lo: f64, hi: f64, open_lo: bool },
    /// A whole number in lo … hi.
    Int { lo: i64, hi: i64 },
    /// A list of whole numbers, each in lo … hi.
    Ints { lo: i64, hi: i64 },
    /// One of these words.
    Choice(&'static [&'static str]),
    /// true or false.
    Flag,
    /// A data file, relative to the preset's folder.
    File,
}

/// The value an optional key starts from when it is switched on.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Start {
    /// A number.
    Real(f64),
    /// A file name.
    Text(&'static str),
}

/// One preset key.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Key {
    /// TOML section (`engine`, `ring`, …).
    pub section: &'static str,
    /// Key within the section, unit suffix included (`bore_mm`).
    pub name: &'static str,
    /// Short label for the panel.
    pub label: &'static str,
    /// What the key means.
    pub tooltip: &'static str,
    /// Unit the value is given in ("" for a pure number).
    pub unit: &'static str,
    /// Allowed values (the widest bounds where a rule narrows them).
    pub kind: Kind,
    /// The cross-key rule that narrows the range, in words.
    pub rule: Option<&'static str>,
    /// Optional keys (absent unless set): the value they start from.
    pub optional: Option<Start>,
}

/// Section names and titles, in display order.
pub const SECTIONS: &[(&str, &str)] = &[
    ("engine", "Engine"),
    ("ring", "Ring"),
    ("liner", "Liner"),
    ("lubricant", "Lubricant"),
    ("temperature", "Temperatures"),
    ("surface", "Surfaces"),
    ("pressure", "Chamber pressure"),
    ("numerics", "Numerics"),
    ("model", "Model"),
    ("gas", "Gas network (blow-by)"),
];

/// Every key, sections in the order of [`SECTIONS`], keys in the schema's
/// order within each.
pub const KEYS: &[Key] = &[
    geometry::ENGINE_BORE_MM,
    geometry::ENGINE_STROKE_MM,
    geometry::ENGINE_CONROD_MM,
    geometry::ENGINE_SPEED_RPM,
    geometry::ENGINE_COMPRESSION_RATIO,
    geometry::RING_FACE_WIDTH_MM,
    geometry::RING_RADIAL_THICKNESS_MM,
    geometry::RING_FREE_GAP_MM,
    geometry::RING_CLOSED_GAP_MM,
    geometry::RING_CROWN_HEIGHT_UM,
    geometry::RING_PROFILE_OFFSET_MM,
    geometry::RING_PROFILE_CSV,
    geometry::RING_YOUNGS_MODULUS_GPA,
    geometry::RING_POISSON,
    geometry::RING_DENSITY_KG_M3,
    geometry::RING_MODAL_DAMPING_RATIO,
    geometry::RING_ELASTIC_PRESSURE_MPA,
    geometry::RING_TANGENTIAL_TENSION_N,
    geometry::RING_PRESSURE_ORDERS,
    geometry::RING_PRESSURE_AMPLITUDES,
    geometry::LINER_YOUNGS_MODULUS_GPA,
    geometry::LINER_POISSON,
    geometry::LINER_OUT_OF_ROUND_ORDERS,
    geometry::LINER_OUT_OF_ROUND_AMPLITUDES_UM,
    geometry::LINER_OUT_OF_ROUND_PHASES_DEG,
    geometry::LINER_OUT_OF_ROUND_Z_MM,
    geometry::LINER_THERMAL_GROWTH_UM,
    geometry::LINER_DISTORTION_MAP_CSV,
    film::LUBRICANT_VISCOSITY_MPAS,
    film::LUBRICANT_DENSITY_KG_M3,
    film::LUBRICANT_REFERENCE_TEMP_C,
    film::LUBRICANT_PRESSURE_VISCOSITY_1_PA,
    film::LUBRICANT_TEMPERATURE_VISCOSITY_1_K,
    film::LUBRICANT_THERMAL_EXPANSION_1_K,
    film::LUBRICANT_CAVITATION_PRESSURE_BAR,
    film::LUBRICANT_PIEZO_VISCOUS,
    film::LUBRICANT_SHEAR_MODEL,
    film::LUBRICANT_CAVITATION_MODEL,
    film::LUBRICANT_OIL_SUPPLY_UM,
    film::LUBRICANT_OIL_SUPPLY_CSV,
    film::LUBRICANT_OIL_TRANSPORT,
    film::LUBRICANT_OIL_CONTROL_SUPPLY_UM,
    film::LUBRICANT_OIL_CONTROL_OFFSET_MM,
    film::TEMPERATURE_LINER_TDC_C,
    film::TEMPERATURE_LINER_BDC_C,
    film::SURFACE_SIGMA_UM,
    film::SURFACE_XI_KAPPA_SIGMA,
    film::SURFACE_SIGMA_OVER_KAPPA,
    film::SURFACE_EYRING_STRESS_MPA,
    film::SURFACE_ASPERITY_SHEAR,
    film::SURFACE_GT_FUNCTIONS,
    film::SURFACE_ELASTIC_DEFLECTION,
    run::PRESSURE_KIND,
    run::PRESSURE_INTAKE_PRESSURE_BAR,
    run::PRESSURE_EXHAUST_PRESSURE_BAR,
    run::PRESSURE_CRANKCASE_PRESSURE_BAR,
    run::PRESSURE_POLYTROPIC_EXPONENT,
    run::PRESSURE_FILE,
    run::PRESSURE_WIEBE_START_DEG,
    run::PRESSURE_WIEBE_DURATION_DEG,
    run::PRESSURE_WIEBE_SHAPE,
    run::PRESSURE_WIEBE_EFFICIENCY,
    run::PRESSURE_WIEBE_GAMMA,
    run::PRESSURE_WIEBE_PEAK_BAR,
    run::PRESSURE_WIEBE_HEAT_INPUT_J,
    run::NUMERICS_CRANK_STEP_DEG,
    run::NUMERICS_NODES_X,
    run::NUMERICS_NODES_THETA,
    run::NUMERICS_MAX_CYCLES,
    run::NUMERICS_PERIODICITY_TOL,
    run::NUMERICS_BALANCE_TOL,
    run::MODEL_KIND,
    run::GAS_TOP_LAND_HEIGHT_MM,
    run::GAS_TOP_LAND_CLEARANCE_MM,
    run::GAS_SIDE_CLEARANCE_UM,
    run::GAS_FLANK_RESIDUAL_UM,
    run::GAS_GROOVE_BACK_CLEARANCE_MM,
    run::GAS_SECOND_LAND_HEIGHT_MM,
    run::GAS_SECOND_LAND_CLEARANCE_MM,
    run::GAS_RING_GAP_DEPTH_MM,
    run::GAS_SECOND_RING_GAP_MM,
    run::GAS_SECOND_RING_GAP_DEPTH_MM,
    run::GAS_TOP_LAND_TEMP_C,
    run::GAS_GROOVE_TEMP_C,
    run::GAS_SECOND_LAND_TEMP_C,
    run::GAS_CRANKCASE_TEMP_C,
    run::GAS_GAMMA,
    run::GAS_GAS_CONSTANT_J_KG_K,
];

/// The key `section.name`, if there is one.
pub fn find(path: &str) -> Option<&'static Key> {
    let (s, n) = path.split_once('.')?;
    KEYS.iter().find(|k| k.section == s && k.name == n)
}

/// A bound for a message or a table: 10 significant figures, trailing
/// zeros dropped.
pub fn num(v: f64) -> String {
    if v == 0.0 || !v.is_finite() {
        return format!("{v}");
    }
    let digits = (9 - v.abs().log10().floor() as i32).max(0) as usize;
    let s = format!("{v:.digits$}");
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    }
}

impl Key {
    /// `section.name`.
    pub fn path(&self) -> String {
        format!("{}.{}", self.section, self.name)
    }

    /// The unit and the rule as they follow a range: "mm (more than …)".
    pub fn unit_and_rule(&self) -> String {
        let rule = self.rule.map(|r| format!("({r})"));
        [Some(self.unit.to_string()), rule]
            .into_iter()
            .flatten()
            .filter(|s| !s.is_empty())
            .collect::<Vec<_>>()
            .join(" ")
    }

    /// The allowed values for bounds `lo`, `hi` (the declared ones or a
    /// rule's), as a message quotes them: "(0.2, 10] mm".
    pub fn allowed_real(&self, lo: f64, hi: f64) -> String {
        let open_lo = match self.kind {
            Kind::Real { open_lo, .. }
            | Kind::Reals { open_lo, .. }
            | Kind::Table { open_lo, .. } => open_lo,
            _ => false,
        };
        let b = if open_lo { "(" } else { "[" };
        let tail = self.unit_and_rule();
        let sep = if tail.is_empty() || tail.starts_with('°') {
            ""
        } else {
            " "
        };
        format!("{b}{}, {}]{sep}{tail}", num(lo), num(hi))
    }

    /// The allowed values as declared, in words (for the docs and the
    /// panel's tooltips).
    pub fn allowed(&self) -> String {
        match self.kind {
            Kind::Real { lo, hi, .. } | Kind::Reals { lo, hi, .. } | Kind::Table { lo, hi, .. } => {
                self.allowed_real(lo, hi)
            }
            Kind::Int { lo, hi } | Kind::Ints { lo, hi } => match self.rule {
                Some(r) => format!("integers {lo} … {hi} ({r})"),
                None => format!("integers {lo} … {hi}"),
            },
            Kind::Choice(c) => format!("one of {}", c.join(", ")),
            Kind::Flag => "true or false".into(),
            Kind::File => "a file name, relative to the preset".into(),
        }
    }

    /// The choices of a choice key.
    pub fn choices(&self) -> Option<&'static [&'static str]> {
        match self.kind {
            Kind::Choice(c) => Some(c),
            _ => None,
        }
    }
}
