//! What the map draws over its pixels, and the legend that names it: the current point and
//! the lines through it; on a speed × wavelength map of the sinusoid the resonance ridges
//! `v/l = f_n` and the wheelbase lines `l = (a+b)/n`; the lift-off contour and the contour
//! lines.

use super::contour::contour_segments;
use super::heat_map::pixel;
use super::map_axis::AxisSettings;
use crate::analysis::explore::{MapSpec, Metric};
use crate::analysis::frequency::modes::mode_name;
use crate::analysis::recompute::Analysis;
use crate::app::compute::grid_store::GridValues;
use crate::app::plot::axis::format_value;
use crate::app::plot::helpers::{LegendEntry, Swatch};
use crate::model::params::{ParamId, Params, RoadProfile};
use egui::Color32;
use egui_plot::{Line, LineStyle, MarkerShape, PlotPoints, PlotUi, Points};

/// The resonance ridges `v/l = f_n`, one per mode.
const RIDGE_COLOUR: Color32 = Color32::WHITE;
/// The wheelbase lines where the rear input is in phase with the front one (no pitch).
const IN_PHASE_COLOUR: Color32 = Color32::from_rgb(255, 140, 140);
/// The wheelbase lines where it is in antiphase (no bounce).
const ANTIPHASE_COLOUR: Color32 = Color32::from_rgb(140, 200, 255);
/// The contour at the metric's critical level (lift-off).
const CRITICAL_COLOUR: Color32 = Color32::RED;
/// The current parameters' marker.
const MARKER_COLOUR: Color32 = Color32::from_rgb(255, 60, 200);

/// What the overlays need of the map's settings.
pub(super) struct Overlays<'a> {
    /// The horizontal axis.
    pub x: &'a AxisSettings,
    /// The vertical axis.
    pub y: &'a AxisSettings,
    /// What the pixels show.
    pub metric: Metric,
    /// Whether the contour lines are on.
    pub contours: bool,
    /// The contour levels, each with whether it is the metric's critical one.
    pub levels: Vec<(f64, bool)>,
}

/// Whether the map shows the sinusoid over speed and wavelength, where the resonance ridges
/// and the wheelbase lines apply (on the random road the wavelength means nothing).
fn speed_wavelength_lines_apply(x: &AxisSettings, y: &AxisSettings, metric: Metric) -> bool {
    let keys = [x.key, y.key];
    keys.contains(&ParamId::SpeedKmh)
        && keys.contains(&ParamId::Wavelength)
        && metric.spec().road == RoadProfile::Sine
}

/// The legend of what [`overlays`] draws on this map.
pub(super) fn legend(view: &Overlays<'_>, current: Option<&Analysis>) -> Vec<LegendEntry> {
    let mut entries = Vec::new();
    if speed_wavelength_lines_apply(view.x, view.y, view.metric) {
        if let Some(analysis) = current {
            let frequencies: Vec<String> = analysis
                .modes
                .iter()
                .map(|mode| format!("{:.2}", mode.f_n_hz))
                .collect();
            entries.push(LegendEntry::line(
                format!(
                    "v/l = f_n: the modes' resonance ridges (f_n = {} Hz)",
                    frequencies.join(", ")
                ),
                RIDGE_COLOUR,
            ));
        }
        entries.push(LegendEntry::dashed(
            "l = (a+b)/n: rear input in phase, no pitch",
            IN_PHASE_COLOUR,
        ));
        entries.push(LegendEntry::dashed(
            "l = (a+b)/(n+½): rear input in antiphase, no bounce",
            ANTIPHASE_COLOUR,
        ));
    }
    if view.metric.critical_level().is_some() {
        entries.push(LegendEntry {
            name: "lift-off: dynamic tire load = static load".to_owned(),
            swatch: Swatch::Line {
                color: CRITICAL_COLOUR,
                width: 2.5,
                dashed: false,
            },
        });
    }
    if view.contours {
        entries.push(LegendEntry::line(
            "contour lines (eight levels of the colour bar)",
            Color32::from_white_alpha(160),
        ));
    }
    entries.push(LegendEntry {
        name: "current parameters".to_owned(),
        swatch: Swatch::Marker(MARKER_COLOUR),
    });
    entries
}

/// Draws the current point, the lines through it, the lines of a speed × wavelength map (see
/// [`speed_wavelength_lines_apply`]) and, once the map is complete, its contours.
pub(super) fn overlays(
    view: &Overlays<'_>,
    plot_ui: &mut PlotUi<'_>,
    map: &MapSpec,
    values: &GridValues,
    params: &Params,
    current: Option<&Analysis>,
) {
    let (x_axis, y_axis) = (view.x, view.y);
    let marker = [
        x_axis.to_plot(params.get(x_axis.key)),
        y_axis.to_plot(params.get(y_axis.key)),
    ];
    if speed_wavelength_lines_apply(view.x, view.y, view.metric) {
        speed_wavelength_lines(view, plot_ui, params, current);
    } else {
        let vertical = vec![
            [marker[0], y_axis.to_plot(y_axis.from)],
            [marker[0], y_axis.to_plot(y_axis.to)],
        ];
        let horizontal = vec![
            [x_axis.to_plot(x_axis.from), marker[1]],
            [x_axis.to_plot(x_axis.to), marker[1]],
        ];
        for line in [vertical, horizontal] {
            plot_ui.line(
                Line::new("current value", PlotPoints::from(line))
                    .color(Color32::from_gray(220))
                    .style(LineStyle::dashed_dense()),
            );
        }
    }
    if values.is_complete() {
        for &(level, strong) in &view.levels {
            let segments = contour_segments(
                map.x.count,
                map.y.count,
                |ix, iy| pixel(values, map, ix, iy),
                level,
            );
            for [a, b] in segments {
                let to_plot = |p: [f64; 2]| {
                    [
                        x_axis.to_plot(map.x.value_at(p[0])),
                        y_axis.to_plot(map.y.value_at(p[1])),
                    ]
                };
                let colour = if strong {
                    CRITICAL_COLOUR
                } else {
                    Color32::from_white_alpha(160)
                };
                plot_ui.line(
                    Line::new(
                        format!("contour {}", format_value(level)),
                        PlotPoints::from(vec![to_plot(a), to_plot(b)]),
                    )
                    .color(colour)
                    .width(if strong { 2.5 } else { 1.0 }),
                );
            }
        }
    }
    plot_ui.points(
        Points::new("current parameters", vec![marker])
            .radius(6.0)
            .color(MARKER_COLOUR)
            .shape(MarkerShape::Cross),
    );
}

/// The resonance ridges `l = v / f_n` of the current run's modes and the wheelbase lines.
fn speed_wavelength_lines(
    view: &Overlays<'_>,
    plot_ui: &mut PlotUi<'_>,
    params: &Params,
    current: Option<&Analysis>,
) {
    let speed_is_x = view.x.key == ParamId::SpeedKmh;
    let (speed, wavelength) = if speed_is_x {
        (view.x, view.y)
    } else {
        (view.y, view.x)
    };
    let point = |v_kmh: f64, l_m: f64| {
        if speed_is_x {
            [speed.to_plot(v_kmh), wavelength.to_plot(l_m)]
        } else {
            [wavelength.to_plot(l_m), speed.to_plot(v_kmh)]
        }
    };
    if let Some(analysis) = current {
        for mode in &analysis.modes {
            let name = format!(
                "v/l = f_n of {} ({:.2} Hz)",
                mode_name(mode.dominant),
                mode.f_n_hz
            );
            let curve: Vec<[f64; 2]> = (0..=64)
                .map(|k| speed.from + (speed.to - speed.from) * k as f64 / 64.0)
                .map(|v| (v, v / 3.6 / mode.f_n_hz))
                .filter(|&(_, l)| l >= wavelength.from && l <= wavelength.to)
                .map(|(v, l)| point(v, l))
                .collect();
            plot_ui.line(
                Line::new(name, PlotPoints::from(curve))
                    .color(RIDGE_COLOUR)
                    .width(1.5),
            );
        }
    }
    // Where the rear wheel meets the road the front one met (a+b) earlier: in phase at
    // l = (a+b)/n (pitch is not excited), in antiphase at l = (a+b)/(n + ½) (bounce is not).
    let wheelbase = params.a_m + params.b_m;
    for half_steps in 1..=24 {
        let n = half_steps as f64 / 2.0;
        let l = wheelbase / n;
        if l < wavelength.from || l > wavelength.to {
            continue;
        }
        let (name, colour) = if half_steps % 2 == 0 {
            (
                "l = (a+b)/n: rear input in phase, no pitch",
                IN_PHASE_COLOUR,
            )
        } else {
            (
                "l = (a+b)/(n+½): rear input in antiphase, no bounce",
                ANTIPHASE_COLOUR,
            )
        };
        let line = vec![point(speed.from, l), point(speed.to, l)];
        plot_ui.line(
            Line::new(name, PlotPoints::from(line))
                .color(colour)
                .style(LineStyle::dashed_loose()),
        );
    }
}
