//! The status line's unit tests: its summary, warnings and their grouping.

use super::*;
use crate::analysis::recompute::Analyzer;
use crate::Params;

fn lift_off(front_s: f64) -> Warning {
    Warning {
        kind: WarningKind::TireLiftOff,
        brief: format!("front from {front_s:.2} s"),
        text: "the full sentence".to_owned(),
        bound: Some(Bound {
            prefix: "on the road up to A = ",
            value: 0.01 * (1.0 + front_s),
            unit: " m",
        }),
    }
}

#[test]
fn four_runs_with_lift_off_share_one_line_naming_the_count() {
    let alarm = Warning {
        kind: WarningKind::ShortWindow,
        brief: "t_end = 20 s".to_owned(),
        text: "the window".to_owned(),
        bound: None,
    };
    let runs: Vec<(String, Vec<Warning>)> = [0.1, 0.2, 0.3, 0.4]
        .into_iter()
        .enumerate()
        .map(|(k, t)| {
            let mut found = vec![lift_off(t)];
            if k == 0 {
                found.push(alarm.clone());
            }
            (format!("α = {k}"), found)
        })
        .collect();
    let groups = group(&runs);
    // The alarm first, although it was found after the note.
    let kinds: Vec<_> = groups.iter().map(|group| group.kind).collect();
    assert_eq!(kinds, [WarningKind::ShortWindow, WarningKind::TireLiftOff]);
    assert_eq!(groups[1].runs.len(), 4);
    assert_eq!(
        groups[1].headline(true),
        "Note, tire lift-off in 4 runs: front from 0.10 s (α = 0) …; on the road up to \
         A = 0.011–0.014 m"
    );
    assert_eq!(
        groups[0].headline(true),
        "Transient not settled in 1 run: t_end = 20 s (α = 0)"
    );
    // Without a sweep, no count and no name.
    let single = group(&runs[..1]);
    assert_eq!(
        single[1].headline(false),
        "Note, tire lift-off: front from 0.10 s; on the road up to A = 0.011 m"
    );
}

#[test]
fn rounding_down_keeps_the_bound_on_the_safe_side() {
    assert_eq!(floor_significant(0.038_97, 2), 0.038);
    assert_eq!(floor_significant(0.038, 2), 0.038);
    assert_eq!(floor_significant(1234.0, 2), 1200.0);
    assert_eq!(floor_significant(f64::INFINITY, 2), f64::INFINITY);
}

#[test]
fn the_default_case_lifts_off_as_a_note_with_a_smaller_safe_amplitude() {
    let analysis = Analyzer::new().analyze(&Params::default()).unwrap();
    let found = warnings(&analysis);
    let note = found
        .iter()
        .find(|warning| warning.kind == WarningKind::TireLiftOff)
        .expect("the paper's case lifts a tire");
    assert!(!note.kind.is_alarm());
    assert!(
        note.text.contains("this linear model keeps it on"),
        "{}",
        note.text
    );
    assert!(note.text.contains("paper's own case"), "{}", note.text);
    let bound = note.bound.expect("the sinusoid names an amplitude");
    // A lift-off at 0.1 m puts the amplitude that avoids it below 0.1 m; the loads are
    // finite, so it is above zero. (Its exact value is checked against the solver in
    // `tests/solver/beyond_paper.rs`.)
    assert!(bound.value > 0.0 && bound.value < 0.1, "{bound:?}");
    assert!(note
        .text
        .contains(&format!("A = {} m at 70 km/h", format_value(bound.value))));
    // The steady oscillation at 0.1 m stays within the static loads (checked against the
    // settled time response in `tests/solver/beyond_paper.rs`): the lift-off is the start-up's.
    assert!(note.brief.ends_with("start-up only"), "{}", note.brief);
    // The time-domain note is not told twice.
    assert_eq!(
        found
            .iter()
            .filter(|warning| warning.kind == WarningKind::TireLiftOff)
            .count(),
        1
    );
}
