//! The parameters panel: every key of the preset schema, grouped by section
//! in collapsible panels, each with its unit (from the key's suffix), a
//! tooltip and the core's range check. Values are edited as text; a value
//! that does not parse, or that the core's validation
//! ([`crate::preset::to_params_with`]) rejects, is marked red with the
//! message next to it, and the run is refused until it is fixed.

use crate::app::platform::presets::{read_data_file, PresetEntry};
use crate::model::Params;
use crate::preset::{parse_preset, to_params_with, LoadedPreset, PresetError, PresetFile};
use egui::{Color32, RichText};
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::path::PathBuf;

/// Width of the field labels (points).
const LABEL_WIDTH: f32 = 150.0;

pub use crate::preset::keys::SECTIONS;
use crate::preset::keys::{self, Key, Start};

/// The registry entry of `section.key`.
pub fn key_spec(key: &str) -> Option<&'static Key> {
    keys::find(key)
}

/// Allowed values of the string keys that are choices.
pub fn choices(key: &str) -> Option<&'static [&'static str]> {
    key_spec(key).and_then(Key::choices)
}

/// Whether `section.key` is optional (absent unless set).
pub fn is_optional(key: &str) -> bool {
    key_spec(key).is_some_and(|k| k.optional.is_some())
}

/// (label, unit, tooltip) of a key from the registry; a key the registry
/// does not know (none should exist: a test enumerates them) shows its
/// name.
pub fn doc(key: &str) -> (String, &'static str, String) {
    match key_spec(key) {
        Some(k) => (
            k.label.to_string(),
            if k.unit.is_empty() { "–" } else { k.unit },
            format!("{}\nallowed: {}", k.tooltip, k.allowed()),
        ),
        None => (
            key.rsplit('.').next().unwrap_or(key).replace('_', " "),
            "–",
            String::new(),
        ),
    }
}

/// The panel's key order: the registry's, section by section.
fn schema_order() -> Vec<(String, Vec<String>)> {
    SECTIONS
        .iter()
        .map(|(s, _)| {
            let names = keys::KEYS
                .iter()
                .filter(|k| k.section == *s)
                .map(|k| k.name.to_string())
                .collect();
            (s.to_string(), names)
        })
        .collect()
}

/// Formats a number for its text field (no binary noise, exponent when tiny).
pub fn format_number(v: f64) -> String {
    if v != 0.0 && (v.abs() < 1e-3 || v.abs() >= 1e7) {
        format!("{v:e}")
    } else {
        format!("{v}")
    }
}

fn value_text(v: &toml::Value) -> String {
    match v {
        toml::Value::Float(f) => format_number(*f),
        toml::Value::Integer(i) => i.to_string(),
        toml::Value::String(s) => s.clone(),
        toml::Value::Boolean(b) => b.to_string(),
        toml::Value::Array(a) => a
            .iter()
            .map(|v| match v {
                // A table (rows of a per-order key): each row bracketed.
                toml::Value::Array(_) => format!("[{}]", value_text(v)),
                _ => value_text(v),
            })
            .collect::<Vec<_>>()
            .join(", "),
        other => other.to_string(),
    }
}

/// Parses the text of a field as a value of the same type as `like`.
fn parse_like(like: &toml::Value, text: &str) -> Result<toml::Value, String> {
    let t = text.trim();
    match like {
        toml::Value::Float(_) => t
            .parse::<f64>()
            .ok()
            .filter(|v| v.is_finite())
            .map(toml::Value::Float)
            .ok_or_else(|| format!("'{t}' is not a number")),
        toml::Value::Integer(_) => t
            .parse::<i64>()
            .map(toml::Value::Integer)
            .map_err(|_| format!("'{t}' is not a whole number")),
        toml::Value::Boolean(_) => t
            .parse::<bool>()
            .map(toml::Value::Boolean)
            .map_err(|_| "true or false".to_string()),
        toml::Value::String(_) => Ok(toml::Value::String(t.to_string())),
        toml::Value::Array(_) => {
            let wrapped = format!("v = [{t}]");
            toml::from_str::<toml::Table>(&wrapped)
                .ok()
                .and_then(|mut tb| tb.remove("v"))
                .ok_or_else(|| format!("'{t}' is not a comma-separated list of numbers"))
        }
        _ => Err("unsupported value".into()),
    }
}

/// Which key a validation error names (carried by the error), and the
/// short text to show there.
pub fn error_key(e: &PresetError) -> (Option<String>, String) {
    match e {
        PresetError::OutOfRange {
            key,
            value,
            allowed,
            ..
        } => (
            Some(key.clone()),
            format!("{value} is out of range: allowed {allowed}"),
        ),
        PresetError::Io { path, reason, key } => {
            (key.clone(), format!("cannot read {path}: {reason}"))
        }
        PresetError::DataFile { key, .. } => (key.clone(), e.to_string()),
        other => (None, other.to_string()),
    }
}

/// The persisted part of the editor: where the preset came from and its
/// current (edited) text.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
#[serde(default)]
pub struct EditorSave {
    /// Label of the preset (path or `embedded:NAME`).
    pub label: String,
    /// Directory relative data files start from.
    pub base_dir: PathBuf,
    /// The text as loaded (for reset and line numbers in messages).
    pub original_text: String,
    /// The edited preset as TOML.
    pub current_text: String,
    /// Data files imported or dropped in the app (path → text).
    pub imported: BTreeMap<String, String>,
}

impl Default for EditorSave {
    fn default() -> Self {
        let e = crate::app::platform::presets::default_entry();
        Self {
            label: e.label(),
            base_dir: e.base_dir(),
            original_text: e.text.clone(),
            current_text: e.text,
            imported: BTreeMap::new(),
        }
    }
}

/// The parameter editor: the preset being edited and its validation.
pub struct ParamEditor {
    /// Preset label (path or `embedded:NAME`).
    pub label: String,
    /// Directory relative data files start from.
    pub base_dir: PathBuf,
    /// The text as loaded.
    pub original_text: String,
    /// The preset's values.
    pub file: PresetFile,
    /// Imported data files.
    pub imported: BTreeMap<String, String>,
    /// Text buffers of the fields being edited.
    buffers: BTreeMap<String, String>,
    /// Keys whose text does not parse (key → message).
    pub parse_errors: BTreeMap<String, String>,
    /// The validated parameters, or the core's error.
    pub validated: Result<Params, PresetError>,
    /// Bumped on every change (drives auto re-run).
    pub revision: u64,
    order: Vec<(String, Vec<String>)>,
}

impl ParamEditor {
    /// An editor on the embedded default preset.
    pub fn new() -> Self {
        Self::from_save(&EditorSave::default())
    }

    /// Restores a saved editor; falls back to the default preset if the
    /// saved text no longer parses.
    pub fn from_save(s: &EditorSave) -> Self {
        let mut ed = Self {
            label: String::new(),
            base_dir: PathBuf::new(),
            original_text: String::new(),
            file: PresetFile::default(),
            imported: s.imported.clone(),
            buffers: BTreeMap::new(),
            parse_errors: BTreeMap::new(),
            validated: Err(PresetError::Override {
                arg: String::new(),
                message: "not validated".into(),
            }),
            revision: 0,
            order: schema_order(),
        };
        let ok = ed
            .load_text(&s.label, &s.current_text, s.base_dir.clone())
            .is_ok();
        if ok {
            ed.original_text = s.original_text.clone();
            ed.revalidate();
        } else {
            let d = EditorSave::default();
            let _ = ed.load_text(&d.label, &d.current_text, d.base_dir);
        }
        ed
    }

    /// What to persist.
    pub fn to_save(&self) -> EditorSave {
        EditorSave {
            label: self.label.clone(),
            base_dir: self.base_dir.clone(),
            original_text: self.original_text.clone(),
            current_text: self.toml_text(),
            imported: self.imported.clone(),
        }
    }

    /// Loads preset text; on a parse error nothing changes and the message
    /// (file, line, column) is returned.
    pub fn load_text(&mut self, label: &str, text: &str, base_dir: PathBuf) -> Result<(), String> {
        let lp = parse_preset(label, text, base_dir.clone(), &[]).map_err(|e| e.to_string())?;
        self.label = label.to_string();
        self.base_dir = base_dir;
        self.original_text = text.to_string();
        self.file = lp.file;
        self.buffers.clear();
        self.parse_errors.clear();
        self.revalidate();
        Ok(())
    }

    /// Loads a preset entry of the picker.
    pub fn load_entry(&mut self, e: &PresetEntry) -> Result<(), String> {
        self.load_text(&e.label(), &e.text, e.base_dir())
    }

    /// Back to the values of the file as loaded.
    pub fn reset(&mut self) {
        let (label, text, dir) = (
            self.label.clone(),
            self.original_text.clone(),
            self.base_dir.clone(),
        );
        let _ = self.load_text(&label, &text, dir);
    }

    /// The preset as TOML text.
    pub fn toml_text(&self) -> String {
        crate::preset::to_toml(&self.file).unwrap_or_default()
    }

    /// The loaded preset as the core sees it.
    pub fn loaded(&self) -> LoadedPreset {
        LoadedPreset {
            path: self.label.clone(),
            source: self.original_text.clone(),
            base_dir: self.base_dir.clone(),
            file: self.file.clone(),
            overridden: Vec::new(),
        }
    }

    /// Validates a preset file through the core (data files through the
    /// imported ones, then the disk).
    pub fn validate_file(&self, file: &PresetFile) -> Result<Params, PresetError> {
        let mut lp = self.loaded();
        lp.file = file.clone();
        let imported = &self.imported;
        to_params_with(&lp, &|p| read_data_file(imported, p))
    }

    /// Re-runs the core's validation.
    pub fn revalidate(&mut self) {
        self.validated = self.validate_file(&self.file);
        self.revision += 1;
    }

    /// Valid parameters, if every field parses and the core accepts them.
    pub fn params(&self) -> Option<&Params> {
        if !self.parse_errors.is_empty() {
            return None;
        }
        self.validated.as_ref().ok()
    }

    /// Why the current values cannot run, if they cannot.
    pub fn problem(&self) -> Option<String> {
        if let Some((k, m)) = self.parse_errors.iter().next() {
            return Some(format!("{k}: {m}"));
        }
        self.validated.as_ref().err().map(|e| e.to_string())
    }

    /// The current value of `section.key`, if present.
    pub fn value(&self, key: &str) -> Option<toml::Value> {
        let (s, k) = key.split_once('.')?;
        let table = toml::Table::try_from(&self.file).ok()?;
        table.get(s)?.as_table()?.get(k).cloned()
    }

    /// Sets `section.key` (None removes an optional key); the file changes
    /// only if the schema accepts the value's type.
    pub fn set_value(&mut self, key: &str, value: Option<toml::Value>) -> Result<(), String> {
        let file = with_value(&self.file, key, value)?;
        self.file = file;
        self.revalidate();
        Ok(())
    }

    /// Sets a key from text as a user typed it (the field turns red if it
    /// does not parse as the key's type).
    pub fn set_text(&mut self, key: &str, text: &str) {
        self.buffers.insert(key.to_string(), text.to_string());
        let like = self
            .value(key)
            .or_else(|| optional_like(key))
            .unwrap_or(toml::Value::Float(0.0));
        match parse_like(&like, text).and_then(|v| with_value(&self.file, key, Some(v))) {
            Ok(file) => {
                self.parse_errors.remove(key);
                self.file = file;
                self.revalidate();
            }
            Err(m) => {
                self.parse_errors.insert(key.to_string(), m);
                self.revision += 1;
            }
        }
    }

    /// Imports a pressure trace: stores its text and points the preset at it.
    pub fn import_pressure_csv(&mut self, path: &str, text: String) -> Result<(), String> {
        self.imported.insert(path.to_string(), text);
        let mut f = with_value(
            &self.file,
            "pressure.kind",
            Some(toml::Value::String("csv".into())),
        )?;
        f = with_value(
            &f,
            "pressure.file",
            Some(toml::Value::String(path.to_string())),
        )?;
        self.file = f;
        self.buffers.remove("pressure.kind");
        self.buffers.remove("pressure.file");
        self.parse_errors.remove("pressure.file");
        self.revalidate();
        match &self.validated {
            Err(e) if error_key(e).0.as_deref() == Some("pressure.file") => Err(e.to_string()),
            _ => Ok(()),
        }
    }

    /// Numeric keys (for the sweep panel).
    pub fn numeric_keys(&self) -> Vec<String> {
        let mut out = Vec::new();
        let table = toml::Table::try_from(&self.file).unwrap_or_default();
        for (s, keys) in &self.order {
            for k in keys {
                let v = table
                    .get(s)
                    .and_then(|t| t.as_table())
                    .and_then(|t| t.get(k));
                if matches!(
                    v,
                    Some(toml::Value::Float(_)) | Some(toml::Value::Integer(_))
                ) {
                    out.push(format!("{s}.{k}"));
                }
            }
        }
        out
    }

    /// The parameters panel.
    pub fn ui(&mut self, ui: &mut egui::Ui) {
        let table = toml::Table::try_from(&self.file).unwrap_or_default();
        let (err_key, err_msg) = match &self.validated {
            Err(e) => {
                let (k, m) = error_key(e);
                (k, Some(m))
            }
            Ok(_) => (None, None),
        };
        if let (None, Some(m)) = (&err_key, &err_msg) {
            ui.colored_label(Color32::from_rgb(200, 40, 40), m);
        }
        let order = self.order.clone();
        for (section, title) in SECTIONS {
            let keys: Vec<String> = order
                .iter()
                .find(|(s, _)| s == section)
                .map(|(_, k)| k.clone())
                .unwrap_or_default();
            let sect = table
                .get(*section)
                .and_then(|v| v.as_table())
                .cloned()
                .unwrap_or_default();
            let mut all_keys = keys.clone();
            for k in sect.keys() {
                if !all_keys.contains(k) {
                    all_keys.push(k.clone());
                }
            }
            let has_error = all_keys.iter().any(|k| {
                let key = format!("{section}.{k}");
                self.parse_errors.contains_key(&key) || err_key.as_deref() == Some(key.as_str())
            });
            let header = if has_error {
                RichText::new(format!("{title} (!)")).color(Color32::from_rgb(200, 40, 40))
            } else {
                RichText::new(*title)
            };
            egui::CollapsingHeader::new(header)
                .id_salt(("section", *section))
                .default_open(matches!(*section, "engine" | "ring" | "model") || has_error)
                .show(ui, |ui| {
                    for k in &all_keys {
                        let key = format!("{section}.{k}");
                        let value = sect.get(k).cloned();
                        let msg = self.parse_errors.get(&key).cloned().or_else(|| {
                            (err_key.as_deref() == Some(key.as_str()))
                                .then(|| err_msg.clone())
                                .flatten()
                        });
                        self.field_ui(ui, &key, value, msg);
                    }
                });
        }
    }

    fn field_ui(
        &mut self,
        ui: &mut egui::Ui,
        key: &str,
        value: Option<toml::Value>,
        msg: Option<String>,
    ) {
        let (label, unit, tip) = doc(key);
        let tip = format!("{tip}\nkey: {key}");
        let bad = msg.is_some();
        let red = Color32::from_rgb(200, 40, 40);
        let optional = is_optional(key);
        ui.horizontal(|ui| {
            let text = if bad {
                RichText::new(&label).color(red)
            } else {
                RichText::new(&label)
            };
            let lab = ui
                .allocate_ui_with_layout(
                    egui::vec2(LABEL_WIDTH, 18.0),
                    egui::Layout::left_to_right(egui::Align::Center),
                    |ui| {
                        ui.set_min_width(LABEL_WIDTH);
                        ui.add(egui::Label::new(text).truncate())
                    },
                )
                .inner
                .on_hover_text(&tip);
            if optional {
                let mut on = value.is_some();
                let r = ui
                    .checkbox(&mut on, "")
                    .on_hover_text(format!("set {key} (optional)"));
                if r.changed() {
                    let v = if on { optional_like(key) } else { None };
                    self.buffers.remove(key);
                    self.parse_errors.remove(key);
                    let _ = self.set_value(key, v);
                }
                if value.is_none() {
                    ui.weak("(not set)");
                    return;
                }
            }
            let Some(value) = value.clone() else { return };
            let width = if matches!(value, toml::Value::String(_)) {
                150.0
            } else {
                90.0
            };
            match (&value, choices(key)) {
                (toml::Value::Boolean(b), _) => {
                    let mut b = *b;
                    let r = ui
                        .checkbox(&mut b, "")
                        .labelled_by(lab.id)
                        .on_hover_text(&tip);
                    if r.changed() {
                        let _ = self.set_value(key, Some(toml::Value::Boolean(b)));
                    }
                }
                (toml::Value::String(s), Some(opts)) => {
                    let mut sel = s.clone();
                    egui::ComboBox::from_id_salt(("choice", key))
                        .selected_text(&sel)
                        .show_ui(ui, |ui| {
                            for o in opts {
                                ui.selectable_value(&mut sel, (*o).to_string(), *o);
                            }
                        })
                        .response
                        .labelled_by(lab.id)
                        .on_hover_text(&tip);
                    if &sel != s {
                        let _ = self.set_value(key, Some(toml::Value::String(sel)));
                    }
                }
                _ => {
                    let mut text = self
                        .buffers
                        .get(key)
                        .cloned()
                        .unwrap_or_else(|| value_text(&value));
                    let mut te = egui::TextEdit::singleline(&mut text)
                        .id_salt(("field", key))
                        .desired_width(width);
                    if bad {
                        te = te
                            .background_color(Color32::from_rgb(255, 215, 215))
                            .text_color(red);
                    }
                    let r = ui
                        .add_sized([width, 18.0], te)
                        .labelled_by(lab.id)
                        .on_hover_text(&tip);
                    if r.changed() {
                        self.set_text(key, &text);
                    }
                }
            }
            ui.label(unit);
        });
        if let Some(m) = msg {
            ui.indent(("err", key), |ui| {
                ui.add(egui::Label::new(RichText::new(m).color(red).small()).wrap());
            });
        }
    }
}

impl Default for ParamEditor {
    fn default() -> Self {
        Self::new()
    }
}

fn optional_like(key: &str) -> Option<toml::Value> {
    key_spec(key).and_then(|k| k.optional).map(|d| match d {
        Start::Real(f) => toml::Value::Float(f),
        Start::Text(t) => toml::Value::String(t.to_string()),
    })
}

/// `file` with `section.key` set (or removed), if the schema accepts it.
pub fn with_value(
    file: &PresetFile,
    key: &str,
    value: Option<toml::Value>,
) -> Result<PresetFile, String> {
    let (s, k) = key
        .split_once('.')
        .ok_or_else(|| format!("'{key}' is not section.key"))?;
    let mut table = toml::Table::try_from(file).map_err(|e| e.to_string())?;
    let sect = table
        .entry(s.to_string())
        .or_insert_with(|| toml::Value::Table(toml::Table::new()));
    let sect = sect
        .as_table_mut()
        .ok_or_else(|| format!("'{s}' is not a section"))?;
    match value {
        Some(v) => {
            sect.insert(k.to_string(), v);
        }
        None => {
            sect.remove(k);
        }
    }
    use serde::Deserialize as _;
    PresetFile::deserialize(table).map_err(|e| e.message().trim().to_string())
}
