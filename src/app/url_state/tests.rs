//! The link parser's unit tests: the cap, numbers, repeated and conflicting entries.

use super::*;

#[test]
fn the_cap_cuts_at_the_last_whole_entry_and_a_char_boundary() {
    // 409 whole entries of 10 bytes end at byte 4090; the 410th is cut by the cap.
    let long = "alpha=0.5&".repeat(2000);
    let (read, cut) = capped(&long);
    assert!(cut);
    assert_eq!(read.len(), 4089);
    assert!(read.ends_with("alpha=0.5"));
    // A multi-byte character across the cap and no `&` before it: nothing is read.
    let wide = "é".repeat(3000);
    assert_eq!(capped(&wide), ("", true));
    // An `&` exactly at the cap keeps every byte before it.
    let exact = format!("{}&alpha=0.7", "x".repeat(MAX_FRAGMENT_BYTES));
    assert_eq!(capped(&exact).0.len(), MAX_FRAGMENT_BYTES);
}

#[test]
fn a_pin_beside_the_comparison_is_named_as_not_used() {
    let restored = parse_fragment("compare=viscous-equivalent:bounce&pin=alpha:1");
    assert_eq!(
        (restored.compare, restored.pin),
        (Some(Matching::Bounce), None)
    );
    let [Ignored { entry, reason }] = &restored.ignored[..] else {
        panic!("{:?}", restored.ignored);
    };
    assert_eq!(entry, "pin=alpha:1");
    assert!(
        reason.text().contains("comparison pins its own run"),
        "{reason:?}"
    );
}

#[test]
fn a_second_study_is_reported_and_a_long_reason_is_cut() {
    let restored = parse_fragment("study=speed&study=alpha");
    assert_eq!(restored.flags.study.as_deref(), Some("speed"));
    assert_eq!(restored.ignored[0].reason, IgnoredReason::Duplicate);
    let metric = "x".repeat(4000);
    let restored = parse_fragment(&format!("map=alpha:0.1:1:8,h2:100:2000:8,{metric}"));
    let lines = restored.note_lines();
    assert!(!lines.is_empty());
    assert!(
        lines.iter().all(|line| line.chars().count() < 400),
        "{lines:?}"
    );
}

#[test]
fn numbers_read_finite_and_without_a_negative_zero() {
    assert_eq!(parse_number("-0").map(f64::is_sign_positive), Some(true));
    assert_eq!(parse_number("1e309"), None);
    assert_eq!(parse_number("NaN"), None);
    assert_eq!(parse_number("0.75"), Some(0.75));
}
