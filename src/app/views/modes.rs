//! The modal view: the complex roots of det M(s) in the s-plane, how they move as α or β
//! changes (a root locus), and the selected mode's shape drawn on the half car.

use super::central_view::CentralView;
use super::frf::zeta_text;
use super::layout::in_columns;
use super::run::Run;
use crate::analysis::modes::{mode_name, root_locus, LocusPoint, Mode};
use crate::app::drawn_plots::record_plot;
use crate::app::playback::Playback;
use crate::app::plot_axis::{AxisKind, Scale};
use crate::app::plot_util::{
    format_value, hover_label, legend_row, plot, LegendEntry, ENTRY_COLORS,
};
use crate::model::half_car::Dof;
use crate::{ParamId, Params};
use egui::{Color32, RichText, Stroke, Ui};
use egui_plot::{Line, MarkerShape, Points};

/// Steps of the locus between 0.05 and 1.
const LOCUS_STEPS: usize = 40;

/// State of the modal view.
#[derive(Clone, Debug, PartialEq)]
pub struct ModesView {
    /// The order the locus varies: α or β.
    pub order: ParamId,
    /// The mode whose shape is drawn (index into the current run's modes).
    pub selected: usize,
    /// Whether the shape oscillates (a repaint each frame, never a recompute).
    pub animate: bool,
    /// The locus computed for these parameters and order.
    locus: Option<(Params, ParamId, Vec<LocusPoint>)>,
}

impl Default for ModesView {
    fn default() -> Self {
        Self {
            order: ParamId::Alpha,
            selected: 0,
            animate: true,
            locus: None,
        }
    }
}

/// The colour of a mode by its dominant degree of freedom.
fn mode_color(dof: Dof) -> Color32 {
    ENTRY_COLORS[2 * dof as usize]
}

impl CentralView for ModesView {
    /// The view for the current run (the locus is recomputed only when its parameters or the
    /// order change).
    fn ui(&mut self, ui: &mut Ui, runs: &[Run<'_>], _cursor: &mut Playback) {
        let Some(current) = runs.iter().find(|run| !run.ghost) else {
            return;
        };
        let params = current.analysis.params;
        let modes = &current.analysis.modes;
        ui.horizontal_wrapped(|ui| {
            ui.label("Root locus against");
            ui.selectable_value(&mut self.order, ParamId::Alpha, "suspension order α")
                .on_hover_text("Move α from 0.05 to 1 with everything else fixed");
            ui.selectable_value(&mut self.order, ParamId::Beta, "tire order β")
                .on_hover_text("Move β from 0.05 to 1 with everything else fixed");
            ui.separator();
            egui::ComboBox::from_label("Mode shape")
                .selected_text(
                    modes
                        .get(self.selected)
                        .map_or("–", |mode| mode_name(mode.dominant)),
                )
                .show_ui(ui, |ui| {
                    for (index, mode) in modes.iter().enumerate() {
                        ui.selectable_value(
                            &mut self.selected,
                            index,
                            format!(
                                "{} ({} Hz)",
                                mode_name(mode.dominant),
                                format_value(mode.f_d_hz)
                            ),
                        );
                    }
                })
                .response
                .on_hover_text("Which mode to draw on the half car");
            ui.checkbox(&mut self.animate, "Animate")
                .on_hover_text("Let the mode shape oscillate (the shape is Re[φ e^{iωt}])");
        });
        let stale =
            !matches!(&self.locus, Some((p, order, _)) if *p == params && *order == self.order);
        if stale {
            let values: Vec<f64> = (0..=LOCUS_STEPS)
                .map(|k| 0.05 + 0.95 * k as f64 / LOCUS_STEPS as f64)
                .collect();
            // Every value is in (0, 1], so only an invalid base set can fail; then no locus.
            let locus = root_locus(&params, self.order, &values).unwrap_or_default();
            self.locus = Some((params, self.order, locus));
        }
        let locus = self
            .locus
            .as_ref()
            .map(|(_, _, points)| points.as_slice())
            .unwrap_or(&[]);
        let symbol = if self.order == ParamId::Alpha {
            "α"
        } else {
            "β"
        };
        let height = (ui.available_height() - 150.0).clamp(200.0, 520.0);
        in_columns(ui, 2, |column, index| {
            if index == 1 {
                if let Some(mode) = modes.get(self.selected) {
                    column.label(format!(
                        "Shape of the {} mode: f_d = {} Hz, ζ = {} (body, axles and springs; deflections exaggerated)",
                        mode_name(mode.dominant),
                        format_value(mode.f_d_hz),
                        zeta_text(mode)
                    ));
                    let time = if self.animate {
                        column.ctx().request_repaint();
                        column.input(|input| input.time)
                    } else {
                        0.0
                    };
                    draw_shape(column, &params, mode, time, height);
                }
                return;
            }
            column.label(format!(
                "Roots of det M(s) in the s-plane; the traces follow {symbol} from 0.05 (open) to 1 (filled), the large markers are the current roots"
            ));
            let entries: Vec<LegendEntry> = Dof::ALL
                .into_iter()
                .filter(|&dof| modes.iter().any(|mode| mode.dominant == dof))
                .map(|dof| LegendEntry::line(mode_name(dof), mode_color(dof)))
                .collect();
            legend_row(column, &entries);
            let shown = plot("modes s-plane")
                .height(height)
                .x_axis_label("Re s (1/s)")
                .y_axis_label("Im s / 2π = f_d (Hz)")
                .label_formatter(hover_label(
                    "Re s",
                    Scale::si("1/s"),
                    "f_d".to_owned(),
                    Scale::si("Hz"),
                    false,
                ))
                .show(column, |plot_ui| {
                    for dof in Dof::ALL {
                        let trace: Vec<[f64; 2]> = locus
                            .iter()
                            .flat_map(|point| point.modes.iter().filter(|m| m.dominant == dof))
                            .map(|m| [m.s[0], m.f_d_hz])
                            .collect();
                        if trace.is_empty() {
                            continue;
                        }
                        // One legend entry per mode: its trace, ends and current root share
                        // the name.
                        let color = mode_color(dof);
                        let name = mode_name(dof);
                        plot_ui
                            .line(Line::new(name, trace.clone()).color(color.gamma_multiply(0.5)));
                        if let (Some(first), Some(last)) = (trace.first(), trace.last()) {
                            plot_ui.points(
                                Points::new(name, vec![*first])
                                    .color(color)
                                    .filled(false)
                                    .radius(4.0),
                            );
                            plot_ui.points(Points::new(name, vec![*last]).color(color).radius(4.0));
                        }
                    }
                    for mode in modes {
                        plot_ui.points(
                            Points::new(mode_name(mode.dominant), vec![[mode.s[0], mode.f_d_hz]])
                                .color(mode_color(mode.dominant))
                                .shape(MarkerShape::Diamond)
                                .radius(7.0),
                        );
                    }
                });
            record_plot(
                column,
                "modes s-plane",
                &shown,
                AxisKind::Decimal,
                AxisKind::Decimal,
            );
        });
        // A table wider than a phone scrolls sideways instead of widening the view.
        egui::ScrollArea::horizontal()
            .id_salt("modes table scroll")
            .show(ui, |ui| modes_table(ui, modes));
    }
}

/// The half car in side view with the mode's displacement `Re[φ e^{i 2π t / period}]`, the
/// motion slowed to a 2 s period whatever the mode's frequency.
fn draw_shape(ui: &mut Ui, params: &Params, mode: &Mode, time: f64, height: f32) {
    let (response, painter) = ui.allocate_painter(
        egui::vec2(ui.available_width(), height),
        egui::Sense::hover(),
    );
    let rect = response.rect;
    let phase = std::f64::consts::TAU * time / 2.0;
    let value = |dof: Dof| {
        let [re, im] = mode.shape[dof as usize];
        re * phase.cos() - im * phase.sin()
    };
    let wheelbase = params.a_m + params.b_m;
    // x: rear axle at the left. The largest deflection drawn (a body end or an axle) spans a
    // fifth of the height, whatever the mode's normalisation.
    let magnitude = |[re, im]: [f64; 2]| re.hypot(im);
    let [zc_m, theta_m, z1_m, z2_m] = mode.shape.map(magnitude);
    let largest = (zc_m + params.a_m * theta_m)
        .max(zc_m + params.b_m * theta_m)
        .max(z1_m)
        .max(z2_m)
        .max(1e-12);
    let scale_x = rect.width() * 0.8 / wheelbase as f32;
    let x_of = |x_m: f64| rect.left() + rect.width() * 0.1 + (x_m + params.b_m) as f32 * scale_x;
    let amplitude = rect.height() * 0.2 / largest as f32;
    let body_y = rect.top() + rect.height() * 0.3;
    let axle_y = rect.top() + rect.height() * 0.65;
    let ground_y = rect.top() + rect.height() * 0.9;
    let stroke = Stroke::new(2.0, ui.visuals().text_color());
    let faint = Stroke::new(1.0, ui.visuals().weak_text_color());
    let (zc, theta, z1, z2) = (
        value(Dof::Bounce),
        value(Dof::Pitch),
        value(Dof::FrontAxle),
        value(Dof::RearAxle),
    );
    // Body points above the axles: zc − aθ (front, x = a) and zc + bθ (rear, x = −b).
    let body_at = |x_m: f64| body_y - amplitude * (zc - x_m * theta) as f32;
    let (rear_x, front_x) = (x_of(-params.b_m), x_of(params.a_m));
    painter.line_segment(
        [egui::pos2(rear_x, body_y), egui::pos2(front_x, body_y)],
        faint,
    );
    painter.line_segment(
        [
            egui::pos2(rear_x, body_at(-params.b_m)),
            egui::pos2(front_x, body_at(params.a_m)),
        ],
        Stroke::new(6.0, mode_color(mode.dominant)),
    );
    painter.circle_filled(
        egui::pos2(x_of(0.0), body_at(0.0)),
        4.0,
        ui.visuals().text_color(),
    );
    for (x, z, x_m) in [(rear_x, z2, -params.b_m), (front_x, z1, params.a_m)] {
        let axle = egui::pos2(x, axle_y - amplitude * z as f32);
        painter.line_segment([egui::pos2(x, body_at(x_m)), axle], stroke);
        painter.circle_stroke(egui::pos2(x, axle_y), 12.0, faint);
        painter.circle_filled(axle, 12.0, ui.visuals().widgets.inactive.bg_fill);
        painter.circle_stroke(axle, 12.0, stroke);
        painter.line_segment([axle, egui::pos2(x, ground_y)], faint);
    }
    painter.line_segment(
        [
            egui::pos2(rect.left(), ground_y),
            egui::pos2(rect.right(), ground_y),
        ],
        stroke,
    );
    painter.text(
        egui::pos2(rear_x, ground_y + 4.0),
        egui::Align2::LEFT_TOP,
        "rear",
        egui::FontId::proportional(12.0),
        ui.visuals().text_color(),
    );
    painter.text(
        egui::pos2(front_x, ground_y + 4.0),
        egui::Align2::RIGHT_TOP,
        "front (driving direction)",
        egui::FontId::proportional(12.0),
        ui.visuals().text_color(),
    );
}

/// The modes with their shapes as magnitude and phase per degree of freedom.
fn modes_table(ui: &mut Ui, modes: &[Mode]) {
    egui::Grid::new("modes shapes")
        .striped(true)
        .show(ui, |ui| {
            for heading in [
                "mode",
                "f_n (Hz)",
                "f_d (Hz)",
                "ζ",
                "zc: |φ|, phase",
                "θ: |φ| (rad per unit), phase",
                "z1: |φ|, phase",
                "z2: |φ|, phase",
            ] {
                ui.label(RichText::new(heading).strong());
            }
            ui.end_row();
            for mode in modes {
                ui.label(RichText::new(mode_name(mode.dominant)).color(mode_color(mode.dominant)));
                ui.label(format_value(mode.f_n_hz));
                ui.label(format_value(mode.f_d_hz));
                ui.label(zeta_text(mode));
                for [re, im] in mode.shape {
                    ui.label(format!(
                        "{}, {}°",
                        format_value(re.hypot(im)),
                        format_value(im.atan2(re).to_degrees().round())
                    ));
                }
                ui.end_row();
            }
        });
}
