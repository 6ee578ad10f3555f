//! Random parameter sets over the whole valid ranges (and beyond them): never a panic, every
//! output finite or a typed error.

use fracride::analysis::recompute::Analyzer;
use fracride::model::params::{ParamId, PARAMS};
use fracride::{Params, RearInput, RoadClass, RoadProfile};
use proptest::prelude::*;

/// A value inside the valid range of `id`, log-uniform where the range spans decades.
fn in_range(id: ParamId) -> BoxedStrategy<f64> {
    let spec = id.spec();
    let (lo, hi) = (spec.valid.min, spec.valid.max);
    if lo > 0.0 || !spec.logarithmic {
        let lo = if spec.valid.min_inclusive {
            lo
        } else {
            lo + (hi - lo) * 1e-6
        };
        (lo..=hi).boxed()
    } else {
        // [0, max] or (0, max]: log-uniform over ten decades below max, and sometimes 0.
        let floor = hi * 1e-10;
        prop_oneof![
            9 => (floor.ln()..=hi.ln()).prop_map(f64::exp),
            1 => Just(if spec.valid.min_inclusive { 0.0 } else { floor }),
        ]
        .boxed()
    }
}

fn model_params() -> impl Strategy<Value = Params> {
    let ids: Vec<ParamId> = PARAMS
        .iter()
        .map(|spec| spec.id)
        .filter(|id| !matches!(id, ParamId::TEnd | ParamId::Dt))
        .collect();
    let values: Vec<BoxedStrategy<f64>> = ids.iter().map(|&id| in_range(id)).collect();
    // Mostly the sinusoid; the random road costs ten times more per case.
    let profile = prop_oneof![
        16 => Just(RoadProfile::Sine),
        2 => Just(RoadProfile::Random),
        2 => Just(RoadProfile::Bump),
    ];
    (
        values,
        0.05..2.0_f64,
        0.05..1.0_f64,
        any::<bool>(),
        profile,
        0..RoadClass::ALL.len(),
    )
        .prop_map(
            move |(values, t_end, dt_fraction, delayed, profile, class)| {
                let mut params = Params::default();
                for (&id, value) in ids.iter().zip(values) {
                    params.set(id, value);
                }
                // A sampling fine enough for the excitation and the wheel hop (4 samples a period at
                // the coarsest), and at most 4000 samples, so that most sets pass validation and are
                // actually solved; the coarse ones are tested by `any_number_anywhere_is_validated`.
                let (front_hz, rear_hz) = params.wheel_hop_estimate_hz();
                let fastest = params.excitation_hz().max(front_hz).max(rear_hz);
                params.dt_s = (dt_fraction / (4.0 * fastest)).min(0.02);
                params.t_end_s = t_end.min(4000.0 * params.dt_s);
                params.rear_input = if delayed {
                    RearInput::Delayed
                } else {
                    RearInput::PaperPhaseLead
                };
                params.road_profile = profile;
                params.road_class = RoadClass::ALL[class];
                params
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
    #![proptest_config(ProptestConfig { cases: 10_000, failure_persistence: None, ..ProptestConfig::default() })]

    #[test]
    fn valid_ranges_give_finite_output_or_a_typed_error(params in model_params()) {
        let mut analyzer = Analyzer::new();
        match analyzer.analyze(&params) {
            Ok(analysis) => prop_assert!(all_finite(&analysis), "non-finite output for {params:?}"),
            Err(error) => prop_assert!(!error.to_string().is_empty()),
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 2_000, failure_persistence: None, ..ProptestConfig::default() })]

    #[test]
    fn any_number_anywhere_is_validated(index in 0..PARAMS.len(), value in prop_oneof![any::<f64>(), Just(f64::NAN), Just(f64::INFINITY), Just(-0.0)]) {
        let mut params = Params { t_end_s: 1.0, ..Params::default() };
        params.set(PARAMS[index].id, value);
        let mut analyzer = Analyzer::new();
        // Must return, not panic; out-of-range values are typed errors naming the key.
        if let Err(error) = analyzer.analyze(&params) {
            prop_assert!(!error.to_string().is_empty());
        }
    }
}
