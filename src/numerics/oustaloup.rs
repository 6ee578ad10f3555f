//! Oustaloup's recursive approximation of `s^q` (0 < q < 1) by a rational function over a
//! frequency band, as FOMCON and FOTF build it:
//! `s^q ≈ ω_h^q Π_{k=−N}^{N} (s + ω'_k)/(s + ω_k)` with the zeros and poles spread evenly in
//! `log ω` over `[ω_b, ω_h]`: `ω'_k = ω_b (ω_h/ω_b)^{(k+N+(1−q)/2)/(2N+1)}` and
//! `ω_k = ω_b (ω_h/ω_b)^{(k+N+(1+q)/2)/(2N+1)}`. Inside the band its phase ripples about
//! `qπ/2`, and within about a decade of either end it departs from `s^q` by degrees whatever
//! `N`: a band reaching a decade or two beyond the frequencies of interest is the usual choice.
//! Outside the band it tends to a constant.

use num_complex::Complex64;

/// The most sections per side `N` accepted: `2N + 1` pole–zero pairs per element.
pub const MAX_ORDER: usize = 50;

/// An Oustaloup filter approximating `s^q`.
#[derive(Clone, Debug, PartialEq)]
pub struct Oustaloup {
    /// The order `q`.
    pub q: f64,
    /// Sections per side, `N` (the filter has `2N + 1` zeros and poles).
    pub order: usize,
    /// The band `[ω_b, ω_h]`, rad/s.
    pub band_rad_s: (f64, f64),
    gain: f64,
    zeros: Vec<f64>,
    poles: Vec<f64>,
}

/// Why no filter can be formed.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum OustaloupError {
    /// `N` outside `[1, MAX_ORDER]`.
    #[error("Oustaloup order N = {0}: valid range [1, {MAX_ORDER}]")]
    Order(usize),
    /// A band that is empty or not inside (0, ∞).
    #[error("Oustaloup band {0}..{1} rad/s: need 0 < ω_b < ω_h < ∞")]
    Band(f64, f64),
}

impl Oustaloup {
    /// The filter of order `q` with `order` sections per side over `band_rad_s`.
    ///
    /// # Errors
    /// An order outside `[1, MAX_ORDER]`, or a band that is not `0 < ω_b < ω_h < ∞`.
    pub fn new(q: f64, order: usize, band_rad_s: (f64, f64)) -> Result<Self, OustaloupError> {
        let (low, high) = band_rad_s;
        if !(1..=MAX_ORDER).contains(&order) {
            return Err(OustaloupError::Order(order));
        }
        if !(low.is_finite() && high.is_finite() && low > 0.0 && high > low) {
            return Err(OustaloupError::Band(low, high));
        }
        let n = order as f64;
        let ratio = high / low;
        let spread = |shift: f64| -> Vec<f64> {
            (0..=2 * order)
                .map(|j| low * ratio.powf((j as f64 + shift) / (2.0 * n + 1.0)))
                .collect()
        };
        Ok(Self {
            q,
            order,
            band_rad_s,
            gain: high.powf(q),
            zeros: spread((1.0 - q) / 2.0),
            poles: spread((1.0 + q) / 2.0),
        })
    }

    /// The high-frequency gain `ω_h^q`.
    pub fn gain(&self) -> f64 {
        self.gain
    }

    /// The zeros' magnitudes `ω'_k`, rad/s, ascending (the zeros are at `s = −ω'_k`).
    pub fn zeros(&self) -> &[f64] {
        &self.zeros
    }

    /// The poles' magnitudes `ω_k`, rad/s, ascending, each above its zero.
    pub fn poles(&self) -> &[f64] {
        &self.poles
    }

    /// The filter's value at `s`.
    pub fn at(&self, s: Complex64) -> Complex64 {
        self.zeros
            .iter()
            .zip(&self.poles)
            .fold(Complex64::new(self.gain, 0.0), |value, (&zero, &pole)| {
                value * (s + zero) / (s + pole)
            })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn inside_the_band_it_approximates_the_power_and_improves_with_the_order() {
        // Near the band's edges the phase is off by degrees whatever N: the band reaches two
        // decades beyond the frequencies that are checked.
        let q = 0.5;
        let band = (1e-3, 1e5);
        let mut previous = f64::INFINITY;
        for order in 1..=8 {
            let filter = Oustaloup::new(q, order, band).unwrap();
            // The worst relative error over the inner two decades.
            let worst = (0..=200)
                .map(|j| 1.0 * 100f64.powf(j as f64 / 200.0))
                .map(|omega| {
                    let s = Complex64::new(0.0, omega);
                    let exact = s.powf(q);
                    (filter.at(s) - exact).norm() / exact.norm()
                })
                .fold(0.0, f64::max);
            assert!(worst < previous, "N = {order}: {worst} after {previous}");
            previous = worst;
        }
        assert!(previous < 1e-3, "{previous}");
        assert!(Oustaloup::new(q, 0, band).is_err());
        assert!(Oustaloup::new(q, 3, (1.0, 1.0)).is_err());
    }
}
