//! The shareable URL state in the headless app: round trips of the parameters, the view, the
//! sweep and the pin; every kind of malformed entry; the note about them, short and out of the
//! way. (The fuzz of arbitrary fragments is `link_fuzz`, the round trip of random valid
//! states `link_round_trip`.)

use crate::teaching::{harness_with, opened_with};
use egui::accesskit::Role;
use egui_kittest::kittest::{NodeT as _, Queryable as _};
use egui_kittest::Harness;
use fracride::app::url_state::{
    fragment, link_fragment, parse_fragment, short_number, IgnoredReason, LinkState,
    MAX_SIGNIFICANT_DIGITS,
};
use fracride::app::{FracrideApp, StartOptions, View};
use fracride::model::params::PARAMS;
use fracride::{ParamId, Params, RearInput};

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
    // Two of a kind share a line.
    assert!(
        note.contains("2 entries that are not numbers: beta=abc, m=NaN"),
        "{note}"
    );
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

/// The app opened with `link` in a window of `size`.
fn harness_sized(link: &str, size: egui::Vec2) -> Harness<'static, FracrideApp> {
    let mut harness = Harness::builder()
        .with_size(size)
        .with_max_steps(40)
        .build_ui_state(|ui, app: &mut FracrideApp| app.ui(ui), opened_with(link));
    harness.run();
    harness
}

#[test]
fn a_long_repetitive_link_gives_a_short_grouped_note() {
    let link = "alpha=0.5&".repeat(2000);
    assert_eq!(link.len(), 20_000);
    let restored = parse_fragment(&link);
    let lines = restored.note_lines();
    assert_eq!(lines.len(), 2, "{lines:?}");
    assert!(
        lines[0].contains("the link is 20 000 characters long; only its first 4096 were read"),
        "{}",
        lines[0]
    );
    // 409 whole entries of 10 bytes fit under the cap; the first is used, 408 are duplicates.
    assert!(
        lines[1].contains("408 duplicate entries (alpha)"),
        "{}",
        lines[1]
    );
    assert_eq!(restored.params.alpha, 0.5);
    // Every kind of reason still gets its own line, each entry quoted at most 40 characters.
    let long_key = "x".repeat(300);
    let restored = parse_fragment(&format!(
        "{long_key}=1&colour=red&beta=abc&m=NaN&alpha=7&k2=-1&k4=0&m1=0&road=gravel"
    ));
    let lines = restored.note_lines();
    assert_eq!(lines.len(), 4, "{lines:?}");
    assert!(lines[0].starts_with(&format!(
        "ignored 2 entries with an unknown key: {}…",
        "x".repeat(40)
    )));
    assert!(lines[1].contains("ignored 2 entries that are not numbers: beta=abc, m=NaN"));
    assert!(lines[2].contains(
        "ignored 4 entries out of range: alpha=7 (out of range, valid range (0, 1]), k2=-1"
    ));
    assert!(lines[2].ends_with(", …"), "{}", lines[2]);
    assert!(lines[3].contains("road=gravel: unknown option"));
}

/// A link with one entry of every kind of problem, and 20 000 characters long.
fn monster_link() -> String {
    let bad =
        "colour=red&k2&beta=abc&alpha=7&road=gravel&view=graphs&sweep=size:1&pin=alpha&study=spped";
    format!("{bad}&{}", "alpha=0.5&".repeat(2000))
}

#[test]
fn the_link_note_stays_small_with_its_dismiss_button_on_screen() {
    for size in [egui::vec2(1280.0, 800.0), egui::vec2(390.0, 844.0)] {
        let harness = harness_sized(&monster_link(), size);
        let note = harness.state().link_note().expect("a note");
        assert!(note.contains("only its first 4096 were read"), "{note}");
        let dismiss = harness.get_by_label("Dismiss").rect();
        let screen = egui::Rect::from_min_size(egui::Pos2::ZERO, size);
        assert!(
            screen.contains_rect(dismiss),
            "{size:?}: Dismiss at {dismiss:?}"
        );
        // The note sits at the bottom of the views, its lines in a bounded area: its top (the
        // Dismiss button) is near the bottom of the window whatever the number of lines.
        assert!(
            dismiss.top() > size.y - 300.0,
            "{size:?}: the note reaches up to {}",
            dismiss.top()
        );
    }
}

#[test]
fn dismiss_and_escape_hide_the_link_note() {
    let mut harness = harness_with(opened_with("#beta=2"));
    assert!(harness
        .query_by_label_contains("beta=2: out of range")
        .is_some());
    harness.key_press(egui::Key::Escape);
    harness.run();
    assert!(harness.state().link_note().is_none());
    assert!(harness
        .query_by_label_contains("beta=2: out of range")
        .is_none());
    let mut harness = harness_with(opened_with("#beta=2"));
    harness.get_by_label("Dismiss").click();
    harness.run();
    assert!(harness.state().link_note().is_none());
    // The state the link restored stays.
    assert_eq!(harness.state().params().beta, 0.5);
}

#[test]
fn an_unknown_study_is_named_with_the_valid_ones() {
    let harness = harness_with(opened_with("#study=spped"));
    let note = harness.state().link_note().expect("a note");
    assert!(
        note.contains("study=spped: unknown study, one of alpha, "),
        "{note}"
    );
    for known in [
        "suspension-stiffness",
        "speed",
        "wavelength",
        "validation",
        "hysteresis",
    ] {
        assert!(note.contains(known), "{known}: {note}");
    }
    assert!(harness.query_by_label_contains("study=spped").is_some());
    // A known study leaves no note.
    let harness = harness_with(FracrideApp::new(StartOptions {
        study: Some("speed".to_owned()),
        link: Some("#study=speed".to_owned()),
        ..StartOptions::default()
    }));
    assert!(harness.state().link_note().is_none());
}

#[test]
fn opening_a_bad_link_moves_no_control() {
    let plain = harness_with(FracrideApp::default());
    let noted = harness_with(opened_with(&monster_link()));
    assert!(noted.state().link_note().is_some());
    for label in ["Front suspension stiffness k2", "Tire order β"] {
        assert_eq!(
            plain.get_by_role_and_label(Role::Slider, label).rect(),
            noted.get_by_role_and_label(Role::Slider, label).rect(),
            "{label}"
        );
    }
    for label in ["FRF", "Copy link", "Paper studies"] {
        assert_eq!(
            plain.get_by_label(label).rect(),
            noted.get_by_label(label).rect(),
            "{label}"
        );
    }
}

#[test]
fn view_sweep_and_pin_round_trip_through_the_fragment() {
    let params = Params {
        alpha: 0.7,
        ..Params::default()
    };
    let mut sweep = fracride::app::SweepSettings {
        enabled: true,
        param: ParamId::K2,
        count: 2,
        both_axles: true,
        ..fracride::app::SweepSettings::default()
    };
    sweep.values[..2].copy_from_slice(&[10_000.0, 20_000.0]);
    let pinned = Params {
        alpha: 1.0,
        beta: 1.0,
        ..params
    };
    let state = LinkState {
        params,
        view: View::Frf,
        sweep: Some(sweep.clone()),
        pin: Some(pinned),
        map: None,
        compare: None,
    };
    let text = link_fragment(&state);
    assert_eq!(
        text,
        "alpha=0.7&view=frf&sweep=k2+k4:10000,20000&pin=alpha:1,beta:1"
    );
    let restored = parse_fragment(&text);
    assert!(restored.ignored.is_empty(), "{:?}", restored.ignored);
    assert_eq!(restored.params, params);
    assert_eq!(restored.view, Some(View::Frf));
    let back = restored.sweep.expect("a sweep");
    assert_eq!(
        (back.param, back.count, back.both_axles),
        (ParamId::K2, 2, true)
    );
    assert_eq!(back.targets(&params), sweep.targets(&params));
    assert_eq!(restored.pin, Some(pinned));

    // One axle only; a pin of the very parameters shown; the defaults write nothing.
    let one_axle = fracride::app::SweepSettings {
        both_axles: false,
        ..sweep.clone()
    };
    let state = LinkState {
        params: Params::default(),
        view: View::Time,
        sweep: Some(one_axle.clone()),
        pin: Some(Params::default()),
        map: None,
        compare: None,
    };
    let text = link_fragment(&state);
    assert_eq!(text, "sweep=k2:10000,20000&pin");
    let restored = parse_fragment(&text);
    assert_eq!(restored.sweep.map(|s| s.both_axles), Some(false));
    assert_eq!(restored.pin, Some(Params::default()));
    assert_eq!(link_fragment(&LinkState::of_params(Params::default())), "");

    // Every view by its key, the keys all different.
    for view in View::ALL {
        assert_eq!(View::from_key(view.key()), Some(view));
        let restored = parse_fragment(&format!("view={}", view.key()));
        assert_eq!(restored.view, Some(view));
        assert!(
            View::ALL
                .iter()
                .filter(|other| other.key() == view.key())
                .count()
                == 1
        );
    }
}

#[test]
fn each_bad_state_entry_gives_its_note() {
    let restored = parse_fragment(
        "view=graphs&sweep=colour:1,2&sweep=k2+k3:1000&sweep=alpha:0.3,2,0.7,1,0.9&pin=alpha&pin=alpha:7&pin=beta:0.9",
    );
    let reasons: Vec<&IgnoredReason> = restored.ignored.iter().map(|i| &i.reason).collect();
    assert!(matches!(reasons[0], IgnoredReason::UnknownView));
    assert!(matches!(reasons[1], IgnoredReason::UnknownSweepParameter));
    // k3 is not k2's counterpart (k4 is).
    assert!(matches!(reasons[2], IgnoredReason::UnknownSweepParameter));
    assert!(matches!(
        reasons[3],
        IgnoredReason::TooManySweepValues { count: 5 }
    ));
    assert!(
        matches!(reasons[4], IgnoredReason::SweepValueOutOfRange { value, .. } if value == "2")
    );
    assert!(matches!(reasons[5], IgnoredReason::MalformedPin { .. }));
    assert!(matches!(reasons[6], IgnoredReason::MalformedPin { .. }));
    // The third sweep is used (its first four values, less the one out of range), and the
    // last pin; the bad view leaves the default one.
    assert_eq!(reasons.len(), 7, "{reasons:?}");
    assert_eq!(restored.view, None);
    let sweep = restored.sweep.clone().expect("the usable sweep");
    assert_eq!(sweep.param, ParamId::Alpha);
    assert_eq!(&sweep.values[..sweep.count], &[0.3, 0.7, 1.0]);
    assert_eq!(restored.pin.map(|pin| pin.beta), Some(0.9));
    let note = restored.note().expect("a note");
    for expected in [
        "view=graphs: unknown view, one of time, phase, spectra, frf, comfort, iso, loads, modes, payload, hysteresis, validation, map, pareto, fit",
        "ignored 2 sweeps of an unknown parameter: sweep=colour:1,2, sweep=k2+k3:1000",
        "5 sweep values, the first 4 are used",
        "sweep value 2 is out of range, valid range (0, 1]",
        "pin=alpha (no pinned run: \"alpha\" is not of the form key:value)",
        "pin=alpha:7 (no pinned run: alpha:7: out of range, valid range (0, 1])",
    ] {
        assert!(note.contains(expected), "{expected}\n{note}");
    }
    // Too many values, all of them valid: the first four.
    let restored = parse_fragment("sweep=speed-kmh:10,20,30,40,50,60");
    let sweep = restored.sweep.expect("a sweep");
    assert_eq!(&sweep.values[..sweep.count], &[10.0, 20.0, 30.0, 40.0]);
    // A pin whose values are each valid but not together: no ghost, and why.
    let restored = parse_fragment("pin=dt:0.05");
    assert_eq!(restored.pin, None);
    assert!(restored
        .note()
        .is_some_and(|note| note.contains("together are not valid")));
}

#[test]
fn a_link_opens_the_frf_view_with_four_sweep_curves() {
    let mut harness = harness_with(opened_with("#view=frf&sweep=alpha:0.3,0.5,0.7,1"));
    for _ in 0..10 {
        harness.run();
        if harness.state().settled() {
            break;
        }
    }
    let app = harness.state();
    assert!(app.link_note().is_none(), "{:?}", app.link_note());
    assert_eq!(app.view(), View::Frf);
    assert!(app.sweep().enabled);
    assert_eq!(app.sweep().param, ParamId::Alpha);
    assert_eq!(app.sweep_curve_count(), 4);
    assert!(harness
        .query_by_label_contains("Complex natural frequencies")
        .is_some());
    assert_eq!(app.state_fragment(), "view=frf&sweep=alpha:0.3,0.5,0.7,1");
}

#[test]
fn a_pinned_link_shows_the_ghost() {
    let mut harness = harness_with(opened_with("#alpha=0.7&pin=alpha:1,beta:1"));
    let app = harness.state();
    let expected = Params {
        alpha: 1.0,
        beta: 1.0,
        ..Params::default()
    };
    assert_eq!(app.pinned_params(), Some(&expected));
    assert_eq!(app.params().alpha, 0.7);
    assert_eq!(app.state_fragment(), "alpha=0.7&pin=alpha:1,beta:1");
    let clear = harness.get_by_label("Clear pin");
    assert!(!clear.accesskit_node().is_disabled());
    harness.state_mut().set_view(View::Comfort);
    harness.run();
    assert!(harness.query_by_label_contains("pinned: max a_v").is_some());
    // Pinning from the panel puts the pin into the link: the current run, unchanged.
    harness.get_by_label("Pin current run").click();
    harness.run();
    assert_eq!(
        harness.state().state_fragment(),
        "alpha=0.7&view=comfort&pin"
    );
}
