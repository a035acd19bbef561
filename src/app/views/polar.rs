//! The ring's deflection around its circumference, Δ(θ), as a polar plot:
//! the bore (grey), the ring face at r = R − kΔ (k the exaggeration
//! factor; Δ > 0 opens the film), the end gap at θ = 0 marked. The rigid
//! ring has Δ = 0: a circle.

use egui::{Align2, Color32, FontId, Pos2, Sense, Stroke, Vec2};

/// Draws Δ(θ) (m) at the stations θ (rad); `gap_rad` is the closed gap's angle.
pub fn polar_ui(
    ui: &mut egui::Ui,
    stations_rad: &[f64],
    deflection_m: &[f32],
    exaggeration: f64,
    gap_rad: f64,
    size: Vec2,
) {
    let (resp, painter) = ui.allocate_painter(size, Sense::hover());
    let rect = resp.rect;
    painter.rect_filled(rect, 4.0, ui.visuals().extreme_bg_color);
    let c = rect.center() + Vec2::new(0.0, 8.0);
    let rs = 0.36 * rect.width().min(rect.height()) as f64;
    let text = ui.visuals().text_color();
    painter.circle_stroke(c, rs as f32, Stroke::new(1.0, Color32::from_gray(150)));
    let at = |theta: f64, r: f64| {
        Pos2::new(
            c.x + (r * theta.cos()) as f32,
            c.y - (r * theta.sin()) as f32,
        )
    };
    let flexible = stations_rad.len() > 1 && deflection_m.len() == stations_rad.len();
    let max_abs = deflection_m
        .iter()
        .fold(0.0f64, |m, d| m.max((*d as f64).abs()));
    // Δ relative to the ring radius, exaggerated: 1 µm · k / R_screen.
    let ring_radius_m = 0.045;
    let pts: Vec<Pos2> = if flexible {
        stations_rad
            .iter()
            .zip(deflection_m)
            .map(|(&th, &d)| at(th, rs * (1.0 - exaggeration * d as f64 / ring_radius_m)))
            .collect()
    } else {
        let n = 120;
        let lo = 0.5 * gap_rad;
        (0..=n)
            .map(|i| {
                at(
                    lo + (std::f64::consts::TAU - gap_rad) * i as f64 / n as f64,
                    rs,
                )
            })
            .collect()
    };
    painter.add(egui::Shape::line(
        pts,
        Stroke::new(2.5, Color32::from_rgb(31, 119, 180)),
    ));
    // end gap at θ = 0
    let gap_col = Color32::from_rgb(214, 39, 40);
    for s in [-1.0, 1.0] {
        let th = s * (0.5 * gap_rad).max(0.02);
        painter.line_segment(
            [at(th, rs * 0.9), at(th, rs * 1.1)],
            Stroke::new(2.0, gap_col),
        );
    }
    painter.text(
        at(0.0, rs * 1.13),
        Align2::LEFT_CENTER,
        "end gap",
        FontId::proportional(11.0),
        gap_col,
    );
    for (deg, lab) in [(90.0f64, "90°"), (180.0, "180°"), (270.0, "270°")] {
        painter.text(
            at(deg.to_radians(), rs * 1.12),
            Align2::CENTER_CENTER,
            lab,
            FontId::proportional(10.0),
            ui.visuals().weak_text_color(),
        );
    }
    let title = if flexible {
        format!(
            "ring deflection Δ(θ) × {exaggeration:.0}   max |Δ| = {:.3} µm",
            max_abs * 1e6
        )
    } else {
        "rigid ring: Δ(θ) = 0 (uniform film around the bore)".to_string()
    };
    painter.text(
        rect.left_top() + Vec2::new(6.0, 4.0),
        Align2::LEFT_TOP,
        title,
        FontId::proportional(12.0),
        text,
    );
    painter.text(
        rect.left_bottom() + Vec2::new(6.0, -4.0),
        Align2::LEFT_BOTTOM,
        "grey: bore   blue: ring face (Δ > 0 opens the film)",
        FontId::proportional(10.0),
        ui.visuals().weak_text_color(),
    );
}
