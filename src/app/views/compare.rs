//! Compare: kept runs (named snapshots of a result, overlaid in the cycle
//! plots), their summary table and a bar chart of the losses, and a sweep
//! of one preset key run in sequence on the runner thread.

use super::colormap::palette;
use crate::model::{Frame, Summary};
use egui::Color32;
use egui_plot::{Bar, BarChart, Legend, Line, Plot, PlotPoints, Points};
use serde::{Deserialize, Serialize};
use std::fmt::Write as _;
use std::sync::Arc;

/// A kept run. Frames and summary are not persisted (only the preset).
#[derive(Debug, Clone)]
pub struct Kept {
    /// Name shown in legends and the table.
    pub name: String,
    /// The preset it ran (TOML).
    pub preset_text: String,
    /// Its cycle frames (None after a restart, until re-run).
    pub frames: Option<Arc<Vec<Frame>>>,
    /// Its summary.
    pub summary: Option<Summary>,
    /// Overlaid in the plots.
    pub visible: bool,
    /// Colour index.
    pub color: usize,
}

/// What is persisted of a kept run.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq, Default)]
#[serde(default)]
pub struct KeptSave {
    /// Name.
    pub name: String,
    /// Preset TOML.
    pub preset_text: String,
}

/// A summary value for the table, the sweep plot and the CSV.
pub struct Metric {
    /// Column name with unit.
    pub name: &'static str,
    /// Reads it.
    pub get: fn(&Summary) -> f64,
}

/// The compared summary values.
pub const METRICS: &[Metric] = &[
    Metric {
        name: "mean_power_friction_W",
        get: |s| s.mean_power_friction_W,
    },
    Metric {
        name: "mean_power_viscous_W",
        get: |s| s.mean_power_viscous_W,
    },
    Metric {
        name: "mean_power_boundary_W",
        get: |s| s.mean_power_boundary_W,
    },
    Metric {
        name: "viscous_share",
        get: |s| 1.0 - s.boundary_share,
    },
    Metric {
        name: "boundary_share",
        get: |s| s.boundary_share,
    },
    Metric {
        name: "min_h_um",
        get: |s| s.min_h_um,
    },
    Metric {
        name: "min_lambda",
        get: |s| s.min_lambda,
    },
    Metric {
        name: "mean_abs_friction_m45_45_N",
        get: |s| s.mean_abs_friction_m45_45_N,
    },
    Metric {
        name: "mean_abs_friction_m45_0_N",
        get: |s| s.mean_abs_friction_m45_0_N,
    },
    Metric {
        name: "mean_abs_friction_0_45_N",
        get: |s| s.mean_abs_friction_0_45_N,
    },
    Metric {
        name: "fmep_friction_kPa",
        get: |s| s.fmep_friction_kPa,
    },
];

/// The sweep panel's state.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
#[serde(default)]
pub struct SweepState {
    /// Key varied.
    pub key: String,
    /// Values, comma-separated.
    pub values_text: String,
    /// Index into [`METRICS`] plotted.
    pub metric: usize,
    /// (value, summary) of the cases done.
    #[serde(skip)]
    pub points: Vec<(f64, Summary)>,
    /// Last problem.
    #[serde(skip)]
    pub error: Option<String>,
}

impl Default for SweepState {
    fn default() -> Self {
        Self {
            key: "engine.speed_rpm".into(),
            values_text: "1000, 2000, 3000, 4000".into(),
            metric: 0,
            points: Vec::new(),
            error: None,
        }
    }
}

/// Parses the sweep's values.
pub fn parse_values(text: &str) -> Result<Vec<f64>, String> {
    let v: Result<Vec<f64>, String> = text
        .split([',', ';', ' '])
        .map(str::trim)
        .filter(|s| !s.is_empty())
        .map(|s| {
            s.parse::<f64>()
                .map_err(|_| format!("'{s}' is not a number"))
        })
        .collect();
    let v = v?;
    if v.is_empty() {
        return Err("give at least one value".into());
    }
    if v.len() > 50 {
        return Err("at most 50 values".into());
    }
    Ok(v)
}

/// What the compare tab asks the app to do.
#[derive(Debug, Clone, PartialEq)]
pub enum CompareAction {
    /// Nothing.
    None,
    /// Keep the current run under this name.
    Keep(String),
    /// Re-run kept run i (its preset) and store the result there.
    Rerun(usize),
    /// Load kept run i's preset into the editor.
    Load(usize),
    /// Start the sweep.
    Sweep,
    /// Cancel the sweep.
    CancelSweep,
}

/// The compare tab's state.
#[derive(Debug, Clone, Default)]
pub struct Compare {
    /// Kept runs.
    pub kept: Vec<Kept>,
    /// Name for the next kept run.
    pub name: String,
    /// Sweep.
    pub sweep: SweepState,
}

impl Compare {
    /// Keeps a run.
    pub fn keep(
        &mut self,
        name: String,
        preset_text: String,
        frames: Vec<Frame>,
        summary: Summary,
    ) {
        let color = self.kept.iter().map(|k| k.color + 1).max().unwrap_or(1);
        self.kept.push(Kept {
            name,
            preset_text,
            frames: Some(Arc::new(frames)),
            summary: Some(summary),
            visible: true,
            color,
        });
    }

    /// The table as CSV (one row per run with a summary; units in the header).
    pub fn table_csv(&self, current: Option<&Summary>) -> String {
        let mut s = String::from("run,model,speed_rpm");
        for m in METRICS {
            let _ = write!(s, ",{}", m.name);
        }
        s.push('\n');
        let rows = current
            .map(|c| ("current".to_string(), c))
            .into_iter()
            .chain(
                self.kept
                    .iter()
                    .filter_map(|k| k.summary.as_ref().map(|s| (k.name.clone(), s))),
            );
        for (name, sm) in rows {
            let _ = write!(
                s,
                "{},{},{}",
                name.replace(',', ";"),
                sm.model,
                sm.speed_rpm
            );
            for m in METRICS {
                let _ = write!(s, ",{:.6e}", (m.get)(sm));
            }
            s.push('\n');
        }
        s
    }

    /// The tab.
    pub fn ui(
        &mut self,
        ui: &mut egui::Ui,
        current: Option<&Summary>,
        sweep_running: bool,
        numeric_keys: &[String],
    ) -> CompareAction {
        let mut action = CompareAction::None;
        ui.horizontal(|ui| {
            let lab = ui.label("Name");
            ui.add(
                egui::TextEdit::singleline(&mut self.name)
                    .desired_width(160.0)
                    .hint_text("run name"),
            )
            .labelled_by(lab.id);
            let can = current.is_some();
            if ui
                .add_enabled(can, egui::Button::new("Keep run"))
                .on_hover_text(
                    "Keep the current result as a named snapshot, overlaid in the cycle plots",
                )
                .clicked()
            {
                let name = if self.name.trim().is_empty() {
                    format!("run {}", self.kept.len() + 1)
                } else {
                    self.name.trim().to_string()
                };
                action = CompareAction::Keep(name);
                self.name.clear();
            }
        });
        ui.separator();
        let mut remove = None;
        egui::ScrollArea::horizontal()
            .id_salt("cmp_table")
            .show(ui, |ui| {
                egui::Grid::new("compare_table")
                    .striped(true)
                    .show(ui, |ui| {
                        for h in [
                            "show",
                            "run",
                            "model",
                            "rpm",
                            "mean P_f (W)",
                            "viscous",
                            "boundary",
                            "min h (µm)",
                            "min λ",
                            "|f| −45…45° (N)",
                            "|f| −45…0° (N)",
                            "|f| 0…45° (N)",
                            "",
                        ] {
                            ui.strong(h);
                        }
                        ui.end_row();
                        if let Some(c) = current {
                            ui.label("");
                            ui.label("current");
                            summary_cells(ui, c);
                            ui.label("");
                            ui.end_row();
                        }
                        for (i, k) in self.kept.iter_mut().enumerate() {
                            ui.checkbox(&mut k.visible, "")
                                .on_hover_text(format!("overlay {} in the cycle plots", k.name));
                            ui.colored_label(palette(k.color), &k.name);
                            match &k.summary {
                                Some(s) => summary_cells(ui, s),
                                None => {
                                    for _ in 0..10 {
                                        ui.weak("–");
                                    }
                                }
                            }
                            ui.horizontal(|ui| {
                                if k.summary.is_none()
                                    && ui
                                        .small_button("Run")
                                        .on_hover_text("re-run this kept preset")
                                        .clicked()
                                {
                                    action = CompareAction::Rerun(i);
                                }
                                if ui
                                    .small_button("Load")
                                    .on_hover_text("load this run's parameters")
                                    .clicked()
                                {
                                    action = CompareAction::Load(i);
                                }
                                if ui
                                    .small_button("Remove")
                                    .on_hover_text(format!("remove {}", k.name))
                                    .clicked()
                                {
                                    remove = Some(i);
                                }
                            });
                            ui.end_row();
                        }
                    });
            });
        if let Some(i) = remove {
            self.kept.remove(i);
        }
        ui.separator();
        ui.columns(2, |cols| {
            let ui = &mut cols[0];
            ui.strong("Mean friction power (W)");
            let mut visc = Vec::new();
            let mut bound = Vec::new();
            let mut names = Vec::new();
            let rows = current
                .map(|c| ("current".to_string(), c))
                .into_iter()
                .chain(
                    self.kept
                        .iter()
                        .filter_map(|k| k.summary.as_ref().map(|s| (k.name.clone(), s))),
                );
            for (i, (name, s)) in rows.enumerate() {
                visc.push(
                    Bar::new(i as f64, s.mean_power_viscous_W).name(format!("{name} viscous")),
                );
                bound.push(
                    Bar::new(i as f64, s.mean_power_boundary_W).name(format!("{name} boundary")),
                );
                names.push(name);
            }
            let visc = BarChart::new("viscous", visc)
                .color(Color32::from_rgb(31, 119, 180))
                .width(0.6);
            let bound = BarChart::new("boundary", bound)
                .color(Color32::from_rgb(214, 39, 40))
                .width(0.6)
                .stack_on(&[&visc]);
            let n_bars = names.len() as f64;
            Plot::new("loss_bars")
                .include_x(-0.7)
                .include_x(n_bars - 0.3)
                .include_y(0.0)
                .height(ui.available_height().clamp(120.0, 260.0))
                .legend(Legend::default())
                .y_axis_label("mean P_f (W)")
                .x_axis_formatter(move |m, _| {
                    let i = m.value.round();
                    if (m.value - i).abs() < 1e-6 && i >= 0.0 {
                        names.get(i as usize).cloned().unwrap_or_default()
                    } else {
                        String::new()
                    }
                })
                .allow_scroll(false)
                .show(ui, |pu| {
                    pu.bar_chart(visc);
                    pu.bar_chart(bound);
                });
            let ui = &mut cols[1];
            ui.strong("Sweep");
            ui.horizontal(|ui| {
                let lab = ui.label("Key");
                egui::ComboBox::from_id_salt("sweep_key")
                    .selected_text(&self.sweep.key)
                    .height(300.0)
                    .show_ui(ui, |ui| {
                        for k in numeric_keys {
                            ui.selectable_value(&mut self.sweep.key, k.clone(), k);
                        }
                    })
                    .response
                    .labelled_by(lab.id);
            });
            ui.horizontal(|ui| {
                let lab = ui.label("Values");
                ui.add(
                    egui::TextEdit::singleline(&mut self.sweep.values_text).desired_width(220.0),
                )
                .labelled_by(lab.id)
                .on_hover_text("comma-separated values of the key, in its unit");
            });
            ui.horizontal(|ui| {
                let lab = ui.label("Plot");
                egui::ComboBox::from_id_salt("sweep_metric")
                    .selected_text(METRICS.get(self.sweep.metric).map_or("", |m| m.name))
                    .show_ui(ui, |ui| {
                        for (i, m) in METRICS.iter().enumerate() {
                            ui.selectable_value(&mut self.sweep.metric, i, m.name);
                        }
                    })
                    .response
                    .labelled_by(lab.id);
                if sweep_running {
                    if ui.button("Cancel sweep").clicked() {
                        action = CompareAction::CancelSweep;
                    }
                } else if ui
                    .button("Run sweep")
                    .on_hover_text("run each value in sequence (no fields captured)")
                    .clicked()
                {
                    action = CompareAction::Sweep;
                }
            });
            if let Some(e) = &self.sweep.error {
                ui.colored_label(Color32::from_rgb(200, 40, 40), e);
            }
            let metric = METRICS.get(self.sweep.metric).unwrap_or(&METRICS[0]);
            let pts: Vec<[f64; 2]> = self
                .sweep
                .points
                .iter()
                .map(|(v, s)| [*v, (metric.get)(s)])
                .collect();
            if self.sweep.points.is_empty() {
                ui.weak("No sweep yet: pick a key and values, then Run sweep.");
            }
            Plot::new("sweep_plot")
                .height(ui.available_height().clamp(120.0, 260.0))
                .x_axis_label(self.sweep.key.as_str())
                .y_axis_label(metric.name)
                .allow_scroll(false)
                .show(ui, |pu| {
                    pu.line(Line::new(metric.name, PlotPoints::new(pts.clone())).color(palette(0)));
                    pu.points(
                        Points::new("cases", PlotPoints::new(pts))
                            .radius(4.0)
                            .color(palette(0)),
                    );
                });
        });
        action
    }

    /// What to persist.
    pub fn to_save(&self) -> Vec<KeptSave> {
        self.kept
            .iter()
            .map(|k| KeptSave {
                name: k.name.clone(),
                preset_text: k.preset_text.clone(),
            })
            .collect()
    }

    /// Restores kept runs (without results).
    pub fn from_save(saves: &[KeptSave], sweep: SweepState) -> Self {
        Self {
            kept: saves
                .iter()
                .enumerate()
                .map(|(i, s)| Kept {
                    name: s.name.clone(),
                    preset_text: s.preset_text.clone(),
                    frames: None,
                    summary: None,
                    visible: true,
                    color: i + 1,
                })
                .collect(),
            name: String::new(),
            sweep,
        }
    }
}

fn summary_cells(ui: &mut egui::Ui, s: &Summary) {
    ui.label(&s.model);
    ui.monospace(format!("{:.0}", s.speed_rpm));
    ui.monospace(format!("{:.2}", s.mean_power_friction_W));
    ui.monospace(format!("{:.1} %", 100.0 * (1.0 - s.boundary_share)));
    ui.monospace(format!("{:.1} %", 100.0 * s.boundary_share));
    ui.monospace(format!("{:.3}", s.min_h_um));
    ui.monospace(format!("{:.2}", s.min_lambda));
    ui.monospace(format!("{:.2}", s.mean_abs_friction_m45_45_N));
    ui.monospace(format!("{:.2}", s.mean_abs_friction_m45_0_N));
    ui.monospace(format!("{:.2}", s.mean_abs_friction_0_45_N));
}
