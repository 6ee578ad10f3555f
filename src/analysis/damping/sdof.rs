//! One mass on one fractional Kelvin element, driven at its base: the CRONE idea in its pure
//! form.
//!
//! A mass `M` on `k + h s^ν` whose base moves by `y(t)` has the transmissibility
//!
//! ```text
//! X(s) / Y(s) = (k + h s^ν) / (M s² + k + h s^ν).
//! ```
//!
//! With no spring (`k = 0`) the characteristic equation `M s² + h s^ν = 0` gives
//! `s^{2−ν} = −h/M`: the roots lie at the angle `π/(2−ν)` from the positive real axis for every
//! mass, so the damping ratio `ζ = −cos(π/(2−ν))` (½ at ν = ½) does not depend on the load, and
//! the response to a unit base step, `1 − E_{2−ν}(−(h/M) t^{2−ν})` with `E` the Mittag-Leffler
//! function, is one curve of `ω_u t` with `ω_u = (h/M)^{1/(2−ν)}`. A dashpot and a spring
//! (ν = 1) have `ζ = h / (2 √(k M))`, which falls as the mass grows.
//!
//! The objection: an element without a spring carries no static load. Under a weight `W` a
//! springpot alone creeps, `x(t) = W t^ν / (h Γ(1+ν))`, without bound; a suspension needs
//! `k > 0`, and then the element behaves as a springpot only above the corner frequency
//! `ω_c = (k/h)^{1/ν}`, where `h ω^ν` outgrows `k`.

use crate::numerics::nilt::{Nilt, NiltGrid};
use num_complex::Complex64;
use rustfft::FftPlanner;

/// A mass on a fractional Kelvin element.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Sdof {
    /// The mass `M`, kg.
    pub mass_kg: f64,
    /// The spring `k`, N/m.
    pub k_n_per_m: f64,
    /// The coefficient `h` of `h s^ν`, N·s^ν/m.
    pub h: f64,
    /// The order `ν`, in (0, 1].
    pub order: f64,
}

/// What is wrong with a single-mass problem.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum SdofError {
    /// A value outside its range.
    #[error("{name} = {value} is outside its valid range {range}")]
    OutOfRange {
        /// The flag's name.
        name: &'static str,
        /// The value given.
        value: f64,
        /// Where it must lie.
        range: &'static str,
    },
    /// The time grid asks for more samples than one inversion computes.
    #[error("t-end / dt = {0} samples is more than the 1048576 one run computes")]
    TooManySamples(f64),
}

/// The most samples of one step response.
const MAX_SAMPLES: f64 = 1_048_576.0;

/// The aliasing error of the inversion (as the car's responses use).
const ALIASING_ERROR: f64 = 1e-10;

impl Sdof {
    /// A checked single-mass problem: `M > 0`, `k ≥ 0`, `h > 0`, `ν ∈ (0, 1]`.
    ///
    /// # Errors
    /// The first value outside its range.
    pub fn new(mass_kg: f64, k_n_per_m: f64, h: f64, order: f64) -> Result<Self, SdofError> {
        let check = |name, value: f64, ok: bool, range| {
            if ok && value.is_finite() {
                Ok(())
            } else {
                Err(SdofError::OutOfRange { name, value, range })
            }
        };
        check(
            "mass",
            mass_kg,
            mass_kg > 0.0 && mass_kg <= 1e6,
            "(0, 1e6] kg",
        )?;
        check(
            "k",
            k_n_per_m,
            (0.0..=1e9).contains(&k_n_per_m),
            "[0, 1e9] N/m",
        )?;
        check("h", h, h > 0.0 && h <= 1e9, "(0, 1e9] N·s^ν/m")?;
        check("order", order, order > 0.0 && order <= 1.0, "(0, 1]")?;
        Ok(Self {
            mass_kg,
            k_n_per_m,
            h,
            order,
        })
    }

    /// The same element under the mass `mass_kg`.
    pub fn with_mass(&self, mass_kg: f64) -> Self {
        Self { mass_kg, ..*self }
    }

    /// `k + h s^ν` on the principal branch.
    fn stiffness(&self, s: Complex64) -> Complex64 {
        self.k_n_per_m + self.h * s.powf(self.order)
    }

    /// The transmissibility `X/Y` at `s`.
    pub fn transmissibility(&self, s: Complex64) -> Complex64 {
        let element = self.stiffness(s);
        element / (self.mass_kg * s * s + element)
    }

    /// The unit frequency `ω_u = (h/M)^{1/(2−ν)}`, rad/s: the time scale of the springless
    /// element's step response.
    pub fn unit_frequency_rad_s(&self) -> f64 {
        (self.h / self.mass_kg).powf(1.0 / (2.0 - self.order))
    }

    /// The time scale a step response is drawn on: `ω_u` without a spring, the undamped
    /// `√(k/M)` with one, rad/s.
    pub fn time_scale_rad_s(&self) -> f64 {
        if self.k_n_per_m > 0.0 {
            (self.k_n_per_m / self.mass_kg).sqrt()
        } else {
            self.unit_frequency_rad_s()
        }
    }

    /// The corner `ω_c = (k/h)^{1/ν}`, rad/s, above which `h ω^ν` exceeds `k` (0 without a
    /// spring).
    pub fn corner_rad_s(&self) -> f64 {
        (self.k_n_per_m / self.h).powf(1.0 / self.order)
    }

    /// The root of `M s² + k + h s^ν` in the upper half plane of the principal sheet, by
    /// Newton's method from a seed at `√(k/M) + ω_u`, two thirds of the way to the negative
    /// axis; `None` if it does not converge there (an overdamped element, ν = 1, has its
    /// roots on the negative real axis).
    pub fn root(&self) -> Option<Complex64> {
        let magnitude = (self.k_n_per_m / self.mass_kg).sqrt() + self.unit_frequency_rad_s();
        let mut s = Complex64::from_polar(magnitude, 0.6 * std::f64::consts::PI);
        for _ in 0..200 {
            let value = self.mass_kg * s * s + self.stiffness(s);
            let slope = 2.0 * self.mass_kg * s + self.h * self.order * s.powf(self.order - 1.0);
            let mut step = value / slope;
            // Damp long steps so that an iterate cannot jump across the branch cut.
            let limit = 0.5 * s.norm();
            if step.norm() > limit {
                step *= limit / step.norm();
            }
            s -= step;
            if !s.is_finite() || s.im <= 0.0 {
                return None;
            }
            if step.norm() <= 1e-15 * s.norm() {
                return Some(s);
            }
        }
        None
    }

    /// The damping ratio `−Re s / |s|` of [`Sdof::root`].
    pub fn zeta(&self) -> Option<f64> {
        self.root().map(|s| -s.re / s.norm())
    }

    /// The displacement of the mass after a unit step of its base at `t = 0`, at
    /// `t = 0, dt, …, t_end`: `L⁻¹[X/Y (s) / s]` by the FFT-based inversion.
    ///
    /// # Errors
    /// A window or step that is not positive, or more than 2^20 samples.
    pub fn step_response(&self, t_end: f64, dt: f64) -> Result<Vec<(f64, f64)>, SdofError> {
        if !(t_end > 0.0 && t_end <= 1e6) {
            return Err(SdofError::OutOfRange {
                name: "t-end",
                value: t_end,
                range: "(0, 1e6] s",
            });
        }
        if !(dt > 0.0 && dt <= t_end) {
            return Err(SdofError::OutOfRange {
                name: "dt",
                value: dt,
                range: "(0, t-end] s",
            });
        }
        let samples = t_end / dt;
        if samples > MAX_SAMPLES {
            return Err(SdofError::TooManySamples(samples));
        }
        let steps = samples.round() as usize;
        let grid = NiltGrid::covering(t_end, dt, ALIASING_ERROR);
        let mut planner = FftPlanner::new();
        let mut nilt = Nilt::new(grid, &mut planner);
        let mut transform: Vec<Complex64> = (0..grid.sample_count())
            .map(|n| {
                let s = grid.node(n);
                self.transmissibility(s) / s
            })
            .collect();
        let mut values = nilt.invert(&mut transform, steps + 1).values;
        // The series is least accurate at t = 0, where its value is known: by the initial-value
        // theorem x(0⁺) = lim s·X(s) = lim X/Y = 0, since X/Y falls as s^{ν−2} (the mass cannot
        // move at once).
        if let Some(first) = values.first_mut() {
            *first = 0.0;
        }
        Ok(values
            .iter()
            .enumerate()
            .map(|(k, &x)| (k as f64 * dt, x))
            .collect())
    }
}
