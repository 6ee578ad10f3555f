//! The native compute worker: a thread that serves the engine's requests (see
//! [`crate::analysis::wire`]) and wakes the UI when a reply is ready. A panic in a recompute is
//! caught and reported as a crash; the thread then goes on with a fresh analyzer.

use crate::analysis::recompute::{Analyzer, SystemClock};
use crate::analysis::wire::{serve, Reply, Request, WorkerEvent};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::sync::mpsc::{channel, Receiver, Sender};

/// The thread and the channels to it.
pub struct ComputeWorker {
    requests: Sender<Vec<u8>>,
    events: Receiver<WorkerEvent>,
    /// Set when a request could not be sent: the thread is gone.
    gone: bool,
    ctx: egui::Context,
}

impl ComputeWorker {
    /// Starts the thread; `ctx` is repainted whenever a reply is ready. Fails where the
    /// system refuses a thread.
    pub fn start(ctx: &egui::Context) -> Result<Self, String> {
        let (requests, inbox) = channel::<Vec<u8>>();
        let (outbox, events) = channel();
        let wake = ctx.clone();
        std::thread::Builder::new()
            .name("fracride compute".to_owned())
            .spawn(move || serve_requests(&inbox, &outbox, &wake))
            .map_err(|error| format!("the compute thread could not be started: {error}"))?;
        Ok(Self {
            requests,
            events,
            gone: false,
            ctx: ctx.clone(),
        })
    }

    /// Sends one encoded request. If the thread is gone, its absence is reported as a crash
    /// (and [`ComputeWorker::restart`] starts a new one).
    pub fn send(&mut self, request: Vec<u8>) {
        if self.requests.send(request).is_err() {
            self.gone = true;
            self.ctx.request_repaint();
        }
    }

    /// What has arrived since the last call.
    pub fn take_events(&mut self) -> Vec<WorkerEvent> {
        let mut events: Vec<WorkerEvent> = self.events.try_iter().collect();
        if std::mem::take(&mut self.gone) {
            events.push(WorkerEvent::Crashed(
                "the compute thread is gone".to_owned(),
            ));
        }
        events
    }

    /// A new thread in place of the old one (which ends once it sees its channel closed).
    pub fn restart(&mut self) -> Result<(), String> {
        *self = Self::start(&self.ctx)?;
        Ok(())
    }
}

fn serve_requests(inbox: &Receiver<Vec<u8>>, outbox: &Sender<WorkerEvent>, wake: &egui::Context) {
    let mut analyzer = Analyzer::new();
    for bytes in inbox {
        let event = match Request::decode(&bytes) {
            Ok(request) => {
                match catch_unwind(AssertUnwindSafe(|| {
                    serve(&mut analyzer, &request, &SystemClock)
                })) {
                    Ok(reply) => WorkerEvent::Reply(reply),
                    Err(payload) => {
                        analyzer = Analyzer::new();
                        WorkerEvent::Crashed(panic_message(payload.as_ref()))
                    }
                }
            }
            Err(error) => WorkerEvent::Reply(Reply {
                id: 0,
                params: None,
                outcome: Err(error.to_string()),
                compute_ms: 0.0,
            }),
        };
        if outbox.send(event).is_err() {
            return;
        }
        wake.request_repaint();
    }
}

/// The text of a panic's payload (a `&str` or a `String`, as `panic!` makes them).
fn panic_message(payload: &(dyn std::any::Any + Send)) -> String {
    payload
        .downcast_ref::<&str>()
        .map(|text| (*text).to_owned())
        .or_else(|| payload.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "a panic without a message".to_owned())
}
