//! The car in the frequency domain: the frequency response functions and their peaks, the
//! complex roots (natural frequencies, damping ratios, mode shapes), amplitude spectra, the
//! sinusoid's steady state, and every output's response to one harmonic of the road.

pub mod frf;
pub mod harmonic;
pub mod modes;
pub mod spectrum;
pub mod steady;
