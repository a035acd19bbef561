//! The app: its state, persistence and layout. Each frame it polls the
//! runner, advances the timeline and lays out the toolbar, the parameters
//! panel, the timeline bar and the selected tab.

use super::platform::presets::{list_presets, PresetEntry};
use super::run::job::{JobKind, RunMsg};
use super::run::run_result::RunResult;
use super::run::runner::Runner;
use super::views::compare::{Compare, CompareAction, KeptSave, SweepState};
use super::views::cycle_plots::cycle_plots_ui;
use super::views::export::{self, ExportAction, ExportState};
use super::views::fields::{field_map_ui, profile_ui, FieldKind};
use super::views::modes::{compute_modes, ModesData, ModesView};
use super::views::params_panel::{with_value, EditorSave, ParamEditor};
use super::views::ring3d::{Ring3dData, Ring3dView};
use super::views::timeline::Timeline;
use crate::figures::cycle_spec::{cycle_specs, PlotSpec, Rgba, Source};
use crate::model::{CycleResult, Frame, Params};
use egui::{Color32, RichText, Vec2};
use serde::{Deserialize, Serialize};
use std::path::PathBuf;
use std::sync::Arc;

mod export_actions;
mod tabs;
mod toolbar;

/// The tabs of the central area.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
pub enum Tab {
    /// Cycle plots.
    #[default]
    Cycle,
    /// Schematic, ring deflection, film and pressure fields.
    RingFilm,
    /// The 3D ring (wgpu).
    Ring3d,
    /// Natural modes.
    Modes,
    /// Kept runs and sweeps.
    Compare,
    /// Files.
    Export,
}

impl Tab {
    const ALL: [(Tab, &'static str); 6] = [
        (Tab::Cycle, "Cycle plots"),
        (Tab::RingFilm, "Ring & film"),
        (Tab::Ring3d, "3D ring"),
        (Tab::Modes, "Modes"),
        (Tab::Compare, "Compare"),
        (Tab::Export, "Export"),
    ];
}

/// What is persisted between launches.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq, Default)]
#[serde(default)]
pub struct AppSave {
    /// The parameters being edited.
    pub editor: EditorSave,
    /// Kept runs' presets.
    pub kept: Vec<KeptSave>,
    /// Sweep settings.
    pub sweep: SweepState,
    /// Selected tab.
    pub tab: Tab,
    /// Auto re-run on change.
    pub auto_run: bool,
    /// Timeline settings.
    pub timeline: Timeline,
    /// Deflection exaggeration.
    pub exaggeration: f64,
    /// Station of the profile plots.
    pub station: usize,
    /// Export settings.
    pub export: ExportState,
}

/// A status line message.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Status {
    /// Text.
    pub text: String,
    /// An error (red).
    pub error: bool,
}

enum Pending {
    Single {
        params: Box<Params>,
        preset_text: String,
        keep_into: Option<usize>,
    },
    Sweep,
}

/// The explorer app.
pub struct ExplorerApp {
    /// The parameters.
    pub editor: ParamEditor,
    /// The picker's presets.
    pub presets: Vec<PresetEntry>,
    /// The runner.
    pub runner: Runner,
    /// The last complete result.
    pub result: Option<Arc<RunResult>>,
    /// Frames of the cycle being computed.
    pub streaming: Vec<Frame>,
    /// The timeline.
    pub timeline: Timeline,
    /// Kept runs and the sweep.
    pub compare: Compare,
    /// Export settings.
    pub export: ExportState,
    /// Modes tab.
    pub modes_view: ModesView,
    /// The 3D ring tab.
    pub ring3d: Ring3dView,
    /// Selected tab.
    pub tab: Tab,
    /// Auto re-run on change.
    pub auto_run: bool,
    /// Deflection exaggeration.
    pub exaggeration: f64,
    /// Station of the profile plots.
    pub station: usize,
    /// Status line.
    pub status: Status,
    pending: Option<Pending>,
    ran_revision: u64,
    seen_revision: u64,
    changed_at: Option<f64>,
    modes_cache: Option<(u64, Result<ModesData, String>)>,
    /// The cycle plots of the last frame and what they were built from.
    plot_cache: std::cell::RefCell<Option<(PlotKey, Arc<Vec<PlotSpec>>)>>,
    /// Start a run on the first frame (the desktop app; not the tests).
    pub run_on_start: bool,
}

/// What the cycle plots are built from (see [`ExplorerApp::plot_specs`]).
/// The result and the kept runs are held, and compared by identity: held,
/// their memory cannot be reused by a later result.
#[derive(Clone)]
struct PlotKey {
    result: Option<Arc<RunResult>>,
    kept: Vec<(Arc<Vec<Frame>>, usize, String)>,
    streaming: usize,
    sigma_bits: u64,
}

impl PartialEq for PlotKey {
    fn eq(&self, o: &Self) -> bool {
        let same_result = match (&self.result, &o.result) {
            (Some(a), Some(b)) => Arc::ptr_eq(a, b),
            (None, None) => true,
            _ => false,
        };
        same_result
            && self.streaming == o.streaming
            && self.sigma_bits == o.sigma_bits
            && self.kept.len() == o.kept.len()
            && self
                .kept
                .iter()
                .zip(&o.kept)
                .all(|(a, b)| Arc::ptr_eq(&a.0, &b.0) && a.1 == b.1 && a.2 == b.2)
    }
}

impl Default for ExplorerApp {
    fn default() -> Self {
        Self::from_save(AppSave {
            exaggeration: 2000.0,
            ..Default::default()
        })
    }
}

impl ExplorerApp {
    /// Restores the app from eframe's storage (or starts fresh).
    pub fn from_storage(storage: Option<&dyn eframe::Storage>) -> Self {
        let save: Option<AppSave> = storage.and_then(|s| eframe::get_value(s, eframe::APP_KEY));
        let mut app = match save {
            Some(s) => Self::from_save(s),
            None => Self::default(),
        };
        app.run_on_start = true;
        app
    }

    /// The app from a saved state.
    pub fn from_save(s: AppSave) -> Self {
        let mut timeline = s.timeline.clone();
        timeline.playing = false;
        Self {
            editor: ParamEditor::from_save(&s.editor),
            presets: list_presets(std::path::Path::new("presets")),
            runner: Runner::default(),
            result: None,
            streaming: Vec::new(),
            timeline,
            compare: Compare::from_save(&s.kept, s.sweep.clone()),
            export: s.export.clone(),
            modes_view: ModesView::default(),
            ring3d: Ring3dView::default(),
            tab: s.tab,
            auto_run: s.auto_run,
            exaggeration: if s.exaggeration > 0.0 {
                s.exaggeration
            } else {
                2000.0
            },
            station: s.station,
            status: Status::default(),
            pending: None,
            ran_revision: 0,
            seen_revision: 0,
            changed_at: None,
            modes_cache: None,
            plot_cache: Default::default(),
            run_on_start: false,
        }
    }

    /// An app on preset text (tests, files given on the command line).
    pub fn with_preset(label: &str, text: &str, base_dir: PathBuf) -> Result<Self, String> {
        let mut app = Self::default();
        app.editor.load_text(label, text, base_dir)?;
        Ok(app)
    }

    /// What the machine-readable status reports (`super::run::status`).
    pub fn status_view(&self) -> super::run::status::StatusView<'_> {
        super::run::status::StatusView {
            running: self.runner.is_running(),
            fraction: self.runner.fraction,
            cycle: self.runner.cycle,
            sweep: self.runner.is_sweep(),
            streamed_frames: self.streaming.len(),
            error: self.status.error.then_some(self.status.text.as_str()),
            result: self.result.as_deref(),
            playing: self.timeline.playing,
            angle_deg: self.timeline.angle_deg,
        }
    }

    /// What to persist.
    pub fn to_save(&self) -> AppSave {
        AppSave {
            editor: self.editor.to_save(),
            kept: self.compare.to_save(),
            sweep: self.compare.sweep.clone(),
            tab: self.tab,
            auto_run: self.auto_run,
            timeline: self.timeline.clone(),
            exaggeration: self.exaggeration,
            station: self.station,
            export: self.export.clone(),
        }
    }

    pub(super) fn say(&mut self, text: impl Into<String>, error: bool) {
        self.status = Status {
            text: text.into(),
            error,
        };
    }

    /// Starts a run of the current parameters (cancelling any other job);
    /// refused, with the reason in the status line, if they are invalid.
    pub fn start_run(&mut self, ctx: Option<egui::Context>) -> bool {
        let Some(params) = self.editor.params().cloned() else {
            let why = self.editor.problem().unwrap_or_default();
            self.say(format!("not run: {why}"), true);
            return false;
        };
        self.ran_revision = self.editor.revision;
        self.changed_at = None;
        self.streaming.clear();
        self.pending = Some(Pending::Single {
            params: Box::new(params.clone()),
            preset_text: self.editor.toml_text(),
            keep_into: None,
        });
        self.runner.start(JobKind::Single(Box::new(params)), ctx);
        self.say("running…", false);
        true
    }

    /// Cancels the running job.
    pub fn cancel_run(&mut self) {
        if self.runner.is_running() {
            self.runner.cancel();
            self.pending = None;
            self.streaming.clear();
            self.say("cancelled", false);
        }
    }

    /// Sets the shown result directly (tests, snapshots).
    pub fn set_result(&mut self, params: Params, result: CycleResult) {
        self.result = Some(Arc::new(RunResult {
            params,
            preset_text: self.editor.toml_text(),
            result,
            wall_s: 0.0,
            solver_s: 0.0,
        }));
    }

    /// Keeps the current result as a named snapshot (fields dropped to save memory).
    pub fn keep_current(&mut self, name: &str) -> bool {
        let Some(r) = &self.result else { return false };
        self.compare.keep(
            name.to_string(),
            r.preset_text.clone(),
            r.result.frames.clone(),
            r.result.summary.clone(),
        );
        true
    }

    fn start_sweep(&mut self, ctx: Option<egui::Context>) {
        let sw = &self.compare.sweep;
        let values = match super::views::compare::parse_values(&sw.values_text) {
            Ok(v) => v,
            Err(e) => {
                self.compare.sweep.error = Some(e);
                return;
            }
        };
        let key = sw.key.clone();
        let mut cases = Vec::new();
        for v in values {
            let value = match self.editor.value(&key) {
                Some(toml::Value::Integer(_)) => toml::Value::Integer(v.round() as i64),
                _ => toml::Value::Float(v),
            };
            let file = match with_value(&self.editor.file, &key, Some(value)) {
                Ok(f) => f,
                Err(e) => {
                    self.compare.sweep.error = Some(format!("{key} = {v}: {e}"));
                    return;
                }
            };
            match self.editor.validate_file(&file) {
                Ok(p) => cases.push((v, p)),
                Err(e) => {
                    self.compare.sweep.error = Some(format!("{key} = {v}: {e}"));
                    return;
                }
            }
        }
        self.compare.sweep.error = None;
        self.compare.sweep.points.clear();
        self.pending = Some(Pending::Sweep);
        self.runner.start(JobKind::Sweep { key, cases }, ctx);
        self.say("sweep running…", false);
    }

    fn rerun_kept(&mut self, i: usize, ctx: Option<egui::Context>) {
        let Some(k) = self.compare.kept.get(i) else {
            return;
        };
        let text = k.preset_text.clone();
        let lp =
            match crate::preset::parse_preset(&k.name, &text, self.editor.base_dir.clone(), &[]) {
                Ok(lp) => lp,
                Err(e) => return self.say(e.to_string(), true),
            };
        match self.editor.validate_file(&lp.file) {
            Ok(p) => {
                self.pending = Some(Pending::Single {
                    params: Box::new(p.clone()),
                    preset_text: text,
                    keep_into: Some(i),
                });
                self.runner.start(JobKind::Single(Box::new(p)), ctx);
                self.say(format!("re-running {}…", k.name), false);
            }
            Err(e) => self.say(e.to_string(), true),
        }
    }

    /// Polls the runner: streams frames, takes a finished result.
    pub fn poll_runner(&mut self) {
        for m in self.runner.poll() {
            match m {
                RunMsg::Progress { .. } => {}
                RunMsg::Frames(f) => self.streaming = f,
                RunMsg::Done {
                    result,
                    wall_s,
                    solver_s,
                } => {
                    self.streaming.clear();
                    if let Some(Pending::Single {
                        params,
                        preset_text,
                        keep_into,
                    }) = self.pending.take()
                    {
                        match keep_into.and_then(|i| self.compare.kept.get_mut(i)) {
                            Some(k) => {
                                k.frames = Some(Arc::new(result.frames.clone()));
                                k.summary = Some(result.summary.clone());
                                let name = k.name.clone();
                                self.say(format!("{name}: done in {wall_s:.2} s"), false);
                            }
                            None => {
                                let s = &result.summary;
                                let msg = format!(
                                    "done in {wall_s:.2} s: mean P_f = {:.2} W, min h = {:.3} µm{}",
                                    s.mean_power_friction_W,
                                    s.min_h_um,
                                    match s.period_cycles {
                                        1 => "",
                                        2 => " (cycles alternate in pairs: the last one shown)",
                                        _ => " (not periodic: raise max cycles)",
                                    }
                                );
                                self.result = Some(Arc::new(RunResult {
                                    params: *params,
                                    preset_text,
                                    result: *result,
                                    wall_s,
                                    solver_s,
                                }));
                                self.say(msg, false);
                            }
                        }
                    }
                }
                RunMsg::SweepCase { value, summary, .. } => {
                    self.compare.sweep.points.push((value, *summary));
                }
                RunMsg::SweepDone => {
                    self.pending = None;
                    self.say(
                        format!("sweep done: {} cases", self.compare.sweep.points.len()),
                        false,
                    );
                }
                RunMsg::Failed(e) => {
                    self.pending = None;
                    self.streaming.clear();
                    self.say(format!("run failed: {e}"), true);
                }
                RunMsg::Cancelled => {
                    self.pending = None;
                    self.streaming.clear();
                }
            }
        }
    }

    pub(super) fn load_entry(&mut self, e: &PresetEntry) {
        match self.editor.load_entry(e) {
            Ok(()) => self.say(format!("loaded {}", e.label()), false),
            Err(m) => self.say(m, true),
        }
    }

    /// Loads a preset file from disk.
    pub fn load_preset_path(&mut self, path: &std::path::Path) {
        match std::fs::read_to_string(path) {
            Ok(text) => {
                let e = PresetEntry {
                    name: path
                        .file_name()
                        .map(|n| n.to_string_lossy().to_string())
                        .unwrap_or_default(),
                    path: Some(path.to_path_buf()),
                    text,
                };
                self.load_entry(&e);
            }
            Err(err) => self.say(
                format!("{}: cannot read the file: {err}", path.display()),
                true,
            ),
        }
    }

    /// Imports a pressure trace from text.
    pub fn import_pressure(&mut self, path: &str, text: String) {
        match self.editor.import_pressure_csv(path, text) {
            Ok(()) => self.say(
                format!("pressure trace {path} imported (pressure.kind = csv)"),
                false,
            ),
            Err(e) => self.say(e, true),
        }
    }

    /// The cycle plots' specs (current result, kept runs, streaming cycle),
    /// built once for what they show and reused by every frame until it
    /// changes (a new result, a kept run shown or hidden, a streamed step).
    pub fn plot_specs(&self) -> Arc<Vec<PlotSpec>> {
        let key = self.plot_key();
        let mut cache = self.plot_cache.borrow_mut();
        if let Some((k, specs)) = cache.as_ref() {
            if *k == key {
                return specs.clone();
            }
        }
        let specs = Arc::new(self.build_plot_specs());
        *cache = Some((key, specs.clone()));
        specs
    }

    fn plot_key(&self) -> PlotKey {
        PlotKey {
            result: self.result.clone(),
            kept: self
                .compare
                .kept
                .iter()
                .filter(|k| k.visible)
                .filter_map(|k| {
                    k.frames
                        .as_ref()
                        .map(|f| (f.clone(), k.color, k.name.clone()))
                })
                .collect(),
            streaming: self.streaming.len(),
            sigma_bits: self.editor.params().map_or(0, |p| p.sigma_m.to_bits()),
        }
    }

    fn build_plot_specs(&self) -> Vec<PlotSpec> {
        let mut sources = Vec::new();
        if let Some(r) = &self.result {
            sources.push(Source {
                name: "",
                table: &r.result.frames,
                dashed: false,
                color: None,
            });
        }
        for k in &self.compare.kept {
            if let (true, Some(f)) = (k.visible, &k.frames) {
                sources.push(Source {
                    name: &k.name,
                    table: f.as_ref(),
                    dashed: true,
                    color: Some(crate::figures::cycle_spec::palette(k.color)),
                });
            }
        }
        if !self.streaming.is_empty() {
            sources.push(Source {
                name: "running",
                table: &self.streaming,
                dashed: true,
                color: Some(Rgba::rgb(120, 120, 120)),
            });
        }
        let sigma = self
            .result
            .as_ref()
            .map(|r| r.sigma_um())
            .or_else(|| self.editor.params().map(|p| p.sigma_m * 1e6))
            .unwrap_or(f64::NAN);
        cycle_specs(&sources, sigma)
    }

    fn modes_data(&mut self) -> Option<&Result<ModesData, String>> {
        let rev = self.editor.revision;
        let fresh = self.modes_cache.as_ref().is_some_and(|(r, _)| *r == rev);
        if !fresh {
            let p = self.editor.params()?;
            self.modes_cache = Some((rev, compute_modes(p)));
        }
        self.modes_cache.as_ref().map(|(_, d)| d)
    }

    /// Auto re-run: a valid change starts a run once no edit came for 0.6 s.
    fn auto_rerun(&mut self, ctx: &egui::Context) {
        // auto re-run, debounced
        let now = ctx.input(|i| i.time);
        if self.editor.revision != self.seen_revision {
            // every edit restarts the debounce interval
            self.seen_revision = self.editor.revision;
            self.changed_at = Some(now);
        }
        let due = self.editor.revision != self.ran_revision
            && self.auto_run
            && self.editor.params().is_some();
        match self.changed_at {
            Some(t) if due && now - t > 0.6 => {
                self.start_run(Some(ctx.clone()));
            }
            Some(_) if due => ctx.request_repaint_after(std::time::Duration::from_millis(120)),
            _ => {}
        }
    }

    /// One frame of the whole app.
    pub fn show(&mut self, ui: &mut egui::Ui) {
        let ctx = ui.ctx().clone();
        if std::mem::take(&mut self.run_on_start)
            && self.result.is_none()
            && self.editor.params().is_some()
        {
            self.start_run(Some(ctx.clone()));
        }
        self.poll_runner();
        self.handle_dropped(&ctx);
        let dt = ctx.input(|i| i.stable_dt as f64);
        if self.timeline.advance(dt) {
            ctx.request_repaint();
        }
        if self.runner.is_running() {
            ctx.request_repaint_after(std::time::Duration::from_millis(50));
        }
        if ctx.input(|i| i.key_pressed(egui::Key::Space)) && !ctx.egui_wants_keyboard_input() {
            self.timeline.playing = !self.timeline.playing;
        }

        egui::Panel::top("toolbar").show(ui, |ui| self.toolbar_ui(ui));
        egui::Panel::left("params")
            .resizable(true)
            .default_size(330.0)
            .show(ui, |ui| {
                ui.heading("Parameters");
                egui::ScrollArea::vertical()
                    .id_salt("params_scroll")
                    .show(ui, |ui| self.editor.ui(ui));
            });
        egui::Panel::bottom("timeline").show(ui, |ui| {
            let frames = self
                .result
                .as_ref()
                .map(|r| r.result.frames.as_slice())
                .unwrap_or(&[]);
            let frame = self.timeline.frame(frames).copied();
            self.timeline.ui(ui, frame.as_ref());
        });
        egui::CentralPanel::default().show(ui, |ui| {
            ui.horizontal(|ui| {
                for (t, name) in Tab::ALL {
                    ui.selectable_value(&mut self.tab, t, name);
                }
            });
            ui.separator();
            self.tab_ui(ui);
        });
        self.auto_rerun(&ctx);
    }
}

impl eframe::App for ExplorerApp {
    fn ui(&mut self, ui: &mut egui::Ui, _frame: &mut eframe::Frame) {
        self.show(ui);
        #[cfg(target_arch = "wasm32")]
        super::platform::web::publish_status(
            super::run::status::status_json(&self.status_view()).to_string(),
        );
    }

    /// On the web eframe saves only on this interval and when the page
    /// loses focus (closing a tab gives no chance to save): save often.
    #[cfg(target_arch = "wasm32")]
    fn auto_save_interval(&self) -> std::time::Duration {
        std::time::Duration::from_secs(5)
    }

    fn save(&mut self, storage: &mut dyn eframe::Storage) {
        eframe::set_value(storage, eframe::APP_KEY, &self.to_save());
    }
}
