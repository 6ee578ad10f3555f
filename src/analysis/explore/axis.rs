//! One axis of a map or of a design grid: which parameters it sets (one, or several tied to
//! one value, `h2=h4`), its range, its number of points and its spacing.

use super::ExploreError;
use crate::model::params::{InRangeParams, ParamGroup, ParamId};

/// The most points on one axis (a 4 k screen's width, and then some).
pub const MAX_POINTS: usize = 100_000;

/// An axis: the parameters `keys` all set to each of `count` values from `from` to `to`
/// (endpoints included), spaced evenly in the value or in its logarithm.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Axis {
    /// The parameters set (several: tied to one value, e.g. front and rear damping).
    pub keys: Vec<ParamId>,
    /// The first value, in the parameters' unit.
    pub from: f64,
    /// The last value.
    pub to: f64,
    /// Number of values, at least 2.
    pub count: usize,
    /// Whether the values are spaced evenly in `log(value)`.
    pub log: bool,
}

impl Axis {
    /// An axis, checked: known, distinct keys; `from < to`, both finite and inside every
    /// key's valid range (positive on a log axis); `2 ≤ count ≤` [`MAX_POINTS`].
    ///
    /// # Errors
    /// The first check that fails, naming the axis' keys and the valid range.
    pub fn new(
        keys: Vec<ParamId>,
        from: f64,
        to: f64,
        count: usize,
        log: bool,
    ) -> Result<Self, ExploreError> {
        let axis = Self {
            keys,
            from,
            to,
            count,
            log,
        };
        let name = axis.name();
        if axis.keys.is_empty() {
            return Err(ExploreError::BadAxis {
                spec: name,
                why: "it names no parameter".into(),
            });
        }
        for (i, key) in axis.keys.iter().enumerate() {
            if axis.keys[..i].contains(key) {
                return Err(ExploreError::BadAxis {
                    spec: name,
                    why: format!("{} is named twice", key.spec().key),
                });
            }
        }
        if !(2..=MAX_POINTS).contains(&count) {
            return Err(ExploreError::BadAxis {
                spec: name,
                why: format!("N = {count} points; valid range [2, {MAX_POINTS}]"),
            });
        }
        if !(from.is_finite() && to.is_finite() && from < to) {
            return Err(ExploreError::BadAxis {
                spec: name,
                why: format!("FROM = {from} must be less than TO = {to}"),
            });
        }
        if log && from <= 0.0 {
            return Err(ExploreError::BadAxis {
                spec: name,
                why: format!("a logarithmic axis needs FROM > 0, not {from}"),
            });
        }
        for key in &axis.keys {
            let spec = key.spec();
            for value in [from, to] {
                if !spec.valid.contains(value) {
                    return Err(ExploreError::BadAxis {
                        spec: name,
                        why: format!(
                            "{} = {value} is outside its valid range {}{}",
                            spec.key,
                            spec.valid,
                            if spec.unit.is_empty() {
                                String::new()
                            } else {
                                format!(" {}", spec.unit)
                            }
                        ),
                    });
                }
            }
        }
        Ok(axis)
    }

    /// Parses `KEY:FROM:TO:N` (`KEY` may be several keys joined by `=`, set to one value),
    /// as the CLI's `--x`, `--y` and `--design` take it.
    ///
    /// # Errors
    /// An unknown key, a field that is not a number, or a check of [`Axis::new`].
    pub fn parse(spec: &str, log: bool) -> Result<Self, ExploreError> {
        let bad = |why: String| ExploreError::BadAxis {
            spec: spec.to_owned(),
            why,
        };
        let fields: Vec<&str> = spec.split(':').collect();
        let [keys, from, to, count] = fields[..] else {
            return Err(bad("expected KEY:FROM:TO:N".into()));
        };
        let keys = keys
            .split('=')
            .map(|key| {
                ParamId::from_key(key.trim())
                    .ok_or_else(|| ExploreError::UnknownKey(key.trim().to_owned()))
            })
            .collect::<Result<Vec<_>, _>>()?;
        let number = |field: &str, name: &str| {
            field
                .trim()
                .parse::<f64>()
                .map_err(|_| bad(format!("{name} = '{field}' is not a number")))
        };
        let count = count
            .trim()
            .parse::<usize>()
            .map_err(|_| bad(format!("N = '{count}' is not a whole number ≥ 2")))?;
        Self::new(keys, number(from, "FROM")?, number(to, "TO")?, count, log).map_err(|error| {
            match error {
                ExploreError::BadAxis { why, .. } => bad(why),
                other => other,
            }
        })
    }

    /// The axis' name: its keys joined by `=` (`h2=h4`).
    pub fn name(&self) -> String {
        let keys: Vec<&str> = self.keys.iter().map(|key| key.spec().key).collect();
        keys.join("=")
    }

    /// Its label with the unit, for an axis title: `v (km/h)`, `h2 = h4 (N·s^α/m)`.
    pub fn title(&self) -> String {
        let symbols: Vec<&str> = self.keys.iter().map(|key| key.spec().symbol).collect();
        let unit = self.keys.first().map_or("", |key| key.spec().unit);
        if unit.is_empty() {
            symbols.join(" = ")
        } else {
            format!("{} ({unit})", symbols.join(" = "))
        }
    }

    /// The `i`-th value; the last one is `to` exactly.
    pub fn value(&self, i: usize) -> f64 {
        if i >= self.count - 1 {
            return self.to;
        }
        self.value_at(i as f64)
    }

    /// The value at a fractional index (0 at `from`, `count − 1` at `to`, clamped to them):
    /// the inverse of [`Axis::position`], for drawing between the grid's values.
    pub fn value_at(&self, position: f64) -> f64 {
        let fraction = (position / (self.count - 1) as f64).clamp(0.0, 1.0);
        if self.log {
            self.from * (self.to / self.from).powf(fraction)
        } else {
            self.from + (self.to - self.from) * fraction
        }
    }

    /// Where `value` falls on the axis, 0 at `from` and `count − 1` at `to` (a fractional
    /// index, for drawing and for mapping a click back).
    pub fn position(&self, value: f64) -> f64 {
        let last = (self.count - 1) as f64;
        if self.log {
            (value / self.from).ln() / (self.to / self.from).ln() * last
        } else {
            (value - self.from) / (self.to - self.from) * last
        }
    }

    /// Sets every parameter of the axis to `value`, clamped to the axis (inside which every
    /// key's range holds, checked by [`Axis::new`]).
    pub fn apply(&self, params: &mut InRangeParams, value: f64) {
        let value = value.clamp(self.from, self.to);
        for &key in &self.keys {
            params
                .set(key, value)
                .expect("the axis lies inside its keys' ranges");
        }
    }

    /// Whether the axis sets a parameter of the car itself (masses, geometry, stiffness,
    /// damping, orders), so that each of its values needs a car of its own.
    pub fn changes_car(&self) -> bool {
        self.keys.iter().any(|key| {
            matches!(
                key.spec().group,
                ParamGroup::Suspension | ParamGroup::Tires | ParamGroup::BodyAndAxles
            )
        })
    }
}
