//! The Fit panel, headless: the shipped example fitted and drawn, its Kelvin element put into
//! the car, and files dropped onto the window (a bad one refused with its line and column,
//! the panel and the car unchanged).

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
