//! Suspension travel and dynamic tire load against time: what packaging (bump stops) and
//! safety (road holding) limit.

use super::playback::Playback;
use super::plot_util::{envelope, format_value, hover_label, log10_grid, log10_tick_label, plot};
use super::views::{longest_window_s, Run};
use crate::analysis::outputs::{static_tire_load_n, Derived};
use egui::{RichText, Ui};
use egui_plot::{HLine, Line, LineStyle};

/// Plot scale of each output: travel in mm, load in kN.
fn scale(output: Derived) -> (f64, &'static str) {
    if output.is_tire_load() {
        (1e-3, "kN")
    } else {
        (1e3, "mm")
    }
}

/// The loads view.
pub fn loads_ui(ui: &mut Ui, runs: &[Run<'_>], cursor: &mut Playback) {
    // A vertical scroll keeps every plot full height under the car strip on a short window.
    // Three plot rows share what the window leaves below the table (about 200 pt).
    let height = ((ui.available_height() - 200.0) / 3.0).clamp(180.0, 300.0);
    egui::ScrollArea::vertical().show(ui, |ui| loads_ui_content(ui, runs, cursor, height));
}

fn loads_ui_content(ui: &mut Ui, runs: &[Run<'_>], cursor: &mut Playback, height: f32) {
    let t_end = longest_window_s(runs).unwrap_or(0.0);
    ui.label(
        "Suspension travel zc1 − z1, zc2 − z2 (positive: extended) and dynamic tire load −F1, −F3 \
         (positive: pressed harder onto the road; from Newton's law on the body and axles). A \
         dynamic load below −(static load), the dashed line, means the wheel leaves the road.",
    );
    table(ui, runs);
    for pair in Derived::ALL.chunks(2) {
        ui.columns(2, |columns| {
            for (column, &output) in columns.iter_mut().zip(pair) {
                let (factor, unit) = scale(output);
                column.label(output.label());
                let name = output.key().to_owned();
                let shown = plot(("loads", output as usize), true)
                    .allow_drag(false)
                    .height(height)
                    .x_axis_label("t (s)")
                    .y_axis_label(format!("{} ({unit})", output.key()))
                    .label_formatter(hover_label("t", "s", name, unit, false))
                    .show(column, |plot_ui| {
                        for run in runs {
                            let response = &run.analysis.response;
                            let end = response.t_s.last().copied().unwrap_or(0.0);
                            // Skip t = 0 where the paper's rear input makes the load unbounded;
                            // scale only the points drawn.
                            let mut points = envelope(
                                &response.t_s,
                                &run.analysis.derived[output as usize],
                                0.0,
                                end,
                                1,
                            );
                            for point in &mut points {
                                point[1] *= factor;
                            }
                            plot_ui.line(
                                Line::new(run.name.clone(), points)
                                    .color(run.color)
                                    .width(1.6),
                            );
                        }
                        if output.is_tire_load() {
                            if let Some(run) = runs.iter().find(|run| !run.ghost) {
                                let lift_off =
                                    -static_tire_load_n(&run.analysis.params, output.wheel())
                                        * factor;
                                plot_ui.hline(
                                    HLine::new(
                                        format!("lift-off −{} kN", format_value(-lift_off)),
                                        lift_off,
                                    )
                                    .style(LineStyle::dashed_loose()),
                                );
                            }
                        }
                        cursor.draw(plot_ui);
                    });
                cursor.follow(&shown, t_end);
            }
        });
    }
    frf_row(ui, runs, height);
}

/// The derived outputs' FRF per unit road height at the front (solid) and rear (dashed) wheel.
fn frf_row(ui: &mut Ui, runs: &[Run<'_>], height: f32) {
    ui.columns(2, |columns| {
        for (column, loads) in columns.iter_mut().zip([false, true]) {
            let (title, unit, factor) = if loads {
                (
                    "|tire load| per unit road height (front input solid, rear dashed)",
                    "kN/m",
                    1e-3,
                )
            } else {
                (
                    "|suspension travel| per unit road height (front input solid, rear dashed)",
                    "m/m",
                    1.0,
                )
            };
            column.label(title);
            plot(("loads frf", loads), true)
                .height(height)
                .x_axis_label("f (Hz), log scale")
                .y_axis_label(format!("|H| ({unit})"))
                .x_grid_spacer(log10_grid)
                .x_axis_formatter(log10_tick_label)
                .label_formatter(hover_label("f", "Hz", "|H|".to_owned(), unit, true))
                .show(column, |plot_ui| {
                    for run in runs {
                        let analysis = run.analysis;
                        let outputs = if loads { [2, 3] } else { [0, 1] };
                        for output in outputs {
                            for wheel in 0..2 {
                                let points: Vec<[f64; 2]> = analysis
                                    .frf
                                    .f_hz
                                    .iter()
                                    .zip(&analysis.derived_frf)
                                    .step_by(4)
                                    .map(|(f, h)| {
                                        [f.log10(), h[2 * output + wheel].norm() * factor]
                                    })
                                    .collect();
                                let name = format!(
                                    "{} · {}",
                                    Derived::ALL[output].key(),
                                    if wheel == 0 { "z01" } else { "z02" }
                                );
                                let style = if wheel == 0 {
                                    LineStyle::Solid
                                } else {
                                    LineStyle::dashed_dense()
                                };
                                let color = if output % 2 == 0 {
                                    run.color
                                } else {
                                    run.color.gamma_multiply(0.55)
                                };
                                plot_ui.line(
                                    Line::new(format!("{name} · {}", run.name), points)
                                        .color(color)
                                        .style(style)
                                        .width(run.width()),
                                );
                            }
                        }
                    }
                });
        }
    });
}

/// Peak and RMS of each output per run, against the static load; the exact RMS on the random
/// road.
fn table(ui: &mut Ui, runs: &[Run<'_>]) {
    egui::Grid::new("loads table").striped(true).show(ui, |ui| {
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
                match &run.analysis.random {
                    Some(stats) => ui.label(format!(
                        "{} {unit}",
                        format_value(stats.derived[output as usize] * factor)
                    )),
                    None => ui.label("–"),
                };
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
