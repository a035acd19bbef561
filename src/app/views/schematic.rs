//! The piston–crank–ring schematic at the timeline's crank angle: slider–
//! crank kinematics drawn to scale (φ = 0 at firing TDC), the top ring in
//! its groove, the chamber shaded by its pressure.

use crate::model::{Frame, Params};
use egui::{Align2, Color32, FontId, Pos2, Rect, Sense, Stroke, StrokeKind, Vec2};

/// Draws the schematic in a rectangle of `size`.
pub fn schematic_ui(
    ui: &mut egui::Ui,
    params: &Params,
    frame: Option<&Frame>,
    angle_deg: f64,
    p_max_pa: f64,
    size: Vec2,
) {
    let (resp, painter) = ui.allocate_painter(size, Sense::hover());
    let rect = resp.rect;
    painter.rect_filled(rect, 4.0, ui.visuals().extreme_bg_color);
    let r = 0.5 * params.engine.stroke_m;
    let l = params.engine.conrod_m;
    let bore = params.engine.bore_m;
    let piston_h = 0.7 * bore;
    let clearance = 2.0 * r / (params.engine.compression_ratio - 1.0).max(0.5);
    // total height: crank circle bottom to the head
    let total = r + l + r + piston_h + clearance;
    let margin = 26.0;
    let scale = ((rect.height() - 2.0 * margin) as f64 / total)
        .min((rect.width() - 2.0 * margin) as f64 / (1.6 * bore))
        .max(1e-9);
    let cx = rect.center().x;
    let crank_c = Pos2::new(cx, rect.bottom() - margin - (r * scale) as f32);
    let to_screen =
        |x: f64, y: f64| Pos2::new(cx + (x * scale) as f32, crank_c.y - (y * scale) as f32);
    let phi = angle_deg.to_radians();
    let pin_y = r * phi.cos() + (l * l - (r * phi.sin()).powi(2)).max(0.0).sqrt();
    let pin_x = 0.0;
    let crank_pin = (r * phi.sin(), r * phi.cos());
    let piston_bottom = pin_y - 0.3 * piston_h;
    let piston_top = piston_bottom + piston_h;
    let head_y = r + l + 0.7 * piston_h + clearance;
    let wall_bottom = head_y - 2.0 * r - piston_h - clearance * 0.5;
    let stroke_col = ui.visuals().text_color();
    // chamber
    let p = frame.map_or(f64::NAN, |f| f.p_chamber_pa);
    let t = if p.is_finite() && p_max_pa > 0.0 {
        (p / p_max_pa).clamp(0.0, 1.0)
    } else {
        0.0
    };
    let chamber_col = Color32::from_rgb(
        (90.0 + 160.0 * t) as u8,
        (140.0 + 20.0 * t) as u8,
        (200.0 - 170.0 * t) as u8,
    );
    painter.rect_filled(
        Rect::from_two_pos(
            to_screen(-bore / 2.0, head_y),
            to_screen(bore / 2.0, piston_top),
        ),
        0.0,
        chamber_col,
    );
    // cylinder walls and head
    let wall = Stroke::new(3.0, stroke_col);
    painter.line_segment(
        [
            to_screen(-bore / 2.0, head_y),
            to_screen(-bore / 2.0, wall_bottom),
        ],
        wall,
    );
    painter.line_segment(
        [
            to_screen(bore / 2.0, head_y),
            to_screen(bore / 2.0, wall_bottom),
        ],
        wall,
    );
    painter.line_segment(
        [
            to_screen(-bore / 2.0 - 0.05 * bore, head_y),
            to_screen(bore / 2.0 + 0.05 * bore, head_y),
        ],
        wall,
    );
    // piston
    let piston = Rect::from_two_pos(
        to_screen(-bore / 2.0 + 0.01 * bore, piston_top),
        to_screen(bore / 2.0 - 0.01 * bore, piston_bottom),
    );
    painter.rect_filled(piston, 2.0, Color32::from_gray(170));
    painter.rect_stroke(
        piston,
        2.0,
        Stroke::new(1.0, Color32::from_gray(60)),
        StrokeKind::Inside,
    );
    // top ring in its groove (both sides), drawn enlarged 2× for visibility
    let b = params.ring.face_width_m * 2.0;
    let d = params.ring.radial_thickness_m;
    let ring_top = piston_top - 0.08 * bore;
    let ring_col = Color32::from_rgb(20, 20, 20);
    for side in [-1.0, 1.0] {
        let outer = side * bore / 2.0;
        let inner = side * (bore / 2.0 - d);
        painter.rect_filled(
            Rect::from_two_pos(to_screen(inner, ring_top), to_screen(outer, ring_top - b)),
            0.0,
            ring_col,
        );
    }
    // con-rod and crank
    let pin = to_screen(pin_x, pin_y);
    let cp = to_screen(crank_pin.0, crank_pin.1);
    painter.line_segment([pin, cp], Stroke::new(6.0, Color32::from_gray(110)));
    painter.circle_stroke(
        crank_c,
        (r * scale) as f32,
        Stroke::new(1.0, Color32::from_gray(140)),
    );
    painter.line_segment([crank_c, cp], Stroke::new(8.0, Color32::from_gray(80)));
    painter.circle_filled(pin, 4.0, Color32::from_gray(40));
    painter.circle_filled(cp, 4.0, Color32::from_gray(40));
    painter.circle_filled(crank_c, 5.0, Color32::from_gray(40));
    // labels
    let font = FontId::proportional(12.0);
    painter.text(
        rect.left_top() + Vec2::new(6.0, 4.0),
        Align2::LEFT_TOP,
        format!(
            "φ = {angle_deg:.0}° ({})",
            super::timeline::stroke_name(angle_deg)
        ),
        font.clone(),
        stroke_col,
    );
    if let Some(f) = frame {
        painter.text(
            rect.left_top() + Vec2::new(6.0, 20.0),
            Align2::LEFT_TOP,
            format!(
                "s = {:.1} mm   U = {:.2} m/s\np = {:.2} bar",
                f.piston_displacement_m * 1e3,
                f.sliding_velocity_m_s,
                f.p_chamber_pa / 1e5
            ),
            font.clone(),
            stroke_col,
        );
    }
    painter.text(
        rect.right_bottom() - Vec2::new(6.0, 4.0),
        Align2::RIGHT_BOTTOM,
        "ring (black) drawn 2× high; chamber colour: pressure",
        FontId::proportional(10.0),
        ui.visuals().weak_text_color(),
    );
}
