//! The paper's own studies (the sweeps of its figures) and its claims, each with the number
//! this model gives.

pub mod reproduction;
pub mod studies;
