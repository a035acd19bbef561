//! The solver runner: one job at a time drives the [`CycleStepper`]
//! through a [`JobDriver`], which reports its progress, a snapshot of the
//! frames so far (every ~50 ms) and the final result as [`RunMsg`]s.
//! Natively the driver runs on a background thread and the messages come
//! back over one channel; on the web (no threads) [`Runner::poll`] advances
//! it for about [`WEB_SLICE`] per frame and asks for the next frame while it
//! runs. Starting a new job cancels the old one (its messages are ignored:
//! each job has its own channel and cancel flag, or its own driver). The UI
//! only polls.
//!
//! [`CycleStepper`]: crate::model::CycleStepper

#[cfg(not(target_arch = "wasm32"))]
use super::job::JobError;
#[cfg(not(target_arch = "wasm32"))]
use super::job::SNAPSHOT_INTERVAL;
use super::job::{JobDriver, JobKind, RunMsg};
#[cfg(not(target_arch = "wasm32"))]
use std::sync::{
    atomic::{AtomicBool, Ordering},
    mpsc::{channel, Receiver, Sender, TryRecvError},
    Arc,
};
use web_time::{Duration, Instant};

/// The solver time per frame on the web, at least.
pub const WEB_SLICE: Duration = Duration::from_millis(10);

/// The solver time per frame on the web, at most: where drawing a frame
/// takes longer than [`WEB_SLICE`] (a browser drawing in software), the
/// solver gets as long as the drawing took, up to this, so that it keeps
/// about half the thread without the page becoming sluggish.
pub const WEB_SLICE_MAX: Duration = Duration::from_millis(40);

struct Job {
    id: u64,
    started: Instant,
    sweep: bool,
    backend: Backend,
}

/// The native job: a thread, its channel and its cancel flag.
#[cfg(not(target_arch = "wasm32"))]
struct Backend {
    rx: Receiver<RunMsg>,
    cancel: Arc<AtomicBool>,
}

/// The web job: the driver itself, advanced in [`Runner::poll`].
#[cfg(target_arch = "wasm32")]
struct Backend {
    driver: JobDriver,
    ctx: Option<egui::Context>,
    /// When the last solver slice ended (the time since is the drawing's).
    last_slice_end: Option<Instant>,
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
        let sweep = matches!(kind, JobKind::Sweep { .. });
        self.fraction = 0.0;
        self.elapsed_s = 0.0;
        self.cycle = 1;
        self.job = Some(Job {
            id,
            started: Instant::now(),
            sweep,
            backend: Backend::start(id, kind, ctx),
        });
        id
    }

    /// Cancels the running job, if any (it stops between two steps).
    pub fn cancel(&mut self) {
        if let Some(j) = self.job.take() {
            j.backend.cancel();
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
    /// On the web this is where the solver runs, for about [`WEB_SLICE`].
    pub fn poll(&mut self) -> Vec<RunMsg> {
        let Some(job) = &mut self.job else {
            return Vec::new();
        };
        let (out, mut finished) = job.backend.receive();
        for m in &out {
            match m {
                RunMsg::Progress {
                    fraction,
                    cycle,
                    elapsed_s,
                } => {
                    self.fraction = *fraction;
                    self.cycle = *cycle;
                    self.elapsed_s = *elapsed_s;
                }
                RunMsg::Done { .. } | RunMsg::SweepDone | RunMsg::Failed(_) | RunMsg::Cancelled => {
                    finished = true
                }
                _ => {}
            }
        }
        if finished {
            self.job = None;
        } else {
            self.elapsed_s = job.started.elapsed().as_secs_f64();
        }
        out
    }

    /// Id of the running job.
    pub fn job_id(&self) -> Option<u64> {
        self.job.as_ref().map(|j| j.id)
    }
}

#[cfg(not(target_arch = "wasm32"))]
impl Backend {
    fn start(id: u64, kind: JobKind, ctx: Option<egui::Context>) -> Self {
        let (tx, rx) = channel();
        let cancel = Arc::new(AtomicBool::new(false));
        let flag = cancel.clone();
        let spawned = std::thread::Builder::new()
            .name(format!("ringlab-run-{id}"))
            .spawn(move || run_on_thread(kind, &tx, &flag, ctx.as_ref()));
        if let Err(e) = spawned {
            let (tx2, rx2) = channel();
            let _ = tx2.send(RunMsg::Failed(JobError::Thread(e.to_string())));
            return Self { rx: rx2, cancel };
        }
        Self { rx, cancel }
    }

    fn cancel(self) {
        self.cancel.store(true, Ordering::Relaxed);
    }

    /// The messages waiting, up to the job's last; and whether the thread
    /// is gone without one.
    fn receive(&mut self) -> (Vec<RunMsg>, bool) {
        let mut out = Vec::new();
        loop {
            match self.rx.try_recv() {
                Ok(m) => {
                    let last = matches!(
                        m,
                        RunMsg::Done { .. }
                            | RunMsg::SweepDone
                            | RunMsg::Failed(_)
                            | RunMsg::Cancelled
                    );
                    out.push(m);
                    if last {
                        return (out, false);
                    }
                }
                Err(TryRecvError::Empty) => return (out, false),
                Err(TryRecvError::Disconnected) => {
                    out.push(RunMsg::Failed(JobError::ThreadLost));
                    return (out, true);
                }
            }
        }
    }
}

#[cfg(target_arch = "wasm32")]
impl Backend {
    fn start(_id: u64, kind: JobKind, ctx: Option<egui::Context>) -> Self {
        Self {
            driver: JobDriver::new(kind),
            ctx,
            last_slice_end: None,
        }
    }

    /// Dropping the driver stops the job.
    fn cancel(self) {}

    /// One slice of the solver; the next frame is asked for while it runs.
    fn receive(&mut self) -> (Vec<RunMsg>, bool) {
        let never = std::sync::atomic::AtomicBool::new(false);
        let drawing = self.last_slice_end.map_or(WEB_SLICE, |t| t.elapsed());
        let out = self
            .driver
            .advance(drawing.clamp(WEB_SLICE, WEB_SLICE_MAX), &never);
        self.last_slice_end = Some(Instant::now());
        if !self.driver.is_finished() {
            if let Some(c) = &self.ctx {
                c.request_repaint();
            }
        }
        (out, false)
    }
}

/// The thread's loop: the driver's messages in 50 ms slices, until the job
/// ends, is cancelled or the UI side is gone.
#[cfg(not(target_arch = "wasm32"))]
fn run_on_thread(
    kind: JobKind,
    tx: &Sender<RunMsg>,
    cancel: &AtomicBool,
    ctx: Option<&egui::Context>,
) {
    let mut driver = JobDriver::new(kind);
    while !driver.is_finished() {
        for m in driver.advance(SNAPSHOT_INTERVAL, cancel) {
            if !send(tx, ctx, m) {
                return;
            }
        }
    }
}

#[cfg(not(target_arch = "wasm32"))]
fn send(tx: &Sender<RunMsg>, ctx: Option<&egui::Context>, m: RunMsg) -> bool {
    let ok = tx.send(m).is_ok();
    if let Some(c) = ctx {
        c.request_repaint();
    }
    ok
}
