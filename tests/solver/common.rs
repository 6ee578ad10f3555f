//! Shared helpers of the integration tests: independent references and error measures.

use fracride::model::half_car::{Dof, HalfCar};
use fracride::model::sine_road::Road;
use fracride::{Derivative, Params, RearInput};
use nalgebra::{Matrix4, Vector4};

/// `max_k |a_k − b_k| / max_k |b_k|` over `k ≥ first`.
pub fn relative_max_error(a: &[f64], b: &[f64], first: usize) -> f64 {
    let peak = b.iter().skip(first).fold(0.0_f64, |m, v| m.max(v.abs()));
    let error = a
        .iter()
        .zip(b)
        .skip(first)
        .fold(0.0_f64, |m, (x, y)| m.max((x - y).abs()));
    error / peak
}

/// The integer-order (α = β = 1) half car integrated as an ODE by classical RK4, with
/// `substeps` steps per output sample: displacement, velocity and the acceleration from the
/// equations of motion, `[dof][derivative][k]`.
///
/// The paper's rear input jumps to `A sin φ` at `t = 0`; through the viscous tire damper this
/// is an impulse `h3 A sin φ`, so the rear axle starts with velocity `h3 A sin φ / m2`. The
/// delayed input is continuous but its slope jumps at `τ`: the step containing `τ` is split.
pub fn integer_order_reference(params: &Params, substeps: usize) -> [[Vec<f64>; 3]; 4] {
    let road = Road::new(params);
    let w = params.excitation_omega_rad_s();
    let amplitude = params.amplitude_m;
    // `from_left` takes the left limit at the delayed input's kink, for an RK4 stage that
    // ends exactly there.
    let road_rate = |t: f64, from_left: bool| -> (f64, f64, f64, f64) {
        let front = road.front(t);
        let front_rate = if t >= 0.0 {
            amplitude * w * (w * t).cos()
        } else {
            0.0
        };
        let (rear, rear_rate) = match params.rear_input {
            RearInput::PaperPhaseLead => (
                road.rear(t),
                amplitude * w * (w * t + params.rear_phase_rad()).cos(),
            ),
            RearInput::Delayed => {
                let local = t - params.rear_delay_s();
                if local > 0.0 || (local == 0.0 && !from_left) {
                    (road.rear(t), amplitude * w * (w * local).cos())
                } else {
                    (0.0, 0.0)
                }
            }
        };
        (front, front_rate, rear, rear_rate)
    };
    let mut initial_velocity = Vector4::zeros();
    if params.rear_input == RearInput::PaperPhaseLead {
        initial_velocity[3] = params.h3 * road.rear(0.0) / params.rear_axle_mass_kg;
    }
    let kinks: Vec<f64> = match params.rear_input {
        RearInput::Delayed => vec![params.rear_delay_s()],
        RearInput::PaperPhaseLead => Vec::new(),
    };
    viscous_reference(params, substeps, &road_rate, initial_velocity, &kinks)
}

/// RK4 on the viscous half car (α = β = 1) driven by `road_rate(t, from_left)` =
/// `(z01, z01', z02, z02')`, from rest with `initial_velocity`, `substeps` steps per output
/// sample; a step containing one of the `kinks` (where the road's slope or curvature jumps)
/// is split there, and the stage that ends on it takes the road's left limit.
pub fn viscous_reference(
    params: &Params,
    substeps: usize,
    road_rate: &dyn Fn(f64, bool) -> (f64, f64, f64, f64),
    initial_velocity: Vector4<f64>,
    kinks: &[f64],
) -> [[Vec<f64>; 3]; 4] {
    assert!(params.alpha == 1.0 && params.beta == 1.0);
    let car = HalfCar::new(params);
    let damping: Matrix4<f64> = car.k_alpha + car.k_beta;
    let acceleration =
        |t: f64, x: &Vector4<f64>, v: &Vector4<f64>, from_left: bool| -> Vector4<f64> {
            let (z01, z01_rate, z02, z02_rate) = road_rate(t, from_left);
            let forcing = Vector4::new(
                0.0,
                0.0,
                params.k1_n_per_m * z01 + params.h1 * z01_rate,
                params.k3_n_per_m * z02 + params.h3 * z02_rate,
            );
            (forcing - car.k0 * x - damping * v).component_div(&car.mass)
        };
    let rk4 = |t: f64, h: f64, x: &mut Vector4<f64>, v: &mut Vector4<f64>, end_from_left: bool| {
        let a1 = acceleration(t, x, v, false);
        let (x1, v1) = (*v, a1);
        let (xm, vm) = (*x + x1 * (h / 2.0), *v + v1 * (h / 2.0));
        let a2 = acceleration(t + h / 2.0, &xm, &vm, false);
        let (x2, v2) = (vm, a2);
        let (xm, vm) = (*x + x2 * (h / 2.0), *v + v2 * (h / 2.0));
        let a3 = acceleration(t + h / 2.0, &xm, &vm, false);
        let (x3, v3) = (vm, a3);
        let (xe, ve) = (*x + x3 * h, *v + v3 * h);
        let a4 = acceleration(t + h, &xe, &ve, end_from_left);
        *x += (x1 + x2 * 2.0 + x3 * 2.0 + ve) * (h / 6.0);
        *v += (v1 + v2 * 2.0 + v3 * 2.0 + a4) * (h / 6.0);
    };
    let mut x = Vector4::zeros();
    let mut v = initial_velocity;
    let h = params.dt_s / substeps as f64;
    let mut out: [[Vec<f64>; 3]; 4] = Default::default();
    let record = |t: f64, x: &Vector4<f64>, v: &Vector4<f64>, out: &mut [[Vec<f64>; 3]; 4]| {
        let a = acceleration(t, x, v, false);
        for dof in 0..4 {
            out[dof][0].push(x[dof]);
            out[dof][1].push(v[dof]);
            out[dof][2].push(a[dof]);
        }
    };
    // At t = 0⁺ the paper's input already has its jump (the impulse is in v).
    record(0.0, &x, &v, &mut out);
    for k in 1..params.sample_count() {
        for j in 0..substeps {
            let t = (k - 1) as f64 * params.dt_s + j as f64 * h;
            match kinks.iter().find(|&&kink| t < kink && kink < t + h) {
                Some(&kink) => {
                    rk4(t, kink - t, &mut x, &mut v, true);
                    rk4(kink, t + h - kink, &mut x, &mut v, false);
                }
                None => rk4(t, h, &mut x, &mut v, false),
            }
        }
        record(k as f64 * params.dt_s, &x, &v, &mut out);
    }
    out
}

/// The twelve channels in CSV order with their names.
pub fn channels() -> Vec<(Dof, Derivative, String)> {
    Dof::ALL
        .iter()
        .flat_map(|&dof| {
            Derivative::ALL
                .iter()
                .map(move |&d| (dof, d, format!("{}{}", dof.key(), d.suffix())))
        })
        .collect()
}

/// Index of the largest `|a_k − b_k|`.
pub fn argmax_error(a: &[f64], b: &[f64]) -> usize {
    (0..a.len().min(b.len()))
        .max_by(|&i, &j| (a[i] - b[i]).abs().total_cmp(&(a[j] - b[j]).abs()))
        .unwrap_or(0)
}

/// The response by a second, independent inversion of the same `X(s)`: the Bromwich contour
/// folded onto the branch cut of `s^α, s^β` (the negative real axis), which leaves the residues
/// at the road's poles `±iω` and at the roots of `det M`, plus
/// `−(1/π) ∫_0^∞ Im X(r e^{iπ}) e^{−rt} dr` (`docs/inversion.md` §5). No FFT, no series, no
/// asymptotic subtraction: residues by a small circle around each pole, the cut integral by
/// the trapezoidal rule in `u = ln r` (exponentially convergent for this smooth integrand).
///
/// Returns `[dof][derivative]` at each of `times` (all > τ for the delayed input).
pub fn contour_reference(params: &Params, times: &[f64]) -> Vec<[[f64; 3]; 4]> {
    use fracride::analysis::frequency::modes::natural_frequencies;
    use num_complex::Complex64;
    let car = HalfCar::new(params);
    let road = Road::new(params);
    let tau = road.rear_delay();
    // Transform of every channel, split by wheel so that the delay factor stays separate.
    let channels = |s: Complex64| -> [[[Complex64; 3]; 4]; 2] {
        let [g_front, g_rear] = car.transfer(s);
        let (z_front, z_rear) = road.transforms(s);
        let z = [z_front, z_rear];
        let g = [g_front, g_rear];
        std::array::from_fn(|w| {
            std::array::from_fn(|dof| {
                let x = g[w][dof] * z[w];
                [x, s * x, s * s * x]
            })
        })
    };
    let roots: Vec<Complex64> =
        natural_frequencies(&params.validate().expect("valid parameters"), &[])
            .iter()
            .map(|m| m.root())
            .collect();
    assert_eq!(roots.len(), 4, "all four roots found");
    let omega = params.excitation_omega_rad_s();
    let mut poles = roots.clone();
    poles.push(Complex64::new(0.0, omega));
    // Residues by the trapezoidal rule on a circle of radius ρ around each pole.
    let residues: Vec<[[[Complex64; 3]; 4]; 2]> = poles
        .iter()
        .map(|&pole| {
            let radius = 1e-3 * pole.norm();
            let points = 64;
            let mut sum = [[[Complex64::new(0.0, 0.0); 3]; 4]; 2];
            for j in 0..points {
                let offset = Complex64::from_polar(
                    radius,
                    2.0 * std::f64::consts::PI * j as f64 / points as f64,
                );
                let values = channels(pole + offset);
                for w in 0..2 {
                    for dof in 0..4 {
                        for d in 0..3 {
                            sum[w][dof][d] += values[w][dof][d] * offset / points as f64;
                        }
                    }
                }
            }
            sum
        })
        .collect();
    // The cut: s = r e^{iπ} (upper side), r = e^u.
    let step = 0.01;
    let cut: Vec<(f64, [[[f64; 3]; 4]; 2])> = (0..)
        .map(|j| -45.0 + j as f64 * step)
        .take_while(|&u| u < 13.0)
        .map(|u| {
            let r = f64::exp(u);
            let values = channels(Complex64::new(-r, 0.0));
            (
                r,
                std::array::from_fn(|w| {
                    std::array::from_fn(|dof| std::array::from_fn(|d| values[w][dof][d].im))
                }),
            )
        })
        .collect();
    times
        .iter()
        .map(|&t| {
            let local = [t, t - tau];
            // e^{−rt} r du, shared by the 12 channels.
            let weights: [Vec<f64>; 2] = std::array::from_fn(|w| {
                cut.iter()
                    .map(|(r, _)| (-r * local[w]).exp() * r * step)
                    .collect()
            });
            std::array::from_fn(|dof| {
                std::array::from_fn(|d| {
                    let mut value = 0.0;
                    for w in 0..2 {
                        if local[w] < 0.0 {
                            continue;
                        }
                        for (pole, residue) in poles.iter().zip(&residues) {
                            value += 2.0 * (residue[w][dof][d] * (pole * local[w]).exp()).re;
                        }
                        let integral: f64 = cut
                            .iter()
                            .zip(&weights[w])
                            .map(|((_, im), weight)| im[w][dof][d] * weight)
                            .sum();
                        value -= integral / std::f64::consts::PI;
                    }
                    value
                })
            })
        })
        .collect()
}
