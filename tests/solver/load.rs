//! The loaded car and the single mass on a fractional element, each against something written
//! out here: the parallel-axis formulas, the springpot's root angle, the Mittag-Leffler
//! function by its power series, and the root finder run payload by payload.

use fracride::analysis::damping::load::{load_sweep, LoadModel};
use fracride::analysis::damping::sdof::Sdof;
use fracride::analysis::frequency::modes::natural_frequencies;
use fracride::model::half_car::{Dof, HalfCar};
use fracride::Params;
use num_complex::Complex64;

/// Γ(x) for x > 0 by the Lanczos approximation (g = 7, nine terms; about 1e−15 relative).
fn gamma(x: f64) -> f64 {
    const G: [f64; 9] = [
        0.999_999_999_999_809_9,
        676.520_368_121_885_1,
        -1_259.139_216_722_402_8,
        771.323_428_777_653_1,
        -176.615_029_162_140_6,
        12.507_343_278_686_905,
        -0.138_571_095_265_720_12,
        9.984_369_578_019_572e-6,
        1.505_632_735_149_311_6e-7,
    ];
    if x < 0.5 {
        return std::f64::consts::PI / ((std::f64::consts::PI * x).sin() * gamma(1.0 - x));
    }
    let x = x - 1.0;
    let t = x + 7.5;
    let sum = G[1..]
        .iter()
        .enumerate()
        .fold(G[0], |sum, (i, g)| sum + g / (x + i as f64 + 1.0));
    (2.0 * std::f64::consts::PI).sqrt() * t.powf(x + 0.5) * (-t).exp() * sum
}

/// `E_a(−z)` by its power series `Σ (−z)^k / Γ(a k + 1)`, summed until the terms are below
/// 1e−17 of the largest; for `z` up to about 30 and `a ≥ 1` the cancellation costs at most
/// five digits.
fn mittag_leffler_negative(a: f64, z: f64) -> f64 {
    let mut sum = 0.0;
    let mut largest = 0.0_f64;
    for k in 0..2000 {
        let ln_term = k as f64 * z.max(1e-300).ln() - ln_gamma(a * k as f64 + 1.0);
        let term = if k == 0 { 1.0 } else { ln_term.exp() };
        let signed = if k % 2 == 0 { term } else { -term };
        sum += signed;
        largest = largest.max(term);
        if k > 10 && term < 1e-17 * largest {
            break;
        }
    }
    sum
}

/// ln Γ(x) for x > 0, from [`gamma`] where it is finite and Stirling's series beyond.
fn ln_gamma(x: f64) -> f64 {
    if x < 150.0 {
        gamma(x).ln()
    } else {
        (x - 0.5) * x.ln() - x + 0.5 * (2.0 * std::f64::consts::PI).ln() + 1.0 / (12.0 * x)
            - 1.0 / (360.0 * x.powi(3))
    }
}

#[test]
fn the_series_reference_knows_its_closed_forms() {
    // E_1(−z) = e^{−z}, E_2(−z²) = cos z.
    // The terms reach about e^{z^{1/a}} before they cancel, so the series holds about
    // 16 − z^{1/a}/2.3 digits: E_1 is checked up to z = 5, E_2 (terms up to e^{√z}) to 20; the
    // step responses below need a = 1.2 and 1.5 up to z = 16 and 32, terms up to e^{10}.
    for z in [0.1_f64, 1.0, 5.0] {
        assert!((mittag_leffler_negative(1.0, z) - (-z).exp()).abs() < 1e-12);
    }
    for z in [0.1_f64, 1.0, 5.0, 20.0] {
        let root = z.sqrt();
        assert!((mittag_leffler_negative(2.0, z) - root.cos()).abs() < 1e-10);
    }
}

#[test]
fn the_loaded_body_follows_the_parallel_axis_theorem() {
    let (payload, position) = (300.0, 0.6);
    let params = Params {
        payload_kg: payload,
        payload_position_m: position,
        ..Params::default()
    };
    let base = Params::default();
    // By hand: the centre of mass moves to x_c = m_p x_p / (m + m_p).
    let total = base.body_mass_kg + payload;
    let shift = payload * position / total;
    let inertia = base.inertia_kgm2
        + base.body_mass_kg * shift * shift
        + payload * (position - shift) * (position - shift);
    let (a, b) = (base.a_m - shift, base.b_m + shift);
    let car = HalfCar::new(&params);
    assert_eq!(car.mass[0], total);
    assert!((car.mass[1] - inertia).abs() < 1e-9 * inertia);
    // M(s) = s² Mass + K0 + …: its pitch row couples by −a k2 + b k4 and a² k2 + b² k4.
    let (k2, k4) = (base.k2_n_per_m, base.k4_n_per_m);
    let static_part = car.dynamic_stiffness(Complex64::new(0.0, 0.0));
    assert!((static_part[(0, 1)].re - (-a * k2 + b * k4)).abs() < 1e-6);
    assert!((static_part[(1, 1)].re - (a * a * k2 + b * b * k4)).abs() < 1e-6);
    assert!((static_part[(1, 2)].re - a * k2).abs() < 1e-6);
    assert!((static_part[(1, 3)].re + b * k4).abs() < 1e-6);
    // The static tire loads share the loaded weight by the lever rule.
    let g = 9.806_65;
    let front = fracride::analysis::response::derived::static_tire_load_n(
        &params,
        fracride::model::half_car::Wheel::Front,
    );
    let expected = g * (total * b / (a + b) + base.front_axle_mass_kg);
    assert!(
        (front - expected).abs() < 1e-12 * expected,
        "{front} against {expected}"
    );
    // The unloaded car is the paper's.
    let unloaded = HalfCar::new(&Params {
        payload_position_m: 1.0,
        ..base
    });
    assert_eq!(unloaded.mass, HalfCar::new(&base).mass);
}

#[test]
fn a_springpot_alone_has_the_same_damping_ratio_under_any_mass() {
    for order in [0.3, 0.5] {
        let angle = std::f64::consts::PI / (2.0 - order);
        for mass in [100.0, 400.0, 1600.0] {
            let element = Sdof::new(mass, 0.0, 5000.0, order).unwrap();
            let root = element.root().expect("a root");
            assert!(
                (root.arg() - angle).abs() < 1e-10,
                "order {order}, mass {mass}: arg {} against π/(2−ν) = {angle}",
                root.arg()
            );
            let magnitude = (5000.0 / mass).powf(1.0 / (2.0 - order));
            assert!((root.norm() - magnitude).abs() < 1e-10 * magnitude);
        }
    }
    // With a spring the ratio falls with the mass: ζ of a dashpot is h / (2 √(k M)).
    let dashpot = Sdof::new(1000.0, 20000.0, 2000.0, 0.999_999).unwrap();
    let zeta = dashpot.zeta().unwrap();
    let expected = 2000.0 / (2.0 * (20000.0_f64 * 1000.0).sqrt());
    assert!((zeta - expected).abs() < 1e-4, "{zeta} against {expected}");
}

#[test]
fn the_springless_step_response_is_one_minus_a_mittag_leffler_function() {
    for order in [0.5, 0.8] {
        for mass in [200.0, 800.0] {
            let element = Sdof::new(mass, 0.0, 3000.0, order).unwrap();
            let unit = element.unit_frequency_rad_s();
            // Ten unit times, sampled at a fiftieth of one.
            let (t_end, dt) = (10.0 / unit, 0.02 / unit);
            let response = element.step_response(t_end, dt).unwrap();
            let exact: Vec<f64> = response
                .iter()
                .map(|&(t, _)| {
                    1.0 - mittag_leffler_negative(2.0 - order, (unit * t).powf(2.0 - order))
                })
                .collect();
            let peak = exact.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
            let worst = response
                .iter()
                .zip(&exact)
                .map(|((_, x), e)| (x - e).abs())
                .fold(0.0, f64::max);
            assert!(
                worst < 1e-7 * peak,
                "order {order}, mass {mass}: error {worst:e} of peak {peak}"
            );
        }
    }
}

#[test]
fn the_load_sweep_agrees_with_the_root_finder_payload_by_payload() {
    let params = Params {
        payload_position_m: -0.4,
        ..Params::default()
    }
    .check_ranges()
    .unwrap();
    let payloads: Vec<f64> = (0..17).map(|k| 25.0 * k as f64).collect();
    let curves = load_sweep(&params, &payloads).unwrap();
    assert_eq!(
        curves.iter().map(|c| c.model).collect::<Vec<_>>(),
        LoadModel::ALL.to_vec()
    );
    for curve in &curves {
        for point in &curve.points {
            let loaded = Params {
                payload_kg: point.payload_kg,
                ..curve.car
            };
            let modes = natural_frequencies(&loaded.validate().unwrap(), &[]);
            let find = |dof: Dof| modes.iter().find(|m| m.dominant == dof).unwrap();
            let (bounce, pitch) = (find(Dof::Bounce), find(Dof::Pitch));
            let close = |x: Option<f64>, y: f64| (x.unwrap() - y).abs() <= 1e-9 * y.abs();
            assert!(close(point.bounce_zeta, bounce.zeta), "{:?}", curve.model);
            assert!(close(point.bounce_fn_hz, bounce.f_n_hz));
            assert!(close(point.pitch_zeta, pitch.zeta));
            assert!(close(point.pitch_fn_hz, pitch.f_n_hz));
        }
    }
    // The viscous equivalent is viscous, and matched unloaded: at payload 0 its bounce f_n
    // is the fractional car's within the matching's approximation.
    let viscous = &curves[1];
    assert_eq!((viscous.car.alpha, viscous.car.beta), (1.0, 1.0));
    assert_eq!(curves[2].car.alpha, 1.0);
    assert_eq!(curves[2].car.h2, Params::default().h2);
}
#[test]
fn the_bump_overshoot_is_the_full_responses_peak() {
    // The sweep inverts zc alone; the response solver inverts every channel with its singular
    // parts subtracted. Same car, same bump, sampled at the same 0.01 s.
    let params = Params {
        payload_kg: 250.0,
        payload_position_m: 0.5,
        ..Params::default()
    };
    let curves = load_sweep(&params.check_ranges().unwrap(), &[250.0]).unwrap();
    let point = curves[0].points[0];
    let bounce_fn = point.bounce_fn_hz.unwrap();
    let t_end = params.rear_delay_s() + params.bump_duration_s() + 3.0 / bounce_fn;
    let bump = Params {
        road_profile: fracride::RoadProfile::Bump,
        t_end_s: (t_end / 0.01).round() * 0.01,
        dt_s: 0.01,
        ..params
    };
    let response = fracride::analysis::response::simulate(&bump).unwrap();
    let peak = response
        .series(Dof::Bounce, fracride::Derivative::Displacement)
        .iter()
        .fold(0.0_f64, |m, z| m.max(z.abs()));
    let expected = peak / params.bump_height_m;
    let overshoot = point.bump_overshoot.unwrap();
    assert!(
        (overshoot - expected).abs() < 1e-6 * expected,
        "{overshoot} against {expected}"
    );
}
