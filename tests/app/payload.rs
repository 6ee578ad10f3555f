//! The Payload view and the Modes view's locus: both come from the compute worker's jobs (in
//! place here), and what they show is the solver's numbers.

use egui_kittest::kittest::Queryable as _;
use fracride::analysis::damping::load::{load_sweep, verdict};
use fracride::app::View;
use fracride::Params;

/// Steps the app until it is still (the Modes view animates, so it never is: a bound).
fn settle(harness: &mut egui_kittest::Harness<'static, fracride::app::FracrideApp>) {
    for _ in 0..80 {
        harness.run_steps(1);
        if harness.state().settled() {
            break;
        }
    }
    harness.run_steps(2);
}

#[test]
fn the_payload_view_shows_the_sweeps_verdict_and_its_plots() {
    let mut harness = crate::laptop_app(40);
    harness.state_mut().set_view(View::Payload);
    settle(&mut harness);
    let payloads: Vec<f64> = (0..17).map(|k| 25.0 * k as f64).collect();
    let curves = load_sweep(&Params::default().check_ranges().unwrap(), &payloads).unwrap();
    let expected = verdict(&curves);
    assert!(expected.contains("4.4 %"), "{expected}");
    assert!(
        harness.query_all_by_label(&expected).next().is_some(),
        "the view states the verdict: {expected}"
    );
    let plots = fracride::app::drawn_plots(&harness.ctx);
    for id in [
        "payload plot 0",
        "payload plot 3",
        "single mass plot 0",
        "single mass plot 1",
    ] {
        assert!(
            plots.iter().any(|plot| plot.name == id),
            "{id} is drawn: {:?}",
            plots.iter().map(|plot| &plot.name).collect::<Vec<_>>()
        );
    }
}

#[test]
fn the_modes_view_draws_a_locus_over_the_payload() {
    let mut harness = crate::laptop_app(40);
    harness.state_mut().set_view(View::Modes);
    settle(&mut harness);
    harness.get_by_label("Root locus against").click();
    harness.run_steps(2);
    harness.get_by_label("m_p (kg)").click();
    settle(&mut harness);
    assert!(
        harness
            .query_all_by_label_contains("the traces follow m_p (kg) from 0 (open) to 1000")
            .next()
            .is_some(),
        "the caption names the payload's range"
    );
}

#[test]
fn a_link_with_the_payload_outside_the_wheelbase_says_so_and_keeps_a_valid_car() {
    let mut harness = crate::laptop_app(40);
    harness
        .state_mut()
        .apply_link("payload=200&payload-position=2.5");
    settle(&mut harness);
    let params = *harness.state().params();
    assert!(params.check_ranges().is_ok(), "{params:?}");
    assert!(
        harness
            .query_all_by_label_contains("outside the wheelbase")
            .next()
            .is_some(),
        "the page says why"
    );
}
