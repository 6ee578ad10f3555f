//! The paper's ride comfort: the running a_v without frequency weighting, its maximum, and with
//! a sweep the maximum against the swept value.

use super::central_view::{CentralView, ViewContext, ViewInfo};
use super::run::runs_csv;
use crate::analysis::io::csv::{self, Column};
use super::layout::{in_columns, plot_columns, plot_height, scrolled_view};
use super::run::{cursor_entry, longest_window_s, run_entries, Run, SweepPoint};
use super::time_plot::{time_curve, TimePlot};
use crate::app::car::playback::{sample_at, Playback, CURSOR_COLOR, CURSOR_NAME};
use crate::app::plot::axis::{max_abs, AxisKind, Scale};
use crate::app::plot::drawn::record_plot;
use crate::app::plot::helpers::{
    format_value, hover_label, legend_row, plot, LegendEntry, Swatch, EXCITATION_COLOR,
};
use crate::RoadProfile;
use egui::{RichText, Ui};
use egui_plot::{Line, MarkerShape, Points};

/// The paper's comfort view.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ComfortView {
}

impl CentralView for ComfortView {
    const INFO: ViewInfo = ViewInfo::runs(
        "comfort",
        "Paper a_v",
        "The paper's ride comfort: running a_v without frequency weighting",
    );

    fn csv(&self, context: &mut ViewContext<'_, '_>) -> String {
        runs_csv(context.runs, |analysis| {
            vec![
                csv::time_column(&analysis.response.t_s),
                Column::new("a_v", "m/s²", analysis.comfort.running_av_mps2.clone()),
            ]
        })
    }

    /// Running a_v over time with its maximum and the shared time cursor marked; with a sweep,
    /// maximum a_v against the swept value.
    fn ui(&mut self, ui: &mut Ui, context: &mut ViewContext<'_, '_>) {
        scrolled_view(ui, Self::INFO.key, |ui| {
            let runs = context.runs;
            let cursor = &mut *context.cursor;
            comfort_ui(ui, runs, context.sweep, cursor);
        });
    }
}

fn comfort_ui(
    ui: &mut Ui,
    runs: &[Run<'_>],
    sweep: Option<&(String, Vec<SweepPoint>)>,
    cursor: &mut Playback,
) {
    if let Some(run) = runs.iter().find(|run| !run.ghost) {
        let params = run.analysis.params;
        let start = match params.road_profile {
            RoadProfile::Random => "zero before t = 0, as ISO 2631's running RMS: the record is a window into a stationary ride",
            RoadProfile::Sine | RoadProfile::Bump => "over [0, t] while t is shorter: the car starts at rest",
        };
        ui.label(format!(
            "a_v = sqrt(kx² (L θ'')² + kz² zc''²), kx = {}, kz = {}, L = {} m, running RMS over the preceding {} s ({start}; no frequency weighting, as in the paper).",
            format_value(params.comfort_kx),
            format_value(params.comfort_kz),
            format_value(params.comfort_length_m),
            format_value(run.analysis.comfort.window_s)
        ));
    }
    for run in runs {
        let comfort = &run.analysis.comfort;
        ui.label(
            RichText::new(format!(
                "{}: max a_v = {} m/s² at t = {} s; overall RMS over [{}, {}] s = {} m/s²",
                run.name,
                format_value(comfort.max_av_mps2),
                format_value(comfort.max_at_s),
                format_value(comfort.interval_s.0),
                format_value(comfort.interval_s.1),
                format_value(comfort.overall_rms_mps2)
            ))
            .color(run.color),
        );
    }
    let mut entries = run_entries(runs);
    entries.push(LegendEntry {
        name: "max a_v (diamond)".to_owned(),
        swatch: Swatch::Marker(runs.first().map_or(EXCITATION_COLOR, |run| run.color)),
    });
    entries.push(cursor_entry());
    legend_row(ui, &entries);
    let count: usize = if sweep.is_some() { 2 } else { 1 };
    // Rows, not plots per column: one plot beside an empty cell still fills one row (the a_v
    // plot alone had been given two rows' height, its time axis below the screen).
    let rows = count.div_ceil(plot_columns(ui));
    let height = plot_height(ui, rows as f32);
    let t_end = longest_window_s(runs).unwrap_or(0.0);
    let scale = Scale::pick(
        "m/s²",
        runs.iter()
            .map(|run| max_abs(&run.analysis.comfort.running_av_mps2))
            .fold(0.0, f64::max),
    );
    in_columns(ui, count, |ui, index| {
        if index == 0 {
            av_plot(ui, runs, cursor, scale, height, t_end);
        } else if let Some((axis, points)) = sweep {
            sweep_plot(ui, axis, points, height);
        }
    });
}

/// The running a_v of every run.
fn av_plot(
    ui: &mut Ui,
    runs: &[Run<'_>],
    cursor: &mut Playback,
    scale: Scale,
    height: f32,
    t_end: f64,
) {
    ui.label("Running a_v");
    let plot = TimePlot {
        record_name: "comfort a_v".to_owned(),
        window: (0.0, t_end),
        t_end,
        y_name: "a_v".to_owned(),
        y_axis: format!("a_v ({})", scale.unit()),
        scale,
        height,
        from_zero: true,
    };
    let cursor_s = cursor.time_s;
    plot.show(ui, "comfort", cursor, |plot_ui| {
        for run in runs {
            let response = &run.analysis.response;
            let comfort = &run.analysis.comfort;
            let points = time_curve(response, &comfort.running_av_mps2, (0.0, t_end), 0, scale);
            plot_ui.line(run.line(run.name.clone(), points));
            plot_ui.points(
                Points::new(
                    format!("max a_v · {}", run.name),
                    vec![[comfort.max_at_s, scale.apply(comfort.max_av_mps2)]],
                )
                .color(run.color)
                .shape(MarkerShape::Diamond)
                .radius(5.0),
            );
            if let (false, Some(av)) = (
                run.ghost,
                sample_at(response, &comfort.running_av_mps2, cursor_s),
            ) {
                plot_ui.points(
                    Points::new(CURSOR_NAME, vec![[cursor_s, scale.apply(av)]])
                        .color(CURSOR_COLOR)
                        .radius(4.0),
                );
            }
        }
    });
}

/// Maximum a_v against the swept value.
fn sweep_plot(ui: &mut Ui, axis: &str, points: &[SweepPoint], height: f32) {
    ui.label("Maximum a_v against the swept value (red line and dots)");
    let scale = Scale::pick("m/s²", max_abs(points.iter().map(|p| &p.max_av_mps2)));
    let shown = plot("comfort sweep")
        .height(height)
        .x_axis_label(axis.to_owned())
        .y_axis_label(format!("max a_v ({})", scale.unit()))
        .label_formatter(hover_label(
            "value",
            Scale::si(""),
            "max a_v".to_owned(),
            scale,
            false,
        ))
        .include_y(0.0)
        .show(ui, |plot_ui| {
            let series: Vec<[f64; 2]> = points
                .iter()
                .map(|p| [p.value, scale.apply(p.max_av_mps2)])
                .collect();
            plot_ui.line(Line::new("max a_v", series.clone()).color(EXCITATION_COLOR));
            plot_ui.points(
                Points::new("sweep values", series)
                    .radius(4.0)
                    .color(EXCITATION_COLOR),
            );
        });
    record_plot(
        ui,
        "comfort sweep",
        &shown,
        AxisKind::Decimal,
        AxisKind::Decimal,
    );
}
