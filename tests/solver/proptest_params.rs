//! Random parameter sets. Inside the valid ranges (as `Params::validate` defines them: every
//! value in its table range, the payload within the wheelbase, the sampling fine enough, the
//! window long enough for a bump) every set must solve, with finite output; any single value
//! outside its range (below the minimum, above the maximum, NaN, ±∞) must be refused by the
//! validation with an error naming that parameter.

use fracride::analysis::recompute::{AnalysisError, Analyzer};
use fracride::analysis::response::SolveError;
use fracride::model::params::{ParamError, ParamId, ParamSpec, PARAMS, SAMPLES_PER_PERIOD_MIN};
use fracride::{Params, RearInput, RoadClass, RoadProfile};
use proptest::prelude::*;
use proptest::strategy::ValueTree;
use proptest::test_runner::TestRunner;

/// The most samples a generated run has: a valid set may have up to `MAX_SAMPLES` (2^18), but
/// the property wants thousands of solves in a few seconds, and the cost of a solve grows with
/// its samples (the default 20 s at 200 Hz is 4001 of them).
const SAMPLE_BUDGET: f64 = 4000.0;

/// A value inside the valid range of `id`, log-uniform where the range spans decades, and now
/// and then one of its ends (the largest value, and the smallest where the range includes it),
/// where an inclusive/exclusive mistake between validation and solver would show.
fn in_range(id: ParamId) -> BoxedStrategy<f64> {
    let spec = id.spec();
    let (lo, hi) = (spec.valid.min, spec.valid.max);
    let body = if lo > 0.0 || !spec.logarithmic {
        let lo = if spec.valid.min_inclusive {
            lo
        } else {
            lo + (hi - lo) * 1e-6
        };
        (lo..=hi).boxed()
    } else {
        // [0, max] or (0, max]: log-uniform over ten decades below max.
        let floor = hi * 1e-10;
        (floor.ln()..=hi.ln()).prop_map(f64::exp).boxed()
    };
    let smallest = if spec.valid.min_inclusive {
        lo
    } else if spec.logarithmic {
        hi * 1e-10
    } else {
        lo + (hi - lo) * 1e-6
    };
    prop_oneof![18 => body, 1 => Just(hi), 1 => Just(smallest)].boxed()
}

/// The parameters drawn independently: all but the time grid (derived from the others so that
/// the sampling resolves the fastest frequency) and the payload's position (drawn inside the
/// wheelbase, which depends on a and b).
fn drawn_ids() -> Vec<ParamId> {
    PARAMS
        .iter()
        .map(|spec| spec.id)
        .filter(|id| !matches!(id, ParamId::TEnd | ParamId::Dt | ParamId::PayloadPosition))
        .collect()
}

/// Builds a valid set from the drawn values: the payload at `position` ∈ [0, 1] of the
/// wheelbase from the rear axle; `dt` a fraction `dt_fraction` ∈ (0, 1] of the largest
/// sampling interval validation allows; the window `t_end` (or, for the bump, the window the
/// rear wheel needs to cross it, stretched by `1 + stretch`), at most [`SAMPLE_BUDGET`]
/// samples. A bump that cannot be resolved within the budget (a short bump on a long car, or
/// a very fast wheel hop) is driven as the sinusoid instead.
#[allow(clippy::too_many_arguments)]
fn valid_set(
    ids: &[ParamId],
    values: Vec<f64>,
    position: f64,
    t_end: f64,
    dt_fraction: f64,
    stretch: f64,
    rear_input: RearInput,
    profile: RoadProfile,
    class: RoadClass,
) -> Params {
    let mut params = Params::default();
    for (&id, value) in ids.iter().zip(values) {
        params.set(id, value);
    }
    // The ends exactly (the range includes both), the rest rounded into the wheelbase.
    params.payload_position_m = if position == 0.0 {
        -params.b_m
    } else if position == 1.0 {
        params.a_m
    } else {
        (-params.b_m + position * (params.a_m + params.b_m)).clamp(-params.b_m, params.a_m)
    };
    params.rear_input = rear_input;
    params.road_class = class;
    let (front_hz, rear_hz) = params.wheel_hop_estimate_hz();
    let hop_hz = front_hz.max(rear_hz);
    let largest_dt = |freq_hz: f64| 1.0 / (SAMPLES_PER_PERIOD_MIN * freq_hz);
    let dt = |fastest_hz: f64| (dt_fraction * largest_dt(fastest_hz)).min(0.02);
    if profile == RoadProfile::Bump {
        params.road_profile = RoadProfile::Bump;
        params.dt_s = dt(hop_hz.max(1.0 / params.bump_duration_s()));
        params.t_end_s = (params.rear_delay_s() + params.bump_duration_s()) * (1.0 + stretch);
        if params.t_end_s / params.dt_s <= SAMPLE_BUDGET && params.t_end_s <= 600.0 {
            return params;
        }
    }
    params.road_profile = if profile == RoadProfile::Random {
        RoadProfile::Random
    } else {
        RoadProfile::Sine
    };
    params.dt_s = dt(hop_hz.max(params.excitation_hz()));
    params.t_end_s = t_end.min(SAMPLE_BUDGET * params.dt_s);
    params
}

fn valid_params() -> impl Strategy<Value = Params> {
    let ids = drawn_ids();
    let values: Vec<BoxedStrategy<f64>> = ids.iter().map(|&id| in_range(id)).collect();
    // The random road costs ten times more per case; most bumps drawn over the whole ranges
    // cannot be resolved within the budget and are driven as the sinusoid (about one in five
    // stays a bump).
    let profile = prop_oneof![
        8 => Just(RoadProfile::Sine),
        2 => Just(RoadProfile::Random),
        10 => Just(RoadProfile::Bump),
    ];
    (
        values,
        prop_oneof![8 => 0.0..=1.0_f64, 1 => Just(0.0), 1 => Just(1.0)],
        0.05..2.0_f64,
        prop_oneof![9 => 0.05..1.0_f64, 1 => Just(1.0)],
        prop_oneof![9 => 0.0..1.0_f64, 1 => Just(0.0)],
        prop::sample::select(RearInput::ALL.to_vec()),
        profile,
        prop::sample::select(RoadClass::ALL.to_vec()),
    )
        .prop_map(
            move |(values, position, t_end, dt_fraction, stretch, rear, profile, class)| {
                valid_set(
                    &ids,
                    values,
                    position,
                    t_end,
                    dt_fraction,
                    stretch,
                    rear,
                    profile,
                    class,
                )
            },
        )
}

fn all_finite(analysis: &fracride::analysis::recompute::Analysis) -> bool {
    let r = &analysis.response;
    r.values.iter().flatten().flatten().all(|v| v.is_finite())
        && r.weighted.iter().flatten().all(|v| v.is_finite())
        && analysis.derived.iter().flatten().all(|v| v.is_finite())
        && analysis.iso_comfort.total_mps2.is_finite()
        && analysis.random.as_ref().is_none_or(|stats| match stats {
            // Finite values with finite error estimates, or a reason there are none.
            Ok(stats) => stats
                .dof
                .iter()
                .flatten()
                .chain(&stats.weighted)
                .chain(&stats.derived)
                .chain(stats.error_estimate.dof.iter().flatten())
                .all(|v| v.is_finite()),
            Err(unbounded) => unbounded.zeta.abs() < 1e-9,
        })
        && r.error_estimate
            .iter()
            .flatten()
            .all(|v| v.is_finite() || *v == f64::INFINITY)
        && analysis.frf.h.iter().flatten().all(|h| h.is_finite())
        && analysis
            .modes
            .iter()
            .all(|m| m.f_d_hz.is_finite() && m.zeta.is_finite())
        && analysis
            .comfort
            .running_av_mps2
            .iter()
            .all(|v| v.is_finite())
        && analysis
            .spectra
            .iter()
            .all(|s| s.amplitude.iter().all(|a| a.is_finite()))
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 1_500, failure_persistence: None, ..ProptestConfig::default() })]

    #[test]
    fn every_valid_set_solves_with_finite_output(params in valid_params()) {
        // The generator is built to meet every check of the validation; a set it refuses is a
        // mistake of the generator or of the validation, either worth knowing.
        prop_assert_eq!(params.validate().err(), None, "{:?}", params);
        let mut analyzer = Analyzer::new();
        match analyzer.analyze(&params) {
            Ok(analysis) => {
                prop_assert_eq!(analysis.params, params);
                prop_assert_eq!(analysis.response.t_s.len(), params.sample_count());
                prop_assert!(all_finite(&analysis), "non-finite output for {:?}", params);
            }
            Err(error) => prop_assert!(false, "{:?} failed: {}", params, error),
        }
    }
}

/// The generator does not quietly fall back to one case: over a thousand draws each road
/// profile and each rear input is solved at least a few dozen times.
#[test]
fn the_valid_sets_cover_every_profile_and_rear_input() {
    let mut runner = TestRunner::deterministic();
    let strategy = valid_params();
    let draws: Vec<Params> = (0..1000)
        .map(|_| strategy.new_tree(&mut runner).unwrap().current())
        .collect();
    for profile in RoadProfile::ALL {
        let count = draws.iter().filter(|p| p.road_profile == profile).count();
        assert!(count >= 50, "{profile:?}: {count} of 1000");
    }
    for rear in RearInput::ALL {
        let count = draws.iter().filter(|p| p.rear_input == rear).count();
        assert!(count >= 50, "{rear:?}: {count} of 1000");
    }
    let at_the_front_axle = draws
        .iter()
        .filter(|p| p.payload_kg > 0.0 && p.payload_position_m == p.a_m)
        .count();
    assert!(at_the_front_axle >= 20, "{at_the_front_axle} of 1000");
}

/// A value outside the valid range of `spec`: below the minimum (the minimum itself where it
/// is excluded, and −0 for an excluded 0), above the maximum (its next float among them), NaN
/// or ±∞.
fn out_of_range(spec: &'static ParamSpec) -> BoxedStrategy<f64> {
    let (min, max) = (spec.valid.min, spec.valid.max);
    let scale = |bound: f64| bound.abs().max(1.0);
    // From a billionth of the bound's size to 1e300 times it, log-uniform.
    let gap = || (1e-9_f64.ln()..1e300_f64.ln()).prop_map(f64::exp);
    let mut below = vec![
        gap().prop_map(move |gap| min - scale(min) * gap).boxed(),
        Just(next_float_down(min)).boxed(),
    ];
    if !spec.valid.min_inclusive {
        below.push(Just(min).boxed());
        if min == 0.0 {
            below.push(Just(-0.0).boxed());
        }
    }
    prop_oneof![
        4 => prop::strategy::Union::new(below),
        4 => prop_oneof![
            gap().prop_map(move |gap| max + scale(max) * gap),
            Just(next_float_up(max)),
        ],
        1 => Just(f64::NAN),
        1 => Just(f64::INFINITY),
        1 => Just(f64::NEG_INFINITY),
    ]
    .boxed()
}

/// The largest float below `x` (`f64::next_down` is newer than the crate's Rust 1.85).
fn next_float_down(x: f64) -> f64 {
    if x == 0.0 {
        -f64::from_bits(1)
    } else if x > 0.0 {
        f64::from_bits(x.to_bits() - 1)
    } else {
        f64::from_bits(x.to_bits() + 1)
    }
}

/// The smallest float above `x`, for the finite `x` of the table.
fn next_float_up(x: f64) -> f64 {
    -next_float_down(-x)
}

fn one_value_out_of_range() -> impl Strategy<Value = (&'static ParamSpec, f64)> {
    (0..PARAMS.len()).prop_flat_map(|row| {
        let spec = &PARAMS[row];
        out_of_range(spec).prop_map(move |value| (spec, value))
    })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 5_000, failure_persistence: None, ..ProptestConfig::default() })]

    #[test]
    fn a_value_outside_its_range_is_refused_naming_its_parameter((spec, value) in one_value_out_of_range()) {
        // Every other value is the paper's default, inside its range: the first refusal is
        // this parameter's.
        let mut params = Params::default();
        params.set(spec.id, value);
        let named = |error: &ParamError| matches!(
            error,
            ParamError::OutOfRange { key, .. } if *key == spec.key
        ) && error.to_string().starts_with(&format!("{} = ", spec.key));
        let refused = params.validate().expect_err("validated");
        prop_assert!(named(&refused), "{} = {}: {:?}", spec.key, value, refused);
        let refused = params.check_ranges().expect_err("range-checked");
        prop_assert!(named(&refused), "{} = {}: {:?}", spec.key, value, refused);
        // The checked set refuses the value too, and stays as it was.
        let mut checked = Params::default().check_ranges().unwrap();
        let refused = checked.set(spec.id, value).expect_err("set on a checked set");
        prop_assert!(named(&refused), "{} = {}: {:?}", spec.key, value, refused);
        prop_assert_eq!(*checked.params(), Params::default());
        // And the recompute, which validates where the set enters, refuses it the same way.
        match Analyzer::new().analyze(&params) {
            Err(AnalysisError::Solve(SolveError::InvalidParams(refused))) => {
                prop_assert!(named(&refused), "{} = {}: {:?}", spec.key, value, refused);
            }
            other => prop_assert!(false, "{} = {}: {:?}", spec.key, value, other.map(|_| ())),
        }
    }
}
