//! The central views. Each draws the results it is handed (the current run, the sweep values,
//! the pinned ghost) and never computes a response itself.

use super::hysteresis_view::HysteresisView;
use super::modes_view::ModesView;
use super::playback::{sample_at, Playback, CURSOR_COLOR, CURSOR_NAME};
use super::plot_util::{
    decimal_grid, decimal_tick_label, envelope, format_value, hover_label, legend, log10_grid,
    log10_tick_label, plot, thinned_pairs, ENTRY_COLORS, EXCITATION_COLOR, GHOST_COLOR,
};
use super::validation_view::ValidationView;
use crate::analysis::frf::FrfEntry;
use crate::analysis::modes::mode_name;
use crate::analysis::recompute::Analysis;
use crate::model::half_car::Dof;
use crate::Derivative;
use egui::{Color32, RichText, Ui};
use egui_plot::{Line, LineStyle, MarkerShape, Plot, PlotPoints, Points, VLine};

/// One curve family to draw: an analysis with its legend name and colour.
#[derive(Clone, Debug)]
pub struct Run<'a> {
    /// Legend name, e.g. `current` or `α = 0.3`.
    pub name: String,
    /// What to draw.
    pub analysis: &'a Analysis,
    /// Line colour.
    pub color: Color32,
    /// Whether this is the pinned ghost (drawn thin, behind the others).
    pub ghost: bool,
}

impl Run<'_> {
    /// Line width: thin for the ghost.
    pub fn width(&self) -> f32 {
        if self.ghost {
            1.0
        } else {
            1.6
        }
    }
}

/// The views of the central area.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum View {
    /// Time responses, transient and long-term windows.
    #[default]
    Time,
    /// Displacement against velocity.
    Phase,
    /// FFT amplitude spectra of the steady part.
    Spectra,
    /// Frequency response functions with peaks and natural frequencies.
    Frf,
    /// Running a_v.
    Comfort,
    /// ISO 2631-1 weighted comfort.
    Iso,
    /// Suspension travel and tire load.
    Loads,
    /// Complex roots, root locus, mode shapes.
    Modes,
    /// The fractional Kelvin element's force–displacement loop.
    Hysteresis,
    /// The 3-DOF validation benchmark (Figure 8).
    Validation,
}

impl View {
    /// All views, in tab order.
    pub const ALL: [Self; 10] = [
        Self::Time,
        Self::Phase,
        Self::Spectra,
        Self::Frf,
        Self::Comfort,
        Self::Iso,
        Self::Loads,
        Self::Modes,
        Self::Hysteresis,
        Self::Validation,
    ];

    /// The view's stable name in a link (`view=frf`); never changes with the tab's text.
    pub fn key(self) -> &'static str {
        match self {
            Self::Time => "time",
            Self::Phase => "phase",
            Self::Spectra => "spectra",
            Self::Frf => "frf",
            Self::Comfort => "comfort",
            Self::Iso => "iso",
            Self::Loads => "loads",
            Self::Modes => "modes",
            Self::Hysteresis => "hysteresis",
            Self::Validation => "validation",
        }
    }

    /// The view of a stable name (see [`View::key`]).
    pub fn from_key(key: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|view| view.key() == key)
    }

    /// Whether the view draws the half car's runs (the hysteresis and validation views stand
    /// on their own).
    pub fn draws_runs(self) -> bool {
        !matches!(self, Self::Hysteresis | Self::Validation)
    }

    /// The tab's text: short, so that all tabs fit one row at 1280 px.
    pub fn label(self) -> &'static str {
        match self {
            Self::Time => "Time",
            Self::Phase => "Phase",
            Self::Spectra => "Spectra",
            Self::Frf => "FRF",
            Self::Comfort => "Paper a_v",
            Self::Iso => "ISO 2631",
            Self::Loads => "Loads",
            Self::Modes => "Modes",
            Self::Hysteresis => "Hysteresis",
            Self::Validation => "Validation",
        }
    }

    /// The tab's tooltip: what the view shows.
    pub fn description(self) -> &'static str {
        match self {
            Self::Time => "Bounce, pitch and both axles against time, transient and long-term",
            Self::Phase => "Phase portraits: each coordinate's velocity against its displacement",
            Self::Spectra => "FFT amplitude spectra of bounce and pitch",
            Self::Frf => {
                "Frequency response functions with their peaks and the natural frequencies"
            }
            Self::Comfort => "The paper's ride comfort: running a_v without frequency weighting",
            Self::Iso => "ISO 2631-1 comfort: Wk/Wd/We-weighted accelerations, MTVV, VDV, verdict",
            Self::Loads => {
                "Suspension travel and dynamic tire load, in time and per unit road input"
            }
            Self::Modes => "Complex natural frequencies, their root locus in α or β, mode shapes",
            Self::Hysteresis => "The fractional Kelvin element's force–displacement loop",
            Self::Validation => {
                "The 3-DOF benchmark (paper Figure 8) against its analytic solution"
            }
        }
    }
}

/// Settings of every view (kept while switching tabs).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ViewSettings {
    /// Time view.
    pub time: TimeSettings,
    /// Phase view.
    pub phase: PhaseSettings,
    /// Spectra view.
    pub spectra: SpectraSettings,
    /// FRF view.
    pub frf: FrfSettings,
    /// Hysteresis view.
    pub hysteresis: HysteresisView,
    /// Validation view.
    pub validation: ValidationView,
    /// Modal view.
    pub modes: ModesView,
}

/// The longest time window among the runs, s (`None` without runs): the extent of every
/// time plot and of the shared cursor.
pub fn longest_window_s(runs: &[Run<'_>]) -> Option<f64> {
    runs.iter()
        .map(|run| run.analysis.params.t_end_s)
        .reduce(f64::max)
}

/// Short symbol of a degree of freedom for axis titles.
fn symbol(dof: Dof) -> &'static str {
    ["zc", "θ", "z1", "z2"][dof as usize]
}

/// `zc`, `zc'` or `zc''`.
fn channel_name(dof: Dof, derivative: Derivative) -> String {
    let primes = ["", "'", "''"][derivative as usize];
    format!("{}{primes}", symbol(dof))
}

fn derivative_label(derivative: Derivative) -> &'static str {
    match derivative {
        Derivative::Displacement => "Displacement",
        Derivative::Velocity => "Velocity",
        Derivative::Acceleration => "Acceleration",
    }
}

/// The first sample worth plotting: 1 for a channel that is unbounded at t = 0.
fn first_sample(analysis: &Analysis, dof: Dof, derivative: Derivative) -> usize {
    usize::from(
        analysis
            .response
            .unbounded_at_zero
            .contains(&(dof, derivative)),
    )
}

/// A labelled number field (the label is its accessible name).
fn labelled_drag(
    ui: &mut Ui,
    label: &str,
    value: &mut f64,
    range: std::ops::RangeInclusive<f64>,
    suffix: &str,
) {
    let label = ui.label(label);
    ui.add(
        egui::DragValue::new(value)
            .range(range)
            .speed(0.05)
            .suffix(suffix.to_owned()),
    )
    .labelled_by(label.id);
}

/// Time-view settings.
#[derive(Clone, Debug, PartialEq)]
pub struct TimeSettings {
    /// Which derivative is plotted.
    pub derivative: Derivative,
    /// Overlay the road input on the displacement plots.
    pub show_road: bool,
    /// Length of the transient window, s.
    pub transient_s: f64,
}

impl Default for TimeSettings {
    fn default() -> Self {
        Self {
            derivative: Derivative::Displacement,
            show_road: false,
            transient_s: 3.0,
        }
    }
}

/// Height of one plot when `rows` plots share the available height.
fn plot_height(ui: &Ui, rows: f32) -> f32 {
    // About 22 points per row go to its caption and spacing.
    ((ui.available_height() - 22.0 * rows) / rows).max(130.0)
}

/// The four degrees of freedom against time, in a transient and a long-term window, with the
/// shared time cursor (a click or a drag on a plot sets it).
pub fn time_ui(ui: &mut Ui, settings: &mut TimeSettings, runs: &[Run<'_>], cursor: &mut Playback) {
    let Some(t_end) = longest_window_s(runs) else {
        return;
    };
    ui.horizontal_wrapped(|ui| {
        for derivative in Derivative::ALL {
            ui.selectable_value(
                &mut settings.derivative,
                derivative,
                derivative_label(derivative),
            );
        }
        ui.separator();
        ui.add_enabled(
            settings.derivative == Derivative::Displacement,
            egui::Checkbox::new(&mut settings.show_road, "Road input overlay"),
        )
        .on_hover_text(
            "Front road z01 on bounce and front axle, rear road z02 on the rear axle (m)",
        );
        ui.separator();
        labelled_drag(
            ui,
            "Transient window",
            &mut settings.transient_s,
            0.2..=60.0,
            " s",
        );
    });
    let derivative = settings.derivative;
    let skipped: Vec<&str> = Dof::ALL
        .into_iter()
        .filter(|&dof| {
            runs.iter()
                .any(|run| first_sample(run.analysis, dof, derivative) > 0)
        })
        .map(|dof| symbol(dof))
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
    let height = plot_height(ui, 4.0);
    let windows = [
        ("transient", 0.0, settings.transient_s.min(t_end)),
        ("long-term", 0.0, t_end),
    ];
    egui::ScrollArea::vertical().show(ui, |ui| {
        for dof in Dof::ALL {
            let name = channel_name(dof, derivative);
            let unit = derivative.unit(dof);
            ui.columns(2, |columns| {
                for (column, (window, t_min, t_max)) in columns.iter_mut().zip(windows) {
                    column.label(format!(
                        "{} · {window} [{}, {}] s",
                        dof.label(),
                        t_min,
                        format_value(t_max)
                    ));
                    let shown = plot(("time", dof as usize, window), dof == Dof::Bounce)
                        .allow_drag(false)
                        .height(height)
                        .x_axis_label("t (s)")
                        .y_axis_label(format!("{name} ({unit})"))
                        .label_formatter(hover_label("t", "s", name.clone(), unit, false))
                        .show(column, |plot_ui| {
                            let mut drawn_roads: Vec<&[f64]> = Vec::new();
                            for run in runs {
                                let response = &run.analysis.response;
                                let first = first_sample(run.analysis, dof, derivative);
                                let points = envelope(
                                    &response.t_s,
                                    response.series(dof, derivative),
                                    t_min,
                                    t_max,
                                    first,
                                );
                                plot_ui.line(
                                    Line::new(run.name.clone(), points)
                                        .color(run.color)
                                        .width(run.width()),
                                );
                                let road = match dof {
                                    Dof::Bounce | Dof::FrontAxle => {
                                        Some(("road z01", &response.road_front_m))
                                    }
                                    Dof::RearAxle => Some(("road z02", &response.road_rear_m)),
                                    Dof::Pitch => None,
                                };
                                if let (true, false, Some((road_name, road))) = (
                                    settings.show_road && derivative == Derivative::Displacement,
                                    run.ghost,
                                    road,
                                ) {
                                    // The same road under every sweep value is drawn once.
                                    if !drawn_roads.contains(&road.as_slice()) {
                                        drawn_roads.push(road);
                                        let points = envelope(&response.t_s, road, t_min, t_max, 0);
                                        plot_ui.line(
                                            Line::new(format!("{road_name} (m)"), points)
                                                .color(run.color.gamma_multiply(0.6))
                                                .style(LineStyle::dashed_dense())
                                                .width(1.0),
                                        );
                                    }
                                }
                            }
                            cursor.draw(plot_ui);
                        });
                    cursor.follow(&shown, t_end);
                }
            });
        }
    });
}

/// Phase-view settings.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct PhaseSettings {
    /// Start of the plotted interval, s (0: the whole record, transient included).
    pub from_s: f64,
}

/// Displacement against velocity for each degree of freedom, with a marker at the state of
/// the shared time cursor.
pub fn phase_ui(ui: &mut Ui, settings: &mut PhaseSettings, runs: &[Run<'_>], cursor: &Playback) {
    ui.horizontal(|ui| {
        labelled_drag(
            ui,
            "Plot from t =",
            &mut settings.from_s,
            0.0..=3600.0,
            " s",
        );
        ui.label("(raise it to see the steady-state orbit without the transient)");
    });
    if let Some(run) = runs.iter().find(|run| !run.ghost) {
        ui.label(cursor_state_label(run.analysis, cursor.time_s));
    }
    let height = plot_height(ui, 2.0);
    for row in [[Dof::Bounce, Dof::Pitch], [Dof::FrontAxle, Dof::RearAxle]] {
        ui.columns(2, |columns| {
            for (column, dof) in columns.iter_mut().zip(row) {
                let x_name = channel_name(dof, Derivative::Displacement);
                let y_name = channel_name(dof, Derivative::Velocity);
                let x_unit = Derivative::Displacement.unit(dof);
                let y_unit = Derivative::Velocity.unit(dof);
                column.label(format!("{}: {y_name} against {x_name}", dof.label()));
                plot(
                    ("phase", dof as usize),
                    matches!(dof, Dof::Bounce | Dof::Pitch),
                )
                .height(height)
                .x_axis_label(format!("{x_name} ({x_unit})"))
                .y_axis_label(format!("{y_name} ({y_unit})"))
                .label_formatter(hover_label(
                    symbol(dof),
                    x_unit,
                    y_name.clone(),
                    y_unit,
                    false,
                ))
                .show(column, |plot_ui| {
                    for run in runs {
                        let response = &run.analysis.response;
                        let start = response
                            .t_s
                            .partition_point(|&t| t < settings.from_s)
                            .max(first_sample(run.analysis, dof, Derivative::Velocity))
                            .max(first_sample(run.analysis, dof, Derivative::Displacement));
                        let points = thinned_pairs(
                            response.series(dof, Derivative::Displacement),
                            response.series(dof, Derivative::Velocity),
                            start..response.t_s.len(),
                        );
                        plot_ui.line(
                            Line::new(run.name.clone(), points)
                                .color(run.color)
                                .width(run.width()),
                        );
                    }
                    for run in runs.iter().filter(|run| !run.ghost) {
                        let response = &run.analysis.response;
                        let state = sample_at(
                            response,
                            response.series(dof, Derivative::Displacement),
                            cursor.time_s,
                        )
                        .zip(sample_at(
                            response,
                            response.series(dof, Derivative::Velocity),
                            cursor.time_s,
                        ));
                        if let Some((x, v)) = state {
                            plot_ui.points(
                                Points::new(CURSOR_NAME, vec![[x, v]])
                                    .shape(MarkerShape::Circle)
                                    .radius(5.0)
                                    .filled(true)
                                    .color(CURSOR_COLOR),
                            );
                        }
                    }
                });
            }
        });
    }
}

/// The state of the first run at the cursor, for the phase view's caption.
fn cursor_state_label(analysis: &Analysis, time_s: f64) -> String {
    let response = &analysis.response;
    let parts: Vec<String> = Dof::ALL
        .into_iter()
        .filter_map(|dof| {
            let x = sample_at(
                response,
                response.series(dof, Derivative::Displacement),
                time_s,
            )?;
            let v = sample_at(response, response.series(dof, Derivative::Velocity), time_s)?;
            Some(format!(
                "{} = {} {}, {} = {} {}",
                channel_name(dof, Derivative::Displacement),
                format_value(x),
                Derivative::Displacement.unit(dof),
                channel_name(dof, Derivative::Velocity),
                format_value(v),
                Derivative::Velocity.unit(dof)
            ))
        })
        .collect();
    format!(
        "Markers at the time cursor t = {:.2} s: {}",
        time_s,
        parts.join("; ")
    )
}

/// Spectra-view settings.
#[derive(Clone, Debug, PartialEq)]
pub struct SpectraSettings {
    /// Upper end of the frequency axis, Hz.
    pub f_max_hz: f64,
}

impl Default for SpectraSettings {
    fn default() -> Self {
        Self { f_max_hz: 15.0 }
    }
}

/// Distinct excitation frequencies of the runs (a speed or wavelength sweep has several).
fn excitations(runs: &[Run<'_>]) -> Vec<(f64, Color32)> {
    let mut found: Vec<(f64, Color32)> = Vec::new();
    for run in runs.iter().filter(|run| !run.ghost) {
        let f_hz = run.analysis.params.excitation_hz();
        if !found.iter().any(|&(f, _)| (f - f_hz).abs() < 1e-9) {
            found.push((f_hz, run.color));
        }
    }
    found
}

/// The vertical marker of an excitation frequency (tinted like its run when several differ).
fn excitation_line(f_hz: f64, color: Color32, several: bool, x_log10: bool) -> VLine {
    let x = if x_log10 { f_hz.log10() } else { f_hz };
    VLine::new(format!("excitation v/l = {} Hz", format_value(f_hz)), x)
        .color(if several { color } else { EXCITATION_COLOR })
        .style(LineStyle::dashed_loose())
        .width(1.2)
}

/// Amplitude spectra of bounce and pitch over the steady part of the record.
pub fn spectra_ui(ui: &mut Ui, settings: &mut SpectraSettings, runs: &[Run<'_>]) {
    ui.horizontal(|ui| {
        labelled_drag(ui, "Frequency axis up to", &mut settings.f_max_hz, 1.0..=500.0, " Hz");
        if let Some(run) = runs.iter().find(|run| !run.ghost) {
            let (from, to) = run.analysis.spectra[0].interval_s;
            ui.label(format!(
                "Steady part t in [{}, {}) s, a whole number of excitation periods, rectangular window.",
                format_value(from),
                format_value(to)
            ));
        }
    });
    let marks = excitations(runs);
    let height = plot_height(ui, 1.0);
    ui.columns(2, |columns| {
        for (index, (column, dof)) in columns
            .iter_mut()
            .zip([Dof::Bounce, Dof::Pitch])
            .enumerate()
        {
            let name = format!("|{}|", symbol(dof));
            let unit = dof.unit();
            column.label(format!("{} amplitude spectrum", dof.label()));
            plot(("spectrum", index), true)
                .height(height)
                .x_axis_label("f (Hz)")
                .y_axis_label(format!("{name} ({unit})"))
                .label_formatter(hover_label("f", "Hz", name.clone(), unit, false))
                .include_x(0.0)
                .show(column, |plot_ui| {
                    for run in runs {
                        let spectrum = &run.analysis.spectra[index];
                        let points = envelope(
                            &spectrum.f_hz,
                            &spectrum.amplitude,
                            0.0,
                            settings.f_max_hz,
                            0,
                        );
                        plot_ui.line(
                            Line::new(run.name.clone(), points)
                                .color(run.color)
                                .width(run.width()),
                        );
                    }
                    for &(f_hz, color) in &marks {
                        plot_ui.vline(excitation_line(f_hz, color, marks.len() > 1, false));
                    }
                });
        }
    });
}

/// FRF-view settings.
#[derive(Clone, Debug, PartialEq)]
pub struct FrfSettings {
    /// Which of the eight entries are drawn.
    pub entries: [bool; 8],
    /// Plot log10 |H| instead of |H|.
    pub log_amplitude: bool,
}

impl Default for FrfSettings {
    fn default() -> Self {
        let mut entries = [false; 8];
        entries[0] = true;
        entries[2] = true;
        Self {
            entries,
            log_amplitude: false,
        }
    }
}

/// Line styles that tell FRF entries apart when the colour already tells the runs apart.
const ENTRY_STYLES: [LineStyle; 3] = [
    LineStyle::Solid,
    LineStyle::Dashed { length: 8.0 },
    LineStyle::Dotted { spacing: 5.0 },
];

/// |H| of the selected FRF entries on a logarithmic frequency axis, with the peaks, the natural
/// frequencies and the excitation marked, and the modes and peaks listed.
pub fn frf_ui(ui: &mut Ui, settings: &mut FrfSettings, runs: &[Run<'_>]) {
    ui.horizontal_wrapped(|ui| {
        for (entry, shown) in FrfEntry::ALL.iter().zip(settings.entries.iter_mut()) {
            ui.checkbox(shown, entry.key()).on_hover_text(format!(
                "|H| of {} per unit {} road input ({})",
                symbol(entry.dof),
                ["front", "rear"][entry.wheel as usize],
                entry.unit()
            ));
        }
        ui.separator();
        ui.checkbox(&mut settings.log_amplitude, "log |H|");
    });
    let selected: Vec<usize> = (0..8).filter(|&i| settings.entries[i]).collect();
    let live_runs = runs.iter().filter(|run| !run.ghost).count();
    let primary = runs.iter().find(|run| !run.ghost);
    let marks = excitations(runs);
    let marker_color = ui.visuals().strong_text_color();
    let log_y = settings.log_amplitude;
    let y_title = if log_y {
        "|H| (m/m; pitch rad/m), log scale"
    } else {
        "|H| (m/m; pitch rad/m)"
    };
    let to_y = move |amplitude: f64| {
        if log_y {
            amplitude.max(1e-300).log10()
        } else {
            amplitude
        }
    };
    let height = (ui.available_height() * 0.62).max(200.0);
    let mut frf_plot = Plot::new("frf")
        .height(height)
        .legend(legend())
        .y_grid_spacer(decimal_grid)
        .y_axis_formatter(decimal_tick_label)
        .x_axis_label("f (Hz), logarithmic")
        .y_axis_label(y_title)
        .x_grid_spacer(log10_grid)
        .x_axis_formatter(log10_tick_label)
        .label_formatter(hover_label(
            "f",
            "Hz",
            if log_y {
                "log10 |H|".to_owned()
            } else {
                "|H|".to_owned()
            },
            "",
            true,
        ));
    if log_y {
        frf_plot = frf_plot
            .y_grid_spacer(log10_grid)
            .y_axis_formatter(log10_tick_label);
    }
    frf_plot.show(ui, |plot_ui| {
        for run in runs {
            for (order, &entry) in selected.iter().enumerate() {
                let key = FrfEntry::ALL[entry].key();
                let (name, color, style) = if live_runs <= 1 && !run.ghost {
                    (key.clone(), ENTRY_COLORS[entry], LineStyle::Solid)
                } else {
                    (
                        format!("{} · {key}", run.name),
                        run.color,
                        ENTRY_STYLES[order % ENTRY_STYLES.len()],
                    )
                };
                let amplitude = run.analysis.frf.amplitude(entry);
                let points: PlotPoints<'_> = run
                    .analysis
                    .frf
                    .f_hz
                    .iter()
                    .zip(&amplitude)
                    .map(|(&f, &h)| [f.log10(), to_y(h)])
                    .collect();
                plot_ui.line(
                    Line::new(name, points)
                        .color(color)
                        .style(style)
                        .width(run.width()),
                );
            }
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
            for mode in &run.analysis.modes {
                plot_ui.vline(
                    VLine::new("natural frequencies f_n", mode.f_n_hz.log10())
                        .color(GHOST_COLOR)
                        .style(LineStyle::Dotted { spacing: 4.0 })
                        .width(1.0),
                );
            }
        }
        for &(f_hz, color) in &marks {
            plot_ui.vline(excitation_line(f_hz, color, marks.len() > 1, true));
        }
    });
    if let Some(run) = primary {
        egui::ScrollArea::vertical()
            .id_salt("frf tables")
            .show(ui, |ui| {
                ui.columns(2, |columns| {
                    modes_table(&mut columns[0], run.analysis, &run.name);
                    peaks_table(&mut columns[1], run.analysis, &selected);
                });
            });
    }
}

/// The time for a mode's envelope to fall to e⁻³ (5 %): 3/(ζ ω_n), s.
pub fn settle_time_s(zeta: f64, f_n_hz: f64) -> f64 {
    3.0 / (zeta * 2.0 * std::f64::consts::PI * f_n_hz)
}

fn modes_table(ui: &mut Ui, analysis: &Analysis, run_name: &str) {
    ui.label(RichText::new(format!("Complex natural frequencies ({run_name})")).strong());
    egui::Grid::new("modes").striped(true).show(ui, |ui| {
        for heading in ["mode", "f_n (Hz)", "f_d (Hz)", "ζ", "3/(ζω_n) (s)"] {
            ui.label(RichText::new(heading).strong());
        }
        ui.end_row();
        for mode in &analysis.modes {
            ui.label(mode_name(mode.dominant));
            ui.label(format_value(mode.f_n_hz));
            ui.label(format_value(mode.f_d_hz));
            ui.label(format_value(mode.zeta));
            ui.label(format_value(settle_time_s(mode.zeta, mode.f_n_hz)));
            ui.end_row();
        }
    });
}

fn peaks_table(ui: &mut Ui, analysis: &Analysis, selected: &[usize]) {
    ui.label(RichText::new("FRF peaks of the selected entries").strong());
    egui::Grid::new("peaks").striped(true).show(ui, |ui| {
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

/// One point of the sweep's summary: the swept value and the run's maximum a_v.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SweepPoint {
    /// The swept parameter's value.
    pub value: f64,
    /// Maximum running a_v, m/s².
    pub max_av_mps2: f64,
}

/// Running a_v over time with its maximum and the shared time cursor marked; with a sweep,
/// maximum a_v against the swept value.
pub fn comfort_ui(
    ui: &mut Ui,
    runs: &[Run<'_>],
    sweep: Option<(String, Vec<SweepPoint>)>,
    cursor: &mut Playback,
) {
    if let Some(run) = runs.iter().find(|run| !run.ghost) {
        let params = run.analysis.params;
        ui.label(format!(
            "a_v = sqrt(kx² (L θ'')² + kz² zc''²), kx = {}, kz = {}, L = {} m, running RMS over the preceding {} s (no frequency weighting, as in the paper).",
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
    let height = plot_height(ui, 1.0);
    let t_end = longest_window_s(runs).unwrap_or(0.0);
    let mut draw_av = |ui: &mut Ui| {
        ui.label("Running a_v");
        let shown = plot("comfort", true)
            .allow_drag(false)
            .height(height)
            .x_axis_label("t (s)")
            .y_axis_label("a_v (m/s²)")
            .label_formatter(hover_label("t", "s", "a_v".to_owned(), "m/s²", false))
            .include_y(0.0)
            .show(ui, |plot_ui| {
                for run in runs {
                    let response = &run.analysis.response;
                    let comfort = &run.analysis.comfort;
                    let end = response.t_s.last().copied().unwrap_or(0.0);
                    let points = envelope(&response.t_s, &comfort.running_av_mps2, 0.0, end, 0);
                    plot_ui.line(
                        Line::new(run.name.clone(), points)
                            .color(run.color)
                            .width(run.width()),
                    );
                    plot_ui.points(
                        Points::new(
                            format!("max a_v · {}", run.name),
                            vec![[comfort.max_at_s, comfort.max_av_mps2]],
                        )
                        .color(run.color)
                        .shape(MarkerShape::Diamond)
                        .radius(5.0),
                    );
                    if let (false, Some(av)) = (
                        run.ghost,
                        sample_at(response, &comfort.running_av_mps2, cursor.time_s),
                    ) {
                        plot_ui.points(
                            Points::new(CURSOR_NAME, vec![[cursor.time_s, av]])
                                .color(CURSOR_COLOR)
                                .radius(4.0),
                        );
                    }
                }
                cursor.draw(plot_ui);
            });
        cursor.follow(&shown, t_end);
    };
    match sweep {
        Some((axis, points)) => {
            ui.columns(2, |columns| {
                draw_av(&mut columns[0]);
                columns[1].label("Maximum a_v against the swept value");
                plot("comfort sweep", true)
                    .height(height)
                    .x_axis_label(axis.clone())
                    .y_axis_label("max a_v (m/s²)")
                    .label_formatter(hover_label(
                        "value",
                        "",
                        "max a_v".to_owned(),
                        "m/s²",
                        false,
                    ))
                    .include_y(0.0)
                    .show(&mut columns[1], |plot_ui| {
                        let series: Vec<[f64; 2]> =
                            points.iter().map(|p| [p.value, p.max_av_mps2]).collect();
                        plot_ui.line(Line::new("max a_v", series.clone()).color(EXCITATION_COLOR));
                        plot_ui.points(
                            Points::new("sweep values", series)
                                .radius(4.0)
                                .color(EXCITATION_COLOR),
                        );
                    });
            });
        }
        None => draw_av(ui),
    }
}
