//! The teaching features in the headless app: the shared time cursor, presets and guided
//! experiments, the equations, keyboard focus, the tablet's drawer and the animation (the
//! shareable links are `links`).

use egui::accesskit::Role;
use egui_kittest::kittest::Queryable as _;
use egui_kittest::Harness;
use fracride::app::presets::{Preset, PRESETS};
use fracride::app::{FracrideApp, StartOptions, View};
use fracride::model::half_car::Dof;
use fracride::{Derivative, ParamId, Params};

pub(crate) fn harness_with(app: FracrideApp) -> Harness<'static, FracrideApp> {
    let mut harness = Harness::builder()
        .with_size(egui::vec2(1400.0, 900.0))
        .with_max_steps(40)
        .build_ui_state(|ui, app: &mut FracrideApp| app.ui(ui), app);
    harness.run();
    harness
}

pub(crate) fn opened_with(link: &str) -> FracrideApp {
    FracrideApp::new(StartOptions {
        link: Some(link.to_owned()),
        ..StartOptions::default()
    })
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
    for experiment in fracride::app::panels::experiments::EXPERIMENTS {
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
    let mut harness = crate::app_in_window(egui::vec2(768.0, 1024.0), 40);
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
