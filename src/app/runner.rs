//! The solver runner: one background thread at a time drives the
//! [`CycleStepper`] and sends its progress, a snapshot of the frames so far
//! (every ~50 ms) and the final result back over one channel. Starting a new
//! job cancels the old one (its messages are ignored: each job has its own
//! channel and cancel flag). The UI thread only polls.

use crate::model::{CycleResult, CycleStepper, FieldCapture, Frame, Params, SolveError};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc::{channel, Receiver, Sender, TryRecvError};
use std::sync::Arc;
use std::time::{Duration, Instant};

/// How often the thread sends a snapshot of the frames so far.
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
    Failed(String),
    /// The job was cancelled.
    Cancelled,
}

struct Job {
    id: u64,
    rx: Receiver<RunMsg>,
    cancel: Arc<AtomicBool>,
    started: Instant,
    sweep: bool,
}

/// The runner (UI side).
#[derive(Default)]
pub struct Runner {
    job: Option<Job>,
    next_id: u64,
    /// Last progress fraction of the running job.
    pub fraction: f64,
    /// Elapsed seconds of the running job.
    pub elapsed_s: f64,
    /// Current cycle of the running job.
    pub cycle: usize,
}

impl Runner {
    /// Starts a job, cancelling any running one. Returns its id.
    pub fn start(&mut self, kind: JobKind, ctx: Option<egui::Context>) -> u64 {
        self.cancel();
        self.next_id += 1;
        let id = self.next_id;
        let (tx, rx) = channel();
        let cancel = Arc::new(AtomicBool::new(false));
        let flag = cancel.clone();
        let sweep = matches!(kind, JobKind::Sweep { .. });
        let spawned = std::thread::Builder::new()
            .name(format!("ringlab-run-{id}"))
            .spawn(move || run_job(kind, &tx, &flag, ctx.as_ref()));
        if let Err(e) = spawned {
            let (tx2, rx2) = channel();
            let _ = tx2.send(RunMsg::Failed(format!(
                "cannot start the solver thread: {e}"
            )));
            self.job = Some(Job {
                id,
                rx: rx2,
                cancel,
                started: Instant::now(),
                sweep,
            });
            return id;
        }
        self.fraction = 0.0;
        self.elapsed_s = 0.0;
        self.cycle = 1;
        self.job = Some(Job {
            id,
            rx,
            cancel,
            started: Instant::now(),
            sweep,
        });
        id
    }

    /// Cancels the running job, if any (it stops between two steps).
    pub fn cancel(&mut self) {
        if let Some(j) = self.job.take() {
            j.cancel.store(true, Ordering::Relaxed);
        }
    }

    /// Whether a job is running.
    pub fn is_running(&self) -> bool {
        self.job.is_some()
    }

    /// Whether the running job is a sweep.
    pub fn is_sweep(&self) -> bool {
        self.job.as_ref().is_some_and(|j| j.sweep)
    }

    /// Seconds left, estimated from the progress so far.
    pub fn time_left_s(&self) -> Option<f64> {
        (self.fraction > 0.02).then(|| self.elapsed_s * (1.0 - self.fraction) / self.fraction)
    }

    /// Messages received since the last poll (the job ends with its last).
    pub fn poll(&mut self) -> Vec<RunMsg> {
        let mut out = Vec::new();
        let Some(job) = &self.job else {
            return out;
        };
        let mut finished = false;
        loop {
            match job.rx.try_recv() {
                Ok(m) => {
                    match &m {
                        RunMsg::Progress {
                            fraction,
                            cycle,
                            elapsed_s,
                        } => {
                            self.fraction = *fraction;
                            self.cycle = *cycle;
                            self.elapsed_s = *elapsed_s;
                        }
                        RunMsg::Done { .. }
                        | RunMsg::SweepDone
                        | RunMsg::Failed(_)
                        | RunMsg::Cancelled => finished = true,
                        _ => {}
                    }
                    out.push(m);
                    if finished {
                        break;
                    }
                }
                Err(TryRecvError::Empty) => break,
                Err(TryRecvError::Disconnected) => {
                    out.push(RunMsg::Failed(
                        "the solver thread stopped unexpectedly".into(),
                    ));
                    finished = true;
                    break;
                }
            }
        }
        if let Some(j) = &self.job {
            if !finished {
                self.elapsed_s = j.started.elapsed().as_secs_f64();
            }
        }
        if finished {
            self.job = None;
        }
        out
    }

    /// Id of the running job.
    pub fn job_id(&self) -> Option<u64> {
        self.job.as_ref().map(|j| j.id)
    }
}

fn send(tx: &Sender<RunMsg>, ctx: Option<&egui::Context>, m: RunMsg) -> bool {
    let ok = tx.send(m).is_ok();
    if let Some(c) = ctx {
        c.request_repaint();
    }
    ok
}

fn run_job(kind: JobKind, tx: &Sender<RunMsg>, cancel: &AtomicBool, ctx: Option<&egui::Context>) {
    let started = Instant::now();
    match kind {
        JobKind::Single(params) => {
            match run_one(
                *params,
                FieldCapture::All,
                tx,
                cancel,
                ctx,
                started,
                0.0,
                1.0,
                true,
            ) {
                Ok(result) => {
                    let wall_s = started.elapsed().as_secs_f64();
                    let _ = send(
                        tx,
                        ctx,
                        RunMsg::Done {
                            result: Box::new(result),
                            wall_s,
                        },
                    );
                }
                Err(m) => {
                    let _ = send(tx, ctx, m);
                }
            }
        }
        JobKind::Sweep { key: _, cases } => {
            let n = cases.len().max(1) as f64;
            for (i, (value, params)) in cases.into_iter().enumerate() {
                let lo = i as f64 / n;
                match run_one(
                    params,
                    FieldCapture::None,
                    tx,
                    cancel,
                    ctx,
                    started,
                    lo,
                    1.0 / n,
                    false,
                ) {
                    Ok(r) => {
                        let mut summary = r.summary;
                        summary.wall_time_s = started.elapsed().as_secs_f64();
                        if !send(
                            tx,
                            ctx,
                            RunMsg::SweepCase {
                                index: i,
                                value,
                                summary: Box::new(summary),
                            },
                        ) {
                            return;
                        }
                    }
                    Err(m) => {
                        let _ = send(tx, ctx, m);
                        return;
                    }
                }
            }
            let _ = send(tx, ctx, RunMsg::SweepDone);
        }
    }
}

#[allow(clippy::too_many_arguments)]
fn run_one(
    params: Params,
    capture: FieldCapture,
    tx: &Sender<RunMsg>,
    cancel: &AtomicBool,
    ctx: Option<&egui::Context>,
    started: Instant,
    lo: f64,
    span: f64,
    stream: bool,
) -> Result<CycleResult, RunMsg> {
    let mut st = CycleStepper::new(params).map_err(|e| RunMsg::Failed(e.to_string()))?;
    st.set_field_capture(capture);
    let mut last = Instant::now();
    loop {
        if cancel.load(Ordering::Relaxed) {
            return Err(RunMsg::Cancelled);
        }
        let status = st.step().map_err(|e| match e {
            SolveError::Cancelled => RunMsg::Cancelled,
            e => RunMsg::Failed(e.to_string()),
        })?;
        if status == crate::model::StepStatus::Finished {
            break;
        }
        if last.elapsed() >= SNAPSHOT_INTERVAL {
            last = Instant::now();
            let p = st.progress();
            let ok = send(
                tx,
                ctx,
                RunMsg::Progress {
                    fraction: lo + span * p.fraction,
                    cycle: p.cycle,
                    elapsed_s: started.elapsed().as_secs_f64(),
                },
            );
            if !ok {
                return Err(RunMsg::Cancelled);
            }
            if stream {
                let _ = tx.send(RunMsg::Frames(st.current_frames().to_vec()));
            }
        }
    }
    st.into_result()
        .ok_or_else(|| RunMsg::Failed("the solver finished without a result".into()))
}
