//! The frequencies the road puts into the response, as the spectra and FRF views mark them:
//! the sinusoid's v/l, the random road's ISO 8608 band with the wheelbase filter, the bump's
//! passing frequency.

use crate::app::plot::helpers::{format_value, LegendEntry, Swatch, EXCITATION_COLOR};
use crate::app::views::Run;
use crate::model::iso8608::BAND_CYCLES_PER_M;
use crate::{Params, RoadProfile};
use egui::Color32;
use egui_plot::{LineStyle, PlotUi, Span, VLine};

/// A frequency the road excites, or a band of them, Hz.
#[derive(Clone, Debug, PartialEq)]
pub enum RoadMark {
    /// One frequency.
    Line {
        /// Legend name (the formula and its value).
        name: String,
        /// The frequency, Hz.
        f_hz: f64,
    },
    /// A band of frequencies.
    Band {
        /// Legend name.
        name: String,
        /// Lower edge, Hz.
        from_hz: f64,
        /// Upper edge, Hz.
        to_hz: f64,
    },
}

/// Most wheelbase-filter lines marked on one plot (a wide frequency axis would otherwise fill
/// with lines).
const MAX_WHEELBASE_LINES: usize = 12;

/// The marks of `params`'s road within `[f_lo, f_hi]` Hz:
/// - the sinusoid: its excitation frequency v/l;
/// - the random road: its ISO 8608 band (0.011–2.83 cycles/m times v), clipped to the range,
///   and the wheelbase-filter frequencies n·v/(a+b), where the rear wheel's input (the front's,
///   (a+b)/v later) is in phase with the front's: bounce is excited fully and pitch not at all;
/// - the bump: its passing frequency v/L_b, at the range's edge with its value when it lies
///   beyond (the bump's main frequency, which a short bump or a fast car puts off the axis).
///
/// Any other mark outside the range (or not finite) is left out.
pub fn road_marks(params: &Params, f_lo: f64, f_hi: f64) -> Vec<RoadMark> {
    let v = params.speed_mps();
    let inside = |f: f64| f.is_finite() && f >= f_lo && f <= f_hi;
    let mut marks = Vec::new();
    match params.road_profile {
        RoadProfile::Sine => {
            let f_hz = params.excitation_hz();
            if inside(f_hz) {
                marks.push(RoadMark::Line {
                    name: format!("excitation v/l = {} Hz", format_value(f_hz)),
                    f_hz,
                });
            }
        }
        RoadProfile::Random => {
            let (n_lo, n_hi) = BAND_CYCLES_PER_M;
            let (from_hz, to_hz) = ((n_lo * v).max(f_lo), (n_hi * v).min(f_hi));
            if from_hz.is_finite() && to_hz.is_finite() && to_hz > from_hz {
                marks.push(RoadMark::Band {
                    name: format!(
                        "ISO 8608 band {}–{} cycles/m × v = {}–{} Hz",
                        format_value(n_lo),
                        format_value(n_hi),
                        format_value(n_lo * v),
                        format_value(n_hi * v)
                    ),
                    from_hz,
                    to_hz,
                });
            }
            let wheelbase_hz = v / (params.a_m + params.b_m);
            if wheelbase_hz.is_finite() && wheelbase_hz > 0.0 {
                for n in 1..=MAX_WHEELBASE_LINES {
                    let f_hz = n as f64 * wheelbase_hz;
                    if f_hz > f_hi {
                        break;
                    }
                    if inside(f_hz) {
                        marks.push(RoadMark::Line {
                            name: format!(
                                "wheelbase filter n·v/(a+b), n = 1, 2, …: {} Hz, …",
                                format_value(wheelbase_hz)
                            ),
                            f_hz,
                        });
                    }
                }
            }
        }
        RoadProfile::Bump => {
            let f_hz = v / params.bump_length_m;
            let name = format!("bump passing v/L_b = {} Hz", format_value(f_hz));
            if inside(f_hz) {
                marks.push(RoadMark::Line { name, f_hz });
            } else if f_hz.is_finite() && f_lo <= f_hi {
                let (edge, side) = if f_hz > f_hi {
                    (f_hi, "beyond the axis: marked at its end")
                } else {
                    (f_lo, "below the axis: marked at its start")
                };
                marks.push(RoadMark::Line {
                    name: format!("{name} ({side})"),
                    f_hz: edge,
                });
            }
        }
    }
    marks
}

/// The marks of the runs' roads, each with the colour to draw it in: the excitation colour
/// when all runs share one road, each run's own colour when a sweep of speed, wavelength, …
/// gives them different ones (the pinned run's road is not marked).
pub fn runs_marks(runs: &[Run<'_>], f_lo: f64, f_hi: f64) -> Vec<(RoadMark, Color32)> {
    let mut found: Vec<(RoadMark, Color32)> = Vec::new();
    let mut distinct_roads = 0;
    for run in runs.iter().filter(|run| !run.ghost) {
        let marks = road_marks(&run.analysis.params, f_lo, f_hi);
        let new: Vec<RoadMark> = marks
            .into_iter()
            .filter(|mark| !found.iter().any(|(known, _)| known == mark))
            .collect();
        if !new.is_empty() {
            distinct_roads += 1;
        }
        found.extend(new.into_iter().map(|mark| (mark, run.color)));
    }
    if distinct_roads <= 1 {
        for (_, color) in &mut found {
            *color = EXCITATION_COLOR;
        }
    }
    found
}

/// Draws the marks; `x_log10` for an axis that shows log10 f.
pub fn draw_marks(plot_ui: &mut PlotUi<'_>, marks: &[(RoadMark, Color32)], x_log10: bool) {
    let x = |f: f64| if x_log10 { f.log10() } else { f };
    for (mark, color) in marks {
        match mark {
            RoadMark::Line { name, f_hz } => plot_ui.vline(
                VLine::new(name.clone(), x(*f_hz))
                    .color(*color)
                    .style(LineStyle::dashed_loose())
                    .width(1.2),
            ),
            RoadMark::Band {
                name,
                from_hz,
                to_hz,
            } => plot_ui.span(
                Span::new(name.clone(), x(*from_hz)..=x(*to_hz))
                    .fill(color.gamma_multiply(0.12))
                    .border_color(color.gamma_multiply(0.5))
                    .border_width(1.0),
            ),
        }
    }
}

/// The legend entries of the marks, one per distinct name.
pub fn mark_entries(marks: &[(RoadMark, Color32)]) -> Vec<LegendEntry> {
    let mut entries: Vec<LegendEntry> = Vec::new();
    for (mark, color) in marks {
        let entry = match mark {
            RoadMark::Line { name, .. } => LegendEntry::dashed(name.clone(), *color),
            RoadMark::Band { name, .. } => LegendEntry {
                name: name.clone(),
                swatch: Swatch::Band(color.gamma_multiply(0.3)),
            },
        };
        if !entries.iter().any(|known| known.name == entry.name) {
            entries.push(entry);
        }
    }
    entries
}

/// What the spectrum of `params`'s run analyses, for the caption: the interval, why it was
/// chosen on this road, and the window.
pub fn spectrum_window_text(params: &Params, interval_s: (f64, f64)) -> String {
    let (from, to) = (format_value(interval_s.0), format_value(interval_s.1));
    match params.road_profile {
        RoadProfile::Sine => format!(
            "Steady part t in [{from}, {to}) s: a whole number of excitation periods 1/(v/l) \
             (no leakage at v/l), rectangular window."
        ),
        RoadProfile::Random => format!(
            "Whole record t in [{from}, {to}) s (the random-road response is stationary), \
             rectangular window: one realization, so the amplitudes scatter about the PSD."
        ),
        RoadProfile::Bump => format!(
            "Whole record t in [{from}, {to}) s: the bump's passage and the free decay after it, \
             rectangular window (a transient: the amplitudes shrink as the record grows)."
        ),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn frequencies(marks: &[RoadMark]) -> Vec<f64> {
        marks
            .iter()
            .filter_map(|mark| match mark {
                RoadMark::Line { f_hz, .. } => Some(*f_hz),
                RoadMark::Band { .. } => None,
            })
            .collect()
    }

    #[test]
    fn the_sinusoid_marks_v_over_l() {
        let params = Params {
            road_profile: RoadProfile::Sine,
            speed_kmh: 70.0,
            wavelength_m: 5.0,
            ..Params::default()
        };
        // 70 km/h = 19.444 m/s over 5 m: 3.889 Hz.
        let marks = road_marks(&params, 0.0, 15.0);
        assert_eq!(marks.len(), 1);
        assert!((frequencies(&marks)[0] - 3.8889).abs() < 1e-3);
        assert!(road_marks(&params, 0.0, 3.0).is_empty());
    }

    #[test]
    fn the_random_road_marks_its_band_and_the_wheelbase_filter() {
        let params = Params {
            road_profile: RoadProfile::Random,
            speed_kmh: 70.0,
            a_m: 1.2,
            b_m: 1.805,
            ..Params::default()
        };
        // 19.444 m/s over a + b = 3.005 m: 6.471 Hz, then 12.94 Hz; 19.41 Hz is beyond 15 Hz.
        let marks = road_marks(&params, 0.0, 15.0);
        let lines = frequencies(&marks);
        assert_eq!(lines.len(), 2, "{marks:?}");
        assert!((lines[0] - 6.4707).abs() < 1e-3, "{lines:?}");
        assert!((lines[1] - 12.941).abs() < 1e-2, "{lines:?}");
        // Band 0.011 × 19.444 = 0.2139 Hz to 2.83 × 19.444 = 55.03 Hz, clipped to 15 Hz.
        let band = marks.iter().find_map(|mark| match mark {
            RoadMark::Band { from_hz, to_hz, .. } => Some((*from_hz, *to_hz)),
            RoadMark::Line { .. } => None,
        });
        let (from, to) = band.expect("the band is marked");
        assert!((from - 0.2139).abs() < 1e-3, "{from}");
        assert_eq!(to, 15.0);
    }

    #[test]
    fn the_bump_marks_its_passing_frequency() {
        let params = Params {
            road_profile: RoadProfile::Bump,
            speed_kmh: 70.0,
            bump_length_m: 3.0,
            ..Params::default()
        };
        // 19.444 m/s over 3 m: 6.481 Hz.
        let lines = frequencies(&road_marks(&params, 0.0, 15.0));
        assert_eq!(lines.len(), 1);
        assert!((lines[0] - 6.4815).abs() < 1e-3, "{lines:?}");
    }

    #[test]
    fn a_bump_frequency_beyond_the_axis_is_marked_at_its_edge_with_its_value() {
        let params = Params {
            road_profile: RoadProfile::Bump,
            speed_kmh: 70.0,
            bump_length_m: 1.0,
            ..Params::default()
        };
        // 19.444 m/s over 1 m: 19.44 Hz, beyond a 10 Hz axis.
        let marks = road_marks(&params, 0.0, 10.0);
        assert_eq!(frequencies(&marks), [10.0]);
        let RoadMark::Line { name, .. } = &marks[0] else {
            panic!("{marks:?}");
        };
        assert!(
            name.contains("19.44 Hz") && name.contains("beyond"),
            "{name}"
        );
        // Below the axis' start: at the start.
        assert_eq!(frequencies(&road_marks(&params, 25.0, 100.0)), [25.0]);
    }
}
