//! One axis of the map: its parameter, range, number of points and spacing.

use crate::analysis::explore::Axis;
use crate::model::params::ParamId;

/// One axis' settings.
#[derive(Clone, Debug, PartialEq)]
pub struct AxisSettings {
    /// The parameter on the axis.
    pub key: ParamId,
    /// First value, in the parameter's unit.
    pub from: f64,
    /// Last value.
    pub to: f64,
    /// Number of values.
    pub points: usize,
    /// Spaced evenly in log(value).
    pub log: bool,
}

impl AxisSettings {
    /// The axis with `points` values.
    pub(super) fn axis(&self, points: usize) -> Result<Axis, String> {
        Axis::new(vec![self.key], self.from, self.to, points, self.log).map_err(|e| e.to_string())
    }

    /// The axis value as a plot coordinate: `log10(value)` on a log axis.
    pub(super) fn to_plot(&self, value: f64) -> f64 {
        if self.log {
            value.log10()
        } else {
            value
        }
    }

    pub(super) fn value_at_plot(&self, coordinate: f64) -> f64 {
        if self.log {
            10f64.powf(coordinate)
        } else {
            coordinate
        }
    }

    pub(super) fn title(&self) -> String {
        let spec = self.key.spec();
        let log = if self.log { ", logarithmic" } else { "" };
        if spec.unit.is_empty() {
            format!("{}{log}", spec.symbol)
        } else {
            format!("{} ({}){log}", spec.symbol, spec.unit)
        }
    }

    /// Keeps the range inside the parameter's valid range after the key changed.
    pub(super) fn fit_to_key(&mut self) {
        let spec = self.key.spec();
        self.from = spec.slider.0;
        self.to = spec.slider.1;
        self.log = spec.logarithmic;
    }
}
