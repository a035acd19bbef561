//! The crank-angle timeline: one angle that drives every view, with a
//! slider, play/pause, playback speed and loop.

use crate::figures::cycle_spec::STROKES;
use crate::model::Frame;
use serde::{Deserialize, Serialize};

/// Crank degrees per second at 1× playback (one 720° cycle in 6 s).
pub const BASE_RATE_DEG_S: f64 = 120.0;

/// Timeline state (persisted, except whether it plays).
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
#[serde(default)]
pub struct Timeline {
    /// Current crank angle (°), in [−360, 360).
    pub angle_deg: f64,
    /// Playing.
    #[serde(skip)]
    pub playing: bool,
    /// Playback speed multiplier.
    pub speed: f64,
    /// Loop at the end of the cycle.
    pub looping: bool,
}

impl Default for Timeline {
    fn default() -> Self {
        Self {
            angle_deg: 0.0,
            playing: false,
            speed: 1.0,
            looping: true,
        }
    }
}

/// Name of the stroke at a crank angle.
pub fn stroke_name(angle_deg: f64) -> &'static str {
    let a = (angle_deg + 360.0).rem_euclid(720.0) - 360.0;
    STROKES
        .iter()
        .find(|(lo, hi, _)| a >= *lo && a < *hi)
        .map_or("exhaust", |s| s.2)
}

/// Index of the value nearest `x` in an ascending list.
pub fn nearest_index(values: impl ExactSizeIterator<Item = f64> + Clone, x: f64) -> Option<usize> {
    let mut best: Option<(usize, f64)> = None;
    for (i, v) in values.enumerate() {
        let d = (v - x).abs();
        if best.is_none_or(|(_, bd)| d < bd) {
            best = Some((i, d));
        }
    }
    best.map(|b| b.0)
}

impl Timeline {
    /// Advances the angle by `dt_s` of play; true while it animates.
    pub fn advance(&mut self, dt_s: f64) -> bool {
        if !self.playing {
            return false;
        }
        let dt = dt_s.clamp(0.0, 1.0 / 30.0);
        let mut a = self.angle_deg + dt * BASE_RATE_DEG_S * self.speed;
        if a >= 360.0 {
            if self.looping {
                a -= 720.0;
            } else {
                a = 359.999;
                self.playing = false;
            }
        }
        self.angle_deg = a;
        true
    }

    /// The frame at the current angle.
    pub fn frame<'a>(&self, frames: &'a [Frame]) -> Option<&'a Frame> {
        nearest_index(frames.iter().map(|f| f.crank_deg), self.angle_deg)
            .and_then(|i| frames.get(i))
    }

    /// The timeline bar.
    pub fn ui(&mut self, ui: &mut egui::Ui, frame: Option<&Frame>) {
        ui.horizontal(|ui| {
            let label = if self.playing { "Pause" } else { "Play" };
            if ui
                .button(label)
                .on_hover_text("Play the cycle through every view (space)")
                .clicked()
            {
                self.playing = !self.playing;
            }
            ui.checkbox(&mut self.looping, "Loop");
            ui.add(
                egui::Slider::new(&mut self.speed, 0.1..=8.0)
                    .logarithmic(true)
                    .text("Playback speed")
                    .suffix("×"),
            );
            ui.separator();
            ui.spacing_mut().slider_width = (ui.available_width() - 220.0).max(150.0);
            ui.add(
                egui::Slider::new(&mut self.angle_deg, -360.0..=359.0)
                    .text("Crank angle")
                    .suffix("°")
                    .fixed_decimals(0),
            );
        });
        ui.horizontal(|ui| {
            ui.label(format!("{} stroke", stroke_name(self.angle_deg)));
            if let Some(f) = frame {
                ui.monospace(format!(
                    "φ = {:.0}°   h_min = {:.3} µm (λ = {:.2})   friction = {:.2} N   power = {:.2} W   p = {:.2} bar",
                    f.crank_deg,
                    f.h_min_m * 1e6,
                    f.lambda_min,
                    f.friction_total_n,
                    f.power_friction_w,
                    f.p_chamber_pa / 1e5
                ));
            } else {
                ui.weak("no result yet");
            }
        });
    }
}
