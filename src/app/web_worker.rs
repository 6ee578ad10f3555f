//! The browser's compute worker: a dedicated Web Worker running the `fracride-worker` binary
//! (built by Trunk beside the app, started through `compute-worker.js`), which serves the
//! engine's requests (see [`crate::analysis::wire`]). Messages are byte buffers, transferred
//! rather than copied; no shared memory, so the page needs no cross-origin isolation and runs
//! from any static host.
//!
//! The worker says `null` once its wasm has loaded (messages sent before that would be lost,
//! so the first request waits for it), then one byte buffer per request. A panic in the worker
//! arrives as a string before the worker dies; a failure to load as an `error` event. Either is
//! a crash: the engine then restarts the worker.

use crate::analysis::wire::{Reply, WorkerEvent};
use std::cell::RefCell;
use std::rc::Rc;
use wasm_bindgen::closure::Closure;
use wasm_bindgen::{JsCast as _, JsValue};

/// The loader script of the worker (web/compute-worker.js), relative to the page.
const WORKER_SCRIPT: &str = "compute-worker.js";

/// What the worker's handlers leave for the engine.
#[derive(Default)]
struct Inbox {
    ready: bool,
    events: Vec<WorkerEvent>,
}

/// The running worker and its handlers.
struct Running {
    worker: web_sys::Worker,
    inbox: Rc<RefCell<Inbox>>,
    /// Kept alive as long as the worker: the browser calls them.
    _on_message: Closure<dyn FnMut(web_sys::MessageEvent)>,
    _on_error: Closure<dyn FnMut(web_sys::ErrorEvent)>,
}

/// The compute worker.
pub struct ComputeWorker {
    running: Running,
    /// A request sent before the worker was ready, sent once it is.
    waiting: Option<Vec<u8>>,
    ctx: egui::Context,
}

impl ComputeWorker {
    /// Starts the worker; `ctx` is repainted whenever something arrives from it. Fails where
    /// the browser refuses a worker.
    pub fn start(ctx: &egui::Context) -> Result<Self, String> {
        Ok(Self {
            running: Running::start(ctx)?,
            waiting: None,
            ctx: ctx.clone(),
        })
    }

    /// Sends one encoded request (once the worker is ready).
    pub fn send(&mut self, request: Vec<u8>) {
        if !self.running.inbox.borrow().ready {
            self.waiting = Some(request);
        } else if let Err(reason) = self.running.post(&request) {
            let mut inbox = self.running.inbox.borrow_mut();
            inbox.events.push(WorkerEvent::Crashed(reason));
            self.ctx.request_repaint();
        }
    }

    /// What has arrived since the last call (and sends a request that waited for the worker).
    pub fn take_events(&mut self) -> Vec<WorkerEvent> {
        let ready = self.running.inbox.borrow().ready;
        if ready {
            if let Some(request) = self.waiting.take() {
                self.send(request);
            }
        }
        std::mem::take(&mut self.running.inbox.borrow_mut().events)
    }

    /// Ends the worker and starts a new one.
    pub fn restart(&mut self) -> Result<(), String> {
        // Queued events of the old worker then find no handler (rather than a dropped closure).
        self.running.worker.set_onmessage(None);
        self.running.worker.set_onerror(None);
        self.running.worker.terminate();
        self.waiting = None;
        self.running = Running::start(&self.ctx)?;
        Ok(())
    }
}

impl Running {
    fn start(ctx: &egui::Context) -> Result<Self, String> {
        let worker = web_sys::Worker::new(WORKER_SCRIPT).map_err(|error| {
            format!(
                "the compute worker could not be started: {}",
                describe(&error)
            )
        })?;
        let inbox = Rc::new(RefCell::new(Inbox::default()));
        let on_message = {
            let inbox = Rc::clone(&inbox);
            let ctx = ctx.clone();
            Closure::<dyn FnMut(web_sys::MessageEvent)>::new(
                move |message: web_sys::MessageEvent| {
                    let data = message.data();
                    let mut inbox = inbox.borrow_mut();
                    if data.is_null() {
                        inbox.ready = true;
                    } else if let Some(text) = data.as_string() {
                        inbox.events.push(WorkerEvent::Crashed(text));
                    } else {
                        let bytes = js_sys::Uint8Array::new(&data).to_vec();
                        inbox.events.push(match Reply::decode(&bytes) {
                            Ok(reply) => WorkerEvent::Reply(reply),
                            Err(error) => WorkerEvent::Crashed(error.to_string()),
                        });
                    }
                    ctx.request_repaint();
                },
            )
        };
        let on_error = {
            let inbox = Rc::clone(&inbox);
            let ctx = ctx.clone();
            Closure::<dyn FnMut(web_sys::ErrorEvent)>::new(move |error: web_sys::ErrorEvent| {
                // The default would log the error again as uncaught.
                error.prevent_default();
                let message = error.message();
                let reason = if message.is_empty() {
                    "the worker's code failed to load or run".to_owned()
                } else {
                    message
                };
                inbox.borrow_mut().events.push(WorkerEvent::Crashed(reason));
                ctx.request_repaint();
            })
        };
        worker.set_onmessage(Some(on_message.as_ref().unchecked_ref()));
        worker.set_onerror(Some(on_error.as_ref().unchecked_ref()));
        Ok(Self {
            worker,
            inbox,
            _on_message: on_message,
            _on_error: on_error,
        })
    }

    /// Posts `bytes`, transferring their buffer.
    fn post(&self, bytes: &[u8]) -> Result<(), String> {
        let array = js_sys::Uint8Array::from(bytes);
        let transfer = js_sys::Array::of1(&array.buffer());
        self.worker
            .post_message_with_transfer(&array, &transfer)
            .map_err(|error| {
                format!(
                    "a request could not be sent to the worker: {}",
                    describe(&error)
                )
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
