//! The runs the views draw: an analysis with its legend name, colour and line style, in the
//! order the plots draw them.

use crate::analysis::comfort::random_road::{RandomStatistics, StatisticsResult};
use crate::analysis::io::csv::{Column, Csv};
use crate::analysis::recompute::Analysis;
use crate::app::car::playback::{CURSOR_COLOR, CURSOR_NAME};
use crate::app::plot::axis::format_value;
use crate::app::plot::helpers::{LegendEntry, Swatch};
use egui::{Color32, Ui};
use egui_plot::{Line, LineStyle, PlotPoints};

/// One point of the sweep's summary: the swept value and the run's maximum a_v.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SweepPoint {
    /// The swept parameter's value.
    pub value: f64,
    /// Maximum running a_v, m/s².
    pub max_av_mps2: f64,
}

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

/// The current run and the pinned one, when a view can draw the difference of the two: one
/// current run (no sweep) and a pinned one.
pub fn current_and_pinned<'r, 'a>(runs: &'r [Run<'a>]) -> Option<(&'r Run<'a>, &'r Run<'a>)> {
    let pinned = runs.iter().find(|run| run.ghost)?;
    let mut current = runs.iter().filter(|run| !run.ghost);
    let (Some(run), None) = (current.next(), current.next()) else {
        return None;
    };
    Some((run, pinned))
}

/// The legend entry of the time cursor's line.
pub fn cursor_entry() -> LegendEntry {
    LegendEntry::line(CURSOR_NAME, CURSOR_COLOR)
}

/// The longest time window among the runs, s (`None` without runs): the extent of every
/// time plot and of the shared cursor.
pub fn longest_window_s(runs: &[Run<'_>]) -> Option<f64> {
    runs.iter()
        .map(|run| run.analysis.params.t_end_s)
        .reduce(f64::max)
}

/// The runs as the plots draw them: the pinned run last, on top (a run pinned while sweeping is
/// often one of the sweep values, and would vanish under its curve), named after the run it
/// coincides with if its parameters equal one of them (`pinned = α 0.5`).
pub fn drawing_order(runs: Vec<Run<'_>>) -> Vec<Run<'_>> {
    let (mut pinned, mut drawn): (Vec<Run<'_>>, Vec<Run<'_>>) =
        runs.into_iter().partition(|run| run.ghost);
    for pin in &mut pinned {
        if let Some(twin) = drawn
            .iter()
            .find(|run| run.analysis.params == pin.analysis.params)
        {
            pin.name = format!("{} = {}", pin.name, twin.name.replacen(" = ", " ", 1));
        }
    }
    drawn.append(&mut pinned);
    drawn
}

/// A table cell with one exact random-road RMS value, `value(statistics)` times `factor` in
/// `unit`, its error estimate on hover; `∞ (unbounded)` with the reason where the statistics
/// are infinite, `–` where the run has none (another road).
pub fn exact_rms_cell(
    ui: &mut Ui,
    statistics: Option<&StatisticsResult>,
    value: impl Fn(&RandomStatistics) -> (f64, f64),
    factor: f64,
    unit: &str,
) {
    match statistics {
        Some(Ok(statistics)) => {
            let (rms, error) = value(statistics);
            ui.label(format!("{} {unit}", format_value(rms * factor)))
                .on_hover_text(format!(
                    "The stationary RMS over ISO 8608's band, by adaptive quadrature; \
                     its error estimate: {} {unit}",
                    format_value(error * factor)
                ));
        }
        Some(Err(unbounded)) => {
            ui.label("∞ (unbounded)")
                .on_hover_text(format!("{unbounded}: the RMS has no finite value"));
        }
        None => {
            ui.label("–");
        }
    }
}

/// The CSV of the runs: each run's `columns` (each suffixed `@run` when there are several,
/// see [`run_tag`]), one row per sample, empty cells where a run has fewer samples.
pub fn runs_csv(runs: &[Run<'_>], columns: impl Fn(&Analysis) -> Vec<Column>) -> String {
    let several = runs.len() > 1;
    let mut all: Vec<Column> = Vec::new();
    // The pinned run's columns first, as the status line lists the runs (the plots draw it
    // last, on top).
    let pinned_first = runs
        .iter()
        .filter(|run| run.ghost)
        .chain(runs.iter().filter(|run| !run.ghost));
    for run in pinned_first {
        let tag = run_tag(&run.name);
        all.extend(columns(run.analysis).into_iter().map(|column| {
            if several {
                column.of_run(&tag)
            } else {
                column
            }
        }));
    }
    Csv(&all).to_string()
}

/// A run's legend name as a column suffix: a swept value alone (`α = 0.3` → `0.3`,
/// `k2 = k4 = 15000 N/m` → `15000`), other names in lower case with hyphens for spaces
/// (`viscous equivalent` → `viscous-equivalent`, `pinned = α 0.5` → `pinned`); never a comma.
pub fn run_tag(name: &str) -> String {
    let hyphenated = |text: &str| {
        text.to_lowercase()
            .split_whitespace()
            .collect::<Vec<_>>()
            .join("-")
    };
    let swept = name.rsplit_once(" = ").and_then(|(_, value)| {
        let number = value.split_whitespace().next()?;
        number.parse::<f64>().is_ok().then(|| number.to_owned())
    });
    let tag = match swept {
        Some(number) => number,
        None => hyphenated(name.split(" = ").next().unwrap_or(name)),
    };
    tag.replace(',', ";")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn several_runs_suffix_their_columns_with_a_short_tag() {
        assert_eq!(run_tag("α = 0.3"), "0.3");
        assert_eq!(run_tag("k2 = k4 = 15000 N/m"), "15000");
        assert_eq!(run_tag("pinned"), "pinned");
        assert_eq!(run_tag("pinned = α 0.5"), "pinned");
        assert_eq!(run_tag("viscous equivalent"), "viscous-equivalent");
        let analysis = crate::analysis::recompute::Analyzer::new()
            .analyze(&crate::Params {
                t_end_s: 1.0,
                ..crate::Params::default()
            })
            .unwrap();
        let run = |name: &str, ghost| Run {
            name: name.to_owned(),
            analysis: &analysis,
            color: Color32::GRAY,
            ghost,
        };
        // In drawing order, the pinned run last; exported first.
        let csv = runs_csv(&[run("α = 0.3", false), run("pinned", true)], |analysis| {
            vec![
                crate::analysis::io::csv::time_column(&analysis.response.t_s),
                Column::new("zc", "m", analysis.response.t_s.clone()),
                Column::new("theta", "rad", analysis.response.t_s.clone()),
            ]
        });
        let header = csv.lines().next().unwrap();
        assert!(header.starts_with("t_s@pinned,zc_m@pinned,"), "{header}");
        assert!(header.contains(",t_s@0.3,zc_m@0.3,"), "{header}");
    }
}
