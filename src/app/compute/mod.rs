//! Where results come from: the results cache keyed by parameters (`engine`), the thread or
//! web worker that computes off the UI thread, the store of the worker's grid results (maps,
//! trade-offs, sweeps, loci), the results the views draw, and the in-app benchmark.

pub(crate) mod bench;
pub(crate) mod engine;
pub(crate) mod grid_store;
pub(crate) mod queued;
pub(crate) mod results;
#[cfg(not(target_arch = "wasm32"))]
pub(crate) mod thread;
#[cfg(target_arch = "wasm32")]
pub(crate) mod web_worker;
