//! The shareable state in the URL fragment:
//! `#alpha=0.7&speed-kmh=100&view=frf&sweep=alpha:0.3,0.5,0.7,1&pin=alpha:1`.
//!
//! Only what differs from the defaults is written, so a link stays short and readable:
//! - the parameters, under the keys of [`PARAMS`] and [`CHOICES`] (the one table the sliders,
//!   the CLI flags and the presets also read);
//! - `view=KEY`, the shown view by [`View::key`] (none for the Time view);
//! - `map=X,Y,METRIC[,log-colours][,contours]`, the map's settings when they differ from the
//!   defaults, each axis `KEY:FROM:TO:N[:log]`;
//! - `sweep=KEY:V1,V2,…`, the swept parameter and its one to four values; `KEY+PARTNER`
//!   (`k2+k4`) when the front and rear counterpart take the same values;
//! - `compare=viscous-equivalent[:MATCHING]`, the viscous-equivalent comparison (which pins
//!   its car itself, so such a link has no `pin=`), `MATCHING` one of [`compare::MATCHINGS`];
//! - `pin=KEY:VALUE,…`, the pinned run as the parameters in which it differs from the link's
//!   own parameters (`pin=alpha:1` with `alpha=0.5`: the ghost is this car at α = 1), or `pin`
//!   alone for a pin of exactly these parameters. Relative to the link's parameters rather than
//!   the defaults, because a ghost is usually "the same car with one thing changed", and the
//!   link then names exactly that change.
//!
//! Reading a link never fails: an entry that cannot be used is ignored (what it would set
//! keeps its default) and reported with the reason, one note line per kind of reason; a set
//! that fails [`Params::validate`] as a whole opens the defaults. Only the first
//! [`MAX_FRAGMENT_BYTES`] of a fragment are read. The fragment's flags `bench`, `dev`, `crash-worker` and
//! `study=NAME` belong to the app and are passed through, not reported.
//!
//! Plain Rust, no egui: tested natively (`tests/app/teaching.rs`).

use crate::analysis::damping::equivalent::Matching;
use crate::app::panels::sweep::{self, SweepSettings, MAX_VALUES};
use crate::app::views::MapView;
use crate::app::View;
use crate::model::params::{ChoiceId, CHOICES, PARAMS};
use crate::{ParamId, Params};

pub mod compare;
mod ignored;
use ignored::{group_line, group_thousands, quote};
pub use ignored::{Ignored, IgnoredReason};

/// The most significant digits a written number carries: a slider's 0.623456789 becomes
/// 0.623457, a difference no plot shows, while values typed by hand stay as typed.
pub const MAX_SIGNIFICANT_DIGITS: usize = 6;

/// The longest fragment that is read, bytes. Every state fits in well under 1000 bytes; the cap
/// keeps a pasted or generated monster link from costing time or filling the screen with notes.
pub const MAX_FRAGMENT_BYTES: usize = 4096;

/// The app's own flags in the fragment.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Flags {
    /// `bench`: run the frame-time benchmark.
    pub bench: bool,
    /// `dev`: bypass the offline service worker (index.html reads it; kept when rewriting).
    pub dev: bool,
    /// `study=NAME`: load one of the paper's studies.
    pub study: Option<String>,
    /// `crash-worker` (with `dev`): make the compute worker panic once, to check that the app
    /// reports it, starts a new worker and goes on.
    pub crash_worker: bool,
}

/// What a link describes: the parameters, the view, the sweep and the pinned run.
#[derive(Clone, Debug, PartialEq)]
pub struct LinkState {
    /// The parameters the sliders show.
    pub params: Params,
    /// The shown view.
    pub view: View,
    /// The sweep, if it is on.
    pub sweep: Option<SweepSettings>,
    /// The pinned run's parameters, if a run is pinned.
    pub pin: Option<Params>,
    /// The map's settings, when they differ from the defaults.
    pub map: Option<MapView>,
    /// The viscous-equivalent comparison's matching, when it is on (then `pin` is not written).
    pub compare: Option<Matching>,
}

impl LinkState {
    /// The state of `params` alone: the Time view, no sweep, no pin.
    pub fn of_params(params: Params) -> Self {
        Self {
            params,
            view: View::default(),
            sweep: None,
            pin: None,
            map: None,
            compare: None,
        }
    }
}

/// What a link's fragment restores.
#[derive(Clone, Debug, PartialEq)]
pub struct Restored {
    /// The parameters to open: the link's usable entries over the defaults, or the defaults
    /// when the set fails validation.
    pub params: Params,
    /// The view to show, if the link names one.
    pub view: Option<View>,
    /// The sweep to turn on, if the link has a usable one.
    pub sweep: Option<SweepSettings>,
    /// The pinned run's parameters, if the link has a usable pin.
    pub pin: Option<Params>,
    /// The map's settings, if the link has usable ones.
    pub map: Option<MapView>,
    /// The viscous-equivalent comparison's matching, if the link turns it on.
    pub compare: Option<Matching>,
    /// The entries that were not used.
    pub ignored: Vec<Ignored>,
    /// Why the link's set as a whole was refused (then [`Restored::params`] are the defaults).
    pub invalid_set: Option<String>,
    /// The app's flags.
    pub flags: Flags,
    /// Whether the link held any parameter entry (used or not).
    pub has_entries: bool,
    /// The fragment's length in characters when it was longer than [`MAX_FRAGMENT_BYTES`]
    /// (and only its start was read).
    pub truncated_from: Option<usize>,
}

/// Reads a URL fragment (with or without the leading `#`).
pub fn parse_fragment(fragment: &str) -> Restored {
    let whole = fragment.trim_start_matches('#');
    let (read, truncated) = capped(whole);
    let mut params = Params::default();
    let mut ignored = Vec::new();
    let mut flags = Flags::default();
    let mut seen: Vec<&str> = Vec::new();
    let mut has_entries = false;
    let mut view = None;
    let mut sweep = None;
    let mut map = None;
    let mut compare = None;
    // The pin's entry and its `key:value` changes, applied once the link's parameters are known.
    let mut pin: Option<(&str, Vec<(&str, &str)>)> = None;
    for entry in read.split('&').filter(|e| !e.is_empty()) {
        let ignore = |reason| Ignored {
            entry: entry.to_owned(),
            reason,
        };
        match entry.split_once('=') {
            None if entry == "bench" => flags.bench = true,
            None if entry == "dev" => flags.dev = true,
            None if entry == "crash-worker" => flags.crash_worker = true,
            None if entry == "pin" && !seen.contains(&"pin") => {
                seen.push("pin");
                pin = Some((entry, Vec::new()));
            }
            // Like every other key, the first study counts and a second is reported.
            Some(("study", _)) if flags.study.is_some() => {
                ignored.push(ignore(IgnoredReason::Duplicate));
            }
            Some(("study", name)) => flags.study = Some(name.to_owned()),
            None => {
                let known = ParamId::from_key(entry).is_some()
                    || ChoiceId::from_key(entry).is_some()
                    || matches!(entry, "view" | "sweep" | "pin" | "map" | "compare");
                if !matches!(entry, "view" | "sweep" | "pin" | "map" | "compare") {
                    has_entries = true;
                }
                ignored.push(ignore(if entry == "pin" {
                    IgnoredReason::Duplicate
                } else if known {
                    IgnoredReason::NoValue
                } else {
                    IgnoredReason::UnknownKey
                }));
            }
            Some((key, value)) => {
                let state_key = matches!(key, "view" | "sweep" | "pin" | "map" | "compare");
                if !state_key {
                    has_entries = true;
                }
                if seen.contains(&key) {
                    ignored.push(ignore(IgnoredReason::Duplicate));
                    continue;
                }
                let (used, reasons) = match key {
                    "view" => match View::from_key(value) {
                        Some(found) => {
                            view = Some(found);
                            (true, Vec::new())
                        }
                        None => (false, vec![IgnoredReason::UnknownView]),
                    },
                    "sweep" => {
                        let (found, reasons) = parse_sweep(value);
                        let used = found.is_some();
                        if found.is_some() {
                            sweep = found;
                        }
                        (used, reasons)
                    }
                    "map" => match MapView::from_link(value) {
                        Ok(found) => {
                            map = Some(found);
                            (true, Vec::new())
                        }
                        Err(why) => (false, vec![IgnoredReason::BadMap { why }]),
                    },
                    "compare" => match compare::parse_compare(value) {
                        Ok(found) => {
                            compare = Some(found);
                            (true, Vec::new())
                        }
                        Err(why) => (false, vec![IgnoredReason::BadCompare { why }]),
                    },
                    "pin" => match parse_pin(value) {
                        Ok(changes) => {
                            pin = Some((entry, changes));
                            (true, Vec::new())
                        }
                        Err(why) => (false, vec![IgnoredReason::MalformedPin { why }]),
                    },
                    _ => match apply_entry(&mut params, key, value) {
                        Some(reason) => (false, vec![reason]),
                        None => (true, Vec::new()),
                    },
                };
                ignored.extend(reasons.into_iter().map(ignore));
                if used {
                    seen.push(key);
                }
            }
        }
    }
    let invalid_set = params.validate().err().map(|error| error.to_string());
    if invalid_set.is_some() {
        params = Params::default();
    }
    let pin = pin.and_then(|(entry, changes)| {
        // The comparison pins its own run (the viscous equivalent), and the app shows that
        // one: a pin beside it is not used, and the note says so.
        if compare.is_some() {
            ignored.push(Ignored {
                entry: entry.to_owned(),
                reason: IgnoredReason::MalformedPin {
                    why: "the viscous-equivalent comparison pins its own run".to_owned(),
                },
            });
            return None;
        }
        let mut pinned = params;
        for (key, value) in changes {
            // Each change was checked on its own by `parse_pin`.
            let _ = apply_entry(&mut pinned, key, value);
        }
        match pinned.validate() {
            Ok(_) => Some(pinned),
            Err(error) => {
                ignored.push(Ignored {
                    entry: entry.to_owned(),
                    reason: IgnoredReason::MalformedPin {
                        why: format!("its parameters together are not valid ({error})"),
                    },
                });
                None
            }
        }
    });
    Restored {
        params,
        view,
        sweep,
        pin,
        map,
        compare,
        ignored,
        invalid_set,
        flags,
        has_entries,
        truncated_from: truncated.then(|| whole.chars().count()),
    }
}

/// The part of `whole` that is read: all of it, or, beyond [`MAX_FRAGMENT_BYTES`], the
/// entries that end before the cap (cut at a `&`, so that no entry is read half: a number cut
/// short would read as a different value). Returns whether it was cut.
fn capped(whole: &str) -> (&str, bool) {
    if whole.len() <= MAX_FRAGMENT_BYTES {
        return (whole, false);
    }
    let mut end = MAX_FRAGMENT_BYTES;
    while !whole.is_char_boundary(end) {
        end -= 1;
    }
    let (head, rest) = whole.split_at(end);
    if rest.starts_with('&') {
        return (head, true);
    }
    (head.rfind('&').map_or("", |at| &head[..at]), true)
}

/// Reads a number as a link or a typed field writes it: finite, with `-0` as 0.
pub fn parse_number(text: &str) -> Option<f64> {
    text.parse::<f64>()
        .ok()
        .filter(|number| number.is_finite())
        // Adding +0 turns -0 into +0 and leaves every other value as it is.
        .map(|number| number + 0.0)
}

/// Sets one `key=value` entry; returns why it cannot be used, if it cannot.
fn apply_entry(params: &mut Params, key: &str, value: &str) -> Option<IgnoredReason> {
    if let Some(id) = ParamId::from_key(key) {
        let spec = id.spec();
        let Some(number) = parse_number(value) else {
            return Some(IgnoredReason::NotANumber);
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

/// Reads `KEY[+PARTNER][:V1,V2,…]` (without values: the parameter's default sweep values).
/// Returns the sweep if at least one value is usable, and why parts of it were not used.
fn parse_sweep(value: &str) -> (Option<SweepSettings>, Vec<IgnoredReason>) {
    let (names, list) = match value.split_once(':') {
        Some((names, list)) => (names, Some(list)),
        None => (value, None),
    };
    let (first, second) = match names.split_once('+') {
        Some((first, second)) => (first, Some(second)),
        None => (names, None),
    };
    let Some(param) = ParamId::from_key(first) else {
        return (None, vec![IgnoredReason::UnknownSweepParameter]);
    };
    let partner = sweep::partner(param);
    let both_axles = match second {
        // Without a counterpart the flag changes nothing; it keeps the default.
        None => partner.is_none(),
        Some(other) if partner.is_some() && ParamId::from_key(other) == partner => true,
        Some(_) => return (None, vec![IgnoredReason::UnknownSweepParameter]),
    };
    let mut values = sweep::default_values(param);
    let mut reasons = Vec::new();
    let mut count = MAX_VALUES;
    if let Some(list) = list {
        let listed: Vec<&str> = list.split(',').collect();
        if listed.len() > MAX_VALUES {
            reasons.push(IgnoredReason::TooManySweepValues {
                count: listed.len(),
            });
        }
        let spec = param.spec();
        count = 0;
        for text in listed.into_iter().take(MAX_VALUES) {
            match parse_number(text) {
                None => reasons.push(IgnoredReason::SweepValueNotANumber {
                    value: text.to_owned(),
                }),
                Some(number) if !spec.valid.contains(number) => {
                    reasons.push(IgnoredReason::SweepValueOutOfRange {
                        value: text.to_owned(),
                        range: spec.valid,
                        unit: spec.unit,
                    });
                }
                Some(number) => {
                    values[count] = number;
                    count += 1;
                }
            }
        }
    }
    let sweep = (count > 0).then_some(SweepSettings {
        enabled: true,
        param,
        values,
        count,
        both_axles,
    });
    (sweep, reasons)
}

/// Reads `KEY:VALUE,…`, each change checked on its own; the first problem makes the whole pin
/// unusable (a ghost with some of its changes would show a run nobody pinned).
fn parse_pin(value: &str) -> Result<Vec<(&str, &str)>, String> {
    let mut changes: Vec<(&str, &str)> = Vec::new();
    for part in value.split(',') {
        let Some((key, number)) = part.split_once(':') else {
            return Err(format!("{:?} is not of the form key:value", quote(part)));
        };
        if changes.iter().any(|(seen, _)| *seen == key) {
            return Err(format!("{:?} is given twice", quote(key)));
        }
        let mut scratch = Params::default();
        if let Some(reason) = apply_entry(&mut scratch, key, number) {
            return Err(format!("{}: {}", quote(part), reason.text()));
        }
        changes.push((key, number));
    }
    Ok(changes)
}

/// The fragment (without `#`) of `params`: the entries that differ from the defaults, in the
/// order of [`PARAMS`] then [`CHOICES`]; empty for the defaults.
pub fn fragment(params: &Params) -> String {
    differences(params, &Params::default(), '=').join("&")
}

/// The `key{separator}value` entries in which `params` differ from `base`.
fn differences(params: &Params, base: &Params, separator: char) -> Vec<String> {
    let numbers = PARAMS
        .iter()
        .filter(|spec| params.get(spec.id) != base.get(spec.id))
        .map(|spec| {
            format!(
                "{}{separator}{}",
                spec.key,
                short_number(params.get(spec.id))
            )
        });
    let choices = CHOICES
        .iter()
        .filter(|spec| params.choice(spec.id) != base.choice(spec.id))
        .map(|spec| format!("{}{separator}{}", spec.key, params.choice(spec.id)));
    numbers.chain(choices).collect()
}

/// The fragment (without `#`) of a whole state: the parameters as [`fragment`] writes them,
/// then `view=`, `sweep=`, `map=` and `compare=` or `pin=` where they differ from the defaults.
pub fn link_fragment(state: &LinkState) -> String {
    let mut entries = differences(&state.params, &Params::default(), '=');
    if state.view != View::default() {
        entries.push(format!("view={}", state.view.key()));
    }
    if let Some(sweep) = &state.sweep {
        let spec = sweep.param.spec();
        let partner = sweep
            .both_axles
            .then(|| sweep::partner(sweep.param))
            .flatten()
            .map_or(String::new(), |other| format!("+{}", other.spec().key));
        let values: Vec<String> = sweep
            .values
            .iter()
            .take(sweep.count.clamp(1, MAX_VALUES))
            .map(|&value| short_number(value))
            .collect();
        entries.push(format!("sweep={}{partner}:{}", spec.key, values.join(",")));
    }
    if let Some(map) = &state.map {
        entries.push(format!("map={}", map.link()));
    }
    if let Some(value) = state.compare.as_ref().and_then(compare::compare_value) {
        entries.push(format!("compare={value}"));
    } else if let Some(pinned) = &state.pin {
        let changes = differences(pinned, &state.params, ':');
        if changes.is_empty() {
            entries.push("pin".to_owned());
        } else {
            entries.push(format!("pin={}", changes.join(",")));
        }
    }
    entries.join("&")
}

/// The fragment of `params` with the flags that survive a rewrite (`dev`); a study or bench
/// flag describes how the page was opened, not the state, so it is dropped.
pub fn fragment_with_flags(params: &Params, flags: &Flags) -> String {
    link_fragment_with_flags(&LinkState::of_params(*params), flags)
}

/// The fragment of a whole state with the flags that survive a rewrite (see
/// [`fragment_with_flags`]).
pub fn link_fragment_with_flags(state: &LinkState, flags: &Flags) -> String {
    let state = link_fragment(state);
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

impl Restored {
    /// The note's lines when something of the link was not used: the cap first, then one line
    /// per kind of reason (with a count and the first few entries), then an invalid set.
    pub fn note_lines(&self) -> Vec<String> {
        let mut lines = Vec::new();
        if let Some(length) = self.truncated_from {
            lines.push(format!(
                "the link is {} characters long; only its first {MAX_FRAGMENT_BYTES} were read \
                 (up to the last whole entry)",
                group_thousands(length)
            ));
        }
        let mut kinds: Vec<Vec<&Ignored>> = Vec::new();
        for ignored in &self.ignored {
            let kind = std::mem::discriminant(&ignored.reason);
            match kinds
                .iter_mut()
                .find(|group| std::mem::discriminant(&group[0].reason) == kind)
            {
                Some(group) => group.push(ignored),
                None => kinds.push(vec![ignored]),
            }
        }
        lines.extend(kinds.iter().map(|group| group_line(group)));
        if let Some(error) = &self.invalid_set {
            lines.push(format!(
                "the link's parameters together are not valid ({error}): opened the defaults"
            ));
        }
        lines
    }

    /// The whole note on one line (`Link: …; …`), for the console; `None` when all was used.
    pub fn note(&self) -> Option<String> {
        let lines = self.note_lines();
        (!lines.is_empty()).then(|| format!("Link: {}", lines.join("; ")))
    }
}

#[cfg(test)]
mod tests;
