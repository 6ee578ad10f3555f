//! The side panel: every parameter of [`PARAMS`] on a slider, grouped, with resets; and the
//! compare controls (pin, sweep).
//!
//! Beside each slider is a field to type a value into (see `number_field`): it is read when
//! the edit is committed, and a value inside the solver's valid range is accepted even beyond
//! the slider's travel, while one outside it is refused with a message naming the range. The
//! message goes to a line of fixed height at the top of the panel ([`message_line`]), so that
//! no control moves when it appears.

pub use crate::app::panels::number_field::slider_label;
use crate::app::panels::number_field::{number_field, Quantity};
use crate::app::panels::sweep::{self, SweepSettings, MAX_VALUES};
use crate::model::params::{ChoiceSpec, ParamGroup, ParamSpec, CHOICES, PARAMS};
use crate::{ParamId, Params};
use egui::{Id, RichText, Slider, SliderClamping, Ui};

/// The message line's height in text rows: a refusal names the parameter, the value and the
/// range, which takes two rows in the panel's width.
const MESSAGE_ROWS: f32 = 2.0;

/// The groups in display order, with their headings.
const GROUPS: [(ParamGroup, &str); 6] = [
    (ParamGroup::Suspension, "Suspension"),
    (ParamGroup::Tires, "Tires"),
    (ParamGroup::BodyAndAxles, "Body and axles"),
    (ParamGroup::Road, "Road and speed"),
    (ParamGroup::Simulation, "Simulation"),
    (ParamGroup::Comfort, "Ride comfort"),
];

/// All parameter groups with their sliders, a reset per group and a Reset All.
/// `refused` receives the message of a refused typed value (and is cleared by an accepted one);
/// [`message_line`] shows it.
pub fn params_ui(ui: &mut Ui, params: &mut Params, refused: &mut Option<String>) {
    ui.horizontal(|ui| {
        ui.heading("Parameters");
        egui::reset_button(ui, params, "Reset all");
    });
    for (group, heading) in GROUPS {
        egui::CollapsingHeader::new(heading)
            .default_open(group != ParamGroup::Comfort)
            .show(ui, |ui| {
                for spec in CHOICES.iter().filter(|spec| spec.group == group) {
                    choice_ui(ui, params, spec);
                }
                for spec in PARAMS.iter().filter(|spec| spec.group == group) {
                    let used = params.is_used(spec.id);
                    ui.add_enabled_ui(used, |ui| param_slider(ui, params, spec, refused))
                        .response
                        .on_disabled_hover_text(format!(
                            "{}: not used by the {} road profile",
                            spec.label,
                            params.road_profile.label()
                        ));
                }
                if ui
                    .button(format!("Reset {}", heading.to_lowercase()))
                    .on_hover_text("Back to the paper's values for this group")
                    .clicked()
                {
                    reset_group(params, group);
                }
            });
    }
}

fn reset_group(params: &mut Params, group: ParamGroup) {
    for spec in PARAMS.iter().filter(|spec| spec.group == group) {
        params.set(spec.id, spec.default);
    }
    let defaults = Params::default();
    for spec in CHOICES.iter().filter(|spec| spec.group == group) {
        params.set_choice(spec.id, defaults.choice(spec.id));
    }
}

/// One slider with its field. The sampling interval is shown as a sample rate fs = 1/Δt,
/// which is how one thinks about resolving an excitation. Dragging applies at once; the
/// field applies what is typed when the edit is committed.
fn param_slider(ui: &mut Ui, params: &mut Params, spec: &ParamSpec, refused: &mut Option<String>) {
    let quantity = Quantity::on_slider(spec);
    let stored = params.get(spec.id);
    let range = if quantity.as_rate {
        (1.0 / spec.slider.1)..=(1.0 / spec.slider.0)
    } else {
        spec.slider.0..=spec.slider.1
    };
    let help = if quantity.as_rate {
        format!("{} Sample rate fs = 1/Δt.", spec.help)
    } else {
        spec.help.to_owned()
    };
    ui.horizontal(|ui| {
        let mut dragged = quantity.shown(stored);
        let slider = ui
            .add(
                Slider::new(&mut dragged, range)
                    .logarithmic(spec.logarithmic)
                    .clamping(SliderClamping::Never)
                    .show_value(false),
            )
            .on_hover_text(&help);
        let field = number_field(
            ui,
            Id::unique(("parameter field", spec.key)),
            quantity.shown(stored),
            &quantity,
        );
        let name = ui.label(slider_label(spec)).on_hover_text(&help);
        slider.labelled_by(name.id);
        field
            .response
            .labelled_by(name.id)
            .on_hover_text(field_help(&help, &quantity));
        if dragged != quantity.shown(stored) {
            // To the slider's precision, as a value from a map is: the field shows no more
            // digits than its slider resolves, and keeps its width.
            let value = spec.round_to_slider(quantity.stored(dragged));
            if spec.valid.contains(value) {
                set_checked(params, spec, value, refused);
            } else {
                *refused = Some(format!(
                    "{} = {} is outside its valid range {}",
                    quantity.name(),
                    crate::app::url_state::short_number(dragged),
                    quantity.range_text()
                ));
            }
        }
        if let Some(text) = field.committed {
            let mut accepted = None;
            commit(&quantity, &text, refused, |value| accepted = Some(value));
            if let Some(value) = accepted {
                set_checked(params, spec, value, refused);
            }
        }
    });
}

/// Sets a value already inside its own range, unless it puts the payload outside the
/// wheelbase (the one check between parameters that the ranges cannot make): then it is
/// refused with the valid positions.
fn set_checked(params: &mut Params, spec: &ParamSpec, value: f64, refused: &mut Option<String>) {
    let mut candidate = *params;
    candidate.set(spec.id, value);
    match candidate.check_ranges() {
        Err(error @ crate::model::params::ParamError::PayloadOutsideWheelbase { .. }) => {
            *refused = Some(error.to_string());
        }
        _ => {
            *params = candidate;
            *refused = None;
        }
    }
}

/// A field's tooltip: what the parameter is, how to type it and where it must lie.
fn field_help(help: &str, quantity: &Quantity<'_>) -> String {
    format!(
        "{help} Type a value and press Enter (Esc cancels); valid range {}.",
        quantity.range_text()
    )
}

/// Applies a committed text through `set`, or puts why it is refused into `refused`.
fn commit(
    quantity: &Quantity<'_>,
    text: &str,
    refused: &mut Option<String>,
    set: impl FnOnce(f64),
) {
    match quantity.read(text) {
        Ok(value) => {
            set(value);
            *refused = None;
        }
        Err(message) => *refused = Some(message),
    }
}

/// The panel's message line: the latest refusal with a Dismiss button, or a hint on how to
/// enter values. Always the same height, so that nothing below it moves when a message comes or
/// goes; a message too long for it is cut, and its tooltip has it whole.
pub fn message_line(ui: &mut Ui, refused: &mut Option<String>) {
    let row = ui.text_style_height(&egui::TextStyle::Body);
    let height = MESSAGE_ROWS * row + ui.spacing().item_spacing.y;
    let (rect, _) = ui.allocate_exact_size(
        egui::vec2(ui.available_width(), height),
        egui::Sense::hover(),
    );
    let mut line = ui.new_child(
        egui::UiBuilder::new()
            .max_rect(rect)
            .layout(egui::Layout::left_to_right(egui::Align::Min)),
    );
    line.set_clip_rect(rect.intersect(ui.clip_rect()));
    let mut dismiss = false;
    match refused.as_deref() {
        Some(message) => {
            dismiss = line
                .small_button("Dismiss")
                .on_hover_text("Hide this message; the value stays as it was")
                .clicked();
            line.add(
                egui::Label::new(
                    RichText::new(format!("Refused: {message}"))
                        .color(line.visuals().error_fg_color),
                )
                .wrap(),
            )
            .on_hover_text(message);
        }
        None => {
            line.add(
                egui::Label::new(
                    RichText::new("Drag a slider, or type a value and press Enter (Esc cancels).")
                        .weak(),
                )
                .wrap(),
            );
        }
    }
    if dismiss {
        *refused = None;
    }
}

/// A choice parameter as a combo box, disabled where the road profile does not use it.
fn choice_ui(ui: &mut Ui, params: &mut Params, spec: &ChoiceSpec) {
    let options = spec.id.options();
    let selected = params.choice(spec.id);
    let selected_label = options
        .iter()
        .find(|(key, _)| *key == selected)
        .map_or(selected, |(_, label)| label);
    let used = params.choice_is_used(spec.id);
    ui.add_enabled_ui(used, |ui| {
        egui::ComboBox::from_label(spec.label)
            .selected_text(selected_label)
            .show_ui(ui, |ui| {
                for (key, label) in &options {
                    if ui.selectable_label(*key == selected, *label).clicked() {
                        params.set_choice(spec.id, key);
                    }
                }
            })
            .response
            .on_hover_text(spec.help)
    })
    .response
    .on_disabled_hover_text(format!(
        "{}: not used by the {} road profile",
        spec.label,
        params.road_profile.label()
    ));
}

/// What the compare section asks the app to do this frame.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct CompareRequest {
    /// Pin the current run as the ghost.
    pub pin: bool,
    /// Remove the ghost.
    pub unpin: bool,
}

/// The compare section: pin a ghost, and the sweep settings.
pub fn compare_ui(
    ui: &mut Ui,
    sweep: &mut SweepSettings,
    has_ghost: bool,
    refused: &mut Option<String>,
    pin_row_extra: impl FnOnce(&mut Ui),
) -> CompareRequest {
    let mut request = CompareRequest::default();
    ui.heading("Compare");
    ui.horizontal_wrapped(|ui| {
        request.pin = ui
            .button("Pin current run")
            .on_hover_text("Keep the current result as a grey ghost curve on every view")
            .clicked();
        request.unpin = ui
            .add_enabled(has_ghost, egui::Button::new("Clear pin"))
            .on_hover_text("Remove the ghost curve")
            .clicked();
        pin_row_extra(ui);
    });
    ui.checkbox(&mut sweep.enabled, "Sweep one parameter")
        .on_hover_text("Overlay up to four values of one parameter on every view");
    if !sweep.enabled {
        return request;
    }
    let before = sweep.param;
    egui::ComboBox::from_label("Swept parameter")
        .selected_text(slider_label(sweep.param.spec()))
        .show_ui(ui, |ui| {
            for spec in PARAMS {
                ui.selectable_value(&mut sweep.param, spec.id, slider_label(spec));
            }
        })
        .response
        .on_hover_text("The parameter that takes the values below");
    if sweep.param != before {
        sweep.values = sweep::default_values(sweep.param);
    }
    ui.add(Slider::new(&mut sweep.count, 1..=MAX_VALUES).text("Number of values"))
        .on_hover_text("How many of the values below are overlaid");
    let spec = sweep.param.spec();
    let quantity = Quantity::of(spec);
    // Two values a row, each with its label: wrapped as one row, the fourth field (the third
    // with a unit as long as km/h) was left alone on a line of its own. Rows, not a grid: a
    // grid's cells keep the width of the frame before, which hid the numbers behind a unit.
    let count = sweep.count;
    for (row, pair) in sweep.values[..count].chunks_mut(2).enumerate() {
        ui.horizontal(|ui| {
            for (column, value) in pair.iter_mut().enumerate() {
                let i = 2 * row + column;
                let label = ui.label(format!("Value {}", i + 1));
                let field = number_field(ui, Id::unique(("sweep value", i)), *value, &quantity);
                field.response.labelled_by(label.id).on_hover_text(format!(
                    "Value {} of {}: type it and press Enter (Esc cancels); valid range {}.",
                    i + 1,
                    slider_label(spec),
                    quantity.range_text()
                ));
                if let Some(text) = field.committed {
                    commit(&quantity, &text, refused, |typed| *value = typed);
                }
            }
        });
    }
    if let Some(other) = sweep::partner(sweep.param) {
        ui.checkbox(
            &mut sweep.both_axles,
            format!("Same value for {} (as the paper does)", other.spec().symbol),
        )
        .on_hover_text("Set the rear counterpart to each value as well");
    }
    if ui
        .button("Paper values")
        .on_hover_text(
            "The paper's four values for this parameter (§4.3), or four spread over the slider",
        )
        .clicked()
    {
        sweep.values = sweep::default_values(sweep.param);
    }
    if sweep.param == ParamId::Dt {
        ui.label("Δt values in s.");
    }
    request
}
