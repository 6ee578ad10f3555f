//! FRF, steady state and natural frequencies, each against an independent computation.

use fracride::analysis::frequency::frf::{frf, log_grid};
use fracride::analysis::frequency::modes::natural_frequencies;
use fracride::analysis::frequency::spectrum::steady_spectrum;
use fracride::analysis::frequency::steady::steady_state_amplitudes;
use fracride::analysis::response::simulate;
use fracride::model::half_car::{Dof, HalfCar};
use fracride::{Derivative, Params, RearInput};
use nalgebra::DMatrix;
use num_complex::Complex64;
use rustfft::FftPlanner;

#[test]
fn steady_amplitudes_equal_the_frf_prediction() {
    // After the transient, bounce and pitch oscillate at v/l with amplitude
    // |H_front + H_rear e^{iψ}|·A; measured on a whole number of periods (no leakage).
    for rear_input in RearInput::ALL {
        let params = Params {
            rear_input,
            t_end_s: 60.0,
            ..Params::default()
        };
        let response = simulate(&params).unwrap();
        let predicted = steady_state_amplitudes(&params).unwrap();
        let mut planner = FftPlanner::new();
        for dof in [Dof::Bounce, Dof::Pitch, Dof::FrontAxle, Dof::RearAxle] {
            let spectrum = steady_spectrum(
                response.series(dof, Derivative::Displacement),
                params.dt_s,
                30.0,
                params.excitation_hz(),
                &mut planner,
            );
            assert!(spectrum.period_mismatch_samples < 1e-6);
            let bin = spectrum
                .f_hz
                .iter()
                .position(|&f| (f - params.excitation_hz()).abs() < 1e-9)
                .expect("excitation on a bin");
            let measured = spectrum.amplitude[bin];
            let relative = (measured - predicted[dof as usize]).abs() / predicted[dof as usize];
            println!("{rear_input:?} {}: steady amplitude {measured:.6e}, FRF {:.6e}, relative difference {relative:.1e}", dof.key(), predicted[dof as usize]);
            assert!(relative < 1e-4, "{relative:e}");
        }
    }
}

#[test]
fn bounce_peak_near_the_papers_0_93_hz_and_wheel_hop_near_7_2_hz() {
    let params = Params::default();
    let grid = log_grid(0.1, 30.0, 2000).unwrap();
    let response = frf(&params.validate().unwrap(), &grid);
    let car = HalfCar::new(&params);
    let peaks = response.peaks(&car, 0); // |zc/z01|
    println!("|zc/z01| peaks: {peaks:?}");
    assert!((peaks[0].f_hz - 0.93).abs() < 0.01, "{:?}", peaks[0]);
    // The wheel-hop peak of |z1/z01|: 7.2 Hz in this model (the paper reads 7.5 Hz).
    let hop = response.peaks(&car, 4)[0];
    assert!((hop.f_hz - 7.21).abs() < 0.02, "{hop:?}");
}

/// Polynomial product (coefficients by ascending power).
fn poly_mul(a: &[f64], b: &[f64]) -> Vec<f64> {
    let mut out = vec![0.0; a.len() + b.len() - 1];
    for (i, x) in a.iter().enumerate() {
        for (j, y) in b.iter().enumerate() {
            out[i + j] += x * y;
        }
    }
    out
}

#[test]
fn roots_match_the_polynomial_in_the_square_root_of_s() {
    // At α = β = 1/2, with w = s^{1/2}, every entry of M is a polynomial in w and det M(w²) is
    // a polynomial of degree 16; its roots with 0 < arg w < π/2 are the principal-sheet roots
    // in the upper half plane. Found here as eigenvalues of the companion matrix.
    let params = Params::default();
    let car = HalfCar::new(&params);
    // Entry (i, j) as polynomial in w: K0 + w Kα + w Kβ + w⁴ Mass.
    let entry = |i: usize, j: usize| -> Vec<f64> {
        let mut p = vec![
            car.k0[(i, j)],
            car.k_alpha[(i, j)] + car.k_beta[(i, j)],
            0.0,
            0.0,
            0.0,
        ];
        if i == j {
            p[4] = car.mass[i];
        }
        p
    };
    let mut det = [0.0; 17];
    let permutations = permutations4();
    for (perm, sign) in permutations {
        let mut product = vec![sign];
        for (i, &j) in perm.iter().enumerate() {
            product = poly_mul(&product, &entry(i, j));
        }
        for (k, c) in product.iter().enumerate() {
            det[k] += c;
        }
    }
    // Scale w = σu so the coefficients are of similar size.
    let sigma = (det[0] / det[16]).abs().powf(1.0 / 16.0);
    let scaled: Vec<f64> = det
        .iter()
        .enumerate()
        .map(|(k, c)| c * sigma.powi(k as i32))
        .collect();
    let n = 16;
    let companion = DMatrix::from_fn(n, n, |i, j| {
        if i == 0 {
            -scaled[n - 1 - j] / scaled[n]
        } else if i == j + 1 {
            1.0
        } else {
            0.0
        }
    });
    let mut expected: Vec<Complex64> = companion
        .complex_eigenvalues()
        .iter()
        .map(|u| u * sigma)
        .filter(|w| w.re > 0.0 && w.im > 0.0)
        .map(|w| w * w)
        .collect();
    expected.sort_by(|a, b| a.im.total_cmp(&b.im));
    let modes = natural_frequencies(&params.validate().unwrap(), &[]);
    println!("companion roots: {expected:?}");
    assert_eq!(modes.len(), 4);
    assert_eq!(expected.len(), 4);
    for (mode, root) in modes.iter().zip(&expected) {
        let relative = (mode.root() - root).norm() / root.norm();
        println!(
            "{}: s = {:.6} (companion {:.6}), f_d = {:.4} Hz, ζ = {:.4}, rel. diff {relative:.1e}",
            fracride::analysis::frequency::modes::mode_name(mode.dominant),
            mode.root(),
            root,
            mode.f_d_hz,
            mode.zeta
        );
        assert!(relative < 1e-6);
    }
    let names: Vec<_> = modes.iter().map(|m| m.dominant).collect();
    assert_eq!(
        names,
        [Dof::Pitch, Dof::Bounce, Dof::FrontAxle, Dof::RearAxle]
    );
}

fn permutations4() -> Vec<([usize; 4], f64)> {
    let mut out = Vec::new();
    for a in 0..4 {
        for b in 0..4 {
            for c in 0..4 {
                for d in 0..4 {
                    let p = [a, b, c, d];
                    if (0..4).all(|i| p.contains(&i)) {
                        let mut inversions = 0;
                        for i in 0..4 {
                            for j in i + 1..4 {
                                if p[i] > p[j] {
                                    inversions += 1;
                                }
                            }
                        }
                        out.push((p, if inversions % 2 == 0 { 1.0 } else { -1.0 }));
                    }
                }
            }
        }
    }
    out
}
