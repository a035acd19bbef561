//! One solver job as a resumable state machine: [`JobDriver::advance`]
//! steps the [`CycleStepper`] for a time budget and returns the messages
//! that slice produced (progress, a snapshot of the frames so far, a sweep
//! case, the final result). The native runner calls it in a loop on a
//! background thread (50 ms slices); the web runner, which has no threads,
//! calls it once per frame with about 10 ms ([`super::runner`]). Both see
//! the same messages in the same order. The job protocol ([`JobKind`] in,
//! [`RunMsg`] out) lives here too.

use crate::model::{
    CycleResult, CycleStepper, FieldCapture, Frame, Params, SolveError, StepStatus,
};
use std::collections::VecDeque;
use std::sync::atomic::{AtomicBool, Ordering};
use web_time::{Duration, Instant};

/// The case being solved.
struct Case {
    stepper: CycleStepper,
    /// Sweep value (NaN for a single run).
    value: f64,
}

/// How often the driver sends a snapshot of the frames so far.
pub const SNAPSHOT_INTERVAL: Duration = Duration::from_millis(50);

/// What a job runs.
#[derive(Debug, Clone)]
pub enum JobKind {
    /// One run, capturing all fields (for the animation).
    Single(Box<Params>),
    /// A sweep: runs in sequence, no fields (their summaries are plotted).
    Sweep {
        /// The key varied.
        key: String,
        /// (value, parameters) of each case.
        cases: Vec<(f64, Params)>,
    },
}

/// A message from the runner thread.
#[derive(Debug)]
pub enum RunMsg {
    /// Fraction done (0…1), cycle and elapsed seconds.
    Progress {
        /// Fraction of the whole job.
        fraction: f64,
        /// Current cycle of the current case.
        cycle: usize,
        /// Seconds since the job started.
        elapsed_s: f64,
    },
    /// The frames of the cycle in progress (single runs).
    Frames(Vec<Frame>),
    /// A single run finished.
    Done {
        /// The result (fields of every step).
        result: Box<CycleResult>,
        /// Wall time (s).
        wall_s: f64,
        /// Time the solver itself ran (s): the wall time less the web
        /// runner's frames drawn in between (equal to it on the desktop,
        /// where the job has its own thread).
        solver_s: f64,
    },
    /// One case of a sweep finished.
    SweepCase {
        /// Index of the case.
        index: usize,
        /// The value of the varied key.
        value: f64,
        /// Its summary.
        summary: Box<crate::model::Summary>,
    },
    /// A sweep finished.
    SweepDone,
    /// The job failed.
    Failed(JobError),
    /// The job was cancelled.
    Cancelled,
}

/// Why a job failed (its message is the one the status line shows).
#[derive(Debug, thiserror::Error)]
pub enum JobError {
    /// The solver stopped: a bad case or a run that cannot go on.
    #[error(transparent)]
    Solve(#[from] SolveError),
    /// The solver's thread could not be started.
    #[error("cannot start the solver thread: {0}")]
    Thread(String),
    /// The solver's thread ended without its last message.
    #[error("the solver thread stopped unexpectedly")]
    ThreadLost,
    /// A finished case left no result (a bug, reported rather than hidden).
    #[error("the solver finished without a result")]
    NoResult,
    /// A case was finished that was not running (likewise).
    #[error("no case was running")]
    NoCase,
}

/// A job in progress (see the module docs).
pub struct JobDriver {
    /// Cases not started yet: (value, parameters).
    queue: VecDeque<(f64, Params)>,
    current: Option<Case>,
    sweep: bool,
    /// Number of cases and the index of the current one.
    n: usize,
    index: usize,
    started: Instant,
    /// Solver time of the slices before the current one (s), and when the
    /// current slice began: the web runner shares its thread with drawing,
    /// so the wall time alone does not say what the solver costs.
    busy_before_s: f64,
    slice_started: Instant,
    last_frames: Option<Instant>,
    finished: bool,
}

impl JobDriver {
    /// A driver for `kind`; nothing runs until [`Self::advance`].
    pub fn new(kind: JobKind) -> Self {
        let (queue, sweep): (VecDeque<_>, bool) = match kind {
            JobKind::Single(p) => (VecDeque::from([(f64::NAN, *p)]), false),
            JobKind::Sweep { key: _, cases } => (cases.into(), true),
        };
        Self {
            n: queue.len().max(1),
            queue,
            current: None,
            sweep,
            index: 0,
            started: Instant::now(),
            busy_before_s: 0.0,
            slice_started: Instant::now(),
            last_frames: None,
            finished: false,
        }
    }

    /// Whether the job has sent its last message.
    pub fn is_finished(&self) -> bool {
        self.finished
    }

    /// Seconds since the job was created.
    pub fn elapsed_s(&self) -> f64 {
        self.started.elapsed().as_secs_f64()
    }

    /// Seconds spent inside [`Self::advance`] so far (the solver's time).
    pub fn busy_s(&self) -> f64 {
        self.busy_before_s + self.slice_started.elapsed().as_secs_f64()
    }

    /// Steps for about `budget` (at least one step), stopping early when
    /// `cancel` is set (checked before every step) or the job ends. Returns
    /// the slice's messages; the last message of the job is `Done`,
    /// `SweepDone`, `Failed` or `Cancelled`, after which this returns nothing.
    pub fn advance(&mut self, budget: Duration, cancel: &AtomicBool) -> Vec<RunMsg> {
        let out = Vec::new();
        if self.finished {
            return out;
        }
        let slice = Instant::now();
        self.slice_started = slice;
        let out = self.advance_slice(slice, budget, cancel, out);
        self.busy_before_s += slice.elapsed().as_secs_f64();
        self.slice_started = Instant::now();
        out
    }

    fn advance_slice(
        &mut self,
        slice: Instant,
        budget: Duration,
        cancel: &AtomicBool,
        mut out: Vec<RunMsg>,
    ) -> Vec<RunMsg> {
        loop {
            if cancel.load(Ordering::Relaxed) {
                return self.finish(out, RunMsg::Cancelled);
            }
            if self.current.is_none() {
                let Some((value, params)) = self.queue.pop_front() else {
                    return self.finish(out, RunMsg::SweepDone);
                };
                let capture = if self.sweep {
                    FieldCapture::None
                } else {
                    FieldCapture::All
                };
                match CycleStepper::new(params) {
                    Ok(mut stepper) => {
                        stepper.set_field_capture(capture);
                        self.current = Some(Case { stepper, value });
                    }
                    Err(e) => return self.finish(out, RunMsg::Failed(e.into())),
                }
            }
            let Some(case) = self.current.as_mut() else {
                continue;
            };
            match case.stepper.step() {
                Ok(StepStatus::Finished) => {
                    let (m, last) = self.case_finished();
                    if last {
                        return self.finish(out, m);
                    }
                    out.push(m);
                }
                Ok(_) => {}
                Err(SolveError::Cancelled) => return self.finish(out, RunMsg::Cancelled),
                Err(e) => return self.finish(out, RunMsg::Failed(e.into())),
            }
            if slice.elapsed() >= budget {
                break;
            }
        }
        if let Some(case) = &self.current {
            let p = case.stepper.progress();
            let lo = self.index as f64 / self.n as f64;
            out.push(RunMsg::Progress {
                fraction: lo + p.fraction / self.n as f64,
                cycle: p.cycle,
                elapsed_s: self.elapsed_s(),
            });
            let due = self
                .last_frames
                .is_none_or(|t| t.elapsed() >= SNAPSHOT_INTERVAL);
            if !self.sweep && due {
                self.last_frames = Some(Instant::now());
                out.push(RunMsg::Frames(case.stepper.current_frames().to_vec()));
            }
        }
        out
    }

    /// The message of the case just finished and whether it ends the job:
    /// a single run's `Done`, or a sweep's `SweepCase` (the next case
    /// follows).
    fn case_finished(&mut self) -> (RunMsg, bool) {
        let Some(case) = self.current.take() else {
            return (RunMsg::Failed(JobError::NoCase), true);
        };
        let Some(result) = case.stepper.into_result() else {
            let m = RunMsg::Failed(JobError::NoResult);
            return (m, true);
        };
        if !self.sweep {
            let wall_s = self.elapsed_s();
            let solver_s = self.busy_s();
            let result = Box::new(result);
            return (
                RunMsg::Done {
                    result,
                    wall_s,
                    solver_s,
                },
                true,
            );
        }
        let index = self.index;
        self.index += 1;
        let mut summary = result.summary;
        summary.wall_time_s = self.elapsed_s();
        let m = RunMsg::SweepCase {
            index,
            value: case.value,
            summary: Box::new(summary),
        };
        (m, false)
    }

    fn finish(&mut self, mut out: Vec<RunMsg>, last: RunMsg) -> Vec<RunMsg> {
        self.finished = true;
        self.current = None;
        self.queue.clear();
        out.push(last);
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn default_params() -> Params {
        let (name, text) = crate::app::platform::presets::EMBEDDED[0];
        let lp = crate::preset::parse_preset(name, text, "presets".into(), &[])
            .expect("the embedded default preset parses");
        crate::preset::to_params(&lp).expect("the embedded default preset is valid")
    }

    /// Drives a job in web-sized slices, as the web runner does.
    fn drive(kind: JobKind, cancel: &AtomicBool, slices: usize) -> Vec<RunMsg> {
        let mut d = JobDriver::new(kind);
        let mut all = Vec::new();
        for _ in 0..slices {
            if d.is_finished() {
                break;
            }
            all.extend(d.advance(Duration::from_millis(1), cancel));
        }
        all
    }

    #[test]
    fn slices_stream_progress_and_frames_then_the_result() {
        let never = AtomicBool::new(false);
        let msgs = drive(JobKind::Single(Box::new(default_params())), &never, 100_000);
        let fractions: Vec<f64> = msgs
            .iter()
            .filter_map(|m| match m {
                RunMsg::Progress { fraction, .. } => Some(*fraction),
                _ => None,
            })
            .collect();
        assert!(fractions.len() > 3, "progress in many slices");
        assert!(fractions.windows(2).all(|w| w[1] >= w[0]), "monotonic");
        assert!(fractions.iter().all(|f| (0.0..1.0).contains(f)));
        assert!(msgs
            .iter()
            .any(|m| matches!(m, RunMsg::Frames(f) if !f.is_empty())));
        match msgs.last() {
            Some(RunMsg::Done { result, .. }) => {
                // Two cycles: the start-up one from −270° (630 steps) and
                // one whole, which starts where the next would (the state
                // test of docs/model.md §10).
                assert_eq!(result.summary.steps, 630 + 720);
                assert!(result.summary.mean_power_friction_W.is_finite());
            }
            other => panic!("the job ends with Done, not {other:?}"),
        }
    }

    #[test]
    fn cancel_stops_between_steps_and_a_sweep_reports_each_case() {
        let cancel = AtomicBool::new(true);
        let msgs = drive(JobKind::Single(Box::new(default_params())), &cancel, 10);
        assert!(matches!(msgs.as_slice(), [RunMsg::Cancelled]));

        let never = AtomicBool::new(false);
        let p = default_params();
        let cases = vec![(1.0, p.clone()), (2.0, p)];
        let key = "engine.speed_rpm".to_string();
        let msgs = drive(JobKind::Sweep { key, cases }, &never, 100_000);
        let values: Vec<f64> = msgs
            .iter()
            .filter_map(|m| match m {
                RunMsg::SweepCase { value, .. } => Some(*value),
                _ => None,
            })
            .collect();
        assert_eq!(values, [1.0, 2.0]);
        assert!(matches!(msgs.last(), Some(RunMsg::SweepDone)));
        assert!(!msgs.iter().any(|m| matches!(m, RunMsg::Frames(_))));
    }
}
