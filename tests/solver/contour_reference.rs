//! The default fractional case (α = β = 0.5) against a second, independent inversion of the
//! same transforms: residues plus the branch-cut integral (see `common::contour_reference`).
//! The target is 1e−6 of each quantity's peak, accelerations included, for both rear inputs.

use crate::common::{channels, contour_reference};
use fracride::analysis::response::simulate;
use fracride::{Params, RearInput};

fn check(rear_input: RearInput) {
    let params = Params {
        rear_input,
        ..Params::default()
    };
    let response = simulate(&params).expect("valid parameters");
    // Every sample after t = 0 (where the paper's rear-axle acceleration is unbounded).
    let indices: Vec<usize> = (1..response.t_s.len()).collect();
    let times: Vec<f64> = indices.iter().map(|&k| response.t_s[k]).collect();
    let reference = contour_reference(&params, &times);
    let mut worst: f64 = 0.0;
    for (dof, derivative, name) in channels() {
        let series = response.series(dof, derivative);
        let peak = series.iter().skip(1).fold(0.0_f64, |m, v| m.max(v.abs()));
        let error = indices
            .iter()
            .zip(&reference)
            .map(|(&k, exact)| (series[k] - exact[dof as usize][derivative as usize]).abs())
            .fold(0.0, f64::max);
        let estimate = response.error_estimate[dof as usize][derivative as usize];
        println!(
            "{rear_input:?} {name}: max |NILT − contour| / peak = {:.2e} (solver's estimate {:.2e})",
            error / peak,
            estimate / peak
        );
        // The solver's own error estimate must not promise more than it delivers.
        assert!(
            error <= 10.0 * estimate,
            "{name}: error {error:e} > 10 × estimate {estimate:e}"
        );
        worst = worst.max(error / peak);
    }
    assert!(worst <= 1e-6, "{worst:e}");
}

#[test]
fn paper_rear_input_matches_the_contour_inversion() {
    check(RearInput::PaperPhaseLead);
}

#[test]
fn delayed_rear_input_matches_the_contour_inversion() {
    check(RearInput::Delayed);
}
