//! Links are untrusted input: arbitrary fragments (random bytes and strings, and entries built
//! from the known keys with garbage values: percent escapes, huge and non-finite numbers,
//! repeated keys, links beyond the length cap) must never panic the parser, and whatever state
//! it accepts must be valid: parameters and pinned run passing validation, a sweep of one to
//! four in-range values, map axes the view can draw, a comparison the app offers, and a state
//! that its own link writes back unchanged.

use fracride::analysis::explore::{Axis, Metric};
use fracride::app::url_state::{
    compare::MATCHINGS, link_fragment, parse_fragment, LinkState, Restored, MAX_FRAGMENT_BYTES,
};
use fracride::app::View;
use fracride::model::params::{ChoiceId, CHOICES, PARAMS};
use fracride::ParamId;
use proptest::prelude::*;
use proptest::sample::select;
use proptest::test_runner::TestCaseError;

/// The most points per map axis that the map view offers (its slider's limit).
const MAP_AXIS_POINTS: usize = 512;

/// How many fragments the fuzz reads; each is cheap (a parse, a validation, a write and a
/// second parse), so that many run in a few seconds.
const FRAGMENTS: u32 = 100_000;

fn param_keys() -> Vec<&'static str> {
    PARAMS.iter().map(|spec| spec.key).collect()
}

/// Every key the fragment knows, and a few near misses.
fn keys() -> Vec<&'static str> {
    let mut keys = param_keys();
    keys.extend(CHOICES.iter().map(|spec| spec.key));
    keys.extend([
        "view",
        "sweep",
        "pin",
        "map",
        "compare",
        "study",
        "bench",
        "dev",
        "crash-worker",
        "Alpha",
        "alpha ",
        " alpha",
        "k2+k4",
        "%61lpha",
        "",
        "=",
        "#",
    ]);
    keys
}

/// Builds the text of one entry from a drawn seed. Proptest draws the seeds and the shape of
/// the fragment (how many entries, which repeated, how long); the text is built here, because
/// proptest's own string strategies (regular expressions, nested unions) cost about a
/// millisecond a fragment in this profile, a hundred times the parse under test.
struct Text(u64);

impl Text {
    fn next(&mut self) -> u64 {
        // SplitMix64: every seed, 0 included, gives a different well-mixed sequence.
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    fn below(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }

    fn pick<'a, T>(&mut self, items: &'a [T]) -> &'a T {
        &items[self.below(items.len())]
    }

    fn unit(&mut self) -> f64 {
        (self.next() >> 11) as f64 / (1_u64 << 53) as f64
    }

    fn digits(&mut self, length: usize) -> String {
        (0..length)
            .map(|_| char::from(b'0' + self.below(10) as u8))
            .collect()
    }

    /// Characters from `alphabet`, at most `max`.
    fn chars_from(&mut self, alphabet: &str, max: usize) -> String {
        let alphabet: Vec<char> = alphabet.chars().collect();
        let length = self.below(max + 1);
        (0..length).map(|_| *self.pick(&alphabet)).collect()
    }

    /// Any characters (every plane, controls included), at most `max`.
    fn any_chars(&mut self, max: usize) -> String {
        let length = self.below(max + 1);
        (0..length)
            .filter_map(|_| char::from_u32((self.next() % 0x11_0000) as u32))
            .collect()
    }

    /// A number as a link may hold it, written every way, or what only looks like one.
    fn number(&mut self) -> String {
        match self.below(7) {
            0 => format!("{}", f64::from_bits(self.next())),
            1 => format!("{:e}", f64::from_bits(self.next())),
            2 => format!("{}", -30.0 + 1.0e7 * self.unit()),
            3 => format!("{}", self.unit()),
            4 => (*self.pick(&SPECIAL_NUMBERS)).to_owned(),
            // An integer longer than any float.
            5 => {
                let length = 1 + self.below(400);
                self.digits(length)
            }
            _ => {
                let mut text = String::new();
                if self.below(2) == 0 {
                    text.push('-');
                }
                let whole = self.below(21);
                text.push_str(&self.digits(whole));
                if self.below(2) == 0 {
                    let fraction = self.below(21);
                    text.push('.');
                    text.push_str(&self.digits(fraction));
                }
                if self.below(2) == 0 {
                    text.push_str(&format!("e{}", self.below(200_000) as i64 - 100_000));
                }
                text
            }
        }
    }

    /// Text of none of the expected forms: link characters in any order, any characters, or
    /// percent escapes, valid and invalid.
    fn garbage(&mut self) -> String {
        match self.below(3) {
            0 => self.chars_from(LINK_CHARS, 20),
            1 => self.any_chars(30),
            _ => (0..1 + self.below(8))
                .map(|_| match self.below(3) {
                    0 => format!("%{:02X}", self.next() as u8),
                    1 => format!("%{:02x}", self.next() as u8),
                    _ => format!("%{}", self.chars_from("%gz0&=", 2)),
                })
                .collect(),
        }
    }

    fn key(&mut self) -> &'static str {
        let keys = keys();
        keys[self.below(keys.len())]
    }

    fn list(&mut self, max: usize, mut item: impl FnMut(&mut Self) -> String) -> String {
        let count = self.below(max + 1);
        (0..count).map(|_| item(self)).collect::<Vec<_>>().join(",")
    }

    /// A value for `key`: mostly of the form it expects, with garbage in its parts, now and
    /// then a number or garbage outright.
    fn value_for(&mut self, key: &str) -> String {
        match self.below(8) {
            6 => return self.number(),
            7 => return self.garbage(),
            _ => {}
        }
        match key {
            "view" => match self.below(3) {
                0 => "FRF".to_owned(),
                _ => self.pick(&View::ALL).key().to_owned(),
            },
            "sweep" => {
                let mut text = self.key().to_owned();
                if self.below(2) == 0 {
                    text = format!("{text}+{}", self.key());
                }
                if self.below(4) != 0 {
                    text = format!("{text}:{}", self.list(7, Self::number));
                }
                text
            }
            "pin" => self.list(5, |text| format!("{}:{}", text.key(), text.number())),
            "map" => {
                let axis = |text: &mut Self| {
                    let points = if text.below(2) == 0 {
                        let length = 1 + text.below(7);
                        text.digits(length)
                    } else {
                        text.number()
                    };
                    let log = if text.below(2) == 0 { ":log" } else { "" };
                    format!(
                        "{}:{}:{}:{points}{log}",
                        text.key(),
                        text.number(),
                        text.number()
                    )
                };
                let (x, y) = (axis(self), axis(self));
                let metric = if self.below(4) == 0 {
                    self.garbage()
                } else {
                    self.pick(&Metric::ALL).spec().key.to_owned()
                };
                let flags = self.list(3, |text| {
                    (*text.pick(&["log-colours", "contours", "log", ""])).to_owned()
                });
                if flags.is_empty() {
                    format!("{x},{y},{metric}")
                } else {
                    format!("{x},{y},{metric},{flags}")
                }
            }
            "compare" => match self.below(3) {
                0 => "viscous-equivalent".to_owned(),
                1 => format!("viscous-equivalent:{}", self.pick(&MATCHINGS).0),
                _ => format!("viscous-equivalent:{}", self.garbage()),
            },
            "study" => {
                (*self.pick(&["speed", "alpha", "validation", "hysteresis", "spped"])).to_owned()
            }
            _ => match ChoiceId::from_key(key) {
                Some(id) => self.pick(&id.options()).0.to_owned(),
                None => self.number(),
            },
        }
    }

    /// One entry: mostly a key with a value, sometimes a key alone or garbage.
    fn entry(&mut self) -> String {
        match self.below(16) {
            0..=11 => {
                let key = self.key();
                format!("{key}={}", self.value_for(key))
            }
            12 | 13 => self.key().to_owned(),
            14 => self.garbage(),
            _ => format!("{}={}", self.garbage(), self.garbage()),
        }
    }
}

/// Numbers, and things like numbers, that a link may hold.
const SPECIAL_NUMBERS: [&str; 45] = [
    "1e999",
    "-1e999",
    "1e-999",
    "1e308",
    "1.8e308",
    "4.9e-324",
    "nan",
    "NaN",
    "-nan",
    "inf",
    "-inf",
    "+inf",
    "infinity",
    "-Infinity",
    "+1",
    "-0",
    "0",
    "-0.0",
    "1.",
    ".",
    "-",
    ".5",
    "1e",
    "e5",
    "0x1A",
    "1_000",
    "1,5",
    " 1",
    "1 ",
    "",
    "%31",
    "%2e5",
    "%",
    "%zz",
    "%e2%82%ac",
    "%00",
    "%FF",
    "%C3%A9",
    "١",
    "½",
    "1e+5",
    "00001",
    "0.0000001",
    "1e5 ",
    "٣",
];

/// Characters a link uses to separate and write its entries, and two that take more than a
/// byte.
const LINK_CHARS: &str = "&=#%:,+.-_ abcdefghijklmnopqrstuvwxyz0123456789é€";

/// A fragment of entries built from `seeds`, now and then with an entry repeated, or repeated
/// as a whole until it is beyond the length cap.
fn fragment() -> BoxedStrategy<String> {
    (
        select(vec!["", "#", "##", "&"]),
        prop::collection::vec(any::<u64>(), 0..12),
        select(vec!["&", "&", "&", "&&", "&#"]),
        prop_oneof![20 => Just(1_usize), 1 => 2..1000_usize],
        prop::option::of(0..12_usize),
    )
        .prop_map(|(prefix, seeds, separator, repeat, doubled)| {
            let mut entries: Vec<String> =
                seeds.into_iter().map(|seed| Text(seed).entry()).collect();
            if let Some(at) = doubled.filter(|&at| at < entries.len()) {
                let again = entries[at].clone();
                entries.push(again);
            }
            let body = entries.join(separator);
            format!("{prefix}{}", vec![body; repeat].join("&"))
        })
        .boxed()
}

/// Bytes and strings that need not look like a link at all.
fn raw() -> BoxedStrategy<String> {
    prop_oneof![
        prop::collection::vec(any::<u8>(), 0..300)
            .prop_map(|bytes| String::from_utf8_lossy(&bytes).into_owned()),
        any::<u64>().prop_map(|seed| Text(seed).any_chars(300)),
        // Long: beyond the cap, with a multi-byte character across it now and then.
        (any::<u64>(), 500..3000_usize)
            .prop_map(|(seed, n)| Text(seed).chars_from(LINK_CHARS, 8).repeat(n)),
    ]
    .boxed()
}

/// The state a restored link describes.
fn state_of(restored: &Restored) -> LinkState {
    LinkState {
        params: restored.params,
        view: restored.view.unwrap_or_default(),
        sweep: restored.sweep.clone(),
        pin: restored.pin,
        map: restored.map.clone(),
        compare: restored.compare,
    }
}

/// Everything the parser accepted is valid, and its own link reads back as the same state.
fn check(fragment: &str, restored: &Restored) -> Result<(), TestCaseError> {
    let params = &restored.params;
    prop_assert_eq!(params.validate().err(), None);
    if restored.invalid_set.is_some() {
        prop_assert_eq!(*params, fracride::Params::default());
    }
    if let Some(pin) = &restored.pin {
        prop_assert_eq!(pin.validate().err(), None, "pin {:?}", pin);
    }
    // The comparison pins its own car: a link cannot have both.
    prop_assert!(restored.pin.is_none() || restored.compare.is_none());
    if let Some(sweep) = &restored.sweep {
        prop_assert!(sweep.enabled);
        prop_assert!((1..=4).contains(&sweep.count), "{:?}", sweep);
        let valid = sweep.param.spec().valid;
        prop_assert!(
            sweep.values[..sweep.count]
                .iter()
                .all(|&v| valid.contains(v)),
            "{:?}",
            sweep
        );
    }
    if let Some(map) = &restored.map {
        for axis in [&map.x, &map.y] {
            prop_assert!(axis.points <= MAP_AXIS_POINTS, "{:?}", axis);
            let checked = Axis::new(vec![axis.key], axis.from, axis.to, axis.points, axis.log);
            prop_assert!(checked.is_ok(), "{:?}: {:?}", axis, checked);
        }
    }
    if let Some(matching) = &restored.compare {
        prop_assert!(MATCHINGS.iter().any(|(_, offered)| offered == matching));
    }
    let whole = fragment.trim_start_matches('#');
    prop_assert_eq!(
        restored.truncated_from,
        (whole.len() > MAX_FRAGMENT_BYTES).then(|| whole.chars().count())
    );
    // The note is formed without a panic, one line per kind of reason (and the cap and the
    // invalid set): at most the 17 kinds and 2 more.
    prop_assert!(restored.note_lines().len() <= 19);

    // What the app would write for this state is a link of nothing but used entries, and
    // reading it gives a state that writes and reads back as itself (the first write may round
    // a value to six digits; from then on nothing changes).
    let state = state_of(restored);
    let written = link_fragment(&state);
    prop_assert!(written.len() <= MAX_FRAGMENT_BYTES, "{}", written);
    let again = parse_fragment(&written);
    prop_assert!(
        again.ignored.is_empty(),
        "{} → {:?}",
        written,
        again.ignored
    );
    prop_assert_eq!(again.invalid_set.as_deref(), None, "{}", written);
    let state = state_of(&again);
    let third = parse_fragment(&link_fragment(&state));
    prop_assert_eq!(state_of(&third), state, "{}", written);
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig { cases: FRAGMENTS, failure_persistence: None, ..ProptestConfig::default() })]

    #[test]
    fn any_fragment_reads_without_a_panic_into_a_valid_state(
        fragment in prop_oneof![8 => fragment(), 2 => raw()]
    ) {
        let restored = parse_fragment(&fragment);
        check(&fragment, &restored)?;
    }
}

/// Each of the parameter keys with each kind of garbage, so that every key meets every kind
/// at least once whatever the random draw.
#[test]
fn every_parameter_key_with_every_kind_of_garbage_is_ignored() {
    let garbage = [
        "1e999", "-1e999", "nan", "NaN", "inf", "-inf", "", "%31", "%", "%zz", "abc", "0x10",
        "1,5", "1e", "١",
    ];
    for key in param_keys() {
        for value in garbage {
            let fragment = format!("{key}={value}");
            let restored = parse_fragment(&fragment);
            check(&fragment, &restored).unwrap();
            assert_eq!(restored.params, fracride::Params::default(), "{fragment}");
            assert_eq!(restored.ignored.len(), 1, "{fragment}");
        }
        let id = ParamId::from_key(key).unwrap();
        let valid = id.spec().valid;
        for value in [valid.min - 1.0, valid.max * 2.0 + 1.0] {
            let fragment = format!("{key}={value}");
            let restored = parse_fragment(&fragment);
            check(&fragment, &restored).unwrap();
            assert_eq!(restored.params, fracride::Params::default(), "{fragment}");
        }
    }
}
