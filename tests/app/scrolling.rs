//! Scrolling the views: the mouse wheel over a plot scrolls the view it is in and leaves the
//! plot's axes where they were, and the rows scrolled out of sight come back whole.

use fracride::app::{drawn_plots, DrawnPlot};

fn plot_named(
    harness: &egui_kittest::Harness<'_, fracride::app::FracrideApp>,
    name: &str,
) -> DrawnPlot {
    drawn_plots(&harness.ctx)
        .into_iter()
        .find(|plot| plot.name == name)
        .unwrap_or_else(|| panic!("no plot {name:?}"))
}

/// One notch of a mouse wheel, down the page.
fn wheel_down() -> egui::Event {
    egui::Event::MouseWheel {
        unit: egui::MouseWheelUnit::Point,
        delta: egui::vec2(0.0, -60.0),
        phase: egui::TouchPhase::Move,
        source: egui::MouseWheelSource::Wheel,
        modifiers: egui::Modifiers::NONE,
    }
}

#[test]
fn the_wheel_over_a_time_plot_scrolls_the_view_and_leaves_the_plot_alone() {
    let mut harness = super::laptop_app(40);
    let name = "time θ transient";
    let before = plot_named(&harness, name);
    harness.hover_at(before.rect.center());
    for _ in 0..6 {
        harness.event(wheel_down());
        harness.step();
    }
    harness.run();
    let after = plot_named(&harness, name);
    assert!(
        after.rect.top() < before.rect.top() - 100.0,
        "the view did not scroll: {:?} then {:?}",
        before.rect,
        after.rect
    );
    // Panned by the wheel, the plot would have left its automatic bounds for shifted ones.
    assert_eq!(after.y_ticks, before.y_ticks, "the plot's y axis moved");
    assert_eq!(after.x_ticks, before.x_ticks, "the plot's x axis moved");
    // The last row, out of sight at first, is drawn once scrolled to.
    let last = plot_named(&harness, "time z2 transient");
    assert!(last.rect.bottom() <= 900.0, "{:?}", last.rect);
}
