//! The explorer's files: opening a preset or a pressure trace, saving the
//! preset, writing exports and files dropped on the window. On the desktop
//! these are native dialogs (rfd) and the file system; on the web the
//! browser's file picker and downloads (`platform::web`), the picked and
//! dropped files arriving a frame or more later.

#[cfg(not(target_arch = "wasm32"))]
use super::dialogs::dialogs_enabled;
use super::presets::PresetEntry;
use crate::app::state::ExplorerApp;

impl ExplorerApp {
    /// Opens a preset or a pressure trace the user gave by name
    /// (`path`: where it is on disk, if known), by its extension.
    pub fn open_named_file(&mut self, name: &str, path: Option<std::path::PathBuf>, text: String) {
        let lower = name.to_lowercase();
        if lower.ends_with(".toml") {
            let file_name = std::path::Path::new(name)
                .file_name()
                .map(|n| n.to_string_lossy().to_string())
                .unwrap_or_else(|| name.to_string());
            let e = PresetEntry {
                name: file_name,
                path,
                text,
            };
            self.load_entry(&e);
        } else if lower.ends_with(".csv") {
            self.import_pressure(name, text);
        } else {
            self.say(
                format!("{name}: drop a preset (.toml) or a pressure trace (.csv)"),
                true,
            );
        }
    }
}

#[cfg(not(target_arch = "wasm32"))]
impl ExplorerApp {
    /// `Load…`: a native dialog, then the file.
    pub(in crate::app) fn open_preset_dialog(&mut self) {
        if !dialogs_enabled() {
            return self.say("file dialogs are off", true);
        }
        if let Some(p) = rfd::FileDialog::new()
            .add_filter("preset", &["toml"])
            .pick_file()
        {
            self.load_preset_path(&p);
        }
    }

    /// `Import pressure CSV…`: a native dialog, then the file.
    pub(in crate::app) fn import_pressure_dialog(&mut self) {
        if !dialogs_enabled() {
            return self.say("file dialogs are off", true);
        }
        if let Some(p) = rfd::FileDialog::new()
            .add_filter("CSV", &["csv"])
            .pick_file()
        {
            match std::fs::read_to_string(&p) {
                Ok(t) => self.import_pressure(&p.display().to_string(), t),
                Err(e) => self.say(format!("{}: cannot read the file: {e}", p.display()), true),
            }
        }
    }

    /// `Save…`: the current parameters as a preset file.
    pub(in crate::app) fn save_preset_dialog(&mut self) {
        if !dialogs_enabled() {
            return self.say("file dialogs are off", true);
        }
        let Some(path) = rfd::FileDialog::new()
            .add_filter("preset", &["toml"])
            .set_file_name("preset.toml")
            .save_file()
        else {
            return;
        };
        let text = self.editor.toml_text();
        match crate::output::write_atomic(&path, text.as_bytes()) {
            Ok(()) => self.say(format!("saved {}", path.display()), false),
            Err(e) => self.say(format!("cannot write {}: {e}", path.display()), true),
        }
    }

    /// Files dropped on the window.
    pub(in crate::app) fn handle_dropped(&mut self, ctx: &egui::Context) {
        let dropped = ctx.input(|i| i.raw.dropped_files.clone());
        for f in dropped {
            let path = f.path().to_path_buf();
            let name = path.display().to_string();
            let text = f
                .bytes()
                .and_then(|b| String::from_utf8(b).map_err(|e| e.to_string()));
            match text {
                Ok(t) => {
                    let on_disk = path.is_absolute().then(|| path.clone());
                    self.open_named_file(&name, on_disk, t);
                }
                Err(e) => self.say(format!("{name}: cannot read the dropped file: {e}"), true),
            }
        }
    }

    /// Writes the export files into `dir` (atomically), saying what it wrote.
    pub(in crate::app) fn write_files(
        &mut self,
        dir: &std::path::Path,
        files: &[(String, Vec<u8>)],
    ) {
        let mut written = Vec::new();
        for (name, bytes) in files {
            match crate::app::views::export::write_file(dir, name, bytes) {
                Ok(p) => written.push(p.display().to_string()),
                Err(e) => return self.say(e, true),
            }
        }
        let msg = match written.as_slice() {
            [one] => format!("wrote {one}"),
            many => format!("wrote {} files to {}", many.len(), dir.display()),
        };
        self.say(msg, false);
    }
}

#[cfg(target_arch = "wasm32")]
impl ExplorerApp {
    fn picker(&mut self, accept: &str, use_: super::web::FileUse) {
        if let Err(e) = super::web::pick_file(accept, use_) {
            self.say(e, true);
        }
    }

    /// `Load…`: the browser's file picker; the file comes in a later frame.
    pub(in crate::app) fn open_preset_dialog(&mut self) {
        self.picker(".toml", super::web::FileUse::Preset);
    }

    /// `Import pressure CSV…`: the browser's file picker.
    pub(in crate::app) fn import_pressure_dialog(&mut self) {
        self.picker(".csv,text/csv", super::web::FileUse::Pressure);
    }

    /// `Save…`: the current parameters downloaded as `preset.toml`.
    pub(in crate::app) fn save_preset_dialog(&mut self) {
        let text = self.editor.toml_text();
        match super::web::download("preset.toml", "application/toml", text.as_bytes()) {
            Ok(()) => self.say("preset.toml downloaded", false),
            Err(e) => self.say(e, true),
        }
    }

    /// Files dropped on the page (read by the browser, then [`Self::take_web_files`])
    /// and files the pickers have read.
    pub(in crate::app) fn handle_dropped(&mut self, ctx: &egui::Context) {
        for f in ctx.input(|i| i.raw.dropped_files.clone()) {
            super::web::read_dropped(f);
        }
        self.take_web_files();
    }

    fn take_web_files(&mut self) {
        use super::web::FileUse;
        for f in super::web::take_files() {
            let text = match f.text {
                Ok(t) => t,
                Err(e) => {
                    self.say(format!("{}: cannot read the file: {e}", f.name), true);
                    continue;
                }
            };
            match f.use_ {
                FileUse::Preset => {
                    let e = PresetEntry {
                        path: Some(std::path::PathBuf::from(&f.name)),
                        name: f.name,
                        text,
                    };
                    self.load_entry(&e);
                }
                FileUse::Pressure => self.import_pressure(&f.name, text),
                FileUse::Dropped => {
                    let path = Some(std::path::PathBuf::from(&f.name));
                    self.open_named_file(&f.name, path, text);
                }
            }
        }
    }

    /// Export files as browser downloads (`dir` is the desktop's only).
    pub(in crate::app) fn write_files(
        &mut self,
        _dir: &std::path::Path,
        files: &[(String, Vec<u8>)],
    ) {
        for (name, bytes) in files {
            if let Err(e) = super::web::download(name, super::web::mime_of(name), bytes) {
                return self.say(e, true);
            }
        }
        let msg = match files {
            [(one, _)] => format!("{one} downloaded"),
            many => format!("{} files downloaded", many.len()),
        };
        self.say(msg, false);
    }
}
