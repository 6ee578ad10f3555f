//! `recompute` for Node: the full recompute of the app's compute worker, exported to
//! JavaScript, which times it (see `scripts/wasm-bench.sh`).

use fracride::analysis::recompute::{Analyzer, ALPHA_SWEEP_RUNS};
use fracride::Params;
use wasm_bindgen::prelude::wasm_bindgen;

/// Runs `runs` full recomputes of the default parameters, or with `sweep` through the app's
/// α sweep ([`ALPHA_SWEEP_RUNS`] in turn), on one analyzer; returns the last one's worst
/// relative error estimate, so that the work cannot be optimised away.
#[wasm_bindgen]
pub fn recompute(runs: u32, sweep: bool) -> f64 {
    let mut analyzer = Analyzer::new();
    let mut worst = 0.0;
    for run in 0..runs as usize {
        let alpha = if sweep {
            ALPHA_SWEEP_RUNS[run % ALPHA_SWEEP_RUNS.len()]
        } else {
            0.5
        };
        let params = Params {
            alpha,
            ..Params::default()
        };
        worst = analyzer.analyze(&params).map_or(f64::NAN, |analysis| {
            analysis.response.worst_relative_error()
        });
    }
    worst
}
