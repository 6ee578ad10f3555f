//! The FRF view: the frequency response functions with their peaks, the natural frequencies
//! and the road's frequencies marked, and the modes and peaks listed.

use super::central_view::{CentralView, ViewContext, ViewInfo};
use super::run::runs_csv;
use crate::analysis::io::csv::{self, Column};
use super::channels::symbol;
use super::layout::{in_columns, show_table, scrolled_view};
use super::run::{current_and_pinned, Run};
use crate::analysis::frequency::frf::FrfEntry;
use crate::analysis::frequency::modes::{mode_name, Mode};
use crate::analysis::recompute::Analysis;
use crate::app::plot::axis::{max_abs, AxisKind, Scale};
use crate::app::plot::drawn::record_plot;
use crate::app::plot::helpers::{
    format_value, hover_label, legend_row, log10_grid, log10_tick_label, plot, LegendEntry, Swatch,
    ENTRY_COLORS, GHOST_COLOR,
};
use crate::app::plot::road_marks::{draw_marks, mark_entries, runs_marks};
use crate::model::half_car::Dof;
use egui::{Color32, RichText, Ui};
use egui_plot::{Line, LineStyle, MarkerShape, PlotPoints, Points, VLine};

/// The FRF view and its settings.
#[derive(Clone, Debug, PartialEq)]
pub struct FrfView {
    /// Which of the eight entries are drawn.
    pub entries: [bool; 8],
    /// Plot log10 |H| instead of |H|.
    pub log_amplitude: bool,
    /// Plot the relative difference of the current run to the pinned one instead of |H|.
    pub difference: bool,
}

impl Default for FrfView {
    fn default() -> Self {
        let mut entries = [false; 8];
        entries[0] = true;
        entries[2] = true;
        Self {
            entries,
            log_amplitude: false,
            difference: false,
        }
    }
}

/// Line styles that tell FRF entries apart when the colour already tells the runs apart.
const ENTRY_STYLES: [LineStyle; 3] = [
    LineStyle::Solid,
    LineStyle::Dashed { length: 8.0 },
    LineStyle::Dotted { spacing: 5.0 },
];

/// An FRF curve's colour and line style, so that no two curves of a plot share both. With
/// one live run, the colour tells the entries apart and the style the runs (a pinned or
/// compared run dashed in its entries' colours); with several (a sweep), the colour tells the
/// runs apart (the pinned one included) and the style the entries.
fn curve_look(live_runs: usize, run: &Run<'_>, entry: usize, order: usize) -> (Color32, LineStyle) {
    look(live_runs, run.ghost, run.color, run.style(), entry, order)
}

/// [`curve_look`] from the run's properties.
fn look(
    live_runs: usize,
    ghost: bool,
    run_color: Color32,
    run_style: LineStyle,
    entry: usize,
    order: usize,
) -> (Color32, LineStyle) {
    if live_runs <= 1 {
        (
            ENTRY_COLORS[entry],
            if ghost { run_style } else { LineStyle::Solid },
        )
    } else {
        (run_color, ENTRY_STYLES[order % ENTRY_STYLES.len()])
    }
}

/// The unit of the linear |H| axis: `m/m` for the displacement entries, `rad/m` for pitch,
/// both with the scale's prefix.
fn frf_unit(scale: &Scale, selected: &[usize]) -> String {
    let pitch = selected
        .iter()
        .filter(|&&entry| FrfEntry::ALL[entry].dof == Dof::Pitch)
        .count();
    match (pitch, selected.len() - pitch) {
        (0, _) => scale.unit_of("m/m"),
        (_, 0) => scale.unit_of("rad/m"),
        _ => format!("{}; pitch {}", scale.unit_of("m/m"), scale.unit_of("rad/m")),
    }
}

impl CentralView for FrfView {
    const INFO: ViewInfo = ViewInfo::runs(
        "frf",
        "FRF",
        "Frequency response functions with their peaks and the natural frequencies",
    );

    fn csv(&self, context: &mut ViewContext<'_, '_>) -> String {
        runs_csv(context.runs, |analysis| {
            let mut columns = vec![Column::new("f", "Hz", analysis.frf.f_hz.clone())];
            for (index, &entry) in FrfEntry::ALL.iter().enumerate() {
                columns.push(Column {
                    name: csv::frf_name(entry),
                    values: analysis.frf.amplitude(index),
                });
            }
            columns
        })
    }

    /// |H| of the selected FRF entries on a logarithmic frequency axis, with the peaks, the
    /// natural frequencies and the road's frequencies marked, and the modes and peaks listed.
    fn ui(&mut self, ui: &mut Ui, context: &mut ViewContext<'_, '_>) {
        scrolled_view(ui, Self::INFO.key, |ui| {
            let runs = context.runs;
            ui.horizontal_wrapped(|ui| {
                for (entry, shown) in FrfEntry::ALL.iter().zip(self.entries.iter_mut()) {
                    ui.checkbox(shown, entry.key()).on_hover_text(format!(
                        "|H| of {} per unit {} road input ({})",
                        symbol(entry.dof),
                        ["front", "rear"][entry.wheel as usize],
                        entry.unit()
                    ));
                }
                ui.separator();
                ui.checkbox(&mut self.log_amplitude, "log |H|");
                ui.separator();
                ui.add_enabled(
                    difference_of(runs).is_some(),
                    egui::Checkbox::new(&mut self.difference, "Difference to the pinned run"),
                )
                .on_hover_text(
                    "|H − H_pinned| / |H| of the selected entries, in %, on a log scale (pin a run, \
                     or switch on the viscous equivalent): where the two cars differ, in frequency. \
                     The viscous equivalent's dips to zero at its matching frequency. Needs one \
                     current run and the same frequency grid for both.",
                );
            });
            let selected: Vec<usize> = (0..8).filter(|&i| self.entries[i]).collect();
            if self.difference {
                if let Some((current, pinned)) = difference_of(runs) {
                    difference_ui(ui, current, pinned, &selected);
                    return;
                }
            }
            let live_runs = runs.iter().filter(|run| !run.ghost).count();
            let primary = runs.iter().find(|run| !run.ghost);
            let f_range = runs
                .iter()
                .filter_map(|run| {
                    let f = &run.analysis.frf.f_hz;
                    Some((*f.first()?, *f.last()?))
                })
                .reduce(|a, b| (a.0.min(b.0), a.1.max(b.1)))
                .unwrap_or((0.1, 30.0));
            let marks = runs_marks(runs, f_range.0, f_range.1);
            let marker_color = ui.visuals().strong_text_color();
            let log_y = self.log_amplitude;
            let scale = if log_y {
                Scale::si("")
            } else {
                Scale::pick(
                    "",
                    runs.iter()
                        .flat_map(|run| {
                            selected
                                .iter()
                                .map(|&entry| max_abs(&run.analysis.frf.amplitude(entry)))
                        })
                        .fold(0.0, f64::max),
                )
            };
            let unit = frf_unit(&scale, &selected);
            let y_title = if log_y {
                format!("|H| ({}), log scale", frf_unit(&Scale::si(""), &selected))
            } else {
                format!("|H| ({unit})")
            };
            // Curves' names, colours and styles, once for the legend row and the plot.
            let mut curves: Vec<(usize, usize, String, egui::Color32, LineStyle)> = Vec::new();
            for (index, run) in runs.iter().enumerate() {
                for (order, &entry) in selected.iter().enumerate() {
                    let key = FrfEntry::ALL[entry].key();
                    let name = if live_runs <= 1 && !run.ghost {
                        key.clone()
                    } else {
                        format!("{} · {key}", run.name)
                    };
                    let (color, style) = curve_look(live_runs, run, entry, order);
                    curves.push((index, entry, name, color, style));
                }
            }
            let mut entries: Vec<LegendEntry> = curves
                .iter()
                .map(|(index, _, name, color, style)| LegendEntry {
                    name: name.clone(),
                    swatch: Swatch::Line {
                        color: *color,
                        width: runs[*index].width(),
                        dashed: *style != LineStyle::Solid,
                    },
                })
                .collect();
            if primary.is_some() {
                entries.push(LegendEntry {
                    name: "FRF peaks".to_owned(),
                    swatch: Swatch::Marker(marker_color),
                });
                entries.push(LegendEntry::dashed("natural frequencies f_n", GHOST_COLOR));
            }
            entries.extend(mark_entries(&marks));
            legend_row(ui, &entries);
            let to_y = move |amplitude: f64| {
                if log_y {
                    amplitude.max(1e-300).log10()
                } else {
                    scale.apply(amplitude)
                }
            };
            let height = (ui.available_height() * 0.62).max(200.0);
            let mut frf_plot = plot("frf")
                .height(height)
                .x_axis_label("f (Hz), logarithmic")
                .y_axis_label(y_title)
                .x_grid_spacer(log10_grid)
                .x_axis_formatter(log10_tick_label)
                .label_formatter(hover_label(
                    "f",
                    Scale::si("Hz"),
                    if log_y {
                        "log10 |H|".to_owned()
                    } else {
                        "|H|".to_owned()
                    },
                    scale,
                    true,
                ));
            if log_y {
                frf_plot = frf_plot
                    .y_grid_spacer(log10_grid)
                    .y_axis_formatter(log10_tick_label);
            }
            let shown = frf_plot.show(ui, |plot_ui| {
                draw_marks(plot_ui, &marks, true);
                if let Some(run) = primary {
                    for mode in &run.analysis.modes {
                        plot_ui.vline(
                            VLine::new("natural frequencies f_n", mode.f_n_hz.log10())
                                .color(GHOST_COLOR)
                                .style(LineStyle::Dotted { spacing: 4.0 })
                                .width(1.0),
                        );
                    }
                }
                for (index, entry, name, color, style) in &curves {
                    let run = &runs[*index];
                    let amplitude = run.analysis.frf.amplitude(*entry);
                    let points: PlotPoints<'_> = run
                        .analysis
                        .frf
                        .f_hz
                        .iter()
                        .zip(&amplitude)
                        .map(|(&f, &h)| [f.log10(), to_y(h)])
                        .collect();
                    plot_ui.line(
                        Line::new(name.clone(), points)
                            .color(*color)
                            .style(*style)
                            .width(run.width()),
                    );
                }
                if let Some(run) = primary {
                    let peaks: PlotPoints<'_> = selected
                        .iter()
                        .filter_map(|&entry| run.analysis.frf_peaks.get(entry))
                        .flatten()
                        .map(|peak| [peak.f_hz.log10(), to_y(peak.amplitude)])
                        .collect();
                    plot_ui.points(
                        Points::new("FRF peaks", peaks)
                            .shape(MarkerShape::Circle)
                            .radius(4.0)
                            .color(marker_color)
                            .filled(false),
                    );
                }
            });
            let y_kind = if log_y {
                AxisKind::Log10
            } else {
                AxisKind::Decimal
            };
            record_plot(ui, "frf", &shown, AxisKind::Log10, y_kind);
            if let Some(run) = primary {
                in_columns(ui, 2, |column, index| {
                    if index == 0 {
                        modes_table(column, run.analysis, &run.name);
                    } else {
                        peaks_table(column, run.analysis, &selected);
                    }
                });
            }
        });
    }
}

/// The current run and the pinned one, when their difference can be drawn: one current run, a
/// pinned one, and the same frequency grid.
fn difference_of<'r, 'a>(runs: &'r [Run<'a>]) -> Option<(&'r Run<'a>, &'r Run<'a>)> {
    current_and_pinned(runs)
        .filter(|(run, pinned)| run.analysis.frf.f_hz == pinned.analysis.frf.f_hz)
}

/// The smallest relative difference drawn, %: below it the log axis would stretch to the
/// rounding of an exact match (1e−14 %) and flatten the rest.
const DIFFERENCE_FLOOR_PERCENT: f64 = 1e-6;

/// `100 |H − H_pinned| / |H|` of the `selected` entries against frequency, log–log, with the
/// road's frequencies marked.
fn difference_ui(ui: &mut Ui, current: &Run<'_>, pinned: &Run<'_>, selected: &[usize]) {
    let f_hz = &current.analysis.frf.f_hz;
    let f_range = (
        f_hz.first().copied().unwrap_or(0.1),
        f_hz.last().copied().unwrap_or(30.0),
    );
    let marks = runs_marks(std::slice::from_ref(current), f_range.0, f_range.1);
    let mut entries: Vec<LegendEntry> = selected
        .iter()
        .map(|&entry| {
            LegendEntry::line(
                format!("Δ{}", FrfEntry::ALL[entry].key()),
                ENTRY_COLORS[entry],
            )
        })
        .collect();
    entries.extend(mark_entries(&marks));
    legend_row(ui, &entries);
    ui.label(format!(
        "relative difference of {} to {}",
        current.name, pinned.name
    ));
    let height = (ui.available_height() * 0.62).max(200.0);
    let shown = plot("frf difference")
        .height(height)
        .x_axis_label("f (Hz), logarithmic")
        .y_axis_label("|H − H_pinned| / |H| (%), log scale")
        .x_grid_spacer(log10_grid)
        .x_axis_formatter(log10_tick_label)
        .y_grid_spacer(log10_grid)
        .y_axis_formatter(log10_tick_label)
        .label_formatter(hover_label(
            "f",
            Scale::si("Hz"),
            "log10 of the difference (%)".to_owned(),
            Scale::si(""),
            true,
        ))
        .show(ui, |plot_ui| {
            draw_marks(plot_ui, &marks, true);
            let (h, h_pinned) = (&current.analysis.frf.h, &pinned.analysis.frf.h);
            for &entry in selected {
                let points: PlotPoints<'_> = f_hz
                    .iter()
                    .zip(h.iter().zip(h_pinned))
                    .filter_map(|(&f, (row, pinned_row))| {
                        let reference = row[entry].norm();
                        let percent = 100.0 * (row[entry] - pinned_row[entry]).norm() / reference;
                        percent
                            .is_finite()
                            .then(|| [f.log10(), percent.max(DIFFERENCE_FLOOR_PERCENT).log10()])
                    })
                    .collect();
                plot_ui.line(
                    Line::new(format!("Δ{}", FrfEntry::ALL[entry].key()), points)
                        .color(ENTRY_COLORS[entry])
                        .width(1.6),
                );
            }
        });
    record_plot(
        ui,
        "frf difference",
        &shown,
        AxisKind::Log10,
        AxisKind::Log10,
    );
}

/// The time for a mode's envelope to fall to e⁻³ (5 %): 3/(ζ ω_n), s.
pub fn settle_time_s(zeta: f64, f_n_hz: f64) -> f64 {
    3.0 / (zeta * 2.0 * std::f64::consts::PI * f_n_hz)
}

/// A mode's ζ as the tables show it: 0 for an undamped mode (never a negative zero or the
/// rounding's sign).
pub fn zeta_text(mode: &Mode) -> String {
    if mode.is_undamped() {
        "0".to_owned()
    } else {
        format_value(mode.zeta)
    }
}

/// A mode's decay time 3/(ζ ω_n) as the tables show it, "∞ (undamped)" for an undamped mode.
pub fn settle_time_text(mode: &Mode) -> String {
    if mode.is_undamped() {
        "∞ (undamped)".to_owned()
    } else {
        format_value(settle_time_s(mode.zeta, mode.f_n_hz))
    }
}

fn modes_table(ui: &mut Ui, analysis: &Analysis, run_name: &str) {
    ui.label(RichText::new(format!("Complex natural frequencies ({run_name})")).strong());
    show_table(ui, "modes", egui::Grid::new("modes").striped(true), |ui| {
        for heading in ["mode", "f_n (Hz)", "f_d (Hz)", "ζ", "3/(ζω_n) (s)"] {
            ui.label(RichText::new(heading).strong());
        }
        ui.end_row();
        for mode in &analysis.modes {
            ui.label(mode_name(mode.dominant));
            ui.label(format_value(mode.f_n_hz));
            ui.label(format_value(mode.f_d_hz));
            ui.label(zeta_text(mode));
            ui.label(settle_time_text(mode));
            ui.end_row();
        }
    });
}

fn peaks_table(ui: &mut Ui, analysis: &Analysis, selected: &[usize]) {
    ui.label(RichText::new("FRF peaks of the selected entries").strong());
    show_table(ui, "peaks", egui::Grid::new("peaks").striped(true), |ui| {
        for heading in ["entry", "f (Hz)", "|H|"] {
            ui.label(RichText::new(heading).strong());
        }
        ui.end_row();
        for &entry in selected {
            let Some(peaks) = analysis.frf_peaks.get(entry) else {
                continue;
            };
            let key = FrfEntry::ALL[entry].key();
            let unit = FrfEntry::ALL[entry].unit();
            for peak in peaks {
                ui.label(key.as_str());
                ui.label(format_value(peak.f_hz));
                ui.label(format!("{} {unit}", format_value(peak.amplitude)));
                ui.end_row();
            }
        }
    });
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::app::plot::helpers::{EQUIVALENT_COLOR, PINNED_COLOR, RUN_COLORS};

    /// The (colour, style) of every curve of a plot, each written out for comparison.
    fn looks(live_runs: usize, runs: &[(bool, Color32)], entries: &[usize]) -> Vec<String> {
        let ghost_style = LineStyle::Dashed { length: 9.0 };
        runs.iter()
            .flat_map(|&(ghost, color)| {
                entries.iter().enumerate().map(move |(order, &entry)| {
                    let style = if ghost { ghost_style } else { LineStyle::Solid };
                    format!("{:?}", look(live_runs, ghost, color, style, entry, order))
                })
            })
            .collect()
    }

    fn all_distinct(values: &[String]) -> bool {
        values
            .iter()
            .enumerate()
            .all(|(i, value)| !values[..i].contains(value))
    }

    #[test]
    fn a_compared_run_keeps_its_entries_colours_and_is_dashed() {
        // The current run and the viscous equivalent pinned beside it, zc/z01 and θ/z01 shown:
        // four curves, no two alike (they had been two orange dashed ones).
        let runs = [(false, RUN_COLORS[0]), (true, EQUIVALENT_COLOR)];
        let curves = looks(1, &runs, &[0, 2]);
        assert!(all_distinct(&curves), "{curves:?}");
        // The same entry keeps its colour in both runs.
        assert_eq!(
            look(1, false, RUN_COLORS[0], LineStyle::Solid, 2, 1).0,
            look(1, true, EQUIVALENT_COLOR, LineStyle::Solid, 2, 1).0
        );
    }

    #[test]
    fn a_sweep_with_a_pinned_run_tells_every_curve_apart() {
        let runs = [
            (false, RUN_COLORS[0]),
            (false, RUN_COLORS[1]),
            (false, RUN_COLORS[2]),
            (false, RUN_COLORS[3]),
            (true, PINNED_COLOR),
        ];
        let curves = looks(4, &runs, &[0, 2, 4]);
        assert!(all_distinct(&curves), "{curves:?}");
    }
}
