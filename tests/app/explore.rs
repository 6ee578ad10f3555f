//! The design-space views, headless: the map fills (coarse, then full) in the frames that
//! follow, its pixels are the core's, a click sets both parameters; the trade-off draws its
//! designs and loads one on a click.

use egui_kittest::kittest::{by, Queryable as _};
use egui_kittest::Harness;
use fracride::app::{drawn_plots, FracrideApp, View};
use fracride::Params;

fn harness(view: View) -> Harness<'static, FracrideApp> {
    let mut harness = crate::laptop_app(200);
    harness.state_mut().set_view(view);
    harness
}

/// Steps until no caption says "computing" (each frame computes within its budget).
fn until_computed(harness: &mut Harness<'static, FracrideApp>) {
    for _ in 0..400 {
        harness.run_steps(1);
        if harness
            .query_all_by_label_contains("computing")
            .next()
            .is_none()
            && harness
                .query_all_by_label_contains("points")
                .next()
                .is_some()
        {
            return;
        }
    }
    panic!("the map or trade-off never finished");
}

fn click(harness: &mut Harness<'static, FracrideApp>, pos: egui::Pos2) {
    harness.hover_at(pos);
    harness.run_steps(1);
    harness.drag_at(pos);
    harness.run_steps(1);
    harness.drop_at(pos);
    harness.run_steps(2);
}

#[test]
fn the_map_fills_and_a_click_sets_both_parameters() {
    let mut harness = harness(View::Map);
    harness.run_steps(2);
    until_computed(&mut harness);
    assert!(harness
        .query_all_by_label_contains(
            "body bounce amplitude |zc| (m) steady state on the sinusoid, 128×128 points"
        )
        .next()
        .is_some());
    let plot = drawn_plots(&harness.ctx)
        .into_iter()
        .find(|plot| plot.name == "map")
        .expect("the map is drawn");
    assert!(
        plot.x_ticks.iter().filter(|t| !t.is_empty()).count() >= 3,
        "{:?}",
        plot.x_ticks
    );
    assert!(
        plot.y_ticks.iter().filter(|t| !t.is_empty()).count() >= 3,
        "{:?}",
        plot.y_ticks
    );
    // The middle of the map: 85 km/h, and on the logarithmic wavelength axis √(0.5 · 20) m.
    click(&mut harness, plot.rect.center());
    let params = *harness.state().params();
    assert!(
        (params.speed_kmh - 85.0).abs() < 3.0,
        "{}",
        params.speed_kmh
    );
    assert!(
        (params.wavelength_m - 10f64.sqrt()).abs() < 0.3,
        "{}",
        params.wavelength_m
    );
    assert_eq!(params.alpha, Params::default().alpha);
    // The link keeps the map's settings only where they differ from the defaults.
    assert!(!harness.state().state_fragment().contains("map="));
}

#[test]
fn a_click_on_a_map_sets_its_axes_parameters_without_recomputing_it() {
    let mut harness = harness(View::Map);
    // A random-road map: hundreds of milliseconds of computing, over several frames.
    harness
        .state_mut()
        .apply_link("view=map&map=alpha:0.1:1:48,h2:500:20000:48,awz-rms");
    harness.run_steps(2);
    until_computed(&mut harness);
    let plot = drawn_plots(&harness.ctx)
        .into_iter()
        .find(|plot| plot.name == "map")
        .expect("the map is drawn");
    let tab_before = harness.get_by_label("Trade-off").rect();
    click(&mut harness, plot.rect.center());
    let params = *harness.state().params();
    assert!((params.alpha - 0.55).abs() < 0.05, "{}", params.alpha);
    assert!((params.h2 - 10_250.0).abs() < 1500.0, "{}", params.h2);
    // Rounded to the sliders' precision: α to thousandths, h2 (logarithmic) to three digits.
    assert_eq!(params.alpha, (params.alpha * 1000.0).round() / 1000.0);
    assert_eq!(params.h2, (params.h2 / 100.0).round() * 100.0);
    // The h2 field's text stays as wide as before: the side panel and the tabs stay put.
    harness.run_steps(2);
    assert_eq!(harness.get_by_label("Trade-off").rect(), tab_before);
    for _ in 0..3 {
        harness.run_steps(1);
        assert!(harness
            .query_all_by_label_contains("48×48 points")
            .next()
            .is_some());
        assert!(
            harness
                .query_all_by_label_contains("points — computing")
                .next()
                .is_none(),
            "the click restarted the map"
        );
    }
}

#[test]
fn a_map_link_restores_its_settings_and_a_bad_one_says_why() {
    let mut harness = harness(View::Map);
    harness
        .state_mut()
        .apply_link("view=map&map=alpha:0.1:1:24,h2:500:20000:16:log,travel1-amplitude,contours");
    harness.run_steps(2);
    until_computed(&mut harness);
    assert!(harness
        .query_all_by_label_contains(
            "front suspension travel amplitude (m) steady state on the sinusoid, 24×16 points"
        )
        .next()
        .is_some());
    let fragment = harness.state().state_fragment();
    assert!(
        fragment.contains("map=alpha:0.1:1:24,h2:500:20000:16:log,travel1-amplitude,contours"),
        "{fragment}"
    );
    harness
        .state_mut()
        .apply_link("view=map&map=alpha:0:1:24,h2:1:2:3,zc-amplitude");
    harness.run_steps(2);
    assert!(harness
        .query_all_by_label_contains("the map keeps its settings: axis alpha:0:1:24: alpha = 0 is outside its valid range (0, 1]")
        .next()
        .is_some());
}

#[test]
fn the_trade_off_draws_its_front_and_a_click_loads_a_design() {
    let mut harness = harness(View::Pareto);
    harness.run_steps(2);
    until_computed(&mut harness);
    assert!(harness
        .query_all_by_label_contains("comfort / road-holding / rattle-space trade-off: 512 designs")
        .next()
        .is_some());
    let plot = drawn_plots(&harness.ctx)
        .into_iter()
        .find(|plot| plot.name == "pareto")
        .expect("the trade-off is drawn");
    // Scan the plot for a design under the pointer: its hover text says "click to load".
    let before = *harness.state().params();
    let mut loaded = false;
    'scan: for fx in 1..20 {
        for fy in 1..20 {
            let pos = plot.rect.min
                + egui::vec2(
                    plot.rect.width() * fx as f32 / 20.0,
                    plot.rect.height() * fy as f32 / 20.0,
                );
            harness.hover_at(pos);
            harness.run_steps(1);
            if harness
                .query_all_by_label_contains("(click to load)")
                .next()
                .is_some()
            {
                click(&mut harness, pos);
                loaded = true;
                break 'scan;
            }
        }
    }
    assert!(loaded, "no design found under the pointer");
    let after = *harness.state().params();
    assert_ne!(after, before);
    assert_eq!(after.h2, after.h4, "the pair is set together");
    assert_eq!(after.k2_n_per_m, after.k4_n_per_m);
    // The default trade-off is on the random road, the app starts on the sinusoid: it says so.
    assert_eq!(before.road_profile, fracride::RoadProfile::Sine);
    assert_eq!(after.road_profile, fracride::RoadProfile::Random);
    harness.run_steps(1);
    assert!(harness
        .query_all_by_label_contains("Road profile set to random (ISO 8608) (was sinusoid (paper))")
        .next()
        .is_some());
}

#[test]
fn the_map_names_its_metric_in_words_and_its_lines_in_a_legend() {
    let mut harness = harness(View::Map);
    harness.run_steps(2);
    // The metric's box: its name the label, its choice the value.
    assert!(harness
        .query_all(by().predicate(|node| {
            node.value().as_deref() == Some("body bounce amplitude |zc| (m), sinusoid")
        }))
        .next()
        .is_some());
    for text in [
        "v/l = f_n: the modes' resonance ridges (f_n = ",
        "l = (a+b)/n: rear input in phase, no pitch",
        "l = (a+b)/(n+½): rear input in antiphase, no bounce",
        "current parameters",
    ] {
        assert!(
            harness.query_all_by_label_contains(text).next().is_some(),
            "{text}"
        );
    }
    assert!(harness.query_all_by_label("zc-amplitude").next().is_none());
    // The lift-off contour is named where it is drawn.
    harness
        .state_mut()
        .apply_link("view=map&map=speed-kmh:20:150:16,wavelength:0.5:20:16:log,tire-load1-ratio");
    harness.run_steps(2);
    assert!(harness
        .query_all_by_label_contains("lift-off: dynamic tire load = static load")
        .next()
        .is_some());
}

#[test]
fn on_the_random_road_the_map_says_the_wavelength_does_not_apply() {
    let mut harness = harness(View::Map);
    harness
        .state_mut()
        .apply_link("view=map&map=speed-kmh:20:150:8,wavelength:0.5:20:8:log,awz-rms");
    harness.run_steps(2);
    assert!(harness
        .query_all_by_label_contains(
            "Road wavelength (l) does not apply on the ISO 8608 random road"
        )
        .next()
        .is_some());
    // Nor do the sinusoid's lines.
    assert!(harness
        .query_all_by_label_contains("rear input in phase")
        .next()
        .is_none());
}
