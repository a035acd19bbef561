//! Whether the desktop's native file dialogs may open: a switch for a
//! headless driver of the explorer (the monkey test), where a dialog would
//! wait for a person.

use std::sync::atomic::{AtomicBool, Ordering};

/// Whether the desktop's native file dialogs may open (on by default). A
/// headless driver of the explorer (the monkey test) turns them off: a
/// dialog would wait for a person; with them off the buttons say so in the
/// status line instead.
static DIALOGS: AtomicBool = AtomicBool::new(true);

/// Turns the native file dialogs on or off (see `DIALOGS`).
pub fn set_dialogs_enabled(on: bool) {
    DIALOGS.store(on, Ordering::Relaxed);
}

/// Whether the native file dialogs may open.
pub fn dialogs_enabled() -> bool {
    DIALOGS.load(Ordering::Relaxed)
}
