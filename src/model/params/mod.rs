//! The one source of truth for every model and simulation parameter.
//!
//! [`Params`] holds the values (SI units, except the speed, which is entered in km/h as the paper
//! does); [`PARAMS`] describes each of them once: its key (used by the CLI flags, URL state and
//! presets), label, symbol, unit, default (paper Table 1 and §4), the range in which the solver
//! accepts it, and the narrower range a slider offers. Everything that lists parameters reads
//! this table instead of keeping a copy of the list. [`Params::validate`] checks a set once and
//! returns the [`ValidParams`] that the solver takes.
//!
//! The table is in `table`, the named options in `choices`, the checks in `validation` and
//! their errors in `error`; every item is re-exported here.

mod body;
mod choices;
mod error;
mod table;
mod validation;

pub use body::LoadedBody;
pub use choices::{ChoiceId, ChoiceSpec, RearInput, RoadClass, RoadProfile, CHOICES};
pub use error::ParamError;
pub use table::{
    ParamGroup, ParamId, ParamSpec, ValidRange, MAX_SAMPLES, PARAMS, SAMPLES_PER_PERIOD_MIN,
};
pub use validation::{InRangeParams, ValidParams};

use table::ParamId as P;

/// All parameters of one run. SI units except [`Params::speed_kmh`].
///
/// The defaults are the paper's (Table 1; A = 0.1 m, l = 5 m, v = 70 km/h, α = β = 0.5) with a
/// 20 s window sampled at 200 Hz.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default)]
pub struct Params {
    /// Suspension fractional order α, in (0, 1].
    pub alpha: f64,
    /// Tire fractional order β, in (0, 1].
    pub beta: f64,
    /// Body mass m, kg.
    pub body_mass_kg: f64,
    /// Body pitch inertia I, kg·m².
    pub inertia_kgm2: f64,
    /// Front axle mass m1, kg.
    pub front_axle_mass_kg: f64,
    /// Rear axle mass m2, kg.
    pub rear_axle_mass_kg: f64,
    /// Front tire stiffness k1, N/m.
    pub k1_n_per_m: f64,
    /// Front suspension stiffness k2, N/m.
    pub k2_n_per_m: f64,
    /// Rear tire stiffness k3, N/m.
    pub k3_n_per_m: f64,
    /// Rear suspension stiffness k4, N/m.
    pub k4_n_per_m: f64,
    /// Front tire damping h1, N·s^β/m.
    pub h1: f64,
    /// Front suspension damping h2, N·s^α/m.
    pub h2: f64,
    /// Rear tire damping h3, N·s^β/m.
    pub h3: f64,
    /// Rear suspension damping h4, N·s^α/m.
    pub h4: f64,
    /// Centre of mass to front axle a, m.
    pub a_m: f64,
    /// Centre of mass to rear axle b, m.
    pub b_m: f64,
    /// Payload m_p carried by the body, kg.
    pub payload_kg: f64,
    /// Payload position x_p forward of the unloaded centre of mass, m.
    pub payload_position_m: f64,
    /// Road amplitude A, m.
    pub amplitude_m: f64,
    /// Road wavelength l, m.
    pub wavelength_m: f64,
    /// Speed v, km/h.
    pub speed_kmh: f64,
    /// Rear-wheel input model.
    pub rear_input: RearInput,
    /// End of the time window, s.
    pub t_end_s: f64,
    /// Output sampling interval, s.
    pub dt_s: f64,
    /// Axis factor kx of a_v (paper eq. 31).
    pub comfort_kx: f64,
    /// Axis factor kz of a_v (paper eq. 31).
    pub comfort_kz: f64,
    /// Passenger distance L from the centre of mass, m.
    pub comfort_length_m: f64,
    /// Seat position d ahead of the centre of mass, m (ISO 2631 vertical acceleration).
    pub seat_offset_m: f64,
    /// Which road profile the car drives over.
    pub road_profile: RoadProfile,
    /// ISO 8608 class of the random road.
    pub road_class: RoadClass,
    /// Seed of the random road's phases (a whole number).
    pub road_seed: f64,
    /// Height of the cosine bump, m (negative: pothole).
    pub bump_height_m: f64,
    /// Length of the cosine bump, m.
    pub bump_length_m: f64,
}

impl Default for Params {
    fn default() -> Self {
        let mut params = Self {
            alpha: 0.0,
            beta: 0.0,
            body_mass_kg: 0.0,
            inertia_kgm2: 0.0,
            front_axle_mass_kg: 0.0,
            rear_axle_mass_kg: 0.0,
            k1_n_per_m: 0.0,
            k2_n_per_m: 0.0,
            k3_n_per_m: 0.0,
            k4_n_per_m: 0.0,
            h1: 0.0,
            h2: 0.0,
            h3: 0.0,
            h4: 0.0,
            a_m: 0.0,
            b_m: 0.0,
            payload_kg: 0.0,
            payload_position_m: 0.0,
            amplitude_m: 0.0,
            wavelength_m: 0.0,
            speed_kmh: 0.0,
            rear_input: RearInput::default(),
            t_end_s: 0.0,
            dt_s: 0.0,
            comfort_kx: 0.0,
            comfort_kz: 0.0,
            comfort_length_m: 0.0,
            seat_offset_m: 0.0,
            road_profile: RoadProfile::default(),
            road_class: RoadClass::default(),
            road_seed: 0.0,
            bump_height_m: 0.0,
            bump_length_m: 0.0,
        };
        for spec in PARAMS {
            params.set(spec.id, spec.default);
        }
        params
    }
}

impl Params {
    /// Speed v in m/s.
    pub fn speed_mps(&self) -> f64 {
        self.speed_kmh / 3.6
    }

    /// Road circular frequency ω = Bv = 2πv/l, rad/s (paper eq. 10–11).
    pub fn excitation_omega_rad_s(&self) -> f64 {
        2.0 * std::f64::consts::PI * self.speed_mps() / self.wavelength_m
    }

    /// Excitation frequency f = v/l, Hz.
    pub fn excitation_hz(&self) -> f64 {
        self.speed_mps() / self.wavelength_m
    }

    /// Phase lead of the paper's rear input, B(a+b), rad (paper eq. 28).
    pub fn rear_phase_rad(&self) -> f64 {
        2.0 * std::f64::consts::PI * (self.a_m + self.b_m) / self.wavelength_m
    }

    /// Time for the rear wheel to reach the front wheel's road, τ = (a+b)/v, s.
    pub fn rear_delay_s(&self) -> f64 {
        (self.a_m + self.b_m) / self.speed_mps()
    }

    /// Undamped wheel-hop frequencies (front, rear) with the body held fixed,
    /// `sqrt((k_tire + k_susp)/m_axle)/2π`, Hz: the fastest free motion of the model.
    pub fn wheel_hop_estimate_hz(&self) -> (f64, f64) {
        let two_pi = 2.0 * std::f64::consts::PI;
        (
            ((self.k1_n_per_m + self.k2_n_per_m) / self.front_axle_mass_kg).sqrt() / two_pi,
            ((self.k3_n_per_m + self.k4_n_per_m) / self.rear_axle_mass_kg).sqrt() / two_pi,
        )
    }

    /// Time the bump takes to pass under one wheel, `L_b / v`, s.
    pub fn bump_duration_s(&self) -> f64 {
        self.bump_length_m / self.speed_mps()
    }

    /// Whether a parameter affects the result under the selected road profile: the
    /// sinusoid's amplitude and wavelength, the random road's seed and the bump's size each
    /// matter only for their own profile.
    pub fn is_used(&self, id: ParamId) -> bool {
        match id {
            ParamId::Amplitude | ParamId::Wavelength => self.road_profile == RoadProfile::Sine,
            ParamId::RoadSeed => self.road_profile == RoadProfile::Random,
            ParamId::BumpHeight | ParamId::BumpLength => self.road_profile == RoadProfile::Bump,
            _ => true,
        }
    }

    /// Whether a choice affects the result: the class only on the random road, and the
    /// rear-input model only on the sinusoid (the random road and the bump always reach the
    /// rear wheel `(a+b)/v` later).
    pub fn choice_is_used(&self, id: ChoiceId) -> bool {
        match id {
            ChoiceId::RoadProfile => true,
            ChoiceId::RoadClass => self.road_profile == RoadProfile::Random,
            ChoiceId::RearInput => self.road_profile == RoadProfile::Sine,
        }
    }

    /// Number of output samples on `[0, t_end]`, both ends included.
    pub fn sample_count(&self) -> usize {
        (self.t_end_s / self.dt_s).round() as usize + 1
    }
}

/// `Params::get` and `Params::set` from one list of which field each [`ParamId`] names.
macro_rules! param_accessors {
    ($($id:ident => $field:ident),* $(,)?) => {
        impl Params {
            /// The value of one parameter.
            pub fn get(&self, id: ParamId) -> f64 {
                match id {
                    $(P::$id => self.$field,)*
                }
            }

            /// Sets one parameter (without validation: call [`Params::validate`]).
            pub fn set(&mut self, id: ParamId, value: f64) {
                match id {
                    $(P::$id => self.$field = value,)*
                }
            }
        }
    };
}

param_accessors! {
    Alpha => alpha,
    Beta => beta,
    BodyMass => body_mass_kg,
    Inertia => inertia_kgm2,
    FrontAxleMass => front_axle_mass_kg,
    RearAxleMass => rear_axle_mass_kg,
    K1 => k1_n_per_m,
    K2 => k2_n_per_m,
    K3 => k3_n_per_m,
    K4 => k4_n_per_m,
    H1 => h1,
    H2 => h2,
    H3 => h3,
    H4 => h4,
    A => a_m,
    B => b_m,
    Payload => payload_kg,
    PayloadPosition => payload_position_m,
    Amplitude => amplitude_m,
    Wavelength => wavelength_m,
    SpeedKmh => speed_kmh,
    TEnd => t_end_s,
    Dt => dt_s,
    ComfortKx => comfort_kx,
    ComfortKz => comfort_kz,
    ComfortLength => comfort_length_m,
    SeatOffset => seat_offset_m,
    RoadSeed => road_seed,
    BumpHeight => bump_height_m,
    BumpLength => bump_length_m,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_are_table_1() {
        let p = Params::default();
        assert_eq!(p.body_mass_kg, 1535.0);
        assert_eq!(p.inertia_kgm2, 17577.0);
        assert_eq!((p.h2, p.h4), (3800.0, 4000.0));
        assert_eq!((p.a_m, p.b_m), (1.3, 1.705));
        assert!(p.validate().is_ok());
        // 70 km/h over 5 m: 3.89 Hz (paper §4.3.1).
        assert!((p.excitation_hz() - 3.888_888_9).abs() < 1e-6);
    }

    #[test]
    fn get_and_set_address_the_same_field() {
        let mut p = Params::default();
        for (i, id) in ParamId::ALL.into_iter().enumerate() {
            p.set(id, i as f64 + 0.25);
        }
        for (i, id) in ParamId::ALL.into_iter().enumerate() {
            assert_eq!(p.get(id), i as f64 + 0.25);
        }
        assert_eq!(p.k3_n_per_m, P::K3 as usize as f64 + 0.25);
    }
}
