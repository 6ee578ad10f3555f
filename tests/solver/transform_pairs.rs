//! The inverse Laplace machinery (FFT-NILT with q-d tail, and the subtraction of the
//! expansion at s → ∞ in closed form) on transform pairs known in closed form.

use fracride::numerics::nilt::{Nilt, NiltGrid};
use fracride::numerics::series::{PowerSeries, SingularPart};
use num_complex::Complex64;
use rustfft::FftPlanner;

/// Inverts `transform` on `[0, t_end]`, subtracting `expansion` (if any) as shifted powers.
fn invert(
    transform: impl Fn(Complex64) -> Complex64,
    expansion: &PowerSeries,
    t_end: f64,
    dt: f64,
) -> Vec<f64> {
    let lambda = 2.0;
    let part = SingularPart::fit(expansion, lambda, -4.0);
    let grid = NiltGrid::covering(t_end, dt, 1e-10);
    let mut samples: Vec<Complex64> = (0..grid.sample_count())
        .map(|n| {
            let s = grid.node(n);
            transform(s) - part.eval_with_log((s + lambda).ln())
        })
        .collect();
    let len = (t_end / dt).round() as usize + 1;
    let mut planner = FftPlanner::new();
    let mut inverted = Nilt::new(grid, &mut planner).invert(&mut samples, len);
    if !expansion.is_empty() {
        // The remainder decays like s^−4: its original vanishes at t = 0 (initial-value
        // theorem), as the half-car solver also uses.
        inverted.values[0] = 0.0;
    }
    inverted
        .values
        .iter()
        .enumerate()
        .map(|(k, v)| v + part.original(k as f64 * dt))
        .collect()
}

fn max_error(values: &[f64], exact: impl Fn(f64) -> f64, dt: f64, first: usize) -> f64 {
    values
        .iter()
        .enumerate()
        .skip(first)
        .map(|(k, v)| (v - exact(k as f64 * dt)).abs())
        .fold(0.0, f64::max)
}

#[test]
fn power_of_t_with_fractional_exponent() {
    // L{t^ν} = Γ(ν+1)/s^{ν+1}, ν = 0.5: the original has a square-root singularity in slope at
    // 0 and grows without bound; the whole transform is one term of its own expansion.
    for nu in [0.5, 0.3, 1.7] {
        let gamma = libm::tgamma(nu + 1.0);
        let expansion = PowerSeries::monomial(-nu - 1.0, gamma);
        let values = invert(
            |s| gamma * (-(nu + 1.0) * s.ln()).exp(),
            &expansion,
            10.0,
            0.01,
        );
        let error = max_error(&values, |t| t.powf(nu), 0.01, 0) / 10f64.powf(nu);
        println!("t^{nu}: max error / peak {error:.2e}");
        assert!(error < 1e-9, "ν = {nu}: {error:e}");
    }
}

#[test]
fn smooth_power_without_subtraction() {
    // ν = 2.5 decays fast enough for the plain FFT series with q-d acceleration.
    let gamma = libm::tgamma(3.5);
    let values = invert(
        |s| gamma * (-3.5 * s.ln()).exp(),
        &PowerSeries::zero(),
        5.0,
        0.005,
    );
    let error = max_error(&values, |t| t.powf(2.5), 0.005, 0) / 5f64.powf(2.5);
    assert!(error < 1e-7, "{error:e}");
}

#[test]
fn sines_and_damped_sines() {
    let omega = 3.0;
    // sin ωt ↔ ω/(s²+ω²) ~ ω s⁻² − ω³ s⁻⁴ + …
    let mut expansion = PowerSeries::zero();
    expansion.add_term(-2.0, omega);
    expansion.add_term(-4.0, -omega.powi(3));
    let values = invert(|s| omega / (s * s + omega * omega), &expansion, 30.0, 0.01);
    let error = max_error(&values, |t| (omega * t).sin(), 0.01, 0);
    println!("sin: max error {error:.2e}");
    assert!(error < 1e-8, "sin: {error:e}");
    // e^{−at} sin ωt ↔ ω/((s+a)²+ω²) ~ ω s⁻² − 2aω s⁻³ + …
    let a = 0.4;
    let mut expansion = PowerSeries::zero();
    expansion.add_term(-2.0, omega);
    expansion.add_term(-3.0, -2.0 * a * omega);
    let values = invert(
        |s| omega / ((s + a) * (s + a) + omega * omega),
        &expansion,
        30.0,
        0.01,
    );
    let error = max_error(&values, |t| (-a * t).exp() * (omega * t).sin(), 0.01, 0);
    println!("damped sine: max error {error:.2e}");
    assert!(error < 1e-8, "damped sine: {error:e}");
    // cos ωt ↔ s/(s²+ω²): a jump to 1 at t = 0.
    let mut expansion = PowerSeries::zero();
    expansion.add_term(-1.0, 1.0);
    expansion.add_term(-3.0, -omega * omega);
    let values = invert(|s| s / (s * s + omega * omega), &expansion, 30.0, 0.01);
    let error = max_error(&values, |t| (omega * t).cos(), 0.01, 0);
    println!("cos: max error {error:.2e}");
    assert!(error < 1e-8, "cos: {error:e}");
}

#[test]
fn fractional_relaxation_against_its_series() {
    // 1/(s(s^α + 1)) ↔ 1 − E_α(−t^α), Mittag-Leffler: E_α(z) = Σ z^k/Γ(αk+1), summed
    // directly for t ≤ 2 (terms fall fast there). Expansion: s^{−1−α} − s^{−1−2α} + …
    let alpha = 0.5;
    let mut expansion = PowerSeries::zero();
    for k in 1..8 {
        expansion.add_term(-1.0 - alpha * k as f64, if k % 2 == 1 { 1.0 } else { -1.0 });
    }
    let values = invert(
        |s| 1.0 / (s * ((alpha * s.ln()).exp() + 1.0)),
        &expansion,
        2.0,
        0.002,
    );
    let mittag_leffler = |t: f64| -> f64 {
        let z = -t.powf(alpha);
        (0..200)
            .map(|k| z.powi(k) / libm::tgamma(alpha * k as f64 + 1.0))
            .sum()
    };
    let error = max_error(&values, |t| 1.0 - mittag_leffler(t), 0.002, 0);
    println!("Mittag-Leffler relaxation: max error {error:.2e}");
    assert!(error < 1e-8, "{error:e}");
}
