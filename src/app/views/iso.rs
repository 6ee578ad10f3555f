//! The ISO 2631-1 comfort view: the weighted accelerations, their evaluation values, the
//! overall total with the comfort scale's verdict, and the weighting curves themselves.

use super::central_view::{CentralView, ViewContext, ViewInfo};
use super::run::runs_csv;
use crate::analysis::io::csv::{self, Column};
use super::layout::{in_columns, show_table};
use super::run::{cursor_entry, exact_rms_cell, longest_window_s, Run};
use super::time_plot::{time_curve, TimePlot};
use crate::analysis::comfort::iso2631::{WeightedChannel, Weighting, COMFORT_SCALE};
use crate::app::car::playback::Playback;
use crate::app::plot::axis::{max_abs, AxisKind, Scale};
use crate::app::plot::drawn::record_plot;
use crate::app::plot::helpers::{
    format_value, hover_label, legend_row, log10_grid, log10_tick_label, plot, LegendEntry,
};
use egui::{Color32, RichText, Ui};
use egui_plot::{Line, LineStyle};

/// Colours of the three weightings' curves.
const WEIGHTING_COLORS: [Color32; 3] = [
    Color32::from_rgb(31, 119, 180),
    Color32::from_rgb(255, 127, 14),
    Color32::from_rgb(44, 160, 44),
];

/// The ISO view (it has no settings).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct IsoView;

impl CentralView for IsoView {
    const INFO: ViewInfo = ViewInfo::runs(
        "iso",
        "ISO 2631",
        "ISO 2631-1 comfort: Wk/Wd/We-weighted accelerations, MTVV, VDV, verdict",
    );

    fn csv(&self, context: &mut ViewContext<'_, '_>) -> String {
        runs_csv(context.runs, |analysis| {
            let response = &analysis.response;
            let mut columns = vec![csv::time_column(&response.t_s)];
            columns.extend(csv::weighted_columns(&response.weighted));
            columns.push(Column::new(
                "iso_running_total",
                "m/s²",
                analysis.iso_comfort.running_total_mps2.clone(),
            ));
            columns
        })
    }

    fn ui(&mut self, ui: &mut Ui, context: &mut ViewContext<'_, '_>) {
        let runs = context.runs;
        let cursor = &mut *context.cursor;
        // A vertical scroll keeps every plot full height under the car strip on a short window.
        // The plot row takes what the window leaves below the text and tables (about 260 pt).
        let height = (ui.available_height() - 260.0).clamp(200.0, 420.0);
        egui::ScrollArea::vertical().id_salt("iso").show(ui, |ui| iso_ui_content(ui, runs, cursor, height));
    }
}

fn iso_ui_content(ui: &mut Ui, runs: &[Run<'_>], cursor: &mut Playback, height: f32) {
    let Some(current) = runs.iter().find(|run| !run.ghost) else {
        return;
    };
    let params = current.analysis.params;
    ui.label(format!(
        "ISO 2631-1 (seated, comfort): seat vertical zc'' − d·θ'' with d = {} m weighted by Wk, \
         fore-aft L·θ'' (L = {} m) by Wd, pitch θ'' by We; total a_v = sqrt(kx² a_wx² + kz² a_wz²) \
         with kx = {}, kz = {}. The paper's a_v (no weighting) is in the Paper a_v tab.",
        format_value(params.seat_offset_m),
        format_value(params.comfort_length_m),
        format_value(params.comfort_kx),
        format_value(params.comfort_kz),
    ));
    for run in runs {
        let iso = &run.analysis.iso_comfort;
        ui.label(
            RichText::new(format!(
                "{}: total a_v = {} m/s² over [{}, {}] s: {} (with pitch, 0.4 m/rad · a_wry: {} m/s²)",
                run.name,
                format_value(iso.total_mps2),
                format_value(iso.interval_s.0),
                format_value(iso.interval_s.1),
                iso.verdict,
                format_value(iso.total_with_pitch_mps2),
            ))
            .color(run.color)
            .strong(),
        );
    }
    scale_line(ui, current.analysis.iso_comfort.total_mps2);
    // A table wider than a phone scrolls sideways instead of widening the view.
    egui::ScrollArea::horizontal()
        .id_salt("iso evaluation scroll")
        .show(ui, |ui| evaluation_table(ui, runs));
    in_columns(ui, 2, |column, index| {
        if index == 0 {
            running_plot(column, runs, cursor, height);
        } else {
            weightings_plot(column, height);
        }
    });
}

/// The running RMS of the ISO total and the paper's a_v, with the time cursor.
fn running_plot(ui: &mut Ui, runs: &[Run<'_>], cursor: &mut Playback, height: f32) {
    ui.label("Running RMS (1 s) of the ISO total, and the paper's unweighted a_v");
    let mut entries = Vec::new();
    for run in runs {
        entries.push(LegendEntry::line(
            format!("ISO a_v · {}", run.name),
            run.color,
        ));
        entries.push(LegendEntry::dashed(
            format!("paper a_v · {}", run.name),
            run.color.gamma_multiply(0.6),
        ));
    }
    entries.push(cursor_entry());
    legend_row(ui, &entries);
    let t_end = longest_window_s(runs).unwrap_or(0.0);
    let scale = Scale::pick(
        "m/s²",
        runs.iter()
            .map(|run| {
                max_abs(&run.analysis.iso_comfort.running_total_mps2)
                    .max(max_abs(&run.analysis.comfort.running_av_mps2))
            })
            .fold(0.0, f64::max),
    );
    let plot = TimePlot {
        record_name: "iso running".to_owned(),
        window: (0.0, t_end),
        t_end,
        y_name: "a".to_owned(),
        y_axis: format!("running RMS ({})", scale.unit()),
        scale,
        height,
        from_zero: true,
    };
    plot.show(ui, "iso running", cursor, |plot_ui| {
        for run in runs {
            let response = &run.analysis.response;
            let iso = &run.analysis.iso_comfort.running_total_mps2;
            let iso = time_curve(response, iso, (0.0, t_end), 0, scale);
            plot_ui.line(run.line(format!("ISO a_v · {}", run.name), iso));
            let paper = &run.analysis.comfort.running_av_mps2;
            let paper = time_curve(response, paper, (0.0, t_end), 0, scale);
            plot_ui.line(
                Line::new(format!("paper a_v · {}", run.name), paper)
                    .color(run.color.gamma_multiply(0.6))
                    .style(LineStyle::dashed_dense())
                    .width(1.0),
            );
        }
    });
}

/// The three weighting curves of ISO 2631-1.
fn weightings_plot(ui: &mut Ui, height: f32) {
    ui.label("Weighting factors |W(f)| of ISO 2631-1 (band-limited)");
    let names = Weighting::ALL.map(|weighting| {
        let use_of = match weighting {
            Weighting::Wk => "vertical",
            Weighting::Wd => "horizontal",
            Weighting::We => "rotational",
        };
        format!("{} ({use_of})", weighting.name())
    });
    let entries: Vec<LegendEntry> = names
        .iter()
        .zip(WEIGHTING_COLORS)
        .map(|(name, color)| LegendEntry::line(name.clone(), color))
        .collect();
    legend_row(ui, &entries);
    let shown = plot("iso weightings")
        .height(height)
        .x_axis_label("f (Hz), log scale")
        .y_axis_label("|W| (–)")
        .x_grid_spacer(log10_grid)
        .x_axis_formatter(log10_tick_label)
        .label_formatter(hover_label(
            "f",
            Scale::si("Hz"),
            "|W|".to_owned(),
            Scale::si(""),
            true,
        ))
        .include_y(0.0)
        .show(ui, |plot_ui| {
            for ((name, color), points) in
                names.iter().zip(WEIGHTING_COLORS).zip(weighting_curves())
            {
                plot_ui.line(Line::new(name.clone(), points.clone()).color(color));
            }
        });
    record_plot(
        ui,
        "iso weightings",
        &shown,
        AxisKind::Log10,
        AxisKind::Decimal,
    );
}

/// `|W(f)|` of the three weightings on 301 points from 0.1 to 100 Hz, as `[log10 f, |W|]`:
/// they depend on nothing, so they are formed once, not on every frame.
fn weighting_curves() -> &'static [Vec<[f64; 2]>; 3] {
    static CURVES: std::sync::OnceLock<[Vec<[f64; 2]>; 3]> = std::sync::OnceLock::new();
    CURVES.get_or_init(|| {
        Weighting::ALL.map(|weighting| {
            (0..=300)
                .map(|k| {
                    let log_f = -1.0 + 3.0 * k as f64 / 300.0;
                    [log_f, weighting.gain(10f64.powf(log_f))]
                })
                .collect()
        })
    })
}

/// One row per run and channel: RMS, MTVV, VDV, crest factor; on the random road also the
/// exact stationary RMS.
fn evaluation_table(ui: &mut Ui, runs: &[Run<'_>]) {
    ui.label(RichText::new("Evaluation values").strong());
    let random = runs.iter().any(|run| run.analysis.random.is_some());
    show_table(ui, "iso evaluation", egui::Grid::new("iso evaluation")
        .striped(true)
        , |ui| {
            let mut headings = vec!["run", "channel", "a_w RMS", "MTVV", "VDV", "crest"];
            if random {
                headings.push("exact RMS (random road)");
            }
            for heading in headings {
                ui.label(RichText::new(heading).strong());
            }
            ui.end_row();
            for run in runs {
                let iso = &run.analysis.iso_comfort;
                for (index, channel) in WeightedChannel::ALL.into_iter().enumerate() {
                    let evaluation = iso.channels[index];
                    let unit = channel.unit();
                    let dose_unit = if unit == "m/s²" {
                        "m/s^1.75"
                    } else {
                        "rad/s^1.75"
                    };
                    ui.label(RichText::new(&run.name).color(run.color));
                    ui.label(channel.label());
                    ui.label(format!("{} {unit}", format_value(evaluation.rms)));
                    ui.label(format!("{} {unit}", format_value(evaluation.mtvv)));
                    ui.label(format!("{} {dose_unit}", format_value(evaluation.vdv)));
                    ui.label(format_value(evaluation.crest_factor));
                    if random {
                        exact_rms_cell(
                            ui,
                            run.analysis.random.as_ref(),
                            |stats| (stats.weighted[index], stats.error_estimate.weighted[index]),
                            1.0,
                            unit,
                        );
                    }
                    ui.end_row();
                }
            }
        });
}

/// The comfort scale of Annex C on one line, the bands holding the current total highlighted.
fn scale_line(ui: &mut Ui, total: f64) {
    let highlight = ui.visuals().warn_fg_color;
    ui.horizontal_wrapped(|ui| {
        ui.label(RichText::new("ISO 2631-1 Annex C comfort scale (overall a_v, m/s²):").strong());
        for band in COMFORT_SCALE {
            let range = if band.to_mps2.is_finite() {
                format!("{}–{}", band.from_mps2, band.to_mps2)
            } else {
                format!("> {}", band.from_mps2)
            };
            let text = format!("{range} {};", band.reaction);
            if (band.from_mps2..band.to_mps2).contains(&total) {
                ui.label(RichText::new(text).strong().color(highlight))
                    .on_hover_text("The current total lies in this band");
            } else {
                ui.label(text);
            }
        }
    });
}
