//! The random road's exact statistics against an independent integration of the same
//! integral, over the sliders' ranges of damping and order: `σ² = ∫ |T(v n)|² Gd(n) dn` by
//! adaptive Simpson with Richardson's correction on a uniform grid in `ln n` that knows
//! nothing of the car's resonances (the solver integrates by Gauss–Legendre on panels placed
//! at its roots), its integrand formed by the public single-frequency response with the
//! complex ISO weightings and `Gd` written out here. Each reference is computed at two
//! tolerances a hundredfold apart, which must agree, so that its own convergence is shown.

use fracride::analysis::comfort::random_road::{
    in_range_statistics, statistics_rows, RandomStatistics,
};
use fracride::analysis::explore::{Axis, GridJob, MapSpec, Metric, PixelError};
use fracride::analysis::frequency::harmonic::HarmonicResponse;
use fracride::analysis::recompute::{Analyzer, NoteKind};
use fracride::model::half_car::HalfCar;
use fracride::model::iso8608::BAND_CYCLES_PER_M;
use fracride::{Params, RoadProfile};

/// The outputs' variances: 12 degrees of freedom, 3 weighted, 4 derived, the road.
type Variances = [f64; 20];

/// The variances' integrand at `x = ln n`: `|g|² n Gd(n)` for every output `g`.
fn integrand(car: &HalfCar, params: &Params, x: f64) -> Variances {
    let n = x.exp();
    let response = HarmonicResponse::at(car, params, params.speed_mps() * n);
    // ISO 8608: Gd(n) = Gd(n0) (n / n0)^−2, n0 = 0.1 cycles/m.
    let weight = n * params.road_class.mean_gd_m3() * (n / 0.1).powf(-2.0);
    let mut out = [0.0; 20];
    let gains = response
        .dof
        .iter()
        .flatten()
        .chain(&response.weighted)
        .chain(&response.derived);
    for (slot, g) in out.iter_mut().zip(gains) {
        *slot = weight * g.norm_sqr();
    }
    out[19] = weight;
    out
}

/// Adaptive Simpson on `[a, b]` with Richardson's correction, bisecting until every
/// component's change is within its share `tolerance[j] (b − a)`.
#[allow(clippy::too_many_arguments)]
fn simpson(
    f: &dyn Fn(f64) -> Variances,
    (a, b): (f64, f64),
    (fa, fm, fb): (&Variances, &Variances, &Variances),
    whole: &Variances,
    tolerance: &Variances,
    depth: u32,
    evaluations: &mut usize,
) -> Variances {
    let m = 0.5 * (a + b);
    let (fl, fr) = (f(0.5 * (a + m)), f(0.5 * (m + b)));
    *evaluations += 2;
    let mut left = [0.0; 20];
    let mut right = [0.0; 20];
    for j in 0..20 {
        left[j] = (m - a) / 6.0 * (fa[j] + 4.0 * fl[j] + fm[j]);
        right[j] = (b - m) / 6.0 * (fm[j] + 4.0 * fr[j] + fb[j]);
    }
    // Converged when every change is within its share of the tolerance, or at the rounding
    // of the panel's own sum (which no bisection can lower).
    let converged = (0..20).all(|j| {
        let change = (left[j] + right[j] - whole[j]).abs();
        change <= 15.0 * tolerance[j] * (b - a)
            || change <= 64.0 * f64::EPSILON * (left[j] + right[j]).abs()
    });
    if converged || depth == 0 {
        std::array::from_fn(|j| left[j] + right[j] + (left[j] + right[j] - whole[j]) / 15.0)
    } else {
        let l = simpson(
            f,
            (a, m),
            (fa, &fl, fm),
            &left,
            tolerance,
            depth - 1,
            evaluations,
        );
        let r = simpson(
            f,
            (m, b),
            (fm, &fr, fb),
            &right,
            tolerance,
            depth - 1,
            evaluations,
        );
        std::array::from_fn(|j| l[j] + r[j])
    }
}

/// The deepest bisection of the reference: 2^−20 of its first panels, 1.3e−9 in `ln n`, far
/// below the narrowest resonance checked (ζ = 4.6e−5). Near such a resonance the integrand is
/// formed to only about ε/ζ relative (the car's dynamic stiffness is nearly singular there),
/// a noise no bisection removes; the depth bounds the work it causes.
const MAX_DEPTH: u32 = 20;

/// The variances to `relative` accuracy: composite Simpson on 4096 uniform panels of the
/// band in `ln n` for their size, then adaptive Simpson on each panel. Returns the
/// variances and the number of evaluations.
fn reference(params: &Params, relative: f64) -> (Variances, usize) {
    let car = HalfCar::new(params);
    let f = |x: f64| integrand(&car, params, x);
    let (low, high) = (BAND_CYCLES_PER_M.0.ln(), BAND_CYCLES_PER_M.1.ln());
    const PANELS: usize = 4096;
    let width = (high - low) / PANELS as f64;
    let nodes: Vec<Variances> = (0..=2 * PANELS)
        .map(|k| f(low + 0.5 * width * k as f64))
        .collect();
    let mut evaluations = nodes.len();
    let wholes: Vec<Variances> = (0..PANELS)
        .map(|p| {
            std::array::from_fn(|j| {
                width / 6.0 * (nodes[2 * p][j] + 4.0 * nodes[2 * p + 1][j] + nodes[2 * p + 2][j])
            })
        })
        .collect();
    let size: Variances = std::array::from_fn(|j| wholes.iter().map(|w| w[j]).sum::<f64>());
    let tolerance: Variances = std::array::from_fn(|j| relative * size[j] / (high - low));
    let mut total = [0.0; 20];
    for (p, whole) in wholes.iter().enumerate() {
        let a = low + width * p as f64;
        let panel = simpson(
            &f,
            (a, a + width),
            (&nodes[2 * p], &nodes[2 * p + 1], &nodes[2 * p + 2]),
            whole,
            &tolerance,
            MAX_DEPTH,
            &mut evaluations,
        );
        for j in 0..20 {
            total[j] += panel[j];
        }
    }
    (total, evaluations)
}

/// The solver's RMS values and error estimates in the reference's order.
fn solver_rms(stats: &RandomStatistics) -> Vec<(String, f64, f64)> {
    let rows = statistics_rows(Some(stats));
    // The rows list the 12 degrees of freedom, 3 weighted and 4 derived outputs in the
    // reference's order, then the two comfort totals, which are not integrals of their own.
    let mut out: Vec<(String, f64, f64)> = rows[..19]
        .iter()
        .map(|row| (row.key.clone(), row.rms, row.error_estimate))
        .collect();
    out.push((
        "road".into(),
        stats.road_rms_m,
        stats.error_estimate.road_rms_m,
    ));
    out
}

fn random(params: Params) -> Params {
    Params {
        road_profile: RoadProfile::Random,
        ..params
    }
}

/// Parameter sets across the sliders' ranges: the paper's car, the low orders and light
/// dampings where a fixed grid failed, viscous dampers of little damping, a heavy body,
/// slow and fast driving, and a seat ahead of the centre on a rough road.
fn cases() -> Vec<(&'static str, Params)> {
    let d = Params::default();
    vec![
        ("the paper's car", d),
        (
            "α = 0.1, h2 = 1000",
            Params {
                alpha: 0.1,
                h2: 1000.0,
                ..d
            },
        ),
        (
            "α = 0.05, h2 = h4 = 500",
            Params {
                alpha: 0.05,
                h2: 500.0,
                h4: 500.0,
                ..d
            },
        ),
        (
            "α = β = 0.05, h2 = h4 = 300, h1 = h3 = 50",
            Params {
                alpha: 0.05,
                beta: 0.05,
                h2: 300.0,
                h4: 300.0,
                h1: 50.0,
                h3: 50.0,
                ..d
            },
        ),
        (
            "α = β = 1, h2 = h4 = 50, h1 = h3 = 5",
            Params {
                alpha: 1.0,
                beta: 1.0,
                h2: 50.0,
                h4: 50.0,
                h1: 5.0,
                h3: 5.0,
                ..d
            },
        ),
        (
            "α = β = 1, every h = 1 (least ζ 4.6e-5)",
            Params {
                alpha: 1.0,
                beta: 1.0,
                h1: 1.0,
                h2: 1.0,
                h3: 1.0,
                h4: 1.0,
                ..d
            },
        ),
        (
            "heavy body, m = 3000 kg, I = 35000 kg·m²",
            Params {
                body_mass_kg: 3000.0,
                inertia_kgm2: 35000.0,
                ..d
            },
        ),
        (
            "20 km/h",
            Params {
                speed_kmh: 20.0,
                ..d
            },
        ),
        (
            "150 km/h, α = 0.2",
            Params {
                speed_kmh: 150.0,
                alpha: 0.2,
                ..d
            },
        ),
        (
            "class E, 120 km/h, α = 0.7, β = 0.3, seat 0.8 m ahead",
            Params {
                road_class: fracride::RoadClass::E,
                speed_kmh: 120.0,
                alpha: 0.7,
                beta: 0.3,
                seat_offset_m: 0.8,
                ..d
            },
        ),
    ]
    .into_iter()
    .map(|(name, params)| (name, random(params)))
    .collect()
}

#[test]
fn the_statistics_match_an_independent_integration_for_any_damping() {
    for (name, params) in cases() {
        let started = std::time::Instant::now();
        let (coarse, _) = reference(&params, 1e-9);
        let (fine, evaluations) = reference(&params, 1e-11);
        let reference_s = started.elapsed().as_secs_f64();
        let stats = in_range_statistics(&params.check_ranges().unwrap()).unwrap();
        let mut worst = (0.0, 0.0_f64, String::new());
        for (j, (key, rms, estimate)) in solver_rms(&stats).into_iter().enumerate() {
            let (coarse, fine) = (coarse[j].sqrt(), fine[j].sqrt());
            // The reference's own convergence: a hundredfold tolerance changes it by less
            // than the accuracy it checks.
            let convergence = (coarse - fine).abs() / fine;
            assert!(
                convergence < 1e-9,
                "{name}, {key}: reference moved {convergence:e}"
            );
            let error = (rms - fine).abs();
            assert!(
                error <= 1e-8 * fine,
                "{name}, {key}: {rms} against {fine}, relative {:e}",
                error / fine
            );
            assert!(
                error <= 10.0 * estimate,
                "{name}, {key}: error {error:e} above 10 × the estimate {estimate:e}"
            );
            if error / fine > worst.0 {
                worst = (error / fine, estimate / fine, key);
            }
        }
        println!(
            "{name}: {} evaluations against the reference's {evaluations} ({reference_s:.1} s); \
             worst relative error {:.1e} ({}, estimate {:.1e})",
            stats.evaluations, worst.0, worst.2, worst.1
        );
    }
}

#[test]
fn an_undamped_car_has_no_finite_statistics_anywhere() {
    let undamped = random(Params {
        h1: 0.0,
        h2: 0.0,
        h3: 0.0,
        h4: 0.0,
        ..Params::default()
    });
    let unbounded = in_range_statistics(&undamped.check_ranges().unwrap()).unwrap_err();
    let reason = unbounded.to_string();
    assert!(reason.starts_with("unbounded: the ") && reason.contains("is undamped"));
    assert!(unbounded.zeta.abs() < 1e-9, "{unbounded:?}");
    // A damping too small for a double to carry is the same.
    let barely = random(Params {
        h1: 1e-5,
        h2: 1e-5,
        h3: 1e-5,
        h4: 1e-5,
        ..undamped
    });
    let rounding = in_range_statistics(&barely.check_ranges().unwrap()).unwrap_err();
    assert!(
        rounding.to_string().contains("to within rounding"),
        "{rounding}"
    );

    // The full recompute: no statistics, and the reason among its notes.
    let analysis = Analyzer::new()
        .analyze(&undamped.validate().unwrap())
        .unwrap();
    assert_eq!(
        analysis.random.as_ref().unwrap().as_ref().unwrap_err(),
        &unbounded
    );
    assert!(analysis
        .notes
        .iter()
        .any(|note| note.kind == NoteKind::Unbounded && note.text.starts_with(&reason)));

    // A map's pixel: no value, with the reason.
    let map = MapSpec::new(
        Axis::parse("alpha:0.5:1:2", false).unwrap(),
        Axis::parse("h2=h4:0:100:2", false).unwrap(),
        Metric::AwzRms,
        Params {
            h2: 1.0,
            h4: 1.0,
            ..undamped
        }
        .check_ranges()
        .unwrap(),
    )
    .unwrap();
    let column = map.column(0, 0..2);
    assert!(matches!(&column[0], Err(PixelError::Unbounded(u)) if u.to_string() == reason));
    assert!(column[1].as_ref().is_ok_and(|value| value.is_finite()));
    // What the compute worker sends the app's map: a blank with the reason.
    let chunk = GridJob::Map(map.clone()).evaluate(0, 4);
    assert_eq!(
        chunk.values.iter().map(Option::is_some).collect::<Vec<_>>(),
        [false, true, false, true]
    );
    assert_eq!(chunk.gaps, [(0, reason.clone()), (2, reason.clone())]);
}

#[test]
fn maps_over_every_order_agree_pixel_by_pixel_with_the_statistics() {
    let base = random(Params::default());
    let map = MapSpec::new(
        Axis::parse("alpha:0.05:1:6", false).unwrap(),
        Axis::parse("h2=h4:100:2000:4", false).unwrap(),
        Metric::AwzRms,
        base.check_ranges().unwrap(),
    )
    .unwrap();
    for ix in 0..map.x.count {
        for (iy, value) in map.column(ix, 0..map.y.count).into_iter().enumerate() {
            let pixel = map.pixel_params(ix, iy);
            let stats = in_range_statistics(&pixel).unwrap();
            assert_eq!(value.unwrap(), stats.weighted[0], "pixel ({ix}, {iy})");
        }
    }
}
