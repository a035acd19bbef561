//! The app's state as machine-readable JSON, for a test driving the page
//! (the web build writes it into `<div id="ringlab-status">` every frame):
//! `{"state":"running","progress":0.42,"cycle":2,"sweep":false}` while a job
//! runs, `{"state":"done","steps":2070,"friction_power_w":14.86,
//! "min_h_um":0.139,"finite":true,"playing":false,"angle_deg":0.0,...}` once
//! a result is shown (with the timeline's state),
//! `{"state":"failed","message":...}` after a failed run with no result,
//! and `{"state":"idle"}` before the first run.

use super::state::ExplorerApp;
use serde_json::{json, Value};

/// The status of `app` (see the module docs).
pub fn status_json(app: &ExplorerApp) -> Value {
    if app.runner.is_running() {
        return json!({
            "state": "running",
            "progress": app.runner.fraction,
            "cycle": app.runner.cycle,
            "sweep": app.runner.is_sweep(),
            "streamed_frames": app.streaming.len(),
        });
    }
    let message = app.status.error.then(|| app.status.text.clone());
    let Some(run) = &app.result else {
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
        "playing": app.timeline.playing,
        "angle_deg": app.timeline.angle_deg,
        "message": message,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn idle_before_a_run_and_failed_with_the_reason() {
        let mut app = ExplorerApp::default();
        assert_eq!(status_json(&app)["state"], "idle");
        app.say("run failed: no", true);
        let s = status_json(&app);
        assert_eq!(s["state"], "failed");
        assert_eq!(s["message"], "run failed: no");
    }
}
