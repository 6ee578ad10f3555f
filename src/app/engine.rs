//! The results cache between the controls and the views, and where its recomputes run.
//!
//! The views never call the solver: they read [`Analysis`] values that the [`Engine`] computed
//! once per distinct [`Params`]. Dragging a slider back to a value seen a moment ago, pinning a
//! run or sweeping a parameter whose values include the current one costs no recompute.
//!
//! In the app the recomputes run off the UI thread, in a compute worker (a Web Worker in the
//! browser, a thread natively): one request at a time is in flight, so while a slider is
//! dragged the worker never works through a backlog of stale parameter sets; the next request
//! is always for the newest ones. The headless tests compute in place instead, within the
//! frame, so that every frame they draw is determined by their inputs alone.

#[cfg(not(target_arch = "wasm32"))]
use super::compute_thread::ComputeWorker;
use super::console::log_line;
#[cfg(target_arch = "wasm32")]
use super::web_worker::ComputeWorker;
use crate::analysis::recompute::{Analysis, Analyzer, Clock};
use crate::analysis::wire::{Request, Task, WorkerEvent};
use crate::Params;
use std::collections::VecDeque;
use std::sync::Arc;

/// The result of one full recompute, or the message of why there is none; errors are cached
/// too, so that an invalid parameter set is not re-validated every frame.
pub type Outcome = Result<Arc<Analysis>, String>;

/// How many results the cache keeps: the current run, four sweep values, the pinned run and a
/// few recent slider positions.
const CAPACITY: usize = 12;

/// Time a frame may spend on recomputes in place before it leaves the rest to the next
/// frames, ms. One recompute always runs, so that every frame makes progress.
const INLINE_BUDGET_MS: f64 = 5.0;

/// After this many crashes the worker is given up and the recomputes run in the frame: a
/// worker whose code cannot load would otherwise be restarted forever.
const MAX_CRASHES: u32 = 5;

/// A monotonic millisecond clock that also works in the browser, where `std::time::Instant`
/// panics: `performance.now()` on wasm, the core's `SystemClock` natively.
#[derive(Clone, Copy, Debug, Default)]
pub struct AppClock;

impl Clock for AppClock {
    #[cfg(target_arch = "wasm32")]
    fn now_ms(&self) -> f64 {
        web_sys::window()
            .and_then(|window| window.performance())
            .map_or(0.0, |performance| performance.now())
    }

    #[cfg(not(target_arch = "wasm32"))]
    fn now_ms(&self) -> f64 {
        crate::analysis::recompute::SystemClock.now_ms()
    }
}

/// Where the recomputes run.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum ComputeMode {
    /// In the frame that asks, within a time budget (the headless tests: deterministic).
    #[default]
    InPlace,
    /// In a compute worker, off the UI thread (the app).
    Worker,
}

enum Backend {
    InPlace(Box<Analyzer>),
    /// Started in the first frame, which brings the context it wakes when a reply arrives.
    Worker(Option<ComputeWorker>),
}

impl std::fmt::Debug for Backend {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Self::InPlace(_) => "InPlace",
            Self::Worker(_) => "Worker",
        })
    }
}

/// The request in flight.
#[derive(Clone, Copy, Debug)]
struct InFlight {
    id: u64,
    /// `None` for the developer's forced panic.
    params: Option<Params>,
}

/// Runs full recomputes on demand and remembers the most recent ones, keyed by their parameters.
#[derive(Debug)]
pub struct Engine {
    backend: Backend,
    /// Most recently used first.
    entries: VecDeque<(Params, Outcome)>,
    in_flight: Option<InFlight>,
    next_id: u64,
    /// Wall time of each recompute finished since the last [`Engine::begin_frame`], ms.
    frame_recompute_ms: Vec<f64>,
    /// Why the compute worker last stopped, for the status line.
    crash: Option<String>,
    /// How often the worker has stopped.
    crashes: u32,
}

impl Default for Engine {
    fn default() -> Self {
        Self::new(ComputeMode::default())
    }
}

impl Engine {
    /// An empty cache whose recomputes run as `mode` says.
    pub fn new(mode: ComputeMode) -> Self {
        Self {
            backend: match mode {
                ComputeMode::InPlace => Backend::InPlace(Box::default()),
                ComputeMode::Worker => Backend::Worker(None),
            },
            entries: VecDeque::new(),
            in_flight: None,
            next_id: 0,
            frame_recompute_ms: Vec::new(),
            crash: None,
            crashes: 0,
        }
    }

    /// The cached result for `params`, if any (and marks it as recently used).
    pub fn cached(&mut self, params: &Params) -> Option<Outcome> {
        let index = self.entries.iter().position(|(key, _)| key == params)?;
        let entry = self.entries.remove(index)?;
        let outcome = entry.1.clone();
        self.entries.push_front(entry);
        Some(outcome)
    }

    fn insert(&mut self, params: Params, outcome: Outcome) {
        self.entries.retain(|(key, _)| *key != params);
        self.entries.push_front((params, outcome));
        self.entries.truncate(CAPACITY);
    }

    /// Starts a new frame: takes the worker's replies into the cache and restarts a crashed
    /// worker (its request is cached as failed, so that it is not sent again).
    pub fn begin_frame(&mut self, ctx: &egui::Context) {
        self.frame_recompute_ms.clear();
        let Backend::Worker(slot) = &mut self.backend else {
            return;
        };
        if slot.is_none() {
            match ComputeWorker::start(ctx) {
                Ok(worker) => *slot = Some(worker),
                Err(reason) => return self.compute_in_place(reason),
            }
        }
        let Some(worker) = slot else {
            return;
        };
        let events = worker.take_events();
        let mut crashed = false;
        for event in events {
            match event {
                WorkerEvent::Reply(reply) => {
                    if self.in_flight.is_some_and(|sent| sent.id == reply.id) {
                        self.in_flight = None;
                    }
                    self.frame_recompute_ms.push(reply.compute_ms);
                    if let Some(params) = reply.params {
                        self.insert(params, reply.outcome.map(|analysis| Arc::new(*analysis)));
                    }
                }
                WorkerEvent::Crashed(reason) => {
                    log_line(&format!(
                        "fracride: the compute worker stopped ({reason}); starting a new one"
                    ));
                    if let Some(params) = self.in_flight.and_then(|sent| sent.params) {
                        let message = format!("the computation stopped the worker: {reason}");
                        self.insert(params, Err(message));
                    }
                    self.in_flight = None;
                    self.crash = Some(reason);
                    crashed = true;
                }
            }
        }
        if crashed {
            self.crashes += 1;
            let restarted = match &mut self.backend {
                Backend::Worker(Some(worker)) if self.crashes < MAX_CRASHES => worker.restart(),
                _ => Err(format!("it stopped {} times", self.crashes)),
            };
            if let Err(reason) = restarted {
                self.compute_in_place(reason);
            }
        }
    }

    /// Gives the worker up for computing in the frame (slower, but the app goes on).
    fn compute_in_place(&mut self, reason: String) {
        log_line(&format!(
            "fracride: no compute worker ({reason}); computing on the page instead"
        ));
        self.crash = Some(format!("{reason}; computing on the page instead"));
        self.backend = Backend::InPlace(Box::default());
        self.in_flight = None;
    }

    /// Whether a recompute may start now: in place, the first of a frame always and more while
    /// the frame is younger than [`INLINE_BUDGET_MS`]; in the worker, when it is idle.
    pub fn can_start(&self, started_this_frame: bool, frame_elapsed_ms: f64) -> bool {
        match &self.backend {
            Backend::InPlace(_) => !started_this_frame || frame_elapsed_ms < INLINE_BUDGET_MS,
            Backend::Worker(_) => self.in_flight.is_none(),
        }
    }

    /// Starts the recompute of `params`: in place it is cached when this returns, in the
    /// worker once its reply has arrived (see [`Engine::begin_frame`]).
    pub fn start(&mut self, params: &Params) {
        match &mut self.backend {
            Backend::InPlace(analyzer) => {
                let clock = AppClock;
                let start = clock.now_ms();
                let outcome = analyzer
                    .analyze_with_clock(params, &clock)
                    .map(Arc::new)
                    .map_err(|error| error.to_string());
                self.frame_recompute_ms.push(clock.now_ms() - start);
                self.insert(*params, outcome);
            }
            Backend::Worker(_) => self.send(Task::Analyze(*params), Some(*params)),
        }
    }

    /// Makes the compute worker panic, to check that the app reports it and goes on (the
    /// `crash-worker` flag of a `dev` link). In place there is no worker: nothing happens.
    pub fn crash_worker(&mut self) {
        if matches!(self.backend, Backend::Worker(_)) {
            self.send(Task::Panic, None);
        }
    }

    fn send(&mut self, task: Task, params: Option<Params>) {
        let Backend::Worker(Some(worker)) = &mut self.backend else {
            return;
        };
        self.next_id += 1;
        let request = Request {
            id: self.next_id,
            task,
        };
        match request.encode() {
            Ok(bytes) => {
                worker.send(bytes);
                self.in_flight = Some(InFlight {
                    id: request.id,
                    params,
                });
            }
            Err(error) => {
                if let Some(params) = params {
                    self.insert(params, Err(error.to_string()));
                }
            }
        }
    }

    /// Whether a request waits for the worker's reply.
    pub fn busy(&self) -> bool {
        self.in_flight.is_some()
    }

    /// Why the compute worker last stopped, if it ever did.
    pub fn crash(&self) -> Option<&str> {
        self.crash.as_deref()
    }

    /// The wall time of each recompute finished in this frame, ms (measured where it ran).
    pub fn frame_recompute_ms(&self) -> &[f64] {
        &self.frame_recompute_ms
    }
}
