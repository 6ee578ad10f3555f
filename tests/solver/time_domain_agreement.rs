//! The default fractional case (α = β = 0.5): the inverse Laplace result against the
//! independent convolution-quadrature time stepper, which shares no code with it but the
//! parameters. The stepper's error must fall as its step halves, and the inverse Laplace
//! result must lie within the stepper's own (Richardson) error estimate.

use crate::common::{channels, relative_max_error};
use fracride::analysis::crosscheck::time_domain::{simulate_stepped, Scheme};
use fracride::analysis::response::simulate;
use fracride::{Params, RearInput};

/// The stepper's errors at h = dt/2, dt/4, dt/8 and the error of the Richardson extrapolation
/// of the two finest runs for convergence order `order`, per channel, relative to the peak.
fn agreement(rear_input: RearInput, order: i32) -> Vec<(String, [f64; 4])> {
    let params = Params {
        rear_input,
        t_end_s: 10.0,
        ..Params::default()
    };
    let laplace = simulate(&params).expect("valid parameters");
    let substeps = [2, 4, 8];
    let stepped: Vec<_> = substeps
        .iter()
        .map(|&m| simulate_stepped(&params, m, Scheme::Bdf2).expect("valid parameters"))
        .collect();
    let mut out = Vec::new();
    for (dof, derivative, name) in channels() {
        // Skip t = 0 where the paper's rear input makes the rear-axle acceleration unbounded,
        // and the first 0.1 s where a step input lowers the quadrature's order.
        let first = 20;
        let exact = laplace.series(dof, derivative);
        let errors: Vec<f64> = stepped
            .iter()
            .map(|run| relative_max_error(run.series(dof, derivative), exact, first))
            .collect();
        let factor = 2.0_f64.powi(order);
        let extrapolated: Vec<f64> = stepped[2]
            .series(dof, derivative)
            .iter()
            .zip(stepped[1].series(dof, derivative))
            .map(|(fine, coarse)| (factor * fine - coarse) / (factor - 1.0))
            .collect();
        let richardson = relative_max_error(&extrapolated, exact, first);
        println!(
            "{rear_input:?} {name}: stepper error / peak at h = dt/2, dt/4, dt/8: \
             {:.2e} {:.2e} {:.2e}; Richardson (order {order}) {richardson:.2e}",
            errors[0], errors[1], errors[2]
        );
        out.push((name, [errors[0], errors[1], errors[2], richardson]));
    }
    out
}

#[test]
fn delayed_rear_input_agrees_with_the_stepper_to_second_order() {
    for (name, [e2, e4, e8, richardson]) in agreement(RearInput::Delayed, 2) {
        // Second order: each halving divides the error by about four.
        assert!(
            e2 / e4 > 3.5 && e4 / e8 > 3.5,
            "{name}: {e2:e} {e4:e} {e8:e}"
        );
        assert!(
            richardson < e8 / 8.0,
            "{name}: extrapolated {richardson:e} vs {e8:e}"
        );
    }
}

#[test]
fn paper_rear_input_agrees_with_the_stepper_to_first_order() {
    // The paper's rear road height jumps to A sin(B(a+b)) at t = 0: a step input lowers
    // convolution quadrature to first order (Lubich 1986), so each halving halves the error.
    for (name, [e2, e4, e8, _]) in agreement(RearInput::PaperPhaseLead, 1) {
        assert!(
            e2 / e4 > 1.5 && e4 / e8 > 1.5,
            "{name}: {e2:e} {e4:e} {e8:e}"
        );
        assert!(e8 < 1e-2, "{name}: {e8:e}");
    }
}
