//! Paper §3.5, Figure 8: the 3-DOF free vibration through the same inverse Laplace transform,
//! against its analytic modal solution.

use fracride::analysis::crosscheck::benchmark::{modal_solution, run};

#[test]
fn inverse_laplace_matches_the_modal_solution_to_1e_8() {
    let result = run(50.0, 0.01);
    println!(
        "3-DOF benchmark: max |x − x_exact| over 0–50 s = {:.2e}",
        result.max_error
    );
    assert_eq!(result.t_s.len(), 5001);
    assert!(result.max_error <= 1e-8, "{:e}", result.max_error);
}

#[test]
fn modal_solution_has_the_published_frequencies_and_coefficients() {
    // docs/model.md: 0.35597, 1.12807, 1.76089 rad/s; coefficients (4 digits) with the paper's
    // 0.0595 and 0.1059 typos corrected to 0.0585 and 0.1095; det = 2s⁶ + 9s⁴ + 9s² + 1.
    let (omegas, coefficients) = modal_solution();
    for (w, expected) in omegas.iter().zip([0.35597, 1.12807, 1.76089]) {
        assert!((w - expected).abs() < 1e-5, "{w}");
        let s2 = -w * w;
        let det = 2.0 * s2.powi(3) + 9.0 * s2 * s2 + 9.0 * s2 + 1.0;
        assert!(det.abs() < 1e-12);
    }
    let published = [
        [0.0585, 0.1095, 0.1467],
        [0.5070, 0.3688, -0.2387],
        [0.4346, -0.4783, 0.0920],
    ];
    for (mode, row) in published.iter().enumerate() {
        for (dof, value) in row.iter().enumerate() {
            assert!(
                (coefficients[mode][dof] - value).abs() < 1.5e-4,
                "{mode} {dof}"
            );
        }
    }
    // x(0) = [1, 0, 0]: the coefficients sum to the initial displacement.
    let x0 = coefficients[0] + coefficients[1] + coefficients[2];
    assert!((x0 - nalgebra::Vector3::new(1.0, 0.0, 0.0)).norm() < 1e-14);
}
