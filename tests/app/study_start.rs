//! A paper study starts clean: a pinned run or a compared viscous equivalent from before is
//! not drawn among the study's four runs.

use egui_kittest::kittest::Queryable as _;
use egui_kittest::Harness;
use fracride::app::FracrideApp;

fn settle(harness: &mut Harness<'static, FracrideApp>) {
    for _ in 0..20 {
        harness.run();
        if harness.state().settled() {
            break;
        }
    }
}

fn load_speed_study(harness: &mut Harness<'static, FracrideApp>) {
    harness.get_by_label("Paper studies").click();
    harness.run();
    harness.get_by_label("Speed v (Figs. 27–30)").click();
    settle(harness);
}

#[test]
fn a_study_starts_without_the_pinned_or_compared_run_of_before() {
    for before in ["Viscous equivalent", "Pin current run"] {
        let mut harness = crate::laptop_app(40);
        harness.get_by_label(before).click();
        settle(&mut harness);
        let names = harness.state().drawn_run_names();
        assert_eq!(names.len(), 2, "{before}: {names:?}");
        load_speed_study(&mut harness);
        let names = harness.state().drawn_run_names();
        assert_eq!(
            names.len(),
            4,
            "{before}: the study's four runs only, {names:?}"
        );
        assert!(
            names.iter().all(|name| name.starts_with("v = ")),
            "{before}: {names:?}"
        );
        assert!(harness.state().pinned_params().is_none());
    }
}
