//! The viscous-equivalent comparison, headless: switched on, the equivalent car is the second
//! run of the views and follows the sliders, with its springs and dashpots in a table; the
//! pin, or switching it off, replaces it.

use egui::accesskit::Role;
use egui_kittest::kittest::Queryable as _;
use egui_kittest::Harness;
use fracride::analysis::damping::equivalent::{viscous_equivalent, Matching};
use fracride::app::FracrideApp;
use fracride::Params;

fn harness() -> Harness<'static, FracrideApp> {
    crate::laptop_app(40)
}

#[test]
fn the_viscous_equivalent_is_the_second_run_and_follows_the_sliders() {
    let mut harness = harness();
    harness.get_by_label("Viscous equivalent").click();
    harness.run();
    let expected =
        viscous_equivalent(&Params::default().validate().unwrap(), Matching::Excitation).unwrap();
    assert_eq!(harness.state().pinned_params(), Some(&expected.params));
    assert_eq!(
        harness.state().drawn_run_names(),
        ["current", "viscous equivalent"]
    );
    // The table names each element with its spring and dashpot.
    assert!(harness.query_by_label("front-suspension").is_some());
    assert!(harness
        .query_by_label_contains("matched at 3.889 Hz")
        .is_some());
    // A new α: the equivalent follows.
    harness
        .get_by_role_and_label(Role::Slider, "Suspension order α")
        .set_value_accesskit(0.8);
    harness.run();
    let moved = Params {
        alpha: 0.8,
        ..Params::default()
    };
    let expected = viscous_equivalent(&moved.validate().unwrap(), Matching::Excitation).unwrap();
    assert_eq!(harness.state().pinned_params(), Some(&expected.params));
    // Off again: no ghost.
    harness.get_by_label("Viscous equivalent").click();
    harness.run();
    assert_eq!(harness.state().pinned_params(), None);
    assert_eq!(harness.state().drawn_run_names(), ["current"]);
}

#[test]
fn the_time_view_draws_the_difference_to_the_equivalent() {
    let mut harness = harness();
    harness.get_by_label("Viscous equivalent").click();
    harness.run();
    harness.get_by_label("Difference to the pinned run").click();
    harness.run();
    assert!(harness
        .query_by_label_contains("difference of body bounce zc · transient")
        .is_some());
    let plots = fracride::app::drawn_plots(&harness.ctx);
    let plot = plots
        .iter()
        .find(|plot| plot.name == "time difference zc transient")
        .expect("the difference is drawn");
    assert!(
        plot.y_ticks.iter().filter(|tick| !tick.is_empty()).count() >= 3,
        "{plot:?}"
    );
    assert!(harness
        .query_by_label_contains("current − viscous equivalent")
        .is_some());
}

#[test]
fn the_frf_view_draws_the_relative_difference_to_the_equivalent() {
    let mut harness = harness();
    harness.get_by_label("Viscous equivalent").click();
    harness.state_mut().set_view(fracride::app::View::Frf);
    harness.run();
    harness.get_by_label("Difference to the pinned run").click();
    harness.run();
    assert!(harness
        .query_by_label_contains("relative difference of current to viscous equivalent")
        .is_some());
    let plots = fracride::app::drawn_plots(&harness.ctx);
    let plot = plots
        .iter()
        .find(|plot| plot.name == "frf difference")
        .expect("the difference is drawn");
    assert!(
        plot.y_ticks.iter().filter(|tick| !tick.is_empty()).count() >= 3,
        "{plot:?}"
    );
    // It dips at the matching frequency (v/l) and exceeds 10 % at the resonances: the axis
    // spans both, in per cent.
    for tick in ["0.1", "10"] {
        assert!(plot.y_ticks.iter().any(|t| t == tick), "{plot:?}");
    }
}

#[test]
fn a_link_restores_the_comparison_and_names_a_bad_one() {
    let mut harness = harness();
    harness
        .state_mut()
        .apply_link("#speed-kmh=90&compare=viscous-equivalent:bounce&view=frf");
    harness.run();
    let params = Params {
        speed_kmh: 90.0,
        ..Params::default()
    };
    let expected = viscous_equivalent(&params.validate().unwrap(), Matching::Bounce).unwrap();
    assert_eq!(harness.state().pinned_params(), Some(&expected.params));
    assert_eq!(
        harness.state().drawn_run_names(),
        ["current", "viscous equivalent"]
    );
    // The link it writes back names the comparison, not the pin it makes.
    let fragment = harness.state().state_fragment();
    assert!(
        fragment.contains("compare=viscous-equivalent:bounce") && !fragment.contains("pin"),
        "{fragment}"
    );

    let mut harness = crate::laptop_app(40);
    harness
        .state_mut()
        .apply_link("#compare=viscous-equivalent:wheel");
    harness.run();
    let note = harness.state().link_note().expect("a note");
    assert!(note.contains("excitation, bounce, band, band-wk"), "{note}");
    assert_eq!(harness.state().pinned_params(), None);
}
