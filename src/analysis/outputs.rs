//! Outputs beyond the four coordinates, which safety and packaging limit: the suspension
//! travel (`zc1 − z1`, `zc2 − z2`) and the dynamic tire load; and every output's response to
//! one harmonic of the road, for the random road and the derived FRFs.
//!
//! In the time domain the tire load comes from Newton's law, not from the tire's own
//! fractional derivative: the body's two equations give the suspension forces from `zc''` and
//! `θ''`, `F2 = (I θ'' − b m zc'')/(a+b)` and `F4 = −(I θ'' + a m zc'')/(a+b)`, and each
//! axle's equation (`m1 z1'' − F2 + F1 = 0`) gives the tire force. In the frequency domain it
//! is `−(k1 + h1 (iω)^β)(Z1 − Z01)`: the two agree only if the solver is right (tested).

use crate::analysis::frf::frf_at;
use crate::analysis::iso2631::weighted_accelerations;
use crate::analysis::response::{Derivative, Response};
use crate::model::half_car::{Dof, FractionalPowers, HalfCar, Wheel};
use crate::model::params::Params;
use num_complex::Complex64;
use std::f64::consts::TAU;

/// Standard gravity, m/s².
pub const GRAVITY_MPS2: f64 = 9.806_65;

/// A derived output.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Derived {
    /// Front suspension travel `zc1 − z1 = zc − aθ − z1` (positive: extended), m.
    FrontTravel,
    /// Rear suspension travel `zc2 − z2 = zc + bθ − z2`, m.
    RearTravel,
    /// Dynamic load of the front tire on the road, `−F1` (positive: more compressed), N.
    FrontTireLoad,
    /// Dynamic load of the rear tire, `−F3`, N.
    RearTireLoad,
}

impl Derived {
    /// All four, in storage order.
    pub const ALL: [Self; 4] = [
        Self::FrontTravel,
        Self::RearTravel,
        Self::FrontTireLoad,
        Self::RearTireLoad,
    ];

    /// Stable column name for CSV files and the CLI.
    pub fn key(self) -> &'static str {
        match self {
            Self::FrontTravel => "travel1",
            Self::RearTravel => "travel2",
            Self::FrontTireLoad => "tire_load1",
            Self::RearTireLoad => "tire_load2",
        }
    }

    /// Label for plots and tables.
    pub fn label(self) -> &'static str {
        match self {
            Self::FrontTravel => "front suspension travel zc1 − z1",
            Self::RearTravel => "rear suspension travel zc2 − z2",
            Self::FrontTireLoad => "front dynamic tire load −F1",
            Self::RearTireLoad => "rear dynamic tire load −F3",
        }
    }

    /// SI unit.
    pub fn unit(self) -> &'static str {
        match self {
            Self::FrontTravel | Self::RearTravel => "m",
            Self::FrontTireLoad | Self::RearTireLoad => "N",
        }
    }

    /// The wheel it belongs to.
    pub fn wheel(self) -> Wheel {
        match self {
            Self::FrontTravel | Self::FrontTireLoad => Wheel::Front,
            Self::RearTravel | Self::RearTireLoad => Wheel::Rear,
        }
    }

    /// Whether it is a tire load (else a suspension travel).
    pub fn is_tire_load(self) -> bool {
        matches!(self, Self::FrontTireLoad | Self::RearTireLoad)
    }
}

/// The static load of a tire, N: its share of the body's weight (by the lever rule) plus its
/// axle's weight. A dynamic load beyond it lifts the wheel, which the linear model ignores.
pub fn static_tire_load_n(params: &Params, wheel: Wheel) -> f64 {
    let wheelbase = params.a_m + params.b_m;
    match wheel {
        Wheel::Front => {
            GRAVITY_MPS2
                * (params.body_mass_kg * params.b_m / wheelbase + params.front_axle_mass_kg)
        }
        Wheel::Rear => {
            GRAVITY_MPS2 * (params.body_mass_kg * params.a_m / wheelbase + params.rear_axle_mass_kg)
        }
    }
}

/// The derived outputs of a response at every sample, in [`Derived::ALL`] order.
pub fn derived_series(response: &Response, params: &Params) -> [Vec<f64>; 4] {
    let series = |dof, derivative| response.series(dof, derivative);
    let displacement = Derivative::Displacement;
    let acceleration = Derivative::Acceleration;
    let (a, b) = (params.a_m, params.b_m);
    let (m, inertia) = (params.body_mass_kg, params.inertia_kgm2);
    let (zc, theta) = (
        series(Dof::Bounce, displacement),
        series(Dof::Pitch, displacement),
    );
    let (z1, z2) = (
        series(Dof::FrontAxle, displacement),
        series(Dof::RearAxle, displacement),
    );
    let (zc_acc, theta_acc) = (
        series(Dof::Bounce, acceleration),
        series(Dof::Pitch, acceleration),
    );
    let (z1_acc, z2_acc) = (
        series(Dof::FrontAxle, acceleration),
        series(Dof::RearAxle, acceleration),
    );
    let len = zc.len();
    let front_travel = (0..len).map(|k| zc[k] - a * theta[k] - z1[k]).collect();
    let rear_travel = (0..len).map(|k| zc[k] + b * theta[k] - z2[k]).collect();
    let front_load = (0..len)
        .map(|k| {
            let f2 = (inertia * theta_acc[k] - b * m * zc_acc[k]) / (a + b);
            params.front_axle_mass_kg * z1_acc[k] - f2
        })
        .collect();
    let rear_load = (0..len)
        .map(|k| {
            let f4 = -(inertia * theta_acc[k] + a * m * zc_acc[k]) / (a + b);
            params.rear_axle_mass_kg * z2_acc[k] - f4
        })
        .collect();
    [front_travel, rear_travel, front_load, rear_load]
}

/// Every output's complex response to the road `cos(ωt)` under the front wheel and
/// `cos(ω(t − τ))` under the rear one (unit height, one harmonic of a road driven at speed
/// v, `τ = (a+b)/v`): the output is `Re[g e^{iωt}]`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HarmonicResponse {
    /// `dof[dof][derivative]`.
    pub dof: [[Complex64; 3]; 4],
    /// The ISO-weighted accelerations, in `WeightedChannel::ALL` order.
    pub weighted: [Complex64; 3],
    /// The derived outputs, in [`Derived::ALL`] order.
    pub derived: [Complex64; 4],
}

impl HarmonicResponse {
    /// The response at frequency `f_hz` (> 0): the per-wheel FRF entries, the rear one
    /// delayed by `e^{−iωτ}`.
    pub fn at(car: &HalfCar, params: &Params, f_hz: f64) -> Self {
        let omega = TAU * f_hz;
        let s = Complex64::new(0.0, omega);
        let h = frf_at(car, f_hz);
        let delay = Complex64::from_polar(1.0, -omega * params.rear_delay_s());
        let displacement: [Complex64; 4] = std::array::from_fn(|d| h[2 * d] + h[2 * d + 1] * delay);
        let dof = displacement.map(|x| [x, s * x, s * s * x]);
        let per_wheel = derived_frf(params, f_hz, &h);
        Self {
            dof,
            weighted: weighted_accelerations(s, dof[0][2], dof[1][2], params),
            derived: std::array::from_fn(|o| per_wheel[2 * o] + per_wheel[2 * o + 1] * delay),
        }
    }
}

/// The derived outputs per unit road input at each wheel, from the eight FRF entries `h` at
/// `f_hz` (order of `FrfEntry::ALL`): `[travel1/z01, travel1/z02, travel2/z01, travel2/z02,
/// load1/z01, load1/z02, load2/z01, load2/z02]`. Travel is `H_zc ∓ (a|b) H_θ − H_axle`; the
/// tire load `−(k + h (iω)^β)(H_axle − 1)` for its own wheel's input, `−(k + h (iω)^β) H_axle`
/// for the other's.
pub fn derived_frf(params: &Params, f_hz: f64, h: &[Complex64; 8]) -> [Complex64; 8] {
    let s = Complex64::new(0.0, TAU * f_hz);
    let fractional = FractionalPowers::new(s, params.alpha, params.beta);
    let tire_front = params.k1_n_per_m + params.h1 * fractional.s_beta;
    let tire_rear = params.k3_n_per_m + params.h3 * fractional.s_beta;
    let entry = |dof: Dof, wheel: usize| h[2 * dof as usize + wheel];
    let own = |wheel: usize, own_wheel: usize| if wheel == own_wheel { 1.0 } else { 0.0 };
    let mut out = [Complex64::new(0.0, 0.0); 8];
    for wheel in 0..2 {
        let (zc, theta) = (entry(Dof::Bounce, wheel), entry(Dof::Pitch, wheel));
        let (z1, z2) = (entry(Dof::FrontAxle, wheel), entry(Dof::RearAxle, wheel));
        out[wheel] = zc - params.a_m * theta - z1;
        out[2 + wheel] = zc + params.b_m * theta - z2;
        out[4 + wheel] = -tire_front * (z1 - own(wheel, 0));
        out[6 + wheel] = -tire_rear * (z2 - own(wheel, 1));
    }
    out
}
