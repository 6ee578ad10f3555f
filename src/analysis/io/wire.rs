//! The messages between a user interface and a compute worker that runs the full recompute
//! for it (a Web Worker in the browser, a thread natively): a [`Request`] for one parameter
//! set, a [`Reply`] with its [`Analysis`] or why there is none, both in postcard's compact
//! binary format so that a reply crosses to the page as one transferred byte buffer.
//!
//! [`serve`] is the worker's whole job, the same on every target, so that a result computed
//! in the worker is bit for bit the one computed in place.

use crate::analysis::explore::{GridChunk, GridJob};
use crate::analysis::recompute::{Analysis, Analyzer, Clock};
use crate::Params;

/// What the worker is asked to do.
// One per request: the size of the unboxed parameters costs nothing.
#[allow(clippy::large_enum_variant)]
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub enum Task {
    /// The full recompute for these parameters (checked in the worker, like everywhere else).
    Analyze(Params),
    /// The points `start..end` of a map or a design grid.
    Grid {
        /// The map or grid.
        job: GridJob,
        /// The first point.
        start: usize,
        /// One past the last point.
        end: usize,
    },
    /// Panic on purpose: the developer's check that a crashed worker is reported and replaced.
    Panic,
}

/// One request; `id` comes back in the reply, so that the sender can match it.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Request {
    /// The sender's number for this request.
    pub id: u64,
    /// What to do.
    pub task: Task,
}

/// The answer to one request.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Reply {
    /// The request's `id`.
    pub id: u64,
    /// What was computed.
    pub body: ReplyBody,
    /// Wall time of the computation in the worker, ms.
    pub compute_ms: f64,
}

/// What a reply carries.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub enum ReplyBody {
    /// A full recompute.
    Analysis {
        /// The parameters it was for (`None` when the request could not be read).
        params: Option<Params>,
        /// The analysis, or the message of why it failed.
        outcome: Result<Box<Analysis>, String>,
    },
    /// Points of a map or a design grid.
    Grid {
        /// The map or grid.
        job: GridJob,
        /// The first point.
        start: usize,
        /// The points' values and why some have none.
        chunk: GridChunk,
    },
}

impl Reply {
    /// The reply to a request that could not be read.
    pub fn unreadable(id: u64, message: String) -> Self {
        Self {
            id,
            body: ReplyBody::Analysis {
                params: None,
                outcome: Err(message),
            },
            compute_ms: 0.0,
        }
    }
}

/// What arrives from a compute worker.
// One per request: the size of the unboxed reply costs nothing.
#[allow(clippy::large_enum_variant)]
#[derive(Clone, Debug, PartialEq)]
pub enum WorkerEvent {
    /// The reply to a request.
    Reply(Reply),
    /// The worker stopped (it panicked, or its code failed to load): the request it was
    /// working on, if any, has no reply.
    Crashed {
        /// Why it stopped.
        reason: String,
        /// The `id` of the request it was working on.
        request_id: Option<u64>,
    },
}

/// Why a message could not be read or written.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error("a compute message could not be {action}: {reason}")]
pub struct WireError {
    /// "encoded" or "decoded".
    action: &'static str,
    reason: String,
}

impl Request {
    /// The request in bytes.
    pub fn encode(&self) -> Result<Vec<u8>, WireError> {
        encode(self)
    }

    /// A request from bytes.
    pub fn decode(bytes: &[u8]) -> Result<Self, WireError> {
        decode(bytes)
    }
}

impl Reply {
    /// The reply in bytes.
    pub fn encode(&self) -> Result<Vec<u8>, WireError> {
        encode(self)
    }

    /// A reply from bytes.
    pub fn decode(bytes: &[u8]) -> Result<Self, WireError> {
        decode(bytes)
    }
}

fn encode<T: serde::Serialize>(value: &T) -> Result<Vec<u8>, WireError> {
    postcard::to_allocvec(value).map_err(|error| WireError {
        action: "encoded",
        reason: error.to_string(),
    })
}

fn decode<T: serde::de::DeserializeOwned>(bytes: &[u8]) -> Result<T, WireError> {
    postcard::from_bytes(bytes).map_err(|error| WireError {
        action: "decoded",
        reason: error.to_string(),
    })
}

/// Carries out `request` with `analyzer` (which keeps its FFT plans between requests), timed
/// with `clock`.
///
/// # Panics
/// On [`Task::Panic`], by design.
pub fn serve(analyzer: &mut Analyzer, request: &Request, clock: &dyn Clock) -> Reply {
    let start_ms = clock.now_ms();
    let body = match &request.task {
        Task::Analyze(params) => {
            let outcome = analyzer
                .analyze_with_clock(params, clock)
                .map(Box::new)
                .map_err(|error| error.to_string());
            ReplyBody::Analysis {
                params: Some(*params),
                outcome,
            }
        }
        Task::Grid { job, start, end } => ReplyBody::Grid {
            job: job.clone(),
            start: *start,
            chunk: job.evaluate(*start, *end),
        },
        Task::Panic => panic!("the compute worker was asked to panic (a developer's check)"),
    };
    Reply {
        id: request.id,
        body,
        compute_ms: clock.now_ms() - start_ms,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::analysis::recompute::SystemClock;
    use crate::model::params::RoadProfile;

    #[test]
    fn a_reply_survives_the_round_trip_bit_for_bit() {
        for road_profile in [RoadProfile::Sine, RoadProfile::Random, RoadProfile::Bump] {
            let params = Params {
                road_profile,
                t_end_s: 2.0,
                ..Params::default()
            };
            let request = Request {
                id: 7,
                task: Task::Analyze(params),
            };
            let request = Request::decode(&request.encode().unwrap()).unwrap();
            let reply = serve(&mut Analyzer::new(), &request, &SystemClock);
            let decoded = Reply::decode(&reply.encode().unwrap()).unwrap();
            assert_eq!(decoded.id, 7);
            // `PartialEq` on every f64 of the analysis: the same bits, or NaN somewhere.
            assert_eq!(decoded, reply, "{road_profile:?}");
        }
    }

    #[test]
    fn a_failed_recompute_is_a_message() {
        let request = Request {
            id: 1,
            task: Task::Analyze(Params {
                alpha: 3.0,
                ..Params::default()
            }),
        };
        let reply = serve(&mut Analyzer::new(), &request, &SystemClock);
        let ReplyBody::Analysis { outcome, .. } = reply.body else {
            panic!("an analysis was asked for");
        };
        let message = outcome.unwrap_err();
        assert!(
            message.contains("α") || message.contains("alpha"),
            "{message}"
        );
    }

    #[test]
    fn bad_bytes_are_an_error_not_a_panic() {
        let error = Reply::decode(&[0xff, 0x01]).unwrap_err();
        assert!(error.to_string().contains("decoded"), "{error}");
    }
}
