//! What goes beyond the paper, each against an independent computation: the bump through the
//! inverse Laplace transform against an ODE (α = β = 1) and against the convolution-quadrature
//! stepper (fractional); the Laplace-domain ISO weighting against a time-domain filter; the
//! tire load from Newton's law against the tire's own fractional law; the random road's
//! realization against its exact frequency-domain statistics; mode shapes as null vectors.

use crate::common::{relative_max_error, viscous_reference};
use fracride::analysis::comfort::random_road::{random_statistics, realization_response};
use fracride::analysis::crosscheck::time_domain::{simulate_stepped, Scheme};
use fracride::analysis::frequency::harmonic::HarmonicResponse;
use fracride::analysis::frequency::modes::{natural_frequencies, root_locus};
use fracride::analysis::response::derived::derived_series;
use fracride::analysis::response::simulate;
use fracride::model::half_car::{Dof, HalfCar};
use fracride::model::iso8608::RandomRoad;
use fracride::{Derivative, ParamId, Params, RearInput, RoadProfile};
use nalgebra::Vector4;
use num_complex::Complex64;
use std::f64::consts::TAU;

fn bump_params() -> Params {
    Params {
        road_profile: RoadProfile::Bump,
        bump_height_m: 0.05,
        bump_length_m: 2.0,
        speed_kmh: 30.0,
        t_end_s: 6.0,
        ..Params::default()
    }
}

#[test]
fn bump_matches_the_viscous_ode() {
    let params = Params {
        alpha: 1.0,
        beta: 1.0,
        ..bump_params()
    };
    let response = simulate(&params).unwrap();
    let (h, duration, delay) = (
        params.bump_height_m,
        params.bump_duration_s(),
        params.rear_delay_s(),
    );
    let w = TAU / duration;
    let bump = |local: f64| -> (f64, f64) {
        if (0.0..=duration).contains(&local) {
            (
                0.5 * h * (1.0 - (w * local).cos()),
                0.5 * h * w * (w * local).sin(),
            )
        } else {
            (0.0, 0.0)
        }
    };
    let road_rate = |t: f64, _from_left: bool| {
        let (front, front_rate) = bump(t);
        let (rear, rear_rate) = bump(t - delay);
        (front, front_rate, rear, rear_rate)
    };
    let reference = viscous_reference(
        &params,
        20,
        &road_rate,
        Vector4::zeros(),
        &[duration, delay, delay + duration],
    );
    let mut worst = 0.0_f64;
    for dof in Dof::ALL {
        for derivative in Derivative::ALL {
            let error = relative_max_error(
                response.series(dof, derivative),
                &reference[dof as usize][derivative as usize],
                0,
            );
            worst = worst.max(error);
        }
    }
    println!("bump, α = β = 1: max error / peak over 12 channels = {worst:.2e}");
    assert!(worst < 1e-6, "{worst:e}");
}

#[test]
fn fractional_bump_matches_the_stepper() {
    // The CQ-BDF2 stepper converges at second order for this smooth input: its error against
    // the Laplace solution must fall about 4× per halving of the step and end small.
    let params = bump_params();
    let response = simulate(&params).unwrap();
    let mut errors = Vec::new();
    for substeps in [2, 4, 8] {
        let stepped = simulate_stepped(&params, substeps, Scheme::Bdf2).unwrap();
        let mut worst = 0.0_f64;
        for dof in Dof::ALL {
            for derivative in [Derivative::Displacement, Derivative::Velocity] {
                worst = worst.max(relative_max_error(
                    response.series(dof, derivative),
                    stepped.series(dof, derivative),
                    0,
                ));
            }
        }
        errors.push(worst);
    }
    println!("fractional bump vs CQ-BDF2 at dt/2, dt/4, dt/8: {errors:.3?}");
    assert!(
        errors[1] < errors[0] / 3.0 && errors[2] < errors[1] / 3.0,
        "{errors:?}"
    );
    // Richardson's extrapolation of the two finest steps removes the h² term: what is left
    // is the stepper's higher-order error and the Laplace solution's own.
    let fine = simulate_stepped(&params, 8, Scheme::Bdf2).unwrap();
    let finer = simulate_stepped(&params, 16, Scheme::Bdf2).unwrap();
    let mut extrapolated_error = 0.0_f64;
    for dof in Dof::ALL {
        let extrapolated: Vec<f64> = fine
            .series(dof, Derivative::Displacement)
            .iter()
            .zip(finer.series(dof, Derivative::Displacement))
            .map(|(h, half)| (4.0 * half - h) / 3.0)
            .collect();
        extrapolated_error = extrapolated_error.max(relative_max_error(
            response.series(dof, Derivative::Displacement),
            &extrapolated,
            0,
        ));
    }
    println!("Richardson-extrapolated stepper (dt/8, dt/16) vs Laplace: {extrapolated_error:.2e}");
    assert!(extrapolated_error < 1e-4, "{extrapolated_error:e}");
}

/// A bilinear-transform biquad `(b0 + b1 s + b2 s²)/(a0 + a1 s + a2 s²)` at sampling `dt`.
struct Biquad {
    b: [f64; 3],
    a: [f64; 3],
    state: [f64; 4],
}

impl Biquad {
    fn new(num: [f64; 3], den: [f64; 3], dt: f64) -> Self {
        let k = 2.0 / dt;
        let z = |c: [f64; 3]| {
            [
                c[0] + c[1] * k + c[2] * k * k,
                2.0 * c[0] - 2.0 * c[2] * k * k,
                c[0] - c[1] * k + c[2] * k * k,
            ]
        };
        let (b, a) = (z(num), z(den));
        Self {
            b: b.map(|x| x / a[0]),
            a: a.map(|x| x / a[0]),
            state: [0.0; 4],
        }
    }

    fn step(&mut self, x: f64) -> f64 {
        let [x1, x2, y1, y2] = self.state;
        let y = self.b[0] * x + self.b[1] * x1 + self.b[2] * x2 - self.a[1] * y1 - self.a[2] * y2;
        self.state = [x, x1, y, y1];
        y
    }
}

#[test]
fn laplace_weighting_matches_a_time_domain_filter() {
    // Wk as four bilinear biquads (ISO 2631-1 A.2) run over the unweighted seat acceleration
    // sampled at 0.5 ms; at 0.5 ms the bilinear map's warping is below 1e-4 up to 10 Hz.
    let params = Params {
        rear_input: RearInput::Delayed,
        road_profile: RoadProfile::Bump,
        bump_height_m: 0.05,
        bump_length_m: 2.0,
        speed_kmh: 30.0,
        t_end_s: 6.0,
        dt_s: 5e-4,
        seat_offset_m: 0.4,
        ..Params::default()
    };
    let response = simulate(&params).unwrap();
    let bounce = response.series(Dof::Bounce, Derivative::Acceleration);
    let pitch = response.series(Dof::Pitch, Derivative::Acceleration);
    let (w1, w2, w3, w4, w5, w6) = (
        TAU * 0.4,
        TAU * 100.0,
        TAU * 12.5,
        TAU * 12.5,
        TAU * 2.37,
        TAU * 3.35,
    );
    let q1 = std::f64::consts::FRAC_1_SQRT_2;
    let dt = params.dt_s;
    let mut filters = [
        Biquad::new([0.0, 0.0, 1.0], [w1 * w1, w1 / q1, 1.0], dt),
        Biquad::new([w2 * w2, 0.0, 0.0], [w2 * w2, w2 / q1, 1.0], dt),
        Biquad::new(
            [1.0, 1.0 / w3, 0.0],
            [1.0, 1.0 / (0.63 * w4), 1.0 / (w4 * w4)],
            dt,
        ),
        Biquad::new(
            [w5 * w5 / (w6 * w6), w5 / (0.91 * w6 * w6), 1.0 / (w6 * w6)],
            [1.0, 1.0 / (0.91 * w6), 1.0 / (w6 * w6)],
            dt,
        ),
    ];
    let filtered: Vec<f64> = bounce
        .iter()
        .zip(pitch)
        .map(|(z, p)| {
            filters
                .iter_mut()
                .fold(z - params.seat_offset_m * p, |x, filter| filter.step(x))
        })
        .collect();
    let error = relative_max_error(&response.weighted[0], &filtered, 0);
    println!(
        "Wk in the Laplace domain vs a bilinear time-domain filter: max error / peak {error:.2e}"
    );
    // Measured 1.9e-5: the bilinear map's warping and the trapezoid-like sampling of the
    // input; five times that is the bound.
    assert!(error < 1e-4, "{error:e}");
}

#[test]
fn weighted_steady_state_is_the_weighting_times_the_frf() {
    // Sinusoid with the physical rear input: in the steady state the weighted seat
    // acceleration's amplitude is |W(iω) (H_zc'' − d H_θ'')| A.
    let params = Params {
        rear_input: RearInput::Delayed,
        t_end_s: 40.0,
        seat_offset_m: -0.5,
        ..Params::default()
    };
    let response = simulate(&params).unwrap();
    let car = HalfCar::new(&params);
    let harmonic = HarmonicResponse::at(&car, &params, params.excitation_hz());
    let last = response.t_s.len() - 1;
    let periods = (4.0 / (params.excitation_hz() * params.dt_s)) as usize;
    for (channel, series) in response.weighted.iter().enumerate() {
        let expected = harmonic.weighted[channel].norm() * params.amplitude_m;
        let observed = series[last - periods..]
            .iter()
            .fold(0.0_f64, |m, v| m.max(v.abs()));
        let error = (observed / expected - 1.0).abs();
        println!("weighted channel {channel}: steady amplitude {observed:.5e} vs {expected:.5e} ({error:.1e})");
        // Sampling the peak at 200 Hz of a 3.9 Hz sine misses it by at most 1 − cos(πf dt).
        assert!(error < 4e-3, "{channel}: {error:e}");
    }
}

#[test]
fn tire_load_by_newton_matches_the_tire_law() {
    // The time-domain tire load comes from the body and axle accelerations (Newton); the
    // frequency-domain one from −(k1 + h1 (iω)^β)(Z1 − Z01). On the random road's realization
    // both are superpositions of the same harmonics; they must agree sample by sample.
    let params = Params {
        road_profile: RoadProfile::Random,
        t_end_s: 10.0,
        ..Params::default()
    };
    let road = RandomRoad::new(&params);
    let response = realization_response(&params.validate().unwrap(), &road);
    let derived = derived_series(&response, &params);
    let car = HalfCar::new(&params);
    let v = params.speed_mps();
    let mut by_tire_law = [vec![0.0; response.t_s.len()], vec![0.0; response.t_s.len()]];
    for harmonic in &road.harmonics {
        let f = v * harmonic.n_cycles_per_m;
        let g = HarmonicResponse::at(&car, &params, f);
        for (k, &t) in response.t_s.iter().enumerate() {
            let phasor =
                Complex64::from_polar(harmonic.amplitude_m, TAU * f * t + harmonic.phase_rad);
            by_tire_law[0][k] += (g.derived[2] * phasor).re;
            by_tire_law[1][k] += (g.derived[3] * phasor).re;
        }
    }
    for wheel in 0..2 {
        let error = relative_max_error(&derived[2 + wheel], &by_tire_law[wheel], 0);
        println!("tire load {wheel}: Newton vs tire law, max error / peak {error:.2e}");
        assert!(error < 1e-9, "{error:e}");
    }
}

#[test]
fn realization_rms_tends_to_the_exact_statistics() {
    // A 600 s realization of class C at 70 km/h: its RMS values against the exact
    // frequency-domain ones. Two things separate them: 200 harmonics instead of the
    // continuum, and the finite record (cross terms of neighbouring harmonics).
    let params = Params {
        road_profile: RoadProfile::Random,
        t_end_s: 600.0,
        dt_s: 0.0025,
        ..Params::default()
    };
    let exact = random_statistics(&params.validate().unwrap()).unwrap();
    let road = RandomRoad::new(&params);
    assert!(road.truncation.is_none());
    let response = realization_response(&params.validate().unwrap(), &road);
    let derived = derived_series(&response, &params);
    let rms = |x: &[f64]| (x.iter().map(|v| v * v).sum::<f64>() / x.len() as f64).sqrt();
    let checks = [
        (
            "zc''",
            rms(response.series(Dof::Bounce, Derivative::Acceleration)),
            exact.dof[0][2],
        ),
        (
            "θ''",
            rms(response.series(Dof::Pitch, Derivative::Acceleration)),
            exact.dof[1][2],
        ),
        (
            "z1''",
            rms(response.series(Dof::FrontAxle, Derivative::Acceleration)),
            exact.dof[2][2],
        ),
        ("a_wz", rms(&response.weighted[0]), exact.weighted[0]),
        ("travel1", rms(&derived[0]), exact.derived[0]),
        ("tire load 1", rms(&derived[2]), exact.derived[2]),
    ];
    for (name, observed, expected) in checks {
        let error = (observed / expected - 1.0).abs();
        println!("{name}: realization RMS {observed:.4e}, exact {expected:.4e} ({error:.1e})");
        // Measured up to 2.7e-3; the finite record's cross terms scale like 1/sqrt(T).
        assert!(error < 1e-2, "{name}: {error:e}");
    }
}

#[test]
fn realization_matches_the_viscous_ode() {
    // α = β = 1: the ODE driven by the realized road, from rest, forgets its start
    // exponentially; the slowest mode is pitch (0.4 Hz, decay rate about 0.5/s), so after
    // 30 s the start is below 1e−6 and the ODE must follow the superposition.
    let params = Params {
        alpha: 1.0,
        beta: 1.0,
        road_profile: RoadProfile::Random,
        t_end_s: 40.0,
        ..Params::default()
    };
    let road = RandomRoad::new(&params);
    let response = realization_response(&params.validate().unwrap(), &road);
    let (v, wheelbase) = (params.speed_mps(), params.a_m + params.b_m);
    let height = |x: f64| -> (f64, f64) {
        road.harmonics
            .iter()
            .fold((0.0, 0.0), |(h, rate), harmonic| {
                let w = TAU * harmonic.n_cycles_per_m;
                let phase = w * x + harmonic.phase_rad;
                (
                    h + harmonic.amplitude_m * phase.cos(),
                    rate - harmonic.amplitude_m * w * v * phase.sin(),
                )
            })
    };
    let road_rate = |t: f64, _from_left: bool| {
        let (front, front_rate) = height(v * t);
        let (rear, rear_rate) = height(v * t - wheelbase);
        (front, front_rate, rear, rear_rate)
    };
    let reference = viscous_reference(&params, 10, &road_rate, Vector4::zeros(), &[]);
    let settled = (30.0 / params.dt_s) as usize;
    let mut worst = 0.0_f64;
    for dof in Dof::ALL {
        for derivative in Derivative::ALL {
            let series = response.series(dof, derivative);
            worst = worst.max(relative_max_error(
                &series[settled..],
                &reference[dof as usize][derivative as usize][settled..],
                0,
            ));
        }
    }
    println!(
        "random road, α = β = 1, t ≥ 30 s: superposition vs ODE, max error / peak {worst:.2e}"
    );
    assert!(worst < 1e-5, "{worst:e}");
}

#[test]
fn mode_shapes_are_null_vectors_and_the_locus_is_continuous() {
    let params = Params {
        beta: 1.0,
        ..Params::default()
    };
    let car = HalfCar::new(&params);
    for mode in natural_frequencies(&params.validate().unwrap(), &[]) {
        let shape = Vector4::from_fn(|i, _| Complex64::new(mode.shape[i][0], mode.shape[i][1]));
        let m = car.dynamic_stiffness(mode.root());
        let residual = (m * shape).norm() / (m.norm() * shape.norm());
        assert!(residual < 1e-8, "{:?}: {residual:e}", mode.dominant);
    }
    let values: Vec<f64> = (0..=20).map(|k| 0.3 + 0.035 * k as f64).collect();
    assert_eq!(*values.last().unwrap(), 1.0);
    let locus = root_locus(&params, &[ParamId::Alpha], &values).unwrap();
    for step in locus.windows(2) {
        let (before, after) = (&step[0].modes, &step[1].modes);
        assert_eq!(before.len(), 4, "four modes at α = {}", step[0].value);
        assert_eq!(after.len(), 4, "four modes at α = {}", step[1].value);
        // A step of 0.035 in α moves no root by more than 10 % of its size. (The two
        // wheel hops lie within 0.3 % of each other and may swap places in the sorted list,
        // so each root is matched to its nearest predecessor.)
        for a in after {
            let nearest = before
                .iter()
                .map(|b| (b.root() - a.root()).norm())
                .fold(f64::INFINITY, f64::min);
            assert!(
                nearest < 0.1 * a.root().norm(),
                "α = {}: jump {nearest}",
                step[1].value
            );
        }
    }
    // At its end, α = β = 1, the locus must land on the viscous half car's eigenvalues, those
    // of the 8×8 state matrix [[0, I], [−M⁻¹K, −M⁻¹C]] (nalgebra's real Schur form).
    let end = &locus.last().unwrap().modes;
    let viscous = HalfCar::new(&Params {
        alpha: 1.0,
        ..params
    });
    let mut state = nalgebra::DMatrix::<f64>::zeros(8, 8);
    for i in 0..4 {
        state[(i, 4 + i)] = 1.0;
        for j in 0..4 {
            state[(4 + i, j)] = -viscous.k0[(i, j)] / viscous.mass[i];
            state[(4 + i, 4 + j)] =
                -(viscous.k_alpha[(i, j)] + viscous.k_beta[(i, j)]) / viscous.mass[i];
        }
    }
    let eigenvalues = state.complex_eigenvalues();
    for mode in end {
        let nearest = eigenvalues
            .iter()
            .map(|e| (e - mode.root()).norm())
            .fold(f64::INFINITY, f64::min);
        assert!(
            nearest < 1e-9 * mode.root().norm(),
            "{:?}: {nearest:e}",
            mode.dominant
        );
    }
}

#[test]
fn derived_frf_combines_into_the_harmonic_response() {
    // Per-wheel FRF of travel and tire load, combined with the rear wheel's delay e^{−iωτ},
    // is the response to one road harmonic (whose tire load was checked against Newton).
    let params = Params::default();
    let car = HalfCar::new(&params);
    for f in [0.3, 0.93, 3.9, 7.2, 20.0] {
        let h = fracride::analysis::frequency::frf::frf_at(&car, f);
        let per_wheel = fracride::analysis::frequency::harmonic::derived_frf(&params, f, &h);
        let delay = Complex64::from_polar(1.0, -TAU * f * params.rear_delay_s());
        let harmonic = HarmonicResponse::at(&car, &params, f);
        for output in 0..4 {
            let combined = per_wheel[2 * output] + per_wheel[2 * output + 1] * delay;
            let expected = harmonic.derived[output];
            assert!(
                (combined - expected).norm() < 1e-12 * expected.norm(),
                "{f} Hz, output {output}"
            );
        }
    }
}

/// The tire loads of `params` by Newton's law, and whether either falls below −(static load)
/// after the first sample (the static loads by the lever rule, written out here).
fn lifts_off(analyzer: &mut fracride::analysis::recompute::Analyzer, params: &Params) -> bool {
    let analysis = analyzer.analyze(params).unwrap();
    let g = 9.806_65;
    let wheelbase = params.a_m + params.b_m;
    let front = g * (params.body_mass_kg * params.b_m / wheelbase + params.front_axle_mass_kg);
    let rear = g * (params.body_mass_kg * params.a_m / wheelbase + params.rear_axle_mass_kg);
    let [_, _, front_load, rear_load] = derived_series(&analysis.response, params);
    front_load.iter().skip(1).any(|&f| f < -front) || rear_load.iter().skip(1).any(|&f| f < -rear)
}

/// The largest road input that keeps both tires on the road, from one run's lowest loads
/// through the model's linearity, against the solver run again at that input scaled by
/// 0.999 and 1.001: on the road just below, lift-off just above.
#[test]
fn the_largest_amplitude_on_the_road_is_where_lift_off_starts() {
    let mut analyzer = fracride::analysis::recompute::Analyzer::new();
    let paper = Params::default();
    let contact = analyzer.analyze(&paper).unwrap().tire_contact;
    // The paper's own case lifts a tire.
    assert!(contact.lifts_off());
    let limit = contact.road_scale_limit();
    let amplitude_m = limit * paper.amplitude_m;
    let steady_m = fracride::analysis::response::lift_off::steady_road_scale_limit(
        &HalfCar::new(&paper),
        &paper,
    ) * paper.amplitude_m;
    eprintln!(
        "both tires on the road up to A = {amplitude_m:.5} m at {} km/h \
         (steady state: {steady_m:.5} m; {:?} tire closest)",
        paper.speed_kmh,
        contact.closest().wheel
    );
    for (scale, expected) in [(0.999, false), (1.001, true)] {
        let params = Params {
            amplitude_m: amplitude_m * scale,
            ..paper
        };
        assert_eq!(
            lifts_off(&mut analyzer, &params),
            expected,
            "A = {}",
            params.amplitude_m
        );
    }

    // The bump: its height scales the response in the same way.
    let bump = Params {
        bump_height_m: 0.1,
        ..bump_params()
    };
    let limit = analyzer
        .analyze(&bump)
        .unwrap()
        .tire_contact
        .road_scale_limit();
    assert!(limit.is_finite() && limit > 0.0, "{limit}");
    for (scale, expected) in [(0.999, false), (1.001, true)] {
        let params = Params {
            bump_height_m: bump.bump_height_m * limit * scale,
            ..bump
        };
        assert_eq!(
            lifts_off(&mut analyzer, &params),
            expected,
            "h = {}",
            params.bump_height_m
        );
    }
}

/// The steady-state figure from the FRF against the time response: at that amplitude the
/// larger steady tire-load oscillation, read off the record's last two seconds (the transient
/// has died out by then), just reaches the static load.
#[test]
fn the_steady_amplitude_limit_matches_the_settled_time_response() {
    let paper = Params::default();
    let limit = fracride::analysis::response::lift_off::steady_road_scale_limit(
        &HalfCar::new(&paper),
        &paper,
    );
    let params = Params {
        amplitude_m: paper.amplitude_m * limit,
        ..paper
    };
    let analysis = fracride::analysis::recompute::Analyzer::new()
        .analyze(&params)
        .unwrap();
    let g = 9.806_65;
    let wheelbase = params.a_m + params.b_m;
    let statics = [
        g * (params.body_mass_kg * params.b_m / wheelbase + params.front_axle_mass_kg),
        g * (params.body_mass_kg * params.a_m / wheelbase + params.rear_axle_mass_kg),
    ];
    let tail = ((2.0 / params.dt_s) as usize).min(analysis.response.t_s.len());
    let ratio = [2, 3]
        .iter()
        .zip(statics)
        .map(|(&output, static_n)| {
            let load = &analysis.derived[output];
            let peak = load[load.len() - tail..]
                .iter()
                .fold(0.0_f64, |m, v| m.max(v.abs()));
            peak / static_n
        })
        .fold(0.0_f64, f64::max);
    assert!(
        (ratio - 1.0).abs() < 0.01,
        "steady peak / static load = {ratio}"
    );
}
