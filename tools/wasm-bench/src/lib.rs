//! `recompute` for Node: the full recompute of the app's compute worker, exported to
//! JavaScript, which times it (see `scripts/wasm-bench.sh`).

use fracride::analysis::recompute::{Analyzer, ALPHA_SWEEP_RUNS};
use fracride::Params;
use std::cell::RefCell;
use wasm_bindgen::prelude::wasm_bindgen;

thread_local! {
    /// One analyzer for every call, as the worker keeps one: its FFT plans and node tables
    /// are built in the warm-up call, not again in each timed batch.
    static ANALYZER: RefCell<Analyzer> = RefCell::new(Analyzer::new());
}

/// Runs `runs` full recomputes of the default parameters, or with `sweep` through the app's
/// α sweep ([`ALPHA_SWEEP_RUNS`] in turn); returns the last one's worst relative error
/// estimate, so that the work cannot be optimised away.
#[wasm_bindgen]
pub fn recompute(runs: u32, sweep: bool) -> f64 {
    ANALYZER.with_borrow_mut(|analyzer| {
        let mut worst = 0.0;
        for run in 0..runs as usize {
            let mut params = Params::default();
            if sweep {
                params.alpha = ALPHA_SWEEP_RUNS[run % ALPHA_SWEEP_RUNS.len()];
            }
            worst = analyzer.analyze(&params).map_or(f64::NAN, |analysis| {
                analysis.response.worst_relative_error()
            });
        }
        worst
    })
}
