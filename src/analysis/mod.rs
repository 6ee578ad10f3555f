//! What is computed from the model: responses and their derived quantities.

pub mod approximation;
pub mod benchmark;
pub mod comfort;
pub mod csv;
pub mod equivalent;
pub mod explore;
pub mod fit;
pub mod frf;
mod grid_tables;
pub mod hysteresis;
pub mod iso2631;
pub mod load;
pub mod modes;
pub mod outputs;
pub mod random_road;
pub mod recompute;
pub mod reproduction;
pub mod response;
pub mod sdof;
mod singular_plan;
pub mod spectrum;
pub mod steady;
pub mod studies;
pub mod time_domain;
pub mod wire;
