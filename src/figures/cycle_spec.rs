//! What a cycle plot shows, as data: its series (in the axis units), bands
//! and labels, built once from a run's cycle table. The explorer draws the
//! specs with egui_plot and exports them, and `ringlab figures` writes
//! them, both through the one SVG writer ([`super::plot_svg`]); the table
//! is the run's frames in the explorer and its `cycle.csv` on the command
//! line, read by the same column names (`output::columns`), so the two
//! cannot draw different plots.

use crate::model::Frame;
use crate::output::columns::COLUMNS;

/// A colour, red, green, blue and alpha (not premultiplied).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Rgba(pub [u8; 4]);

impl Rgba {
    /// An opaque colour.
    pub const fn rgb(r: u8, g: u8, b: u8) -> Self {
        Self([r, g, b, 255])
    }

    /// The colour with its opacity scaled by `f` (0 … 1).
    pub fn faded(self, f: f32) -> Self {
        let [r, g, b, a] = self.0;
        Self([r, g, b, (f32::from(a) * f.clamp(0.0, 1.0)).round() as u8])
    }

    /// `#rrggbb`.
    pub fn hex(self) -> String {
        let [r, g, b, _] = self.0;
        format!("#{r:02x}{g:02x}{b:02x}")
    }

    /// Opacity, 0 … 1.
    pub fn opacity(self) -> f64 {
        f64::from(self.0[3]) / 255.0
    }
}

/// Distinct line colours for series and kept runs.
pub const PALETTE: [Rgba; 8] = [
    Rgba::rgb(31, 119, 180),
    Rgba::rgb(214, 39, 40),
    Rgba::rgb(44, 160, 44),
    Rgba::rgb(255, 127, 14),
    Rgba::rgb(148, 103, 189),
    Rgba::rgb(140, 86, 75),
    Rgba::rgb(227, 119, 194),
    Rgba::rgb(23, 190, 207),
];

/// The i-th palette colour, cycling.
pub fn palette(i: usize) -> Rgba {
    PALETTE[i % PALETTE.len()]
}

/// A cycle table: one value per crank step for each column of
/// `output::columns`, by its name (with its unit).
pub trait CycleTable {
    /// The column, if the table has it.
    fn column(&self, name: &str) -> Option<Vec<f64>>;
}

impl CycleTable for Vec<Frame> {
    fn column(&self, name: &str) -> Option<Vec<f64>> {
        let c = COLUMNS.iter().find(|c| c.name == name)?;
        Some(self.iter().map(c.get).collect())
    }
}

/// One line of a plot.
#[derive(Debug, Clone, PartialEq)]
pub struct Series {
    /// Legend name.
    pub name: String,
    /// Line colour.
    pub color: Rgba,
    /// Points (x, y) in the axis units; non-finite y breaks the line.
    pub points: Vec<[f64; 2]>,
    /// Dashed (kept runs, streaming cycle).
    pub dashed: bool,
}

/// A horizontal band (e.g. the λ regimes).
#[derive(Debug, Clone, PartialEq)]
pub struct Band {
    /// Legend name.
    pub name: String,
    /// Lower and upper y.
    pub lo: f64,
    /// Upper y.
    pub hi: f64,
    /// Fill colour (with alpha).
    pub color: Rgba,
}

/// One plot of the cycle view.
#[derive(Debug, Clone, PartialEq)]
pub struct PlotSpec {
    /// Stable id (file names, egui ids).
    pub id: &'static str,
    /// Title.
    pub title: String,
    /// x-axis label with unit.
    pub x_label: String,
    /// y-axis label with unit.
    pub y_label: String,
    /// Lines.
    pub series: Vec<Series>,
    /// Bands.
    pub bands: Vec<Band>,
    /// Values the y axis always spans (a film fraction's 0 and 1).
    pub y_include: Vec<f64>,
}

/// Crank-angle axis label.
pub const CRANK_LABEL: &str = "crank angle φ (°)";

/// The strokes of the four-stroke cycle: (from, to, name).
pub const STROKES: [(f64, f64, &str); 4] = [
    (-360.0, -180.0, "intake"),
    (-180.0, 0.0, "compression"),
    (0.0, 180.0, "power"),
    (180.0, 360.0, "exhaust"),
];

/// One set of frames to plot (the current run, a kept run, the streaming
/// cycle).
pub struct Source<'a> {
    /// Prefix of the legend names ("" for the current run).
    pub name: &'a str,
    /// Its cycle table (frames, or a cycle.csv read back).
    pub table: &'a dyn CycleTable,
    /// Dashed lines.
    pub dashed: bool,
    /// One colour for all its lines (kept runs), or None for per-quantity.
    pub color: Option<Rgba>,
}

/// The series `what` of a source: column `column` of its table times
/// `scale` against the crank angle (None where the table lacks it or it
/// has no finite value).
fn series(src: &Source<'_>, what: &str, idx: usize, column: &str, scale: f64) -> Option<Series> {
    let x = src.table.column("crank_deg")?;
    let y = src.table.column(column)?;
    let points: Vec<[f64; 2]> = x.iter().zip(&y).map(|(&a, &b)| [a, b * scale]).collect();
    // Overlays (kept runs, the streaming cycle) show only the main line of
    // each plot, so the components of the current run stay readable.
    if src.color.is_some() && idx > 0 {
        return None;
    }
    if !points.iter().any(|p| p[1].is_finite()) {
        return None;
    }
    let name = if src.name.is_empty() {
        what.to_string()
    } else {
        format!("{} · {what}", src.name)
    };
    let color = match src.color {
        Some(c) if idx == 0 => c,
        Some(c) => c.faded(0.55 + 0.15 * idx as f32),
        None => palette(idx),
    };
    Some(Series {
        name,
        color,
        points,
        dashed: src.dashed,
    })
}

/// The cycle plots, in display order.
#[derive(Debug, Clone, Copy)]
enum Plot {
    Film,
    Friction,
    Power,
    Pressure,
    Gas,
    Strain,
    Oil,
}

/// Every line of the cycle plots: its plot, legend name, place among the
/// plot's lines (0: the main line, the one kept runs show), cycle-table
/// column and the factor from the column's unit to the axis unit.
const LINES: &[(Plot, &str, usize, &str, f64)] = &[
    (Plot::Film, "h_min", 0, "h_min_um", 1.0),
    (Plot::Friction, "total", 0, "friction_total_N", 1.0),
    (Plot::Friction, "viscous", 1, "friction_viscous_N", 1.0),
    (Plot::Friction, "boundary", 2, "friction_boundary_N", 1.0),
    (Plot::Power, "total", 0, "power_friction_W", 1.0),
    (Plot::Power, "viscous", 1, "power_viscous_W", 1.0),
    (Plot::Power, "boundary", 2, "power_boundary_W", 1.0),
    (Plot::Pressure, "chamber", 0, "p_chamber_bar", 1.0),
    (Plot::Pressure, "top land", 1, "p_topland_bar", 1.0),
    (Plot::Pressure, "behind ring", 2, "p_behind_ring_bar", 1.0),
    (Plot::Pressure, "second land", 3, "p_second_land_bar", 1.0),
    (Plot::Gas, "gas power", 0, "power_gas_W", 1.0),
    // kg/s → mg/s.
    (Plot::Gas, "blow-by", 1, "mdot_second_ring_gap_kg_s", 1e6),
    // J → mJ.
    (
        Plot::Strain,
        "strain energy",
        0,
        "ring_strain_energy_J",
        1e3,
    ),
    (
        Plot::Oil,
        "inlet film fraction",
        0,
        "inlet_film_fraction",
        1.0,
    ),
    (
        Plot::Oil,
        "outlet film fraction",
        1,
        "outlet_film_fraction",
        1.0,
    ),
];

/// The cycle plots for the given sources; `sigma_um` sets the λ bands.
pub fn cycle_specs(sources: &[Source<'_>], sigma_um: f64) -> Vec<PlotSpec> {
    let mut film = PlotSpec {
        id: "film",
        title: "Minimum film thickness".into(),
        x_label: CRANK_LABEL.into(),
        y_label: "h_min (µm)".into(),
        series: Vec::new(),
        bands: Vec::new(),
        y_include: Vec::new(),
    };
    if sigma_um.is_finite() && sigma_um > 0.0 {
        film.bands.push(Band {
            name: "boundary λ < 1".into(),
            lo: 0.0,
            hi: sigma_um,
            color: Rgba([220, 60, 60, 50]),
        });
        film.bands.push(Band {
            name: "mixed 1 < λ < 3".into(),
            lo: sigma_um,
            hi: 3.0 * sigma_um,
            color: Rgba([240, 180, 40, 50]),
        });
    }
    let mut friction = PlotSpec {
        id: "friction",
        title: "Friction".into(),
        x_label: CRANK_LABEL.into(),
        y_label: "friction force (N)".into(),
        series: Vec::new(),
        bands: Vec::new(),
        y_include: Vec::new(),
    };
    let mut power = PlotSpec {
        id: "power",
        title: "Friction power".into(),
        x_label: CRANK_LABEL.into(),
        y_label: "power loss (W)".into(),
        series: Vec::new(),
        bands: Vec::new(),
        y_include: Vec::new(),
    };
    let mut pressure = PlotSpec {
        id: "pressure",
        title: "Chamber pressure".into(),
        x_label: CRANK_LABEL.into(),
        y_label: "pressure (bar)".into(),
        series: Vec::new(),
        bands: Vec::new(),
        y_include: Vec::new(),
    };
    let mut gas = PlotSpec {
        id: "blowby",
        title: "Blow-by and gas power loss".into(),
        x_label: CRANK_LABEL.into(),
        y_label: "blow-by to crankcase (mg/s), gas power (W)".into(),
        series: Vec::new(),
        bands: Vec::new(),
        y_include: Vec::new(),
    };
    let mut strain = PlotSpec {
        id: "strain",
        title: "Ring strain energy".into(),
        x_label: CRANK_LABEL.into(),
        y_label: "strain energy (mJ)".into(),
        series: Vec::new(),
        bands: Vec::new(),
        y_include: Vec::new(),
    };
    let mut oil = PlotSpec {
        id: "oil",
        title: "Oil film (mass-conserving film)".into(),
        x_label: CRANK_LABEL.into(),
        y_label: "film fraction (−)".into(),
        series: Vec::new(),
        bands: Vec::new(),
        y_include: vec![0.0, 1.0],
    };
    for src in sources {
        for &(plot, what, idx, column, scale) in LINES {
            let spec = match plot {
                Plot::Film => &mut film,
                Plot::Friction => &mut friction,
                Plot::Power => &mut power,
                Plot::Pressure => &mut pressure,
                Plot::Gas => &mut gas,
                Plot::Strain => &mut strain,
                Plot::Oil => &mut oil,
            };
            spec.series.extend(series(src, what, idx, column, scale));
        }
    }
    pressure.title = if pressure.series.len() > 1 {
        "Gas pressures".into()
    } else {
        pressure.title
    };
    let mut out = vec![film, friction, power, pressure];
    if !gas.series.is_empty() {
        out.push(gas);
    }
    if !strain.series.is_empty() {
        out.push(strain);
    }
    if !oil.series.is_empty() {
        out.push(oil);
    }
    out
}

/// Nice tick positions covering [lo, hi] (about `n` of them): the same
/// rule as the command line's figures.
pub use crate::figures::chart::ticks as nice_ticks;

/// y range of a spec (over series and bands), padded.
pub fn y_range(spec: &PlotSpec) -> (f64, f64) {
    let mut lo = f64::INFINITY;
    let mut hi = f64::NEG_INFINITY;
    for s in &spec.series {
        for p in &s.points {
            if p[1].is_finite() {
                lo = lo.min(p[1]);
                hi = hi.max(p[1]);
            }
        }
    }
    if !lo.is_finite() {
        return (0.0, 1.0);
    }
    for b in &spec.bands {
        lo = lo.min(b.lo);
    }
    for &v in &spec.y_include {
        lo = lo.min(v);
        hi = hi.max(v);
    }
    if hi - lo < 1e-12 {
        hi = lo + 1.0;
    }
    let pad = 0.05 * (hi - lo);
    (lo - pad, hi + pad)
}
