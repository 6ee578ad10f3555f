//! The time view: the four degrees of freedom against time, in a transient and a long-term
//! window, with the road overlaid on request.

use super::central_view::{CentralView, ViewContext, ViewInfo};
use super::run::runs_csv;
use crate::analysis::io::csv::{self, Column};
use super::channels::{channel_name, derivative_label, first_sample, symbol};
use super::layout::{in_columns, labelled_drag, plot_height, row_if_visible};
use super::run::{current_and_pinned, cursor_entry, longest_window_s, run_entries, Run};
use super::time_plot::{time_curve, TimePlot};
use crate::analysis::recompute::Analysis;
use crate::app::car::playback::Playback;
use crate::app::plot::axis::{max_abs, Scale};
use crate::app::plot::helpers::{format_value, legend_row, LegendEntry};
use crate::model::half_car::Dof;
use crate::Derivative;
use egui::{RichText, Ui};
use egui_plot::{Line, LineStyle};

/// The time view and its settings.
#[derive(Clone, Debug, PartialEq)]
pub struct TimeView {
    /// Which derivative is plotted.
    pub derivative: Derivative,
    /// Overlay the road input on the displacement plots.
    pub show_road: bool,
    /// Length of the transient window, s.
    pub transient_s: f64,
    /// Draw the current run minus the pinned one (the viscous equivalent, say) instead of both.
    pub difference: bool,
}

impl Default for TimeView {
    fn default() -> Self {
        Self {
            derivative: Derivative::Displacement,
            show_road: false,
            transient_s: 3.0,
            difference: false,
        }
    }
}

/// The road under a degree of freedom on the time plots: z01 under bounce and the front axle,
/// z02 under the rear axle.
fn road_of(dof: Dof, analysis: &Analysis) -> Option<(&'static str, &[f64])> {
    let response = &analysis.response;
    match dof {
        Dof::Bounce | Dof::FrontAxle => Some(("road z01", &response.road_front_m)),
        Dof::RearAxle => Some(("road z02", &response.road_rear_m)),
        Dof::Pitch => None,
    }
}

/// The display scale of one degree of freedom's time plots: from the largest value drawn over
/// the whole record (both windows share it), roads included when overlaid.
fn time_scale(runs: &[Run<'_>], dof: Dof, derivative: Derivative, with_road: bool) -> Scale {
    let mut largest = 0.0_f64;
    for run in runs {
        let first = first_sample(run.analysis, dof, derivative);
        let series = run.analysis.response.series(dof, derivative);
        largest = largest.max(max_abs(series.get(first..).unwrap_or(&[])));
        if let (true, Some((_, road))) = (with_road, road_of(dof, run.analysis)) {
            largest = largest.max(max_abs(road));
        }
    }
    Scale::pick(derivative.unit(dof), largest)
}

impl CentralView for TimeView {
    const INFO: ViewInfo = ViewInfo::runs(
        "time",
        "Time",
        "Bounce, pitch and both axles against time, transient and long-term",
    );

    fn csv(&self, context: &mut ViewContext<'_, '_>) -> String {
        runs_csv(context.runs, time_columns)
    }

    /// The four degrees of freedom against time, in a transient and a long-term window, with
    /// the shared time cursor (a click or a drag on a plot sets it).
    fn ui(&mut self, ui: &mut Ui, context: &mut ViewContext<'_, '_>) {
        let runs = context.runs;
        let cursor = &mut *context.cursor;
        let Some(t_end) = longest_window_s(runs) else {
            return;
        };
        ui.horizontal_wrapped(|ui| {
            for derivative in Derivative::ALL {
                ui.selectable_value(
                    &mut self.derivative,
                    derivative,
                    derivative_label(derivative),
                );
            }
            ui.separator();
            ui.add_enabled(
                self.derivative == Derivative::Displacement,
                egui::Checkbox::new(&mut self.show_road, "Road input overlay"),
            )
            .on_hover_text(
                "Front road z01 on bounce and front axle, rear road z02 on the rear axle",
            );
            ui.separator();
            labelled_drag(
                ui,
                "Transient window",
                &mut self.transient_s,
                0.2..=60.0,
                " s",
            );
            ui.separator();
            ui.add_enabled(
                difference_of(runs).is_some(),
                egui::Checkbox::new(&mut self.difference, "Difference to the pinned run"),
            )
            .on_hover_text(
                "The current run minus the pinned one (pin a run, or switch on the viscous \
                 equivalent): where the two cars differ, in time. Needs one current run and the \
                 same time grid for both.",
            );
        });
        if self.difference {
            if let Some((current, pinned)) = difference_of(runs) {
                return difference_ui(
                    ui,
                    current,
                    pinned,
                    self.derivative,
                    self.transient_s,
                    cursor,
                );
            }
        }
        let derivative = self.derivative;
        let show_road = self.show_road && derivative == Derivative::Displacement;
        let skipped: Vec<&str> = Dof::ALL
            .into_iter()
            .filter(|&dof| {
                runs.iter()
                    .any(|run| first_sample(run.analysis, dof, derivative) > 0)
            })
            .map(symbol)
            .collect();
        if !skipped.is_empty() {
            ui.label(
                RichText::new(format!(
                    "{} is unbounded at t = 0 (the paper's rear input jumps there): sample 0 is not plotted.",
                    skipped
                        .iter()
                        .map(|s| format!("{s}{}", ["", "'", "''"][derivative as usize]))
                        .collect::<Vec<_>>()
                        .join(", ")
                ))
                .small(),
            );
        }
        let mut entries = run_entries(runs);
        if show_road {
            for run in runs.iter().filter(|run| !run.ghost) {
                entries.push(LegendEntry::dashed(
                    format!("road z01 / z02 under {}", run.name),
                    run.color.gamma_multiply(0.6),
                ));
            }
        }
        entries.push(cursor_entry());
        legend_row(ui, &entries);
        let height = plot_height(ui, 4.0);
        let windows = [
            ("transient", 0.0, self.transient_s.min(t_end)),
            ("long-term", 0.0, t_end),
        ];
        egui::ScrollArea::vertical().id_salt("time").show(ui, |ui| {
            for dof in Dof::ALL {
                row_if_visible(ui, ("time row", dof as usize), |ui| {
                    let name = channel_name(dof, derivative);
                    let scale = time_scale(runs, dof, derivative, show_road);
                    let unit = scale.unit();
                    in_columns(ui, windows.len(), |column, index| {
                        let (window, t_min, t_max) = windows[index];
                        column.label(format!(
                            "{} · {window} [{}, {}] s",
                            dof.label(),
                            t_min,
                            format_value(t_max)
                        ));
                        let plot = TimePlot {
                            record_name: format!("time {} {window}", symbol(dof)),
                            window: (t_min, t_max),
                            t_end,
                            y_name: name.clone(),
                            y_axis: format!("{name} ({unit})"),
                            scale,
                            height,
                            from_zero: false,
                        };
                        plot.show(column, ("time", dof as usize, window), cursor, |plot_ui| {
                            let mut drawn_roads: Vec<&[f64]> = Vec::new();
                            for run in runs {
                                let response = &run.analysis.response;
                                let first = first_sample(run.analysis, dof, derivative);
                                let series = response.series(dof, derivative);
                                let points =
                                    time_curve(response, series, (t_min, t_max), first, scale);
                                plot_ui.line(run.line(run.name.clone(), points));
                                let road =
                                    road_of(dof, run.analysis).filter(|_| show_road && !run.ghost);
                                if let Some((road_name, road)) = road {
                                    // The same road under every sweep value is drawn once.
                                    if !drawn_roads.contains(&road) {
                                        drawn_roads.push(road);
                                        let points =
                                            time_curve(response, road, (t_min, t_max), 0, scale);
                                        plot_ui.line(
                                            Line::new(
                                                format!("{road_name} · {}", run.name),
                                                points,
                                            )
                                            .color(run.color.gamma_multiply(0.6))
                                            .style(LineStyle::dashed_dense())
                                            .width(1.0),
                                        );
                                    }
                                }
                            }
                        });
                    });
                });
            }
        });
    }
}

/// The current run and the pinned one, when a difference of the two can be drawn: one current
/// run, a pinned one, and the same sample times.
fn difference_of<'r, 'a>(runs: &'r [Run<'a>]) -> Option<(&'r Run<'a>, &'r Run<'a>)> {
    current_and_pinned(runs)
        .filter(|(run, pinned)| run.analysis.response.t_s == pinned.analysis.response.t_s)
}

/// The four degrees of freedom of `current − pinned` against time, both windows.
fn difference_ui(
    ui: &mut Ui,
    current: &Run<'_>,
    pinned: &Run<'_>,
    derivative: Derivative,
    transient_s: f64,
    cursor: &mut Playback,
) {
    let response = &current.analysis.response;
    let t_end = response.t_s.last().copied().unwrap_or(0.0);
    let name = format!("{} − {}", current.name, pinned.name);
    legend_row(
        ui,
        &[
            LegendEntry::line(name.clone(), current.color),
            cursor_entry(),
        ],
    );
    let height = plot_height(ui, 4.0);
    let windows = [("transient", transient_s.min(t_end)), ("long-term", t_end)];
    egui::ScrollArea::vertical().id_salt("time difference").show(ui, |ui| {
        for dof in Dof::ALL {
            row_if_visible(ui, ("time difference row", dof as usize), |ui| {
                let first = first_sample(current.analysis, dof, derivative).max(first_sample(
                    pinned.analysis,
                    dof,
                    derivative,
                ));
                let difference: Vec<f64> = response
                    .series(dof, derivative)
                    .iter()
                    .zip(pinned.analysis.response.series(dof, derivative))
                    .map(|(a, b)| a - b)
                    .collect();
                let scale = Scale::pick(
                    derivative.unit(dof),
                    max_abs(difference.get(first..).unwrap_or(&[])),
                );
                let channel = channel_name(dof, derivative);
                in_columns(ui, windows.len(), |column, index| {
                    let (window, t_max) = windows[index];
                    column.label(format!(
                        "difference of {} · {window} [0, {}] s",
                        dof.label(),
                        format_value(t_max)
                    ));
                    let plot = TimePlot {
                        record_name: format!("time difference {} {window}", symbol(dof)),
                        window: (0.0, t_max),
                        t_end,
                        y_name: format!("Δ{channel}"),
                        y_axis: format!("Δ{channel} ({})", scale.unit()),
                        scale,
                        height,
                        from_zero: false,
                    };
                    plot.show(
                        column,
                        ("time difference", dof as usize, window),
                        cursor,
                        |plot_ui| {
                            let points =
                                time_curve(response, &difference, (0.0, t_max), first, scale);
                            plot_ui.line(current.line(name.clone(), points));
                        },
                    );
                });
            });
        }
    });
}

/// The columns of one run against time: the four coordinates with their derivatives, the
/// road under each wheel and the derived outputs (the phase portrait exports the same).
pub(super) fn time_columns(analysis: &Analysis) -> Vec<Column> {
    let response = &analysis.response;
    let mut columns = vec![csv::time_column(&response.t_s)];
    columns.extend(csv::channel_columns(|dof, derivative| {
        response.series(dof, derivative)
    }));
    columns.push(Column::new("road_z01", "m", response.road_front_m.clone()));
    columns.push(Column::new("road_z02", "m", response.road_rear_m.clone()));
    columns.extend(csv::derived_columns(&analysis.derived));
    columns
}
