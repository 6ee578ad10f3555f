//! The names of the half car's channels on axes and captions, and where a channel's plot
//! starts.

use crate::analysis::recompute::Analysis;
use crate::model::half_car::Dof;
use crate::Derivative;

/// Short symbol of a degree of freedom for axis titles.
pub fn symbol(dof: Dof) -> &'static str {
    ["zc", "θ", "z1", "z2"][dof as usize]
}

/// `zc`, `zc'` or `zc''`.
pub fn channel_name(dof: Dof, derivative: Derivative) -> String {
    let primes = ["", "'", "''"][derivative as usize];
    format!("{}{primes}", symbol(dof))
}

/// The name of a derivative on the time view's switch.
pub fn derivative_label(derivative: Derivative) -> &'static str {
    match derivative {
        Derivative::Displacement => "Displacement",
        Derivative::Velocity => "Velocity",
        Derivative::Acceleration => "Acceleration",
    }
}

/// The first sample worth plotting: 1 for a channel that is unbounded at t = 0.
pub fn first_sample(analysis: &Analysis, dof: Dof, derivative: Derivative) -> usize {
    usize::from(
        analysis
            .response
            .unbounded_at_zero
            .contains(&(dof, derivative)),
    )
}
