//! The road surface as a function of position, for drawing and for the road inputs.
//!
//! The car's front wheel is at `x = v t` at time `t` (it reaches `x = 0` at `t = 0`), the rear
//! wheel `a + b` behind it.

use crate::model::half_car::Wheel;
use crate::model::iso8608::RandomRoad;
use crate::model::params::{Params, RoadProfile};
use crate::model::sine_road::Road;
use crate::numerics::series::{reciprocal, PowerSeries};
use num_complex::Complex64;

/// The height of the road along its length.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct RoadSurface {
    profile: RoadProfile,
    amplitude_m: f64,
    wavelength_m: f64,
    bump_height_m: f64,
    bump_length_m: f64,
    random: Option<TabulatedRoad>,
}

/// The random road's realization with its heights at evenly spaced positions (the front
/// wheel's input samples), so that drawing it every frame costs an interpolation per point
/// instead of a sum over its harmonics; outside them the sum.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
struct TabulatedRoad {
    road: RandomRoad,
    step_m: f64,
    /// Heights at `x = k·step_m`, `k = 0, 1, …`.
    heights_m: Vec<f64>,
}

impl RoadSurface {
    /// The surface of `params`' road profile (the random road as its harmonic sum).
    pub fn new(params: &Params) -> Self {
        Self::with_random(params, None)
    }

    /// The random road `road` of `params`, with its heights `heights_m` already known at
    /// `x = k·v·dt` (the realization's front-wheel input, `Response::road_front_m`).
    pub fn random(params: &Params, road: RandomRoad, heights_m: Vec<f64>) -> Self {
        Self::with_random(params, Some((road, heights_m)))
    }

    fn with_random(params: &Params, table: Option<(RandomRoad, Vec<f64>)>) -> Self {
        let random = (params.road_profile == RoadProfile::Random).then(|| {
            let (road, heights_m) = table.unwrap_or_else(|| (RandomRoad::new(params), Vec::new()));
            TabulatedRoad {
                road,
                step_m: params.speed_mps() * params.dt_s,
                heights_m,
            }
        });
        Self {
            profile: params.road_profile,
            amplitude_m: params.amplitude_m,
            wavelength_m: params.wavelength_m,
            bump_height_m: params.bump_height_m,
            bump_length_m: params.bump_length_m,
            random,
        }
    }

    /// Height of the road at distance `x_m` from where the front wheel starts, m.
    ///
    /// The sinusoid `A sin(2πx/l)` (paper eq. 10) and the bump `h(1 − cos(2πx/L_b))/2` start at
    /// `x = 0`, the road before them is flat; the random road (ISO 8608) runs on both sides
    /// (interpolated in its table, summed outside it).
    pub fn height_m(&self, x_m: f64) -> f64 {
        use std::f64::consts::TAU;
        match self.profile {
            RoadProfile::Sine if x_m >= 0.0 => {
                self.amplitude_m * (TAU * x_m / self.wavelength_m).sin()
            }
            RoadProfile::Bump if (0.0..=self.bump_length_m).contains(&x_m) => {
                0.5 * self.bump_height_m * (1.0 - (TAU * x_m / self.bump_length_m).cos())
            }
            RoadProfile::Random => self
                .random
                .as_ref()
                .map_or(0.0, |table| table.height_m(x_m)),
            _ => 0.0,
        }
    }
}

impl TabulatedRoad {
    fn height_m(&self, x_m: f64) -> f64 {
        let position = x_m / self.step_m;
        let index = position.floor();
        if index >= 0.0 && (index as usize) + 1 < self.heights_m.len() {
            let (k, fraction) = (index as usize, position - index);
            self.heights_m[k] * (1.0 - fraction) + self.heights_m[k + 1] * fraction
        } else {
            self.road.height_m(x_m)
        }
    }
}

/// One term of a road input whose Laplace transform is known in closed form: it enters at
/// `wheel`, its original starts `delay_s` after `t = 0`, and its undelayed transform is
/// `sign` times the input's shape (see [`LaplaceRoad::transforms`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct InputPiece {
    /// The wheel it enters at.
    pub wheel: Wheel,
    /// When its original starts, s.
    pub delay_s: f64,
}

/// A road input as a sum of delayed pieces with closed-form transforms: what the
/// inverse-Laplace solver needs. The sinusoid has one piece per wheel (the rear one delayed
/// under the physical rear-input model); the bump has two per wheel, the raised cosine
/// `U(t) = h(1 − cos ω_b t)/2` starting as the wheel reaches the bump and subtracted again
/// `L_b/v` later, where it leaves it.
#[derive(Clone, Debug, PartialEq)]
pub enum LaplaceRoad {
    /// The paper's sinusoid (eqs. 27–28).
    Sine(Road),
    /// A cosine bump of height `h` and duration `T = L_b/v` under each wheel.
    Bump {
        /// Height h, m (negative: pothole).
        height_m: f64,
        /// `ω_b = 2π v / L_b`, rad/s.
        omega_rad_s: f64,
        /// Time the bump takes under one wheel, s.
        duration_s: f64,
        /// Delay of the rear wheel, `(a+b)/v`, s.
        rear_delay_s: f64,
    },
}

impl LaplaceRoad {
    /// The input of `params`, or `None` for the random road (whose stationary response is
    /// computed harmonic by harmonic instead, see `analysis::comfort::random_road`).
    pub fn new(params: &Params) -> Option<Self> {
        match params.road_profile {
            RoadProfile::Sine => Some(Self::Sine(Road::new(params))),
            RoadProfile::Bump => Some(Self::Bump {
                height_m: params.bump_height_m,
                omega_rad_s: std::f64::consts::TAU / params.bump_duration_s(),
                duration_s: params.bump_duration_s(),
                rear_delay_s: params.rear_delay_s(),
            }),
            RoadProfile::Random => None,
        }
    }

    /// The pieces, in the order of [`Self::transforms`].
    pub fn pieces(&self) -> Vec<InputPiece> {
        match self {
            Self::Sine(road) => vec![
                InputPiece {
                    wheel: Wheel::Front,
                    delay_s: 0.0,
                },
                InputPiece {
                    wheel: Wheel::Rear,
                    delay_s: road.rear_delay(),
                },
            ],
            Self::Bump {
                duration_s,
                rear_delay_s,
                ..
            } => [
                (Wheel::Front, 0.0),
                (Wheel::Front, *duration_s),
                (Wheel::Rear, *rear_delay_s),
                (Wheel::Rear, rear_delay_s + duration_s),
            ]
            .map(|(wheel, delay_s)| InputPiece { wheel, delay_s })
            .to_vec(),
        }
    }

    /// The undelayed transform of every piece at `s`, into `out` (one per piece). The bump's
    /// is `±U(s)`, `U(s) = (h/2) ω_b² / (s (s² + ω_b²))`.
    #[inline]
    pub fn transforms(&self, s: Complex64, out: &mut [Complex64]) {
        match self {
            Self::Sine(road) => {
                let (front, rear) = road.transforms(s);
                out[0] = front;
                out[1] = rear;
            }
            Self::Bump {
                height_m,
                omega_rad_s,
                ..
            } => {
                let w2 = omega_rad_s * omega_rad_s;
                let shape = 0.5 * height_m * w2 * reciprocal(s * (s * s + w2));
                out[0] = shape;
                out[1] = -shape;
                out[2] = shape;
                out[3] = -shape;
            }
        }
    }

    /// Expansion at `s → ∞` of piece `index`'s undelayed transform, above `floor`.
    pub fn asymptotics(&self, index: usize, floor: f64) -> PowerSeries {
        match self {
            Self::Sine(road) => {
                let wheel = if index == 0 {
                    Wheel::Front
                } else {
                    Wheel::Rear
                };
                road.transform_asymptotics(wheel, floor)
            }
            Self::Bump {
                height_m,
                omega_rad_s,
                ..
            } => {
                // U(s) = (h/2) ω² s⁻³ / (1 + ω²/s²) = (h/2) ω² Σ_j (−ω²)^j s^{−3−2j}.
                let sign = if index % 2 == 0 { 1.0 } else { -1.0 };
                let w2 = omega_rad_s * omega_rad_s;
                let mut series = PowerSeries::zero();
                let mut coefficient = sign * 0.5 * height_m * w2;
                let mut exponent = -3.0;
                while exponent > floor {
                    series.add_term(exponent, coefficient);
                    coefficient *= -w2;
                    exponent -= 2.0;
                }
                series
            }
        }
    }

    /// The road height under `wheel` at time `t`, m.
    pub fn height(&self, wheel: Wheel, t: f64) -> f64 {
        match self {
            Self::Sine(road) => match wheel {
                Wheel::Front => road.front(t),
                Wheel::Rear => road.rear(t),
            },
            Self::Bump {
                height_m,
                omega_rad_s,
                duration_s,
                rear_delay_s,
            } => {
                let local = match wheel {
                    Wheel::Front => t,
                    Wheel::Rear => t - rear_delay_s,
                };
                if (0.0..=*duration_s).contains(&local) {
                    0.5 * height_m * (1.0 - (omega_rad_s * local).cos())
                } else {
                    0.0
                }
            }
        }
    }
}

impl LaplaceRoad {
    /// [`Self::height`] at the sample times `t_k = k·dt`, `k < len`.
    pub fn heights(&self, wheel: Wheel, dt: f64, len: usize) -> Vec<f64> {
        match self {
            Self::Sine(road) => road.samples(wheel, dt, len),
            Self::Bump { .. } => (0..len)
                .map(|k| self.height(wheel, k as f64 * dt))
                .collect(),
        }
    }
}

/// The road height under each wheel against time, for every profile: what a time stepper
/// needs.
#[derive(Clone, Debug, PartialEq)]
pub enum WheelInputs {
    /// A road with a closed-form transform.
    Laplace(LaplaceRoad),
    /// The random road's realization, the rear wheel `(a+b)/v` behind the front.
    Random {
        /// The realization.
        road: RandomRoad,
        /// Speed, m/s.
        speed_mps: f64,
        /// Wheelbase a + b, m.
        wheelbase_m: f64,
    },
}

impl WheelInputs {
    /// The inputs of `params`.
    pub fn new(params: &Params) -> Self {
        match LaplaceRoad::new(params) {
            Some(road) => Self::Laplace(road),
            None => Self::Random {
                road: RandomRoad::new(params),
                speed_mps: params.speed_mps(),
                wheelbase_m: params.a_m + params.b_m,
            },
        }
    }

    /// The road height under `wheel` at time `t`, m.
    pub fn height(&self, wheel: Wheel, t: f64) -> f64 {
        match self {
            Self::Laplace(road) => road.height(wheel, t),
            Self::Random {
                road,
                speed_mps,
                wheelbase_m,
            } => match wheel {
                Wheel::Front => road.height_m(speed_mps * t),
                Wheel::Rear => road.height_m(speed_mps * t - wheelbase_m),
            },
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_random_roads_table_interpolates_its_harmonic_sum() {
        let params = Params {
            road_profile: RoadProfile::Random,
            t_end_s: 5.0,
            ..Params::default()
        };
        let road = RandomRoad::new(&params);
        let step = params.speed_mps() * params.dt_s;
        let heights: Vec<f64> = (0..params.sample_count())
            .map(|k| road.height_m(k as f64 * step))
            .collect();
        let surface = RoadSurface::random(&params, road.clone(), heights);
        // Linear interpolation errs by at most step²/8 · max|h''| ≤ step²/8 · Σ A_k (2π n_k)².
        let curvature: f64 = road
            .harmonics
            .iter()
            .map(|h| h.amplitude_m * (std::f64::consts::TAU * h.n_cycles_per_m).powi(2))
            .sum();
        let bound = step.powi(2) / 8.0 * curvature;
        let mut worst = 0.0_f64;
        for k in 0..4000 {
            let x = -10.0 + 0.0317 * k as f64; // beyond both ends of the table too
            worst = worst.max((surface.height_m(x) - road.height_m(x)).abs());
        }
        assert!(worst <= bound, "{worst:e} > {bound:e}");
        assert!(worst > 0.0, "the table is used");
    }
}
