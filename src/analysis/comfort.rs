//! Ride comfort after the paper (eqs. 30–31): `a_v = sqrt(kx² (L θ'')² + kz² zc''²)`, without
//! frequency weighting, as a running RMS.
//!
//! The paper plots a "time-dependent" a_v and its maximum without naming the averaging; here
//! it is the running RMS over the preceding `window_s` seconds (1 s by default, the
//! integration time of ISO 2631-1's running RMS), over `[0, t]` while `t` is shorter than the
//! window.

use crate::analysis::response::Response;
use crate::model::half_car::{Derivative, Dof};
use crate::model::params::Params;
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
        RecordStart::AverageSoFar,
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
