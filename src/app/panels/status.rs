//! The status line: recompute time, the solver's error estimate, and warnings when a result is
//! not to be trusted. Every warning's wording and its kind sit beside the one function that
//! collects them, so that a reader sees all the page can say.
//!
//! Warnings carry a kind, so that a sweep's runs share one compact line per kind (expandable
//! to each run's full sentence) instead of one paragraph per run: four runs' paragraphs would
//! take the views' space. Alarms (the numbers may be wrong) are drawn in the warning colour;
//! notes (the numbers are right, but say something the model leaves out) in the normal one.

use crate::analysis::frequency::modes::mode_name;
use crate::analysis::recompute::{Analysis, NoteKind};
use crate::analysis::response::lift_off::{roughest_class_on_road, steady_road_scale_limit};
use crate::app::plot::helpers::format_value;
use crate::app::views::settle_time_s;
use crate::model::half_car::{HalfCar, Wheel};
use crate::RoadProfile;

/// Largest acceptable relative error estimate of the inverse Laplace transform.
pub const MAX_RELATIVE_ERROR: f64 = 1e-4;

/// Fewest samples per excitation period for curves and spectra worth reading.
pub const MIN_SAMPLES_PER_PERIOD: f64 = 10.0;

/// How many decay times of the slowest mode the window must hold for the transient to settle
/// (see [`settle_time_s`]: three time constants leave 5 % of the initial amplitude).
pub fn slowest_settle(analysis: &Analysis) -> Option<(f64, &'static str)> {
    analysis
        .modes
        .iter()
        .filter(|mode| !mode.is_undamped() && mode.zeta > 0.0 && mode.f_n_hz > 0.0)
        .map(|mode| {
            (
                settle_time_s(mode.zeta, mode.f_n_hz),
                mode_name(mode.dominant),
            )
        })
        .max_by(|a, b| a.0.total_cmp(&b.0))
}

/// The one-line summary: recompute time (and its parts) and the worst error estimate.
pub fn summary(analysis: &Analysis) -> String {
    let timings = analysis.timings;
    let total_ms = timings.response_ms + timings.spectra_ms + timings.frf_ms + timings.comfort_ms;
    format!(
        "recompute {:.1} ms (response {:.1}, spectra {:.1}, FRF and modes {:.1}, comfort {:.1}) · \
         error estimate {} (relative, worst channel) · {} samples · road: {}",
        total_ms,
        timings.response_ms,
        timings.spectra_ms,
        timings.frf_ms,
        timings.comfort_ms,
        format_value(analysis.response.worst_relative_error()),
        analysis.response.t_s.len(),
        road_description(&analysis.params)
    )
}

/// The road profile in a few words, with what its response depends on.
fn road_description(params: &crate::Params) -> String {
    use crate::RoadProfile;
    match params.road_profile {
        RoadProfile::Sine => format!("sinusoid, rear input {}", params.rear_input.label()),
        RoadProfile::Random => format!(
            "ISO 8608 class {}, seed {} (stationary realization)",
            params.road_class.key(),
            params.road_seed
        ),
        RoadProfile::Bump => format!(
            "{} of {} m over {} m",
            if params.bump_height_m < 0.0 {
                "pothole"
            } else {
                "bump"
            },
            format_value(params.bump_height_m.abs()),
            format_value(params.bump_length_m)
        ),
    }
}

/// What a warning is about: the warnings of one kind share one line across the runs.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum WarningKind {
    /// The inverse Laplace transform's error estimate is too large.
    ErrorEstimate,
    /// Too few samples per excitation period.
    CoarseSampling,
    /// The window is shorter than three time constants of the slowest mode.
    ShortWindow,
    /// The body still moves at the end of the bump's window.
    NotSettled,
    /// A tire's load would become negative (a note: the model is right, the road contact is
    /// what it leaves out).
    TireLiftOff,
    /// The random road's realization leaves out the top of the standard's band.
    RoadTruncated,
    /// The seat's vibration holds shocks that the RMS underrates.
    Shocks,
    /// The random road's exact statistics are infinite (an undamped mode in its band).
    Unbounded,
    /// The random road's realization cannot resolve a narrow resonance.
    CoarseRealization,
    /// A mode is undamped: its response never decays.
    Undamped,
}

impl WarningKind {
    /// Whether the numbers themselves may be wrong (drawn in the warning colour); otherwise it
    /// is a note on what the numbers mean.
    pub fn is_alarm(self) -> bool {
        matches!(
            self,
            Self::ErrorEstimate
                | Self::CoarseSampling
                | Self::ShortWindow
                | Self::NotSettled
                | Self::Unbounded
                | Self::Undamped
        )
    }

    /// The line's title.
    pub fn title(self) -> &'static str {
        match self {
            Self::ErrorEstimate => "Error estimate too large",
            Self::CoarseSampling => "Coarse sampling",
            Self::ShortWindow => "Transient not settled",
            Self::NotSettled => "Bump response not settled",
            Self::TireLiftOff => "Note, tire lift-off",
            Self::RoadTruncated => "Note, road band cut",
            Self::Shocks => "Note, shocks",
            Self::Unbounded => "Unbounded response",
            Self::CoarseRealization => "Note, realization too coarse",
            Self::Undamped => "Undamped mode",
        }
    }
}

/// A bound that a warning names, shown as a range over the runs of its line.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Bound {
    /// What precedes the value, e.g. `on the road up to A = `.
    pub prefix: &'static str,
    /// The value, already rounded as it is to be read.
    pub value: f64,
    /// What follows it, e.g. ` m`.
    pub unit: &'static str,
}

/// One reason why a result may not be trusted, or what it leaves out.
#[derive(Clone, Debug, PartialEq)]
pub struct Warning {
    /// What it is about.
    pub kind: WarningKind,
    /// A few words for the compact line (e.g. `front from 0.10 s`).
    pub brief: String,
    /// The full sentences.
    pub text: String,
    /// A bound to show as a range over the runs.
    pub bound: Option<Bound>,
}

/// Why the result may not be trustworthy, or what it leaves out: one warning per reason.
pub fn warnings(analysis: &Analysis) -> Vec<Warning> {
    let params = &analysis.params;
    let mut found = Vec::new();
    let error = analysis.response.worst_relative_error();
    if error > MAX_RELATIVE_ERROR {
        found.push(Warning {
            kind: WarningKind::ErrorEstimate,
            brief: format!(
                "{} > {}",
                format_value(error),
                format_value(MAX_RELATIVE_ERROR)
            ),
            text: format!(
                "The inverse Laplace transform's error estimate {} exceeds {}: curves may be \
                 inaccurate.",
                format_value(error),
                format_value(MAX_RELATIVE_ERROR)
            ),
            bound: None,
        });
    }
    let excitation_hz = params.excitation_hz();
    let samples_per_period = 1.0 / (params.dt_s * excitation_hz);
    if params.road_profile == RoadProfile::Sine && samples_per_period < MIN_SAMPLES_PER_PERIOD {
        found.push(Warning {
            kind: WarningKind::CoarseSampling,
            brief: format!("{} samples per period", format_value(samples_per_period)),
            text: format!(
                "Sampling is coarse: {} samples per excitation period (v/l = {} Hz); raise the \
                 sample rate to at least {} Hz.",
                format_value(samples_per_period),
                format_value(excitation_hz),
                format_value(MIN_SAMPLES_PER_PERIOD * excitation_hz)
            ),
            bound: None,
        });
    }
    if let Some((settle_s, name)) = slowest_settle(analysis) {
        // The random road's realization is stationary from the start: no transient.
        if params.road_profile != RoadProfile::Random && params.t_end_s < settle_s {
            found.push(Warning {
                kind: WarningKind::ShortWindow,
                brief: format!(
                    "t_end = {} s < {} s ({name})",
                    format_value(params.t_end_s),
                    format_value(settle_s)
                ),
                text: format!(
                    "The window t_end = {} s is shorter than three time constants of the \
                     slowest mode ({name}: {} s): the transient has not settled, so the spectra \
                     and the overall RMS still contain it.",
                    format_value(params.t_end_s),
                    format_value(settle_s)
                ),
                bound: None,
            });
        }
    }
    if analysis.tire_contact.lifts_off() {
        found.push(lift_off_warning(analysis));
    }
    for note in &analysis.notes {
        let kind = match note.kind {
            // Told by `lift_off_warning`, with the amplitude that avoids it.
            NoteKind::TireLiftOff => continue,
            NoteKind::RoadTruncated => WarningKind::RoadTruncated,
            NoteKind::NotSettled => WarningKind::NotSettled,
            NoteKind::Shocks => WarningKind::Shocks,
            NoteKind::Unbounded => WarningKind::Unbounded,
            NoteKind::CoarseRealization => WarningKind::CoarseRealization,
            NoteKind::Undamped => WarningKind::Undamped,
        };
        found.push(Warning {
            kind,
            brief: clause(&note.text),
            text: sentence(&note.text),
            bound: None,
        });
    }
    found
}

/// The note on a tire that would leave the road: what it means, when, and how smooth the road
/// would have to be to keep both tires on it.
fn lift_off_warning(analysis: &Analysis) -> Warning {
    let params = &analysis.params;
    let contact = &analysis.tire_contact;
    let wheel_name = |wheel: Wheel| match wheel {
        Wheel::Front => "front",
        Wheel::Rear => "rear",
    };
    let lifting: Vec<_> = contact
        .wheels
        .iter()
        .filter_map(|wheel| wheel.lift_off_t_s.map(|t_s| (wheel, t_s)))
        .collect();
    let mut brief = lifting
        .iter()
        .map(|(wheel, t_s)| format!("{} from {t_s:.2} s", wheel_name(wheel.wheel)))
        .collect::<Vec<_>>()
        .join(", ");
    let details = lifting
        .iter()
        .map(|(wheel, t_s)| {
            format!(
                "the {} tire's from t = {t_s:.2} s (lowest dynamic load {:.0} N against a \
                 static load of {:.0} N)",
                wheel_name(wheel.wheel),
                wheel.lowest_n,
                wheel.static_n
            )
        })
        .collect::<Vec<_>>()
        .join(", ");
    let mut text = format!(
        "Tire lift-off, a note on the model, not an error: the tire load would become negative, \
         {details}. A real tire would leave the road; this linear model keeps it on, so the \
         loads and motions after that instant are the model's, not the car's."
    );
    let limit = contact.road_scale_limit();
    let speed = format_value(params.speed_kmh);
    let mut start_up_only = false;
    let bound = match params.road_profile {
        RoadProfile::Sine => {
            text.push_str(" The paper's own case (A = 0.1 m at 70 km/h) does this too.");
            let amplitude_m = floor_significant(limit * params.amplitude_m, 2);
            text.push_str(&format!(
                " Both tires stay on the road up to A = {} m at {speed} km/h ({} tire closest)",
                format_value(amplitude_m),
                wheel_name(contact.closest().wheel)
            ));
            let steady = steady_road_scale_limit(&HalfCar::new(params), params);
            let steady_m = format_value(floor_significant(steady * params.amplitude_m, 2));
            if !steady.is_finite() {
                text.push('.');
            } else if steady > 1.0 {
                // The steady oscillation alone would keep both tires on: the lift-off comes
                // from starting at rest, which the zero initial conditions impose.
                start_up_only = true;
                text.push_str(&format!(
                    "; the lift-off is the start-up transient's: once it has died out, both \
                     stay on up to A = {steady_m} m."
                ));
            } else {
                text.push_str(&format!(
                    "; once the start-up transient has died out, up to A = {steady_m} m."
                ));
            }
            Some(Bound {
                prefix: "on the road up to A = ",
                value: amplitude_m,
                unit: " m",
            })
        }
        RoadProfile::Bump => {
            // The bump's response is proportional to its height (its length and the speed
            // fixed), a pothole's to its depth.
            let (what, symbol) = if params.bump_height_m < 0.0 {
                ("potholes", "depth")
            } else {
                ("bumps", "height")
            };
            let height_m = floor_significant(limit * params.bump_height_m.abs(), 2);
            text.push_str(&format!(
                " Both tires stay on the road over {what} of this length up to a {symbol} of {} m \
                 at {speed} km/h.",
                format_value(height_m)
            ));
            Some(Bound {
                prefix: "on the road up to h = ",
                value: height_m,
                unit: " m",
            })
        }
        RoadProfile::Random => {
            // The realization's heights scale with the class's RMS, which doubles from class
            // to class: the limit is a class, and only for this seed (another realization
            // meets its worst instant elsewhere), so the line names the class and no range.
            let factor = floor_significant(limit, 2);
            let class = match roughest_class_on_road(params.road_class, limit) {
                Some(class) => format!("class {} or smoother keeps them on", class.key()),
                None => "even class A lifts a tire".to_owned(),
            };
            text.push_str(&format!(
                " With this seed both tires stay on the road up to {} times these road heights \
                 at {speed} km/h: {class}.",
                format_value(factor)
            ));
            None
        }
    };
    if start_up_only {
        brief.push_str(", start-up only");
    }
    Warning {
        kind: WarningKind::TireLiftOff,
        brief,
        text,
        bound,
    }
}

/// `value` rounded down to `digits` significant digits: a bound read off the status line must
/// hold as read (rounded up, an amplitude "that keeps the tires on the road" would lift one).
fn floor_significant(value: f64, digits: i32) -> f64 {
    if value <= 0.0 || !value.is_finite() {
        return value;
    }
    let scale = 10f64.powi(digits - 1 - value.log10().floor() as i32);
    // A little slack so that a value already at the rounded figure (0.038 computed as
    // 0.0379999…) stays there.
    (value * scale * (1.0 + 1e-12)).floor() / scale
}

/// A note as a sentence: capitalized, with a full stop.
fn sentence(note: &str) -> String {
    let mut sentence = note.to_owned();
    if let Some(first) = sentence.get(..1) {
        sentence.replace_range(..1, &first.to_uppercase());
    }
    format!("{sentence}.")
}

/// A note's first clause (up to its first colon or semicolon), for the compact line.
fn clause(note: &str) -> String {
    note.split([':', ';'])
        .next()
        .unwrap_or(note)
        .trim()
        .to_owned()
}

/// One kind of warning across the runs: one compact line.
#[derive(Clone, Debug, PartialEq)]
pub struct WarningGroup {
    /// What the warnings are about.
    pub kind: WarningKind,
    /// The runs' names and warnings, in run order.
    pub runs: Vec<(String, Warning)>,
}

impl WarningGroup {
    /// The compact line: the kind, how many runs, the first run's brief and, if the warnings
    /// name a bound, its range over the runs. `named` says whether runs have names (a sweep).
    pub fn headline(&self, named: bool) -> String {
        let Some((first_name, first)) = self.runs.first() else {
            return self.kind.title().to_owned();
        };
        let count = self.runs.len();
        let mut line = self.kind.title().to_owned();
        if named {
            line.push_str(&format!(
                " in {count} run{}",
                if count == 1 { "" } else { "s" }
            ));
        }
        line.push_str(": ");
        line.push_str(&first.brief);
        if named {
            line.push_str(&format!(" ({first_name})"));
        }
        if count > 1 {
            line.push_str(" …");
        }
        let bounds: Vec<Bound> = self.runs.iter().filter_map(|(_, w)| w.bound).collect();
        if let Some(bound) = bounds.first() {
            let (low, high) = bounds
                .iter()
                .fold((f64::INFINITY, f64::NEG_INFINITY), |r, b| {
                    (r.0.min(b.value), r.1.max(b.value))
                });
            let value = if high > low {
                format!("{}–{}", format_value(low), format_value(high))
            } else {
                format_value(low)
            };
            line.push_str(&format!("; {}{value}{}", bound.prefix, bound.unit));
        }
        line
    }
}

/// The runs' warnings grouped by kind: alarms first, then notes, each kind once, its runs in
/// the given order.
pub fn group(runs: &[(String, Vec<Warning>)]) -> Vec<WarningGroup> {
    let mut groups: Vec<WarningGroup> = Vec::new();
    for (name, warnings) in runs {
        for warning in warnings {
            match groups.iter_mut().find(|group| group.kind == warning.kind) {
                Some(group) => group.runs.push((name.clone(), warning.clone())),
                None => groups.push(WarningGroup {
                    kind: warning.kind,
                    runs: vec![(name.clone(), warning.clone())],
                }),
            }
        }
    }
    groups.sort_by_key(|group| (!group.kind.is_alarm(), group.kind));
    groups
}

/// One compact line that a click expands to its details (one per line), collapsed at first.
/// `color` is `None` for the normal text colour.
pub fn expandable_line(
    ui: &mut egui::Ui,
    id: egui::Id,
    headline: &str,
    color: Option<egui::Color32>,
    details: &[String],
) {
    let mut state =
        egui::collapsing_header::CollapsingState::load_with_default_open(ui.ctx(), id, false);
    let text = |text: &str| {
        let text = egui::RichText::new(text);
        match color {
            Some(color) => text.color(color),
            None => text,
        }
    };
    let header = ui.horizontal(|ui| {
        state.show_toggle_button(ui, egui::collapsing_header::paint_default_icon);
        // One line however long (the whole line on hover): the details hold the rest.
        ui.add(
            egui::Label::new(text(headline))
                .truncate()
                .sense(egui::Sense::click()),
        )
    });
    if header.inner.clicked() {
        state.toggle(ui);
    }
    state.show_body_indented(&header.response, ui, |ui| {
        for detail in details {
            ui.label(text(detail));
        }
    });
}

#[cfg(test)]
mod tests;
