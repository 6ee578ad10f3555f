//! The app's integration tests, headless (egui_kittest without a GPU), one test crate so that
//! it compiles and links once: `kittest` drives the controls and views, `typed_values` its fields, `teaching` the shared
//! cursor, presets and guided experiments, `links` the URL state, `equivalent` the viscous
//! comparison, `details` the sweep's fields, the pixel ratio and the status line's height,
//! `explore` the map and the trade-off, `fit` the Fit panel, `fonts` the font
//! subsets' coverage, `scrolling` the views' scrolling, `study_start` a study without what
//! came before, `undamped` a car without damping in words, `worker` the recomputes off the UI
//! thread, `every_view` each view's plots and captions, `link_fuzz` and `link_round_trip`
//! the URL state as untrusted input and its round trip.

#![cfg(feature = "app")]

mod details;
mod equivalent;
mod every_view;
mod explore;
mod fit;
mod fonts;
mod kittest;
mod link_fuzz;
mod link_round_trip;
mod links;
mod payload;
mod scrolling;
mod study_start;
mod teaching;
mod typed_values;
mod undamped;
mod worker;

/// The app in a window of `size` points, its first frames run, stepping at most `max_steps`
/// per `run` (a sweep, a map or a design grid computes over several frames).
fn app_in_window(
    size: egui::Vec2,
    max_steps: u64,
) -> egui_kittest::Harness<'static, fracride::app::FracrideApp> {
    let mut harness = egui_kittest::Harness::builder()
        .with_size(size)
        .with_max_steps(max_steps)
        .build_ui_state(
            |ui, app: &mut fracride::app::FracrideApp| app.ui(ui),
            fracride::app::FracrideApp::default(),
        );
    harness.run();
    harness
}

/// The app in a laptop-sized window (1400 × 900), as [`app_in_window`].
fn laptop_app(max_steps: u64) -> egui_kittest::Harness<'static, fracride::app::FracrideApp> {
    app_in_window(egui::vec2(1400.0, 900.0), max_steps)
}

/// The distinct non-empty texts among `labels`.
fn distinct_labels(labels: &[String]) -> Vec<String> {
    let mut distinct: Vec<String> = labels.iter().filter(|l| !l.is_empty()).cloned().collect();
    distinct.sort();
    distinct.dedup();
    distinct
}
