//! The sinusoidal road of paper §3.2 (eqs. 10–12, 27–28): the two wheels' inputs against
//! time, their Laplace transforms and those transforms' expansions at `s → ∞`.

use crate::model::half_car::Wheel;
use crate::model::params::{Params, RearInput};
use crate::numerics::series::PowerSeries;
use num_complex::Complex64;

/// The sinusoidal road of paper §3.2 and its Laplace transforms.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Road {
    /// Amplitude A, m.
    pub amplitude_m: f64,
    /// Circular frequency ω = Bv, rad/s.
    pub omega_rad_s: f64,
    /// Phase lead φ = B(a+b) of the paper's rear input, rad.
    pub rear_phase_rad: f64,
    /// Delay τ = (a+b)/v of the physical rear input, s.
    pub rear_delay_s: f64,
    /// Which rear-input model.
    pub rear_input: RearInput,
    /// `(sin φ, cos φ)`, formed once: the transforms need them at every NILT node.
    rear_phase_sin_cos: (f64, f64),
}

impl Road {
    /// The road of `params`.
    pub fn new(params: &Params) -> Self {
        Self {
            amplitude_m: params.amplitude_m,
            omega_rad_s: params.excitation_omega_rad_s(),
            rear_phase_rad: params.rear_phase_rad(),
            rear_delay_s: params.rear_delay_s(),
            rear_input: params.rear_input,
            rear_phase_sin_cos: params.rear_phase_rad().sin_cos(),
        }
    }

    /// Front input `z01(t) = A sin(ωt)` (paper eq. 11), m.
    pub fn front(&self, t: f64) -> f64 {
        if t < 0.0 {
            0.0
        } else {
            self.amplitude_m * (self.omega_rad_s * t).sin()
        }
    }

    /// Rear input z02(t), m: `A sin(ωt + φ)` for the paper's model (eq. 12/28, from `t = 0`),
    /// `z01(t − τ)` for the delayed one.
    pub fn rear(&self, t: f64) -> f64 {
        match self.rear_input {
            RearInput::PaperPhaseLead if t >= 0.0 => {
                self.amplitude_m * (self.omega_rad_s * t + self.rear_phase_rad).sin()
            }
            RearInput::PaperPhaseLead => 0.0,
            RearInput::Delayed => self.front(t - self.rear_delay_s),
        }
    }

    /// [`Self::front`] or [`Self::rear`] at `t_k = k·dt`, `k < len`.
    ///
    /// The sine is rotated from sample to sample (`(sin, cos)` times the rotation by `ω dt`)
    /// and formed afresh every [`Self::REANCHOR_SAMPLES`]-th sample, so it agrees with the
    /// direct sine to about that many ulps of `A` at a fraction of the cost (this runs for
    /// both wheels on every recompute).
    pub fn samples(&self, wheel: Wheel, dt: f64, len: usize) -> Vec<f64> {
        let (phase, delay) = match (wheel, self.rear_input) {
            (Wheel::Front, _) => (0.0, 0.0),
            (Wheel::Rear, RearInput::PaperPhaseLead) => (self.rear_phase_rad, 0.0),
            (Wheel::Rear, RearInput::Delayed) => (0.0, self.rear_delay_s),
        };
        let (step_sin, step_cos) = (self.omega_rad_s * dt).sin_cos();
        let mut samples = vec![0.0; len];
        let mut rotor: Option<(f64, f64)> = None;
        for (k, sample) in samples.iter_mut().enumerate() {
            let local = k as f64 * dt - delay;
            if local < 0.0 {
                continue;
            }
            let (sin, cos) = match rotor {
                Some((sin, cos)) if k % Self::REANCHOR_SAMPLES != 0 => (
                    sin * step_cos + cos * step_sin,
                    cos * step_cos - sin * step_sin,
                ),
                _ => (self.omega_rad_s * local + phase).sin_cos(),
            };
            rotor = Some((sin, cos));
            *sample = self.amplitude_m * sin;
        }
        samples
    }

    /// How often [`Self::samples`] forms its sine afresh.
    const REANCHOR_SAMPLES: usize = 64;

    /// Both inputs' transforms `(Z01, Z02 without its delay factor)`: `Z01 = Aω/(s² + ω²)`
    /// (paper eq. 27); `Z02` is the paper's `A(s sin φ + ω cos φ)/(s² + ω²)` (eq. 28), or `Z01`
    /// for the delayed model, whose full transform is `e^{−sτ} Z01`. One reciprocal of
    /// `s² + ω²` serves both (this runs for every NILT node).
    #[inline]
    pub fn transforms(&self, s: Complex64) -> (Complex64, Complex64) {
        let w = self.omega_rad_s;
        let inverse = crate::numerics::series::reciprocal(s * s + w * w);
        let front = self.amplitude_m * w * inverse;
        let rear = match self.rear_input {
            RearInput::PaperPhaseLead => {
                let (sin, cos) = self.rear_phase_sin_cos;
                self.amplitude_m * (s * sin + w * cos) * inverse
            }
            RearInput::Delayed => front,
        };
        (front, rear)
    }

    /// The delay of the rear input's original, s (0 for the paper's model).
    pub fn rear_delay(&self) -> f64 {
        match self.rear_input {
            RearInput::PaperPhaseLead => 0.0,
            RearInput::Delayed => self.rear_delay_s,
        }
    }

    /// Expansion at `s → ∞` of the (undelayed) input transform of `wheel`, above `floor`:
    /// `1/(s²+ω²) = Σ_j (−ω²)^j s^{−2−2j}`.
    pub fn transform_asymptotics(&self, wheel: Wheel, floor: f64) -> PowerSeries {
        let w = self.omega_rad_s;
        let (lead_s, lead_const) = match (wheel, self.rear_input) {
            (Wheel::Rear, RearInput::PaperPhaseLead) => (
                self.amplitude_m * self.rear_phase_rad.sin(),
                self.amplitude_m * w * self.rear_phase_rad.cos(),
            ),
            _ => (0.0, self.amplitude_m * w),
        };
        let mut series = PowerSeries::zero();
        let mut j = 0;
        let mut factor = 1.0;
        while -1.0 - 2.0 * j as f64 > floor {
            series.add_term(-1.0 - 2.0 * j as f64, lead_s * factor);
            if -2.0 - 2.0 * j as f64 > floor {
                series.add_term(-2.0 - 2.0 * j as f64, lead_const * factor);
            }
            factor *= -w * w;
            j += 1;
        }
        series
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rotated_road_samples_match_the_direct_sine() {
        for rear_input in [RearInput::PaperPhaseLead, RearInput::Delayed] {
            let params = Params {
                rear_input,
                speed_kmh: 37.0,
                ..Params::default()
            };
            let road = Road::new(&params);
            let (dt, len) = (0.005, 120_001);
            for wheel in [Wheel::Front, Wheel::Rear] {
                let samples = road.samples(wheel, dt, len);
                for (k, sample) in samples.iter().enumerate() {
                    let t = k as f64 * dt;
                    let direct = match wheel {
                        Wheel::Front => road.front(t),
                        Wheel::Rear => road.rear(t),
                    };
                    // The direct sine is as uncertain as its argument ω·(k·dt), rounded
                    // twice (an ulp of it grows with t); the rotation adds up to two ulps per
                    // step between re-formed samples.
                    let angle = road.omega_rad_s * t + road.rear_phase_rad;
                    let ulps = 4.0 * angle.abs() + 2.0 * Road::REANCHOR_SAMPLES as f64;
                    assert!(
                        (sample - direct).abs() <= ulps * f64::EPSILON * road.amplitude_m,
                        "{rear_input:?} {wheel:?} t = {t}: {sample} against {direct}"
                    );
                }
            }
        }
    }
}
