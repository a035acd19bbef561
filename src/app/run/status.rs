//! The app's state as machine-readable JSON, for a test driving the page
//! (the web build writes it into `<div id="ringlab-status">` every frame):
//! `{"state":"running","progress":0.42,"cycle":2,"sweep":false}` while a job
//! runs, `{"state":"done","steps":2070,"friction_power_w":14.86,
//! "min_h_um":0.139,"finite":true,"playing":false,"angle_deg":0.0,...}` once
//! a result is shown (with the timeline's state),
//! `{"state":"failed","message":...}` after a failed run with no result,
//! and `{"state":"idle"}` before the first run.

use super::run_result::RunResult;
use serde_json::{json, Value};

/// What the status reports, read off the app by
/// `ExplorerApp::status_view` (this module does not depend on the app).
pub struct StatusView<'a> {
    /// A job (run or sweep) is going.
    pub running: bool,
    /// Its fraction done (0…1) and current cycle.
    pub fraction: f64,
    /// The current cycle of the running job.
    pub cycle: usize,
    /// The running job is a sweep.
    pub sweep: bool,
    /// Frames streamed from the cycle in progress.
    pub streamed_frames: usize,
    /// The status line, when it reports an error.
    pub error: Option<&'a str>,
    /// The result shown.
    pub result: Option<&'a RunResult>,
    /// The timeline is playing, at this angle (°).
    pub playing: bool,
    /// The timeline's crank angle (°).
    pub angle_deg: f64,
}

/// The status (see the module docs).
pub fn status_json(v: &StatusView<'_>) -> Value {
    if v.running {
        return json!({
            "state": "running",
            "progress": v.fraction,
            "cycle": v.cycle,
            "sweep": v.sweep,
            "streamed_frames": v.streamed_frames,
        });
    }
    let message = v.error.map(str::to_string);
    let Some(run) = v.result else {
        return match message {
            Some(m) => json!({ "state": "failed", "message": m }),
            None => json!({ "state": "idle" }),
        };
    };
    let s = &run.result.summary;
    let frames = &run.result.frames;
    // NaN is a valid "not modelled" marker in some columns (gas pressures
    // of the rigid ring, strain energy); these must be finite for any model.
    let finite = !frames.is_empty()
        && frames.iter().all(|f| {
            [
                f.h_min_m,
                f.friction_total_n,
                f.power_friction_w,
                f.p_chamber_pa,
            ]
            .iter()
            .all(|v| v.is_finite())
        })
        && [s.mean_power_friction_W, s.min_h_um, s.fmep_friction_kPa]
            .iter()
            .all(|v| v.is_finite());
    json!({
        "state": "done",
        "model": s.model,
        "steps": s.steps,
        "cycles": s.cycles,
        "frames": frames.len(),
        "fields": run.result.fields.len(),
        "periodic": s.periodic,
        "period_cycles": s.period_cycles,
        "friction_power_w": s.mean_power_friction_W,
        "min_h_um": s.min_h_um,
        "wall_s": run.wall_s,
        "solver_s": run.solver_s,
        "finite": finite,
        "playing": v.playing,
        "angle_deg": v.angle_deg,
        "message": message,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn idle<'a>() -> StatusView<'a> {
        StatusView {
            running: false,
            fraction: 0.0,
            cycle: 0,
            sweep: false,
            streamed_frames: 0,
            error: None,
            result: None,
            playing: false,
            angle_deg: 0.0,
        }
    }

    #[test]
    fn idle_before_a_run_and_failed_with_the_reason() {
        assert_eq!(status_json(&idle())["state"], "idle");
        let failed = StatusView {
            error: Some("run failed: no"),
            ..idle()
        };
        let s = status_json(&failed);
        assert_eq!(s["state"], "failed");
        assert_eq!(s["message"], "run failed: no");
        let running = StatusView {
            running: true,
            fraction: 0.5,
            ..idle()
        };
        assert_eq!(status_json(&running)["state"], "running");
    }
}
