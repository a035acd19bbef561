//! The cycle plots against crank angle (egui_plot), x axes linked, stroke
//! labels, a cursor at the timeline's angle; drawn from [`PlotSpec`]s.

use super::colormap::color32;
use crate::figures::cycle_spec::{y_range, PlotSpec, STROKES};
use egui::{Color32, Id, Rect};
use egui_plot::{FilledArea, Legend, Line, LineStyle, Plot, PlotPoints, VLine};
use std::collections::BTreeMap;

/// Draws the plots stacked; returns the screen rectangle of each (by id),
/// for PNG export. Clicking a plot moves the cursor there.
pub fn cycle_plots_ui(
    ui: &mut egui::Ui,
    specs: &[PlotSpec],
    cursor_deg: &mut f64,
) -> BTreeMap<&'static str, Rect> {
    let mut rects = BTreeMap::new();
    if specs.is_empty() {
        ui.label("No result yet: press Run.");
        return rects;
    }
    let n = specs.len() as f32;
    let (strip, _) =
        ui.allocate_exact_size(egui::vec2(ui.available_width(), 14.0), egui::Sense::hover());
    let h = ((ui.available_height() - 8.0 * n) / n).max(90.0);
    let link = Id::unique("crank_axis");
    let mut clicked: Option<f64> = None;
    for (k, spec) in specs.iter().enumerate() {
        let (ylo, yhi) = y_range(spec);
        let resp = Plot::new(spec.id)
            .height(h)
            .link_axis(link, [true, false])
            .link_cursor(link, [true, false])
            .legend(
                Legend::default()
                    .position(egui_plot::Corner::RightTop)
                    .background_alpha(0.6),
            )
            .default_x_bounds(-360.0, 360.0)
            .include_y(ylo)
            .include_y(yhi)
            .x_axis_label(if k + 1 == specs.len() {
                spec.x_label.as_str()
            } else {
                ""
            })
            .y_axis_label(spec.y_label.as_str())
            .y_axis_min_width(48.0)
            .y_grid_spacer(egui_plot::uniform_grid_spacer(|g| {
                let s = nice_step((g.bounds.1 - g.bounds.0) / 4.0);
                [s / 2.0, s, 2.0 * s]
            }))
            .y_axis_formatter(|m, range| {
                tick_label(
                    m.value,
                    nice_step((range.end() - range.start()) / 4.0) / 2.0,
                )
            })
            .allow_scroll(false)
            .show(ui, |pu| {
                for b in &spec.bands {
                    pu.add(
                        FilledArea::new(
                            b.name.as_str(),
                            &[-360.0, 360.0],
                            &[b.lo, b.lo],
                            &[b.hi, b.hi],
                        )
                        .fill_color(color32(b.color)),
                    );
                }
                for s in [-180.0, 0.0, 180.0] {
                    pu.vline(VLine::new("", s).color(Color32::from_gray(160)).width(0.5));
                }
                for s in &spec.series {
                    let mut line = Line::new(s.name.as_str(), PlotPoints::new(s.points.clone()))
                        .color(color32(s.color));
                    if s.dashed {
                        line = line.style(LineStyle::dashed_loose());
                    }
                    pu.line(line);
                }
                pu.vline(
                    VLine::new("", *cursor_deg)
                        .color(Color32::from_rgb(120, 120, 120))
                        .width(1.5),
                );
                if pu.response().clicked() {
                    pu.pointer_coordinate().map(|p| p.x)
                } else {
                    None
                }
            });
        rects.insert(spec.id, resp.response.rect);
        if k == 0 {
            let painter = ui.painter();
            for (lo, hi, name) in STROKES {
                let x = resp.transform.position_from_point_x(0.5 * (lo + hi));
                painter.text(
                    egui::pos2(x, strip.center().y),
                    egui::Align2::CENTER_CENTER,
                    format!("{name} {lo:.0}…{hi:.0}°"),
                    egui::FontId::proportional(11.0),
                    ui.visuals().weak_text_color(),
                );
            }
        }
        if let Some(x) = resp.inner {
            clicked = Some(x);
        }
    }
    if let Some(x) = clicked {
        *cursor_deg = x.clamp(-360.0, 359.0);
    }
    rects
}

/// A y tick label with the decimals the finest grid step `finest` needs,
/// trailing zeros dropped: egui_plot's own labels take their decimals from
/// each mark's coarsest step, which at a 2 × 10^k step printed 0.04 as
/// "0.0" and 0.5 as "0", so that a film fraction of 0.13 seemed to lie
/// below zero.
pub fn tick_label(value: f64, finest: f64) -> String {
    let decimals = if finest.is_finite() && finest > 0.0 {
        ((-finest.log10()).ceil() + 1.0).clamp(0.0, 12.0) as usize
    } else {
        3
    };
    crate::output::fixed_trimmed(value, decimals)
}

/// The smallest of 1, 2, 5 × 10^k at least `x`.
pub fn nice_step(x: f64) -> f64 {
    if !(x.is_finite() && x > 0.0) {
        return 1.0;
    }
    let mag = 10f64.powf(x.log10().floor());
    [1.0, 2.0, 5.0, 10.0]
        .iter()
        .map(|m| m * mag)
        .find(|s| *s >= x * (1.0 - 1e-9))
        .unwrap_or(10.0 * mag)
}

#[cfg(test)]
mod tests {
    use super::tick_label;

    #[test]
    fn tick_labels_carry_the_finest_steps_digits() {
        assert_eq!(tick_label(0.04, 0.01), "0.04");
        assert_eq!(tick_label(0.06, 0.01), "0.06");
        assert_eq!(tick_label(0.0, 0.01), "0");
        assert_eq!(tick_label(0.5, 0.25), "0.5");
        assert_eq!(tick_label(0.25, 0.25), "0.25");
        assert_eq!(tick_label(1.0, 0.25), "1");
        assert_eq!(tick_label(25.0, 2.5), "25");
        assert_eq!(tick_label(-0.0, 1.0), "0");
        assert_eq!(tick_label(10000.0, 2500.0), "10000");
        assert_eq!(tick_label(-200.0, 50.0), "-200");
    }
}
