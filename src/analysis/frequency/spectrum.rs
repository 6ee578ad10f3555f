//! Single-sided amplitude spectra of sampled responses (the paper's "amplitude–frequency
//! curves", §4.3).

use num_complex::Complex64;
use rustfft::FftPlanner;

/// A single-sided amplitude spectrum.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Spectrum {
    /// Bin frequencies `k/(N·dt)`, Hz.
    pub f_hz: Vec<f64>,
    /// Amplitude of the sinusoid at each bin, in the signal's unit:
    /// `|X_0|/N`, `2|X_k|/N` for `0 < k < N/2`, `|X_{N/2}|/N`.
    pub amplitude: Vec<f64>,
    /// The analysed interval `[start, end)`, s.
    pub interval_s: (f64, f64),
    /// How far the interval misses a whole number of excitation periods, in samples
    /// (0 means the excitation sits exactly on a bin: no leakage).
    pub period_mismatch_samples: f64,
}

/// The single-sided amplitude spectrum of `samples` taken every `dt` seconds
/// (rectangular window; MATLAB's `fft` documentation convention).
pub fn amplitude_spectrum(samples: &[f64], dt: f64, planner: &mut FftPlanner<f64>) -> Spectrum {
    let n = samples.len();
    if n == 0 {
        return Spectrum {
            f_hz: Vec::new(),
            amplitude: Vec::new(),
            interval_s: (0.0, 0.0),
            period_mismatch_samples: 0.0,
        };
    }
    let mut buffer: Vec<Complex64> = samples.iter().map(|&x| Complex64::new(x, 0.0)).collect();
    planner.plan_fft_forward(n).process(&mut buffer);
    let bins = n / 2 + 1;
    let amplitude = (0..bins)
        .map(|k| {
            let scale = if k == 0 || (n % 2 == 0 && k == n / 2) {
                1.0
            } else {
                2.0
            };
            scale * buffer[k].norm() / n as f64
        })
        .collect();
    Spectrum {
        f_hz: (0..bins).map(|k| k as f64 / (n as f64 * dt)).collect(),
        amplitude,
        interval_s: (0.0, n as f64 * dt),
        period_mismatch_samples: 0.0,
    }
}

/// The sample range `[first, first+len)` of the steady part: the longest stretch that ends at
/// the last sample, starts at or after `t_start`, and holds a whole number of excitation
/// periods as nearly as the sampling allows (preferring an exact fit, found when the period is
/// a rational multiple of `dt`, as 9/35 s at 200 Hz is). Returns the range and the mismatch in
/// samples.
pub fn whole_period_segment(
    sample_count: usize,
    dt: f64,
    t_start: f64,
    excitation_hz: f64,
) -> (std::ops::Range<usize>, f64) {
    let available = sample_count.saturating_sub((t_start / dt).ceil() as usize);
    let samples_per_period = 1.0 / (excitation_hz * dt);
    // Compared in floating point: a very slow excitation has more samples per period than a
    // usize holds.
    if !(samples_per_period.is_finite() && samples_per_period > 0.0)
        || (available as f64) < samples_per_period + 1.0
    {
        return (sample_count - available..sample_count, f64::NAN);
    }
    let max_periods = (available as f64 / samples_per_period).floor() as usize;
    // Longest segment whose mismatch is below 1e−6 samples, else the one with least mismatch
    // among the longest half.
    let mut best = (max_periods, f64::INFINITY);
    for periods in (1..=max_periods).rev() {
        let exact = periods as f64 * samples_per_period;
        let mismatch = (exact - exact.round()).abs();
        if mismatch < 1e-6 {
            best = (periods, mismatch);
            break;
        }
        if periods * 2 >= max_periods && mismatch < best.1 {
            best = (periods, mismatch);
        }
    }
    let len = ((best.0 as f64 * samples_per_period).round() as usize).min(available);
    (sample_count - len..sample_count, best.1)
}

/// The spectrum of the steady part of `samples` (see [`whole_period_segment`]): by default
/// the second half of the record, so that the transient has decayed.
pub fn steady_spectrum(
    samples: &[f64],
    dt: f64,
    t_start: f64,
    excitation_hz: f64,
    planner: &mut FftPlanner<f64>,
) -> Spectrum {
    let (range, mismatch) = whole_period_segment(samples.len(), dt, t_start, excitation_hz);
    let start_s = range.start as f64 * dt;
    let mut spectrum = amplitude_spectrum(&samples[range], dt, planner);
    spectrum.interval_s = (start_s, start_s + spectrum.interval_s.1);
    spectrum.period_mismatch_samples = mismatch;
    spectrum
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_excitation_slower_than_the_record_takes_the_whole_steady_part() {
        // 9.4e−81 km/h over 5 m: the period is far longer than any record.
        let (range, mismatch) = whole_period_segment(4001, 0.005, 10.0, 5.2e-82);
        assert_eq!(range, 2000..4001);
        assert!(mismatch.is_nan());
    }

    #[test]
    fn a_sine_on_a_bin_has_its_amplitude() {
        let dt = 0.005;
        let f = 35.0 / 9.0; // 70 km/h over 5 m
        let signal: Vec<f64> = (0..4001)
            .map(|k| 0.3 + 2.0 * (2.0 * std::f64::consts::PI * f * k as f64 * dt).sin())
            .collect();
        let mut planner = FftPlanner::new();
        let spectrum = steady_spectrum(&signal, dt, 10.0, f, &mut planner);
        assert_eq!(spectrum.period_mismatch_samples, 0.0);
        let k = spectrum
            .f_hz
            .iter()
            .position(|&bin| (bin - f).abs() < 1e-9)
            .expect("excitation on a bin");
        assert!((spectrum.amplitude[k] - 2.0).abs() < 1e-12);
        assert!((spectrum.amplitude[0] - 0.3).abs() < 1e-12);
        let leakage = spectrum
            .amplitude
            .iter()
            .enumerate()
            .filter(|&(i, _)| i != k && i != 0)
            .fold(0.0_f64, |m, (_, a)| m.max(*a));
        assert!(leakage < 1e-12);
    }
}
