//! The half car on an ISO 8608 random road: the exact stationary statistics in the frequency
//! domain, and a seeded time-domain realization for the time views.
//!
//! The road under the front wheel is `h(vt)`, under the rear one `h(vt − (a+b))`, the same
//! profile `τ = (a+b)/v` later. An output with transfer `T_front(f) + T_rear(f) e^{−i2πfτ}`
//! per unit road height has the variance `σ² = ∫ |T(v n)|² Gd(n) dn` over the band (the
//! temporal PSD is `Gd(f/v)/v`). The realization superposes each harmonic's steady response:
//! it is stationary from `t = 0` (no start-up transient) and its mean square tends to `σ²`.

use crate::analysis::damping::approximation::RationalCar;
use crate::analysis::frequency::harmonic::HarmonicResponse;
use crate::analysis::frequency::modes::{car_modes, mode_name, Mode};
use crate::analysis::response::derived::Derived;
use crate::analysis::response::Response;
use crate::model::half_car::{Derivative, Dof, FractionalPowers, HalfCar};
use crate::model::iso2631_weighting::{WeightedChannel, Weighting};
use crate::model::iso8608::{displacement_psd_m3, RandomRoad, BAND_CYCLES_PER_M};
use crate::model::params::{InRangeParams, Params, ValidParams};
use crate::numerics::quadrature::{integrate, Tolerance};
use num_complex::Complex64;
use std::f64::consts::TAU;

/// The relative tolerance on every output's mean square: the quadrature refines until each
/// one's error estimate is below this share of its value, so that every RMS is within 1e−9
/// of its value by the estimate (the true errors, checked against an independent
/// integration, are about 1e−13).
pub const RELATIVE_TOLERANCE: f64 = 2e-9;

/// A mode that is undamped ([`UNDAMPED_ZETA`]) with its frequency in the road's band makes the
/// statistics unbounded.
pub use crate::analysis::frequency::modes::UNDAMPED_ZETA;

/// The most integrand evaluations of one set of statistics (the paper's car takes about a
/// thousand, a mode of ζ = 1e−6 a few thousand).
const MAX_EVALUATIONS: usize = 200_000;

/// The weighting factor of a channel that is left unweighted.
const ONE: Complex64 = Complex64::new(1.0, 0.0);

/// The number of outputs integrated: 12 of the degrees of freedom, 3 weighted, 4 derived and
/// the road itself.
const OUTPUTS: usize = 20;

/// Exact RMS values of every output on the random road (the standard's whole band), with
/// the quadrature's error estimate of each.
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
    /// An estimate of each RMS value's absolute error, in the same layout and units.
    pub error_estimate: RmsErrorEstimate,
    /// How many frequencies the quadrature evaluated the car at.
    pub evaluations: usize,
}

/// The error estimates of [`RandomStatistics`]' RMS values, field by field.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct RmsErrorEstimate {
    /// Of `dof[dof][derivative]`.
    pub dof: [[f64; 3]; 4],
    /// Of `weighted`.
    pub weighted: [f64; 3],
    /// Of `derived`.
    pub derived: [f64; 4],
    /// Of `paper_av_mps2`.
    pub paper_av_mps2: f64,
    /// Of `iso_total_mps2`.
    pub iso_total_mps2: f64,
    /// Of `road_rms_m`.
    pub road_rms_m: f64,
}

/// Why a car's random-road statistics are infinite: a mode in the road's band has no
/// damping, so its resonance is a pole on the imaginary axis and the mean square diverges.
#[derive(Clone, Debug, PartialEq, thiserror::Error, serde::Serialize, serde::Deserialize)]
#[error("unbounded: the {mode} mode at {f_hz:.2} Hz is undamped{}", rounding_note(*.zeta))]
pub struct Unbounded {
    /// The mode's usual name (`front wheel-hop`).
    pub mode: String,
    /// Its frequency, Hz.
    pub f_hz: f64,
    /// Its damping ratio (below [`UNDAMPED_ZETA`] in size).
    pub zeta: f64,
}

/// What [`Unbounded`]'s message adds when the damping is not zero to the root finder's
/// precision (its roots converge to 1e−13 relative, so a smaller ζ is a zero).
fn rounding_note(zeta: f64) -> String {
    if zeta.abs() < 1e-13 {
        String::new()
    } else {
        format!(
            " to within rounding (ζ = {:.1e}, below {UNDAMPED_ZETA:.0e})",
            zeta.abs()
        )
    }
}

/// The random-road statistics of one car: its RMS values, or why they are infinite.
pub type StatisticsResult = Result<RandomStatistics, Unbounded>;

/// The exact stationary statistics of checked `params` on its random road class.
///
/// # Errors
/// [`Unbounded`] when a mode in the road's band is undamped.
pub fn random_statistics(params: &ValidParams) -> StatisticsResult {
    statistics_with(&params.in_range(), None)
}

/// [`random_statistics`] for parameters already within their ranges (a map's pixel).
///
/// # Errors
/// As [`random_statistics`].
pub fn in_range_statistics(params: &InRangeParams) -> StatisticsResult {
    statistics_with(params, None)
}

/// [`random_statistics`] of the car with Oustaloup filters in place of `s^α` and `s^β`. The
/// quadrature's break points are the fractional car's resonances, which the filters' car
/// shares to within their ripple; the adaptive refinement resolves the difference.
///
/// # Errors
/// As [`random_statistics`].
pub fn approximated_statistics(car: &RationalCar) -> StatisticsResult {
    statistics_with(&car.params().in_range(), Some(car))
}

/// The variance `σ² = ∫ |T(v n)|² Gd(n) dn` of every output, as `∫ |T|² n Gd(n) d(ln n)` by
/// adaptive Gauss–Kronrod quadrature ([`crate::numerics::quadrature`]) with break points at
/// each resonance and ladders of panels around it scaled by its half-power width, and at the
/// wheelbase filter's half periods; `s^α`, `s^β` from `approximation` when it is given.
fn statistics_with(
    params: &InRangeParams,
    approximation: Option<&RationalCar>,
) -> StatisticsResult {
    let params: &Params = params;
    let fractional_car = HalfCar::new(params);
    let modes = car_modes(&fractional_car);
    let v = params.speed_mps();
    let (low, high) = BAND_CYCLES_PER_M;
    let in_band = |f_hz: f64| (v * low..=v * high).contains(&f_hz);
    if let Some(mode) = modes
        .iter()
        .filter(|mode| in_band(mode.f_d_hz) && mode.is_undamped())
        .min_by(|x, y| x.f_d_hz.total_cmp(&y.f_d_hz))
    {
        return Err(Unbounded {
            mode: mode_name(mode.dominant).replace("wheel hop", "wheel-hop"),
            f_hz: mode.f_d_hz,
            zeta: mode.zeta,
        });
    }
    let breaks = break_points(params, &modes);
    let car = match approximation {
        Some(filters) => filters.car(),
        None => &fractional_car,
    };
    let tau = params.rear_delay_s();
    let axis_powers = ImaginaryAxisPowers::new(params.alpha, params.beta);
    let ln_angular = (TAU * v).ln();
    let integrand = |x: f64, out: &mut [f64]| {
        let n = x.exp();
        let omega = TAU * v * n;
        let s = Complex64::new(0.0, omega);
        let powers = match approximation {
            Some(filters) => filters.powers(s),
            None => axis_powers.at(x + ln_angular),
        };
        let h = car.transfer_with(s, &powers);
        let delay = Complex64::from_polar(1.0, -omega * tau);
        // The weighted channels unweighted, times the weightings' squared gains.
        let response = HarmonicResponse::combine(params, s, &powers, &h, [ONE; 3], delay);
        let gains = Weighting::all_squared_gains(omega);
        // ∫ g(n) dn = ∫ g(n) n d(ln n).
        let weight = n * displacement_psd_m3(params.road_class, n);
        let squares = response
            .dof
            .iter()
            .flatten()
            .map(|g| weight * g.norm_sqr())
            .chain(
                response
                    .weighted
                    .iter()
                    .zip(gains)
                    .map(|(g, gain)| weight * gain * g.norm_sqr()),
            )
            .chain(response.derived.iter().map(|g| weight * g.norm_sqr()))
            .chain(std::iter::once(weight));
        for (slot, value) in out.iter_mut().zip(squares) {
            *slot = value;
        }
    };
    let integral = integrate(
        integrand,
        OUTPUTS,
        &breaks,
        Tolerance {
            relative: RELATIVE_TOLERANCE,
            max_evaluations: MAX_EVALUATIONS,
        },
    );
    // The transfer near a resonance of damping ζ is formed to about ε/ζ relative; that
    // rounding is below the quadrature's estimate unless ζ is tiny, and is added to it.
    let least_zeta = modes
        .iter()
        .filter(|mode| in_band(mode.f_d_hz))
        .map(|mode| mode.zeta.abs())
        .fold(1.0, f64::min);
    let rounding = 64.0 * f64::EPSILON / least_zeta;
    let rms: Vec<f64> = integral.value.iter().map(|x| x.max(0.0).sqrt()).collect();
    // σ² ± δ gives σ ± δ/(2σ).
    let rms_error: Vec<f64> = integral
        .value
        .iter()
        .zip(&integral.error)
        .zip(&rms)
        .map(|((variance, error), sigma)| {
            if *sigma > 0.0 {
                (error + rounding * variance) / (2.0 * sigma)
            } else {
                error.sqrt()
            }
        })
        .collect();
    let dof = |values: &[f64]| std::array::from_fn(|d| std::array::from_fn(|k| values[3 * d + k]));
    let weighted = |values: &[f64]| std::array::from_fn(|k| values[12 + k]);
    let derived = |values: &[f64]| std::array::from_fn(|k| values[15 + k]);
    let (kx, kz, length) = (
        params.comfort_kx,
        params.comfort_kz,
        params.comfort_length_m,
    );
    let pitch = 3 + Derivative::Acceleration as usize;
    let bounce = Derivative::Acceleration as usize;
    let paper_av = (kx * length * rms[pitch]).hypot(kz * rms[bounce]);
    let iso_total = (kx * rms[13]).hypot(kz * rms[12]);
    // The error of a root of a sum of squares: the gradient's norm times each term's error.
    let combined_error = |terms: [(f64, f64, f64); 2], total: f64| {
        if total > 0.0 {
            terms
                .iter()
                .map(|(factor, value, error)| factor * factor * value * error)
                .sum::<f64>()
                / total
        } else {
            0.0
        }
    };
    Ok(RandomStatistics {
        dof: dof(&rms),
        weighted: weighted(&rms),
        derived: derived(&rms),
        paper_av_mps2: paper_av,
        iso_total_mps2: iso_total,
        road_rms_m: rms[19],
        error_estimate: RmsErrorEstimate {
            dof: dof(&rms_error),
            weighted: weighted(&rms_error),
            derived: derived(&rms_error),
            paper_av_mps2: combined_error(
                [
                    (kx * length, rms[pitch], rms_error[pitch]),
                    (kz, rms[bounce], rms_error[bounce]),
                ],
                paper_av,
            ),
            iso_total_mps2: combined_error(
                [(kx, rms[13], rms_error[13]), (kz, rms[12], rms_error[12])],
                iso_total,
            ),
            road_rms_m: rms_error[19],
        },
        evaluations: integral.evaluations,
    })
}

/// `s^α` and `s^β` on the positive imaginary axis, `s = iω`: `ω^q e^{iqπ/2}`, from `ln ω` by
/// one real exponential per order (the phases are formed once).
struct ImaginaryAxisPowers {
    alpha: f64,
    beta: f64,
    phase_alpha: Complex64,
    phase_beta: Complex64,
}

impl ImaginaryAxisPowers {
    fn new(alpha: f64, beta: f64) -> Self {
        let phase = |order: f64| Complex64::from_polar(1.0, order * std::f64::consts::FRAC_PI_2);
        Self {
            alpha,
            beta,
            phase_alpha: phase(alpha),
            phase_beta: phase(beta),
        }
    }

    /// The powers at `ω = e^{ln_omega}`.
    fn at(&self, ln_omega: f64) -> FractionalPowers {
        let s_alpha = self.phase_alpha * (self.alpha * ln_omega).exp();
        let s_beta = if self.beta == self.alpha {
            s_alpha
        } else {
            self.phase_beta * (self.beta * ln_omega).exp()
        };
        FractionalPowers { s_alpha, s_beta }
    }
}

/// The quadrature's initial panels in `ln n`: the band's ends and [`BASE_PANELS`] − 1 points
/// between; each resonance's centre `ln(f_d / v)` and, for a relative half-power width
/// `w = −Re s / Im s`, the ladder `± w 4^k` while it is below 1, so that the panels next to a
/// sharp peak are as wide as it is and grow geometrically away from it.
///
/// The wheelbase filter `T_front + T_rear e^{−iωτ}` needs no break points of its own: its
/// notches are a smooth oscillation of period `1/(a+b)` in `n`, which the refinement resolves
/// (break points at its half periods cost a fifth more evaluations and changed no value).
fn break_points(params: &Params, modes: &[Mode]) -> Vec<f64> {
    let (low, high) = BAND_CYCLES_PER_M;
    let (x_low, x_high) = (low.ln(), high.ln());
    let mut breaks = vec![x_low, x_high];
    breaks
        .extend((1..BASE_PANELS).map(|k| x_low + (x_high - x_low) * k as f64 / BASE_PANELS as f64));
    let v = params.speed_mps();
    for mode in modes {
        let s = mode.root();
        if s.im <= 0.0 {
            continue;
        }
        let centre = (s.im / (TAU * v)).ln();
        breaks.push(centre);
        let mut offset = (-s.re / s.im).abs().max(1e-15);
        while offset < 1.0 {
            breaks.push(centre - offset);
            breaks.push(centre + offset);
            offset *= 4.0;
        }
    }
    breaks.retain(|&x| (x_low..=x_high).contains(&x));
    breaks
}

/// The panels the band starts with before any resonance is placed: each about 1.4 in `ln n`.
const BASE_PANELS: usize = 4;

/// The time response to the realization `road` of checked `params`' random road: each
/// harmonic's steady response, summed at the sample times. The weighted accelerations are
/// filled too; the error estimates are zero (there is no inversion).
pub fn realization_response(params: &ValidParams, road: &RandomRoad) -> Response {
    realization_with(params, &HalfCar::new(params), road, None)
}

/// [`realization_response`] of the car with Oustaloup filters in place of `s^α` and `s^β`.
pub fn approximated_realization(car: &RationalCar, road: &RandomRoad) -> Response {
    realization_with(car.params(), car.car(), road, Some(car))
}

/// The realization's response of `car` (built from `params`), with the powers from
/// `approximation` when it is given.
fn realization_with(
    params: &ValidParams,
    car: &HalfCar,
    road: &RandomRoad,
    approximation: Option<&RationalCar>,
) -> Response {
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
        let response = match approximation {
            Some(filters) => {
                HarmonicResponse::at_with_powers(car, params, f_hz, |s| filters.powers(s))
            }
            None => HarmonicResponse::at(car, params, f_hz),
        };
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

/// One output's row of the statistics, for tables and JSON.
#[derive(Clone, Debug, PartialEq)]
pub struct StatisticsRow {
    /// The output's key (`zc`, `awz`, `travel1`, `av_paper`, …).
    pub key: String,
    /// Its label in words.
    pub label: String,
    /// Its unit.
    pub unit: &'static str,
    /// Its exact RMS value.
    pub rms: f64,
    /// The RMS value's error estimate.
    pub error_estimate: f64,
}

/// The statistics' rows: every degree of freedom's displacement, velocity and acceleration,
/// the weighted accelerations, the derived outputs and the two comfort totals; `rms` and
/// `error_estimate` from `stats`, or infinite where it is `None` (unbounded).
pub fn statistics_rows(stats: Option<&RandomStatistics>) -> Vec<StatisticsRow> {
    let pick = |value: &dyn Fn(&RandomStatistics) -> f64,
                error: &dyn Fn(&RmsErrorEstimate) -> f64| match stats {
        Some(stats) => (value(stats), error(&stats.error_estimate)),
        None => (f64::INFINITY, f64::INFINITY),
    };
    let mut rows = Vec::new();
    let mut push = |key: String, label: String, unit: &'static str, (rms, error_estimate)| {
        rows.push(StatisticsRow {
            key,
            label,
            unit,
            rms,
            error_estimate,
        })
    };
    for dof in Dof::ALL {
        for derivative in Derivative::ALL {
            let (d, k) = (dof as usize, derivative as usize);
            push(
                format!("{}{}", dof.key(), derivative.suffix()),
                format!(
                    "{} {}",
                    dof.label(),
                    ["", "velocity", "acceleration"][derivative as usize]
                ),
                derivative.unit(dof),
                pick(&|s| s.dof[d][k], &|e| e.dof[d][k]),
            );
        }
    }
    for (index, channel) in WeightedChannel::ALL.into_iter().enumerate() {
        push(
            channel.key().into(),
            channel.label().into(),
            channel.unit(),
            pick(&|s| s.weighted[index], &|e| e.weighted[index]),
        );
    }
    for (index, output) in Derived::ALL.into_iter().enumerate() {
        push(
            output.key().into(),
            output.label().into(),
            output.unit(),
            pick(&|s| s.derived[index], &|e| e.derived[index]),
        );
    }
    push(
        "av_paper".into(),
        "paper's a_v (unweighted)".into(),
        "m/s²",
        pick(&|s| s.paper_av_mps2, &|e| e.paper_av_mps2),
    );
    push(
        "av_iso".into(),
        "ISO 2631 total a_v".into(),
        "m/s²",
        pick(&|s| s.iso_total_mps2, &|e| e.iso_total_mps2),
    );
    rows
}

/// A note when the realization's harmonics lie farther apart than a resonance is wide: the
/// superposition of harmonics at relative spacing `r − 1` cannot resolve a peak whose
/// half-power band `≈ 2ζ f` is narrower, so its RMS over- or understates that mode (the exact
/// statistics resolve it). `None` when every mode in the realized band is wide enough.
pub fn realization_resolution_note(params: &Params, road: &RandomRoad) -> Option<String> {
    let spacing = match road.harmonics.as_slice() {
        [first, second, ..] => second.n_cycles_per_m / first.n_cycles_per_m - 1.0,
        _ => return None,
    };
    let v = params.speed_mps();
    let (low, high) = road.band_cycles_per_m;
    let modes = car_modes(&HalfCar::new(params));
    let narrow = modes
        .iter()
        .filter(|mode| (v * low..=v * high).contains(&mode.f_d_hz))
        // An undamped mode has no band at all: the statistics say so themselves.
        .filter(|mode| (UNDAMPED_ZETA..spacing / 2.0).contains(&mode.zeta.abs()))
        .min_by(|x, y| x.zeta.abs().total_cmp(&y.zeta.abs()))?;
    Some(format!(
        "the realization's {} harmonics lie {:.1} % apart in frequency, wider than the {} \
         mode's half-power band at {:.2} Hz (2ζ = {:.1e} of its frequency): the realization's \
         RMS does not resolve that resonance; the exact statistics do",
        road.harmonics.len(),
        100.0 * spacing,
        mode_name(narrow.dominant),
        narrow.f_d_hz,
        2.0 * narrow.zeta.abs(),
    ))
}
