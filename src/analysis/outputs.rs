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
use crate::analysis::response::Response;
use crate::model::half_car::{Derivative, Dof, FractionalPowers, HalfCar, Wheel};
use crate::model::iso2631_weighting::{weighted_accelerations, Weighting};
use crate::model::params::{Params, RearInput, RoadClass};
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

/// How one tire's dynamic load compared with its static load over a record.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct WheelContact {
    /// The wheel.
    pub wheel: Wheel,
    /// Its static load, N (see [`static_tire_load_n`]).
    pub static_n: f64,
    /// The lowest dynamic load of the record (the most unloaded instant), N.
    pub lowest_n: f64,
    /// When the dynamic load was lowest, s.
    pub lowest_t_s: f64,
    /// The first time the dynamic load fell below −(static load), s: there a real tire would
    /// leave the road, since it cannot pull on it. `None` if it never does.
    pub lift_off_t_s: Option<f64>,
}

impl WheelContact {
    /// The factor by which the road input could be scaled before this tire leaves the road:
    /// `static / −lowest`, `+∞` if the dynamic load never falls below zero.
    ///
    /// With zero initial conditions the model is linear in the road input (the sinusoid's
    /// amplitude, the bump's height, the random road's heights), so the whole load record
    /// scales with it and the lowest load is reached at the same instant.
    pub fn road_scale_limit(&self) -> f64 {
        if self.lowest_n < 0.0 {
            self.static_n / -self.lowest_n
        } else {
            f64::INFINITY
        }
    }
}

/// Both tires' contact with the road over a record: whether and when either would leave it,
/// and how much rougher the road could be before one does.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct TireContact {
    /// Front, rear.
    pub wheels: [WheelContact; 2],
}

impl TireContact {
    /// The contact of a record with sample times `t_s` and derived outputs `derived` (in
    /// [`Derived::ALL`] order, as [`derived_series`] gives them).
    ///
    /// The first sample is left out: at `t = 0` the inverse Laplace transform is not
    /// evaluated reliably, and with zero initial conditions the load starts from zero anyway.
    pub fn of(params: &Params, t_s: &[f64], derived: &[Vec<f64>; 4]) -> Self {
        let wheel_contact = |output: Derived| {
            let static_n = static_tire_load_n(params, output.wheel());
            let load = &derived[output as usize];
            let (mut lowest_n, mut lowest_k) = (f64::INFINITY, 0);
            let mut lift_off_k = None;
            for (k, &value) in load.iter().enumerate().skip(1) {
                if value < lowest_n {
                    (lowest_n, lowest_k) = (value, k);
                }
                if lift_off_k.is_none() && value < -static_n {
                    lift_off_k = Some(k);
                }
            }
            let time = |k: usize| t_s.get(k).copied().unwrap_or(0.0);
            WheelContact {
                wheel: output.wheel(),
                static_n,
                // An empty record never loads the tire.
                lowest_n: if lowest_n.is_finite() { lowest_n } else { 0.0 },
                lowest_t_s: time(lowest_k),
                lift_off_t_s: lift_off_k.map(time),
            }
        };
        Self {
            wheels: [
                wheel_contact(Derived::FrontTireLoad),
                wheel_contact(Derived::RearTireLoad),
            ],
        }
    }

    /// Whether a tire would leave the road somewhere in the record.
    pub fn lifts_off(&self) -> bool {
        self.wheels.iter().any(|wheel| wheel.lift_off_t_s.is_some())
    }

    /// The wheel that comes closest to leaving the road (the smaller
    /// [`WheelContact::road_scale_limit`]).
    pub fn closest(&self) -> &WheelContact {
        let [front, rear] = &self.wheels;
        if rear.road_scale_limit() < front.road_scale_limit() {
            rear
        } else {
            front
        }
    }

    /// The largest factor by which the road input could be scaled with both tires staying on
    /// the road over the whole record: `min over wheels of static / max_t(−ΔF(t))`. Below 1 a
    /// tire lifts off at the current input; `+∞` if neither load ever falls below zero. The
    /// largest sinusoid amplitude that keeps both tires on the road is this times the
    /// amplitude (the bump's height likewise, the random road's heights likewise).
    pub fn road_scale_limit(&self) -> f64 {
        self.closest().road_scale_limit()
    }
}

/// The steady-state counterpart of [`TireContact::road_scale_limit`] on the sinusoidal road:
/// the factor by which the amplitude could be scaled before the steady oscillation of a tire
/// load (its amplitude from the FRF at the excitation frequency, with the rear input's phase)
/// reaches the static load, once the start-up transient has died out. `+∞` for a zero
/// amplitude or a load that does not oscillate.
pub fn steady_road_scale_limit(car: &HalfCar, params: &Params) -> f64 {
    let f_hz = params.excitation_hz();
    let per_wheel = derived_frf(params, f_hz, &frf_at(car, f_hz));
    let rear = sine_rear_factor(params);
    [Derived::FrontTireLoad, Derived::RearTireLoad]
        .into_iter()
        .map(|output| {
            let o = output as usize;
            let amplitude_n =
                (per_wheel[2 * o] + per_wheel[2 * o + 1] * rear).norm() * params.amplitude_m.abs();
            if amplitude_n > 0.0 {
                static_tire_load_n(params, output.wheel()) / amplitude_n
            } else {
                f64::INFINITY
            }
        })
        .fold(f64::INFINITY, f64::min)
}

/// The roughest ISO 8608 class whose realization (same seed, same band) keeps both tires on
/// the road, given the current class and its [`TireContact::road_scale_limit`]: each class
/// doubles the heights (four times `Gd`), so the class may rise by `floor(log2(limit))`.
/// `None` if even class A would lift a tire.
pub fn roughest_class_on_road(current: RoadClass, limit: f64) -> Option<RoadClass> {
    if limit.is_nan() || limit <= 0.0 {
        return None;
    }
    if limit.is_infinite() {
        return RoadClass::ALL.last().copied();
    }
    // At exactly the limit the lowest load just touches −(static load): still on the road.
    let index = current as i64 + limit.log2().floor() as i64;
    if index < 0 {
        None
    } else {
        let last = RoadClass::ALL.len() as i64 - 1;
        Some(RoadClass::ALL[index.min(last) as usize])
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
        Self::at_with_powers(car, params, f_hz, |s| {
            FractionalPowers::new(s, params.alpha, params.beta)
        })
    }

    /// The response at `f_hz` when the rear wheel's input is `rear` times the front one's
    /// (`e^{−iωτ}` for the road itself, [`sine_rear_factor`] for the sinusoid's models).
    pub fn with_rear_input(car: &HalfCar, params: &Params, f_hz: f64, rear: Complex64) -> Self {
        Self::with_powers(car, params, f_hz, rear, |s| {
            FractionalPowers::new(s, params.alpha, params.beta)
        })
    }

    /// [`Self::at`] with `s^α`, `s^β` replaced by `powers(s)` (a rational approximation's).
    pub(crate) fn at_with_powers(
        car: &HalfCar,
        params: &Params,
        f_hz: f64,
        powers: impl FnOnce(Complex64) -> FractionalPowers,
    ) -> Self {
        let delay = Complex64::from_polar(1.0, -TAU * f_hz * params.rear_delay_s());
        Self::with_powers(car, params, f_hz, delay, powers)
    }

    fn with_powers(
        car: &HalfCar,
        params: &Params,
        f_hz: f64,
        rear: Complex64,
        powers: impl FnOnce(Complex64) -> FractionalPowers,
    ) -> Self {
        let s = Complex64::new(0.0, TAU * f_hz);
        let powers = powers(s);
        let h = car.transfer_with(s, &powers);
        Self::combine(params, s, &powers, &h, Weighting::all_at(s), rear)
    }

    /// The response from the two receptances `h = [front, rear]` at `s = iω`, with `s^α`,
    /// `s^β` and the ISO weightings at `s` already formed (the random road's quadrature forms
    /// them once per node and reuses them across parameter sets).
    pub(crate) fn combine(
        params: &Params,
        s: Complex64,
        powers: &FractionalPowers,
        h: &[nalgebra::Vector4<Complex64>; 2],
        weightings: [Complex64; 3],
        rear: Complex64,
    ) -> Self {
        let [front_h, rear_h] = h;
        let displacement: [Complex64; 4] = std::array::from_fn(|d| front_h[d] + rear_h[d] * rear);
        let dof = displacement.map(|x| [x, s * x, s * s * x]);
        let per_wheel = derived_receptances(params, powers, h);
        Self {
            dof,
            weighted: weighted_accelerations(weightings, dof[0][2], dof[1][2], params),
            derived: std::array::from_fn(|o| per_wheel[2 * o] + per_wheel[2 * o + 1] * rear),
        }
    }
}

/// The sinusoidal road's rear input relative to the front one, `e^{iψ}`: the paper's phase
/// lead `ψ = B(a+b)`, or for the delayed model `ψ = −ωτ`.
pub fn sine_rear_factor(params: &Params) -> Complex64 {
    let phase = match params.rear_input {
        RearInput::PaperPhaseLead => params.rear_phase_rad(),
        RearInput::Delayed => -params.excitation_omega_rad_s() * params.rear_delay_s(),
    };
    Complex64::from_polar(1.0, phase)
}

/// The derived outputs per unit road input at each wheel, from the eight FRF entries `h` at
/// `f_hz` (order of `FrfEntry::ALL`): `[travel1/z01, travel1/z02, travel2/z01, travel2/z02,
/// load1/z01, load1/z02, load2/z01, load2/z02]`. Travel is `H_zc ∓ (a|b) H_θ − H_axle`; the
/// tire load `−(k + h (iω)^β)(H_axle − 1)` for its own wheel's input, `−(k + h (iω)^β) H_axle`
/// for the other's.
pub fn derived_frf(params: &Params, f_hz: f64, h: &[Complex64; 8]) -> [Complex64; 8] {
    let s = Complex64::new(0.0, TAU * f_hz);
    let powers = FractionalPowers::new(s, params.alpha, params.beta);
    let column = |wheel: usize| nalgebra::Vector4::from_fn(|d, _| h[2 * d + wheel]);
    derived_receptances(params, &powers, &[column(0), column(1)])
}

/// [`derived_frf`] from the two receptances `[front, rear]` and `s^β` already formed.
pub(crate) fn derived_receptances(
    params: &Params,
    powers: &FractionalPowers,
    h: &[nalgebra::Vector4<Complex64>; 2],
) -> [Complex64; 8] {
    let tire_front = params.k1_n_per_m + params.h1 * powers.s_beta;
    let tire_rear = params.k3_n_per_m + params.h3 * powers.s_beta;
    let own = |wheel: usize, own_wheel: usize| if wheel == own_wheel { 1.0 } else { 0.0 };
    let body = params.loaded_body();
    let mut out = [Complex64::new(0.0, 0.0); 8];
    for (wheel, column) in h.iter().enumerate() {
        let (zc, theta) = (column[Dof::Bounce as usize], column[Dof::Pitch as usize]);
        let (z1, z2) = (
            column[Dof::FrontAxle as usize],
            column[Dof::RearAxle as usize],
        );
        out[wheel] = zc - body.a_m * theta - z1;
        out[2 + wheel] = zc + body.b_m * theta - z2;
        out[4 + wheel] = -tire_front * (z1 - own(wheel, 0));
        out[6 + wheel] = -tire_rear * (z2 - own(wheel, 1));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_roughest_class_on_the_road_doubles_the_heights_per_class() {
        // Class C's heights times 0.6: B (half of C's) stays below, C itself does not.
        assert_eq!(
            roughest_class_on_road(RoadClass::C, 0.6),
            Some(RoadClass::B)
        );
        // Exactly at the limit the load only touches −(static load).
        assert_eq!(
            roughest_class_on_road(RoadClass::C, 1.0),
            Some(RoadClass::C)
        );
        assert_eq!(
            roughest_class_on_road(RoadClass::C, 4.1),
            Some(RoadClass::E)
        );
        // A quarter of C's heights is A's.
        assert_eq!(
            roughest_class_on_road(RoadClass::C, 0.3),
            Some(RoadClass::A)
        );
        assert_eq!(roughest_class_on_road(RoadClass::C, 0.2), None);
        assert_eq!(
            roughest_class_on_road(RoadClass::G, 1e9),
            Some(RoadClass::H)
        );
        assert_eq!(roughest_class_on_road(RoadClass::A, f64::NAN), None);
    }

    #[test]
    fn the_scale_limit_is_the_static_load_over_the_deepest_unloading() {
        let params = Params::default();
        let t_s = [0.0, 0.1, 0.2, 0.3];
        let front_static = static_tire_load_n(&params, Wheel::Front);
        let rear_static = static_tire_load_n(&params, Wheel::Rear);
        // The first sample is ignored; the front unloads to half its static load, the rear
        // to twice its own: the rear lifts off (from 0.2 s) and sets the limit, 1/2.
        let derived = [
            vec![0.0; 4],
            vec![0.0; 4],
            vec![-10.0 * front_static, 0.1, -0.5 * front_static, 3.0],
            vec![
                0.0,
                -0.5 * rear_static,
                -1.5 * rear_static,
                -2.0 * rear_static,
            ],
        ];
        let contact = TireContact::of(&params, &t_s, &derived);
        assert_eq!(contact.wheels[0].lift_off_t_s, None);
        assert_eq!(contact.wheels[1].lift_off_t_s, Some(0.2));
        assert_eq!(contact.wheels[1].lowest_t_s, 0.3);
        assert!(contact.lifts_off());
        assert_eq!(contact.closest().wheel, Wheel::Rear);
        assert!((contact.road_scale_limit() - 0.5).abs() < 1e-12);
        assert!((contact.wheels[0].road_scale_limit() - 2.0).abs() < 1e-12);
        let flat = TireContact::of(
            &params,
            &t_s,
            &[vec![0.0; 4], vec![0.0; 4], vec![1.0; 4], vec![0.0; 4]],
        );
        assert_eq!(flat.road_scale_limit(), f64::INFINITY);
        assert!(!flat.lifts_off());
    }
}
