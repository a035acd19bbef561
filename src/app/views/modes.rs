//! The ring's natural modes: a table of frequencies and an animated shape.
//! The modes are computed by the app state (from the current parameters,
//! once per change), not by this view.

use crate::model::flexible::ring_model;
use crate::model::Params;
use crate::physics::ring::ModeKind;
use egui::{Align2, Color32, FontId, Pos2, Sense, Stroke, Vec2};

/// Flexible modes listed.
pub const MODE_COUNT: usize = 10;

/// The modes of one ring, ready to draw.
#[derive(Debug, Clone, PartialEq)]
pub struct ModesData {
    /// Stations θ (rad).
    pub stations_rad: Vec<f64>,
    /// Frequency (Hz) of each mode.
    pub freq_hz: Vec<f64>,
    /// "rigid body" or "flexible".
    pub kind: Vec<&'static str>,
    /// Radial shape, normalised to max |u, w| = 1.
    pub radial: Vec<Vec<f64>>,
    /// Tangential shape, same normalisation.
    pub tangential: Vec<Vec<f64>>,
}

/// Computes the ring's modes (called by the state when parameters change).
pub fn compute_modes(p: &Params) -> Result<ModesData, String> {
    let model = ring_model(p).map_err(|e| e.to_string())?;
    let set = model
        .lowest_modes(MODE_COUNT)
        .map_err(|e| format!("ring modes: {e}"))?;
    let mut d = ModesData {
        stations_rad: model.stations().to_vec(),
        freq_hz: Vec::new(),
        kind: Vec::new(),
        radial: Vec::new(),
        tangential: Vec::new(),
    };
    for i in 0..set.len() {
        d.freq_hz.push(set.frequency_hz(i).unwrap_or(f64::NAN));
        d.kind.push(match set.kind(i) {
            Some(ModeKind::Rigid(_)) => "rigid body",
            _ => "flexible",
        });
        let u = set.radial_shape(i).unwrap_or_default();
        let w = set.tangential_shape(i).unwrap_or_default();
        let m = u
            .iter()
            .chain(&w)
            .fold(0.0f64, |m, v| m.max(v.abs()))
            .max(1e-300);
        d.radial.push(u.iter().map(|v| v / m).collect());
        d.tangential.push(w.iter().map(|v| v / m).collect());
    }
    Ok(d)
}

/// View state of the modes tab.
#[derive(Debug, Clone, PartialEq)]
pub struct ModesView {
    /// Selected mode.
    pub selected: usize,
    /// Animate the shape.
    pub animate: bool,
    /// Drawn amplitude (fraction of the radius).
    pub amplitude: f64,
    /// A mode the user asked to see in the 3D view (taken by the app).
    pub to_3d: Option<usize>,
}

impl Default for ModesView {
    fn default() -> Self {
        Self {
            selected: 3,
            animate: true,
            amplitude: 0.15,
            to_3d: None,
        }
    }
}

impl ModesView {
    /// The tab: the table and the animated shape; `time_s` drives the animation.
    pub fn ui(&mut self, ui: &mut egui::Ui, data: Option<&Result<ModesData, String>>, time_s: f64) {
        let Some(data) = data else {
            ui.label("Fix the parameters to see the ring's modes.");
            return;
        };
        let d = match data {
            Ok(d) => d,
            Err(e) => {
                ui.colored_label(Color32::from_rgb(200, 40, 40), e);
                return;
            }
        };
        ui.label("In-plane natural modes of the installed ring (free–free curved beam with its closed end gap).");
        ui.columns(2, |cols| {
            egui::Grid::new("modes_table")
                .striped(true)
                .show(&mut cols[0], |ui| {
                    ui.strong("mode");
                    ui.strong("frequency (Hz)");
                    ui.strong("kind");
                    ui.end_row();
                    for i in 0..d.freq_hz.len() {
                        if ui
                            .selectable_label(self.selected == i, format!("{i}"))
                            .on_hover_text("show this mode's shape")
                            .clicked()
                        {
                            self.selected = i;
                        }
                        ui.monospace(format!("{:10.1}", d.freq_hz[i]));
                        ui.label(d.kind[i]);
                        ui.end_row();
                    }
                });
            let ui = &mut cols[1];
            ui.horizontal(|ui| {
                ui.checkbox(&mut self.animate, "Animate");
                ui.add(egui::Slider::new(&mut self.amplitude, 0.02..=0.4).text("Shape amplitude"));
                if ui
                    .button("Animate in 3D")
                    .on_hover_text("show this mode on the 3D ring (3D ring tab)")
                    .clicked()
                {
                    self.to_3d = Some(self.selected);
                }
            });
            let size = Vec2::splat(ui.available_width().min(ui.available_height()).max(150.0));
            let (resp, painter) = ui.allocate_painter(size, Sense::hover());
            let rect = resp.rect;
            painter.rect_filled(rect, 4.0, ui.visuals().extreme_bg_color);
            let c = rect.center();
            let rs = 0.38 * rect.width() as f64;
            let i = self.selected.min(d.freq_hz.len().saturating_sub(1));
            let phase = if self.animate {
                (time_s * std::f64::consts::TAU * 0.5).sin()
            } else {
                1.0
            };
            let a = self.amplitude * phase;
            let at = |th: f64, r: f64| {
                Pos2::new(c.x + (r * th.cos()) as f32, c.y - (r * th.sin()) as f32)
            };
            let base: Vec<Pos2> = d.stations_rad.iter().map(|&th| at(th, rs)).collect();
            painter.add(egui::Shape::line(
                base,
                Stroke::new(1.0, Color32::from_gray(150)),
            ));
            if let (Some(u), Some(w)) = (d.radial.get(i), d.tangential.get(i)) {
                let pts: Vec<Pos2> = d
                    .stations_rad
                    .iter()
                    .enumerate()
                    .map(|(j, &th)| {
                        let r = rs * (1.0 + a * u.get(j).copied().unwrap_or(0.0));
                        let dth = a * w.get(j).copied().unwrap_or(0.0);
                        at(th + dth, r)
                    })
                    .collect();
                painter.add(egui::Shape::line(
                    pts,
                    Stroke::new(2.5, Color32::from_rgb(31, 119, 180)),
                ));
            }
            painter.text(
                rect.left_top() + Vec2::new(6.0, 4.0),
                Align2::LEFT_TOP,
                format!(
                    "mode {i}: {:.1} Hz ({})",
                    d.freq_hz.get(i).copied().unwrap_or(f64::NAN),
                    d.kind.get(i).copied().unwrap_or("")
                ),
                FontId::proportional(13.0),
                ui.visuals().text_color(),
            );
            painter.text(
                at(0.0, rs * 1.08),
                Align2::LEFT_CENTER,
                "gap",
                FontId::proportional(11.0),
                Color32::from_rgb(214, 39, 40),
            );
        });
    }
}
