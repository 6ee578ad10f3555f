//! Typed values, headless: a value applies when committed, Escape gives it up, a refused
//! value says why and its field returns to the last valid value, sweep values are checked on
//! commit, a refusal moves no control, and a payload outside the wheelbase is refused.

use crate::kittest::harness;
use egui::accesskit::Role;
use egui_kittest::kittest::Queryable as _;
use egui_kittest::Harness;
use fracride::app::FracrideApp;

/// Types `text` into the field labelled `label` as a person does: focus it (which selects the
/// shown value, so typing replaces it), one character per frame, then Enter.
fn type_into(harness: &mut Harness<'static, FracrideApp>, label: &str, text: &str) {
    type_keys(harness, label, text);
    harness.key_press(egui::Key::Enter);
    harness.run();
}

/// Like [`type_into`], without the Enter: the edit stays open.
fn type_keys(harness: &mut Harness<'static, FracrideApp>, label: &str, text: &str) {
    harness
        .get_by_role_and_label(Role::TextInput, label)
        .focus();
    harness.run();
    for character in text.chars() {
        harness
            .get_by_role_and_label(Role::TextInput, label)
            .type_text(&character.to_string());
        harness.run();
    }
}

/// What the field labelled `label` shows.
fn field_text(harness: &Harness<'static, FracrideApp>, label: &str) -> String {
    harness
        .get_by_role_and_label(Role::TextInput, label)
        .value()
        .unwrap_or_default()
}

#[test]
fn a_typed_value_applies_when_committed_not_at_each_keystroke() {
    let mut harness = harness();
    // Half typed, `0` and `0.` are not values anyone meant: nothing is applied or refused.
    type_keys(&mut harness, "Suspension order α", "0.7");
    assert_eq!(harness.state().params().alpha, 0.5);
    assert_eq!(harness.state().refused_message(), None);
    assert_eq!(field_text(&harness, "Suspension order α"), "0.7");
    harness
        .get_by_role_and_label(Role::TextInput, "Suspension order α")
        .type_text("5");
    harness.run();
    harness.key_press(egui::Key::Enter);
    harness.run();
    assert_eq!(harness.state().params().alpha, 0.75);
    assert_eq!(field_text(&harness, "Suspension order α"), "0.75");

    type_into(&mut harness, "Tire order β", "0.75");
    assert_eq!(harness.state().params().beta, 0.75);
    // A range that excludes 0: the first keystroke `0` used to be refused.
    type_into(&mut harness, "Front suspension stiffness k2", "0.75");
    assert_eq!(harness.state().params().k2_n_per_m, 0.75);
    type_into(&mut harness, "Body mass m", "0.75");
    assert_eq!(harness.state().params().body_mass_kg, 0.75);
    assert_eq!(harness.state().refused_message(), None);
    // The views show the typed values' result (the computed parameters are the typed ones).
    assert_eq!(
        harness.state().analysis().map(|analysis| analysis.params),
        Some(*harness.state().params())
    );
}

#[test]
fn escape_gives_a_typed_edit_up() {
    let mut harness = harness();
    type_keys(&mut harness, "Suspension order α", "0.9");
    harness.key_press(egui::Key::Escape);
    harness.run();
    assert_eq!(harness.state().params().alpha, 0.5);
    assert_eq!(field_text(&harness, "Suspension order α"), "0.5");
}

#[test]
fn refused_typed_values_say_why_and_the_field_returns_to_the_last_valid_value() {
    let mut harness = harness();
    type_into(&mut harness, "Suspension order α", "0.8");
    let cases = [
        (
            "abc",
            "Suspension order α: \"abc\" is not a number; valid range (0, 1]",
        ),
        (
            "1e309",
            "Suspension order α = 1e309 is not a finite number; valid range (0, 1]",
        ),
        // -0 is 0, which α's open range excludes.
        (
            "-0",
            "Suspension order α = 0 is outside its valid range (0, 1]",
        ),
        // A decimal comma: 1,5 is 1.5, outside the range.
        (
            "1,5",
            "Suspension order α = 1.5 is outside its valid range (0, 1]",
        ),
        ("1,500", "ambiguous"),
    ];
    for (typed, expected) in cases {
        type_into(&mut harness, "Suspension order α", typed);
        let app = harness.state();
        assert_eq!(app.params().alpha, 0.8, "{typed}");
        let message = app.refused_message().unwrap_or_default();
        assert!(message.contains(expected), "{typed}: {message}");
        assert_eq!(field_text(&harness, "Suspension order α"), "0.8", "{typed}");
        assert!(harness.query_by_label_contains("Refused: ").is_some());
    }
    // Accepted: a decimal comma inside the range, and a tiny value the open range (0, 1] holds.
    type_into(&mut harness, "Suspension order α", "0,25");
    assert_eq!(harness.state().params().alpha, 0.25);
    assert_eq!(harness.state().refused_message(), None);
    type_into(&mut harness, "Suspension order α", "0.0000001");
    assert_eq!(harness.state().params().alpha, 1e-7);
    // -0 where 0 is valid: stored as +0 (a link then says 0, not -0).
    type_into(&mut harness, "Front suspension damping h2", "-0");
    let h2 = harness.state().params().h2;
    assert!(h2 == 0.0 && h2.is_sign_positive(), "{h2}");
    // The sample rate: 1e-7 Hz is a Δt of 10⁷ s, beyond Δt's (0, 1] s.
    type_into(&mut harness, "Sample rate fs", "0.0000001");
    let message = harness.state().refused_message().unwrap_or_default();
    assert!(
        message.contains("Sample rate fs = 1e-7 Hz") && message.contains("fs ≥ 1 Hz"),
        "{message}"
    );
    assert_eq!(harness.state().params().dt_s, 0.005);
    type_into(&mut harness, "Sample rate fs", "400");
    assert_eq!(harness.state().params().dt_s, 1.0 / 400.0);
}

#[test]
fn sweep_values_are_typed_and_checked_on_commit() {
    let mut harness = harness();
    harness.get_by_label("Sweep one parameter").click();
    harness.run();
    type_into(&mut harness, "Value 2", "0.4");
    assert_eq!(harness.state().sweep().values[1], 0.4);
    type_into(&mut harness, "Value 3", "2");
    assert_eq!(harness.state().sweep().values[2], 0.7);
    let message = harness.state().refused_message().unwrap_or_default();
    assert!(
        message.contains("Suspension order α = 2 is outside its valid range (0, 1]"),
        "{message}"
    );
    assert_eq!(field_text(&harness, "Value 3"), "0.7");
}

#[test]
fn a_refusal_moves_no_control() {
    let mut harness = harness();
    let rect_of = |harness: &Harness<'static, FracrideApp>, label: &str| {
        harness.get_by_role_and_label(Role::Slider, label).rect()
    };
    let k2 = rect_of(&harness, "Front suspension stiffness k2");
    let beta = rect_of(&harness, "Tire order β");
    type_into(&mut harness, "Suspension order α", "7");
    assert!(harness.state().refused_message().is_some());
    assert_eq!(rect_of(&harness, "Front suspension stiffness k2"), k2);
    assert_eq!(rect_of(&harness, "Tire order β"), beta);
    // Dismissed, it leaves nothing moved either.
    harness.get_by_label("Dismiss").click();
    harness.run();
    assert_eq!(harness.state().refused_message(), None);
    assert_eq!(rect_of(&harness, "Tire order β"), beta);
}

#[test]
fn a_payload_outside_the_wheelbase_is_refused_with_the_valid_positions() {
    let mut harness = harness();
    // Inside its own range [−20, 20] m, but ahead of the front axle (a = 1.3 m).
    type_into(&mut harness, "Payload position x_p", "2.5");
    let message = harness
        .state()
        .refused_message()
        .expect("refused")
        .to_owned();
    assert!(
        message.contains("outside the wheelbase") && message.contains("[-1.705, 1.3]"),
        "{message}"
    );
    assert_eq!(harness.state().params().payload_position_m, 0.0);
    // Inside it, the same field is accepted and the body is loaded there.
    type_into(&mut harness, "Payload m_p", "300");
    type_into(&mut harness, "Payload position x_p", "1");
    assert_eq!(harness.state().refused_message(), None);
    assert_eq!(harness.state().params().payload_position_m, 1.0);
    assert_eq!(harness.state().params().payload_kg, 300.0);
}
