//! A car without damping, in words: its modes' ζ is 0 and their decay time "∞ (undamped)" in
//! every table, the status line says what that means, and no table shows a negative zero or a
//! signed infinity from the rounding of a root on the imaginary axis.

use egui_kittest::kittest::Queryable as _;
use fracride::app::View;

#[test]
fn an_undamped_car_shows_zeta_0_an_infinite_decay_time_and_a_note() {
    let mut harness = crate::laptop_app(40);
    harness.state_mut().apply_link("h1=0&h2=0&h3=0&h4=0");
    for view in [View::Frf, View::Modes] {
        harness.state_mut().set_view(view);
        // The Modes view animates its shapes, so it is stepped, not run until still.
        for _ in 0..60 {
            harness.run_steps(1);
            if harness.state().settled() {
                break;
            }
        }
        harness.run_steps(2);
        let modes = &harness.state().analysis().expect("computed").modes;
        assert!(modes.iter().all(|mode| mode.is_undamped()), "{modes:?}");
        for bad in ["-0", "-inf", "inf", "NaN"] {
            assert!(
                harness.query_all_by_label(bad).next().is_none(),
                "{view:?} shows '{bad}'"
            );
        }
        assert!(
            harness.query_all_by_label_contains("e27").next().is_none()
                && harness.query_all_by_label_contains("e28").next().is_none(),
            "{view:?} shows the decay time of a rounding error"
        );
        let zeros = harness.query_all_by_label("0").count();
        assert!(
            zeros >= 4,
            "{view:?}: ζ = 0 for the four modes, found {zeros} zeros"
        );
        if view == View::Frf {
            assert_eq!(harness.query_all_by_label("∞ (undamped)").count(), 4);
        }
        assert!(
            harness
                .query_all_by_label_contains("Undamped mode")
                .next()
                .is_some(),
            "the status line names the undamped modes"
        );
    }
    let note = harness
        .state()
        .analysis()
        .unwrap()
        .notes
        .iter()
        .find(|note| note.text.contains("undamped"))
        .expect("a note on the undamped modes")
        .text
        .clone();
    for mode in [
        "pitch (",
        "bounce (",
        "front wheel hop (",
        "rear wheel hop (",
    ] {
        assert!(note.contains(mode), "{mode} in {note}");
    }
    // The wheel hops near √((k1 + k2)/m1)/2π = 6.93 Hz, the axle on its two springs.
    let hop_hz = ((220_000.0_f64 + 22_741.0) / 128.0).sqrt() / std::f64::consts::TAU;
    assert!(
        note.contains(&format!("front wheel hop ({hop_hz:.2}")),
        "{note}"
    );
    assert!(note.contains("modes are undamped (ζ = 0)"), "{note}");
    assert!(note.contains("grow without bound"), "{note}");
}
