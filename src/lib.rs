//! # fracride
//!
//! The 4-DOF half car with fractional Kelvin elements in the suspensions (order α) and the
//! tires (order β) of Su, Xie & Li, *Analysis of Vehicle Vibration Considering Fractional
//! Damping in Suspensions and Tires*, Fractal Fract. 2025, 9, 620, solved by the
//! transfer-function method: `X(s) = M(s)⁻¹F(s)` and an FFT-based numerical inverse Laplace
//! transform.
//!
//! - [`model`]: parameters (the one source of truth), the dynamic-stiffness matrix, the road.
//! - [`numerics`]: the inverse Laplace transform, power series, root finding, convolution
//!   quadrature weights.
//! - [`analysis`]: time responses, FRF and natural frequencies, spectra, ride comfort, the
//!   fractional Kelvin element, the validation benchmark and an independent time stepper.
//!
//! The core knows nothing of any user interface; it builds the same on wasm and natively.
//!
//! ```
//! use fracride::{analysis::response::simulate, model::half_car::Dof, Params, Derivative};
//! let params = Params { t_end_s: 5.0, ..Params::default() };
//! let response = simulate(&params).unwrap();
//! let bounce = response.series(Dof::Bounce, Derivative::Displacement);
//! assert_eq!(bounce.len(), 1001);
//! assert!(bounce.iter().all(|z| z.abs() < 0.5));
//! ```

#![forbid(unsafe_code)]
#![warn(missing_docs)]

pub mod analysis;
#[cfg(feature = "app")]
pub mod app;
pub mod model;
pub mod numerics;

pub use analysis::response::Response;
pub use model::half_car::Derivative;
pub use model::params::{
    ChoiceId, InRangeParams, ParamError, ParamId, Params, RearInput, RoadClass, RoadProfile,
    ValidParams, CHOICES, PARAMS,
};
