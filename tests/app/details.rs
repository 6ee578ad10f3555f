//! What a teacher notices in a class's second half hour: the sweep's value fields two to a
//! row, the same text and layout at every pixel ratio, a status line that keeps its height,
//! and the map's legend, words and notes.

use egui_kittest::kittest::{by, NodeT as _, Queryable as _};
use egui_kittest::Harness;
use fracride::app::FracrideApp;

/// The app at 1280×800 with `pixels_per_point`, the animation paused at t = 1 s.
fn laptop_at_ratio(pixels_per_point: f32) -> Harness<'static, FracrideApp> {
    let mut harness = Harness::builder()
        .with_size(egui::vec2(1280.0, 800.0))
        .with_pixels_per_point(pixels_per_point)
        .with_max_steps(40)
        .build_ui_state(
            |ui, app: &mut FracrideApp| app.ui(ui),
            FracrideApp::default(),
        );
    harness.run();
    harness.state_mut().set_time_cursor_s(1.0);
    harness.run();
    harness
}

/// The top of the first node labelled `label`, points.
fn top_of(harness: &Harness<'static, FracrideApp>, label: &str) -> f32 {
    harness
        .query_all_by_label(label)
        .next()
        .unwrap_or_else(|| panic!("no {label:?}"))
        .rect()
        .top()
}

#[test]
fn the_sweeps_four_values_take_two_rows_of_two_even_in_km_per_h() {
    let mut harness = crate::laptop_app(40);
    harness
        .state_mut()
        .apply_link("sweep=speed-kmh:40,70,100,130");
    harness.run();
    let tops: Vec<f32> = (1..=4)
        .map(|i| top_of(&harness, &format!("Value {i}")))
        .collect();
    assert_eq!(tops[0], tops[1], "{tops:?}");
    assert_eq!(tops[2], tops[3], "{tops:?}");
    assert!(tops[2] > tops[0], "{tops:?}");
    // Each field wide enough for its number beside the unit (a grid's cells had kept the
    // width of the frame before and hidden the numbers).
    harness.run();
    for (i, shown) in ["40", "70", "100", "130"].into_iter().enumerate() {
        let label = format!("Value {}", i + 1);
        let field = harness
            .query_all(by().label(&label).predicate(|node| node.value().is_some()))
            .next()
            .unwrap_or_else(|| panic!("no field {label}"));
        assert_eq!(field.value().as_deref(), Some(shown));
        assert!(field.rect().width() >= 90.0, "{label}: {:?}", field.rect());
    }
}

#[test]
fn every_text_and_its_place_are_the_same_at_pixel_ratio_1_and_2() {
    let layout = |pixels_per_point| {
        let harness = laptop_at_ratio(pixels_per_point);
        let nodes: Vec<(String, Option<String>, egui::Rect)> = harness
            .query_all(by().predicate(|node| node.label().is_some() || node.value().is_some()))
            .map(|node| {
                let label = node.accesskit_node().label().unwrap_or_default();
                (label, node.value(), node.rect())
            })
            .collect();
        nodes
    };
    let (single, double) = (layout(1.0), layout(2.0));
    assert_eq!(single.len(), double.len());
    let mut worst = (0.0f32, String::new());
    for ((label, value, rect), (label_2, value_2, rect_2)) in single.iter().zip(&double) {
        // The status line's timings, and so its width, are measured anew by each run.
        if value
            .as_deref()
            .unwrap_or_default()
            .starts_with("recompute ")
        {
            continue;
        }
        assert_eq!((label, value), (label_2, value_2));
        // Across: text rows' heights are rounded to device pixels, so a drift down the page
        // of up to a pixel per few rows is egui's; a field that lost a decimal moved what
        // follows it sideways.
        let moved = (rect.min.x - rect_2.min.x)
            .abs()
            .max((rect.max.x - rect_2.max.x).abs());
        if moved > worst.0 {
            worst = (
                moved,
                format!("{label:?} {value:?}: {rect:?} at ratio 1, {rect_2:?} at 2"),
            );
        }
    }
    assert!(worst.0 <= 0.5, "{worst:?}");
}

#[test]
fn a_second_status_line_moves_nothing_above_it() {
    let mut harness = laptop_at_ratio(1.0);
    let car = |harness: &Harness<'static, FracrideApp>| {
        fracride::app::drawn_plots(&harness.ctx)
            .into_iter()
            .find(|plot| plot.name == "car view")
            .expect("the car is drawn")
            .rect
    };
    let before = car(&harness);
    // Five samples per excitation period: a warning beside the default's lift-off note.
    harness.state_mut().apply_link("dt=0.05");
    harness.run();
    harness.state_mut().set_time_cursor_s(1.0);
    harness.run();
    assert!(harness
        .query_all_by_label_contains("samples per")
        .next()
        .is_some());
    assert_eq!(car(&harness), before);
}

#[test]
fn on_a_phone_the_status_summary_keeps_one_row_and_holds_its_whole_text() {
    let harness = crate::app_in_window(egui::vec2(390.0, 844.0), 40);
    let summary = harness
        .query_all(by().predicate(|node| {
            node.value()
                .is_some_and(|value| value.starts_with("recompute "))
        }))
        .next()
        .expect("the status summary");
    let text = summary.value().unwrap_or_default();
    // Cut with "…" on the screen, whole on hover and for a screen reader.
    assert!(text.contains("4001 samples · road: sinusoid"), "{text}");
    assert!(summary.rect().height() <= 24.0, "{:?}", summary.rect());
    assert!(summary.rect().right() <= 390.0, "{:?}", summary.rect());
}
