//! The half car: parameters, the Laplace-domain model and the road.

pub mod half_car;
pub mod iso2631_weighting;
pub mod iso8608;
pub mod params;
pub mod road;
pub mod sine_road;
