//! Ride comfort after the paper (eqs. 30–31): `a_v = sqrt(kx² (L θ'')² + kz² zc''²)`, without
//! frequency weighting, as a running RMS.
//!
//! The paper plots a "time-dependent" a_v and its maximum without naming the averaging; here
//! it is the running RMS over the preceding `window_s` seconds (1 s by default, the
//! integration time of ISO 2631-1's running RMS). While `t` is shorter than the window it
//! depends on where the record starts ([`start_of_record`]): on the sinusoid and the bump
//! the car starts at rest, so the mean is over `[0, t]` (the paper's figures and the
//! reproduced maxima); on the random road the record is a window into a stationary ride, and
//! a mean over a few samples would be an artefact (the largest value of the record, at the
//! first sample), so the signal counts as zero before `t = 0` and the mean is over the whole
//! window, as ISO 2631-1's running RMS does.

pub mod iso2631;
pub mod random_road;

use crate::analysis::response::Response;
use crate::model::half_car::{Derivative, Dof};
use crate::model::params::{Params, RoadProfile};
use crate::numerics::signal::{cumulative_integral, running_rms_of, RecordStart};

/// The running RMS window, s.
pub const DEFAULT_WINDOW_S: f64 = 1.0;

/// The paper's comfort measure over one response.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Comfort {
    /// Running a_v at every sample, m/s².
    pub running_av_mps2: Vec<f64>,
    /// The maximum of the running a_v, m/s².
    pub max_av_mps2: f64,
    /// Time of that maximum, s.
    pub max_at_s: f64,
    /// The RMS of the combined acceleration over `interval_s`, m/s².
    pub overall_rms_mps2: f64,
    /// The interval of the overall RMS, s.
    pub interval_s: (f64, f64),
    /// The running window, s.
    pub window_s: f64,
}

/// The combined acceleration squared, `kx² (L θ'')² + kz² zc''²`, at every sample.
pub fn combined_acceleration_squared(response: &Response, params: &Params) -> Vec<f64> {
    let pitch = response.series(Dof::Pitch, Derivative::Acceleration);
    let bounce = response.series(Dof::Bounce, Derivative::Acceleration);
    let kx_l = params.comfort_kx * params.comfort_length_m;
    pitch
        .iter()
        .zip(bounce)
        .map(|(&p, &z)| (kx_l * p).powi(2) + (params.comfort_kz * z).powi(2))
        .collect()
}

/// What the running a_v is while the window is not yet filled: the mean so far for a record
/// that starts at rest (sinusoid, bump), zero before the record on the random road.
pub fn start_of_record(road: RoadProfile) -> RecordStart {
    match road {
        RoadProfile::Random => RecordStart::ZeroBefore,
        RoadProfile::Sine | RoadProfile::Bump => RecordStart::AverageSoFar,
    }
}

/// a_v of `response`: running RMS over `window_s`, its maximum, and the overall RMS over
/// `interval_s` (clamped to the record; trapezoidal integration throughout).
pub fn comfort(
    response: &Response,
    params: &Params,
    window_s: f64,
    interval_s: (f64, f64),
) -> Comfort {
    let squared = combined_acceleration_squared(response, params);
    let dt = params.dt_s;
    let cumulative = cumulative_integral(&squared, dt);
    let running: Vec<f64> = running_rms_of(
        &cumulative,
        &squared,
        dt,
        window_s,
        start_of_record(params.road_profile),
    )
    .collect();
    let (max_index, max_av) =
        running.iter().enumerate().fold(
            (0, 0.0_f64),
            |best, (k, &v)| if v > best.1 { (k, v) } else { best },
        );
    let last = squared.len().saturating_sub(1);
    let from = ((interval_s.0.max(0.0) / dt).round() as usize).min(last);
    let to = ((interval_s.1 / dt).round() as usize).clamp(from, last);
    let overall = if to > from {
        ((cumulative[to] - cumulative[from]) / ((to - from) as f64 * dt)).sqrt()
    } else {
        squared.get(from).copied().unwrap_or(0.0).sqrt()
    };
    Comfort {
        running_av_mps2: running,
        max_av_mps2: max_av,
        max_at_s: max_index as f64 * dt,
        overall_rms_mps2: overall,
        interval_s: (from as f64 * dt, to as f64 * dt),
        window_s,
    }
}
