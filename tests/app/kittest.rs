//! The app, headless (egui_kittest without a GPU): it starts on the paper's default case,
//! reacts to its sliders, refuses an out-of-range value, sweeps, loads a study, and fits a
//! phone (`typed_values` types into its fields, `every_view` renders each view).

use egui::accesskit::Role;
use egui_kittest::kittest::{NodeT as _, Queryable as _};
use egui_kittest::Harness;
use fracride::app::{FracrideApp, View};
use fracride::model::half_car::Dof;
use fracride::{Derivative, Params};

/// The app in a laptop-sized window. A sweep computes its four runs over a few frames, so the
/// harness may step more often than its default of four.
pub(crate) fn harness() -> Harness<'static, FracrideApp> {
    crate::laptop_app(40)
}

fn bounce(app: &FracrideApp) -> Vec<f64> {
    app.analysis()
        .expect("a valid result")
        .response
        .series(Dof::Bounce, Derivative::Displacement)
        .to_vec()
}

#[test]
fn starts_with_the_paper_defaults() {
    let harness = harness();
    let app = harness.state();
    assert_eq!(*app.params(), Params::default());
    let analysis = app.analysis().expect("the default case computes");
    // 70 km/h over a 5 m wavelength: 3.89 Hz (paper §4.3.1).
    assert!((analysis.params.excitation_hz() - 3.889).abs() < 1e-3);
    // The paper reads the bounce resonance off the FRF at 0.93 Hz (its Figure 28).
    let bounce_peak = analysis.frf_peaks[0].first().expect("zc/z01 has a peak");
    assert!(
        (bounce_peak.f_hz - 0.93).abs() < 0.1,
        "{}",
        bounce_peak.f_hz
    );
    assert!(harness.query_by_label_contains("recompute").is_some());
}

#[test]
fn moving_the_alpha_slider_changes_the_response() {
    let mut harness = harness();
    let before = bounce(harness.state());
    harness
        .get_by_role_and_label(Role::Slider, "Suspension order α")
        .set_value_accesskit(0.9);
    harness.run();
    let app = harness.state();
    assert!((app.params().alpha - 0.9).abs() < 1e-9);
    let after = bounce(app);
    let largest_change = before
        .iter()
        .zip(&after)
        .fold(0.0_f64, |m, (a, b)| m.max((a - b).abs()));
    assert!(
        largest_change > 1e-3,
        "bounce changed by only {largest_change} m"
    );
}

#[test]
fn an_out_of_range_typed_value_is_refused_with_a_message() {
    let mut harness = harness();
    // As assistive technology sets a field: the whole value at once, without the focus.
    harness
        .get_by_role_and_label(Role::TextInput, "Suspension order α")
        .set_text_value_accesskit("1.5");
    harness.run();
    let app = harness.state();
    assert_eq!(app.params().alpha, 0.5);
    let message = app.refused_message().expect("a refusal message");
    assert!(
        message.contains("1.5") && message.contains("(0, 1]"),
        "{message}"
    );
    assert!(harness.query_by_label_contains("Refused: ").is_some());
}

#[test]
fn sweep_mode_draws_four_curves() {
    let mut harness = harness();
    harness.get_by_label("Sweep one parameter").click();
    for _ in 0..10 {
        harness.run();
        if harness.state().settled() {
            break;
        }
    }
    assert_eq!(harness.state().sweep_curve_count(), 4);
    // At α = 0.3 the pitch mode is so lightly damped that 20 s do not settle it.
    let line = harness
        .get_by_label_contains("Transient not settled in 1 run: t_end = 20 s")
        .value()
        .unwrap_or_default();
    assert!(line.contains("(α = 0.3)"), "{line}");
    harness.state_mut().set_view(View::Comfort);
    harness.run();
    for value in ["α = 0.3", "α = 0.5", "α = 0.7", "α = 1"] {
        assert!(
            harness
                .query_by_label_contains(&format!("{value}: max a_v"))
                .is_some(),
            "{value}"
        );
    }
}

#[test]
fn a_study_loads_in_one_click_with_its_caption() {
    let mut harness = harness();
    harness.get_by_label("Paper studies").click();
    harness.run();
    harness.get_by_label("Speed v (Figs. 27–30)").click();
    for _ in 0..10 {
        harness.run();
        if harness.state().settled() {
            break;
        }
    }
    let app = harness.state();
    let sweep = app.sweep();
    assert!(sweep.enabled);
    assert_eq!(sweep.param, fracride::ParamId::SpeedKmh);
    assert_eq!(sweep.values, [50.0, 70.0, 100.0, 120.0]);
    assert_eq!(app.params().amplitude_m, 0.1);
    assert_eq!(app.sweep_curve_count(), 4);
    assert!(harness.query_by_label("The paper:").is_some());
    assert!(harness
        .query_all_by_label_contains("first decreases, then increases with speed")
        .next()
        .is_some());
    // The model's side: the excitation frequencies v/l hold exactly.
    assert!(harness
        .query_by_label_contains("Model: v/l = 2.78, 3.89, 5.56, 6.67 Hz")
        .is_some());
    assert!(harness.query_all_by_label("holds").next().is_some());
    assert!(harness.query_by_label("zc settles").is_some());
}

#[test]
fn the_validation_and_fractional_element_views_render() {
    let mut harness = harness();
    harness.get_by_label("Validation").click();
    harness.run();
    let printed = harness
        .query_by_label_contains("max |x − x_exact| = ")
        .expect("the maximum error is printed")
        .value()
        .unwrap_or_default();
    let error: f64 = printed
        .split_once("= ")
        .and_then(|(_, rest)| rest.split_once(' '))
        .and_then(|(number, _)| number.parse().ok())
        .unwrap_or_else(|| panic!("no number in {printed:?}"));
    assert!(error < 1e-6, "{printed}");
    harness.get_by_label("Paper studies").click();
    harness.run();
    harness.get_by_label("Fractional element (Fig. 2)").click();
    harness.run();
    assert!(harness
        .query_by_label_contains("(c) varied order α")
        .is_some());
    assert!(harness.query_by_label("relative difference").is_some());
}

#[test]
fn each_road_profile_computes_and_the_new_views_render() {
    let mut harness = harness();
    for (profile, label, status) in [
        (
            fracride::RoadProfile::Random,
            "random (ISO 8608)",
            "ISO 8608 class C",
        ),
        (
            fracride::RoadProfile::Bump,
            "bump or pothole",
            "bump of 0.03 m over 3 m",
        ),
        (fracride::RoadProfile::Sine, "sinusoid (paper)", "sinusoid"),
    ] {
        // As a person would: open the combo box and pick the profile.
        harness.get_by_label("Road profile").click();
        harness.run();
        harness.get_by_label(label).click();
        harness.run();
        let app = harness.state();
        assert_eq!(app.params().road_profile, profile);
        let analysis = app
            .analysis()
            .expect("every profile computes at the defaults");
        assert_eq!(
            analysis.random.is_some(),
            profile == fracride::RoadProfile::Random
        );
        assert!(
            harness.query_by_label_contains(status).is_some(),
            "{profile:?}: the status line names the road"
        );
        let marks = [
            (View::Iso, "ISO 2631-1 Annex C comfort scale"),
            (View::Iso, "total a_v ="),
            (View::Loads, "front dynamic tire load −F1"),
            (View::Modes, "Root locus against"),
            (View::Time, "body bounce zc · transient"),
        ];
        for (view, mark) in marks {
            harness.state_mut().set_view(view);
            if view == View::Modes {
                // The mode shape is animated: it repaints every frame and never settles.
                harness.run_steps(4);
            } else {
                harness.run();
            }
            assert!(
                harness.query_all_by_label_contains(mark).next().is_some(),
                "{profile:?} {view:?} shows no {mark:?}"
            );
        }
        harness.state_mut().set_view(View::Time);
        harness.run();
    }
}

#[test]
fn sliders_that_a_profile_does_not_use_are_disabled() {
    let harness = harness();
    // On the sinusoid the bump's height does not matter: its slider is there but disabled.
    let slider = harness.get_by_role_and_label(Role::Slider, "Bump height h");
    assert!(slider.accesskit_node().is_disabled());
    let amplitude = harness.get_by_role_and_label(Role::Slider, "Road amplitude A");
    assert!(!amplitude.accesskit_node().is_disabled());
}

/// The app with the sweep on (four values of α at the defaults), all four runs computed.
fn swept(harness: &mut Harness<'static, FracrideApp>) {
    harness.get_by_label("Sweep one parameter").click();
    for _ in 0..10 {
        harness.run();
        if harness.state().settled() {
            break;
        }
    }
    assert_eq!(harness.state().sweep_curve_count(), 4);
}

/// The status panel's height: from its first row (the summary, "recompute …") to the bottom
/// of the window, plus the panel's top margin (2 points) and its separator line (1).
fn status_height(harness: &Harness<'static, FracrideApp>, window_height: f32) -> f32 {
    let summary = harness.get_by_label_contains("recompute ").rect();
    window_height - summary.top() + 3.0
}

#[test]
fn a_four_value_sweep_keeps_its_warnings_to_a_few_lines() {
    let mut harness = harness();
    swept(&mut harness);
    // At the paper's amplitude every α lifts a tire: one line for all four runs, a note.
    let headline = harness
        .get_by_label_contains("Note, tire lift-off in 4 runs")
        .value()
        .unwrap_or_default();
    assert!(headline.contains("on the road up to A = 0."), "{headline}");
    // At most four rows (the summary and three lines, 23 points each with their spacing) and
    // the panel's margins: 100 points (one paragraph per run took about 240).
    let bound = 100.0;
    let closed = status_height(&harness, 900.0);
    assert!(closed <= bound, "the status panel takes {closed} points");

    // A click opens each run's full text, in the same bounded area.
    harness
        .get_by_label_contains("Note, tire lift-off in 4 runs")
        .click();
    harness.run();
    for value in ["α = 0.3", "α = 0.5", "α = 0.7", "α = 1"] {
        let detail = format!("{value}: Tire lift-off, a note on the model, not an error");
        assert!(
            harness.query_by_label_contains(&detail).is_some(),
            "no details for {value}"
        );
    }
    assert!(harness
        .query_all_by_label_contains("this linear model keeps it on")
        .next()
        .is_some());
    let open = status_height(&harness, 900.0);
    assert!(
        open <= bound,
        "opened, the status panel takes {open} points"
    );
    // The views keep the rest of the window: below the car, the time view's first two plot
    // rows show whole, and the third row's caption above the status panel (with a paragraph
    // per run, a row and a half showed).
    let captions: Vec<egui::Rect> = ["body bounce zc", "body pitch θ", "front axle z1"]
        .iter()
        .map(|name| {
            harness
                .get_by_label(&format!("{name} · transient [0, 3] s"))
                .rect()
        })
        .collect();
    assert!(
        captions[2].bottom() < 900.0 - open,
        "{captions:?} under a {open}-point status panel"
    );
}

#[test]
fn on_a_phone_the_parameter_drawer_spans_the_screen_and_its_sliders_fit() {
    let (width, height) = (390.0, 844.0);
    let mut harness = crate::app_in_window(egui::vec2(width, height), 40);
    assert!(harness
        .query_by_role_and_label(Role::Slider, "Suspension order α")
        .is_none());
    // The views' own sliders are not the drawer's.
    let name = |node: &egui_kittest::Node<'_>| node.accesskit_node().label().unwrap_or_default();
    let in_views: Vec<String> = harness
        .query_all_by_role(Role::Slider)
        .map(|n| name(&n))
        .collect();
    harness.get_by_label("Parameters").click();
    harness.run();
    let sliders: Vec<String> = harness
        .query_all_by_role(Role::Slider)
        .filter(|slider| !in_views.contains(&name(slider)))
        .map(|slider| {
            let rect = slider.rect();
            let name = slider.accesskit_node().label().unwrap_or_default();
            assert!(
                rect.left() >= 0.0 && rect.right() <= width,
                "slider {name:?} spans {rect:?}"
            );
            name
        })
        .collect();
    assert!(
        sliders.iter().any(|name| name == "Suspension order α"),
        "{sliders:?}"
    );
    // The labels beside the sliders (drawn after the value, never wrapped) fit too.
    let mut labels = 0;
    for label in harness.query_all_by_role(Role::Label) {
        let text = label.accesskit_node().value().unwrap_or_default();
        if sliders.contains(&text) {
            labels += 1;
            let rect = label.rect();
            assert!(
                rect.left() >= 0.0 && rect.right() <= width,
                "label {text:?} spans {rect:?}"
            );
        }
    }
    assert!(
        labels >= sliders.len() / 2,
        "{labels} labels for {sliders:?}"
    );
    // The drawer spans the screen, and it closes.
    let drawer = harness
        .get_by_role_and_label(Role::Window, "Parameters")
        .rect();
    assert!(
        drawer.left() <= 0.5 && drawer.right() >= width - 0.5,
        "{drawer:?}"
    );
    harness.get_by_label("Close window").click();
    harness.run();
    assert!(harness
        .query_by_role_and_label(Role::Slider, "Suspension order α")
        .is_none());
}

/// Steps the harness until every run shows the current parameters.
fn settle(harness: &mut Harness<'static, FracrideApp>) {
    for _ in 0..10 {
        harness.run();
        if harness.state().settled() {
            break;
        }
    }
}

#[test]
fn the_default_time_plots_label_three_ticks_in_millimetres_and_milliradians() {
    let harness = harness();
    let plots = fracride::app::drawn_plots(&harness.ctx);
    for window in ["transient", "long-term"] {
        for dof in ["zc", "θ"] {
            let name = format!("time {dof} {window}");
            let plot = plots
                .iter()
                .find(|plot| plot.name == name)
                .unwrap_or_else(|| panic!("no plot {name:?} among {plots:?}"));
            let y = crate::distinct_labels(&plot.y_ticks);
            assert!(y.len() >= 3, "{name}: y ticks {:?}", plot.y_ticks);
            let x = crate::distinct_labels(&plot.x_ticks);
            assert!(x.len() >= 3, "{name}: x ticks {:?}", plot.x_ticks);
        }
    }
    // zc reaches about 5 mm and θ about 5 mrad: drawn in mm and mrad, the labels are numbers
    // of a few units, not thousandths.
    for dof in ["zc", "θ"] {
        let name = format!("time {dof} long-term");
        let plot = plots.iter().find(|plot| plot.name == name).expect("drawn");
        let largest = plot
            .y_ticks
            .iter()
            .map(|tick| tick.parse::<f64>().expect("a number").abs())
            .fold(0.0, f64::max);
        assert!(
            (1.0..1000.0).contains(&largest),
            "{name}: {:?}",
            plot.y_ticks
        );
    }
}

#[test]
fn a_run_pinned_while_sweeping_is_drawn_last_and_named_after_its_twin() {
    let mut harness = harness();
    harness.get_by_label("Pin current run").click();
    harness.run();
    harness.get_by_label("Sweep one parameter").click();
    settle(&mut harness);
    let names = harness.state().drawn_run_names();
    assert_eq!(names.len(), 5, "{names:?}");
    // The default α is 0.5, one of the sweep's values: the pin coincides with that curve and
    // is drawn on top of it.
    assert_eq!(
        names.last().map(String::as_str),
        Some("pinned = α 0.5"),
        "{names:?}"
    );
    assert_eq!(names[..4], ["α = 0.3", "α = 0.5", "α = 0.7", "α = 1"]);
}

#[test]
fn at_phone_width_the_plots_and_the_car_stay_on_screen() {
    let mut harness = crate::app_in_window(egui::vec2(390.0, 844.0), 40);
    for view in [
        View::Time,
        View::Phase,
        View::Spectra,
        View::Frf,
        View::Comfort,
        View::Iso,
        View::Loads,
        View::Modes,
    ] {
        harness.state_mut().set_view(view);
        if view == View::Modes {
            harness.run_steps(4);
        } else {
            harness.run();
        }
        let plots = fracride::app::drawn_plots(&harness.ctx);
        assert!(!plots.is_empty(), "{view:?} drew no plot");
        if view != View::Modes {
            assert!(
                plots.iter().any(|plot| plot.name == "car view"),
                "{view:?}: no car view"
            );
        }
        // A table wider than the phone scrolls sideways.
        let drawn = plots
            .iter()
            .filter(|plot| !plot.name.starts_with(fracride::app::TABLE_PREFIX));
        for plot in drawn {
            assert!(
                plot.rect.left() >= 0.0 && plot.rect.right() <= 390.0,
                "{view:?} {}: {:?} is not within the 390 points of the screen",
                plot.name,
                plot.rect
            );
        }
    }
}
