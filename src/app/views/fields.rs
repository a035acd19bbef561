//! The film h(x, θ) and pressure p(x, θ) at the timeline's angle as colour
//! maps (viridis, legend with units; cavitated nodes grey and hatched), and
//! the profiles h(x), p(x) at a chosen station.

use super::colormap::viridis;
use crate::model::FieldFrame;
use egui::{Align2, Color32, FontId, Pos2, Rect, Sense, Stroke, Vec2};
use egui_plot::{Legend, Line, Plot, PlotPoints};

/// Which field a map shows.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FieldKind {
    /// Film thickness h (µm).
    Film,
    /// Film pressure p (MPa).
    Pressure,
}

impl FieldKind {
    fn title(self) -> &'static str {
        match self {
            Self::Film => "film thickness h(x, θ)",
            Self::Pressure => "film pressure p(x, θ)",
        }
    }
    fn unit(self) -> &'static str {
        match self {
            Self::Film => "µm",
            Self::Pressure => "MPa",
        }
    }
    fn value(self, f: &FieldFrame, k: usize) -> f64 {
        match self {
            Self::Film => f.h_m.get(k).map_or(f64::NAN, |v| *v as f64 * 1e6),
            Self::Pressure => f.p_pa.get(k).map_or(f64::NAN, |v| *v as f64 / 1e6),
        }
    }
}

fn cell_edges(x: &[f64]) -> Vec<f64> {
    let n = x.len();
    let mut e = Vec::with_capacity(n + 1);
    if n == 0 {
        return e;
    }
    if n == 1 {
        return vec![x[0] - 0.5, x[0] + 0.5];
    }
    e.push(x[0] - 0.5 * (x[1] - x[0]));
    for i in 0..n - 1 {
        e.push(0.5 * (x[i] + x[i + 1]));
    }
    e.push(x[n - 1] + 0.5 * (x[n - 1] - x[n - 2]));
    e
}

/// A colour map of one field with its legend.
pub fn field_map_ui(
    ui: &mut egui::Ui,
    kind: FieldKind,
    field: &FieldFrame,
    nodes_x_m: &[f64],
    stations_rad: &[f64],
    size: Vec2,
) {
    let (resp, painter) = ui.allocate_painter(size, Sense::hover());
    let rect = resp.rect;
    let text = ui.visuals().text_color();
    painter.rect_filled(rect, 4.0, ui.visuals().extreme_bg_color);
    let nx = nodes_x_m.len();
    let ns = stations_rad.len().max(1);
    let legend_w = 70.0;
    let plot = Rect::from_min_max(
        rect.min + Vec2::new(44.0, 20.0),
        rect.max - Vec2::new(legend_w, 30.0),
    );
    // The map's title, with "log scale" once the scale is known to be one.
    let title = |log: bool| {
        let scale_note = if log { ", log scale" } else { "" };
        painter.text(
            rect.left_top() + Vec2::new(6.0, 3.0),
            Align2::LEFT_TOP,
            format!("{} ({}{scale_note})", kind.title(), kind.unit()),
            FontId::proportional(12.0),
            text,
        );
    };
    if nx == 0 || field.h_m.len() < nx * ns || plot.width() < 10.0 || plot.height() < 10.0 {
        title(false);
        painter.text(
            rect.center(),
            Align2::CENTER_CENTER,
            "no field at this angle",
            FontId::proportional(12.0),
            text,
        );
        return;
    }
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for k in 0..nx * ns {
        let v = kind.value(field, k);
        if v.is_finite()
            && !(kind == FieldKind::Pressure && field.cavitated.get(k).copied().unwrap_or(false))
        {
            lo = lo.min(v);
            hi = hi.max(v);
        }
    }
    if kind == FieldKind::Pressure {
        lo = lo.min(0.0);
    }
    if !lo.is_finite() {
        lo = 0.0;
        hi = 1.0;
    }
    if hi - lo < 1e-12 {
        hi = lo + 1e-6;
    }
    let scale = ColourScale::new(kind, lo, hi);
    title(scale.log);
    let xe = cell_edges(&nodes_x_m.iter().map(|x| x * 1e3).collect::<Vec<_>>());
    let (x0, x1) = (xe[0], xe[nx]);
    let sx = |x: f64| plot.left() + ((x - x0) / (x1 - x0)) as f32 * plot.width();
    let row_h = plot.height() / ns as f32;
    let grey = Color32::from_gray(150);
    let hatch = Stroke::new(1.0, Color32::from_gray(90));
    let starved_dot = Color32::from_rgb(40, 110, 230);
    for j in 0..ns {
        let y0 = plot.top() + j as f32 * row_h;
        for i in 0..nx {
            let k = j * nx + i;
            let cav = field.cavitated.get(k).copied().unwrap_or(false);
            let v = kind.value(field, k);
            let cell = Rect::from_min_max(
                Pos2::new(sx(xe[i]), y0),
                Pos2::new(sx(xe[i + 1]).max(sx(xe[i]) + 0.5), y0 + row_h),
            );
            let col = if cav && kind == FieldKind::Pressure {
                grey
            } else {
                viridis(scale.fraction(v))
            };
            painter.rect_filled(cell, 0.0, col);
            // A partly filled cell darkens with the oil it lacks (film
            // fraction θ; 1 in a full film).
            let theta = field.film_fraction.get(k).copied().unwrap_or(1.0);
            if cav && theta < 1.0 {
                let a = (140.0 * (1.0 - theta.clamp(0.0, 1.0))) as u8;
                painter.rect_filled(cell, 0.0, Color32::from_black_alpha(a));
            }
        }
    }
    // hatch the cavitated region: diagonal lines clipped to cavitated cells
    for j in 0..ns {
        let y0 = plot.top() + j as f32 * row_h;
        for i in 0..nx {
            let k = j * nx + i;
            let starved = field.starved.get(k).copied().unwrap_or(false);
            if starved {
                // A starved inlet's partly filled zone: dotted, not hatched.
                let cell = Rect::from_min_max(
                    Pos2::new(sx(xe[i]), y0),
                    Pos2::new(sx(xe[i + 1]), y0 + row_h),
                );
                painter.circle_filled(cell.center(), 1.0, starved_dot);
            } else if field.cavitated.get(k).copied().unwrap_or(false) {
                let cell = Rect::from_min_max(
                    Pos2::new(sx(xe[i]), y0),
                    Pos2::new(sx(xe[i + 1]), y0 + row_h),
                );
                let p = painter.with_clip_rect(cell);
                let mut t = -row_h;
                while t < cell.width() {
                    let xa = cell.left() + t;
                    if ((xa - plot.left()) as i32).rem_euclid(6) < 1 || t == -row_h {
                        p.line_segment(
                            [
                                Pos2::new(xa, cell.bottom()),
                                Pos2::new(xa + row_h, cell.top()),
                            ],
                            hatch,
                        );
                    }
                    t += 1.0;
                }
            }
        }
    }
    painter.rect_stroke(plot, 0.0, Stroke::new(1.0, text), egui::StrokeKind::Outside);
    // axes
    let small = FontId::proportional(10.0);
    for x in crate::figures::cycle_spec::nice_ticks(x0, x1, 4) {
        let px = sx(x);
        painter.line_segment(
            [
                Pos2::new(px, plot.bottom()),
                Pos2::new(px, plot.bottom() + 4.0),
            ],
            Stroke::new(1.0, text),
        );
        painter.text(
            Pos2::new(px, plot.bottom() + 5.0),
            Align2::CENTER_TOP,
            format!("{x:.2}"),
            small.clone(),
            text,
        );
    }
    painter.text(
        Pos2::new(plot.center().x, rect.bottom() - 2.0),
        Align2::CENTER_BOTTOM,
        "x across the face (mm), top to crankcase",
        small.clone(),
        text,
    );
    if ns > 1 {
        for deg in [0.0, 90.0, 180.0, 270.0, 360.0] {
            let py = plot.top() + (deg / 360.0) as f32 * plot.height();
            painter.text(
                Pos2::new(plot.left() - 3.0, py),
                Align2::RIGHT_CENTER,
                format!("{deg:.0}°"),
                small.clone(),
                text,
            );
        }
        painter.text(
            Pos2::new(rect.left() + 4.0, plot.center().y),
            Align2::LEFT_CENTER,
            "θ",
            small.clone(),
            text,
        );
    } else {
        painter.text(
            Pos2::new(plot.left() - 3.0, plot.center().y),
            Align2::RIGHT_CENTER,
            "all θ",
            small.clone(),
            text,
        );
    }
    // legend
    let lg = Rect::from_min_max(
        Pos2::new(plot.right() + 12.0, plot.top()),
        Pos2::new(plot.right() + 26.0, plot.bottom()),
    );
    let steps = 40;
    for s in 0..steps {
        let t0 = s as f32 / steps as f32;
        let t1 = (s + 1) as f32 / steps as f32;
        let r = Rect::from_min_max(
            Pos2::new(lg.left(), lg.bottom() - t1 * lg.height()),
            Pos2::new(lg.right(), lg.bottom() - t0 * lg.height() + 0.5),
        );
        painter.rect_filled(r, 0.0, viridis((t0 + t1) as f64 * 0.5));
    }
    painter.rect_stroke(lg, 0.0, Stroke::new(1.0, text), egui::StrokeKind::Outside);
    for t in scale.ticks() {
        let py = lg.bottom() - scale.fraction(t) as f32 * lg.height();
        painter.text(
            Pos2::new(lg.right() + 3.0, py),
            Align2::LEFT_CENTER,
            fmt_tick(t),
            small.clone(),
            text,
        );
    }
    painter.text(
        Pos2::new(lg.center().x, lg.top() - 2.0),
        Align2::CENTER_BOTTOM,
        kind.unit(),
        small.clone(),
        text,
    );
    if field.cavitated.iter().any(|c| *c) {
        let starved = field.starved.iter().any(|c| *c);
        let label = if starved {
            "hatched: cavitated · blue dots: starved inlet · darker: less oil"
        } else {
            "hatched: cavitated · darker: less oil"
        };
        // Above the map, right-aligned (the title is on the left).
        painter.text(
            Pos2::new(plot.right(), plot.top() - 2.0),
            Align2::RIGHT_BOTTOM,
            label,
            small,
            grey,
        );
    }
}

/// The colour scale of a map: linear, or logarithmic for a film that
/// spans more than a decade (a ring's film is µm thick at the face's edges
/// and a tenth of that where the ring meets the bore: on a linear scale the
/// whole contact, and how it varies around the ring, is one colour).
#[derive(Debug, Clone, Copy, PartialEq)]
struct ColourScale {
    lo: f64,
    hi: f64,
    log: bool,
}

impl ColourScale {
    /// Films from `lo` to `hi` (> 10 × `lo` > 0) on a log scale, anything
    /// else linear.
    fn new(kind: FieldKind, lo: f64, hi: f64) -> Self {
        let log = kind == FieldKind::Film && lo > 0.0 && hi > 10.0 * lo;
        Self { lo, hi, log }
    }

    /// Where `v` lies on the scale, 0 at `lo` and 1 at `hi`.
    fn fraction(&self, v: f64) -> f64 {
        if self.log {
            (v.max(self.lo) / self.lo).ln() / (self.hi / self.lo).ln()
        } else {
            (v - self.lo) / (self.hi - self.lo)
        }
    }

    /// The legend's ticks: 1, 2, 5 × 10ᵏ inside the range on a log scale
    /// (only the decades where those are more than six).
    fn ticks(&self) -> Vec<f64> {
        if !self.log {
            return crate::figures::cycle_spec::nice_ticks(self.lo, self.hi, 4);
        }
        let inside = |t: f64| t >= self.lo * (1.0 - 1e-9) && t <= self.hi * (1.0 + 1e-9);
        let (k0, k1) = (
            self.lo.log10().floor() as i32,
            self.hi.log10().ceil() as i32,
        );
        let mut all = Vec::new();
        for k in k0..=k1 {
            for m in [1.0, 2.0, 5.0] {
                let t = m * 10f64.powi(k);
                if inside(t) {
                    all.push(t);
                }
            }
        }
        if all.len() > 6 {
            all.retain(|t| (t.log10() - t.log10().round()).abs() < 1e-9);
        }
        all
    }
}

fn fmt_tick(t: f64) -> String {
    if t.abs() >= 100.0 {
        format!("{t:.0}")
    } else if t.abs() >= 1.0 || t == 0.0 {
        format!("{t:.1}")
    } else {
        format!("{t:.2}")
    }
}

/// The profiles h(x) and p(x) at station `j`.
pub fn profile_ui(ui: &mut egui::Ui, field: &FieldFrame, nodes_x_m: &[f64], j: usize, height: f32) {
    let nx = nodes_x_m.len();
    let get = |v: &[f32], scale: f64| -> Vec<[f64; 2]> {
        (0..nx)
            .filter_map(|i| {
                v.get(j * nx + i)
                    .map(|y| [nodes_x_m[i] * 1e3, *y as f64 * scale])
            })
            .collect()
    };
    let p = get(&field.p_pa, 1e-6);
    let h = get(&field.h_m, 1e6);
    ui.columns(2, |cols| {
        Plot::new("profile_p")
            .height(height)
            .legend(Legend::default())
            .x_axis_label("x (mm)")
            .y_axis_label("p (MPa)")
            .allow_scroll(false)
            .show(&mut cols[0], |pu| {
                pu.line(
                    Line::new("pressure p(x)", PlotPoints::new(p))
                        .color(Color32::from_rgb(214, 39, 40)),
                );
            });
        Plot::new("profile_h")
            .height(height)
            .legend(Legend::default())
            .x_axis_label("x (mm)")
            .y_axis_label("h (µm)")
            .allow_scroll(false)
            .show(&mut cols[1], |pu| {
                pu.line(
                    Line::new("film h(x)", PlotPoints::new(h))
                        .color(Color32::from_rgb(31, 119, 180)),
                );
            });
    });
}

#[cfg(test)]
mod tests {
    use super::{ColourScale, FieldKind};

    /// A film from 0.1 to 8 µm is drawn on a log scale: 0.1 at the bottom,
    /// 8 at the top, 0.1·√80 in the middle; ticks 0.1, 0.2, 0.5, 1, 2, 5.
    /// A thin range, and every pressure, stay linear.
    #[test]
    fn a_film_over_decades_is_coloured_on_a_log_scale() {
        let s = ColourScale::new(FieldKind::Film, 0.1, 8.0);
        assert!(s.log);
        assert!(s.fraction(0.1).abs() < 1e-12 && (s.fraction(8.0) - 1.0).abs() < 1e-12);
        assert!((s.fraction(0.1 * 80f64.sqrt()) - 0.5).abs() < 1e-12);
        assert!(s.fraction(0.0) == 0.0, "a zero film sits at the bottom");
        let t = s.ticks();
        let want = [0.1, 0.2, 0.5, 1.0, 2.0, 5.0];
        assert_eq!(t.len(), want.len(), "{t:?}");
        assert!(t.iter().zip(want).all(|(a, b)| (a - b).abs() < 1e-12));
        assert!(!ColourScale::new(FieldKind::Film, 2.0, 8.0).log);
        assert!(!ColourScale::new(FieldKind::Film, 0.0, 8.0).log);
        assert!(!ColourScale::new(FieldKind::Pressure, 0.1, 80.0).log);
        // Many decades: the decades only.
        let wide = ColourScale::new(FieldKind::Film, 0.001, 10.0).ticks();
        assert_eq!(wide.len(), 5, "{wide:?}");
    }
}
