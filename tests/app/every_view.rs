//! Every view of `View::ALL`, in the laptop-sized window with a pinned run and the road overlay
//! on: each draws its own plots (by name, all of them), shows a text that only it shows, no
//! error, and labels three ticks on both axes of every plot. The modes of the Modes and
//! Hysteresis tabs switch between their two views.

use egui_kittest::kittest::{NodeT as _, Queryable as _};
use egui_kittest::Harness;
use fracride::app::{drawn_plots, FracrideApp, View};

/// The plots a view draws (besides the car view and its tables), in drawing order, and a text that only that
/// view shows. A match without a catch-all: a new view must say what it draws.
fn expected(view: View) -> (Vec<&'static str>, &'static str) {
    match view {
        View::Time => (
            vec![
                "time zc transient",
                "time zc long-term",
                "time θ transient",
                "time θ long-term",
                "time z1 transient",
                "time z1 long-term",
                "time z2 transient",
                "time z2 long-term",
            ],
            "body bounce zc · transient",
        ),
        View::Phase => (
            vec!["phase zc", "phase θ", "phase z1", "phase z2"],
            "zc' against zc",
        ),
        View::Spectra => (vec!["spectrum zc", "spectrum θ"], "amplitude spectrum"),
        View::Frf => (vec!["frf"], "Complex natural frequencies"),
        View::Comfort => (vec!["comfort a_v"], "current: max a_v"),
        View::Iso => (vec!["iso running", "iso weightings"], "current: total a_v"),
        View::Loads => (
            vec![
                "loads travel1",
                "loads travel2",
                "loads tire_load1",
                "loads tire_load2",
                "loads frf travel",
                "loads frf load",
            ],
            "front suspension travel zc1 − z1",
        ),
        View::Modes => (vec!["modes s-plane"], "Roots of det M(s) in the s-plane"),
        View::Payload => (
            vec![
                "payload plot 0",
                "payload plot 1",
                "payload plot 2",
                "payload plot 3",
                "single mass plot 0",
                "single mass plot 1",
            ],
            "the bounce ζ changes by",
        ),
        // The loop's plot is named after its id, quoted.
        View::Hysteresis => (vec!["\"hysteresis\""], "energy per cycle"),
        View::Validation => (
            vec!["validation x1", "validation x2", "validation x3"],
            "max |x − x_exact|",
        ),
        View::Map => (vec!["map"], "The x axis: its parameter"),
        View::Pareto => (vec!["pareto"], "Red: the front"),
        View::Fit => (vec!["fit K'", "fit K''"], "chosen by AIC"),
    }
}

/// Texts that say something went wrong (an analysis, a load sweep, a map or a fit refused),
/// in lower case. The solver's "error estimate" in the status line and a fit's "standard
/// error" are not.
const ERROR_WORDS: [&str; 8] = [
    "error",
    "failed",
    "not valid",
    "panic",
    "outside its valid range",
    "not finite",
    "no load sweep",
    "cannot",
];

fn texts(harness: &Harness<'static, FracrideApp>) -> Vec<String> {
    harness
        .root()
        .children_recursive()
        .filter_map(|node| {
            let node = node.accesskit_node();
            node.label().or(node.value())
        })
        .collect()
}

/// The app in a window tall enough for every view's whole content, so that each plot is drawn
/// without scrolling (`scrolling` checks that a laptop's window reaches them by scrolling).
fn tall_app() -> Harness<'static, FracrideApp> {
    crate::app_in_window(egui::vec2(1400.0, 3200.0), 40)
}

/// The app with a pinned run (the ghost) and the road input overlay.
fn harness_with_ghost_and_road() -> Harness<'static, FracrideApp> {
    let mut harness = tall_app();
    harness.get_by_label("Pin current run").click();
    harness.run();
    harness.get_by_label("Road input overlay").click();
    harness.run();
    harness
}

/// Shows `view` and steps a few frames (the modes and the loops repaint every frame, so
/// `run` would not settle).
fn show(harness: &mut Harness<'static, FracrideApp>, view: View) {
    harness.state_mut().set_view(view);
    harness.run_steps(6);
    assert_eq!(harness.state().view(), view);
}

#[test]
fn every_view_renders_its_plots_and_caption_without_an_error() {
    let mut harness = harness_with_ghost_and_road();
    assert_eq!(View::ALL.len(), 14);
    for view in View::ALL {
        show(&mut harness, view);
        let (plots, mark) = expected(view);
        let drawn: Vec<String> = drawn_plots(&harness.ctx)
            .into_iter()
            .map(|plot| plot.name)
            .filter(|name| name != "car view" && !name.starts_with(fracride::app::TABLE_PREFIX))
            .collect();
        assert_eq!(drawn, plots, "{view:?} draws these plots");
        // The views of the half car's runs show the car beside them (the modes and payload
        // views have their own drawings instead).
        if view.draws_runs() && !matches!(view, View::Modes | View::Payload) {
            assert!(
                drawn_plots(&harness.ctx)
                    .iter()
                    .any(|plot| plot.name == "car view"),
                "{view:?}: no car view"
            );
        }
        let texts = texts(&harness);
        assert!(
            texts.iter().any(|text| text.contains(mark)),
            "{view:?} shows no {mark:?}"
        );
        for word in ERROR_WORDS {
            let found: Vec<&String> = texts
                .iter()
                .filter(|text| {
                    text.to_lowercase()
                        .replace("error estimate", "")
                        .replace("standard error", "")
                        .contains(word)
                })
                .collect();
            assert!(found.is_empty(), "{view:?} shows {found:?}");
        }
        assert_eq!(harness.state().refused_message(), None, "{view:?}");
    }
}

#[test]
fn every_plot_of_every_view_labels_three_ticks_on_both_axes() {
    let mut harness = tall_app();
    for view in View::ALL {
        show(&mut harness, view);
        let plots: Vec<_> = drawn_plots(&harness.ctx)
            .into_iter()
            .filter(|plot| {
                plot.name != "car view" && !plot.name.starts_with(fracride::app::TABLE_PREFIX)
            })
            .collect();
        assert_eq!(
            plots.len(),
            expected(view).0.len(),
            "{view:?} draws {:?}",
            plots.iter().map(|plot| &plot.name).collect::<Vec<_>>()
        );
        for plot in &plots {
            for (axis, ticks) in [("x", &plot.x_ticks), ("y", &plot.y_ticks)] {
                assert!(
                    crate::distinct_labels(ticks).len() >= 3,
                    "{view:?} {}: {axis} ticks {ticks:?}",
                    plot.name
                );
            }
        }
    }
}

#[test]
fn the_modes_of_a_tab_switch_between_its_two_views() {
    let mut harness = crate::laptop_app(40);
    for view in View::ALL.into_iter().filter(|view| view.modes().is_some()) {
        let modes = view.modes().unwrap();
        let [first, second] = modes[..] else {
            panic!("{}: {} modes", view.key(), modes.len());
        };
        show(&mut harness, first);
        harness.get_by_label(second.mode_label()).click();
        harness.run_steps(6);
        assert_eq!(harness.state().view(), second, "{}", second.mode_label());
        assert_eq!(second.tab(), first);
        harness.get_by_label(first.mode_label()).click();
        harness.run_steps(6);
        assert_eq!(harness.state().view(), first, "{}", first.mode_label());
    }
}
