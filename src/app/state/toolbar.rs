//! The app's toolbar: run, cancel, auto re-run, presets, load and save,
//! and the status line.

use super::*;

/// The Run button's tooltip.
#[cfg(not(target_arch = "wasm32"))]
const RUN_HINT: &str = "solve the cycle on a background thread (a new run cancels the old)";
/// The Run button's tooltip (the web has no threads).
#[cfg(target_arch = "wasm32")]
const RUN_HINT: &str = "solve the cycle in slices between frames (a new run cancels the old)";

impl ExplorerApp {
    pub(super) fn toolbar_ui(&mut self, ui: &mut egui::Ui) {
        ui.horizontal_wrapped(|ui| {
            ui.strong("ringlab");
            let lab = ui.label("Preset");
            let current = self.editor.label.clone();
            let mut chosen: Option<PresetEntry> = None;
            egui::ComboBox::from_id_salt("preset_picker")
                .selected_text(
                    current
                        .rsplit(['/', ':'])
                        .next()
                        .unwrap_or(&current)
                        .to_string(),
                )
                .show_ui(ui, |ui| {
                    for e in &self.presets {
                        if ui.selectable_label(e.label() == current, &e.name).clicked() {
                            chosen = Some(e.clone());
                        }
                    }
                })
                .response
                .labelled_by(lab.id);
            if let Some(e) = chosen {
                self.load_entry(&e);
            }
            if ui.button("Load…").on_hover_text("open a preset file (.toml); or drop one on the window").clicked() {
                self.open_preset_dialog();
            }
            if ui.button("Save…").on_hover_text("save the current parameters as a preset file").clicked() {
                self.save_preset_dialog();
            }
            if ui.button("Reset").on_hover_text("back to the preset's values").clicked() {
                self.editor.reset();
                self.say("reset to the preset", false);
            }
            if ui
                .button("Import pressure CSV…")
                .on_hover_text("a chamber pressure trace: columns crank_deg, pressure_<unit> (bar, kpa, mpa, pa, psi); or drop it on the window")
                .clicked()
            {
                self.import_pressure_dialog();
            }
            ui.separator();
            let valid = self.editor.params().is_some();
            let run = ui
                .add_enabled(valid, egui::Button::new(RichText::new("Run").strong()))
                .on_hover_text(RUN_HINT)
                .on_disabled_hover_text(self.editor.problem().unwrap_or_default());
            if run.clicked() {
                self.start_run(Some(ui.ctx().clone()));
            }
            if self.runner.is_running() {
                if ui.button("Cancel").clicked() {
                    self.cancel_run();
                    self.compare.sweep.error = None;
                }
                let left = self
                    .runner
                    .time_left_s()
                    .map_or("estimating…".to_string(), |t| format!("{t:.1} s left"));
                ui.add(
                    egui::ProgressBar::new(self.runner.fraction as f32)
                        .desired_width(200.0)
                        .text(format!("cycle {} · {:.0} % · {left}", self.runner.cycle, 100.0 * self.runner.fraction)),
                );
            }
            ui.checkbox(&mut self.auto_run, "Auto re-run")
                .on_hover_text("run again 0.6 s after each valid change");
        });
        if !self.status.text.is_empty() {
            let col = if self.status.error {
                Color32::from_rgb(200, 40, 40)
            } else {
                ui.visuals().weak_text_color()
            };
            ui.label(RichText::new(&self.status.text).color(col));
        }
    }
}
