//! Outputs beyond the four coordinates, which safety and packaging limit: the suspension
//! travel (`zc1 − z1`, `zc2 − z2`) and the dynamic tire load, at every sample of a response,
//! and the static tire load that the dynamic one is compared with.
//!
//! In the time domain the tire load comes from Newton's law, not from the tire's own
//! fractional derivative: the body's two equations give the suspension forces from `zc''` and
//! `θ''`, `F2 = (I θ'' − b m zc'')/(a+b)` and `F4 = −(I θ'' + a m zc'')/(a+b)`, and each
//! axle's equation (`m1 z1'' − F2 + F1 = 0`) gives the tire force. In the frequency domain it
//! is `−(k1 + h1 (iω)^β)(Z1 − Z01)` (`frequency::harmonic`): the two agree only if the solver
//! is right (tested).

use crate::analysis::response::Response;
use crate::model::half_car::{Derivative, Dof, Wheel};
use crate::model::params::Params;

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
    let body = params.loaded_body();
    let wheelbase = body.a_m + body.b_m;
    match wheel {
        Wheel::Front => {
            GRAVITY_MPS2 * (body.mass_kg * body.b_m / wheelbase + params.front_axle_mass_kg)
        }
        Wheel::Rear => {
            GRAVITY_MPS2 * (body.mass_kg * body.a_m / wheelbase + params.rear_axle_mass_kg)
        }
    }
}

/// The derived outputs of a response at every sample, in [`Derived::ALL`] order.
pub fn derived_series(response: &Response, params: &Params) -> [Vec<f64>; 4] {
    let series = |dof, derivative| response.series(dof, derivative);
    let displacement = Derivative::Displacement;
    let acceleration = Derivative::Acceleration;
    let body = params.loaded_body();
    let (a, b) = (body.a_m, body.b_m);
    let (m, inertia) = (body.mass_kg, body.inertia_kgm2);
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
