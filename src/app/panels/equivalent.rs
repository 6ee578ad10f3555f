//! The fair comparison: the viscous car with the same complex stiffness as the fractional one
//! at a matching frequency, pinned as the second run of every view while the controls move,
//! with the springs and dashpots that make it.

use crate::analysis::damping::equivalent::{viscous_equivalent, Matching, ViscousEquivalent};
use crate::app::plot::helpers::format_value;
use crate::app::url_state::compare::MATCHINGS;
use crate::Params;
use egui::Ui;

/// The comparison's settings and its last equivalent.
#[derive(Clone, Debug, PartialEq)]
pub struct EquivalentCompare {
    /// Whether the viscous equivalent is shown.
    pub enabled: bool,
    /// Where it matches.
    pub matching: Matching,
    /// The equivalent of the last parameters asked for, or why there is none.
    last: Option<(Params, Matching, Result<ViscousEquivalent, String>)>,
}

impl Default for EquivalentCompare {
    fn default() -> Self {
        Self {
            enabled: false,
            matching: Matching::Excitation,
            last: None,
        }
    }
}

impl EquivalentCompare {
    /// The equivalent car of `params`, when the comparison is on (formed again only when the
    /// parameters or the matching changed: matching at the bounce mode finds the roots).
    pub fn params_for(&mut self, params: &Params) -> Option<Params> {
        if !self.enabled {
            return None;
        }
        let fresh = self
            .last
            .as_ref()
            .is_some_and(|(kept, matching, _)| kept == params && *matching == self.matching);
        if !fresh {
            let equivalent = params
                .validate()
                .map_err(|error| error.to_string())
                .and_then(|valid| {
                    viscous_equivalent(&valid, self.matching).map_err(|error| error.to_string())
                });
            self.last = Some((*params, self.matching, equivalent));
        }
        match &self.last {
            Some((_, _, Ok(equivalent))) => Some(equivalent.params),
            _ => None,
        }
    }

    /// The switch (in the row of the pin's buttons).
    pub fn switch_ui(&mut self, ui: &mut Ui) {
        ui.checkbox(&mut self.enabled, "Viscous equivalent")
            .on_hover_text(
                "Pin the viscous car (α = β = 1) whose springs and dashpots have the fractional \
                 elements' complex stiffness at the matching frequency: the same damping there, \
                 a different law elsewhere. A fair comparison, unlike α = β = 1 with the same h \
                 (h is in N·s^α/m).",
            );
    }

    /// When the switch is on: the matching, and the springs and dashpots of the equivalent.
    pub fn details_ui(&mut self, ui: &mut Ui) {
        if !self.enabled {
            return;
        }
        egui::ComboBox::from_label("Matched")
            .selected_text(self.matching.label())
            .show_ui(ui, |ui| {
                for (_, matching) in MATCHINGS {
                    ui.selectable_value(&mut self.matching, matching, matching.label());
                }
            })
            .response
            .on_hover_text(
                "Where the two cars are made equal: at the road's excitation v/l (the steady \
                 state is then the same), at the bounce natural frequency, or by least squares \
                 of the complex stiffness over 0.5–20 Hz (optionally weighted by ISO 2631 Wk)",
            );
        match &self.last {
            Some((_, _, Ok(equivalent))) => {
                if let Some(f_hz) = equivalent.match_hz {
                    ui.label(format!("matched at {} Hz", format_value(f_hz)));
                }
                egui::Grid::new("viscous equivalent")
                    .striped(true)
                    .show(ui, |ui| {
                        ui.label("element");
                        ui.label("k_eq (N/m)");
                        ui.label("c_eq (N·s/m)");
                        ui.end_row();
                        for element in &equivalent.elements {
                            ui.label(element.key);
                            ui.label(format_value(element.k_eq_n_per_m));
                            ui.label(format_value(element.c_eq_ns_per_m));
                            ui.end_row();
                        }
                    });
            }
            Some((_, _, Err(error))) => {
                ui.colored_label(
                    ui.visuals().error_fg_color,
                    format!("No equivalent: {error}"),
                );
            }
            None => {}
        }
    }
}
