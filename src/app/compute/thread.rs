//! The native compute worker: a thread that works through the engine's queue of requests (see
//! [`crate::analysis::io::wire`]), newest queue first, and wakes the UI when a reply is ready. A
//! panic in a recompute is caught and reported as a crash.

use crate::analysis::io::wire::{serve, Reply, Request, WorkerEvent};
use crate::analysis::recompute::{Analyzer, SystemClock};
use crate::app::compute::queued::Queued;
use std::collections::VecDeque;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::sync::mpsc::{channel, Receiver, Sender};
use std::sync::{Arc, Condvar, Mutex, PoisonError};

/// What the UI and the thread share.
#[derive(Default)]
struct Shared {
    /// Requests waiting, first to be served first.
    queue: VecDeque<Queued>,
    /// The request being served.
    in_flight: Option<u64>,
    /// Set when the UI lets the thread go.
    closed: bool,
}

type SharedQueue = Arc<(Mutex<Shared>, Condvar)>;

/// The thread and what it shares with the UI.
pub struct ComputeWorker {
    shared: SharedQueue,
    events: Receiver<WorkerEvent>,
    ctx: egui::Context,
}

impl ComputeWorker {
    /// Starts the thread; `ctx` is repainted whenever a reply is ready. Fails where the
    /// system refuses a thread.
    pub fn start(ctx: &egui::Context) -> Result<Self, String> {
        let shared = SharedQueue::default();
        let (outbox, events) = channel();
        let (served, wake) = (Arc::clone(&shared), ctx.clone());
        std::thread::Builder::new()
            .name("fracride compute".to_owned())
            .spawn(move || serve_queue(&served, &outbox, &wake))
            .map_err(|error| format!("the compute thread could not be started: {error}"))?;
        Ok(Self {
            shared,
            events,
            ctx: ctx.clone(),
        })
    }

    fn lock(&self) -> std::sync::MutexGuard<'_, Shared> {
        // A panic while the lock is held cannot leave `Shared` half-written.
        self.shared.0.lock().unwrap_or_else(PoisonError::into_inner)
    }

    /// Replaces the waiting requests (the one in flight runs on). The thread takes the next as
    /// soon as it is done with one, so it never overlaps requests.
    pub fn set_queue(&mut self, requests: Vec<Queued>) {
        self.lock().queue = requests.into();
        self.shared.1.notify_one();
    }

    /// The `id` of the request being served, if any.
    pub fn in_flight(&self) -> Vec<u64> {
        self.lock().in_flight.into_iter().collect()
    }

    /// Whether a request is being served or waits.
    pub fn busy(&self) -> bool {
        let shared = self.lock();
        shared.in_flight.is_some() || !shared.queue.is_empty()
    }

    /// What has arrived since the last call.
    pub fn take_events(&mut self) -> Vec<WorkerEvent> {
        self.events.try_iter().collect()
    }

    /// A new thread in place of the old one, which ends after its current request.
    pub fn restart(&mut self) -> Result<(), String> {
        self.lock().closed = true;
        self.shared.1.notify_one();
        *self = Self::start(&self.ctx)?;
        Ok(())
    }
}

impl Drop for ComputeWorker {
    fn drop(&mut self) {
        self.lock().closed = true;
        self.shared.1.notify_one();
    }
}

fn serve_queue(shared: &SharedQueue, outbox: &Sender<WorkerEvent>, wake: &egui::Context) {
    let (lock, ready) = &**shared;
    let mut analyzer = Analyzer::new();
    loop {
        let Queued { id, bytes, .. } = {
            let mut state = lock.lock().unwrap_or_else(PoisonError::into_inner);
            state.in_flight = None;
            loop {
                if state.closed {
                    return;
                }
                if let Some(next) = state.queue.pop_front() {
                    state.in_flight = Some(next.id);
                    break next;
                }
                state = ready.wait(state).unwrap_or_else(PoisonError::into_inner);
            }
        };
        let event = match Request::decode(&bytes) {
            Ok(request) => {
                match catch_unwind(AssertUnwindSafe(|| {
                    serve(&mut analyzer, &request, &SystemClock)
                })) {
                    Ok(reply) => WorkerEvent::Reply(reply),
                    Err(payload) => {
                        analyzer = Analyzer::new();
                        WorkerEvent::Crashed {
                            reason: panic_message(payload.as_ref()),
                            request_id: Some(id),
                        }
                    }
                }
            }
            Err(error) => WorkerEvent::Reply(Reply::unreadable(id, error.to_string())),
        };
        if outbox.send(event).is_err() {
            return;
        }
        wake.request_repaint();
    }
}

/// The text of a panic's payload (a `&str` or a `String`, as `panic!` makes them).
fn panic_message(payload: &(dyn std::any::Any + Send)) -> String {
    let text = payload
        .downcast_ref::<&str>()
        .map(|text| (*text).to_owned())
        .or_else(|| payload.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "a panic without a message".to_owned());
    format!("the compute thread panicked: {text}")
}
