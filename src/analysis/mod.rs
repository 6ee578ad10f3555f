//! What is computed from the model: responses and their derived quantities.

pub mod comfort;
pub mod frf;
pub mod modes;
pub mod recompute;
pub mod response;
pub mod spectrum;
