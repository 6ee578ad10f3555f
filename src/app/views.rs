//! The central views. Each draws the results it is handed (the current run, the sweep values,
//! the pinned run) and never computes a response itself. This file holds what they share and
//! the time and phase views; the frequency views are in `frequency_view`, the comfort view in
//! `comfort_view`.
//!
//! This file is over 600 lines because the time and phase views still share it with the view
//! list. They can move to files of their own, one view per file with one `ui` contract.

use super::hysteresis_view::HysteresisView;
use super::modes_view::ModesView;
use super::playback::{sample_at, Playback, CURSOR_COLOR, CURSOR_NAME};
use super::plot_axis::{max_abs, record_plot, AxisKind, Scale};
use super::plot_util::{
    envelope, format_value, hover_label, legend_row, plot, thinned_pairs, LegendEntry, Swatch,
};
use super::validation_view::ValidationView;
use crate::analysis::recompute::Analysis;
use crate::model::half_car::Dof;
use crate::Derivative;
use egui::{Color32, RichText, Ui};
use egui_plot::{Line, LineStyle, MarkerShape, PlotPoints, Points};

pub use super::comfort_view::{comfort_ui, SweepPoint};
pub use super::frequency_view::{frf_ui, settle_time_s, spectra_ui, FrfSettings, SpectraSettings};

/// One curve family to draw: an analysis with its legend name and colour.
#[derive(Clone, Debug)]
pub struct Run<'a> {
    /// Legend name, e.g. `current`, `α = 0.3` or `pinned = α 0.5`.
    pub name: String,
    /// What to draw.
    pub analysis: &'a Analysis,
    /// Line colour.
    pub color: Color32,
    /// Whether this is the pinned run (drawn dashed and thicker, on top of the others).
    pub ghost: bool,
}

impl Run<'_> {
    /// Line width: thicker for the pinned run, whose dashes leave gaps.
    pub fn width(&self) -> f32 {
        if self.ghost {
            2.4
        } else {
            1.6
        }
    }

    /// Line style: the pinned run is dashed, so that the curve under it shows through.
    pub fn style(&self) -> LineStyle {
        if self.ghost {
            LineStyle::Dashed { length: 9.0 }
        } else {
            LineStyle::Solid
        }
    }

    /// The run's curve through `points`, named `name`, in its colour, width and style.
    pub fn line<'p>(&self, name: impl Into<String>, points: impl Into<PlotPoints<'p>>) -> Line<'p> {
        Line::new(name, points)
            .color(self.color)
            .width(self.width())
            .style(self.style())
    }

    /// The run's legend entry.
    pub fn legend_entry(&self) -> LegendEntry {
        LegendEntry {
            name: self.name.clone(),
            swatch: Swatch::Line {
                color: self.color,
                width: self.width(),
                dashed: self.ghost,
            },
        }
    }
}

/// The legend entries of all runs, in drawing order.
pub fn run_entries(runs: &[Run<'_>]) -> Vec<LegendEntry> {
    runs.iter().map(Run::legend_entry).collect()
}

/// The legend entry of the time cursor's line.
pub fn cursor_entry() -> LegendEntry {
    LegendEntry::line(CURSOR_NAME, CURSOR_COLOR)
}

/// Width of the central area below which the plots stack in one column, points (a phone held
/// upright is 390 wide; two plots side by side would leave each too narrow to read).
pub const ONE_COLUMN_BELOW_PT: f32 = 600.0;

/// How many plots fit side by side in `ui`: two, or one on a narrow screen.
pub fn plot_columns(ui: &Ui) -> usize {
    if ui.available_width() < ONE_COLUMN_BELOW_PT {
        1
    } else {
        2
    }
}

/// Lays out `count` cells (`cell(ui, index)`) in rows of [`plot_columns`] columns.
pub fn in_columns(ui: &mut Ui, count: usize, mut cell: impl FnMut(&mut Ui, usize)) {
    let columns = plot_columns(ui);
    if columns == 1 {
        for index in 0..count {
            cell(ui, index);
        }
        return;
    }
    for row in (0..count).step_by(columns) {
        ui.columns(columns, |cells| {
            for (offset, cell_ui) in cells.iter_mut().enumerate() {
                if row + offset < count {
                    cell(cell_ui, row + offset);
                }
            }
        });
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
pub fn symbol(dof: Dof) -> &'static str {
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
pub fn labelled_drag(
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
pub fn plot_height(ui: &Ui, rows: f32) -> f32 {
    // About 22 points per row go to its caption and spacing.
    ((ui.available_height() - 22.0 * rows) / rows).max(130.0)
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
        .on_hover_text("Front road z01 on bounce and front axle, rear road z02 on the rear axle");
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
    let show_road = settings.show_road && derivative == Derivative::Displacement;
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
        ("transient", 0.0, settings.transient_s.min(t_end)),
        ("long-term", 0.0, t_end),
    ];
    egui::ScrollArea::vertical().show(ui, |ui| {
        for dof in Dof::ALL {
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
                let shown = plot(("time", dof as usize, window))
                    .allow_drag(false)
                    .height(height)
                    .include_x(t_min)
                    .include_x(t_max)
                    .x_axis_label("t (s)")
                    .y_axis_label(format!("{name} ({unit})"))
                    .label_formatter(hover_label("t", Scale::si("s"), name.clone(), scale, false))
                    .show(column, |plot_ui| {
                        let mut drawn_roads: Vec<&[f64]> = Vec::new();
                        for run in runs {
                            let response = &run.analysis.response;
                            let first = first_sample(run.analysis, dof, derivative);
                            let mut points = envelope(
                                &response.t_s,
                                response.series(dof, derivative),
                                t_min,
                                t_max,
                                first,
                            );
                            scale_y(&mut points, scale);
                            plot_ui.line(run.line(run.name.clone(), points));
                            let road =
                                road_of(dof, run.analysis).filter(|_| show_road && !run.ghost);
                            if let Some((road_name, road)) = road {
                                // The same road under every sweep value is drawn once.
                                if !drawn_roads.contains(&road) {
                                    drawn_roads.push(road);
                                    let mut points = envelope(&response.t_s, road, t_min, t_max, 0);
                                    scale_y(&mut points, scale);
                                    plot_ui.line(
                                        Line::new(format!("{road_name} · {}", run.name), points)
                                            .color(run.color.gamma_multiply(0.6))
                                            .style(LineStyle::dashed_dense())
                                            .width(1.0),
                                    );
                                }
                            }
                        }
                        // A cursor beyond the window would stretch the plot's automatic bounds.
                        if (t_min..=t_max).contains(&cursor.time_s) {
                            cursor.draw(plot_ui);
                        }
                    });
                record_plot(
                    column,
                    format!("time {} {window}", symbol(dof)),
                    &shown,
                    AxisKind::Decimal,
                    AxisKind::Decimal,
                );
                cursor.follow(&shown, t_end);
            });
        }
    });
}

/// Multiplies the y of every point by the scale's factor.
pub fn scale_y(points: &mut [[f64; 2]], scale: Scale) {
    for point in points {
        point[1] = scale.apply(point[1]);
    }
}

/// Phase-view settings.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct PhaseSettings {
    /// Start of the plotted interval, s (0: the whole record, transient included).
    pub from_s: f64,
}

/// The first sample the phase portrait of `dof` draws for `run`.
fn phase_start(run: &Run<'_>, dof: Dof, from_s: f64) -> usize {
    run.analysis
        .response
        .t_s
        .partition_point(|&t| t < from_s)
        .max(first_sample(run.analysis, dof, Derivative::Velocity))
        .max(first_sample(run.analysis, dof, Derivative::Displacement))
}

/// Displacement against velocity for each degree of freedom, with a marker at the state of
/// the shared time cursor.
pub fn phase_ui(ui: &mut Ui, settings: &mut PhaseSettings, runs: &[Run<'_>], cursor: &Playback) {
    ui.horizontal_wrapped(|ui| {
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
    let mut entries = run_entries(runs);
    entries.push(LegendEntry {
        name: format!("{CURSOR_NAME} (state at t)"),
        swatch: Swatch::Marker(CURSOR_COLOR),
    });
    legend_row(ui, &entries);
    let height = plot_height(ui, 2.0);
    let dofs = [Dof::Bounce, Dof::Pitch, Dof::FrontAxle, Dof::RearAxle];
    egui::ScrollArea::vertical().show(ui, |ui| {
        in_columns(ui, dofs.len(), |column, index| {
            let dof = dofs[index];
            let x_name = channel_name(dof, Derivative::Displacement);
            let y_name = channel_name(dof, Derivative::Velocity);
            let drawn = |derivative| {
                runs.iter()
                    .map(|run| {
                        let series = run.analysis.response.series(dof, derivative);
                        max_abs(
                            series
                                .get(phase_start(run, dof, settings.from_s)..)
                                .unwrap_or(&[]),
                        )
                    })
                    .fold(0.0, f64::max)
            };
            let x_scale = Scale::pick(
                Derivative::Displacement.unit(dof),
                drawn(Derivative::Displacement),
            );
            let y_scale = Scale::pick(Derivative::Velocity.unit(dof), drawn(Derivative::Velocity));
            column.label(format!("{}: {y_name} against {x_name}", dof.label()));
            let shown = plot(("phase", dof as usize))
                .height(height)
                .x_axis_label(format!("{x_name} ({})", x_scale.unit()))
                .y_axis_label(format!("{y_name} ({})", y_scale.unit()))
                .label_formatter(hover_label(
                    symbol(dof),
                    x_scale,
                    y_name.clone(),
                    y_scale,
                    false,
                ))
                .show(column, |plot_ui| {
                    for run in runs {
                        let response = &run.analysis.response;
                        let points: Vec<[f64; 2]> = thinned_pairs(
                            response.series(dof, Derivative::Displacement),
                            response.series(dof, Derivative::Velocity),
                            phase_start(run, dof, settings.from_s)..response.t_s.len(),
                        )
                        .into_iter()
                        .map(|[x, v]| [x_scale.apply(x), y_scale.apply(v)])
                        .collect();
                        plot_ui.line(run.line(run.name.clone(), points));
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
                                Points::new(
                                    CURSOR_NAME,
                                    vec![[x_scale.apply(x), y_scale.apply(v)]],
                                )
                                .shape(MarkerShape::Circle)
                                .radius(5.0)
                                .filled(true)
                                .color(CURSOR_COLOR),
                            );
                        }
                    }
                });
            record_plot(
                column,
                format!("phase {}", symbol(dof)),
                &shown,
                AxisKind::Decimal,
                AxisKind::Decimal,
            );
        });
    });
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
