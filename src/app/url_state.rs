//! The shareable state: the parameters in the URL fragment, `#alpha=0.7&speed-kmh=100`.
//!
//! Only entries that differ from the defaults are written, under the keys of [`PARAMS`] and
//! [`CHOICES`] (the one table the sliders, the CLI flags and the presets also read), so a link
//! stays short and readable. Reading a link never fails: an entry that cannot be used is
//! ignored (its parameter keeps its default) and reported with the reason, and a set that fails
//! [`Params::validate`] as a whole opens the defaults. The fragment's flags `bench`, `dev` and
//! `study=NAME` belong to the app and are passed through, not reported.
//!
//! Plain Rust, no egui: tested natively (`tests/app_url_state.rs`).

use crate::model::params::{ChoiceId, ValidRange, CHOICES, PARAMS};
use crate::{ParamId, Params};
use std::fmt;

/// The most significant digits a written number carries: a slider's 0.623456789 becomes
/// 0.623457, a difference no plot shows, while values typed by hand stay as typed.
pub const MAX_SIGNIFICANT_DIGITS: usize = 6;

/// The app's own flags in the fragment.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Flags {
    /// `bench`: run the frame-time benchmark.
    pub bench: bool,
    /// `dev`: bypass the offline service worker (index.html reads it; kept when rewriting).
    pub dev: bool,
    /// `study=NAME`: load one of the paper's studies.
    pub study: Option<String>,
}

/// Why an entry of a link was not used.
#[derive(Clone, Debug, PartialEq)]
pub enum IgnoredReason {
    /// The key names no parameter.
    UnknownKey,
    /// The entry has no `=`.
    NoValue,
    /// The value of a numeric parameter is not a finite number.
    NotANumber,
    /// The number lies outside the parameter's valid range.
    OutOfRange {
        /// Where it must lie.
        range: ValidRange,
        /// The parameter's unit ("" if dimensionless).
        unit: &'static str,
    },
    /// The value of a choice is none of its options.
    UnknownOption {
        /// The valid option keys.
        options: Vec<&'static str>,
    },
    /// The key appeared before; the first occurrence is used.
    Duplicate,
}

/// One entry of a link that was not used, with the reason.
#[derive(Clone, Debug, PartialEq)]
pub struct Ignored {
    /// The entry as it appeared, e.g. `alpha=1.5`.
    pub entry: String,
    /// Why it was ignored.
    pub reason: IgnoredReason,
}

impl fmt::Display for Ignored {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let entry = &self.entry;
        match &self.reason {
            IgnoredReason::UnknownKey => write!(f, "{entry}: unknown key"),
            IgnoredReason::NoValue => write!(f, "{entry}: not of the form key=value"),
            IgnoredReason::NotANumber => write!(f, "{entry}: not a number"),
            IgnoredReason::OutOfRange { range, unit } => {
                let unit = if unit.is_empty() {
                    String::new()
                } else {
                    format!(" {unit}")
                };
                write!(f, "{entry}: out of range, valid range {range}{unit}")
            }
            IgnoredReason::UnknownOption { options } => {
                write!(f, "{entry}: unknown option, one of {}", options.join(", "))
            }
            IgnoredReason::Duplicate => write!(f, "{entry}: duplicate, the first one is used"),
        }
    }
}

/// What a link's fragment restores.
#[derive(Clone, Debug, PartialEq)]
pub struct Restored {
    /// The parameters to open: the link's usable entries over the defaults, or the defaults
    /// when the set fails validation.
    pub params: Params,
    /// The entries that were not used.
    pub ignored: Vec<Ignored>,
    /// Why the link's set as a whole was refused (then [`Restored::params`] are the defaults).
    pub invalid_set: Option<String>,
    /// The app's flags.
    pub flags: Flags,
    /// Whether the link held any parameter entry (used or not).
    pub has_entries: bool,
}

impl Restored {
    /// The note to show when something of the link was not used, one line per reason.
    pub fn note(&self) -> Option<String> {
        let mut lines: Vec<String> = self
            .ignored
            .iter()
            .map(|ignored| format!("ignored {ignored}"))
            .collect();
        if let Some(error) = &self.invalid_set {
            lines.push(format!(
                "the link's parameters together are not valid ({error}): opened the defaults"
            ));
        }
        (!lines.is_empty()).then(|| format!("Link: {}", lines.join("; ")))
    }
}

/// Reads a URL fragment (with or without the leading `#`).
pub fn parse_fragment(fragment: &str) -> Restored {
    let mut params = Params::default();
    let mut ignored = Vec::new();
    let mut flags = Flags::default();
    let mut seen: Vec<&str> = Vec::new();
    let mut has_entries = false;
    for entry in fragment
        .trim_start_matches('#')
        .split('&')
        .filter(|e| !e.is_empty())
    {
        let ignore = |reason| Ignored {
            entry: entry.to_owned(),
            reason,
        };
        match entry.split_once('=') {
            None if entry == "bench" => flags.bench = true,
            None if entry == "dev" => flags.dev = true,
            Some(("study", name)) => flags.study = Some(name.to_owned()),
            None => {
                has_entries = true;
                let known =
                    ParamId::from_key(entry).is_some() || ChoiceId::from_key(entry).is_some();
                ignored.push(ignore(if known {
                    IgnoredReason::NoValue
                } else {
                    IgnoredReason::UnknownKey
                }));
            }
            Some((key, value)) => {
                has_entries = true;
                if seen.contains(&key) {
                    ignored.push(ignore(IgnoredReason::Duplicate));
                    continue;
                }
                if let Some(reason) = apply_entry(&mut params, key, value) {
                    ignored.push(ignore(reason));
                } else {
                    seen.push(key);
                }
            }
        }
    }
    let invalid_set = params.validate().err().map(|error| error.to_string());
    if invalid_set.is_some() {
        params = Params::default();
    }
    Restored {
        params,
        ignored,
        invalid_set,
        flags,
        has_entries,
    }
}

/// Sets one `key=value` entry; returns why it cannot be used, if it cannot.
fn apply_entry(params: &mut Params, key: &str, value: &str) -> Option<IgnoredReason> {
    if let Some(id) = ParamId::from_key(key) {
        let spec = id.spec();
        let number = match value.parse::<f64>() {
            Ok(number) if number.is_finite() => number,
            _ => return Some(IgnoredReason::NotANumber),
        };
        if !spec.valid.contains(number) {
            return Some(IgnoredReason::OutOfRange {
                range: spec.valid,
                unit: spec.unit,
            });
        }
        params.set(id, number);
        None
    } else if let Some(id) = ChoiceId::from_key(key) {
        (!params.set_choice(id, value)).then(|| IgnoredReason::UnknownOption {
            options: id.options().into_iter().map(|(key, _)| key).collect(),
        })
    } else {
        Some(IgnoredReason::UnknownKey)
    }
}

/// The fragment (without `#`) of `params`: the entries that differ from the defaults, in the
/// order of [`PARAMS`] then [`CHOICES`]; empty for the defaults.
pub fn fragment(params: &Params) -> String {
    let defaults = Params::default();
    let numbers = PARAMS
        .iter()
        .filter(|spec| params.get(spec.id) != defaults.get(spec.id))
        .map(|spec| format!("{}={}", spec.key, short_number(params.get(spec.id))));
    let choices = CHOICES
        .iter()
        .filter(|spec| params.choice(spec.id) != defaults.choice(spec.id))
        .map(|spec| format!("{}={}", spec.key, params.choice(spec.id)));
    numbers.chain(choices).collect::<Vec<_>>().join("&")
}

/// The fragment of `params` with the flags that survive a rewrite (`dev`); a study or bench
/// flag describes how the page was opened, not the state, so it is dropped.
pub fn fragment_with_flags(params: &Params, flags: &Flags) -> String {
    let state = fragment(params);
    match (flags.dev, state.is_empty()) {
        (true, true) => "dev".to_owned(),
        (true, false) => format!("dev&{state}"),
        (false, _) => state,
    }
}

/// The shortest decimal form of `value` with at most [`MAX_SIGNIFICANT_DIGITS`] significant
/// digits that reads back as `value`; otherwise `value` rounded to that many digits.
pub fn short_number(value: f64) -> String {
    for digits in 1..=MAX_SIGNIFICANT_DIGITS {
        let text = format_significant(value, digits);
        if text.parse::<f64>().ok() == Some(value) {
            return text;
        }
    }
    format_significant(value, MAX_SIGNIFICANT_DIGITS)
}

/// `value` with `digits` significant digits, in plain decimal notation without trailing zeros
/// (exponent notation only for very small or large magnitudes).
fn format_significant(value: f64, digits: usize) -> String {
    if value == 0.0 || !value.is_finite() {
        return format!("{value}");
    }
    let exponent = value.abs().log10().floor() as i32;
    if !(-5..=12).contains(&exponent) {
        let text = format!("{:.*e}", digits.saturating_sub(1), value);
        return text
            .split_once('e')
            .map(|(mantissa, power)| format!("{}e{power}", trim_zeros(mantissa)))
            .unwrap_or(text);
    }
    let decimals = (digits as i32 - 1 - exponent).max(0) as usize;
    let text = format!("{value:.decimals$}");
    // Rounding may reach a whole power of ten (9.9999995 → 10.00000): still correct.
    trim_zeros(&text)
}

fn trim_zeros(text: &str) -> String {
    if text.contains('.') {
        text.trim_end_matches('0').trim_end_matches('.').to_owned()
    } else {
        text.to_owned()
    }
}
