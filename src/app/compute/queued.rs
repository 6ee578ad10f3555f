//! A request waiting for the compute worker, as the engine hands it over.

/// One encoded request, with whether it may be sent while others are in flight.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Queued {
    /// The request's id.
    pub id: u64,
    /// The request, encoded.
    pub bytes: Vec<u8>,
    /// Whether it may go to the worker while other such requests are being served (the chunks
    /// of a map or a grid, which are all wanted); a recompute goes alone, so that the newest
    /// parameters never wait behind stale ones.
    pub overlaps: bool,
}
