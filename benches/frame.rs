//! One frame of the app's own drawing, without the solver: the time view with the four-value α
//! sweep that `#bench` drags through, at 1280×800 and on a phone's 390×844 (egui_kittest, no
//! GPU). Every result is computed before the measurement, so this is the layout and the plots'
//! curves that each frame builds; tessellating and painting them, which the browser's
//! `frame_ms` includes, are not in it.
//!
//! `cargo bench --bench frame`.

use criterion::{criterion_group, criterion_main, Criterion};
use egui_kittest::Harness;
use fracride::app::{FracrideApp, View};

fn frame(c: &mut Criterion) {
    for (width, height, name) in [
        (1280.0, 800.0, "time view frame, α sweep of four, 1280×800"),
        (390.0, 844.0, "time view frame, α sweep of four, 390×844"),
    ] {
        let mut app = FracrideApp::default();
        app.apply_link("view=time&sweep=alpha:0.3,0.5,0.7,1");
        let mut harness = Harness::builder()
            .with_size(egui::vec2(width, height))
            .with_max_steps(40)
            .build_ui_state(|ui, app: &mut FracrideApp| app.ui(ui), app);
        harness.run();
        assert_eq!(harness.state().view(), View::Time);
        assert_eq!(harness.state().sweep_curve_count(), 4, "the sweep computed");
        c.bench_function(name, |b| b.iter(|| harness.step()));
    }
}

criterion_group!(benches, frame);
criterion_main!(benches);
