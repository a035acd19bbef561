//! The installed ring's static fit to the bore for the current parameters
//! (no film, ring at its TDC position, no back pressure;
//! [`crate::model::conform`]): the gap g(θ) with the bore e(θ), and the
//! contact line load q(θ) with the ring's own load p_e(θ) b, against the
//! ring angle. Computed when the parameters change (a dense solve of a few
//! milliseconds for the shipped meshes) and kept in egui's memory, so the
//! view stays a reader of its data.

use crate::model::conform::{conform_to_bore, BoreFit};
use crate::model::Params;
use egui::{Color32, Vec2};
use egui_plot::{Line, Plot, PlotPoints};
use std::sync::Arc;

/// The parameters a fit was computed from, and the fit.
type Cached = Arc<(Params, Result<BoreFit, String>)>;

/// The fit for `p`, computed once per change of the parameters.
fn fit_for(ctx: &egui::Context, p: &Params) -> Cached {
    let id = egui::Id::unique("ringlab_conform_plot");
    if let Some(c) = ctx.data(|d| d.get_temp::<Cached>(id)) {
        if c.0 == *p {
            return c;
        }
    }
    let fit = conform_to_bore(p, 0.0, 0.0).map_err(|e| e.to_string());
    let c: Cached = Arc::new((p.clone(), fit));
    ctx.data_mut(|d| d.insert_temp(id, c.clone()));
    c
}

/// A line of (θ in degrees, value × scale) points.
fn line(name: &str, theta: &[f64], v: &[f64], scale: f64, color: Color32) -> Line<'static> {
    let pts: Vec<[f64; 2]> = theta
        .iter()
        .zip(v)
        .map(|(t, y)| [t.to_degrees(), y * scale])
        .collect();
    Line::new(name.to_string(), PlotPoints::new(pts)).color(color)
}

/// The fit of the ring to the bore in `size`: a one-line summary, then the
/// gap with the bore (µm) and the contact load with the ring's own load
/// (N/m) side by side (the reference curves grey; names on hover).
pub fn bore_fit_ui(ui: &mut egui::Ui, params: Option<&Params>, size: Vec2) {
    let Some(p) = params else {
        ui.label("Static fit to the bore: fix the parameters first.");
        return;
    };
    let cached = fit_for(ui.ctx(), p);
    let fit = match &cached.1 {
        Ok(f) => f,
        Err(e) => {
            ui.colored_label(
                Color32::from_rgb(200, 40, 40),
                format!("Static fit to the bore: {e}"),
            );
            return;
        }
    };
    let c = &fit.conformity;
    ui.label(format!(
        "Static fit to the bore at TDC, no film: contact over {:.0} %, largest gap {:.2} µm",
        100.0 * c.contact_fraction,
        c.max_gap_m * 1e6
    ))
    .on_hover_text(
        "the installed ring pressed into the bore by its elastic pressure alone \
         (as `ringlab conform`); θ from the middle of the end gap; \
         grey: the bore's deviation e and the ring's own load p_e b",
    );
    let plot_h = (size.y - 24.0).max(80.0);
    let theta = &c.theta_rad;
    let grey = Color32::from_gray(140);
    let plot = |id: &str, y_label: &str| {
        Plot::new(id.to_string())
            .height(plot_h)
            .x_axis_label("θ (deg)")
            .y_axis_label(y_label.to_string())
            .include_x(0.0)
            .include_x(360.0)
            .include_y(0.0)
            .allow_scroll(false)
    };
    ui.allocate_ui(Vec2::new(size.x, plot_h), |ui| {
        ui.columns(2, |cols| {
            plot("conform_gap", "gap g, bore e (µm)").show(&mut cols[0], |pu| {
                pu.line(line("bore e", theta, &fit.bore_m, 1e6, grey));
                pu.line(line(
                    "gap g",
                    theta,
                    &c.gap_m,
                    1e6,
                    Color32::from_rgb(31, 119, 180),
                ));
            });
            plot("conform_load", "contact q (N/m)").show(&mut cols[1], |pu| {
                pu.line(line(
                    "ring load p_e b",
                    theta,
                    &fit.line_load_n_per_m,
                    1.0,
                    grey,
                ));
                pu.line(line(
                    "contact q",
                    theta,
                    &c.contact_load_n_per_m,
                    1.0,
                    Color32::from_rgb(214, 39, 40),
                ));
            });
        });
    });
}
