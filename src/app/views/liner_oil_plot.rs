//! The oil film on the liner along the ring's travel (oil transport,
//! docs/model.md §12.5) at the timeline's step, with the ring's position:
//! what the ring finds ahead and leaves behind, pass after pass.

use egui::{Color32, Vec2};
use egui_plot::{Line, Plot, PlotPoints, VLine};

/// The liner film `liner_oil_m` (m, on equal intervals from the ring's TDC
/// position to its BDC position over `stroke_m`) and the ring at `ring_z_m`.
pub fn liner_oil_ui(
    ui: &mut egui::Ui,
    liner_oil_m: &[f32],
    stroke_m: f64,
    ring_z_m: Option<f64>,
    size: Vec2,
) {
    ui.label("Oil film on the liner (oil transport): ring travel from its TDC position");
    let n = liner_oil_m.len();
    if n < 2 {
        return;
    }
    let dz_mm = stroke_m * 1e3 / (n - 1) as f64;
    let pts: Vec<[f64; 2]> = liner_oil_m
        .iter()
        .enumerate()
        .map(|(k, &h)| [k as f64 * dz_mm, f64::from(h) * 1e6])
        .collect();
    Plot::new("liner_oil")
        .height((size.y - 24.0).max(80.0))
        .width(size.x)
        .x_axis_label("ring travel below its TDC position (mm)")
        .y_axis_label("liner oil film (µm)")
        .include_y(0.0)
        .allow_scroll(false)
        .show(ui, |pu| {
            pu.line(
                Line::new("liner film", PlotPoints::new(pts))
                    .color(Color32::from_rgb(31, 119, 180)),
            );
            if let Some(z) = ring_z_m {
                pu.vline(
                    VLine::new("ring", z * 1e3)
                        .color(Color32::from_rgb(214, 39, 40))
                        .width(1.5),
                );
            }
        });
}
