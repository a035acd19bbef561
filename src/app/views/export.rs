//! Export: the cycle CSV, the fields at the current angle, the summary
//! JSON, the compare table, and each cycle plot as SVG (written from the
//! plotted series, [`crate::figures::plot_svg`]) or PNG (that SVG rasterised at the chosen
//! size by [`crate::figures::raster`], resvg with the embedded DejaVu Sans,
//! so it needs no window and is the same headless). Every file is written atomically
//! ([`crate::output::write_atomic`]); a failed write says why. On the web
//! the files are browser downloads and PNG export is absent (resvg is
//! native-only).

use crate::app::run::run_result::RunResult;
use crate::figures::cycle_spec::PlotSpec;
use crate::model::CycleResult;
use crate::output::{cycle_csv, fields_csv, summary_json, write_atomic};
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};

/// The export settings (persisted).
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
#[serde(default)]
pub struct ExportState {
    /// Output directory.
    pub dir: String,
    /// Figure width (px).
    pub width: u32,
    /// Figure height (px).
    pub height: u32,
}

impl Default for ExportState {
    fn default() -> Self {
        Self {
            dir: "out/gui".into(),
            width: 900,
            height: 420,
        }
    }
}

/// What the export tab asks the app to do.
#[derive(Debug, Clone, PartialEq)]
pub enum ExportAction {
    /// Nothing.
    None,
    /// Write cycle.csv.
    CycleCsv,
    /// Write fields at the current angle.
    FieldsCsv,
    /// Write summary.json.
    SummaryJson,
    /// Write compare.csv.
    CompareCsv,
    /// Write a plot as SVG.
    Svg(&'static str),
    /// Write a plot as PNG (via a screenshot).
    Png(&'static str),
    /// Everything (CSV, JSON, every SVG).
    All,
}

/// Writes `contents` to `dir/name` atomically, creating `dir`.
pub fn write_file(dir: &Path, name: &str, contents: &[u8]) -> Result<PathBuf, String> {
    std::fs::create_dir_all(dir).map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
    let path = dir.join(name);
    write_atomic(&path, contents).map_err(|e| format!("cannot write {}: {e}", path.display()))?;
    Ok(path)
}

/// cycle.csv of a run.
pub fn cycle_csv_text(run: &RunResult) -> String {
    cycle_csv(&run.result, run.params.model)
}

/// The fields CSV at the step nearest `angle_deg` (long format).
pub fn fields_at_text(run: &RunResult, angle_deg: f64) -> Option<String> {
    let i =
        super::timeline::nearest_index(run.result.fields.iter().map(|f| f.crank_deg), angle_deg)?;
    let one = CycleResult {
        frames: Vec::new(),
        fields: vec![run.result.fields[i].clone()],
        nodes_x_m: run.result.nodes_x_m.clone(),
        stations_theta_rad: run.result.stations_theta_rad.clone(),
        summary: run.result.summary.clone(),
    };
    Some(fields_csv(&one))
}

/// summary.json of a run (with its wall time).
pub fn summary_text(run: &RunResult) -> String {
    let mut s = run.result.summary.clone();
    s.wall_time_s = run.wall_s;
    summary_json(&s)
}

/// The fields file name at an angle.
pub fn fields_name(angle_deg: f64) -> String {
    let a = angle_deg.round() as i64;
    if a < 0 {
        format!("fields_at_m{}deg.csv", -a)
    } else {
        format!("fields_at_{a}deg.csv")
    }
}

impl ExportState {
    /// The tab: returns what to write.
    pub fn ui(
        &mut self,
        ui: &mut egui::Ui,
        have_result: bool,
        specs: &[PlotSpec],
        angle_deg: f64,
    ) -> ExportAction {
        let mut act = ExportAction::None;
        self.directory_ui(ui);
        ui.add_space(6.0);
        ui.add_enabled_ui(have_result, |ui| {
            ui.strong("Data");
            ui.horizontal_wrapped(|ui| {
                if ui
                    .button("Cycle CSV")
                    .on_hover_text("cycle.csv: one row per crank step, units in the headers")
                    .clicked()
                {
                    act = ExportAction::CycleCsv;
                }
                if ui
                    .button("Fields CSV")
                    .on_hover_text(format!(
                        "{}: h, p, cavitation at the current angle",
                        fields_name(angle_deg)
                    ))
                    .clicked()
                {
                    act = ExportAction::FieldsCsv;
                }
                if ui
                    .button("Summary JSON")
                    .on_hover_text("summary.json: cycle means, windows, solver statistics")
                    .clicked()
                {
                    act = ExportAction::SummaryJson;
                }
                if ui
                    .button("Compare CSV")
                    .on_hover_text("compare.csv: the compare tab's table")
                    .clicked()
                {
                    act = ExportAction::CompareCsv;
                }
                if ui
                    .button("Export all")
                    .on_hover_text("CSV, JSON and every plot as SVG")
                    .clicked()
                {
                    act = ExportAction::All;
                }
            });
            ui.add_space(6.0);
            ui.strong("Figures");
            ui.horizontal(|ui| {
                ui.add(
                    egui::DragValue::new(&mut self.width)
                        .range(200..=4000)
                        .suffix(" px"),
                )
                .on_hover_text("figure width");
                ui.label("×");
                ui.add(
                    egui::DragValue::new(&mut self.height)
                        .range(150..=3000)
                        .suffix(" px"),
                )
                .on_hover_text("figure height");
            });
            egui::Grid::new("export_plots").show(ui, |ui| {
                for s in specs {
                    ui.label(&s.title);
                    if ui
                        .button(format!("{} SVG", s.id))
                        .on_hover_text("vector figure from the plotted series")
                        .clicked()
                    {
                        act = ExportAction::Svg(s.id);
                    }
                    #[cfg(not(target_arch = "wasm32"))]
                    if ui
                        .button(format!("{} PNG", s.id))
                        .on_hover_text("the SVG figure rasterised at the chosen size")
                        .clicked()
                    {
                        act = ExportAction::Png(s.id);
                    }
                    ui.end_row();
                }
            });
        });
        if !have_result {
            ui.weak("Run first: there is nothing to export yet.");
        }
        act
    }

    /// Where files go: a directory on the desktop.
    #[cfg(not(target_arch = "wasm32"))]
    fn directory_ui(&mut self, ui: &mut egui::Ui) {
        ui.horizontal(|ui| {
            let lab = ui.label("Directory");
            ui.add(egui::TextEdit::singleline(&mut self.dir).desired_width(300.0))
                .labelled_by(lab.id);
            if ui
                .button("Choose…")
                .on_hover_text("pick the output directory")
                .clicked()
                && crate::app::platform::dialogs::dialogs_enabled()
            {
                if let Some(d) = rfd::FileDialog::new()
                    .set_directory(&self.dir)
                    .pick_folder()
                {
                    self.dir = d.display().to_string();
                }
            }
        });
    }

    /// Where files go: the browser's downloads on the web.
    #[cfg(target_arch = "wasm32")]
    fn directory_ui(&mut self, ui: &mut egui::Ui) {
        ui.label(
            "Each file is offered as a browser download (PNG export is desktop only: use SVG).",
        );
    }
}
