//! The paper's validation benchmark (§3.5, Figure 8): free vibration of the 3-DOF system
//! `M x'' + K x = 0`, `M = diag(1, 1, 2)`, `K = [[2, −1, 0], [−1, 2, −1], [0, −1, 1]]`,
//! `x(0) = [1, 0, 0]`, `x'(0) = 0`, through the same inverse Laplace transform as the half car,
//! beside its analytic modal solution.

use crate::numerics::nilt::{Nilt, NiltGrid};
use crate::numerics::series::{PowerSeries, SingularPart};
use nalgebra::{Matrix3, SymmetricEigen, Vector3};
use num_complex::Complex64;
use rustfft::FftPlanner;

/// The benchmark's mass matrix.
pub fn mass() -> Matrix3<f64> {
    Matrix3::from_diagonal(&Vector3::new(1.0, 1.0, 2.0))
}

/// The benchmark's stiffness matrix.
pub fn stiffness() -> Matrix3<f64> {
    Matrix3::new(2.0, -1.0, 0.0, -1.0, 2.0, -1.0, 0.0, -1.0, 1.0)
}

/// The initial displacement.
pub fn initial_displacement() -> Vector3<f64> {
    Vector3::new(1.0, 0.0, 0.0)
}

/// The modal solution `x(t) = Σ_j c_j cos(ω_j t)` with `c_j = φ_j φ_jᵀ M x(0)` (M-normalised
/// modes): the natural frequencies `ω_j`, rad/s, ascending, and the coefficient vectors.
pub fn modal_solution() -> ([f64; 3], [Vector3<f64>; 3]) {
    let m = mass();
    let inv_sqrt = m.map_diagonal(|v| 1.0 / v.sqrt());
    let d = Matrix3::from_diagonal(&inv_sqrt);
    let eigen = SymmetricEigen::new(d * stiffness() * d);
    let mut order: Vec<usize> = (0..3).collect();
    order.sort_by(|&i, &j| eigen.eigenvalues[i].total_cmp(&eigen.eigenvalues[j]));
    let x0 = initial_displacement();
    let omegas = order.map_array(|i| eigen.eigenvalues[i].sqrt());
    let coefficients = order.map_array(|i| {
        let phi = d * eigen.eigenvectors.column(i);
        phi * (phi.transpose() * m * x0)[0]
    });
    (omegas, coefficients)
}

trait MapArray {
    fn map_array<T>(&self, f: impl Fn(usize) -> T) -> [T; 3];
}

impl MapArray for Vec<usize> {
    fn map_array<T>(&self, f: impl Fn(usize) -> T) -> [T; 3] {
        [f(self[0]), f(self[1]), f(self[2])]
    }
}

/// The benchmark on `t = 0, dt, …, t_end`: numerical and exact.
#[derive(Clone, Debug, PartialEq)]
pub struct BenchmarkResult {
    /// Sample times, s.
    pub t_s: Vec<f64>,
    /// `x_i(t)` by the inverse Laplace transform of `X(s) = (Ms² + K)⁻¹ M s x(0)`.
    pub numerical: [Vec<f64>; 3],
    /// `x_i(t)` from the modal sum.
    pub exact: [Vec<f64>; 3],
    /// `max |numerical − exact|` over all samples and coordinates.
    pub max_error: f64,
}

/// Runs the benchmark. `X(s)` decays like `s^{−1}` (the initial displacement is a jump at
/// `t = 0`), so, as for the half car, its expansion `Σ_k (−M⁻¹K)^k x(0) s^{−2k−1}` is fitted
/// and subtracted in closed form before the FFT inversion.
pub fn run(t_end: f64, dt: f64) -> BenchmarkResult {
    let len = (t_end / dt).round() as usize + 1;
    let grid = NiltGrid::covering(t_end, dt, 1e-10);
    let (m, k, x0) = (mass(), stiffness(), initial_displacement());
    let lambda = 1.0;
    let floor = -6.0;
    let m_inv_k = m.try_inverse().unwrap_or_else(Matrix3::identity) * k;
    let mut parts: Vec<SingularPart> = Vec::new();
    for i in 0..3 {
        let mut expansion = PowerSeries::zero();
        let mut vector = x0;
        let mut exponent = -1.0;
        while exponent > floor - 1.0 {
            expansion.add_term(exponent, vector[i]);
            vector = -m_inv_k * vector;
            exponent -= 2.0;
        }
        parts.push(SingularPart::fit(&expansion, lambda, floor));
    }
    let mc = m.map(|v| Complex64::new(v, 0.0));
    let kc = k.map(|v| Complex64::new(v, 0.0));
    let x0c = x0.map(|v| Complex64::new(v, 0.0));
    let mut samples = vec![vec![Complex64::new(0.0, 0.0); grid.sample_count()]; 3];
    // `n` is the node number (it gives s), not just an index into `samples`.
    #[allow(clippy::needless_range_loop)]
    for n in 0..grid.sample_count() {
        let s = grid.node(n);
        let x = (mc * (s * s) + kc)
            .lu()
            .solve(&(mc * x0c * s))
            .unwrap_or_else(Vector3::zeros);
        let log_shifted = (s + lambda).ln();
        for i in 0..3 {
            samples[i][n] = x[i] - parts[i].eval_with_log(log_shifted);
        }
    }
    let mut planner = FftPlanner::new();
    let mut nilt = Nilt::new(grid, &mut planner);
    let t_s: Vec<f64> = (0..len).map(|j| j as f64 * dt).collect();
    let numerical: [Vec<f64>; 3] = std::array::from_fn(|i| {
        let inverted = nilt.invert(&mut samples[i], len);
        inverted
            .values
            .iter()
            .zip(&t_s)
            .map(|(value, &t)| value + parts[i].original(t))
            .collect()
    });
    let (omegas, coefficients) = modal_solution();
    let exact: [Vec<f64>; 3] = std::array::from_fn(|i| {
        t_s.iter()
            .map(|&t| {
                (0..3)
                    .map(|j| coefficients[j][i] * (omegas[j] * t).cos())
                    .sum()
            })
            .collect()
    });
    let max_error = (0..3)
        .flat_map(|i| {
            numerical[i]
                .iter()
                .zip(&exact[i])
                .map(|(a, b)| (a - b).abs())
        })
        .fold(0.0, f64::max);
    BenchmarkResult {
        t_s,
        numerical,
        exact,
        max_error,
    }
}
