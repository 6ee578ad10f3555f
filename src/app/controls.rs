//! The side panel: every parameter of [`PARAMS`] on a slider, grouped, with resets; and the
//! compare controls (pin, sweep).
//!
//! The sliders do not clamp what is typed into their number field: a typed value inside the
//! solver's valid range is accepted even beyond the slider's travel, and a value outside it is
//! refused with a message naming the range.

use super::sweep::{self, SweepSettings, MAX_VALUES};
use crate::model::params::{ChoiceSpec, ParamGroup, ParamSpec, CHOICES, PARAMS};
use crate::{ParamId, Params};
use egui::{RichText, Slider, SliderClamping, Ui};

/// The groups in display order, with their headings.
const GROUPS: [(ParamGroup, &str); 6] = [
    (ParamGroup::Suspension, "Suspension"),
    (ParamGroup::Tires, "Tires"),
    (ParamGroup::BodyAndAxles, "Body and axles"),
    (ParamGroup::Road, "Road and speed"),
    (ParamGroup::Simulation, "Simulation"),
    (ParamGroup::Comfort, "Ride comfort"),
];

/// The accessible name and visible text of a parameter's slider, e.g. `Suspension order α`.
pub fn slider_label(spec: &ParamSpec) -> String {
    if spec.id == ParamId::Dt {
        "Sample rate fs".to_owned()
    } else {
        format!("{} {}", spec.label, spec.symbol)
    }
}

/// All parameter groups with their sliders, a reset per group and a Reset All.
/// `refused` receives the message of a refused typed value (and is cleared by an accepted one).
pub fn params_ui(ui: &mut Ui, params: &mut Params, refused: &mut Option<String>) {
    ui.horizontal(|ui| {
        ui.heading("Parameters");
        egui::reset_button(ui, params, "Reset all");
    });
    if let Some(message) = refused {
        ui.label(RichText::new(format!("Refused: {message}")).color(ui.visuals().error_fg_color));
    }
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

/// One slider. The sampling interval is shown as a sample rate fs = 1/Δt, which is how one
/// thinks about resolving an excitation.
fn param_slider(ui: &mut Ui, params: &mut Params, spec: &ParamSpec, refused: &mut Option<String>) {
    let stored = params.get(spec.id);
    let as_rate = spec.id == ParamId::Dt;
    let (mut shown, range, unit, help) = if as_rate {
        (
            1.0 / stored,
            (1.0 / spec.slider.1)..=(1.0 / spec.slider.0),
            "Hz",
            format!("{} Sample rate fs = 1/Δt.", spec.help),
        )
    } else {
        (
            stored,
            spec.slider.0..=spec.slider.1,
            spec.unit,
            spec.help.to_owned(),
        )
    };
    let before = shown;
    let suffix = if unit.is_empty() {
        String::new()
    } else {
        format!(" {unit}")
    };
    ui.add(
        Slider::new(&mut shown, range)
            .logarithmic(spec.logarithmic)
            .clamping(SliderClamping::Never)
            .suffix(suffix)
            .text(slider_label(spec)),
    )
    .on_hover_text(help);
    if shown != before {
        let value = if as_rate { 1.0 / shown } else { shown };
        if spec.valid.contains(value) {
            params.set(spec.id, value);
            *refused = None;
        } else {
            *refused = Some(refusal(spec, value));
        }
    }
}

/// The message for a refused value, naming the parameter, the value and the valid range.
fn refusal(spec: &ParamSpec, value: f64) -> String {
    let unit = if spec.unit.is_empty() {
        String::new()
    } else {
        format!(" {}", spec.unit)
    };
    if spec.id == ParamId::Dt {
        format!(
            "sample rate {} Hz (Δt = {value} s) is outside Δt's valid range {}{unit}",
            1.0 / value,
            spec.valid
        )
    } else {
        format!(
            "{} {} = {value} is outside its valid range {}{unit}",
            spec.label, spec.symbol, spec.valid
        )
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
) -> CompareRequest {
    let mut request = CompareRequest::default();
    ui.heading("Compare");
    ui.horizontal(|ui| {
        request.pin = ui
            .button("Pin current run")
            .on_hover_text("Keep the current result as a grey ghost curve on every view")
            .clicked();
        request.unpin = ui
            .add_enabled(has_ghost, egui::Button::new("Clear pin"))
            .clicked();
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
        });
    if sweep.param != before {
        sweep.values = sweep::default_values(sweep.param);
    }
    ui.add(Slider::new(&mut sweep.count, 1..=MAX_VALUES).text("Number of values"));
    let spec = sweep.param.spec();
    ui.horizontal_wrapped(|ui| {
        for (i, value) in sweep.values.iter_mut().take(sweep.count).enumerate() {
            let label = ui.label(format!("{}:", i + 1));
            let mut edited = *value;
            ui.add(
                egui::DragValue::new(&mut edited)
                    .speed(sweep_speed(spec, *value))
                    .suffix(if spec.unit.is_empty() {
                        String::new()
                    } else {
                        format!(" {}", spec.unit)
                    }),
            )
            .labelled_by(label.id)
            .on_hover_text(format!("Value {} of {}", i + 1, slider_label(spec)));
            if edited != *value {
                if spec.valid.contains(edited) {
                    *value = edited;
                    *refused = None;
                } else {
                    *refused = Some(refusal(spec, edited));
                }
            }
        }
    });
    if let Some(other) = sweep::partner(sweep.param) {
        ui.checkbox(
            &mut sweep.both_axles,
            format!("Same value for {} (as the paper does)", other.spec().symbol),
        );
    }
    if ui.button("Paper values").clicked() {
        sweep.values = sweep::default_values(sweep.param);
    }
    if sweep.param == ParamId::Dt {
        ui.label("Δt values in s.");
    }
    request
}

/// A drag speed of about 1 % of the value (or of the slider span near zero).
fn sweep_speed(spec: &ParamSpec, value: f64) -> f64 {
    (value.abs() * 0.01).max((spec.slider.1 - spec.slider.0) * 1e-3)
}
