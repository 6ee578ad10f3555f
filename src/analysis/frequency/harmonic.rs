//! Every output's response to one harmonic of the road: the four coordinates and their
//! derivatives, the ISO-weighted accelerations and the derived outputs (suspension travel,
//! dynamic tire load) per unit road height, for the random road's statistics and the derived
//! FRFs.

use crate::model::half_car::{Dof, FractionalPowers, HalfCar};
use crate::model::iso2631_weighting::{weighted_accelerations, Weighting};
use crate::model::params::{Params, RearInput};
use num_complex::Complex64;
use std::f64::consts::TAU;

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
