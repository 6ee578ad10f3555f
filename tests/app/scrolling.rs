//! Scrolling the views: the mouse wheel over a plot scrolls the view it is in and leaves the
//! plot's axes where they were, and the rows scrolled out of sight come back whole.

use egui_kittest::kittest::Queryable as _;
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

/// The screens a class brings: a laptop, a tablet upright, a phone upright, points.
const SCREENS: [(f32, f32); 3] = [(1280.0, 800.0), (768.0, 1024.0), (390.0, 844.0)];

/// Whether `plot`, with its x axis' labels and title, lies whole inside the area it could be
/// seen in, and that area on the screen.
fn seen_whole(plot: &DrawnPlot, screen: egui::Vec2) -> bool {
    let clip = plot.clip;
    let inside_clip = plot.rect.top() >= clip.top() - 0.5 && plot.bottom <= clip.bottom() + 0.5;
    inside_clip && clip.bottom() <= screen.y + 0.5 && clip.top() >= -0.5
}

#[test]
fn every_plot_and_every_table_row_of_every_view_can_be_scrolled_into_sight() {
    let mut seen_anywhere: Vec<String> = Vec::new();
    for (width, height) in SCREENS {
        let screen = egui::vec2(width, height);
        let mut harness = crate::app_in_window(screen, 40);
        for view in fracride::app::View::ALL {
            harness.state_mut().set_view(view);
            // The root locus, the load sweep and the benchmark arrive over a few frames.
            harness.run_steps(6);
            // Each view keeps its own scroll offset: a view seen before starts where it was
            // left, at its top.
            if let Some(first) = drawn_plots(&harness.ctx).first() {
                harness.hover_at(first.clip.center());
                harness.event(wheel_notch(20_000.0));
                harness.run_steps(4);
            }
            let mut unseen: Vec<String> = Vec::new();
            let mut where_unseen: Vec<String> = Vec::new();
            let mut seen: Vec<String> = Vec::new();
            let mut last_rects = Vec::new();
            for _ in 0..300 {
                let plots = drawn_plots(&harness.ctx);
                assert!(!plots.is_empty(), "{view:?} at {screen:?} drew nothing");
                for plot in &plots {
                    if seen_whole(plot, screen) {
                        if !seen.contains(&plot.name) {
                            seen.push(plot.name.clone());
                        }
                    } else if !unseen.contains(&plot.name) {
                        unseen.push(plot.name.clone());
                        where_unseen.push(format!(
                            "{} in {:?} to {} clipped to {:?}",
                            plot.name, plot.rect, plot.bottom, plot.clip
                        ));
                    }
                }
                let rects: Vec<egui::Rect> = plots.iter().map(|plot| plot.rect).collect();
                if rects == last_rects {
                    break;
                }
                last_rects = rects;
                // The wheel where the view is: in the middle of the last thing it drew.
                let last = plots.last().expect("drawn");
                harness.hover_at(last.clip.center());
                // A short notch: on a phone a plot is whole in sight over a few dozen points
                // of scrolling only.
                harness.event(wheel_notch(-20.0));
                harness.run_steps(2);
            }
            unseen.retain(|name| !seen.contains(name));
            seen_anywhere.extend(seen);
            assert!(
                unseen.is_empty(),
                "{view:?} at {width}×{height}: never seen whole, even scrolled: {unseen:?} ({where_unseen:?})"
            );
        }
    }
    // What had been cut off: the Paper a_v plot's time axis, the Modes view's last row.
    for name in ["comfort a_v", "table modes shapes", "table loads table"] {
        assert!(seen_anywhere.iter().any(|seen| seen == name), "{name}");
    }
}

/// One notch of a mouse wheel, `points` up the page (negative: down).
fn wheel_notch(points: f32) -> egui::Event {
    egui::Event::MouseWheel {
        unit: egui::MouseWheelUnit::Point,
        delta: egui::vec2(0.0, points),
        phase: egui::TouchPhase::Move,
        source: egui::MouseWheelSource::Wheel,
        modifiers: egui::Modifiers::NONE,
    }
}

/// A finger at `pos` in `phase`, with the pointer events a browser sends along with it.
fn finger(
    harness: &mut egui_kittest::Harness<'_, fracride::app::FracrideApp>,
    phase: egui::TouchPhase,
    pos: egui::Pos2,
) {
    harness.event(egui::Event::Touch {
        device_id: egui::TouchDeviceId(0),
        id: egui::TouchId(0),
        phase,
        pos,
        force: None,
    });
    let button = |pressed| egui::Event::PointerButton {
        pos,
        button: egui::PointerButton::Primary,
        pressed,
        modifiers: egui::Modifiers::NONE,
    };
    match phase {
        egui::TouchPhase::Start => {
            harness.event(egui::Event::PointerMoved(pos));
            harness.event(button(true));
        }
        egui::TouchPhase::Move => harness.event(egui::Event::PointerMoved(pos)),
        egui::TouchPhase::End | egui::TouchPhase::Cancel => {
            harness.event(button(false));
            harness.event(egui::Event::PointerGone);
        }
    }
    harness.step();
}

/// A finger pressed at `from` and dragged to `to` in steps, then lifted.
fn swipe(
    harness: &mut egui_kittest::Harness<'_, fracride::app::FracrideApp>,
    from: egui::Pos2,
    to: egui::Pos2,
) {
    finger(harness, egui::TouchPhase::Start, from);
    for step in 1..=12 {
        finger(
            harness,
            egui::TouchPhase::Move,
            from + (to - from) * (step as f32 / 12.0),
        );
    }
    finger(harness, egui::TouchPhase::End, to);
}

#[test]
fn on_a_touch_screen_a_vertical_swipe_over_a_time_plot_scrolls_and_a_sideways_drag_moves_the_cursor(
) {
    let mut harness = crate::app_in_window(egui::vec2(768.0, 1024.0), 40);
    // The Loads view is taller than a tablet's screen.
    harness.state_mut().set_view(fracride::app::View::Loads);
    harness.run();
    harness.get_by_label("Play").click();
    // Playing, the app repaints every frame: steps, not a run to rest.
    harness.run_steps(2);
    assert!(harness.state().playing());
    let name = "loads travel1";
    let before = plot_named(&harness, name);
    let start = before.rect.center();
    swipe(&mut harness, start, start - egui::vec2(0.0, 200.0));
    harness.run_steps(2);
    let after = plot_named(&harness, name);
    assert!(
        after.rect.top() < before.rect.top() - 150.0,
        "the view did not scroll: {:?} then {:?}",
        before.rect,
        after.rect
    );
    assert!(harness.state().playing(), "the swipe paused the car");
    // Sideways along the plot: the cursor follows the finger.
    harness.state_mut().set_time_cursor_s(0.0);
    harness.run();
    let plot = plot_named(&harness, name);
    let left = plot.rect.left_center() + egui::vec2(20.0, 0.0);
    swipe(&mut harness, left, left + egui::vec2(200.0, 0.0));
    harness.run();
    assert!(harness.state().time_cursor_s() > 0.1);
    assert!(!harness.state().playing());
}
