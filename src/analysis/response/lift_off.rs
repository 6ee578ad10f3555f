//! Whether a tire would leave the road: its dynamic load against its static load, over a
//! record and in the sinusoid's steady state, and how much rougher the road could be before
//! it does. The linear model keeps the tire on the road; these say where that stops being
//! true.

use crate::analysis::frequency::frf::frf_at;
use crate::analysis::frequency::harmonic::{derived_frf, sine_rear_factor};
use crate::analysis::response::derived::{static_tire_load_n, Derived};
use crate::model::half_car::{HalfCar, Wheel};
use crate::model::params::{Params, RoadClass};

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
    /// [`Derived::ALL`] order, as
    /// [`derived_series`](crate::analysis::response::derived::derived_series) gives them).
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
