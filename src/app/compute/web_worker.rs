//! The browser's compute worker: a dedicated Web Worker running the `fracride-worker` binary
//! (built by Trunk beside the app, started through `compute-worker.js`), which serves the
//! engine's requests (see [`crate::analysis::io::wire`]). Messages are byte buffers, transferred
//! rather than copied; no shared memory, so the page needs no cross-origin isolation and runs
//! from any static host.
//!
//! The worker says `null` once its wasm has loaded (messages sent before that would be lost,
//! so the first request waits for it), then one byte buffer per request. The page's
//! `index.html` starts the first worker while the app's own wasm loads; the app adopts it, with
//! what it said meanwhile, so that its first result does not wait for a worker started in the
//! first frame. The page keeps one
//! request in flight, or up to [`OVERLAPPING_CHUNKS`] chunks of maps and grids: the queue behind
//! them is the engine's newest wish list. A panic in the worker
//! arrives as a string before the worker dies; a failure to load as an `error` event. Either is
//! a crash: the engine then restarts the worker.

use crate::analysis::io::wire::{Reply, WorkerEvent};
use crate::app::compute::queued::Queued;
use std::cell::RefCell;
use std::collections::VecDeque;
use std::rc::Rc;
use wasm_bindgen::closure::Closure;
use wasm_bindgen::{JsCast as _, JsValue};

/// The loader script of the worker (web/compute-worker.js), relative to the page.
const WORKER_SCRIPT: &str = "compute-worker.js";

/// How many chunks of maps and grids may be in the worker at once. A reply reaches the page
/// only when its frame has ended, so with one request at a time the worker idled for most of
/// every frame (a 128 × 128 random-road map took 7.8–8.5 s to fill for 2.4 s of computing);
/// with the next chunks already in its inbox it goes on at once. A recompute waits behind the
/// chunks in flight.
const OVERLAPPING_CHUNKS: usize = 3;

/// What the page's handlers and the engine share: the handlers send the next request as soon
/// as a reply arrives, between frames, so that the worker never idles while work waits.
#[derive(Default)]
struct Shared {
    /// Whether the worker's wasm has loaded.
    ready: bool,
    /// Requests waiting, first to be sent first.
    queue: VecDeque<Queued>,
    /// The requests sent and not answered yet, in the order the worker serves them (the first
    /// is the one it is computing), each with whether it overlaps others.
    in_flight: VecDeque<(u64, bool)>,
    events: Vec<WorkerEvent>,
}

/// The running worker and its handlers.
struct Running {
    worker: web_sys::Worker,
    shared: Rc<RefCell<Shared>>,
    /// Kept alive as long as the worker: the browser calls them.
    _on_message: Closure<dyn FnMut(web_sys::MessageEvent)>,
    _on_error: Closure<dyn FnMut(web_sys::ErrorEvent)>,
}

/// The compute worker.
pub struct ComputeWorker {
    running: Running,
    ctx: egui::Context,
}

impl ComputeWorker {
    /// Starts the worker; `ctx` is repainted whenever something arrives from it. Fails where
    /// the browser refuses a worker.
    pub fn start(ctx: &egui::Context) -> Result<Self, String> {
        Ok(Self {
            running: Running::start(ctx)?,
            ctx: ctx.clone(),
        })
    }

    /// Replaces the waiting requests (those in flight run on), and sends what the worker may
    /// take now.
    pub fn set_queue(&mut self, requests: Vec<Queued>) {
        self.running.shared.borrow_mut().queue = requests.into();
        pump(&self.running.worker, &self.running.shared);
    }

    /// The `id`s of the requests sent and not answered yet.
    pub fn in_flight(&self) -> Vec<u64> {
        let shared = self.running.shared.borrow();
        shared.in_flight.iter().map(|&(id, _)| id).collect()
    }

    /// Whether a request is being served or waits.
    pub fn busy(&self) -> bool {
        let shared = self.running.shared.borrow();
        !shared.in_flight.is_empty() || !shared.queue.is_empty()
    }

    /// What has arrived since the last call.
    pub fn take_events(&mut self) -> Vec<WorkerEvent> {
        std::mem::take(&mut self.running.shared.borrow_mut().events)
    }

    /// Ends the worker and starts a new one.
    pub fn restart(&mut self) -> Result<(), String> {
        // Queued events of the old worker then find no handler (rather than a dropped closure).
        self.running.worker.set_onmessage(None);
        self.running.worker.set_onerror(None);
        self.running.worker.terminate();
        self.running = Running::start(&self.ctx)?;
        Ok(())
    }
}

/// Sends the waiting requests the worker may take now: the first when it is idle, and more
/// chunks behind chunks up to [`OVERLAPPING_CHUNKS`].
fn pump(worker: &web_sys::Worker, shared: &RefCell<Shared>) {
    let mut state = shared.borrow_mut();
    while state.ready {
        let Some(next) = state.queue.front() else {
            return;
        };
        let may_send = state.in_flight.is_empty()
            || (next.overlaps
                && state.in_flight.len() < OVERLAPPING_CHUNKS
                && state.in_flight.iter().all(|&(_, overlaps)| overlaps));
        if !may_send {
            return;
        }
        let Queued {
            id,
            bytes,
            overlaps,
        } = state.queue.pop_front().expect("looked at above");
        let array = js_sys::Uint8Array::from(bytes.as_slice());
        let transfer = js_sys::Array::of1(&array.buffer());
        match worker.post_message_with_transfer(&array, &transfer) {
            Ok(()) => state.in_flight.push_back((id, overlaps)),
            Err(error) => {
                state.events.push(WorkerEvent::Crashed {
                    reason: format!(
                        "a request could not be sent to the worker: {}",
                        describe(&error)
                    ),
                    request_id: Some(id),
                });
                return;
            }
        }
    }
}

/// The worker that `index.html` started, if it is still there to take (only the first start
/// finds it): the worker, whether it said it is ready, and why it stopped if it did.
fn adopt_early_worker() -> Option<(web_sys::Worker, bool, Option<String>)> {
    let window = web_sys::window()?;
    let key = JsValue::from_str("fracrideEarlyWorker");
    let early = js_sys::Reflect::get(&window, &key).ok()?;
    // Taken once: a restarted worker is a new one.
    js_sys::Reflect::delete_property(&window, &key).ok()?;
    let field = |name: &str| js_sys::Reflect::get(&early, &JsValue::from_str(name)).ok();
    let worker = field("worker")?.dyn_into::<web_sys::Worker>().ok()?;
    let ready = field("ready").and_then(|ready| ready.as_bool()) == Some(true);
    let failed = field("failed").and_then(|failed| failed.as_string());
    Some((worker, ready, failed))
}

impl Running {
    fn start(ctx: &egui::Context) -> Result<Self, String> {
        let shared = Rc::new(RefCell::new(Shared::default()));
        // The handlers below replace the early ones in this same task, so no message of the
        // worker can fall between what they recorded and what these see.
        let worker = match adopt_early_worker() {
            Some((worker, ready, failed)) => {
                let mut state = shared.borrow_mut();
                state.ready = ready;
                if let Some(reason) = failed {
                    state.events.push(WorkerEvent::Crashed {
                        reason,
                        request_id: None,
                    });
                }
                drop(state);
                worker
            }
            None => web_sys::Worker::new(WORKER_SCRIPT).map_err(|error| {
                format!(
                    "the compute worker could not be started: {}",
                    describe(&error)
                )
            })?,
        };
        let on_message = {
            let (shared, worker, ctx) = (Rc::clone(&shared), worker.clone(), ctx.clone());
            Closure::<dyn FnMut(web_sys::MessageEvent)>::new(
                move |message: web_sys::MessageEvent| {
                    let data = message.data();
                    {
                        let mut state = shared.borrow_mut();
                        if data.is_null() {
                            state.ready = true;
                        } else if let Some(reason) = data.as_string() {
                            // The worker serves in order: the first in flight stopped it.
                            let request_id = state.in_flight.front().map(|&(id, _)| id);
                            state.in_flight.clear();
                            state
                                .events
                                .push(WorkerEvent::Crashed { reason, request_id });
                            // The engine restarts the worker: send it nothing more.
                            state.queue.clear();
                        } else {
                            state.in_flight.pop_front();
                            // The reply arrives as a Uint8Array over the transferred buffer:
                            // taken as it is, since `Uint8Array::new` of a typed array copies
                            // it (that copy was a tenth of the page's main-thread time).
                            let bytes = data.dyn_into::<js_sys::Uint8Array>().map_or_else(
                                |other| js_sys::Uint8Array::new(&other).to_vec(),
                                |array| array.to_vec(),
                            );
                            state.events.push(match Reply::decode(&bytes) {
                                Ok(reply) => WorkerEvent::Reply(reply),
                                Err(error) => WorkerEvent::Crashed {
                                    reason: error.to_string(),
                                    request_id: None,
                                },
                            });
                        }
                    }
                    pump(&worker, &shared);
                    ctx.request_repaint();
                },
            )
        };
        let on_error = {
            let (shared, ctx) = (Rc::clone(&shared), ctx.clone());
            Closure::<dyn FnMut(web_sys::ErrorEvent)>::new(move |error: web_sys::ErrorEvent| {
                // The default would log the error again as uncaught.
                error.prevent_default();
                let message = error.message();
                let reason = if message.is_empty() {
                    "the worker's code failed to load or run".to_owned()
                } else {
                    message
                };
                let mut state = shared.borrow_mut();
                let request_id = state.in_flight.front().map(|&(id, _)| id);
                state.in_flight.clear();
                state
                    .events
                    .push(WorkerEvent::Crashed { reason, request_id });
                state.queue.clear();
                ctx.request_repaint();
            })
        };
        worker.set_onmessage(Some(on_message.as_ref().unchecked_ref()));
        worker.set_onerror(Some(on_error.as_ref().unchecked_ref()));
        Ok(Self {
            worker,
            shared,
            _on_message: on_message,
            _on_error: on_error,
        })
    }
}

/// A JavaScript exception's message.
fn describe(error: &JsValue) -> String {
    error
        .dyn_ref::<js_sys::Error>()
        .map(|error| String::from(error.message()))
        .or_else(|| error.as_string())
        .unwrap_or_else(|| format!("{error:?}"))
}
