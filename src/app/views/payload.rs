//! The payload view: does fractional damping keep the ride when the car is loaded? The bounce
//! and pitch modes, the bounce peak and the bump overshoot against payload for the car, its
//! viscous equivalent and the integer-order car (computed by the compute worker), and the
//! single mass on one element that the CRONE argument starts from.

use super::central_view::{CentralView, ViewContext, ViewInfo};
use super::layout::{in_columns, labelled_count, labelled_drag, scrolled_view};
use crate::analysis::damping::load::{load_table, verdict, LoadCurve, LoadModel, LoadPoint};
use crate::analysis::damping::sdof::Sdof;
use crate::analysis::explore::{load_points, Axis, GridJob};
use crate::app::plot::axis::AxisKind;
use crate::app::plot::drawn::record_plot;
use crate::app::plot::helpers::{format_value, legend_row, plot, LegendEntry, ENTRY_COLORS};
use crate::{ParamId, Params};
use egui::{Color32, Ui};
use egui_plot::{Line, LineStyle};

/// Samples of each step response.
const STEP_SAMPLES: usize = 300;

/// The scaled time the step responses cover, `ω t`.
const STEP_SCALED_END: f64 = 12.0;

/// The masses of the single-mass comparison, as multiples of the car's front share.
const MASS_FACTORS: [f64; 3] = [1.0, 2.0, 4.0];

/// State of the payload view.
#[derive(Clone, Debug, PartialEq)]
pub struct PayloadView {
    /// The lightest payload, kg.
    pub from_kg: f64,
    /// The heaviest payload, kg.
    pub to_kg: f64,
    /// Payloads in the sweep.
    pub points: usize,
}

impl Default for PayloadView {
    fn default() -> Self {
        Self {
            from_kg: 0.0,
            to_kg: 400.0,
            points: 17,
        }
    }
}

/// Each model's colour (the ENTRY_COLORS of the first, third and fifth entries).
fn model_color(model: LoadModel) -> Color32 {
    match model {
        LoadModel::Fractional => ENTRY_COLORS[0],
        LoadModel::ViscousEquivalent => ENTRY_COLORS[2],
        LoadModel::IntegerOrder => ENTRY_COLORS[4],
    }
}

/// Each model's line style, so that the curves differ without colour too.
fn model_style(model: LoadModel) -> LineStyle {
    match model {
        LoadModel::Fractional => LineStyle::Solid,
        LoadModel::ViscousEquivalent => LineStyle::dashed_loose(),
        LoadModel::IntegerOrder => LineStyle::dashed_dense(),
    }
}

impl PayloadView {
    /// The sweep's job for the car `params`, or why there is none.
    fn job(&self, params: &Params) -> Result<GridJob, String> {
        let payloads = Axis::new(
            vec![ParamId::Payload],
            self.from_kg,
            self.to_kg,
            self.points,
            false,
        )
        .map_err(|error| format!("payload range: {error}"))?;
        let params = params.check_ranges().map_err(|error| error.to_string())?;
        Ok(GridJob::Load { params, payloads })
    }

    /// The controls of the sweep.
    fn controls_ui(&mut self, ui: &mut Ui) {
        ui.horizontal_wrapped(|ui| {
            let max = ParamId::Payload.spec().valid.max;
            labelled_drag(ui, "Payload from", &mut self.from_kg, 0.0..=max, " kg");
            labelled_drag(ui, "to", &mut self.to_kg, 0.0..=max, " kg");
            labelled_count(ui, "Points", &mut self.points, 2..=200);
        })
        .response
        .on_hover_text(
            "The payloads of the sweep, placed at the payload position of the side panel \
             (forward of the unloaded centre of mass)",
        );
    }
}

impl PayloadView {
    /// The three models' curves from the points of `job` that have arrived, or why there are
    /// none.
    fn curves(&self, job: &GridJob, params: &Params, context: &ViewContext<'_, '_>) -> Result<Vec<LoadCurve>, String> {
        let GridJob::Load { payloads, .. } = job else {
            return Err("not a load sweep".to_owned());
        };
        let mut curves: Vec<LoadCurve> = LoadModel::ALL
            .iter()
            .map(|&model| LoadCurve {
                model,
                car: *params,
                points: Vec::new(),
            })
            .collect();
        if let Some(values) = context.grids.get(job) {
            for index in 0..payloads.count {
                if let Some(point) = values.point(index) {
                    for (model, p) in load_points(payloads.value(index), point) {
                        curves[model as usize].points.push(p);
                    }
                }
            }
            if let Some((_, why)) = values.gaps() {
                return Err(format!("No load sweep: {why}"));
            }
        }
        Ok(curves)
    }
}

impl CentralView for PayloadView {
    const INFO: ViewInfo = ViewInfo {
        car_strip: false,
        tab: Some("modes"),
        mode_label: "Under load: ζ against payload",
        ..ViewInfo::runs(
            "payload",
            "Payload",
            "Does fractional damping keep the ride when the car is loaded? ζ, f_n, peaks against payload",
        )
    };

    /// The load sweep as the CLI's `load` command writes it: a row per payload and model.
    fn csv(&self, context: &mut ViewContext<'_, '_>) -> String {
        let params = *context.params;
        let Ok(job) = self.job(&params) else {
            return String::new();
        };
        context.grids.want(&job);
        load_table(&self.curves(&job, &params, context).unwrap_or_default())
    }

    fn ui(&mut self, ui: &mut Ui, context: &mut ViewContext<'_, '_>) {
        scrolled_view(ui, Self::INFO.key, |ui| {
            let Some(current) = context.runs.iter().find(|run| !run.ghost) else {
                return;
            };
            let params = current.analysis.params;
            self.controls_ui(ui);
            let job = match self.job(&params) {
                Ok(job) => job,
                Err(message) => {
                    ui.colored_label(ui.visuals().error_fg_color, message);
                    return;
                }
            };
            context.grids.want(&job);
            let GridJob::Load { payloads, .. } = &job else {
                return;
            };
            let curves = match self.curves(&job, &params, context) {
                Ok(curves) => curves,
                Err(message) => {
                    ui.colored_label(ui.visuals().error_fg_color, message);
                    return;
                }
            };
            let complete = curves[0].points.len() == payloads.count;
            ui.label(if complete {
                verdict(&curves)
            } else {
                "The load sweep is being computed…".to_owned()
            });
            legend_row(
                ui,
                &LoadModel::ALL.map(|model| match model {
                    LoadModel::Fractional => LegendEntry::line(model.label(), model_color(model)),
                    _ => LegendEntry::dashed(model.label(), model_color(model)),
                }),
            );
            // Three rows of plots (two of the sweep, one of the single mass) share the height.
            let height = ((ui.available_height() - 330.0) / 3.0).clamp(120.0, 300.0);
            type Quantity = fn(&LoadPoint) -> Option<f64>;
            let panels: [(&str, &str, Quantity, Option<Quantity>); 4] = [
                (
                    "Damping ratio ζ: bounce (and pitch, thinner)",
                    "ζ",
                    |p| p.bounce_zeta,
                    Some(|p| p.pitch_zeta),
                ),
                (
                    "Natural frequency f_n: bounce (and pitch, thinner)",
                    "f_n (Hz)",
                    |p| p.bounce_fn_hz,
                    Some(|p| p.pitch_fn_hz),
                ),
                (
                    "Bounce peak of |zc/z01|",
                    "|zc/z01| (m/m)",
                    |p| p.bounce_peak,
                    None,
                ),
                (
                    "Over the bump: max |zc| per unit bump height",
                    "max |zc| / |h| (m/m)",
                    |p| p.bump_overshoot,
                    None,
                ),
            ];
            in_columns(ui, panels.len(), |column, index| {
                let (title, y_label, main, thin) = panels[index];
                column.label(title);
                let id = format!("payload plot {index}");
                let shown = plot(id.as_str())
                    .height(height)
                    .x_axis_label("payload (kg)")
                    .y_axis_label(y_label)
                    .show(column, |plot_ui| {
                        for curve in &curves {
                            let series = |quantity: Quantity| -> Vec<[f64; 2]> {
                                curve
                                    .points
                                    .iter()
                                    .filter_map(|p| Some([p.payload_kg, quantity(p)?]))
                                    .collect()
                            };
                            let color = model_color(curve.model);
                            let style = model_style(curve.model);
                            plot_ui.line(
                                Line::new(curve.model.label(), series(main))
                                    .color(color)
                                    .style(style)
                                    .width(2.0),
                            );
                            if let Some(thin) = thin {
                                plot_ui.line(
                                    Line::new(format!("{} · pitch", curve.model.label()), series(thin))
                                        .color(color.gamma_multiply(0.6))
                                        .style(style)
                                        .width(1.0),
                                );
                            }
                        }
                    });
                record_plot(column, &id, &shown, AxisKind::Decimal, AxisKind::Decimal);
            });
            ui.separator();
            single_mass_ui(ui, context, &params, height);
        });
    }
}

/// The single mass on one element: the car's front suspension under its share of the body,
/// doubled and quadrupled, without its spring (the responses collapse on `ω_u t`) and with
/// its spring and a dashpot (they do not).
fn single_mass_ui(ui: &mut Ui, context: &mut ViewContext<'_, '_>, params: &Params, height: f32) {
    let body = params.loaded_body();
    let share = body.mass_kg * body.b_m / (body.a_m + body.b_m);
    let springpots: Vec<Sdof> = MASS_FACTORS
        .iter()
        .filter_map(|factor| Sdof::new(factor * share, 0.0, params.h2.max(1e-9), params.alpha).ok())
        .collect();
    let dashpots: Vec<Sdof> = MASS_FACTORS
        .iter()
        .filter_map(|factor| {
            Sdof::new(factor * share, params.k2_n_per_m, params.h2.max(1e-9), 1.0).ok()
        })
        .collect();
    let corner_hz =
        (params.k2_n_per_m / params.h2.max(1e-9)).powf(1.0 / params.alpha) / std::f64::consts::TAU;
    ui.label(format!(
        "One mass on one element (the front suspension under {} kg, its double and its \
         quadruple). Without the spring the roots of M s² + h s^α lie at the angle π/(2−α) for \
         every mass, so ζ = −cos(π/(2−α)) = {} and the step responses fall on one curve of \
         ω_u t, ω_u = (h/M)^(1/(2−α)); with a spring and a dashpot (α = 1) ζ = h/(2√(kM)) falls \
         as the mass grows. The objection: a springpot alone carries no static load (under its \
         weight it creeps as t^α), so the car needs k2 > 0, and the element acts as a springpot \
         only above its corner (k2/h2)^(1/α) = {} Hz.",
        format_value(share.round()),
        format_value(-(std::f64::consts::PI / (2.0 - params.alpha)).cos()),
        format_value(corner_hz)
    ));
    let jobs = [springpots, dashpots].map(|elements| GridJob::Steps {
        elements,
        scaled_end: STEP_SCALED_END,
        count: STEP_SAMPLES,
    });
    for job in &jobs {
        context.grids.want(job);
    }
    let titles = [
        ("springpot alone, k = 0", "ω_u t (ω_u = (h/M)^(1/(2−α)))"),
        ("spring + dashpot, α = 1", "ω_n t (ω_n = √(k2/M))"),
    ];
    in_columns(ui, 2, |column, index| {
        let job = &jobs[index];
        let (title, x_label) = titles[index];
        column.label(title);
        let id = format!("single mass plot {index}");
        let values = context.grids.get(job);
        let shown = plot(id.as_str())
            .height(height)
            .x_axis_label(x_label)
            .y_axis_label("x / unit base step (m/m)")
            .show(column, |plot_ui| {
                let Some(values) = values else {
                    return;
                };
                for (j, factor) in MASS_FACTORS.iter().enumerate() {
                    let points: Vec<[f64; 2]> = (0..STEP_SAMPLES)
                        .filter_map(|i| {
                            let x = (*values.point(i)?.get(j)?)?;
                            let scaled = STEP_SCALED_END * i as f64 / (STEP_SAMPLES - 1) as f64;
                            Some([scaled, x])
                        })
                        .collect();
                    let style = [
                        LineStyle::Solid,
                        LineStyle::dashed_loose(),
                        LineStyle::dashed_dense(),
                    ][j];
                    plot_ui.line(
                        Line::new(format!("{factor} M"), points)
                            .color(ENTRY_COLORS[2 * j + 1])
                            .style(style)
                            .width(2.0),
                    );
                }
            });
        record_plot(column, &id, &shown, AxisKind::Decimal, AxisKind::Decimal);
    });
    legend_row(
        ui,
        &MASS_FACTORS
            .iter()
            .enumerate()
            .map(|(j, factor)| {
                let name = format!(
                    "M × {factor} ({} kg)",
                    format_value((factor * share).round())
                );
                if j == 0 {
                    LegendEntry::line(name, ENTRY_COLORS[2 * j + 1])
                } else {
                    LegendEntry::dashed(name, ENTRY_COLORS[2 * j + 1])
                }
            })
            .collect::<Vec<_>>(),
    );
}
