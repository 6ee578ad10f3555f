//! The results cache between the controls and the views, and where its recomputes run.
//!
//! The views never call the solver: they read [`Analysis`] values that the [`Engine`] computed
//! once per distinct [`Params`], and the maps and design grids chunk by chunk
//! ([`GridStore`]). Dragging a slider back to a value seen a moment ago, pinning a
//! run or sweeping a parameter whose values include the current one costs no recompute.
//!
//! In the app the recomputes run off the UI thread, in a compute worker (a Web Worker in the
//! browser, a thread natively). Each frame hands it the list of what is missing, newest
//! parameters first, which replaces the list of the frame before: one request is in flight
//! and the rest wait, so while a slider is dragged the worker never works through a backlog of
//! stale parameter sets, and it never idles while work waits (the next request goes out as
//! soon as a reply arrives, between frames). The headless tests compute in place instead,
//! within the frame, so that every frame they draw is determined by their inputs alone.

use crate::analysis::explore::GridJob;
use crate::analysis::io::wire::{ReplyBody, Request, Task, WorkerEvent};
use crate::analysis::recompute::{Analysis, Analyzer, Clock};
use crate::app::compute::grid_store::GridStore;
use crate::app::compute::queued::Queued;
#[cfg(not(target_arch = "wasm32"))]
use crate::app::compute::thread::ComputeWorker;
#[cfg(target_arch = "wasm32")]
use crate::app::compute::web_worker::ComputeWorker;
use crate::app::console::log_line;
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

/// How many sent requests the engine remembers (to name the one a crash took down): more
/// than any frame's list.
const SENT_MEMORY: usize = 256;

/// What a sent request asked for.
#[derive(Clone, Debug, PartialEq)]
enum Sent {
    Analysis(Params),
    Grid(GridJob, usize),
    Panic,
}

/// Runs full recomputes on demand and remembers the most recent ones, keyed by their parameters.
#[derive(Debug)]
pub struct Engine {
    backend: Backend,
    /// Most recently used first.
    entries: VecDeque<(Params, Outcome)>,
    /// The ids of recent requests and what they asked for.
    sent: VecDeque<(u64, Sent)>,
    /// The maps' and design grids' values, computed like the recomputes.
    pub grids: GridStore,
    next_id: u64,
    /// Whether the next list starts with a request to panic (see [`Engine::crash_worker`]).
    crash_requested: bool,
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
            sent: VecDeque::new(),
            grids: GridStore::default(),
            next_id: 0,
            crash_requested: false,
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

    /// The cached result for `params`, if any, without marking it as used (a stale result
    /// shown meanwhile should not keep older ones in the cache).
    pub fn peek(&self, params: &Params) -> Option<Outcome> {
        self.entries
            .iter()
            .find(|(key, _)| key == params)
            .map(|(_, outcome)| outcome.clone())
    }

    fn insert(&mut self, params: Params, outcome: Outcome) {
        insert(&mut self.entries, params, outcome);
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
                WorkerEvent::Reply(reply) => match reply.body {
                    ReplyBody::Analysis { params, outcome } => {
                        self.frame_recompute_ms.push(reply.compute_ms);
                        if let Some(params) = params {
                            self.insert(params, outcome.map(|analysis| Arc::new(*analysis)));
                        }
                    }
                    ReplyBody::Grid { job, start, chunk } => {
                        self.grids.insert(&job, start, &chunk, reply.compute_ms);
                    }
                },
                WorkerEvent::Crashed { reason, request_id } => {
                    log_line(&format!(
                        "fracride: the compute worker stopped ({reason}); starting a new one"
                    ));
                    let sent = self
                        .sent
                        .iter()
                        .find(|(id, _)| Some(*id) == request_id)
                        .map(|(_, sent)| sent.clone());
                    match sent {
                        Some(Sent::Analysis(params)) => {
                            let message = format!("the computation stopped the worker: {reason}");
                            self.insert(params, Err(message));
                        }
                        Some(Sent::Grid(job, start)) => self.grids.fail(&job, start),
                        Some(Sent::Panic) | None => {}
                    }
                    self.crash = Some(reason);
                    self.crash_requested = false;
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
    }

    /// Has what is missing computed, most wanted first: in place now, the first always and
    /// the others while the frame (started at `frame_start_ms`) is younger than
    /// [`INLINE_BUDGET_MS`]; in the worker from now on, in place of the previous list.
    pub fn want(&mut self, missing: &[Params], frame_start_ms: f64) {
        let grids = self.grids.missing();
        match &mut self.backend {
            Backend::InPlace(analyzer) => {
                let clock = AppClock;
                let mut ran = false;
                for (index, params) in missing.iter().enumerate() {
                    let start = clock.now_ms();
                    if index > 0 && start - frame_start_ms >= INLINE_BUDGET_MS {
                        break;
                    }
                    let outcome = analyzer
                        .analyze_with_clock(params, &clock)
                        .map(Arc::new)
                        .map_err(|error| error.to_string());
                    self.frame_recompute_ms.push(clock.now_ms() - start);
                    insert(&mut self.entries, *params, outcome);
                    ran = true;
                }
                // The maps' chunks after the recomputes, in what is left of the budget (one
                // at least when nothing else ran, so that a map always progresses).
                for (job, start, end) in grids {
                    if ran && clock.now_ms() - frame_start_ms >= INLINE_BUDGET_MS {
                        break;
                    }
                    let chunk_start = clock.now_ms();
                    let chunk = job.evaluate(start, end);
                    self.grids
                        .insert(&job, start, &chunk, clock.now_ms() - chunk_start);
                    ran = true;
                }
            }
            Backend::Worker(Some(worker)) => {
                let in_flight: Vec<Sent> = worker
                    .in_flight()
                    .into_iter()
                    .filter_map(|busy| {
                        self.sent
                            .iter()
                            .find(|(id, _)| *id == busy)
                            .map(|(_, sent)| sent.clone())
                    })
                    .collect();
                let mut tasks: Vec<(Task, Sent)> = Vec::new();
                if self.crash_requested {
                    tasks.push((Task::Panic, Sent::Panic));
                }
                tasks.extend(
                    missing
                        .iter()
                        .map(|&params| (Task::Analyze(params), Sent::Analysis(params))),
                );
                tasks.extend(grids.into_iter().map(|(job, start, end)| {
                    let sent = Sent::Grid(job.clone(), start);
                    (Task::Grid { job, start, end }, sent)
                }));
                tasks.retain(|(_, sent)| !in_flight.contains(sent));
                let mut queue = Vec::with_capacity(tasks.len());
                for (task, sent) in tasks {
                    self.next_id += 1;
                    let request = Request {
                        id: self.next_id,
                        task,
                    };
                    match request.encode() {
                        Ok(bytes) => {
                            queue.push(Queued {
                                id: request.id,
                                bytes,
                                overlaps: matches!(sent, Sent::Grid(..)),
                            });
                            self.sent.push_back((request.id, sent));
                        }
                        Err(error) => match sent {
                            Sent::Analysis(params) => {
                                insert(&mut self.entries, params, Err(error.to_string()));
                            }
                            Sent::Grid(job, start) => self.grids.fail(&job, start),
                            Sent::Panic => {}
                        },
                    }
                }
                let excess = self.sent.len().saturating_sub(SENT_MEMORY);
                self.sent.drain(..excess);
                worker.set_queue(queue);
            }
            // Not started yet: the first frame's `begin_frame` starts it.
            Backend::Worker(None) => {}
        }
    }

    /// Makes the compute worker panic, to check that the app reports it and goes on (the
    /// `crash-worker` flag of a `dev` link). In place there is no worker: nothing happens.
    pub fn crash_worker(&mut self) {
        self.crash_requested = matches!(self.backend, Backend::Worker(_));
    }

    /// Whether requests wait for the worker's replies.
    pub fn busy(&self) -> bool {
        match &self.backend {
            Backend::Worker(Some(worker)) => worker.busy(),
            _ => false,
        }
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

/// Puts `outcome` first in `entries`, in place of an older one for `params`, and forgets the
/// least recently used beyond [`CAPACITY`].
fn insert(entries: &mut VecDeque<(Params, Outcome)>, params: Params, outcome: Outcome) {
    entries.retain(|(key, _)| *key != params);
    entries.push_front((params, outcome));
    entries.truncate(CAPACITY);
}
