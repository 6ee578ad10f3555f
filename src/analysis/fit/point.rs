//! One measured point of the complex stiffness, the unit every data kind is reduced to.

use num_complex::Complex64;
use std::f64::consts::TAU;

/// The fewest frequencies a data set must hold: a model of three parameters needs more than
/// three residual pairs' worth of freedom to give standard errors.
pub const MIN_FREQUENCIES: usize = 3;

/// One measured point of the complex stiffness `K* = K′ + i K″`.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct StiffnessPoint {
    /// Frequency, Hz (positive).
    pub f_hz: f64,
    /// Storage stiffness K′, N/m.
    pub storage_n_per_m: f64,
    /// Loss stiffness K″, N/m.
    pub loss_n_per_m: f64,
}

impl StiffnessPoint {
    /// Angular frequency ω = 2πf, rad/s.
    pub fn omega(&self) -> f64 {
        TAU * self.f_hz
    }

    /// `K′ + i K″`.
    pub fn complex(&self) -> Complex64 {
        Complex64::new(self.storage_n_per_m, self.loss_n_per_m)
    }

    /// `|K*|`, N/m.
    pub fn modulus(&self) -> f64 {
        self.complex().norm()
    }

    /// The loss angle `atan2(K″, K′)`, rad.
    pub fn loss_angle(&self) -> f64 {
        self.loss_n_per_m.atan2(self.storage_n_per_m)
    }
}
