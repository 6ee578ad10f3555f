//! The status line: recompute time, the solver's error estimate, and warnings when a result is
//! not to be trusted.

use super::plot_util::format_value;
use super::views::settle_time_s;
use crate::analysis::modes::mode_name;
use crate::analysis::recompute::Analysis;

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
        .filter(|mode| mode.zeta > 0.0 && mode.f_n_hz > 0.0)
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

/// Why the result may not be trustworthy, one sentence per reason.
pub fn warnings(analysis: &Analysis) -> Vec<String> {
    let params = &analysis.params;
    let mut found = Vec::new();
    let error = analysis.response.worst_relative_error();
    if error > MAX_RELATIVE_ERROR {
        found.push(format!(
            "The inverse Laplace transform's error estimate {} exceeds {}: curves may be inaccurate.",
            format_value(error),
            format_value(MAX_RELATIVE_ERROR)
        ));
    }
    let excitation_hz = params.excitation_hz();
    let samples_per_period = 1.0 / (params.dt_s * excitation_hz);
    if params.road_profile == crate::RoadProfile::Sine
        && samples_per_period < MIN_SAMPLES_PER_PERIOD
    {
        found.push(format!(
            "Sampling is coarse: {} samples per excitation period (v/l = {} Hz); raise the sample \
             rate to at least {} Hz.",
            format_value(samples_per_period),
            format_value(excitation_hz),
            format_value(MIN_SAMPLES_PER_PERIOD * excitation_hz)
        ));
    }
    if let Some((settle_s, name)) = slowest_settle(analysis) {
        // The random road's realization is stationary from the start: no transient.
        if params.road_profile != crate::RoadProfile::Random && params.t_end_s < settle_s {
            found.push(format!(
                "The window t_end = {} s is shorter than three time constants of the slowest mode \
                 ({name}: {} s): the transient has not settled, so the spectra and the overall RMS \
                 still contain it.",
                format_value(params.t_end_s),
                format_value(settle_s)
            ));
        }
    }
    found.extend(analysis.notes.iter().map(|note| {
        let mut sentence = note.clone();
        if let Some(first) = sentence.get(..1) {
            sentence.replace_range(..1, &first.to_uppercase());
        }
        format!("{sentence}.")
    }));
    found
}
