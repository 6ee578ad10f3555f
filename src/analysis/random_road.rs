//! The half car on an ISO 8608 random road: the exact stationary statistics in the frequency
//! domain, and a seeded time-domain realization for the time views.
//!
//! The road under the front wheel is `h(vt)`, under the rear one `h(vt − (a+b))`, the same
//! profile `τ = (a+b)/v` later. An output with transfer `T_front(f) + T_rear(f) e^{−i2πfτ}`
//! per unit road height has the variance `σ² = ∫ |T(v n)|² Gd(n) dn` over the band (the
//! temporal PSD is `Gd(f/v)/v`). The realization superposes each harmonic's steady response:
//! it is stationary from `t = 0` (no start-up transient) and its mean square tends to `σ²`.

use crate::analysis::outputs::{Derived, HarmonicResponse};
use crate::analysis::response::Response;
use crate::model::half_car::{Derivative, Dof, HalfCar};
use crate::model::iso2631_weighting::WeightedChannel;
use crate::model::iso8608::{displacement_psd_m3, RandomRoad, BAND_CYCLES_PER_M};
use crate::model::params::ValidParams;
use num_complex::Complex64;
use std::f64::consts::TAU;

/// Nodes of the Simpson rule in `ln n` over the band: the response peaks are resolved so that
/// eight times more nodes change no RMS value by more than 1e−6 (tested).
const QUADRATURE_NODES: usize = 1001;

/// Exact RMS values of every output on the random road (the standard's whole band).
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct RandomStatistics {
    /// `dof[dof][derivative]`, SI units.
    pub dof: [[f64; 3]; 4],
    /// The ISO-weighted accelerations, in `WeightedChannel::ALL` order.
    pub weighted: [f64; 3],
    /// The derived outputs, in `Derived::ALL` order.
    pub derived: [f64; 4],
    /// The paper's unweighted `a_v = sqrt(kx² L² σ²(θ'') + kz² σ²(zc''))`, m/s².
    pub paper_av_mps2: f64,
    /// ISO 2631 overall total `sqrt(kx² a_wx² + kz² a_wz²)`, m/s².
    pub iso_total_mps2: f64,
    /// RMS road height over the band, m.
    pub road_rms_m: f64,
}

/// The exact stationary statistics of checked `params` on its random road class, integrated
/// with `nodes` Simpson nodes (odd) in `ln n`.
pub fn random_statistics_with(params: &ValidParams, nodes: usize) -> RandomStatistics {
    let car = HalfCar::new(params);
    let v = params.speed_mps();
    let (low, high) = BAND_CYCLES_PER_M;
    let nodes = nodes.max(3) | 1;
    let step = (high / low).ln() / (nodes - 1) as f64;
    let mut dof = [[0.0; 3]; 4];
    let mut weighted = [0.0; 3];
    let mut derived = [0.0; 4];
    let mut road = 0.0;
    for k in 0..nodes {
        let n = low * (step * k as f64).exp();
        let simpson = if k == 0 || k == nodes - 1 {
            1.0
        } else if k % 2 == 1 {
            4.0
        } else {
            2.0
        };
        // ∫ g(n) dn = ∫ g(n) n d(ln n).
        let weight = simpson * step / 3.0 * n * displacement_psd_m3(params.road_class, n);
        let response = HarmonicResponse::at(&car, params, v * n);
        for (total, g) in dof.iter_mut().flatten().zip(response.dof.iter().flatten()) {
            *total += weight * g.norm_sqr();
        }
        for (total, g) in weighted.iter_mut().zip(&response.weighted) {
            *total += weight * g.norm_sqr();
        }
        for (total, g) in derived.iter_mut().zip(&response.derived) {
            *total += weight * g.norm_sqr();
        }
        road += weight;
    }
    let root = |x: &mut f64| *x = x.sqrt();
    dof.iter_mut().flatten().for_each(root);
    weighted.iter_mut().for_each(root);
    derived.iter_mut().for_each(root);
    let paper_av = ((params.comfort_kx * params.comfort_length_m * dof[1][2]).powi(2)
        + (params.comfort_kz * dof[0][2]).powi(2))
    .sqrt();
    let iso_total = ((params.comfort_kx * weighted[1]).powi(2)
        + (params.comfort_kz * weighted[0]).powi(2))
    .sqrt();
    RandomStatistics {
        dof,
        weighted,
        derived,
        paper_av_mps2: paper_av,
        iso_total_mps2: iso_total,
        road_rms_m: road.sqrt(),
    }
}

/// [`random_statistics_with`] with the default quadrature.
pub fn random_statistics(params: &ValidParams) -> RandomStatistics {
    random_statistics_with(params, QUADRATURE_NODES)
}

/// The time response to the realization `road` of checked `params`' random road: each
/// harmonic's steady response, summed at the sample times. The weighted accelerations are
/// filled too; the error estimates are zero (there is no inversion).
pub fn realization_response(params: &ValidParams, road: &RandomRoad) -> Response {
    let car = HalfCar::new(params);
    let v = params.speed_mps();
    let len = params.sample_count();
    let t_s: Vec<f64> = (0..len).map(|k| k as f64 * params.dt_s).collect();
    let mut values: [[Vec<f64>; 3]; 4] = Default::default();
    for channel in values.iter_mut().flatten() {
        *channel = vec![0.0; len];
    }
    let mut weighted: [Vec<f64>; 3] = Default::default();
    for channel in &mut weighted {
        *channel = vec![0.0; len];
    }
    let mut road_front_m = vec![0.0; len];
    let mut road_rear_m = vec![0.0; len];
    let rear_delay = params.rear_delay_s();
    // Each harmonic's cos and sin at the sample times, formed once and shared by every
    // channel: then each channel costs two multiply-adds per sample and harmonic.
    let (mut cos, mut sin) = (vec![0.0; len], vec![0.0; len]);
    for harmonic in &road.harmonics {
        let f_hz = v * harmonic.n_cycles_per_m;
        let omega = TAU * f_hz;
        let response = HarmonicResponse::at(&car, params, f_hz);
        // e^{i(ωt + φ)} by rotation, one complex multiply per sample instead of a sin and a
        // cos, renormalized every 1024 samples so that rounding cannot build up.
        let rotation = Complex64::from_polar(1.0, omega * params.dt_s);
        let mut phasor = Complex64::new(1.0, 0.0);
        for k in 0..len {
            if k % 1024 == 0 {
                phasor = Complex64::from_polar(1.0, omega * t_s[k] + harmonic.phase_rad);
            }
            cos[k] = phasor.re;
            sin[k] = phasor.im;
            phasor *= rotation;
        }
        let gains = response
            .dof
            .iter()
            .flatten()
            .chain(&response.weighted)
            .map(|g| g * harmonic.amplitude_m);
        let channels = values.iter_mut().flatten().chain(weighted.iter_mut());
        // Re[g e^{iθ}] = g.re cos θ − g.im sin θ.
        for (channel, gain) in channels.zip(gains) {
            for ((out, c), s) in channel.iter_mut().zip(&cos).zip(&sin) {
                *out += gain.re * c - gain.im * s;
            }
        }
        let rear = Complex64::from_polar(harmonic.amplitude_m, -omega * rear_delay);
        for (k, (c, s)) in cos.iter().zip(&sin).enumerate() {
            road_front_m[k] += harmonic.amplitude_m * c;
            road_rear_m[k] += rear.re * c - rear.im * s;
        }
    }
    Response {
        t_s,
        values,
        road_front_m,
        road_rear_m,
        error_estimate: [[0.0; 3]; 4],
        weighted,
        weighted_error_estimate: [0.0; 3],
        unbounded_at_zero: Vec::new(),
        grid: None,
    }
}

/// Labels of the statistics' rows, for tables and CSV: `(key, label, unit, value)`.
pub fn statistics_rows(stats: &RandomStatistics) -> Vec<(String, String, &'static str, f64)> {
    let mut rows = Vec::new();
    for dof in Dof::ALL {
        for derivative in Derivative::ALL {
            rows.push((
                format!("{}{}", dof.key(), derivative.suffix()),
                format!(
                    "{} {}",
                    dof.label(),
                    ["", "velocity", "acceleration"][derivative as usize]
                ),
                derivative.unit(dof),
                stats.dof[dof as usize][derivative as usize],
            ));
        }
    }
    for (channel, value) in WeightedChannel::ALL.into_iter().zip(stats.weighted) {
        rows.push((
            channel.key().into(),
            channel.label().into(),
            channel.unit(),
            value,
        ));
    }
    for (output, value) in Derived::ALL.into_iter().zip(stats.derived) {
        rows.push((
            output.key().into(),
            output.label().into(),
            output.unit(),
            value,
        ));
    }
    rows.push((
        "av_paper".into(),
        "paper's a_v (unweighted)".into(),
        "m/s²",
        stats.paper_av_mps2,
    ));
    rows.push((
        "av_iso".into(),
        "ISO 2631 total a_v".into(),
        "m/s²",
        stats.iso_total_mps2,
    ));
    rows
}
