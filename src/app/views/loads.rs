//! Suspension travel and dynamic tire load against time: what packaging (bump stops) and
//! safety (road holding) limit.

use super::central_view::{CentralView, ViewContext, ViewInfo};
use super::run::runs_csv;
use crate::analysis::io::csv;
use super::layout::{in_columns, scale_y, show_table};
use super::run::{cursor_entry, exact_rms_cell, longest_window_s, run_entries, Run};
use super::time_plot::{time_curve, TimePlot};
use crate::analysis::response::derived::{static_tire_load_n, Derived};
use crate::app::car::playback::Playback;
use crate::app::plot::axis::{max_abs, AxisKind, Scale};
use crate::app::plot::drawn::record_plot;
use crate::app::plot::helpers::{
    format_value, hover_label, legend_row, log10_grid, log10_tick_label, plot, LegendEntry,
};
use egui::{RichText, Ui};
use egui_plot::{HLine, Line, LineStyle};

/// Table scale of each output: travel in mm, load in kN.
fn scale(output: Derived) -> (f64, &'static str) {
    if output.is_tire_load() {
        (1e-3, "kN")
    } else {
        (1e3, "mm")
    }
}

/// The loads view (it has no settings).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct LoadsView;

impl CentralView for LoadsView {
    const INFO: ViewInfo = ViewInfo::runs(
        "loads",
        "Loads",
        "Suspension travel and dynamic tire load, in time and per unit road input",
    );

    fn csv(&self, context: &mut ViewContext<'_, '_>) -> String {
        runs_csv(context.runs, |analysis| {
            let mut columns = vec![csv::time_column(&analysis.response.t_s)];
            columns.extend(csv::derived_columns(&analysis.derived));
            columns
        })
    }

    fn ui(&mut self, ui: &mut Ui, context: &mut ViewContext<'_, '_>) {
        let runs = context.runs;
        let cursor = &mut *context.cursor;
        // A vertical scroll keeps every plot full height under the car strip on a short window.
        // Three plot rows share what the window leaves below the table (about 200 pt).
        let height = ((ui.available_height() - 200.0) / 3.0).clamp(180.0, 300.0);
        egui::ScrollArea::vertical().id_salt("loads").show(ui, |ui| loads_ui_content(ui, runs, cursor, height));
    }
}

fn loads_ui_content(ui: &mut Ui, runs: &[Run<'_>], cursor: &mut Playback, height: f32) {
    let t_end = longest_window_s(runs).unwrap_or(0.0);
    ui.label(
        "Suspension travel zc1 − z1, zc2 − z2 (positive: extended) and dynamic tire load −F1, −F3 \
         (positive: pressed harder onto the road; from Newton's law on the body and axles). A \
         dynamic load below −(static load), the dashed line, means the wheel leaves the road.",
    );
    // A table wider than a phone scrolls sideways instead of widening the view.
    egui::ScrollArea::horizontal()
        .id_salt("loads table scroll")
        .show(ui, |ui| table(ui, runs));
    let mut entries = run_entries(runs);
    entries.push(LegendEntry::dashed(
        "lift-off: −(static load)",
        ui.visuals().text_color(),
    ));
    entries.push(cursor_entry());
    legend_row(ui, &entries);
    in_columns(ui, Derived::ALL.len(), |column, index| {
        output_plot(column, runs, cursor, Derived::ALL[index], height, t_end);
    });
    frf_row(ui, runs, height);
}

/// The lift-off level of a tire load, N: minus the static load of the first live run.
fn lift_off_n(runs: &[Run<'_>], output: Derived) -> Option<f64> {
    let run = runs.iter().find(|run| !run.ghost)?;
    Some(-static_tire_load_n(&run.analysis.params, output.wheel()))
}

/// One output against time.
fn output_plot(
    ui: &mut Ui,
    runs: &[Run<'_>],
    cursor: &mut Playback,
    output: Derived,
    height: f32,
    t_end: f64,
) {
    // Skip t = 0 where the paper's rear input makes the load unbounded.
    let series = |run: &Run<'_>| -> f64 {
        max_abs(
            run.analysis.derived[output as usize]
                .get(1..)
                .unwrap_or(&[]),
        )
    };
    let lift_off = lift_off_n(runs, output).filter(|_| output.is_tire_load());
    let largest = runs
        .iter()
        .map(series)
        .fold(lift_off.map_or(0.0, f64::abs), f64::max);
    let scale = Scale::pick(output.unit(), largest);
    let unit = scale.unit();
    ui.label(output.label());
    let plot = TimePlot {
        record_name: format!("loads {}", output.key()),
        window: (0.0, t_end),
        t_end,
        y_name: output.key().to_owned(),
        y_axis: format!("{} ({unit})", output.key()),
        scale,
        height,
        from_zero: false,
    };
    plot.show(ui, ("loads", output as usize), cursor, |plot_ui| {
        for run in runs {
            let response = &run.analysis.response;
            let series = &run.analysis.derived[output as usize];
            let points = time_curve(response, series, (0.0, t_end), 1, scale);
            plot_ui.line(run.line(run.name.clone(), points));
        }
        if let Some(lift_off) = lift_off {
            plot_ui.hline(
                HLine::new(
                    format!("lift-off −{} {unit}", format_value(-scale.apply(lift_off))),
                    scale.apply(lift_off),
                )
                .style(LineStyle::dashed_loose()),
            );
        }
    });
}

/// The derived outputs' FRF per unit road height at the front (solid) and rear (dashed) wheel.
fn frf_row(ui: &mut Ui, runs: &[Run<'_>], height: f32) {
    in_columns(ui, 2, |column, index| {
        let loads = index == 1;
        let (title, si_unit) = if loads {
            (
                "|tire load| per unit road height (front input solid, rear dashed)",
                "N/m",
            )
        } else {
            (
                "|suspension travel| per unit road height (front input solid, rear dashed)",
                "m/m",
            )
        };
        let outputs = if loads { [2, 3] } else { [0, 1] };
        // [log10 f, |H|] of each run, output and wheel, in SI units.
        let mut curves = Vec::new();
        for run in runs {
            let analysis = run.analysis;
            for output in outputs {
                for wheel in 0..2 {
                    let points: Vec<[f64; 2]> = analysis
                        .frf
                        .f_hz
                        .iter()
                        .zip(&analysis.derived_frf)
                        .step_by(4)
                        .map(|(f, h)| [f.log10(), h[2 * output + wheel].norm()])
                        .collect();
                    curves.push((run, output, wheel, points));
                }
            }
        }
        let scale = Scale::pick(
            si_unit,
            max_abs(
                curves
                    .iter()
                    .flat_map(|curve| curve.3.iter().map(|p| &p[1])),
            ),
        );
        let unit = scale.unit();
        column.label(title);
        let mut entries = Vec::new();
        let mut names = Vec::new();
        for (run, output, wheel, _) in &curves {
            let name = format!(
                "{} · {} · {}",
                Derived::ALL[*output].key(),
                if *wheel == 0 { "z01" } else { "z02" },
                run.name
            );
            let color = if output % 2 == 0 {
                run.color
            } else {
                run.color.gamma_multiply(0.55)
            };
            entries.push(if *wheel == 0 && !run.ghost {
                LegendEntry::line(name.clone(), color)
            } else {
                LegendEntry::dashed(name.clone(), color)
            });
            names.push((name, color));
        }
        legend_row(column, &entries);
        let shown = plot(("loads frf", loads))
            .height(height)
            .x_axis_label("f (Hz), log scale")
            .y_axis_label(format!("|H| ({unit})"))
            .x_grid_spacer(log10_grid)
            .x_axis_formatter(log10_tick_label)
            .label_formatter(hover_label(
                "f",
                Scale::si("Hz"),
                "|H|".to_owned(),
                scale,
                true,
            ))
            .include_y(0.0)
            .show(column, |plot_ui| {
                for ((run, _, wheel, mut points), (name, color)) in curves.into_iter().zip(names) {
                    scale_y(&mut points, scale);
                    let style = if wheel == 0 {
                        run.style()
                    } else {
                        LineStyle::dashed_dense()
                    };
                    plot_ui.line(
                        Line::new(name, points)
                            .color(color)
                            .style(style)
                            .width(run.width()),
                    );
                }
            });
        record_plot(
            column,
            if loads {
                "loads frf load"
            } else {
                "loads frf travel"
            },
            &shown,
            AxisKind::Log10,
            AxisKind::Decimal,
        );
    });
}

/// Peak and RMS of each output per run, against the static load; the exact RMS on the random
/// road.
fn table(ui: &mut Ui, runs: &[Run<'_>]) {
    show_table(ui, "loads table", egui::Grid::new("loads table").striped(true), |ui| {
        for heading in [
            "run",
            "output",
            "peak |·|",
            "RMS",
            "exact RMS (random road)",
            "peak / static load",
        ] {
            ui.label(RichText::new(heading).strong());
        }
        ui.end_row();
        for run in runs {
            for output in Derived::ALL {
                let (factor, unit) = scale(output);
                let series = &run.analysis.derived[output as usize][1..];
                let peak = series.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
                let rms =
                    (series.iter().map(|v| v * v).sum::<f64>() / series.len().max(1) as f64).sqrt();
                ui.label(RichText::new(&run.name).color(run.color));
                ui.label(output.label());
                ui.label(format!("{} {unit}", format_value(peak * factor)));
                ui.label(format!("{} {unit}", format_value(rms * factor)));
                exact_rms_cell(
                    ui,
                    run.analysis.random.as_ref(),
                    |stats| {
                        (
                            stats.derived[output as usize],
                            stats.error_estimate.derived[output as usize],
                        )
                    },
                    factor,
                    unit,
                );
                if output.is_tire_load() {
                    let ratio = peak / static_tire_load_n(&run.analysis.params, output.wheel());
                    ui.label(format!("{} %", format_value(100.0 * ratio)));
                } else {
                    ui.label("–");
                }
                ui.end_row();
            }
        }
    });
}
