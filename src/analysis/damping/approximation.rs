//! The car with each `s^α` and `s^β` replaced by Oustaloup's rational filter, as FOMCON or
//! FOTF users build it: how close an integer-order (rational) model comes to the fractional
//! one, measured element by element and on the car's FRF, not assumed.

use crate::model::half_car::{FractionalPowers, HalfCar};
use crate::model::params::ValidParams;
use crate::numerics::oustaloup::{Oustaloup, OustaloupError};
use num_complex::Complex64;
use std::f64::consts::TAU;

/// The default band of the filters, Hz: three decades beyond the FRF's 0.1–30 Hz on each side.
/// Within a decade or two of its ends a filter departs from `s^q` whatever its order: with two
/// decades the car's FRF error stops falling at about 2e−3 from N = 5 on; with three it falls
/// to 3e−4 at N = 10 (measured in the tests).
pub const DEFAULT_BAND_HZ: (f64, f64) = (1e-4, 3e4);

/// The car with rational approximations of its fractional powers.
#[derive(Clone, Debug)]
pub struct RationalCar {
    params: ValidParams,
    car: HalfCar,
    /// `s^α`, or `None` when α = 1 (nothing to approximate).
    alpha: Option<Oustaloup>,
    /// `s^β`, or `None` when β = 1.
    beta: Option<Oustaloup>,
}

impl RationalCar {
    /// The car of `params` with Oustaloup filters of `order` sections per side over `band_hz`.
    ///
    /// # Errors
    /// An order or a band the filter does not accept.
    pub fn new(
        params: &ValidParams,
        order: usize,
        band_hz: (f64, f64),
    ) -> Result<Self, OustaloupError> {
        let band = (TAU * band_hz.0, TAU * band_hz.1);
        let filter = |q: f64| -> Result<Option<Oustaloup>, OustaloupError> {
            if q == 1.0 {
                // Validate the order and band all the same.
                Oustaloup::new(0.5, order, band).map(|_| None)
            } else {
                Oustaloup::new(q, order, band).map(Some)
            }
        };
        Ok(Self {
            params: *params,
            car: HalfCar::new(params),
            alpha: filter(params.alpha)?,
            beta: filter(params.beta)?,
        })
    }

    /// The fractional car's parameters.
    pub fn params(&self) -> &ValidParams {
        &self.params
    }

    /// The approximated car (its elements' constants; its `s^α`, `s^β` come from
    /// [`Self::powers`]).
    pub(crate) fn car(&self) -> &HalfCar {
        &self.car
    }

    /// The approximated powers at `s`: the filters' values in place of `s^α` and `s^β`.
    pub(crate) fn powers(&self, s: Complex64) -> FractionalPowers {
        let power = |filter: &Option<Oustaloup>| filter.as_ref().map_or(s, |f| f.at(s));
        FractionalPowers {
            s_alpha: power(&self.alpha),
            s_beta: power(&self.beta),
        }
    }

    /// All eight FRF entries at `f_hz`, in `FrfEntry::ALL` order.
    pub fn frf_at(&self, f_hz: f64) -> [Complex64; 8] {
        let s = Complex64::new(0.0, TAU * f_hz);
        let [front, rear] = self.car.transfer_with(s, &self.powers(s));
        std::array::from_fn(|i| {
            if i % 2 == 0 {
                front[i / 2]
            } else {
                rear[i / 2]
            }
        })
    }

    /// The relative error of each element's complex stiffness at `f_hz`, `|h (O(iω) − (iω)^q)|
    /// / |k + h (iω)^q|`: front suspension, rear suspension, front tire, rear tire.
    pub fn element_errors(&self, f_hz: f64) -> [f64; 4] {
        let s = Complex64::new(0.0, TAU * f_hz);
        let exact = FractionalPowers::new(s, self.car.alpha, self.car.beta);
        let approximate = self.powers(s);
        let p = &self.params;
        let error = |k: f64, h: f64, exact: Complex64, approximate: Complex64| {
            (h * (approximate - exact)).norm() / (k + h * exact).norm()
        };
        [
            error(p.k2_n_per_m, p.h2, exact.s_alpha, approximate.s_alpha),
            error(p.k4_n_per_m, p.h4, exact.s_alpha, approximate.s_alpha),
            error(p.k1_n_per_m, p.h1, exact.s_beta, approximate.s_beta),
            error(p.k3_n_per_m, p.h3, exact.s_beta, approximate.s_beta),
        ]
    }
}
