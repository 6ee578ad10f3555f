//! The Oustaloup car (each `s^q` replaced by a rational filter): its FRF and time response
//! approach the fractional car's as the order grows, and its time response by the inverse
//! transform agrees with RK4 of the filters' own state equations.

use crate::common::{channels, relative_max_error};
use fracride::analysis::comfort::random_road::{approximated_statistics, random_statistics};
use fracride::analysis::damping::approximation::{RationalCar, DEFAULT_BAND_HZ};
use fracride::analysis::frequency::frf::{frf_at, log_grid};
use fracride::analysis::response::{simulate, ResponseSolver};
use fracride::model::half_car::HalfCar;
use fracride::model::sine_road::Road;
use fracride::numerics::oustaloup::Oustaloup;
use fracride::{Params, RearInput, RoadProfile, ValidParams};
use std::f64::consts::TAU;

#[test]
fn the_oustaloup_car_approaches_the_fractional_one_as_its_order_grows() {
    let params = Params::default().validate().unwrap();
    let exact = HalfCar::new(&params);
    let grid = log_grid(0.1, 30.0, 400).unwrap();
    let mut table = Vec::new();
    for order in 1..=10 {
        let car = RationalCar::new(&params, order, DEFAULT_BAND_HZ).unwrap();
        let element = grid
            .iter()
            .map(|&f| car.element_errors(f).into_iter().fold(0.0, f64::max))
            .fold(0.0, f64::max);
        // The largest FRF difference of each entry over the grid, relative to its peak.
        let frf = (0..8)
            .map(|entry| {
                let peak = grid
                    .iter()
                    .map(|&f| frf_at(&exact, f)[entry].norm())
                    .fold(0.0, f64::max);
                grid.iter()
                    .map(|&f| (car.frf_at(f)[entry] - frf_at(&exact, f)[entry]).norm())
                    .fold(0.0, f64::max)
                    / peak
            })
            .fold(0.0, f64::max);
        println!("Oustaloup N = {order}: element error {element:.2e}, car FRF error {frf:.2e} of peak (0.1–30 Hz)");
        table.push((element, frf));
    }
    // Each order better than the one before, on the element and on the car.
    for pair in table.windows(2) {
        assert!(pair[1].0 < pair[0].0 && pair[1].1 < pair[0].1, "{table:?}");
    }
    assert!(table[9].1 < 5e-4, "{table:?}");
    assert!(RationalCar::new(&params, 0, DEFAULT_BAND_HZ).is_err());
    assert!(RationalCar::new(&params, 51, DEFAULT_BAND_HZ).is_err());
}

/// One element's Oustaloup filter as a cascade of first-order sections
/// `(s + ω'_k)/(s + ω_k) = 1 + (ω'_k − ω_k)/(s + ω_k)`: section `k` has the state
/// `w' = −ω_k w + u_k` and passes on `u_{k+1} = u_k + (ω'_k − ω_k) w`; the filter's output is
/// the gain times the last section's.
struct Cascade {
    gain: f64,
    sections: Vec<(f64, f64)>,
}

impl Cascade {
    fn new(q: f64, order: usize) -> Self {
        let band = (TAU * DEFAULT_BAND_HZ.0, TAU * DEFAULT_BAND_HZ.1);
        let filter = Oustaloup::new(q, order, band).unwrap();
        let sections = filter
            .zeros()
            .iter()
            .zip(filter.poles())
            .map(|(&zero, &pole)| (zero, pole))
            .collect();
        Self {
            gain: filter.gain(),
            sections,
        }
    }

    /// The output for the input `u` and the states `w`, with the states' rates into `rate`.
    fn output(&self, u: f64, w: &[f64], rate: &mut [f64]) -> f64 {
        let mut through = u;
        for (((zero, pole), w), rate) in self.sections.iter().zip(w).zip(rate) {
            *rate = -pole * w + through;
            through += (zero - pole) * w;
        }
        self.gain * through
    }
}

/// RK4 of the Oustaloup car's state equations from rest: positions, velocities and the four
/// elements' filter states, written out from the equations of motion (each element's force is
/// `k δ + h O(s) δ` on its deflection δ; no transfer function involved). `substeps` steps per
/// output sample; returns `[dof][derivative][k]`.
fn oustaloup_reference(params: &ValidParams, order: usize, substeps: usize) -> [[Vec<f64>; 3]; 4] {
    let road = Road::new(params);
    let (a, b) = (params.a_m, params.b_m);
    let mass = [
        params.body_mass_kg,
        params.inertia_kgm2,
        params.front_axle_mass_kg,
        params.rear_axle_mass_kg,
    ];
    // Front and rear suspension (order α), front and rear tire (order β).
    let element = |k: f64, h: f64, q: f64| (k, h, Cascade::new(q, order));
    let elements = [
        element(params.k2_n_per_m, params.h2, params.alpha),
        element(params.k4_n_per_m, params.h4, params.alpha),
        element(params.k1_n_per_m, params.h1, params.beta),
        element(params.k3_n_per_m, params.h3, params.beta),
    ];
    let width = 2 * order + 1;
    let len = 8 + 4 * width;
    // state = [x (4), v (4), filter states (4 × width)]; returns the rate and the accelerations.
    let rates = |t: f64, state: &[f64], rate: &mut [f64]| -> [f64; 4] {
        let x = &state[..4];
        let deflections = [
            x[0] - a * x[1] - x[2],
            x[0] + b * x[1] - x[3],
            x[2] - road.front(t),
            x[3] - road.rear(t),
        ];
        let mut force = [0.0; 4];
        for (e, ((k, h, cascade), deflection)) in elements.iter().zip(deflections).enumerate() {
            let at = 8 + e * width;
            let filtered = cascade.output(
                deflection,
                &state[at..at + width],
                &mut rate[at..at + width],
            );
            force[e] = k * deflection + h * filtered;
        }
        let generalized = [
            -force[0] - force[1],
            a * force[0] - b * force[1],
            force[0] - force[2],
            force[1] - force[3],
        ];
        let acceleration = std::array::from_fn(|i| generalized[i] / mass[i]);
        rate[..4].copy_from_slice(&state[4..8]);
        rate[4..8].copy_from_slice(&acceleration);
        acceleration
    };
    let mut state = vec![0.0; len];
    let mut out: [[Vec<f64>; 3]; 4] = Default::default();
    let mut scratch = vec![0.0; len];
    let mut record = |t: f64, state: &[f64], out: &mut [[Vec<f64>; 3]; 4]| {
        let acceleration = rates(t, state, &mut scratch);
        for dof in 0..4 {
            out[dof][0].push(state[dof]);
            out[dof][1].push(state[4 + dof]);
            out[dof][2].push(acceleration[dof]);
        }
    };
    record(0.0, &state, &mut out);
    let h = params.dt_s / substeps as f64;
    let (mut k1, mut k2, mut k3, mut k4) = (
        vec![0.0; len],
        vec![0.0; len],
        vec![0.0; len],
        vec![0.0; len],
    );
    let mut stage = vec![0.0; len];
    // The delayed input's slope jumps at τ: the step across it is split there.
    let kink = (params.rear_input == RearInput::Delayed).then(|| params.rear_delay_s());
    let mut step = |t: f64, h: f64, state: &mut [f64]| {
        rates(t, state, &mut k1);
        for i in 0..len {
            stage[i] = state[i] + 0.5 * h * k1[i];
        }
        rates(t + 0.5 * h, &stage, &mut k2);
        for i in 0..len {
            stage[i] = state[i] + 0.5 * h * k2[i];
        }
        rates(t + 0.5 * h, &stage, &mut k3);
        for i in 0..len {
            stage[i] = state[i] + h * k3[i];
        }
        rates(t + h, &stage, &mut k4);
        for i in 0..len {
            state[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
        }
    };
    for sample in 1..params.sample_count() {
        for j in 0..substeps {
            let t = (sample - 1) as f64 * params.dt_s + j as f64 * h;
            match kink.filter(|&kink| t < kink && kink < t + h) {
                Some(kink) => {
                    step(t, kink - t, &mut state);
                    step(kink, t + h - kink, &mut state);
                }
                None => step(t, h, &mut state),
            }
        }
        record(sample as f64 * params.dt_s, &state, &mut out);
    }
    out
}

#[test]
fn the_oustaloup_time_response_matches_rk4_of_the_filters_state_equations() {
    for order in [3, 6] {
        for (rear_input, alpha, beta) in [
            (RearInput::Delayed, 0.5, 0.5),
            (RearInput::PaperPhaseLead, 0.3, 0.7),
        ] {
            let params = Params {
                rear_input,
                alpha,
                beta,
                t_end_s: 2.0,
                ..Params::default()
            }
            .validate()
            .unwrap();
            let car = RationalCar::new(&params, order, DEFAULT_BAND_HZ).unwrap();
            let response = ResponseSolver::new().solve_approximated(&car).unwrap();
            let exact = simulate(&params).unwrap();
            // The fastest pole is below ω_h = 2π·3e4 rad/s: RK4 is stable for h ω < 2.78, and
            // at h ω ≈ 0.5 its own error is far below the one checked.
            let fastest = TAU * DEFAULT_BAND_HZ.1;
            let substeps = (params.dt_s * fastest / 0.5).ceil() as usize;
            let reference = oustaloup_reference(&params, order, substeps);
            let (mut inversion, mut approximation): (f64, f64) = (0.0, 0.0);
            for (dof, derivative, name) in channels() {
                // The first sample of a channel that the exact powers leave unbounded at 0⁺
                // holds only their bounded part (the rational car's value there is finite but
                // set by ω_h).
                let first = usize::from(response.unbounded_at_zero.contains(&(dof, derivative)));
                let reference = &reference[dof as usize][derivative as usize];
                let error = relative_max_error(response.series(dof, derivative), reference, first);
                println!(
                    "N = {order}, {rear_input:?}, α = {alpha}, β = {beta}, {name}: {error:.2e}"
                );
                inversion = inversion.max(error);
                approximation = approximation.max(relative_max_error(
                    exact.series(dof, derivative),
                    reference,
                    first,
                ));
            }
            // The inversion's error peaks just after the delayed wheel's kink or the rear
            // input's jump, where the filter's ripple above the sampled frequencies is carried
            // by the exact powers' subtracted parts; it falls with the ripple as N grows and
            // stays a small fraction of the approximation error that it measures.
            println!(
                "N = {order}, {rear_input:?}: inversion error {inversion:.2e}, approximation \
                 error {approximation:.2e} of peak"
            );
            assert!(
                inversion <= 2e-5 && inversion <= 0.01 * approximation,
                "N = {order}, {rear_input:?}: {inversion:e} against {approximation:e}"
            );
        }
    }
}

#[test]
fn the_oustaloup_time_response_and_statistics_approach_the_fractional_ones() {
    let params = Params::default().validate().unwrap();
    let exact = simulate(&params).unwrap();
    let random = Params {
        road_profile: RoadProfile::Random,
        ..*params
    }
    .validate()
    .unwrap();
    let exact_random = random_statistics(&random).unwrap();
    let mut table = Vec::new();
    for order in 1..=10 {
        let car = RationalCar::new(&params, order, DEFAULT_BAND_HZ).unwrap();
        let response = ResponseSolver::new().solve_approximated(&car).unwrap();
        let worst = channels()
            .into_iter()
            .map(|(dof, derivative, _)| {
                let first = usize::from(exact.unbounded_at_zero.contains(&(dof, derivative)));
                relative_max_error(
                    response.series(dof, derivative),
                    exact.series(dof, derivative),
                    first,
                )
            })
            .fold(0.0, f64::max);
        let statistics =
            approximated_statistics(&RationalCar::new(&random, order, DEFAULT_BAND_HZ).unwrap())
                .unwrap();
        let a_wz =
            (statistics.weighted[0] - exact_random.weighted[0]).abs() / exact_random.weighted[0];
        println!(
            "Oustaloup N = {order}: time response error {worst:.2e} of peak (worst channel, \
             0–20 s); random-road a_wz RMS error {a_wz:.2e}"
        );
        table.push((worst, a_wz));
    }
    for pair in table.windows(2) {
        assert!(pair[1].0 < pair[0].0, "{table:?}");
    }
    assert!(table[9].0 < 2e-4 && table[9].1 < 1e-4, "{table:?}");
}
