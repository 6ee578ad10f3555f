//! A map: one metric over a grid of two parameters, every other parameter fixed.

use super::{
    check_road, evaluate_metric, evaluate_metric_with_car, Axis, ExploreError, Metric, PixelError,
};
use crate::model::half_car::HalfCar;
use crate::model::params::InRangeParams;

/// The most pixels of one map (and designs of one grid).
pub const MAX_PIXELS: usize = 10_000_000;

/// A map, checked: its axes, its metric and the parameters off the axes.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct MapSpec {
    /// The horizontal axis (the CSV's outer loop).
    pub x: Axis,
    /// The vertical axis.
    pub y: Axis,
    /// What each pixel shows.
    pub metric: Metric,
    /// Every parameter not on an axis (its road profile is the metric's road); the axes'
    /// parameters at their first values.
    pub base: InRangeParams,
}

impl MapSpec {
    /// A map, checked: the axes share no parameter, at most [`MAX_PIXELS`] pixels, the metric
    /// on `base`'s road. (The axes' values lie in their parameters' ranges, so every pixel's
    /// parameters do.) The axes' parameters in `base` are set to their first values.
    ///
    /// # Errors
    /// The first check that fails.
    pub fn new(
        x: Axis,
        y: Axis,
        metric: Metric,
        base: InRangeParams,
    ) -> Result<Self, ExploreError> {
        if let Some(&shared) = x.keys.iter().find(|key| y.keys.contains(key)) {
            return Err(ExploreError::SharedKey(shared.spec().key));
        }
        let count = x.count as u128 * y.count as u128;
        if count > MAX_PIXELS as u128 {
            return Err(ExploreError::TooManyPoints {
                count,
                max: MAX_PIXELS,
            });
        }
        check_road(&[metric], &base)?;
        // Every pixel sets the axes' parameters, so their values in `base` do not matter: one
        // value for them makes two maps that differ only there one map (a click on the map,
        // which sets both, does not make a new one; shards of such runs merge).
        let mut base = base;
        x.apply(&mut base, x.from);
        y.apply(&mut base, y.from);
        Ok(Self { x, y, metric, base })
    }

    /// Number of pixels, `x.count · y.count`.
    pub fn pixels(&self) -> usize {
        self.x.count * self.y.count
    }

    /// The parameters of pixel `(ix, iy)`.
    pub fn pixel_params(&self, ix: usize, iy: usize) -> InRangeParams {
        let mut params = self.base;
        self.x.apply(&mut params, self.x.value(ix));
        self.y.apply(&mut params, self.y.value(iy));
        params
    }

    /// The values of the pixels `(ix, iy)` for the given `rows` (values of `iy`, in order):
    /// one column of the map, with `x` set once and the car built once when `y` does not
    /// change it (a speed × wavelength map builds 128 cars, not 16 384).
    pub fn column(
        &self,
        ix: usize,
        rows: impl IntoIterator<Item = usize>,
    ) -> Vec<Result<f64, PixelError>> {
        let mut column_params = self.base;
        self.x.apply(&mut column_params, self.x.value(ix));
        let car = (!self.y.changes_car()).then(|| HalfCar::new(&column_params));
        rows.into_iter()
            .map(|iy| {
                let mut params = column_params;
                self.y.apply(&mut params, self.y.value(iy));
                match &car {
                    Some(car) => evaluate_metric_with_car(&params, car, self.metric),
                    None => evaluate_metric(&params, self.metric),
                }
            })
            .collect()
    }

    /// The CSV header: `KEYX,KEYY,METRIC` (the axes' names and the metric's key).
    pub fn csv_header(&self) -> String {
        format!(
            "{},{},{}",
            self.x.name(),
            self.y.name(),
            self.metric.spec().key
        )
    }

    /// The CSV row of pixel `(ix, iy)`: both values and the pixel's, empty without one; in
    /// Rust's shortest round-trip form, so that the same pixel is the same text everywhere.
    pub fn csv_row(&self, ix: usize, iy: usize, value: Option<f64>) -> String {
        let value = value.map(|v| v.to_string()).unwrap_or_default();
        format!("{},{},{value}", self.x.value(ix), self.y.value(iy))
    }

    /// The value of pixel `(ix, iy)`.
    ///
    /// # Errors
    /// The value is not finite, or the random road's statistics are unbounded.
    pub fn pixel(&self, ix: usize, iy: usize) -> Result<f64, PixelError> {
        evaluate_metric(&self.pixel_params(ix, iy), self.metric)
    }
}
