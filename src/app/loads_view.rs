//! Suspension travel and dynamic tire load against time: what packaging (bump stops) and
//! safety (road holding) limit.

use super::plot_util::{envelope, format_value, hover_label, plot};
use super::views::Run;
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
pub fn loads_ui(ui: &mut Ui, runs: &[Run<'_>]) {
    ui.label(
        "Suspension travel zc1 − z1, zc2 − z2 (positive: extended) and dynamic tire load −F1, −F3 \
         (positive: pressed harder onto the road; from Newton's law on the body and axles). A \
         dynamic load below −(static load), the dashed line, means the wheel leaves the road.",
    );
    table(ui, runs);
    let height = ((ui.available_height() - 50.0) / 2.0).max(140.0);
    for pair in Derived::ALL.chunks(2) {
        ui.columns(2, |columns| {
            for (column, &output) in columns.iter_mut().zip(pair) {
                let (factor, unit) = scale(output);
                column.label(output.label());
                let name = output.key().to_owned();
                plot(("loads", output as usize), true)
                    .height(height)
                    .x_axis_label("t (s)")
                    .y_axis_label(format!("{} ({unit})", output.key()))
                    .label_formatter(hover_label("t", "s", name, unit, false))
                    .show(column, |plot_ui| {
                        for run in runs {
                            let response = &run.analysis.response;
                            let end = response.t_s.last().copied().unwrap_or(0.0);
                            let scaled: Vec<f64> = run.analysis.derived[output as usize]
                                .iter()
                                .map(|v| v * factor)
                                .collect();
                            // Skip t = 0 where the paper's rear input makes the load unbounded.
                            let points = envelope(&response.t_s, &scaled, 0.0, end, 1);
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
                    });
            }
        });
    }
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
