//! A number typed into a field, read when the edit is committed (Enter, or the field losing
//! the focus) and not at every keystroke: `0.75` passes through `0` and `0.` on its way, and
//! `1e309` through `1`, none of which is the value meant.
//!
//! While the field has the focus it shows the text as typed (kept in egui's memory under the
//! field's id); otherwise it shows the current value, so a refused edit returns to the last
//! valid value by itself. Escape gives the edit up.
//!
//! A decimal comma is read as a decimal point (`1,5` is 1.5), since that is how much of the
//! world writes numbers; the one form it cannot tell from a thousands separator, a single comma
//! followed by exactly three digits (`1,500`), is refused with a message rather than guessed.

use crate::app::url_state::short_number;
use crate::model::params::ParamSpec;
use crate::ParamId;
use egui::text::CCursorRange;
use egui::{Id, Key, Response, TextEdit, Ui};

/// The width of a field's number, points (the unit comes on top): room for `0.000123`.
const NUMBER_WIDTH: f32 = 58.0;

/// Points a field gives beyond its text: the cursor and the text's inner margin.
const FIELD_SLACK: f32 = 22.0;

/// The longest text a field takes: a pasted page does not become a field's content.
const MAX_TYPED_CHARS: usize = 40;

/// One frame of a number field.
pub struct FieldEdit {
    /// The field's response (for a label and a tooltip).
    pub response: Response,
    /// The text of an edit committed this frame.
    pub committed: Option<String>,
}

/// A single-line field with `value` of `quantity` and its unit (drawn after the text, not
/// part of it). Typing replaces the shown value (the field selects it when it gains the
/// focus). The field keeps room for the ends of its slider, so that a value set on the slider
/// or from a map (rounded alike) does not widen it, and the side panel with it.
pub fn number_field(ui: &mut Ui, id: Id, value: f64, quantity: &Quantity<'_>) -> FieldEdit {
    let unit = quantity.unit();
    let typed_id = id.with("typed");
    let typed: Option<String> = ui.data(|data| data.get_temp(typed_id));
    let shown = short_number(value);
    let mut text = typed.unwrap_or_else(|| shown.clone());
    let font = egui::TextStyle::Body.resolve(ui.style());
    let text_width = |text: String| {
        ui.painter()
            .layout_no_wrap(text, font.clone(), egui::Color32::PLACEHOLDER)
            .size()
            .x
    };
    let unit_width = if unit.is_empty() {
        0.0
    } else {
        text_width(format!(" {unit}"))
    };
    // Wide enough for the slider's ends and for the number shown or typed (a stiffness has
    // six digits), with room for the cursor, so that no digit is hidden behind the unit.
    let widest = quantity
        .slider_ends()
        .map(|end| text_width(short_number(end)))
        .into_iter()
        .fold(text_width(text.clone()), f32::max);
    let number_width = NUMBER_WIDTH.max(widest + FIELD_SLACK);
    let mut edit = TextEdit::singleline(&mut text)
        .id(id)
        .char_limit(MAX_TYPED_CHARS)
        .desired_width(number_width + unit_width);
    if !unit.is_empty() {
        edit = edit.suffix(format!(" {unit}"));
    }
    let mut output = edit.show(ui);
    let response = output.response.response.clone();
    let mut committed = None;
    if response.lost_focus() {
        // Leaving a field untouched (Tab through it) commits nothing, so it clears no message.
        if text != shown && !ui.input(|input| input.key_pressed(Key::Escape)) {
            committed = Some(text);
        }
        ui.data_mut(|data| data.remove::<String>(typed_id));
    } else if response.has_focus() {
        if response.gained_focus() {
            output
                .state
                .cursor
                .set_char_range(Some(CCursorRange::select_all_str(&text)));
            output.state.store(ui.ctx(), id);
        }
        ui.data_mut(|data| data.insert_temp(typed_id, text));
    } else {
        if response.changed() {
            // Set as a whole without the focus (by assistive technology): a complete value.
            committed = Some(text);
        }
        ui.data_mut(|data| data.remove::<String>(typed_id));
    }
    FieldEdit {
        response,
        committed,
    }
}

/// What a field's number means: a parameter, shown as itself or, for the sampling interval,
/// as the sample rate fs = 1/Δt.
#[derive(Clone, Copy, Debug)]
pub struct Quantity<'a> {
    /// The parameter the number sets.
    pub spec: &'a ParamSpec,
    /// Whether the number is the rate 1/value (the sampling interval's slider).
    pub as_rate: bool,
}

impl<'a> Quantity<'a> {
    /// The parameter itself.
    pub fn of(spec: &'a ParamSpec) -> Self {
        Self {
            spec,
            as_rate: false,
        }
    }

    /// The parameter's slider: the sampling interval as a sample rate.
    pub fn on_slider(spec: &'a ParamSpec) -> Self {
        Self {
            spec,
            as_rate: spec.id == ParamId::Dt,
        }
    }

    /// The shown name, e.g. `Suspension order α` or `Sample rate fs`.
    pub fn name(&self) -> String {
        if self.as_rate {
            slider_label(self.spec)
        } else {
            format!("{} {}", self.spec.label, self.spec.symbol)
        }
    }

    /// The shown unit ("" if dimensionless).
    pub fn unit(&self) -> &'a str {
        if self.as_rate {
            "Hz"
        } else {
            self.spec.unit
        }
    }

    /// The ends of the slider as shown, rounded as a value set on it is.
    pub fn slider_ends(&self) -> [f64; 2] {
        let (low, high) = self.spec.slider;
        [low, high].map(|end| self.shown(self.spec.round_to_slider(end)))
    }

    /// The shown number of a parameter value.
    pub fn shown(&self, stored: f64) -> f64 {
        if self.as_rate {
            1.0 / stored
        } else {
            stored
        }
    }

    /// The parameter value of a shown number.
    pub fn stored(&self, shown: f64) -> f64 {
        // 1/x is its own inverse.
        self.shown(shown)
    }

    /// The valid range in the shown unit, e.g. `(0, 1]` or `(0, 10000000] N/m`.
    pub fn range_text(&self) -> String {
        let valid = self.spec.valid;
        if self.as_rate {
            // Δt in (0, max] is fs ≥ 1/max.
            format!(
                "fs ≥ {} Hz (Δt = 1/fs in {valid} s)",
                short_number(1.0 / valid.max)
            )
        } else if self.spec.unit.is_empty() {
            valid.to_string()
        } else {
            format!("{valid} {}", self.spec.unit)
        }
    }

    /// Reads a committed text: the parameter value, or the message saying why it is refused
    /// (naming the parameter, the value and the valid range). A trailing unit is allowed.
    pub fn read(&self, text: &str) -> Result<f64, String> {
        let name = self.name();
        let range = self.range_text();
        let trimmed = text.trim();
        let unit = self.unit();
        let number_text = if unit.is_empty() {
            trimmed
        } else {
            trimmed.strip_suffix(unit).map_or(trimmed, str::trim_end)
        };
        let number_text = decimal_point(number_text)
            .map_err(|why| format!("{name}: {:?} {why}; valid range {range}", trimmed))?;
        let number = match number_text.parse::<f64>() {
            Ok(number) if !number.is_nan() => Some(number),
            _ => None,
        };
        let Some(number) = number else {
            return Err(format!(
                "{name}: {trimmed:?} is not a number; valid range {range}"
            ));
        };
        if number.is_infinite() {
            return Err(format!(
                "{name} = {trimmed} is not a finite number; valid range {range}"
            ));
        }
        // Adding +0 turns -0 into +0 (a link then says 0, not -0).
        let number = number + 0.0;
        let stored = self.stored(number);
        if self.spec.valid.contains(stored) {
            Ok(stored)
        } else {
            let unit = if unit.is_empty() {
                String::new()
            } else {
                format!(" {unit}")
            };
            Err(format!(
                "{name} = {}{unit} is outside its valid range {range}",
                short_number(number)
            ))
        }
    }
}

/// `text` with a decimal comma made a point; refuses what a comma makes ambiguous.
fn decimal_point(text: &str) -> Result<String, &'static str> {
    let commas = text.matches(',').count();
    if commas == 0 {
        return Ok(text.to_owned());
    }
    if commas > 1 || text.contains('.') {
        return Err(
            "has a thousands separator: write it without one, with a point or a comma for decimals",
        );
    }
    let after = text.split_once(',').map_or("", |(_, after)| after);
    if after.len() == 3 && after.bytes().all(|byte| byte.is_ascii_digit()) {
        return Err("is ambiguous (a decimal comma or a thousands separator?): write 1.5 or 1500");
    }
    Ok(text.replacen(',', ".", 1))
}

/// The accessible name and visible text of a parameter's slider, e.g. `Suspension order α`.
pub fn slider_label(spec: &ParamSpec) -> String {
    if spec.id == ParamId::Dt {
        "Sample rate fs".to_owned()
    } else if spec.label.ends_with(spec.symbol) {
        // A symbol that is a word ("Random road seed", symbol "seed") is not said twice.
        spec.label.to_owned()
    } else {
        format!("{} {}", spec.label, spec.symbol)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::params::PARAMS;

    fn spec(id: ParamId) -> &'static ParamSpec {
        PARAMS
            .iter()
            .find(|spec| spec.id == id)
            .expect("in the table")
    }

    #[test]
    fn typed_numbers_are_read_or_refused_with_the_range() {
        let alpha = Quantity::of(spec(ParamId::Alpha));
        assert_eq!(alpha.read("0.75"), Ok(0.75));
        assert_eq!(alpha.read(" .75 "), Ok(0.75));
        assert_eq!(
            alpha.read("1,5").unwrap_err(),
            "Suspension order α = 1.5 is outside its valid range (0, 1]"
        );
        assert_eq!(alpha.read("0,25"), Ok(0.25));
        assert_eq!(alpha.read("0.0000001"), Ok(1e-7));
        let refused = alpha.read("-0").unwrap_err();
        assert_eq!(
            refused,
            "Suspension order α = 0 is outside its valid range (0, 1]"
        );
        assert!(alpha
            .read("abc")
            .unwrap_err()
            .contains("\"abc\" is not a number; valid range (0, 1]"));
        assert!(alpha.read("NaN").unwrap_err().contains("is not a number"));
        assert!(alpha.read("").unwrap_err().contains("is not a number"));
        assert!(alpha
            .read("1e309")
            .unwrap_err()
            .contains("= 1e309 is not a finite number"));
        assert!(alpha.read("1,500").unwrap_err().contains("ambiguous"));
        assert!(alpha
            .read("1,000.5")
            .unwrap_err()
            .contains("thousands separator"));
    }

    #[test]
    fn units_and_the_sample_rate_are_understood() {
        let k2 = Quantity::of(spec(ParamId::K2));
        assert_eq!(k2.read("30000 N/m"), Ok(30_000.0));
        assert!(k2.read("0").unwrap_err().ends_with("(0, 10000000] N/m"));
        let h2 = Quantity::of(spec(ParamId::H2));
        assert_eq!(h2.read("-0").map(f64::is_sign_positive), Ok(true));
        let rate = Quantity::on_slider(spec(ParamId::Dt));
        assert_eq!(rate.read("400"), Ok(0.0025));
        let refused = rate.read("0.5").unwrap_err();
        assert_eq!(
            refused,
            "Sample rate fs = 0.5 Hz is outside its valid range fs ≥ 1 Hz (Δt = 1/fs in (0, 1] s)"
        );
        assert!(rate.read("0").is_err());
    }
}
