//! The viscous-equivalent comparison, headless: switched on, the equivalent car is the second
//! run of the views and follows the sliders, with its springs and dashpots in a table; the
//! pin, or switching it off, replaces it.

use egui::accesskit::Role;
use egui_kittest::kittest::Queryable as _;
use egui_kittest::Harness;
use fracride::analysis::equivalent::{viscous_equivalent, Matching};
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
