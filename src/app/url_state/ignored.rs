//! Why entries of a link were not used, and the note that says so: one line per kind of
//! reason, with a count and the first few entries, so that a long or repetitive link gives a
//! short note.

use crate::app::panels::sweep::MAX_VALUES;
use crate::app::View;
use crate::model::params::ValidRange;
use std::fmt;

/// How many entries (or keys) a grouped note line names before "…".
const NAMED_PER_LINE: usize = 3;

/// The longest entry a note quotes, characters; a longer one is cut with "…".
const QUOTED_CHARS: usize = 40;

/// The longest reason a note gives for a `pin=`, `map=` or `compare=` entry, characters: room
/// for what is wrong and the valid choices, but not for a quoted entry thousands long.
const REASON_CHARS: usize = 160;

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
    /// `view=` names no view.
    UnknownView,
    /// `sweep=` names no parameter (or a second one that is not the first one's counterpart).
    UnknownSweepParameter,
    /// One of the sweep's values is not a finite number; the other values are used.
    SweepValueNotANumber {
        /// The value as it appeared.
        value: String,
    },
    /// One of the sweep's values lies outside the swept parameter's valid range; the other
    /// values are used.
    SweepValueOutOfRange {
        /// The value as it appeared.
        value: String,
        /// Where it must lie.
        range: ValidRange,
        /// The parameter's unit ("" if dimensionless).
        unit: &'static str,
    },
    /// The sweep lists more than [`MAX_VALUES`] values; the first ones are used.
    TooManySweepValues {
        /// How many it lists.
        count: usize,
    },
    /// `pin=` cannot be used; there is no ghost.
    MalformedPin {
        /// What is wrong with it.
        why: String,
    },
    /// `map=` cannot be read.
    BadMap {
        /// What is wrong with it.
        why: String,
    },
    /// `compare=` cannot be read.
    BadCompare {
        /// What is wrong with it.
        why: String,
    },
    /// `study=` names no study (added by the app, which knows the studies).
    UnknownStudy {
        /// The valid study names.
        known: Vec<&'static str>,
    },
}

impl IgnoredReason {
    /// The reason after an entry: `unknown key`, `out of range, valid range (0, 1]`.
    pub(super) fn text(&self) -> String {
        match self {
            Self::UnknownKey => "unknown key".to_owned(),
            Self::NoValue => "not of the form key=value".to_owned(),
            Self::NotANumber => "not a number".to_owned(),
            Self::OutOfRange { range, unit } => {
                format!("out of range, valid range {range}{}", spaced(unit))
            }
            Self::UnknownOption { options } => {
                format!("unknown option, one of {}", options.join(", "))
            }
            Self::Duplicate => "duplicate, the first one is used".to_owned(),
            Self::UnknownView => format!("unknown view, one of {}", view_keys()),
            Self::UnknownSweepParameter => {
                "unknown sweep parameter, e.g. alpha, or k2+k4 for both axles".to_owned()
            }
            Self::SweepValueNotANumber { value } => {
                format!(
                    "sweep value {:?} is not a number, the other values are used",
                    quote(value)
                )
            }
            Self::SweepValueOutOfRange { value, range, unit } => format!(
                "sweep value {} is out of range, valid range {range}{}; the other values are used",
                quote(value),
                spaced(unit)
            ),
            Self::TooManySweepValues { count } => {
                format!("{count} sweep values, the first {MAX_VALUES} are used")
            }
            Self::MalformedPin { why } => format!("no pinned run: {}", cut(why, REASON_CHARS)),
            Self::BadMap { why } => {
                format!("the map keeps its settings: {}", cut(why, REASON_CHARS))
            }
            Self::BadCompare { why } => format!("no comparison: {}", cut(why, REASON_CHARS)),
            Self::UnknownStudy { known } => {
                format!("unknown study, one of {}", known.join(", "))
            }
        }
    }

    /// The line for several entries of this kind: `3 entries with an unknown key`, and whether
    /// each entry needs its own reason after it (an out-of-range value names its own range).
    fn group(&self) -> (&'static str, bool) {
        match self {
            Self::UnknownKey => ("entries with an unknown key", false),
            Self::NoValue => ("entries not of the form key=value", false),
            Self::NotANumber => ("entries that are not numbers", false),
            Self::OutOfRange { .. } => ("entries out of range", true),
            Self::UnknownOption { .. } => ("entries with an unknown option", true),
            Self::Duplicate => ("duplicate entries", false),
            Self::UnknownView => ("unknown views", true),
            Self::UnknownSweepParameter => ("sweeps of an unknown parameter", false),
            Self::SweepValueNotANumber { .. } | Self::SweepValueOutOfRange { .. } => {
                ("unusable sweep values", true)
            }
            Self::TooManySweepValues { .. } => ("sweeps with too many values", true),
            Self::MalformedPin { .. } => ("unusable pins", true),
            Self::BadMap { .. } => ("unusable map settings", true),
            Self::BadCompare { .. } => ("unusable comparisons", true),
            Self::UnknownStudy { .. } => ("unknown studies", true),
        }
    }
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
        write!(f, "{}: {}", quote(&self.entry), self.reason.text())
    }
}

/// One note line for entries ignored for the same kind of reason.
pub fn group_line(group: &[&Ignored]) -> String {
    let [single] = group else {
        let (what, own_reason) = group[0].reason.group();
        let more = if group.len() > NAMED_PER_LINE {
            ", …"
        } else {
            ""
        };
        if group[0].reason == IgnoredReason::Duplicate {
            let mut keys: Vec<&str> = Vec::new();
            for ignored in group {
                let key = ignored.entry.split('=').next().unwrap_or_default();
                if !keys.contains(&key) {
                    keys.push(key);
                }
            }
            let more = if keys.len() > NAMED_PER_LINE {
                ", …"
            } else {
                ""
            };
            let keys: Vec<String> = keys.iter().take(NAMED_PER_LINE).map(|k| quote(k)).collect();
            return format!(
                "ignored {} duplicate entries ({}{more}): the first of each key is used",
                group.len(),
                keys.join(", ")
            );
        }
        let named: Vec<String> = group
            .iter()
            .take(NAMED_PER_LINE)
            .map(|ignored| {
                if own_reason {
                    format!("{} ({})", quote(&ignored.entry), ignored.reason.text())
                } else {
                    quote(&ignored.entry)
                }
            })
            .collect();
        return format!("ignored {} {what}: {}{more}", group.len(), named.join(", "));
    };
    format!("ignored {single}")
}

/// ` unit`, or nothing for a dimensionless parameter.
fn spaced(unit: &str) -> String {
    if unit.is_empty() {
        String::new()
    } else {
        format!(" {unit}")
    }
}

/// `text`, cut to [`QUOTED_CHARS`] characters with "…" (an entry may be thousands long).
pub(super) fn quote(text: &str) -> String {
    cut(text, QUOTED_CHARS)
}

/// `text`, cut to `limit` characters with "…".
fn cut(text: &str, limit: usize) -> String {
    match text.char_indices().nth(limit) {
        Some((at, _)) => format!("{}…", &text[..at]),
        None => text.to_owned(),
    }
}

/// The view keys, for the note about an unknown one.
fn view_keys() -> String {
    View::ALL.map(View::key).join(", ")
}

/// `20000` as `20 000`: a long count read at a glance.
pub fn group_thousands(count: usize) -> String {
    let digits = count.to_string();
    let mut grouped = String::new();
    for (i, digit) in digits.chars().enumerate() {
        if i > 0 && (digits.len() - i) % 3 == 0 {
            grouped.push(' ');
        }
        grouped.push(digit);
    }
    grouped
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn counts_are_grouped_by_thousands() {
        assert_eq!(group_thousands(20_000), "20 000");
        assert_eq!(group_thousands(999), "999");
        assert_eq!(group_thousands(1_234_567), "1 234 567");
    }
}
