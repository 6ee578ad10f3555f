//! Independent solutions that the transfer-function method is checked against: a time stepper
//! (BDF2 convolution quadrature) and the three-DOF benchmark's references.

pub mod benchmark;
pub mod time_domain;
