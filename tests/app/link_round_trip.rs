//! Any valid state written as a link reads back as itself: the parameters (drawn over the
//! table's valid ranges, every choice, then a time grid that validation accepts), the view, a
//! sweep, a pinned run, the map's settings and the viscous-equivalent comparison.
//!
//! A link writes each number with at most six significant digits (`MAX_SIGNIFICANT_DIGITS`),
//! so the drawn numbers have six; the map writes its axes in full and takes any float.

use fracride::analysis::explore::Metric;
use fracride::app::url_state::{
    compare::MATCHINGS, link_fragment_with_flags, parse_fragment, Flags, LinkState,
    MAX_FRAGMENT_BYTES,
};
use fracride::app::{SweepSettings, View};
use fracride::model::params::{CHOICES, PARAMS, SAMPLES_PER_PERIOD_MIN};
use fracride::{ParamId, Params, RearInput, RoadClass, RoadProfile};
use proptest::prelude::*;
use proptest::sample::select;

/// `value` rounded to six significant digits, as a link can carry it exactly.
fn six_digits(value: f64) -> f64 {
    format!("{value:.5e}").parse().unwrap()
}

/// A six-digit value inside the valid range of `id` (log-uniform where the range spans
/// decades), or one of its ends. The table's bounds have six digits or fewer, so the rounding
/// keeps a value inside them.
fn value_in_range(id: ParamId) -> BoxedStrategy<f64> {
    let spec = id.spec();
    let (lo, hi) = (spec.valid.min, spec.valid.max);
    let inside = if spec.logarithmic {
        let floor = if lo > 0.0 { lo } else { hi * 1e-12 };
        (floor.ln()..=hi.ln()).prop_map(f64::exp).boxed()
    } else {
        (lo..=hi).boxed()
    };
    let inside = inside
        .prop_map(six_digits)
        .prop_filter("inside the range", move |v| id.spec().valid.contains(*v));
    let ends: Vec<f64> = [lo, hi]
        .into_iter()
        .filter(|&v| spec.valid.contains(v))
        .collect();
    prop_oneof![9 => inside, 1 => select(ends)].boxed()
}

/// A valid set: every value in its range, then the payload within the wheelbase and a time
/// grid fine and short enough (both with a margin that the rounding to six digits cannot
/// cross); a bump whose window would not fit is the sinusoid instead.
fn valid_params() -> BoxedStrategy<Params> {
    let ids: Vec<ParamId> = ParamId::ALL
        .into_iter()
        .filter(|id| !matches!(id, ParamId::TEnd | ParamId::Dt | ParamId::PayloadPosition))
        .collect();
    let values: Vec<BoxedStrategy<f64>> = ids.iter().map(|&id| value_in_range(id)).collect();
    (
        values,
        0.0..=1.0_f64,
        0.01..=0.9_f64,
        0.01..=0.9_f64,
        select(RoadProfile::ALL.to_vec()),
        select(RoadClass::ALL.to_vec()),
        select(RearInput::ALL.to_vec()),
    )
        .prop_map(
            move |(values, position, dt_fraction, window_fraction, road, class, rear)| {
                let mut p = Params::default();
                for (&id, value) in ids.iter().zip(values) {
                    p.set(id, value);
                }
                p.payload_position_m =
                    six_digits(-p.b_m + position * (p.a_m + p.b_m)).clamp(-p.b_m, p.a_m);
                p.road_class = class;
                p.rear_input = rear;
                p.road_profile = road;
                let (front, rear) = p.wheel_hop_estimate_hz();
                let mut fastest = front.max(rear);
                match road {
                    RoadProfile::Sine => fastest = fastest.max(p.excitation_hz()),
                    RoadProfile::Bump => fastest = fastest.max(1.0 / p.bump_duration_s()),
                    RoadProfile::Random => {}
                }
                p.dt_s = six_digits((dt_fraction / (SAMPLES_PER_PERIOD_MIN * fastest)).min(0.9));
                let longest = (0.9 * 262_144.0 * p.dt_s).min(600.0);
                p.t_end_s = six_digits(window_fraction * longest);
                if road == RoadProfile::Bump {
                    let needed = 1.01 * (p.rear_delay_s() + p.bump_duration_s());
                    if needed < longest {
                        p.t_end_s = six_digits(needed.max(p.t_end_s));
                    } else {
                        p.road_profile = RoadProfile::Sine;
                        p.dt_s = six_digits(
                            (dt_fraction
                                / (SAMPLES_PER_PERIOD_MIN * fastest.max(p.excitation_hz())))
                            .min(0.9),
                        );
                        p.t_end_s =
                            six_digits(window_fraction * (0.9 * 262_144.0 * p.dt_s).min(600.0));
                    }
                }
                p
            },
        )
        .prop_filter("valid", |p| p.validate().is_ok())
        .boxed()
}

/// The rear counterpart of a front parameter and vice versa: a sweep may set both.
fn partner(id: ParamId) -> Option<ParamId> {
    use ParamId as P;
    let pairs = [
        (P::K1, P::K3),
        (P::K2, P::K4),
        (P::H1, P::H3),
        (P::H2, P::H4),
        (P::FrontAxleMass, P::RearAxleMass),
    ];
    pairs.into_iter().find_map(|(front, rear)| {
        (id == front)
            .then_some(rear)
            .or((id == rear).then_some(front))
    })
}

/// A sweep of one to four six-digit values of any parameter, over both axles or one; a
/// parameter without a counterpart is always "both" (the flag changes nothing for it).
fn sweep() -> BoxedStrategy<SweepSettings> {
    select(ParamId::ALL.to_vec())
        .prop_flat_map(|param| {
            (
                Just(param),
                prop::collection::vec(value_in_range(param), 1..=4),
                any::<bool>(),
            )
        })
        .prop_map(|(param, listed, both)| {
            let mut values = SweepSettings::default().values;
            values[..listed.len()].copy_from_slice(&listed);
            SweepSettings {
                enabled: true,
                param,
                values,
                count: listed.len(),
                both_axles: both || partner(param).is_none(),
            }
        })
        .boxed()
}

/// The parts of a sweep that a link holds: the values past `count` are not shown or used.
fn used(sweep: &SweepSettings) -> (bool, ParamId, usize, bool, Vec<f64>) {
    (
        sweep.enabled,
        sweep.param,
        sweep.count,
        sweep.both_axles,
        sweep.values[..sweep.count].to_vec(),
    )
}

/// One map axis as `(key, from, to, points, log)`: any floats from < to inside the key's
/// range (positive on a log axis), 2 to 512 points.
fn map_axis() -> BoxedStrategy<(ParamId, f64, f64, usize, bool)> {
    select(ParamId::ALL.to_vec())
        .prop_flat_map(|key| {
            let valid = key.spec().valid;
            let (lo, hi) = (valid.min.max(-1e6), valid.max);
            (Just(key), lo..=hi, lo..=hi, 2..=512_usize, any::<bool>())
        })
        .prop_filter_map("from < to in range", |(key, a, b, points, log)| {
            let (from, to) = (a.min(b), a.max(b));
            let valid = key.spec().valid;
            (from < to && valid.contains(from) && valid.contains(to) && (!log || from > 0.0))
                .then_some((key, from, to, points, log))
        })
        .boxed()
}

/// A whole state. The comparison pins its own car, so with it there is no pin.
fn state() -> impl Strategy<Value = LinkState> {
    (
        valid_params(),
        select(View::ALL.to_vec()),
        prop::option::of(sweep()),
        prop_oneof![2 => Just(None), 1 => Just(Some(None)), 2 => valid_params().prop_map(|p| Some(Some(p)))],
        prop::option::of((map_axis(), map_axis(), select(Metric::ALL.to_vec()), any::<bool>(), any::<bool>())),
        prop::option::of(select(MATCHINGS.map(|(_, matching)| matching).to_vec())),
    )
        .prop_map(|(params, view, sweep, pin, map, compare)| {
            // `Some(None)`: a pin of exactly the link's parameters (`pin` alone).
            let pin = pin.map(|pinned| pinned.unwrap_or(params));
            let map = map.map(|(x, y, metric, log_colour, contours)| {
                // The map's settings type is the view's own; its fields are open.
                let mut map = parse_fragment("map=alpha:0.1:1:2,h2:1:2:2,zc-amplitude")
                    .map
                    .expect("a map link");
                (map.x.key, map.x.from, map.x.to, map.x.points, map.x.log) = x;
                (map.y.key, map.y.from, map.y.to, map.y.points, map.y.log) = y;
                (map.metric, map.log_colour, map.contours) = (metric, log_colour, contours);
                map
            });
            LinkState {
                params,
                view,
                sweep,
                pin: if compare.is_some() { None } else { pin },
                map,
                compare,
            }
        })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 10_000, failure_persistence: None, ..ProptestConfig::default() })]

    #[test]
    fn a_valid_state_reads_back_from_its_link(state in state(), dev in any::<bool>()) {
        prop_assert_eq!(state.params.validate().err(), None);
        let flags = Flags { dev, ..Flags::default() };
        let link = link_fragment_with_flags(&state, &flags);
        prop_assert!(link.len() <= MAX_FRAGMENT_BYTES, "{} bytes", link.len());
        let restored = parse_fragment(&format!("#{link}"));
        prop_assert!(restored.ignored.is_empty(), "{}: {:?}", link, restored.ignored);
        prop_assert_eq!(restored.invalid_set.as_deref(), None, "{}", link);
        prop_assert_eq!(restored.flags, flags, "{}", link);
        prop_assert_eq!(restored.params, state.params, "{}", link);
        prop_assert_eq!(restored.view.unwrap_or_default(), state.view, "{}", link);
        prop_assert_eq!(restored.sweep.as_ref().map(used), state.sweep.as_ref().map(used), "{}", link);
        prop_assert_eq!(restored.pin, state.pin, "{}", link);
        prop_assert_eq!(&restored.map, &state.map, "{}", link);
        prop_assert_eq!(restored.compare, state.compare, "{}", link);
    }
}

/// The table's keys and choices are what the link writes: a change of each one alone reads
/// back, so the generated states above cannot miss a key that the link forgets.
#[test]
fn every_key_and_choice_is_written_and_read() {
    for spec in PARAMS {
        let mut params = Params::default();
        let value = if spec.valid.contains(spec.slider.1) && spec.slider.1 != spec.default {
            spec.slider.1
        } else {
            spec.slider.0
        };
        params.set(spec.id, value);
        let link = link_fragment_with_flags(&LinkState::of_params(params), &Flags::default());
        assert!(link.starts_with(&format!("{}=", spec.key)), "{link}");
        assert_eq!(parse_fragment(&link).params.get(spec.id), value, "{link}");
    }
    for spec in CHOICES {
        for (option, _) in spec.id.options() {
            let mut params = Params::default();
            assert!(params.set_choice(spec.id, option));
            let restored = parse_fragment(&link_fragment_with_flags(
                &LinkState::of_params(params),
                &Flags::default(),
            ));
            assert_eq!(restored.params.choice(spec.id), option);
        }
    }
}
