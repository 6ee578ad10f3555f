//! Ride comfort after ISO 2631-1:1997: the basic and additional evaluation values (weighted
//! RMS, running RMS with 1 s integration and its maximum MTVV, the vibration dose value VDV,
//! the crest factor) and the comfort scale of its Annex C. The frequency weightings Wk, Wd and
//! We themselves are transfer functions of the model
//! ([`crate::model::iso2631_weighting`], re-exported here).
//!
//! This is the *other* comfort figure beside the paper's unweighted a_v
//! ([`crate::analysis::comfort`]): the weightings model the body's sensitivity, which peaks
//! between 4 and 8 Hz for vertical vibration and below 2 Hz for horizontal and rotational.

use crate::analysis::response::Response;
use crate::model::params::Params;
use crate::numerics::signal::{cumulative_integral, running_rms, running_rms_of, RecordStart};

pub use crate::model::iso2631_weighting::{WeightedChannel, Weighting};

/// The axis factor of the rotational (pitch, `r_y`) channel for comfort, m/rad
/// (ISO 2631-1 §8.2.3).
pub const PITCH_AXIS_FACTOR_M_PER_RAD: f64 = 0.4;

/// The evaluation values of one weighted signal over an interval.
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Evaluation {
    /// Weighted RMS `a_w` (basic method, §6.1).
    pub rms: f64,
    /// Maximum transient vibration value: the largest running RMS with 1 s integration
    /// (§6.3.1).
    pub mtvv: f64,
    /// Vibration dose value `(∫ a_w⁴ dt)^{1/4}`, in m/s^1.75 for a translational channel
    /// (§6.3.2).
    pub vdv: f64,
    /// Largest `|a_w|`.
    pub peak: f64,
    /// Crest factor `peak / a_w` (§6.2.1; the basic method suffices up to 9).
    pub crest_factor: f64,
}

impl Evaluation {
    /// The evaluation values of `signal`, sampled every `dt_s`, over the samples
    /// `from..=to` (trapezoidal integration; the running RMS looks back 1 s).
    pub fn of(signal: &[f64], dt_s: f64, from: usize, to: usize) -> Self {
        let to = to.min(signal.len().saturating_sub(1));
        if signal.is_empty() || to <= from {
            return Self::default();
        }
        let part = &signal[from..=to];
        let duration = (to - from) as f64 * dt_s;
        // The trapezoidal integrals of a_w² and a_w⁴ in one pass: two independent sums.
        let (mut squares, mut fourth_powers) = (-0.0_f64, -0.0_f64);
        for pair in part.windows(2) {
            let (a, b) = (pair[0].abs(), pair[1].abs());
            squares += 0.5 * (a.powi(2) + b.powi(2));
            fourth_powers += 0.5 * (a.powi(4) + b.powi(4));
        }
        let rms = (squares * dt_s / duration).sqrt();
        let peak = crate::numerics::signal::abs_max(part);
        let squared: Vec<f64> = part.iter().map(|v| v * v).collect();
        let cumulative = cumulative_integral(&squared, dt_s);
        let mtvv = running_rms_of(&cumulative, &squared, dt_s, 1.0, RecordStart::ZeroBefore)
            .fold(0.0_f64, f64::max);
        Self {
            rms,
            mtvv,
            vdv: (fourth_powers * dt_s).powf(0.25),
            peak,
            crest_factor: if rms > 0.0 { peak / rms } else { 0.0 },
        }
    }

    /// Whether the basic (RMS) method may underestimate the effect of shocks, by the
    /// standard's three ratios (§6.3.3): crest factor above 9, MTVV/a_w above 1.5, or
    /// VDV/(a_w T^{1/4}) above 1.75 over a duration `duration_s`.
    pub fn shocks_matter(&self, duration_s: f64) -> bool {
        self.rms > 0.0
            && (self.crest_factor > 9.0
                || self.mtvv / self.rms > 1.5
                || self.vdv / (self.rms * duration_s.powf(0.25)) > 1.75)
    }
}

/// One band of the comfort scale of ISO 2631-1 Annex C (public transport). The bands overlap:
/// the standard gives them as ranges of the overall vibration total value.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ComfortBand {
    /// The reaction, e.g. "a little uncomfortable".
    pub reaction: &'static str,
    /// Lower end, m/s² (inclusive).
    pub from_mps2: f64,
    /// Upper end, m/s² (exclusive; infinite for the last band).
    pub to_mps2: f64,
}

/// The comfort scale of ISO 2631-1 Annex C.
pub const COMFORT_SCALE: [ComfortBand; 6] = [
    ComfortBand {
        reaction: "not uncomfortable",
        from_mps2: 0.0,
        to_mps2: 0.315,
    },
    ComfortBand {
        reaction: "a little uncomfortable",
        from_mps2: 0.315,
        to_mps2: 0.63,
    },
    ComfortBand {
        reaction: "fairly uncomfortable",
        from_mps2: 0.5,
        to_mps2: 1.0,
    },
    ComfortBand {
        reaction: "uncomfortable",
        from_mps2: 0.8,
        to_mps2: 1.6,
    },
    ComfortBand {
        reaction: "very uncomfortable",
        from_mps2: 1.25,
        to_mps2: 2.5,
    },
    ComfortBand {
        reaction: "extremely uncomfortable",
        from_mps2: 2.0,
        to_mps2: f64::INFINITY,
    },
];

/// The verdict for an overall vibration total value: the reactions of every band that holds
/// it, joined by " / " where two overlap (e.g. "a little uncomfortable / fairly
/// uncomfortable" at 0.55 m/s²).
pub fn verdict(total_mps2: f64) -> String {
    let reactions: Vec<&str> = COMFORT_SCALE
        .iter()
        .filter(|band| (band.from_mps2..band.to_mps2).contains(&total_mps2))
        .map(|band| band.reaction)
        .collect();
    if reactions.is_empty() {
        "not a finite value".to_owned()
    } else {
        reactions.join(" / ")
    }
}

/// ISO 2631-1 comfort of one run.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct IsoComfort {
    /// The evaluation values of each [`WeightedChannel`], in [`WeightedChannel::ALL`] order.
    pub channels: [Evaluation; 3],
    /// Overall vibration total value of the translational channels,
    /// `a_v = sqrt(kx² a_wx² + kz² a_wz²)` (§8.2.3, eq. 9), m/s².
    pub total_mps2: f64,
    /// The same with the pitch channel added, `0.4 m/rad · a_wry`, m/s².
    pub total_with_pitch_mps2: f64,
    /// The comfort scale's reaction to `total_mps2`.
    pub verdict: String,
    /// The interval evaluated, s.
    pub interval_s: (f64, f64),
    /// Running RMS (1 s) of the translational total at every sample, m/s².
    pub running_total_mps2: Vec<f64>,
}

impl IsoComfort {
    /// The ISO comfort of a response's weighted accelerations over `interval_s`, with the
    /// axis factors of `params`.
    pub fn of(response: &Response, params: &Params, interval_s: (f64, f64)) -> Self {
        Self::evaluate(
            &response.weighted,
            params.dt_s,
            interval_s,
            params.comfort_kx,
            params.comfort_kz,
        )
    }

    /// Evaluates the weighted signals `weighted` (in [`WeightedChannel::ALL`] order, sampled
    /// every `dt_s`) over `interval_s`, with axis factors `kx` and `kz`.
    pub fn evaluate(
        weighted: &[Vec<f64>; 3],
        dt_s: f64,
        interval_s: (f64, f64),
        kx: f64,
        kz: f64,
    ) -> Self {
        let last = weighted[0].len().saturating_sub(1);
        let from = ((interval_s.0.max(0.0) / dt_s).round() as usize).min(last);
        let to = ((interval_s.1 / dt_s).round() as usize).clamp(from, last);
        let channels = weighted
            .each_ref()
            .map(|signal| Evaluation::of(signal, dt_s, from, to));
        let [vertical, fore_aft, pitch] = channels;
        let total = ((kx * fore_aft.rms).powi(2) + (kz * vertical.rms).powi(2)).sqrt();
        let total_with_pitch =
            (total * total + (PITCH_AXIS_FACTOR_M_PER_RAD * pitch.rms).powi(2)).sqrt();
        let combined: Vec<f64> = weighted[0]
            .iter()
            .zip(&weighted[1])
            .map(|(z, x)| (kz * z).powi(2) + (kx * x).powi(2))
            .collect();
        Self {
            channels,
            total_mps2: total,
            total_with_pitch_mps2: total_with_pitch,
            verdict: verdict(total),
            interval_s: (from as f64 * dt_s, to as f64 * dt_s),
            running_total_mps2: running_rms(&combined, dt_s, 1.0, RecordStart::ZeroBefore),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::TAU;

    #[test]
    fn verdict_reports_overlapping_bands() {
        assert_eq!(verdict(0.2), "not uncomfortable");
        assert_eq!(
            verdict(0.55),
            "a little uncomfortable / fairly uncomfortable"
        );
        assert_eq!(verdict(3.0), "extremely uncomfortable");
        assert_eq!(verdict(f64::NAN), "not a finite value");
    }

    #[test]
    fn evaluation_of_a_sine_matches_closed_forms() {
        // a(t) = A sin(2π t) over whole periods: RMS A/√2, peak A, crest √2,
        // VDV⁴ = ∫A⁴ sin⁴ = 3A⁴T/8.
        let dt = 1e-3;
        let amplitude = 2.0;
        let signal: Vec<f64> = (0..=10_000)
            .map(|k| amplitude * (TAU * k as f64 * dt).sin())
            .collect();
        let e = Evaluation::of(&signal, dt, 0, 10_000);
        assert!((e.rms - amplitude / 2f64.sqrt()).abs() < 1e-6);
        assert!((e.peak - amplitude).abs() < 1e-9);
        assert!((e.vdv - (3.0 * amplitude.powi(4) * 10.0 / 8.0).powf(0.25)).abs() < 1e-6);
        assert!(
            (e.mtvv - e.rms).abs() < 1e-3,
            "a stationary sine: MTVV = RMS"
        );
        assert!(!e.shocks_matter(10.0));
    }
}
