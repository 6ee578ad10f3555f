//! What the fractional element does as a damper: its force–displacement loop, the viscous
//! element that matches it, rational (Oustaloup) approximations of `s^α`, one mass on one
//! element in closed form, and how the car's damping holds up under load.

pub mod approximation;
pub mod equivalent;
pub mod hysteresis;
pub mod load;
pub mod sdof;
