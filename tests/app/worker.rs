//! The app with its recomputes in the compute worker (a thread natively, as the app runs):
//! the results equal those computed in place, bit for bit, a pinned run arrives later and is
//! drawn, and a worker that panics is reported and replaced while the app goes on.

use egui_kittest::kittest::Queryable as _;
use egui_kittest::Harness;
use fracride::analysis::recompute::Analyzer;
use fracride::app::{ComputeMode, FracrideApp, StartOptions};
use std::time::{Duration, Instant};

/// The app computing in its worker, opened on `link`.
fn harness(link: &str) -> Harness<'static, FracrideApp> {
    let app = FracrideApp::new(StartOptions {
        link: Some(link.to_owned()),
        compute: ComputeMode::Worker,
        ..StartOptions::default()
    });
    Harness::builder()
        .with_size(egui::vec2(1400.0, 900.0))
        .build_ui_state(|ui, app: &mut FracrideApp| app.ui(ui), app)
}

/// Steps the harness until `done` holds, waiting for the worker between frames; at most 60 s
/// (a debug build's recompute takes well under a second).
fn run_until(harness: &mut Harness<'static, FracrideApp>, done: impl Fn(&FracrideApp) -> bool) {
    let start = Instant::now();
    while !done(harness.state()) {
        assert!(
            start.elapsed() < Duration::from_secs(60),
            "the worker's results did not arrive"
        );
        harness.step();
        std::thread::sleep(Duration::from_millis(5));
    }
    harness.step();
}

#[test]
fn the_worker_computes_what_the_frame_would() {
    let mut harness = harness("alpha=0.7&pin=alpha:0.4");
    run_until(&mut harness, |app| {
        app.settled() && app.analysis().is_some() && app.drawn_run_names().len() == 2
    });
    let app = harness.state();
    let analysis = app.analysis().expect("a result");
    assert!((analysis.params.alpha - 0.7).abs() < 1e-12);
    let in_place = Analyzer::new()
        .analyze(&analysis.params)
        .expect("the same parameters compute in place");
    // Every channel, spectrum, FRF entry and figure, bit for bit (the timings aside).
    let mut worker = analysis.clone();
    worker.timings = in_place.timings;
    assert_eq!(worker, in_place);
    let mut drawn = app.drawn_run_names();
    drawn.sort();
    assert_eq!(drawn, ["current", "pinned"]);
    assert_eq!(app.pinned_params().map(|params| params.alpha), Some(0.4));
}

#[test]
fn a_worker_that_panics_is_reported_and_replaced() {
    let mut harness = harness("dev&crash-worker&alpha=0.8");
    run_until(&mut harness, |app| {
        app.settled()
            && app
                .analysis()
                .is_some_and(|analysis| analysis.params.alpha == 0.8)
    });
    assert!(harness
        .query_by_label_contains("The compute worker stopped and was restarted")
        .is_some());
}
