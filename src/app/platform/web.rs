//! The web build's glue (wasm32 only): the entry point that starts eframe's
//! `WebRunner` on the page's canvas, the machine-readable status element the
//! browser test reads, the browser's file pick (an `<input type=file>`) and
//! download (a Blob behind an object URL, clicked through an anchor), and
//! reading files dropped on the page. Browsers read files asynchronously:
//! picked and dropped files arrive in an inbox the app drains each frame
//! ([`take_files`]).

use crate::app::ExplorerApp;
use std::cell::RefCell;
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;

/// The id of the canvas in `assets/web/index.html`.
pub const CANVAS_ID: &str = "ringlab-canvas";
/// The id of the hidden element holding the app's status (JSON).
pub const STATUS_ID: &str = "ringlab-status";

/// What a picked file is for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FileUse {
    /// A preset (`Load…`).
    Preset,
    /// A pressure trace (`Import pressure CSV…`).
    Pressure,
    /// Dropped on the page: by its extension.
    Dropped,
}

/// A file the browser has read.
#[derive(Debug, Clone)]
pub struct WebFile {
    /// What it is for.
    pub use_: FileUse,
    /// Its name (browsers give no path).
    pub name: String,
    /// Its text, or why it could not be read.
    pub text: Result<String, String>,
}

thread_local! {
    static INBOX: RefCell<Vec<WebFile>> = const { RefCell::new(Vec::new()) };
    static LAST_STATUS: RefCell<String> = const { RefCell::new(String::new()) };
    static REPAINT: RefCell<Option<egui::Context>> = const { RefCell::new(None) };
}

/// Starts the explorer on the page's canvas (called by `main` on wasm32).
pub fn start() {
    std::panic::set_hook(Box::new(|info| {
        let msg = serde_json::json!({ "state": "panic", "message": info.to_string() });
        set_status_text(&msg.to_string());
    }));
    let Some(canvas) = document()
        .and_then(|d| d.get_element_by_id(CANVAS_ID))
        .and_then(|e| e.dyn_into::<web_sys::HtmlCanvasElement>().ok())
    else {
        set_status_text(r#"{"state":"error","message":"no canvas #ringlab-canvas on the page"}"#);
        return;
    };
    wasm_bindgen_futures::spawn_local(async move {
        let started = eframe::WebRunner::new()
            .start(
                canvas,
                eframe::WebOptions::default(),
                Box::new(|cc| {
                    REPAINT.with(|r| *r.borrow_mut() = Some(cc.egui_ctx.clone()));
                    let mut app = ExplorerApp::from_storage(cc.storage).with_3d(cc);
                    // `?preset=NAME` opens a shipped preset instead of the
                    // saved state (links to a case; the browser benchmark).
                    if let Some(name) = query_preset() {
                        if let Some(e) = app.presets.iter().find(|e| e.name == name).cloned() {
                            app.load_entry(&e);
                        }
                    }
                    Ok(Box::new(app))
                }),
            )
            .await;
        match started {
            Ok(()) => {
                if let Some(el) = document().and_then(|d| d.get_element_by_id("ringlab-loading")) {
                    el.remove();
                }
            }
            Err(e) => {
                let message = format!("cannot start the explorer: {e:?}");
                let msg = serde_json::json!({ "state": "error", "message": message });
                set_status_text(&msg.to_string());
                if let Some(el) = document().and_then(|d| d.get_element_by_id("ringlab-loading")) {
                    el.set_text_content(Some(&message));
                }
            }
        }
    });
}

/// The value of `preset=` in the page's query string, if any.
fn query_preset() -> Option<String> {
    let search = web_sys::window()?.location().search().ok()?;
    search
        .trim_start_matches('?')
        .split('&')
        .find_map(|kv| kv.strip_prefix("preset="))
        .map(str::to_string)
        .filter(|v| !v.is_empty())
}

fn document() -> Option<web_sys::Document> {
    web_sys::window().and_then(|w| w.document())
}

fn set_status_text(text: &str) {
    if let Some(el) = document().and_then(|d| d.get_element_by_id(STATUS_ID)) {
        el.set_text_content(Some(text));
    }
}

/// Writes the app's status into the status element when it changed.
pub fn publish_status(json: String) {
    LAST_STATUS.with(|last| {
        let mut last = last.borrow_mut();
        if *last != json {
            set_status_text(&json);
            *last = json;
        }
    });
}

/// The files read since the last call.
pub fn take_files() -> Vec<WebFile> {
    INBOX.with(|i| std::mem::take(&mut *i.borrow_mut()))
}

fn deliver(file: WebFile) {
    INBOX.with(|i| i.borrow_mut().push(file));
    REPAINT.with(|r| {
        if let Some(ctx) = &*r.borrow() {
            ctx.request_repaint();
        }
    });
}

/// Opens the browser's file picker (`accept`: e.g. ".toml"); the chosen
/// file arrives through [`take_files`]. Err: the page has no document.
pub fn pick_file(accept: &str, use_: FileUse) -> Result<(), String> {
    const INPUT_ID: &str = "ringlab-file-input";
    let fail = |e: JsValue| format!("cannot open the file picker: {e:?}");
    let doc = document().ok_or("no document")?;
    // One picker at a time, attached to the page (a detached one is not
    // opened by every browser); an earlier, cancelled one is replaced.
    if let Some(old) = doc.get_element_by_id(INPUT_ID) {
        old.remove();
    }
    let input = doc
        .create_element("input")
        .map_err(fail)?
        .dyn_into::<web_sys::HtmlInputElement>()
        .map_err(|_| "cannot open the file picker")?;
    input.set_id(INPUT_ID);
    input.set_type("file");
    input.set_accept(accept);
    input.set_hidden(true);
    let target = input.clone();
    let on_change = Closure::once_into_js(move |_ev: web_sys::Event| {
        if let Some(file) = target.files().and_then(|l| l.get(0)) {
            read_file(file, use_);
        }
        target.remove();
    });
    input.set_onchange(Some(on_change.unchecked_ref()));
    doc.body()
        .ok_or("no page body")?
        .append_child(&input)
        .map_err(fail)?;
    input.click();
    Ok(())
}

fn read_file(file: web_sys::File, use_: FileUse) {
    let name = file.name();
    wasm_bindgen_futures::spawn_local(async move {
        let text = wasm_bindgen_futures::JsFuture::from(file.text())
            .await
            .map_err(|e| format!("{e:?}"))
            .and_then(|v| v.as_string().ok_or_else(|| "not text".to_string()));
        deliver(WebFile { use_, name, text });
    });
}

/// Reads a file dropped on the page into the inbox.
pub fn read_dropped(file: egui::DroppedFileHandle) {
    wasm_bindgen_futures::spawn_local(async move {
        let name = file.path().display().to_string();
        let text = file
            .bytes_async()
            .await
            .and_then(|b| String::from_utf8(b).map_err(|e| e.to_string()));
        deliver(WebFile {
            use_: FileUse::Dropped,
            name,
            text,
        });
    });
}

/// Offers `bytes` to the user as a download named `name`.
pub fn download(name: &str, mime: &str, bytes: &[u8]) -> Result<(), String> {
    let fail = |e: JsValue| format!("cannot download {name}: {e:?}");
    let doc = document().ok_or("no document")?;
    let parts = js_sys::Array::of1(&js_sys::Uint8Array::from(bytes).into());
    let opts = web_sys::BlobPropertyBag::new();
    opts.set_type(mime);
    let blob =
        web_sys::Blob::new_with_u8_array_sequence_and_options(&parts, &opts).map_err(fail)?;
    let url = web_sys::Url::create_object_url_with_blob(&blob).map_err(fail)?;
    let a = doc
        .create_element("a")
        .map_err(fail)?
        .dyn_into::<web_sys::HtmlAnchorElement>()
        .map_err(|_| format!("cannot download {name}"))?;
    a.set_href(&url);
    a.set_download(name);
    a.click();
    // Free the Blob once the browser has started the download.
    let revoke = Closure::once_into_js(move || {
        let _ = web_sys::Url::revoke_object_url(&url);
    });
    if let Some(w) = web_sys::window() {
        let _ =
            w.set_timeout_with_callback_and_timeout_and_arguments_0(revoke.unchecked_ref(), 10_000);
    }
    Ok(())
}

/// The MIME type of an exported file, by its extension.
pub fn mime_of(name: &str) -> &'static str {
    match name.rsplit('.').next() {
        Some("csv") => "text/csv",
        Some("json") => "application/json",
        Some("svg") => "image/svg+xml",
        Some("toml") => "application/toml",
        _ => "application/octet-stream",
    }
}
