//! The Fit panel, headless: the shipped example fitted and drawn, its Kelvin element put into
//! the car, files dropped onto the window (a bad one refused with its line and column, the
//! panel and the car unchanged), a rig record's force–displacement loops, and both
//! suspensions fitted from two data sets with one order.

use egui_kittest::kittest::Queryable as _;
use egui_kittest::Harness;
use fracride::app::{drawn_plots, FracrideApp, View};
use fracride::Params;
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// A file dropped onto the window, as the native window system hands it over.
#[derive(Debug)]
struct DroppedCsv {
    path: PathBuf,
    bytes: Vec<u8>,
}

impl egui::DroppedFile for DroppedCsv {
    fn path(&self) -> &Path {
        &self.path
    }

    fn bytes(&self) -> Result<Vec<u8>, String> {
        Ok(self.bytes.clone())
    }
}

fn fit_panel() -> Harness<'static, FracrideApp> {
    let mut harness = crate::laptop_app(40);
    harness.state_mut().set_view(View::Fit);
    harness.run();
    harness
}

/// The Fit panel in a window tall enough for both data sets' tables and plots.
fn tall_fit_panel() -> Harness<'static, FracrideApp> {
    let mut harness = crate::app_in_window(egui::vec2(1400.0, 6000.0), 40);
    harness.state_mut().set_view(View::Fit);
    harness.run();
    harness
}

/// Picks `option` in the `nth` combo box labelled `combo`.
fn choose(harness: &mut Harness<'static, FracrideApp>, combo: &str, nth: usize, option: &str) {
    harness
        .query_all_by_label(combo)
        .nth(nth)
        .unwrap_or_else(|| panic!("no combo box {combo} number {nth}"))
        .click();
    harness.run();
    // The popup's entry is the last node of that name (the combo box may show it too).
    harness
        .query_all_by_label(option)
        .last()
        .unwrap_or_else(|| panic!("no entry {option}"))
        .click();
    harness.run();
}

fn plot_names(harness: &Harness<'static, FracrideApp>) -> Vec<String> {
    drawn_plots(&harness.ctx)
        .into_iter()
        .map(|p| p.name)
        .collect()
}

fn drop_file(harness: &mut Harness<'static, FracrideApp>, name: &str, text: &str) {
    harness.input_mut().dropped_files.push(Arc::new(DroppedCsv {
        path: PathBuf::from(name),
        bytes: text.as_bytes().to_vec(),
    }));
    harness.run();
}

#[test]
fn the_example_is_fitted_drawn_and_its_kelvin_element_goes_into_the_car() {
    let mut harness = fit_panel();
    let names: Vec<String> = drawn_plots(&harness.ctx)
        .into_iter()
        .map(|p| p.name)
        .collect();
    assert!(names.iter().any(|n| n == "fit K'") && names.iter().any(|n| n == "fit K''"));
    assert!(harness.query_by_label("chosen by AIC").is_some());
    assert!(harness
        .query_all_by_label_contains("k_n_per_m = ")
        .next()
        .is_some());
    harness.get_by_label("Use in the car").click();
    harness.run();
    let params = *harness.state().params();
    // The example's recipe: k = 21000 N/m, h = 3500 N·s^α/m, α = 0.6 with 1 % noise.
    assert!(
        (params.k2_n_per_m - 21000.0).abs() < 1000.0,
        "{}",
        params.k2_n_per_m
    );
    assert!((params.h2 - 3500.0).abs() < 300.0, "{}", params.h2);
    assert!((params.alpha - 0.6).abs() < 0.03, "{}", params.alpha);
    // Only the front suspension and the shared order change.
    let default = Params::default();
    assert_eq!(
        (params.k4_n_per_m, params.h4, params.beta),
        (default.k4_n_per_m, default.h4, default.beta)
    );
}

#[test]
fn a_bad_dropped_file_is_refused_with_its_place_and_changes_nothing() {
    let mut harness = fit_panel();
    drop_file(
        &mut harness,
        "bad.csv",
        "f_hz,storage_n_per_m,loss_n_per_m\n1,100,10\n2,NaN,20\n3,100,30\n",
    );
    assert!(harness
        .query_by_label_contains("bad.csv: line 3, column storage_n_per_m")
        .is_some());
    assert!(harness
        .query_by_label_contains("Loaded: fractional-damper.csv")
        .is_some());
    assert_eq!(*harness.state().params(), Params::default());
    // A good file replaces the example and clears the message.
    let spring = "f_hz,storage_n_per_m,loss_n_per_m\n1,20000,600\n2,20000,1200\n4,20000,2400\n8,20000,4800\n";
    drop_file(&mut harness, "dashpot.csv", spring);
    assert!(harness
        .query_by_label_contains("Loaded: dashpot.csv")
        .is_some());
    assert!(harness.query_by_label_contains("bad.csv").is_none());
}

#[test]
fn a_rig_record_is_drawn_as_its_measured_and_fitted_loops() {
    let mut harness = tall_fit_panel();
    assert!(!plot_names(&harness)
        .iter()
        .any(|n| n.starts_with("fit loop")));
    choose(&mut harness, "example", 0, "viscous-damper.csv");
    let names = plot_names(&harness);
    assert!(names.iter().any(|n| n == "fit loop"), "{names:?}");
    // The first of its eight tests, then the last, whose force is twelve times as large.
    let ticks = |harness: &Harness<'static, FracrideApp>| {
        drawn_plots(&harness.ctx)
            .into_iter()
            .find(|p| p.name == "fit loop")
            .map(|p| p.y_ticks)
    };
    let first = ticks(&harness);
    choose(&mut harness, "rig test", 0, "test 8 at 20.000 Hz");
    let last = ticks(&harness);
    assert!(
        first.is_some() && last.is_some() && first != last,
        "{first:?} {last:?}"
    );
    assert!(harness
        .query_by_label_contains("How its 8 rig tests were reduced")
        .is_some());
}

#[test]
fn both_suspensions_are_fitted_with_one_order_and_go_into_the_car_together() {
    let mut harness = tall_fit_panel();
    choose(&mut harness, "Position", 0, "suspensions");
    assert!(harness.query_by_label("Front data set").is_some());
    assert!(harness.query_by_label("Rear data set").is_some());
    assert!(harness.query_by_label("joint").is_some());
    let names = plot_names(&harness);
    for name in [
        "fit K' (joint)",
        "fit K'' (joint)",
        "fit K' (rear)",
        "fit loop (rear)",
    ] {
        assert!(names.iter().any(|n| n == name), "{name} not in {names:?}");
    }
    harness.get_by_label("Use in the car").click();
    harness.run();
    let params = *harness.state().params();
    // The examples' recipes: front k = 21000, h = 3500; rear k = 18000, h = 2800; α = 0.6.
    let close = |value: f64, truth: f64, within: f64| (value - truth).abs() < within * truth;
    assert!(
        close(params.k2_n_per_m, 21000.0, 0.05),
        "{}",
        params.k2_n_per_m
    );
    assert!(close(params.h2, 3500.0, 0.05), "{}", params.h2);
    assert!(
        close(params.k4_n_per_m, 18000.0, 0.05),
        "{}",
        params.k4_n_per_m
    );
    assert!(close(params.h4, 2800.0, 0.05), "{}", params.h4);
    assert!(close(params.alpha, 0.6, 0.02), "{}", params.alpha);
    assert_eq!(params.beta, Params::default().beta);
    assert!(harness
        .query_by_label_contains(
            "fractional-damper.csv and fractional-damper-rear.csv is in the car"
        )
        .is_some());
}

#[test]
fn a_file_dropped_for_the_rear_data_set_replaces_only_it() {
    let mut harness = tall_fit_panel();
    choose(&mut harness, "Position", 0, "suspensions");
    harness.get_by_label("rear").click();
    harness.run();
    let spring = "f_hz,storage_n_per_m,loss_n_per_m\n1,20000,600\n2,20000,1200\n4,20000,2400\n8,20000,4800\n";
    drop_file(&mut harness, "dashpot.csv", spring);
    assert!(harness
        .query_by_label_contains("Loaded: fractional-damper.csv")
        .is_some());
    assert!(harness
        .query_by_label_contains("Loaded: dashpot.csv")
        .is_some());
    assert!(harness
        .query_by_label_contains("Loaded: fractional-damper-rear.csv")
        .is_none());
}

#[test]
fn a_viscous_dampers_fit_goes_into_the_car_at_order_one() {
    let mut harness = tall_fit_panel();
    choose(&mut harness, "example", 0, "viscous-damper.csv");
    // Its Kelvin fit's α is a hair above 1, which the car refuses, with the value readable.
    assert!(harness
        .query_by_label_contains("the fitted α = 1.00041 is outside the car's valid range (0, 1]")
        .is_some());
    harness.get_by_label("Use the viscous fit").click();
    harness.run();
    let params = *harness.state().params();
    // The recipe: k = 15000 N/m, c = 1500 N·s/m.
    assert!(
        (params.k2_n_per_m - 15000.0).abs() < 100.0,
        "{}",
        params.k2_n_per_m
    );
    assert!((params.h2 - 1500.0).abs() < 10.0, "{}", params.h2);
    assert_eq!(params.alpha, 1.0);
    assert!(harness
        .query_by_label_contains("The viscous fit of viscous-damper.csv is in the car, at order 1")
        .is_some());
}
