//! α = β = 1: the fractional model becomes an ordinary viscous half car, integrated here as
//! an ODE by RK4. The inverse Laplace result must match it to 1e−6 of each quantity's peak.

use crate::common::{channels, integer_order_reference, relative_max_error};
use fracride::analysis::response::simulate;
use fracride::{Params, RearInput};

fn check(rear_input: RearInput) {
    let params = Params {
        alpha: 1.0,
        beta: 1.0,
        rear_input,
        ..Params::default()
    };
    let response = simulate(&params).expect("valid parameters");
    let reference = integer_order_reference(&params, 20);
    let mut worst: f64 = 0.0;
    for (dof, derivative, name) in channels() {
        let numerical = response.series(dof, derivative);
        let exact = &reference[dof as usize][derivative as usize];
        // Under the paper's input the rear-axle acceleration holds an impulse at t = 0.
        let first = usize::from(response.unbounded_at_zero.contains(&(dof, derivative)));
        let error = relative_max_error(numerical, exact, first);
        println!(
            "{:?} {name}: max error / peak = {error:.2e} at sample {}",
            rear_input,
            crate::common::argmax_error(&numerical[first..], &exact[first..]) + first
        );
        worst = worst.max(error);
    }
    assert!(worst <= 1e-6, "worst relative error {worst:e}");
}

#[test]
fn paper_rear_input_matches_the_ode() {
    check(RearInput::PaperPhaseLead);
}

#[test]
fn delayed_rear_input_matches_the_ode() {
    check(RearInput::Delayed);
}
