//! Runs the `ringlab` binary (shared by the CLI tests).

use std::process::Command;

/// The shipped motored preset.
pub const PRESET: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/presets/crf450r_motored.toml");

/// Runs `ringlab` with `args`: (success, stdout, stderr).
pub fn ringlab(args: &[&str]) -> (bool, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_ringlab"))
        .args(args)
        .output()
        .expect("run ringlab");
    (
        out.status.success(),
        String::from_utf8_lossy(&out.stdout).to_string(),
        String::from_utf8_lossy(&out.stderr).to_string(),
    )
}
