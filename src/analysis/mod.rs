//! What is computed from the model: responses and their derived quantities, one folder per
//! concept.
//!
//! - [`response`]: the time response by inverse Laplace transform, its derived outputs
//!   (suspension travel, tire load) and the tires' contact with the road;
//! - [`frequency`]: the FRF, the natural frequencies and modes, spectra, the steady state and
//!   the response to one harmonic;
//! - [`comfort`]: the paper's running a_v, ISO 2631-1 and the random road's exact statistics;
//! - [`damping`]: the fractional element's hysteresis, its viscous equivalent, rational
//!   approximations, one mass on one element, and the car under load;
//! - [`explore`]: maps and trade-offs over two parameters, and batch runs;
//! - [`fit`]: fractional models fitted to measured data;
//! - [`crosscheck`]: the independent time stepper and the 3-DOF benchmark;
//! - [`paper`]: the paper's studies and its claims;
//! - [`recompute`]: everything the app shows for one parameter set, from one call;
//! - [`io`]: CSV tables and the compact wire format.

pub mod comfort;
pub mod crosscheck;
pub mod damping;
pub mod explore;
pub mod fit;
pub mod frequency;
pub mod io;
pub mod paper;
pub mod recompute;
pub mod response;
