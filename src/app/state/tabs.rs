//! The central area: the tab bar and the bodies of the cycle, ring & film
//! and 3D tabs (the modes, compare and export tabs draw through their own
//! modules).

use super::*;

impl ExplorerApp {
    pub(super) fn tab_ui(&mut self, ui: &mut egui::Ui) {
        match self.tab {
            Tab::Cycle => self.cycle_tab(ui),
            Tab::RingFilm => self.ring_film_tab(ui),
            Tab::Ring3d => self.ring3d_tab(ui),
            Tab::Modes => {
                let time = ui.input(|i| i.time);
                let animate = self.modes_view.animate;
                let data = self.modes_data().cloned();
                self.modes_view.ui(ui, data.as_ref(), time);
                if let Some(i) = self.modes_view.to_3d.take() {
                    self.ring3d.animate_mode(i);
                    self.tab = Tab::Ring3d;
                }
                if animate {
                    ui.ctx().request_repaint();
                }
            }
            Tab::Compare => {
                let current = self.result.as_ref().map(|r| r.result.summary.clone());
                let keys = self.editor.numeric_keys();
                let sweeping = self.runner.is_sweep();
                match self.compare.ui(ui, current.as_ref(), sweeping, &keys) {
                    CompareAction::None => {}
                    CompareAction::Keep(name) => {
                        self.keep_current(&name);
                        self.say(format!("kept {name}"), false);
                    }
                    CompareAction::Rerun(i) => self.rerun_kept(i, Some(ui.ctx().clone())),
                    CompareAction::Load(i) => {
                        if let Some(k) = self.compare.kept.get(i) {
                            let (name, text) = (k.name.clone(), k.preset_text.clone());
                            let dir = self.editor.base_dir.clone();
                            match self.editor.load_text(&name, &text, dir) {
                                Ok(()) => self.say(format!("loaded {name}'s parameters"), false),
                                Err(e) => self.say(e, true),
                            }
                        }
                    }
                    CompareAction::Sweep => self.start_sweep(Some(ui.ctx().clone())),
                    CompareAction::CancelSweep => self.cancel_run(),
                }
            }
            Tab::Export => {
                let specs = self.plot_specs();
                let act =
                    self.export
                        .ui(ui, self.result.is_some(), &specs, self.timeline.angle_deg);
                self.do_export(act);
            }
        }
    }

    /// The cycle tab (public for snapshot tests).
    pub fn cycle_tab(&mut self, ui: &mut egui::Ui) {
        let specs = self.plot_specs();
        if specs.iter().all(|s| s.series.is_empty()) {
            ui.label(match self.editor.problem() {
                Some(p) => format!("Fix the parameters before running: {p}"),
                None => {
                    "No result yet: press Run (the default preset takes about a second).".into()
                }
            });
            return;
        }
        cycle_plots_ui(ui, &specs, &mut self.timeline.angle_deg);
    }

    /// The 3D ring tab (public for snapshot tests).
    pub fn ring3d_tab(&mut self, ui: &mut egui::Ui) {
        let time_s = ui.input(|i| i.time);
        let modes = self.modes_data().cloned();
        let data = Ring3dData {
            run: self.result.as_ref(),
            params: self.editor.params(),
            modes: modes.as_ref(),
            angle_deg: self.timeline.angle_deg,
            time_s,
            running: self.runner.is_running(),
        };
        self.ring3d.ui(ui, data, &mut self.exaggeration);
        if self.ring3d.animating() {
            ui.ctx().request_repaint();
        }
    }

    /// The ring & film tab (public for snapshot tests).
    pub fn ring_film_tab(&mut self, ui: &mut egui::Ui) {
        let Some(run) = self.result.clone() else {
            ui.label("No result yet: press Run.");
            let w = ui.available_width().min(640.0);
            crate::app::views::conform_plot::bore_fit_ui(
                ui,
                self.editor.params(),
                Vec2::new(w, 240.0),
            );
            return;
        };
        let r = &run.result;
        let frame = self.timeline.frame(&r.frames).copied();
        let field = crate::app::views::timeline::nearest_index(
            r.fields.iter().map(|f| f.crank_deg),
            self.timeline.angle_deg,
        )
        .and_then(|i| r.fields.get(i));
        let p_max = r.frames.iter().map(|f| f.p_chamber_pa).fold(0.0, f64::max);
        let avail = ui.available_size();
        let left_w = (avail.x * 0.36).max(200.0);
        let gap_rad = run.params.ring.closed_gap_m
            / run.params.ring.centroid_radius_m(run.params.engine.bore_m);
        ui.horizontal_top(|ui| {
            ui.vertical(|ui| {
                // Schematic, deflection and the static fit to the bore.
                let h = (avail.y * 0.36 - 24.0).max(120.0);
                crate::app::views::schematic::schematic_ui(
                    ui,
                    &run.params,
                    frame.as_ref(),
                    self.timeline.angle_deg,
                    p_max,
                    Vec2::new(left_w, h),
                );
                ui.add(
                    egui::Slider::new(&mut self.exaggeration, 10.0..=100000.0)
                        .logarithmic(true)
                        .text("Deflection ×"),
                );
                let defl: Vec<f32> = field.map(|f| f.deflection_m.clone()).unwrap_or_default();
                crate::app::views::polar::polar_ui(
                    ui,
                    &r.stations_theta_rad,
                    &defl,
                    self.exaggeration,
                    gap_rad,
                    Vec2::new(left_w, h),
                );
                let fit_h = (ui.available_height() - 8.0).max(140.0);
                match field.filter(|f| !f.liner_oil_m.is_empty()) {
                    // With oil transport, the liner's film in its place.
                    Some(f) => crate::app::views::liner_oil_plot::liner_oil_ui(
                        ui,
                        &f.liner_oil_m,
                        run.params.engine.stroke_m,
                        frame.map(|fr| fr.piston_displacement_m),
                        Vec2::new(left_w, fit_h),
                    ),
                    None => crate::app::views::conform_plot::bore_fit_ui(
                        ui,
                        self.editor.params(),
                        Vec2::new(left_w, fit_h),
                    ),
                }
            });
            ui.vertical(|ui| {
                let w = ui.available_width();
                let Some(field) = field else {
                    ui.label("This run has no fields captured.");
                    return;
                };
                let mh = ((avail.y - 260.0) / 2.0).clamp(110.0, 260.0);
                field_map_ui(
                    ui,
                    FieldKind::Film,
                    field,
                    &r.nodes_x_m,
                    &r.stations_theta_rad,
                    Vec2::new(w, mh),
                );
                field_map_ui(
                    ui,
                    FieldKind::Pressure,
                    field,
                    &r.nodes_x_m,
                    &r.stations_theta_rad,
                    Vec2::new(w, mh),
                );
                let ns = r.stations_theta_rad.len();
                if ns > 1 {
                    self.station = self.station.min(ns - 1);
                    let theta_deg = r
                        .stations_theta_rad
                        .get(self.station)
                        .map_or(0.0, |t| t.to_degrees());
                    ui.add(
                        egui::Slider::new(&mut self.station, 0..=ns - 1)
                            .text(format!("Profile station (θ = {theta_deg:.0}°)")),
                    );
                } else {
                    self.station = 0;
                    ui.label("Profiles (rigid ring: the same all round)");
                }
                let ph = ui.available_height().clamp(100.0, 220.0);
                profile_ui(ui, field, &r.nodes_x_m, self.station, ph);
            });
        });
    }
}
