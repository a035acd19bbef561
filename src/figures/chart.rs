//! Small SVG charts with labelled axes (units in the labels), ticks and a
//! legend: line charts against crank angle and grouped bar charts. The SVG
//! text is the figure; `raster` renders it to PNG.

use std::fmt::Write as _;

/// One plotted series.
#[derive(Debug, Clone)]
pub struct Series {
    /// Legend label.
    pub label: String,
    /// Points (x, y); non-finite y break the line.
    pub points: Vec<(f64, f64)>,
}

/// One group of bars (a category on the x axis).
#[derive(Debug, Clone)]
pub struct BarGroup {
    /// Category label.
    pub label: String,
    /// One value per bar series (NaN: no bar).
    pub values: Vec<f64>,
}

const W: f64 = 900.0;
const H: f64 = 540.0;
const LEFT: f64 = 90.0;
const RIGHT: f64 = 30.0;
const TOP: f64 = 50.0;
const BOTTOM: f64 = 70.0;
/// Colour-blind-safe palette (Okabe & Ito).
pub const PALETTE: [&str; 8] = [
    "#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00", "#56B4E9", "#F0E442", "#000000",
];

/// "Nice" tick positions covering [lo, hi].
pub fn ticks(lo: f64, hi: f64, target: usize) -> Vec<f64> {
    if !(lo.is_finite() && hi.is_finite()) || hi <= lo {
        return vec![lo];
    }
    let raw = (hi - lo) / target.max(1) as f64;
    let mag = 10f64.powf(raw.log10().floor());
    let step = [1.0, 2.0, 2.5, 5.0, 10.0]
        .iter()
        .map(|m| m * mag)
        .find(|s| *s >= raw)
        .unwrap_or(10.0 * mag);
    let start = (lo / step).ceil() * step;
    let mut v = Vec::new();
    let mut t = start;
    while t <= hi + 1e-9 * step {
        v.push(if t.abs() < 1e-12 * step { 0.0 } else { t });
        t += step;
    }
    v
}

fn fmt_tick(v: f64) -> String {
    if v != 0.0 && (v.abs() < 1e-4 || v.abs() >= 1e7) {
        // Scientific, mantissa without trailing zeros: 2.5e-13, 1e8.
        let s = format!("{v:.3e}");
        return match s.split_once('e') {
            Some((m, e)) => {
                let m = m.trim_end_matches('0').trim_end_matches('.');
                format!("{m}e{e}")
            }
            None => s,
        };
    }
    crate::output::fixed_trimmed(v, 6)
}

fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

fn header(title: &str) -> String {
    let mut s = String::new();
    let _ = write!(
        s,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{W}" height="{H}" viewBox="0 0 {W} {H}" font-family="DejaVu Sans" font-size="14">"#
    );
    let _ = write!(s, r#"<rect width="{W}" height="{H}" fill="white"/>"#);
    let _ = write!(
        s,
        r#"<text x="{}" y="30" text-anchor="middle" font-size="17">{}</text>"#,
        W / 2.0,
        esc(title)
    );
    s
}

fn axes(s: &mut String, x_label: &str, y_label: &str) {
    let (x0, y0, x1, y1) = (LEFT, H - BOTTOM, W - RIGHT, TOP);
    let _ = write!(
        s,
        r#"<rect x="{x0}" y="{y1}" width="{}" height="{}" fill="none" stroke="black"/>"#,
        x1 - x0,
        y0 - y1
    );
    let _ = write!(
        s,
        r#"<text x="{}" y="{}" text-anchor="middle">{}</text>"#,
        (x0 + x1) / 2.0,
        H - 20.0,
        esc(x_label)
    );
    let _ = write!(
        s,
        r#"<text x="22" y="{}" text-anchor="middle" transform="rotate(-90 22 {})">{}</text>"#,
        (y0 + y1) / 2.0,
        (y0 + y1) / 2.0,
        esc(y_label)
    );
}

fn legend(s: &mut String, labels: &[String]) {
    if labels.is_empty() {
        return;
    }
    // A translucent white box so the legend stays readable over the lines
    // (text width estimated at 0.6 em per character of the 14 px font).
    let longest = labels.iter().map(|l| l.chars().count()).max().unwrap_or(0) as f64;
    let _ = write!(
        s,
        r##"<rect x="{}" y="{}" width="{:.1}" height="{}" fill="white" fill-opacity="0.85" stroke="#bbb"/>"##,
        LEFT + 6.0,
        TOP + 4.0,
        36.0 + 8.4 * longest,
        20.0 * labels.len() as f64 + 6.0
    );
    for (i, l) in labels.iter().enumerate() {
        let x = LEFT + 12.0;
        let y = TOP + 18.0 + 20.0 * i as f64;
        let c = PALETTE[i % PALETTE.len()];
        let _ = write!(
            s,
            r#"<rect x="{x}" y="{}" width="18" height="10" fill="{c}"/>"#,
            y - 9.0
        );
        let _ = write!(s, r#"<text x="{}" y="{y}">{}</text>"#, x + 24.0, esc(l));
    }
}

fn y_range(values: impl Iterator<Item = f64>, from_zero: bool) -> (f64, f64) {
    let (mut lo, mut hi) = values
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
            (a.min(v), b.max(v))
        });
    if !lo.is_finite() {
        return (0.0, 1.0);
    }
    if from_zero {
        lo = lo.min(0.0);
        hi = hi.max(0.0);
    }
    if hi <= lo {
        hi = lo + 1.0;
    }
    let pad = 0.05 * (hi - lo);
    (
        if from_zero && lo == 0.0 {
            0.0
        } else {
            lo - pad
        },
        hi + pad,
    )
}

/// Vertical pixel of value `y` on an axis spanning [ya, yb].
fn y_px(y: f64, ya: f64, yb: f64) -> f64 {
    H - BOTTOM - (y - ya) / (yb - ya) * (H - BOTTOM - TOP)
}

/// Horizontal grid lines and labels of the y axis [ya, yb].
fn y_grid(s: &mut String, ya: f64, yb: f64) {
    for t in ticks(ya, yb, 6) {
        let y = y_px(t, ya, yb);
        let _ = write!(
            s,
            r##"<line x1="{1}" y1="{0}" x2="{2}" y2="{0}" stroke="#ddd"/>"##,
            y,
            LEFT,
            W - RIGHT
        );
        let _ = write!(
            s,
            r#"<text x="{}" y="{}" text-anchor="end">{}</text>"#,
            LEFT - 6.0,
            y + 5.0,
            fmt_tick(t)
        );
    }
}

/// A line chart; `x_range` fixes the x axis (e.g. −360…360°), `vlines`
/// draws dashed markers (e.g. the TDCs) and `hbands` labelled horizontal
/// reference lines (e.g. λ = 1, 3).
pub fn line_chart(
    title: &str,
    x_label: &str,
    y_label: &str,
    series: &[Series],
    x_range: (f64, f64),
    hlines: &[(f64, String)],
) -> String {
    let mut s = header(title);
    axes(&mut s, x_label, y_label);
    let (xa, xb) = x_range;
    let (ya, yb) = y_range(
        series
            .iter()
            .flat_map(|se| se.points.iter().map(|p| p.1))
            .chain(hlines.iter().map(|h| h.0)),
        false,
    );
    let px = |x: f64| LEFT + (x - xa) / (xb - xa) * (W - LEFT - RIGHT);
    let py = |y: f64| y_px(y, ya, yb);
    for t in ticks(xa, xb, 8) {
        let _ = write!(
            s,
            r##"<line x1="{0}" y1="{1}" x2="{0}" y2="{2}" stroke="#ddd"/>"##,
            px(t),
            H - BOTTOM,
            TOP
        );
        let _ = write!(
            s,
            r#"<text x="{}" y="{}" text-anchor="middle">{}</text>"#,
            px(t),
            H - BOTTOM + 20.0,
            fmt_tick(t)
        );
    }
    y_grid(&mut s, ya, yb);
    for (v, label) in hlines {
        let _ = write!(
            s,
            r##"<line x1="{1}" y1="{0}" x2="{2}" y2="{0}" stroke="#555" stroke-dasharray="6 4"/>"##,
            py(*v),
            LEFT,
            W - RIGHT
        );
        let _ = write!(
            s,
            r##"<text x="{}" y="{}" text-anchor="end" fill="#555">{}</text>"##,
            W - RIGHT - 6.0,
            py(*v) - 4.0,
            esc(label)
        );
    }
    for (i, se) in series.iter().enumerate() {
        let c = PALETTE[i % PALETTE.len()];
        let mut d = String::new();
        let mut pen_up = true;
        for &(x, y) in &se.points {
            if !(x.is_finite() && y.is_finite()) {
                pen_up = true;
                continue;
            }
            let _ = write!(
                d,
                "{}{:.2},{:.2} ",
                if pen_up { "M" } else { "L" },
                px(x),
                py(y)
            );
            pen_up = false;
        }
        let _ = write!(
            s,
            r#"<path d="{d}" fill="none" stroke="{c}" stroke-width="2"/>"#
        );
    }
    legend(
        &mut s,
        &series.iter().map(|x| x.label.clone()).collect::<Vec<_>>(),
    );
    s.push_str("</svg>");
    s
}

/// A grouped bar chart: one group per category, one bar per series.
pub fn bar_chart(
    title: &str,
    x_label: &str,
    y_label: &str,
    series_labels: &[String],
    groups: &[BarGroup],
) -> String {
    let mut s = header(title);
    axes(&mut s, x_label, y_label);
    let (_, yb) = y_range(groups.iter().flat_map(|g| g.values.iter().copied()), true);
    let ya = 0.0;
    let py = |y: f64| y_px(y, ya, yb);
    y_grid(&mut s, ya, yb);
    let n_g = groups.len().max(1) as f64;
    let n_s = series_labels.len().max(1) as f64;
    let gw = (W - LEFT - RIGHT) / n_g;
    let bw = 0.8 * gw / n_s;
    for (gi, g) in groups.iter().enumerate() {
        let gx = LEFT + gi as f64 * gw + 0.1 * gw;
        for (si, v) in g.values.iter().enumerate() {
            if !v.is_finite() {
                continue;
            }
            let x = gx + si as f64 * bw;
            let c = PALETTE[si % PALETTE.len()];
            let _ = write!(
                s,
                r#"<rect x="{x:.2}" y="{:.2}" width="{:.2}" height="{:.2}" fill="{c}"/>"#,
                py(*v),
                bw * 0.92,
                py(0.0) - py(*v)
            );
            let _ = write!(
                s,
                r#"<text x="{:.2}" y="{:.2}" text-anchor="middle" font-size="11">{}</text>"#,
                x + 0.46 * bw,
                py(*v) - 4.0,
                crate::output::sig(*v, 3)
            );
        }
        let _ = write!(
            s,
            r#"<text x="{}" y="{}" text-anchor="middle">{}</text>"#,
            LEFT + (gi as f64 + 0.5) * gw,
            H - BOTTOM + 20.0,
            esc(&g.label)
        );
    }
    legend(&mut s, series_labels);
    s.push_str("</svg>");
    s
}

/// Charts of this module stacked top to bottom in one figure (each keeps
/// its title, axes and legend).
pub fn stack_vertically(charts: &[String]) -> String {
    let h = H * charts.len().max(1) as f64;
    let mut s = String::new();
    let _ = write!(
        s,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{W}" height="{h}" viewBox="0 0 {W} {h}" font-family="DejaVu Sans" font-size="14">"#
    );
    for (i, c) in charts.iter().enumerate() {
        // The chart's content without its own <svg> element.
        let body = c.find('>').map_or(c.as_str(), |k| &c[k + 1..]);
        let body = body.strip_suffix("</svg>").unwrap_or(body);
        let _ = write!(
            s,
            r#"<g transform="translate(0 {})">{body}</g>"#,
            H * i as f64
        );
    }
    s.push_str("</svg>");
    s
}
