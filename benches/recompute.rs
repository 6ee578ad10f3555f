//! The full default recompute (what the app does on every slider move) and its parts, the
//! full recompute while α changes and through the runs of an α sweep, and the full recompute
//! on the random road and over the bump.
//!
//! `cargo bench --bench recompute`; `fracride-cli bench` prints the same median as JSON.

use criterion::{criterion_group, criterion_main, Criterion};
use fracride::analysis::frequency::frf;
use fracride::analysis::recompute::{Analyzer, ALPHA_SWEEP_RUNS};
use fracride::analysis::response::ResponseSolver;
use fracride::{Params, RoadProfile};
use std::hint::black_box;

fn recompute(c: &mut Criterion) {
    let params = Params::default();
    let mut analyzer = Analyzer::new();
    c.bench_function("full default recompute", |b| {
        b.iter(|| analyzer.analyze(black_box(&params)).expect("valid"))
    });
    // α changes on every call, as while its slider moves: seven values in turn, more than the
    // analyzer keeps node tables for, so they are refilled each time.
    let orders =
        [0.5, 0.505, 0.51, 0.515, 0.52, 0.525, 0.53].map(|alpha| Params { alpha, ..params });
    let mut call = 0;
    c.bench_function("full recompute, α changing every call", |b| {
        b.iter(|| {
            call += 1;
            analyzer
                .analyze(black_box(&orders[call % orders.len()]))
                .expect("valid")
        })
    });
    // The app's α sweep while another slider moves: the current run and the four curves, one
    // after another, each with its own orders.
    let sweep = ALPHA_SWEEP_RUNS.map(|alpha| Params { alpha, ..params });
    c.bench_function(
        "full recompute, the five runs of an α sweep in turn",
        |b| {
            b.iter(|| {
                call += 1;
                analyzer
                    .analyze(black_box(&sweep[call % sweep.len()]))
                    .expect("valid")
            })
        },
    );
    let mut solver = ResponseSolver::new();
    let valid = params.validate().expect("the defaults are valid");
    c.bench_function(
        "time response (12 channels + 3 ISO-weighted, 0-20 s at 200 Hz)",
        |b| b.iter(|| solver.solve(black_box(&valid)).expect("valid")),
    );
    let grid = frf::log_grid(
        frf::DEFAULT_F_MIN_HZ,
        frf::DEFAULT_F_MAX_HZ,
        frf::DEFAULT_POINTS,
    )
    .expect("valid grid");
    c.bench_function("FRF at 2000 frequencies", |b| {
        b.iter(|| frf::frf(black_box(&valid), &grid))
    });
    for profile in [RoadProfile::Random, RoadProfile::Bump] {
        let params = Params {
            road_profile: profile,
            ..Params::default()
        };
        c.bench_function(&format!("full recompute, {} road", profile.key()), |b| {
            b.iter(|| analyzer.analyze(black_box(&params)).expect("valid"))
        });
    }
}

criterion_group!(benches, recompute);
criterion_main!(benches);
