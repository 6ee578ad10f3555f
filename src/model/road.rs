//! The road surface as a function of position, for drawing and for the road inputs.
//!
//! The car's front wheel is at `x = v t` at time `t` (it reaches `x = 0` at `t = 0`), the rear
//! wheel `a + b` behind it.

use crate::model::params::{Params, RoadProfile};

/// The height of the road along its length.
#[derive(Clone, Debug, PartialEq)]
pub struct RoadSurface {
    profile: RoadProfile,
    amplitude_m: f64,
    wavelength_m: f64,
    bump_height_m: f64,
    bump_length_m: f64,
}

impl RoadSurface {
    /// The surface of `params`' road profile.
    pub fn new(params: &Params) -> Self {
        Self {
            profile: params.road_profile,
            amplitude_m: params.amplitude_m,
            wavelength_m: params.wavelength_m,
            bump_height_m: params.bump_height_m,
            bump_length_m: params.bump_length_m,
        }
    }

    /// Height of the road at distance `x_m` from where the front wheel starts, m.
    ///
    /// The sinusoid `A sin(2πx/l)` (paper eq. 10) and the bump `h(1 − cos(2πx/L_b))/2` start at
    /// `x = 0`; the road before it is flat.
    pub fn height_m(&self, x_m: f64) -> f64 {
        use std::f64::consts::TAU;
        match self.profile {
            RoadProfile::Sine if x_m >= 0.0 => {
                self.amplitude_m * (TAU * x_m / self.wavelength_m).sin()
            }
            RoadProfile::Bump if (0.0..=self.bump_length_m).contains(&x_m) => {
                0.5 * self.bump_height_m * (1.0 - (TAU * x_m / self.bump_length_m).cos())
            }
            // The random road follows in `random_road`; flat until then.
            _ => 0.0,
        }
    }
}
