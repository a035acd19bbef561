//! What a cycle plot shows, as data: its series (in the axis units), bands
//! and labels. The egui view ([`super::cycle_plots`]) and the SVG writer
//! ([`super::svg`]) both draw from the same [`PlotSpec`], so an exported
//! figure is exactly what is on screen.

use super::colormap::palette;
use crate::model::Frame;
use egui::Color32;

/// One line of a plot.
#[derive(Debug, Clone, PartialEq)]
pub struct Series {
    /// Legend name.
    pub name: String,
    /// Line colour.
    pub color: Color32,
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
    pub color: Color32,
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
    /// Frames.
    pub frames: &'a [Frame],
    /// Dashed lines.
    pub dashed: bool,
    /// One colour for all its lines (kept runs), or None for per-quantity.
    pub color: Option<Color32>,
}

fn series(src: &Source<'_>, what: &str, idx: usize, get: impl Fn(&Frame) -> f64) -> Option<Series> {
    let points: Vec<[f64; 2]> = src.frames.iter().map(|f| [f.crank_deg, get(f)]).collect();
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
        Some(c) => c.gamma_multiply(0.55 + 0.15 * idx as f32),
        None => palette(idx),
    };
    Some(Series {
        name,
        color,
        points,
        dashed: src.dashed,
    })
}

/// The cycle plots for the given sources; `sigma_um` sets the λ bands.
pub fn cycle_specs(sources: &[Source<'_>], sigma_um: f64) -> Vec<PlotSpec> {
    let mut film = PlotSpec {
        id: "film",
        title: "Minimum film thickness".into(),
        x_label: CRANK_LABEL.into(),
        y_label: "h_min (µm)".into(),
        series: Vec::new(),
        bands: Vec::new(),
    };
    if sigma_um.is_finite() && sigma_um > 0.0 {
        film.bands.push(Band {
            name: "boundary λ < 1".into(),
            lo: 0.0,
            hi: sigma_um,
            color: Color32::from_rgba_unmultiplied(220, 60, 60, 50),
        });
        film.bands.push(Band {
            name: "mixed 1 < λ < 3".into(),
            lo: sigma_um,
            hi: 3.0 * sigma_um,
            color: Color32::from_rgba_unmultiplied(240, 180, 40, 50),
        });
    }
    let mut friction = PlotSpec {
        id: "friction",
        title: "Friction".into(),
        x_label: CRANK_LABEL.into(),
        y_label: "friction force (N)".into(),
        series: Vec::new(),
        bands: Vec::new(),
    };
    let mut power = PlotSpec {
        id: "power",
        title: "Friction power".into(),
        x_label: CRANK_LABEL.into(),
        y_label: "power loss (W)".into(),
        series: Vec::new(),
        bands: Vec::new(),
    };
    let mut pressure = PlotSpec {
        id: "pressure",
        title: "Chamber pressure".into(),
        x_label: CRANK_LABEL.into(),
        y_label: "pressure (bar)".into(),
        series: Vec::new(),
        bands: Vec::new(),
    };
    let mut gas = PlotSpec {
        id: "blowby",
        title: "Blow-by and gas power loss".into(),
        x_label: CRANK_LABEL.into(),
        y_label: "blow-by to crankcase (mg/s), gas power (W)".into(),
        series: Vec::new(),
        bands: Vec::new(),
    };
    let mut strain = PlotSpec {
        id: "strain",
        title: "Ring strain energy".into(),
        x_label: CRANK_LABEL.into(),
        y_label: "strain energy (mJ)".into(),
        series: Vec::new(),
        bands: Vec::new(),
    };
    for src in sources {
        film.series
            .extend(series(src, "h_min", 0, |f| f.h_min_m * 1e6));
        friction
            .series
            .extend(series(src, "total", 0, |f| f.friction_total_n));
        friction
            .series
            .extend(series(src, "viscous", 1, |f| f.friction_viscous_n));
        friction
            .series
            .extend(series(src, "boundary", 2, |f| f.friction_boundary_n));
        power
            .series
            .extend(series(src, "total", 0, |f| f.power_friction_w));
        power
            .series
            .extend(series(src, "viscous", 1, |f| f.power_viscous_w));
        power
            .series
            .extend(series(src, "boundary", 2, |f| f.power_boundary_w));
        pressure
            .series
            .extend(series(src, "chamber", 0, |f| f.p_chamber_pa / 1e5));
        pressure
            .series
            .extend(series(src, "top land", 1, |f| f.p_topland_pa / 1e5));
        pressure
            .series
            .extend(series(src, "behind ring", 2, |f| f.p_behind_ring_pa / 1e5));
        pressure
            .series
            .extend(series(src, "second land", 3, |f| f.p_second_land_pa / 1e5));
        gas.series
            .extend(series(src, "gas power", 0, |f| f.power_gas_w));
        gas.series
            .extend(series(src, "blow-by", 1, |f| f.mdot_kg_s[4] * 1e6));
        strain.series.extend(series(src, "strain energy", 0, |f| {
            f.ring_strain_energy_j * 1e3
        }));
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
    if hi - lo < 1e-12 {
        hi = lo + 1.0;
    }
    let pad = 0.05 * (hi - lo);
    (lo - pad, hi + pad)
}
