//! The results cache between the controls and the views.
//!
//! The views never call the solver: they read [`Analysis`] values that the [`Engine`] computed
//! once per distinct [`Params`]. Dragging a slider back to a value seen a moment ago, pinning a
//! run or sweeping a parameter whose values include the current one costs no recompute.

use crate::analysis::recompute::{Analysis, AnalysisError, Analyzer, Clock};
use crate::Params;
use std::collections::VecDeque;
use std::sync::Arc;

/// The result of one full recompute; errors are cached too, so that an invalid parameter set is
/// not re-validated every frame.
pub type Outcome = Result<Arc<Analysis>, AnalysisError>;

/// How many results the cache keeps: the current run, four sweep values and a few recent slider
/// positions.
const CAPACITY: usize = 12;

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

/// Runs full recomputes on demand and remembers the most recent ones, keyed by their parameters.
#[derive(Debug, Default)]
pub struct Engine {
    analyzer: Analyzer,
    /// Most recently used first.
    entries: VecDeque<(Params, Outcome)>,
    /// Wall time of each recompute since the last [`Engine::begin_frame`], ms.
    frame_recompute_ms: Vec<f64>,
}

impl Engine {
    /// The cached result for `params`, if any (and marks it as recently used).
    pub fn cached(&mut self, params: &Params) -> Option<Outcome> {
        let index = self.entries.iter().position(|(key, _)| key == params)?;
        let entry = self.entries.remove(index)?;
        let outcome = entry.1.clone();
        self.entries.push_front(entry);
        Some(outcome)
    }

    /// The result for `params`, computed now if it is not cached.
    pub fn get_or_compute(&mut self, params: &Params) -> Outcome {
        if let Some(outcome) = self.cached(params) {
            return outcome;
        }
        let clock = AppClock;
        let start = clock.now_ms();
        let outcome = self
            .analyzer
            .analyze_with_clock(params, &clock)
            .map(Arc::new);
        self.frame_recompute_ms.push(clock.now_ms() - start);
        self.entries.push_front((*params, outcome.clone()));
        self.entries.truncate(CAPACITY);
        outcome
    }

    /// Starts a new frame's bookkeeping of recompute times.
    pub fn begin_frame(&mut self) {
        self.frame_recompute_ms.clear();
    }

    /// The wall time of each recompute in this frame, ms.
    pub fn frame_recompute_ms(&self) -> &[f64] {
        &self.frame_recompute_ms
    }
}
