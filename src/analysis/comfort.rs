//! Ride comfort after the paper (eqs. 30–31): `a_v = sqrt(kx² (L θ'')² + kz² zc''²)`, without
//! frequency weighting, as a running RMS.
//!
//! The paper plots a "time-dependent" a_v and its maximum without naming the averaging; here
//! it is the running RMS over the preceding `window_s` seconds (1 s by default, the
//! integration time of ISO 2631-1's running RMS), over `[0, t]` while `t` is shorter than the
//! window.

use crate::analysis::response::{Derivative, Response};
use crate::model::half_car::Dof;
use crate::model::params::Params;

/// The running RMS window, s.
pub const DEFAULT_WINDOW_S: f64 = 1.0;

/// The paper's comfort measure over one response.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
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
    let running = running_rms(&squared, dt, window_s, RecordStart::AverageSoFar);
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

/// The cumulative trapezoidal integral of `values` sampled every `dt`, starting at 0.
fn cumulative_integral(values: &[f64], dt: f64) -> Vec<f64> {
    let mut cumulative = Vec::with_capacity(values.len());
    let mut total = 0.0;
    for (k, value) in values.iter().enumerate() {
        if k > 0 {
            total += 0.5 * (values[k - 1] + value) * dt;
        }
        cumulative.push(total);
    }
    cumulative
}

/// How a running RMS treats its first `window` seconds, where the window reaches back before
/// the record.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum RecordStart {
    /// The mean over `[0, t]` (the paper's time-dependent a_v, as read here).
    AverageSoFar,
    /// The signal is zero before `t = 0` and the mean is over the whole window (ISO 2631-1
    /// eq. 2 taken literally: a running RMS never exceeds the largest one of a stationary
    /// signal).
    ZeroBefore,
}

/// The running RMS of a signal given by its squares, sampled every `dt`: at each sample, the
/// root of the mean square over the preceding `window_s` (ISO 2631-1's running RMS with
/// linear integration, eq. 2); `start` says what it is while `t` is shorter than the window.
pub fn running_rms(squared: &[f64], dt: f64, window_s: f64, start: RecordStart) -> Vec<f64> {
    let cumulative = cumulative_integral(squared, dt);
    let window_steps = ((window_s / dt).round() as usize).max(1);
    (0..squared.len())
        .map(|k| {
            let first = k.saturating_sub(window_steps);
            let span = match start {
                RecordStart::AverageSoFar => (k - first) as f64 * dt,
                RecordStart::ZeroBefore => window_steps as f64 * dt,
            };
            match (k > first, start) {
                (true, _) => ((cumulative[k] - cumulative[first]) / span).max(0.0).sqrt(),
                // At t = 0 the mean so far is the value itself; over a whole window, nothing.
                (false, RecordStart::AverageSoFar) => squared[k].sqrt(),
                (false, RecordStart::ZeroBefore) => 0.0,
            }
        })
        .collect()
}
