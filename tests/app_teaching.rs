//! The teaching features (issue #6): the shareable URL state (round trip and every kind of
//! malformed entry), the shared time cursor, presets and guided experiments, in the headless
//! app where a widget is involved.

#![cfg(feature = "app")]

use egui::accesskit::Role;
use egui_kittest::kittest::Queryable as _;
use egui_kittest::Harness;
use fracride::app::presets::{Preset, PRESETS};
use fracride::app::url_state::{
    fragment, parse_fragment, short_number, IgnoredReason, MAX_SIGNIFICANT_DIGITS,
};
use fracride::app::{FracrideApp, StartOptions, View};
use fracride::model::half_car::Dof;
use fracride::model::params::PARAMS;
use fracride::{Derivative, ParamId, Params, RearInput};

fn harness_with(app: FracrideApp) -> Harness<'static, FracrideApp> {
    let mut harness = Harness::builder()
        .with_size(egui::vec2(1400.0, 900.0))
        .with_max_steps(40)
        .build_ui_state(|ui, app: &mut FracrideApp| app.ui(ui), app);
    harness.run();
    harness
}

fn opened_with(link: &str) -> FracrideApp {
    FracrideApp::new(StartOptions {
        link: Some(link.to_owned()),
        ..StartOptions::default()
    })
}

#[test]
fn the_defaults_make_an_empty_fragment() {
    assert_eq!(fragment(&Params::default()), "");
    let restored = parse_fragment("");
    assert_eq!(restored.params, Params::default());
    assert!(restored.note().is_none());
    assert!(!restored.has_entries);
}

#[test]
fn a_state_round_trips_through_its_fragment() {
    let params = Params {
        alpha: 0.7,
        speed_kmh: 100.0,
        k2_n_per_m: 30_000.0,
        rear_input: RearInput::Delayed,
        ..Params::default()
    };
    let text = fragment(&params);
    // Only what differs, in table order, under the table's keys; choices after numbers.
    assert_eq!(text, "alpha=0.7&k2=30000&speed-kmh=100&rear-input=delayed");
    let restored = parse_fragment(&format!("#{text}"));
    assert_eq!(restored.params, params);
    assert!(restored.ignored.is_empty() && restored.invalid_set.is_none());
}

#[test]
fn every_parameter_round_trips_at_the_ends_of_its_slider() {
    for spec in PARAMS {
        for value in [spec.slider.0, spec.slider.1] {
            let mut params = Params::default();
            params.set(spec.id, value);
            if params.validate().is_err() {
                continue;
            }
            let restored = parse_fragment(&fragment(&params));
            assert_eq!(restored.params, params, "{} = {value}", spec.key);
        }
    }
}

#[test]
fn slider_values_are_written_with_six_significant_digits() {
    assert_eq!(short_number(0.623_456_789_1), "0.623457");
    assert_eq!(short_number(22741.0), "22741");
    assert_eq!(short_number(0.005), "0.005");
    assert_eq!(short_number(1.5e-7), "1.5e-7");
    let params = Params {
        alpha: 0.623_456_789_1,
        ..Params::default()
    };
    assert_eq!(fragment(&params), "alpha=0.623457");
    let digits = short_number(std::f64::consts::PI)
        .chars()
        .filter(char::is_ascii_digit)
        .count();
    assert_eq!(digits, MAX_SIGNIFICANT_DIGITS);
}

#[test]
fn each_kind_of_malformed_entry_is_ignored_with_its_reason() {
    let restored = parse_fragment(
        "#alpha=0.7&colour=red&beta=abc&beta=0.9&speed-kmh=900&road=gravel&alpha=0.2&k2&m=NaN",
    );
    let reasons: Vec<(&str, &IgnoredReason)> = restored
        .ignored
        .iter()
        .map(|ignored| (ignored.entry.as_str(), &ignored.reason))
        .collect();
    assert!(matches!(
        reasons[0],
        ("colour=red", IgnoredReason::UnknownKey)
    ));
    assert!(matches!(
        reasons[1],
        ("beta=abc", IgnoredReason::NotANumber)
    ));
    assert!(matches!(
        reasons[2],
        ("speed-kmh=900", IgnoredReason::OutOfRange { .. })
    ));
    assert!(matches!(
        reasons[3],
        ("road=gravel", IgnoredReason::UnknownOption { .. })
    ));
    assert!(matches!(
        reasons[4],
        ("alpha=0.2", IgnoredReason::Duplicate)
    ));
    assert!(matches!(reasons[5], ("k2", IgnoredReason::NoValue)));
    assert!(matches!(reasons[6], ("m=NaN", IgnoredReason::NotANumber)));
    assert_eq!(reasons.len(), 7);
    // The usable entries apply (a bad first beta does not block the good second one); the
    // ignored ones keep their defaults.
    assert_eq!(restored.params.alpha, 0.7);
    assert_eq!(restored.params.beta, 0.9);
    assert_eq!(restored.params.speed_kmh, 70.0);
    assert_eq!(restored.params.body_mass_kg, 1535.0);
    let note = restored.note().expect("a note");
    assert!(note.contains("colour=red: unknown key"), "{note}");
    assert!(note.contains("beta=abc: not a number"), "{note}");
    assert!(
        note.contains("speed-kmh=900: out of range, valid range (0, 500] km/h"),
        "{note}"
    );
    assert!(
        note.contains("road=gravel: unknown option, one of sine, random, bump"),
        "{note}"
    );
    assert!(note.contains("alpha=0.2: duplicate"), "{note}");
}

#[test]
fn a_set_that_fails_validation_as_a_whole_opens_the_defaults() {
    // Each value is in its own range, but 0.05 s cannot resolve the 3.9 Hz road… or the wheel hop.
    let restored = parse_fragment("alpha=0.7&dt=0.05");
    assert!(restored.ignored.is_empty());
    assert_eq!(restored.params, Params::default());
    let note = restored.note().expect("a note");
    assert!(note.contains("together are not valid"), "{note}");
    assert!(note.contains("dt = 0.05 s is too coarse"), "{note}");
}

#[test]
fn the_apps_own_flags_are_not_reported() {
    let restored = parse_fragment("#dev&study=speed&bench&alpha=0.8");
    assert!(restored.flags.dev && restored.flags.bench);
    assert_eq!(restored.flags.study.as_deref(), Some("speed"));
    assert!(restored.ignored.is_empty());
    assert_eq!(restored.params.alpha, 0.8);
    assert_eq!(
        fracride::app::url_state::fragment_with_flags(&restored.params, &restored.flags),
        "dev&alpha=0.8"
    );
}

#[test]
fn opening_a_link_restores_its_state_and_shows_the_note() {
    let harness = harness_with(opened_with("#alpha=0.8&speed-kmh=100&beta=2"));
    let app = harness.state();
    assert_eq!(app.params().alpha, 0.8);
    assert_eq!(app.params().speed_kmh, 100.0);
    assert_eq!(app.params().beta, 0.5);
    assert_eq!(app.state_fragment(), "alpha=0.8&speed-kmh=100");
    assert!(app.link_note().is_some_and(|note| note.contains("beta=2")));
    assert!(harness
        .query_by_label_contains("beta=2: out of range, valid range (0, 1]")
        .is_some());
    assert_eq!(app.analysis().map(|a| a.params), Some(*app.params()));
}

#[test]
fn the_car_time_slider_moves_the_cursor_of_every_view() {
    let mut harness = harness_with(FracrideApp::default());
    assert!(!harness.state().playing());
    harness
        .get_by_role_and_label(Role::Slider, "Time t")
        .set_value_accesskit(5.0);
    harness.run();
    assert!((harness.state().time_cursor_s() - 5.0).abs() < 1e-9);
    let analysis = harness.state().analysis().expect("a result").clone();
    let index = analysis
        .response
        .t_s
        .iter()
        .position(|&t| (t - 5.0).abs() < 1e-9)
        .expect("a sample at 5 s");
    let zc_mm = analysis
        .response
        .series(Dof::Bounce, Derivative::Displacement)[index]
        * 1e3;
    // The car view's readout is at the cursor.
    let readout = harness
        .query_by_label_contains("t = 5.00 s · zc = ")
        .expect("the car's readout")
        .value()
        .unwrap_or_default();
    let shown: f64 = readout
        .split("zc = ")
        .nth(1)
        .and_then(|rest| rest.split(' ').next())
        .and_then(|number| number.parse().ok())
        .unwrap_or(f64::NAN);
    assert!(
        (shown - zc_mm).abs() <= 1e-3 * zc_mm.abs().max(1.0),
        "{readout}"
    );
    // The phase portraits' markers follow the same cursor.
    harness.state_mut().set_view(View::Phase);
    harness.run();
    assert!(harness
        .query_by_label_contains("Markers at the time cursor t = 5.00 s: zc = ")
        .is_some());
    // And setting it from elsewhere moves the car.
    harness.state_mut().set_time_cursor_s(2.5);
    harness.run();
    assert!(harness
        .query_by_label_contains("t = 2.50 s · zc = ")
        .is_some());
    assert!(harness
        .query_by_label_contains("Markers at the time cursor t = 2.50 s")
        .is_some());
}

#[test]
fn presets_set_their_values_in_one_click() {
    let mut harness = harness_with(FracrideApp::default());
    harness.get_by_label("Integer order").click();
    harness.run();
    let params = *harness.state().params();
    assert_eq!((params.alpha, params.beta), (1.0, 1.0));
    assert_eq!(params.k2_n_per_m, 22741.0);
    assert_eq!(harness.state().analysis().map(|a| a.params), Some(params));
    harness.get_by_label("Stiff").click();
    harness.run();
    let params = *harness.state().params();
    assert_eq!(params.k2_n_per_m, 60_000.0);
    assert_eq!(params.alpha, 1.0, "a suspension preset keeps the orders");
    harness.get_by_label("Paper").click();
    harness.run();
    assert_eq!(*harness.state().params(), Params::default());
    for preset in PRESETS {
        let applied = preset.applied_to(&Params::default());
        assert!(applied.validate().is_ok(), "{}", preset.key);
        assert!(Preset::from_key(preset.key).is_some_and(|p| p.is_active(&applied)));
    }
}

#[test]
fn an_experiment_sets_its_state_and_reveals_an_answer_with_numbers() {
    let mut harness = harness_with(FracrideApp::default());
    assert!(harness.state_mut().start_experiment("pitch-wavelength"));
    for _ in 0..10 {
        harness.run();
        if harness.state().settled() {
            break;
        }
    }
    let app = harness.state();
    assert_eq!(app.view(), View::Time);
    assert!(app.sweep().enabled);
    assert_eq!(app.sweep().param, ParamId::Wavelength);
    assert_eq!(app.sweep_curve_count(), 4);
    harness.get_by_label("Reveal the answer").click();
    harness.run();
    assert!(harness
        .query_by_label_contains("Answer: Steady pitch amplitude: l = 2.9 m:")
        .is_some());
}

#[test]
fn every_experiment_and_the_equations_render() {
    let mut harness = harness_with(FracrideApp::default());
    harness.get_by_label("Equations").click();
    harness.run();
    assert!(harness
        .query_by_label_contains("1535 zc'' + F2 + F4 = 0")
        .is_some());
    assert!(harness
        .query_by_label_contains("F2 = 22741 (zc1 − z1) + 3800 D^0.5 (zc1 − z1)")
        .is_some());
    for experiment in fracride::app::experiments::EXPERIMENTS {
        assert!(harness.state_mut().start_experiment(experiment.key));
        for _ in 0..10 {
            harness.run();
            if harness.state().settled() {
                break;
            }
        }
        harness.get_by_label("Reveal the answer").click();
        harness.run();
        let answer = harness
            .query_by_label_contains("Answer: ")
            .expect("an answer")
            .value()
            .unwrap_or_default();
        println!("{}: {answer}", experiment.key);
        assert!(!answer.contains("NaN"), "{answer}");
    }
}

#[test]
fn keyboard_focus_reaches_the_teaching_controls_and_the_sliders() {
    use egui_kittest::kittest::{by, NodeT as _};
    let mut harness = harness_with(FracrideApp::default());
    let mut reached: Vec<String> = Vec::new();
    for _ in 0..60 {
        harness.key_press(egui::Key::Tab);
        harness.run();
        if let Some(node) = harness.query(by().predicate(|node| node.is_focused())) {
            reached.push(node.accesskit_node().label().unwrap_or_default());
        }
    }
    for wanted in [
        "Parameters",
        "Integer order",
        "Experiments",
        "Copy link",
        "Export CSV",
        "Save PNG",
        "Dark theme",
        "Pin current run",
        "Suspension order α",
    ] {
        assert!(
            reached.iter().any(|label| label == wanted),
            "Tab never reached {wanted:?}; reached {reached:?}"
        );
    }
}

#[test]
fn a_tablet_in_portrait_opens_the_parameters_as_a_drawer() {
    let mut harness = Harness::builder()
        .with_size(egui::vec2(768.0, 1024.0))
        .with_max_steps(40)
        .build_ui_state(
            |ui, app: &mut FracrideApp| app.ui(ui),
            FracrideApp::default(),
        );
    harness.run();
    assert!(harness
        .query_by_role_and_label(Role::Slider, "Suspension order α")
        .is_none());
    harness.get_by_label("Parameters").click();
    harness.run();
    harness
        .get_by_role_and_label(Role::Slider, "Suspension order α")
        .set_value_accesskit(0.9);
    harness.run();
    assert!((harness.state().params().alpha - 0.9).abs() < 1e-9);
}

#[test]
fn a_click_or_a_drag_on_a_time_plot_sets_the_cursor() {
    let mut harness = harness_with(FracrideApp::default());
    let caption = harness
        .get_by_label("body bounce zc · transient [0, 3] s")
        .rect();
    let at = |dx: f32| egui::pos2(caption.left() + dx, caption.bottom() + 50.0);
    harness.hover_at(at(150.0));
    harness.drag_at(at(150.0));
    harness.run();
    harness.drop_at(at(150.0));
    harness.run();
    let clicked = harness.state().time_cursor_s();
    assert!(clicked > 0.1 && clicked < 3.0, "{clicked}");
    harness.hover_at(at(100.0));
    harness.drag_at(at(100.0));
    harness.run();
    harness.hover_at(at(250.0));
    harness.run();
    harness.drop_at(at(250.0));
    harness.run();
    let dragged = harness.state().time_cursor_s();
    assert!(
        dragged > clicked && dragged < 3.0,
        "{clicked} then {dragged}"
    );
}

#[test]
fn the_animation_repaints_without_recomputing() {
    let mut harness = Harness::builder()
        .with_size(egui::vec2(1400.0, 900.0))
        .build_ui_state(
            |ui, app: &mut FracrideApp| app.ui(ui),
            FracrideApp::new(StartOptions {
                animate: true,
                ..StartOptions::default()
            }),
        );
    harness.run_steps(3);
    let first: *const fracride::analysis::recompute::Analysis =
        harness.state().analysis().expect("a result");
    let start_s = harness.state().time_cursor_s();
    harness.run_steps(30);
    let app = harness.state();
    assert!(app.playing());
    assert!(
        app.time_cursor_s() > start_s,
        "the cursor stayed at {start_s} s"
    );
    // The same result object: every frame read the cache.
    assert!(std::ptr::eq(first, app.analysis().expect("a result")));
}
