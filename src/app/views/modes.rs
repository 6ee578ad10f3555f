//! The modal view: the complex roots of det M(s) in the s-plane, how they move as one
//! parameter changes (a root locus, computed by the compute worker), and the selected mode's
//! shape drawn on the half car.

use super::central_view::{CentralView, ViewContext, ViewInfo};
use super::run::runs_csv;
use crate::analysis::io::csv::Column;
use super::frf::zeta_text;
use super::layout::{in_columns, show_table, scrolled_view};
use crate::analysis::explore::{locus_roots, Axis, GridJob};
use crate::analysis::frequency::modes::{mode_name, Mode};
use crate::app::plot::axis::{AxisKind, Scale};
use crate::app::plot::drawn::record_plot;
use crate::app::plot::helpers::{
    format_value, hover_label, legend_row, plot, LegendEntry, ENTRY_COLORS,
};
use crate::model::half_car::Dof;
use crate::model::params::{ParamGroup, PARAMS};
use crate::{ParamId, Params};
use egui::{Color32, RichText, Stroke, Ui};
use egui_plot::{Line, MarkerShape, Points};

/// Values of the locus across its range.
const LOCUS_STEPS: usize = 41;

/// What a root locus can vary: one parameter of the car, or a front/rear pair tied to one
/// value.
#[derive(Clone, Debug, PartialEq)]
pub struct LocusKeys(pub Vec<ParamId>);

impl LocusKeys {
    /// The choices offered: the orders first, the tied pairs, then every parameter of the
    /// suspension, the tires and the body (the road, the window and the comfort factors do not
    /// move the roots).
    fn choices() -> Vec<Self> {
        let mut choices = vec![
            Self(vec![ParamId::Alpha]),
            Self(vec![ParamId::Beta]),
            Self(vec![ParamId::Payload]),
            Self(vec![ParamId::K2, ParamId::K4]),
            Self(vec![ParamId::H2, ParamId::H4]),
            Self(vec![ParamId::K1, ParamId::K3]),
            Self(vec![ParamId::H1, ParamId::H3]),
        ];
        for spec in PARAMS {
            let moves_roots = matches!(
                spec.group,
                ParamGroup::Suspension | ParamGroup::Tires | ParamGroup::BodyAndAxles
            );
            let single = Self(vec![spec.id]);
            if moves_roots && !choices.contains(&single) {
                choices.push(single);
            }
        }
        choices
    }

    /// `k2=k4`, as the CLI's `--locus` takes it.
    fn key(&self) -> String {
        self.0
            .iter()
            .map(|id| id.spec().key)
            .collect::<Vec<_>>()
            .join("=")
    }

    /// `k2 = k4 (N/m)`, for the menu and the caption.
    fn title(&self) -> String {
        let symbols: Vec<&str> = self.0.iter().map(|id| id.spec().symbol).collect();
        let unit = self.0[0].spec().unit;
        if unit.is_empty() {
            symbols.join(" = ")
        } else {
            format!("{} ({unit})", symbols.join(" = "))
        }
    }

    /// The range the locus covers: 0.05–1 for an order, else the slider's.
    fn range(&self) -> (f64, f64) {
        match self.0[0] {
            ParamId::Alpha | ParamId::Beta => (0.05, 1.0),
            id => id.spec().slider,
        }
    }

    /// The locus job for the car `params`, if its range fits the parameters' valid ranges.
    fn job(&self, params: &Params) -> Option<GridJob> {
        let (from, to) = self.range();
        let spec = self.0[0].spec();
        let axis = Axis::new(self.0.clone(), from, to, LOCUS_STEPS, spec.logarithmic).ok()?;
        Some(GridJob::Locus {
            params: params.check_ranges().ok()?,
            axis,
        })
    }
}

/// State of the modal view.
#[derive(Clone, Debug, PartialEq)]
pub struct ModesView {
    /// What the locus varies.
    pub locus: LocusKeys,
    /// The mode whose shape is drawn (index into the current run's modes).
    pub selected: usize,
    /// Whether the shape oscillates (a repaint each frame, never a recompute).
    pub animate: bool,
}

impl Default for ModesView {
    fn default() -> Self {
        Self {
            locus: LocusKeys(vec![ParamId::Alpha]),
            selected: 0,
            animate: true,
        }
    }
}

/// The colour of a mode by its dominant degree of freedom.
fn mode_color(dof: Dof) -> Color32 {
    ENTRY_COLORS[2 * dof as usize]
}

/// One locus value's roots: `(value, [(s, dominant)])`.
type LocusPoint = (f64, Vec<([f64; 2], Dof)>);

impl CentralView for ModesView {
    const INFO: ViewInfo = ViewInfo {
        car_strip: false,
        mode_label: "Roots and locus",
        ..ViewInfo::runs(
            "modes",
            "Modes",
            "Complex natural frequencies, their root locus over any parameter, mode shapes",
        )
    };

    fn csv(&self, context: &mut ViewContext<'_, '_>) -> String {
        // One row per mode: root, frequencies, damping and the shape's real and imaginary
        // parts per coordinate.
        runs_csv(context.runs, |analysis| {
            let modes = &analysis.modes;
            let column = |f: &dyn Fn(&Mode) -> f64| modes.iter().map(f).collect::<Vec<f64>>();
            let mut columns = vec![
                Column::new("re_s", "rad/s", column(&|m| m.s[0])),
                Column::new("im_s", "rad/s", column(&|m| m.s[1])),
                Column::new("f_n", "Hz", column(&|m| m.f_n_hz)),
                Column::new("f_d", "Hz", column(&|m| m.f_d_hz)),
                Column::new("zeta", "", column(&|m| m.zeta)),
            ];
            for dof in Dof::ALL {
                let key = dof.key();
                let part = |index: usize| column(&|m| m.shape[dof as usize][index]);
                columns.push(Column::new(&format!("shape_{key}_re"), "", part(0)));
                columns.push(Column::new(&format!("shape_{key}_im"), "", part(1)));
            }
            columns
        })
    }

    /// The view for the current run; the locus is asked of the compute worker and drawn as
    /// it arrives.
    fn ui(&mut self, ui: &mut Ui, context: &mut ViewContext<'_, '_>) {
        scrolled_view(ui, Self::INFO.key, |ui| {
            let Some(current) = context.runs.iter().find(|run| !run.ghost) else {
                return;
            };
            let params = current.analysis.params;
            let modes = &current.analysis.modes;
            ui.horizontal_wrapped(|ui| {
                egui::ComboBox::from_label("Root locus against")
                    .selected_text(self.locus.title())
                    .show_ui(ui, |ui| {
                        for choice in LocusKeys::choices() {
                            let (from, to) = choice.range();
                            let title = choice.title();
                            ui.selectable_value(&mut self.locus, choice.clone(), title)
                                .on_hover_text(format!(
                                    "Move {} from {} to {} with everything else fixed (--locus {})",
                                    choice.key(),
                                    format_value(from),
                                    format_value(to),
                                    choice.key()
                                ));
                        }
                    })
                    .response
                    .on_hover_text("The parameter the root locus varies, over its slider's range");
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
            let job = self.locus.job(&params);
            let mut locus: Vec<LocusPoint> = Vec::new();
            let mut progress = None;
            if let Some(job) = &job {
                context.grids.want(job);
                if let (Some(values), GridJob::Locus { axis, .. }) = (context.grids.get(job), job) {
                    if !values.is_complete() {
                        progress = Some(values.fraction_done());
                    }
                    locus = (0..axis.count)
                        .filter_map(|i| Some((axis.value(i), locus_roots(values.point(i)?))))
                        .collect();
                }
            }
            let (from, to) = self.locus.range();
            let symbol = self.locus.title();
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
                    "Roots of det M(s) in the s-plane; the traces follow {symbol} from {} (open) to {} (filled), the large markers are the current roots{}",
                    format_value(from),
                    format_value(to),
                    if progress.is_some() { " (the locus is being computed)" } else { "" }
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
                                .flat_map(|(_, roots)| roots.iter().filter(|(_, d)| *d == dof))
                                .map(|([re, im], _)| [*re, im / std::f64::consts::TAU])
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
        });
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
    let body = params.loaded_body();
    let wheelbase = body.a_m + body.b_m;
    // x: rear axle at the left. The largest deflection drawn (a body end or an axle) spans a
    // fifth of the height, whatever the mode's normalisation.
    let magnitude = |[re, im]: [f64; 2]| re.hypot(im);
    let [zc_m, theta_m, z1_m, z2_m] = mode.shape.map(magnitude);
    let largest = (zc_m + body.a_m * theta_m)
        .max(zc_m + body.b_m * theta_m)
        .max(z1_m)
        .max(z2_m)
        .max(1e-12);
    let scale_x = rect.width() * 0.8 / wheelbase as f32;
    let x_of = |x_m: f64| rect.left() + rect.width() * 0.1 + (x_m + body.b_m) as f32 * scale_x;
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
    let (rear_x, front_x) = (x_of(-body.b_m), x_of(body.a_m));
    painter.line_segment(
        [egui::pos2(rear_x, body_y), egui::pos2(front_x, body_y)],
        faint,
    );
    painter.line_segment(
        [
            egui::pos2(rear_x, body_at(-body.b_m)),
            egui::pos2(front_x, body_at(body.a_m)),
        ],
        Stroke::new(6.0, mode_color(mode.dominant)),
    );
    painter.circle_filled(
        egui::pos2(x_of(0.0), body_at(0.0)),
        4.0,
        ui.visuals().text_color(),
    );
    for (x, z, x_m) in [(rear_x, z2, -body.b_m), (front_x, z1, body.a_m)] {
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
    show_table(ui, "modes shapes", egui::Grid::new("modes shapes")
        .striped(true)
        , |ui| {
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
