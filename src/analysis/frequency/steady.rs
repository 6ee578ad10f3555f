//! The exact steady state on the sinusoidal road: every output's amplitude from the FRF at the
//! excitation frequency `ω = Bv`, with the selected rear-input model.
//!
//! Once the start-up transient has died out each output is `Im[g e^{iωt}]` (the road is
//! `A sin ωt` under the front wheel) with `g = A (H_front(iω) + H_rear(iω) e^{iψ})`, where `ψ`
//! is the rear input's phase relative to the front one. Its amplitude is `|g|` and its RMS
//! `|g|/√2`, exactly: no time grid, no sampling, no window. The maps, the studies'
//! steady amplitudes and the experiments all read them from here.

use crate::analysis::frequency::harmonic::{derived_receptances, sine_rear_factor};

use crate::analysis::response::derived::{static_tire_load_n, Derived};
use crate::model::half_car::{Derivative, Dof, FractionalPowers, HalfCar, Wheel};
use crate::model::iso2631_weighting::{weighted_accelerations, WeightedChannel, Weighting};
use crate::model::params::{ParamError, Params};
use nalgebra::Vector4;
use num_complex::Complex64;
use std::f64::consts::{SQRT_2, TAU};

/// The steady state of one car on its sinusoidal road: the receptances at `s = iω`, from
/// which each output's complex amplitude `g` is formed when it is asked for (a map pixel asks
/// for one output; forming all of them would cost several times more).
#[derive(Clone, Copy, Debug)]
pub struct SteadyState {
    /// The excitation frequency `v/l`, Hz.
    pub excitation_hz: f64,
    s: Complex64,
    /// The rear input relative to the front one, `e^{iψ}`.
    rear: Complex64,
    amplitude_m: f64,
    /// `[front, rear]` receptances (the FRF's two columns).
    h: [Vector4<Complex64>; 2],
    powers: FractionalPowers,
}

impl SteadyState {
    /// The steady state of `car` (built from `params`) on `params`' sinusoidal road.
    pub fn of(car: &HalfCar, params: &Params) -> Self {
        let excitation_hz = params.excitation_hz();
        let s = Complex64::new(0.0, TAU * excitation_hz);
        let powers = FractionalPowers::new(s, params.alpha, params.beta);
        Self {
            excitation_hz,
            s,
            rear: sine_rear_factor(params),
            amplitude_m: params.amplitude_m,
            h: car.transfer_with(s, &powers),
            powers,
        }
    }

    /// The complex amplitude `g` of one coordinate's displacement (m, rad).
    pub fn gain(&self, dof: Dof) -> Complex64 {
        let d = dof as usize;
        (self.h[0][d] + self.h[1][d] * self.rear) * self.amplitude_m
    }

    /// The amplitude of one coordinate or its derivative, m, rad, m/s, ….
    pub fn amplitude(&self, dof: Dof, derivative: Derivative) -> f64 {
        // |g| by a square root, not `hypot`: a map asks for it at every pixel, and no gain
        // comes near the range where squaring would overflow.
        self.gain(dof).norm_sqr().sqrt() * self.s.im.powi(derivative as i32)
    }

    /// The amplitude of a suspension travel (m) or a dynamic tire load (N).
    pub fn derived_amplitude(&self, output: Derived, params: &Params) -> f64 {
        let per_wheel = derived_receptances(params, &self.powers, &self.h);
        let o = output as usize;
        ((per_wheel[2 * o] + per_wheel[2 * o + 1] * self.rear) * self.amplitude_m).norm()
    }

    /// The RMS of an ISO 2631 weighted acceleration, `|W(iω) a|/√2`.
    pub fn weighted_rms(&self, channel: WeightedChannel, params: &Params) -> f64 {
        let acceleration = |dof| self.gain(dof) * self.s * self.s;
        let weighted = weighted_accelerations(
            Weighting::all_at(self.s),
            acceleration(Dof::Bounce),
            acceleration(Dof::Pitch),
            params,
        );
        weighted[channel as usize].norm() / SQRT_2
    }

    /// The paper's `a_v` (eq. 31) in the steady state: the RMS of
    /// `sqrt(kx² L² θ''² + kz² zc''²)` over a period, `sqrt((kx L |θ''|)² + (kz |zc''|)²)/√2`.
    pub fn paper_av_mps2(&self, params: &Params) -> f64 {
        let pitch = params.comfort_kx
            * params.comfort_length_m
            * self.amplitude(Dof::Pitch, Derivative::Acceleration);
        let bounce = params.comfort_kz * self.amplitude(Dof::Bounce, Derivative::Acceleration);
        pitch.hypot(bounce) / SQRT_2
    }

    /// The ISO 2631 overall total `sqrt(kx² a_wx² + kz² a_wz²)` of the weighted RMS values.
    pub fn iso_total_mps2(&self, params: &Params) -> f64 {
        (params.comfort_kx * self.weighted_rms(WeightedChannel::ForeAft, params))
            .hypot(params.comfort_kz * self.weighted_rms(WeightedChannel::SeatVertical, params))
    }

    /// A tire's dynamic load amplitude over its static load: at 1 or more the tire leaves
    /// the road once per period (the linear model does not).
    pub fn tire_load_ratio(&self, params: &Params, wheel: Wheel) -> f64 {
        let output = match wheel {
            Wheel::Front => Derived::FrontTireLoad,
            Wheel::Rear => Derived::RearTireLoad,
        };
        self.derived_amplitude(output, params) / static_tire_load_n(params, wheel)
    }
}

/// The complex steady-state gains `g` of the four coordinates (m, rad).
pub fn steady_state_gains(car: &HalfCar, params: &Params) -> [Complex64; 4] {
    let steady = SteadyState::of(car, params);
    Dof::ALL.map(|dof| steady.gain(dof))
}

/// The steady-state amplitudes `|g|` of the four coordinates (m, rad), for parameters not yet
/// checked (the app's experiments try values of their own).
///
/// # Errors
/// The first parameter outside its range, as [`Params::validate`] reports it.
pub fn steady_state_amplitudes(params: &Params) -> Result<[f64; 4], ParamError> {
    let params = params.validate()?;
    Ok(steady_state_gains(&HalfCar::new(&params), &params).map(|gain| gain.norm()))
}
