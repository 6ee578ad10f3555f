//! The design space: map pixels and design objectives against independent computations, the
//! Pareto flags against a brute-force check, and the axes' edges (`map`, `pareto` and `merge`
//! as a script sees them are in the CLI's tests, cli/tests/explore.rs).

use fracride::analysis::comfort::random_road::random_statistics;
use fracride::analysis::explore::{
    non_dominated, Axis, DesignSpace, ExploreError, MapSpec, Metric,
};
use fracride::analysis::frequency::steady::steady_state_gains;
use fracride::analysis::response::simulate;
use fracride::model::half_car::{Dof, HalfCar};
use fracride::model::iso2631_weighting::Weighting;
use fracride::{Derivative, ParamId, Params, RearInput, RoadClass, RoadProfile, PARAMS};
use nalgebra::{Matrix4, Vector4};
use num_complex::Complex64;
use proptest::prelude::*;
use std::f64::consts::{SQRT_2, TAU};

const GRAVITY: f64 = 9.806_65;

/// Every steady-state output from the full 4×4 system `M(iω) X = F` written out from the
/// equations of motion and solved by LU: independent of the solver's elimination of the axles.
/// Returns the metric's value.
fn steady_reference(params: &Params, metric: Metric) -> f64 {
    let omega = TAU * params.excitation_hz();
    let s = Complex64::new(0.0, omega);
    let s_alpha = s.powf(params.alpha);
    let s_beta = s.powf(params.beta);
    let s2 = params.k2_n_per_m + params.h2 * s_alpha;
    let s4 = params.k4_n_per_m + params.h4 * s_alpha;
    let t1 = params.k1_n_per_m + params.h1 * s_beta;
    let t3 = params.k3_n_per_m + params.h3 * s_beta;
    // The payload m_p at x_p moves the centre of mass by x_c = m_p x_p / (m + m_p); the pitch
    // inertia about it follows the parallel-axis theorem; the seat stays on the body.
    let (body, payload, position) = (
        params.body_mass_kg,
        params.payload_kg,
        params.payload_position_m,
    );
    let mass = body + payload;
    let shift = payload * position / mass;
    let inertia = params.inertia_kgm2 + body * shift * shift + payload * (position - shift).powi(2);
    let (a, b) = (params.a_m - shift, params.b_m + shift);
    let seat = params.seat_offset_m - shift;
    let ss = s * s;
    let m = Matrix4::new(
        mass * ss + s2 + s4,
        -a * s2 + b * s4,
        -s2,
        -s4,
        -a * s2 + b * s4,
        inertia * ss + a * a * s2 + b * b * s4,
        a * s2,
        -b * s4,
        -s2,
        a * s2,
        params.front_axle_mass_kg * ss + s2 + t1,
        Complex64::new(0.0, 0.0),
        -s4,
        -b * s4,
        Complex64::new(0.0, 0.0),
        params.rear_axle_mass_kg * ss + s4 + t3,
    );
    let psi = match params.rear_input {
        RearInput::PaperPhaseLead => TAU / params.wavelength_m * (a + b),
        RearInput::Delayed => -omega * (a + b) / params.speed_mps(),
    };
    let z01 = Complex64::new(params.amplitude_m, 0.0);
    let z02 = Complex64::from_polar(params.amplitude_m, psi);
    let zero = Complex64::new(0.0, 0.0);
    let x = m
        .lu()
        .solve(&Vector4::new(zero, zero, t1 * z01, t3 * z02))
        .expect("M(iω) is regular");
    let (zc, theta, z1, z2) = (x[0], x[1], x[2], x[3]);
    let (zc_acc, theta_acc) = (zc * ss, theta * ss);
    let wk = Weighting::Wk.at(s) * (zc_acc - seat * theta_acc);
    let wd = Weighting::Wd.at(s) * (params.comfort_length_m * theta_acc);
    let wheelbase = a + b;
    let static_front = GRAVITY * (mass * b / wheelbase + params.front_axle_mass_kg);
    let static_rear = GRAVITY * (mass * a / wheelbase + params.rear_axle_mass_kg);
    match metric {
        Metric::ZcAmplitude => zc.norm(),
        Metric::ThetaAmplitude => theta.norm(),
        Metric::Z1Amplitude => z1.norm(),
        Metric::Z2Amplitude => z2.norm(),
        Metric::ZcAccelerationAmplitude => zc_acc.norm(),
        Metric::AvSteady => {
            ((params.comfort_kx * params.comfort_length_m * theta_acc.norm()).powi(2)
                + (params.comfort_kz * zc_acc.norm()).powi(2))
            .sqrt()
                / SQRT_2
        }
        Metric::AwzSteady => wk.norm() / SQRT_2,
        Metric::IsoTotalSteady => {
            ((params.comfort_kx * wd.norm()).powi(2) + (params.comfort_kz * wk.norm()).powi(2))
                .sqrt()
                / SQRT_2
        }
        Metric::Travel1Amplitude => (zc - a * theta - z1).norm(),
        Metric::Travel2Amplitude => (zc + b * theta - z2).norm(),
        Metric::TireLoad1Ratio => (t1 * (z1 - z01)).norm() / static_front,
        Metric::TireLoad2Ratio => (t3 * (z2 - z02)).norm() / static_rear,
        other => panic!("{other:?} is not a steady-state metric"),
    }
}

/// A random-road metric from the `road` command's own computation.
fn random_reference(params: &Params, metric: Metric) -> f64 {
    // The statistics need no time grid; dt is made fine enough for any wheel hop so that
    // the full validation passes.
    let checked = Params {
        dt_s: 1e-4,
        t_end_s: 1.0,
        ..*params
    }
    .validate()
    .expect("valid");
    let stats = random_statistics(&checked).expect("a damped car");
    metric.of_random(&stats).expect("a random-road metric")
}

fn relative(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs().max(1e-300)
}

#[test]
fn the_default_map_has_a_value_at_every_pixel_up_to_83_hz() {
    // 150 km/h on 0.5 m is 83 Hz: no time grid limits a steady-state map.
    let map = MapSpec::new(
        Axis::parse("speed-kmh:20:150:128", false).unwrap(),
        Axis::parse("wavelength:0.5:20:128", false).unwrap(),
        Metric::ZcAmplitude,
        Params::default().check_ranges().unwrap(),
    )
    .unwrap();
    let corner = map.pixel_params(127, 0);
    assert!((corner.excitation_hz() - 83.33).abs() < 0.01);
    for ix in 0..128 {
        for value in map.column(ix, 0..128) {
            let value = value.unwrap();
            assert!(value.is_finite() && value > 0.0);
        }
    }
    let worst = [(0, 0), (127, 0), (64, 64), (127, 127), (3, 90)]
        .iter()
        .map(|&(ix, iy)| {
            let params = map.pixel_params(ix, iy);
            relative(
                map.pixel(ix, iy).unwrap(),
                steady_reference(&params, Metric::ZcAmplitude),
            )
        })
        .fold(0.0, f64::max);
    println!("default map against the 4×4 LU solve: largest relative difference {worst:.1e}");
    assert!(worst < 1e-9, "{worst:e}");
}

#[test]
fn the_exact_steady_amplitude_is_what_the_time_response_settles_to() {
    // A viscous car (α = β = 1) forgets its start exponentially: from 30 s on the response
    // is its steady state to better than 1e−5 (the transient and the inversion's error are
    // what is left), 150 times finer than the 0.15 % by which the largest sample of the
    // steady series missed |g| at 120 km/h.
    let params = Params {
        alpha: 1.0,
        beta: 1.0,
        speed_kmh: 120.0,
        t_end_s: 40.0,
        dt_s: 0.001,
        ..Params::default()
    };
    let response = simulate(&params).unwrap();
    let gains = steady_state_gains(&HalfCar::new(&params), &params);
    let omega = params.excitation_omega_rad_s();
    for dof in Dof::ALL {
        let x = response.series(dof, Derivative::Displacement);
        let g = gains[dof as usize];
        let late = (30_000..x.len())
            .map(|k| (x[k] - (g * Complex64::from_polar(1.0, omega * response.t_s[k])).im).abs())
            .fold(0.0, f64::max);
        println!(
            "{}: |g| = {:.6e}, largest deviation after 30 s {:.1e} of it",
            dof.key(),
            g.norm(),
            late / g.norm()
        );
        assert!(late < 1e-5 * g.norm(), "{}: {late:e}", dof.key());
    }
}

#[test]
fn the_studies_steady_amplitude_is_exact() {
    // At 120 km/h the largest sample of the steady series fell 0.15 % short of |g|.
    let params = Params {
        speed_kmh: 120.0,
        ..Params::default()
    };
    let exact = steady_reference(&params, Metric::ZcAmplitude);
    let mut analyzer = fracride::analysis::recompute::Analyzer::new();
    let analysis = analyzer.analyze(&params).unwrap();
    let metrics = fracride::analysis::paper::studies::run_metrics(&analysis, 120.0);
    println!(
        "zc steady amplitude at 120 km/h: {:.6} mm",
        metrics.steady_amplitude[0] * 1e3
    );
    assert!(relative(metrics.steady_amplitude[0], exact) < 1e-9);
    assert!((exact * 1e3 - 5.3459).abs() < 5e-5, "{}", exact * 1e3);
}

/// A random axis over one parameter, inside its slider range.
fn axis_strategy() -> impl Strategy<Value = (usize, f64, f64, usize, bool)> {
    (
        0..PARAMS.len(),
        0.0..0.45f64,
        0.55..1.0f64,
        2usize..6,
        any::<bool>(),
    )
}

fn build_axis(spec: (usize, f64, f64, usize, bool)) -> Axis {
    let (index, lo, hi, count, log) = spec;
    let param = &PARAMS[index];
    let (min, max) = param.slider;
    let log = log && min > 0.0;
    let at = |fraction: f64| {
        if log {
            min * (max / min).powf(fraction)
        } else {
            min + (max - min) * fraction
        }
    };
    Axis::new(vec![param.id], at(lo), at(hi), count, log).unwrap()
}

/// One pixel of the map over the random axes `x`, `y` around `base`, and its parameters. A
/// whole column is computed first, so that the pixel comes from a column that has reused its
/// car (steady state) across parameter sets.
fn pixel_of_map(
    x: (usize, f64, f64, usize, bool),
    y: (usize, f64, f64, usize, bool),
    metric: Metric,
    base: Params,
    pixel: (usize, usize),
) -> (f64, Params) {
    let map = MapSpec::new(
        build_axis(x),
        build_axis(y),
        metric,
        base.check_ranges().unwrap(),
    )
    .unwrap();
    let (ix, iy) = (pixel.0 % map.x.count, pixel.1 % map.y.count);
    let column = map.column(ix, 0..map.y.count);
    (column[iy].clone().unwrap(), *map.pixel_params(ix, iy))
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 256, failure_persistence: None, ..ProptestConfig::default() })]

    #[test]
    fn a_steady_pixel_equals_the_independent_solve(
        x in axis_strategy(),
        y in axis_strategy(),
        metric in 0..12usize,
        rear in any::<bool>(),
        pixel in (0usize..6, 0usize..6),
    ) {
        prop_assume!(x.0 != y.0);
        let metric = Metric::ALL[metric];
        prop_assume!(!metric.is_random());
        let base = Params {
            rear_input: if rear { RearInput::Delayed } else { RearInput::PaperPhaseLead },
            ..Params::default()
        };
        let (value, params) = pixel_of_map(x, y, metric, base, pixel);
        let expected = steady_reference(&params, metric);
        prop_assert!(relative(value, expected) < 1e-9, "{value} vs {expected}");
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 24, failure_persistence: None, ..ProptestConfig::default() })]

    #[test]
    fn a_random_road_pixel_equals_the_road_statistics(
        x in axis_strategy(),
        y in axis_strategy(),
        metric in 12..21usize,
        pixel in (0usize..6, 0usize..6),
    ) {
        prop_assume!(x.0 != y.0);
        let metric = Metric::ALL[metric];
        let base = Params {
            road_profile: RoadProfile::Random,
            road_class: RoadClass::D,
            ..Params::default()
        };
        let (value, params) = pixel_of_map(x, y, metric, base, pixel);
        let expected = random_reference(&params, metric);
        prop_assert!(relative(value, expected) < 1e-9, "{value} vs {expected}");
    }
}

/// Whether `a` dominates `b` when minimising, written out plainly.
fn brute_dominates(a: &[f64], b: &[f64]) -> bool {
    let no_worse = (0..a.len()).all(|k| a[k] <= b[k]);
    let better = (0..a.len()).any(|k| a[k] < b[k]);
    no_worse && better
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 500, failure_persistence: None, ..ProptestConfig::default() })]

    #[test]
    fn the_pareto_flags_agree_with_a_brute_force_check(
        points in prop::collection::vec(prop::option::weighted(0.9, prop::collection::vec(0u8..6, 3)), 0..60),
        dimensions in 2usize..4,
    ) {
        // Small integers make ties and duplicates common.
        let points: Vec<Option<Vec<f64>>> = points
            .into_iter()
            .map(|p| p.map(|p| p[..dimensions].iter().map(|&v| f64::from(v)).collect()))
            .collect();
        let flags = non_dominated(&points);
        for (i, point) in points.iter().enumerate() {
            let expected = match point {
                None => false,
                Some(p) => !points.iter().flatten().any(|q| brute_dominates(q, p)),
            };
            prop_assert_eq!(flags[i], expected, "point {} = {:?}", i, point);
        }
    }
}

#[test]
fn the_default_trade_off_has_a_front_with_fractional_designs_on_it() {
    let base = Params {
        road_profile: RoadProfile::Random,
        ..Params::default()
    };
    let space = DesignSpace::new(
        vec![
            Axis::parse("alpha:0.1:1:4", false).unwrap(),
            Axis::parse("h2=h4:500:20000:4", false).unwrap(),
        ],
        vec![Metric::AwzRms, Metric::TireLoad1Rms],
        base.check_ranges().unwrap(),
    )
    .unwrap();
    assert_eq!(space.count(), 16);
    // The second axis is inner: design 5 is α[1], h[1], with h2 and h4 tied.
    let design = space.design_params(5);
    assert_eq!((design.alpha, design.h2, design.h4), (0.4, 7000.0, 7000.0));
    let points: Vec<Option<Vec<f64>>> = (0..16).map(|i| space.evaluate(i).ok()).collect();
    let front = non_dominated(&points);
    assert!(front.iter().any(|&on| on));
    let fractional_on_front = (0..16).any(|i| front[i] && space.design_params(i).alpha < 1.0);
    assert!(fractional_on_front);
    // Each design's objectives are the road statistics of its parameters.
    for i in [0, 7, 15] {
        let values = points[i].as_ref().unwrap();
        let params = *space.design_params(i);
        assert!(relative(values[0], random_reference(&params, Metric::AwzRms)) < 1e-9);
        assert!(relative(values[1], random_reference(&params, Metric::TireLoad1Rms)) < 1e-9);
    }
}

#[test]
fn axes_include_their_ends_and_refuse_what_they_cannot_be() {
    let axis = Axis::parse("h2=h4:100:10000:3", true).unwrap();
    assert_eq!(axis.keys, vec![ParamId::H2, ParamId::H4]);
    assert_eq!(axis.value(0), 100.0);
    assert!((axis.value(1) - 1000.0).abs() < 1e-9);
    assert_eq!(axis.value(2), 10000.0);
    let error = |spec: &str| Axis::parse(spec, false).unwrap_err().to_string();
    assert!(error("speed:1:2:3").contains("unknown parameter 'speed'"));
    assert!(error("alpha:0.5:0.4:3").contains("less than"));
    assert!(error("alpha:0.1:0.4:1").contains("[2, 100000]"));
    assert!(error("alpha:0.1:2:3").contains("(0, 1]"));
    assert!(error("alpha:0.1:x:3").contains("not a number"));
    assert!(error("alpha:0.1:0.5").contains("KEY:FROM:TO:N"));
    assert!(Axis::parse("h2:0:10:3", true)
        .unwrap_err()
        .to_string()
        .contains("FROM > 0"));
    let x = Axis::parse("alpha:0.1:1:4000", false).unwrap();
    let y = Axis::parse("h2:1:100:4000", false).unwrap();
    let too_many = MapSpec::new(
        x,
        y,
        Metric::ZcAmplitude,
        Params::default().check_ranges().unwrap(),
    );
    assert!(matches!(too_many, Err(ExploreError::TooManyPoints { .. })));
    let on_sine = MapSpec::new(
        Axis::parse("alpha:0.1:1:4", false).unwrap(),
        Axis::parse("h2:1:100:4", false).unwrap(),
        Metric::AwzRms,
        Params::default().check_ranges().unwrap(),
    );
    assert!(on_sine.unwrap_err().to_string().contains("--road random"));
}
