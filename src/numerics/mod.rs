//! Numerical building blocks with no knowledge of the vehicle.

pub mod fractional;
pub mod nilt;
pub mod oustaloup;
pub mod quadrature;
pub mod series;
pub mod signal;
