//! The design space: maps of one metric over two parameters, and the trade-off (Pareto front)
//! between objectives over a grid of designs.
//!
//! Every value is exact and needs no time grid: on the sinusoid the steady state from the FRF
//! at the excitation frequency ([`crate::analysis::frequency::steady`]), on the random road the
//! stationary statistics ([`crate::analysis::comfort::random_road`]). A pixel therefore costs one
//! complex 4×4 solve (sinusoid) or one per quadrature node (random road), and a pixel whose
//! parameters leave their valid range is an empty value, not a failed map.

mod axis;
pub mod batch_file;
mod fit_values;
mod job;
mod map;
mod metric;
mod pareto;

pub use axis::{Axis, MAX_POINTS};
pub use batch_file::{Manifest, Shard};
pub use fit_values::{
    model_fit_of, shared_order_fit_of, shared_order_values_per_point, FIT_VALUES,
};
pub use job::{
    load_points, locus_roots, loop_of, GridChunk, GridJob, BENCHMARK_VALUES, LOAD_VALUES,
    LOCUS_VALUES, LOOP_VALUES,
};
pub use map::{MapSpec, MAX_PIXELS};
pub use metric::{Metric, MetricSpec};
pub use pareto::{non_dominated, DesignSpace};

use crate::analysis::comfort::random_road::{in_range_statistics, Unbounded};
use crate::analysis::frequency::steady::SteadyState;
use crate::model::half_car::HalfCar;
use crate::model::params::{InRangeParams, Params, RoadProfile};

/// Why a map or a design grid cannot be computed as asked.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum ExploreError {
    /// A key that is not a parameter.
    #[error("unknown parameter '{0}' (the keys are those of the model flags, e.g. speed-kmh, alpha, h2)")]
    UnknownKey(String),
    /// A key that is not a metric.
    #[error("unknown metric '{0}' (see --list-metrics)")]
    UnknownMetric(String),
    /// An axis that cannot be formed.
    #[error("axis {spec}: {why}")]
    BadAxis {
        /// The axis as given.
        spec: String,
        /// What is wrong, with the valid range.
        why: String,
    },
    /// Two axes set the same parameter.
    #[error("{0} is on two axes; each parameter may be on one only")]
    SharedKey(&'static str),
    /// More pixels or designs than one run computes.
    #[error("{count} points is more than the {max} one run computes; lower N")]
    TooManyPoints {
        /// Requested number.
        count: u128,
        /// The limit.
        max: usize,
    },
    /// A metric on the wrong road.
    #[error("metric {metric} is defined on the {needs} road, but the road is {road}; {hint}")]
    WrongRoad {
        /// The metric's key.
        metric: &'static str,
        /// The road it needs.
        needs: &'static str,
        /// The road given.
        road: &'static str,
        /// How to fix it.
        hint: &'static str,
    },
    /// Too few or too many objectives.
    #[error("{count} objectives given; a trade-off needs 2 or 3")]
    ObjectiveCount {
        /// How many were given.
        count: usize,
    },
    /// Too few or too many design axes.
    #[error("{count} design parameters given; a design grid has 1 to 3")]
    DesignCount {
        /// How many were given.
        count: usize,
    },
}

/// Why one pixel (or design) has no value. Its parameters always pass the range checks (the
/// axes lie inside the ranges, the rest was checked once), so what is left is a value that is
/// infinite: an undamped mode in the random road's band, or an undamped resonance hit
/// exactly by the sinusoid.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum PixelError {
    /// The random road's statistics are unbounded.
    #[error(transparent)]
    Unbounded(#[from] Unbounded),
    /// The value is not finite.
    #[error("the value is not finite ({0})")]
    NotFinite(f64),
    /// A parameter set of the batch is out of range.
    #[error(transparent)]
    Params(#[from] crate::model::params::ParamError),
    /// A load sweep cannot be made.
    #[error(transparent)]
    Load(crate::analysis::damping::load::LoadError),
    /// A fractional element's loop cannot be made.
    #[error(transparent)]
    Element(#[from] crate::analysis::damping::hysteresis::HysteresisError),
    /// A model cannot be fitted.
    #[error(transparent)]
    Fit(#[from] crate::analysis::fit::FitError),
}

/// Checks that every metric is defined on `params`' road.
fn check_road(metrics: &[Metric], params: &Params) -> Result<(), ExploreError> {
    for metric in metrics {
        let spec = metric.spec();
        if spec.road != params.road_profile {
            let (needs, hint) = match spec.road {
                RoadProfile::Random => ("random", "add --road random (and --road-class)"),
                _ => ("sine", "add --road sine, or pick an -rms metric"),
            };
            return Err(ExploreError::WrongRoad {
                metric: spec.key,
                needs,
                road: params.road_profile.key(),
                hint,
            });
        }
    }
    Ok(())
}

/// The values of `metrics` (all on one road) for `params`, in their order.
///
/// # Errors
/// A value is not finite, or the random road's statistics are unbounded.
pub fn evaluate_metrics(
    params: &InRangeParams,
    metrics: &[Metric],
) -> Result<Vec<f64>, PixelError> {
    if metrics.iter().any(|metric| metric.is_random()) {
        let stats = in_range_statistics(params)?;
        metrics
            .iter()
            .map(|metric| finite(metric.of_random(&stats)))
            .collect()
    } else {
        let steady = SteadyState::of(&HalfCar::new(params), params);
        metrics
            .iter()
            .map(|metric| finite(metric.of_steady(&steady, params)))
            .collect()
    }
}

/// The value of one metric for `params` (a map's pixel).
///
/// # Errors
/// The value is not finite, or the random road's statistics are unbounded.
pub fn evaluate_metric(params: &InRangeParams, metric: Metric) -> Result<f64, PixelError> {
    evaluate_metric_with_car(params, &HalfCar::new(params), metric)
}

/// [`evaluate_metric`] with the car of `params` already built.
pub(crate) fn evaluate_metric_with_car(
    params: &InRangeParams,
    car: &HalfCar,
    metric: Metric,
) -> Result<f64, PixelError> {
    if metric.is_random() {
        finite(metric.of_random(&in_range_statistics(params)?))
    } else {
        finite(metric.of_steady(&SteadyState::of(car, params), params))
    }
}

/// A metric's value, if it is one and finite (a metric on the other road has none; the
/// constructors of maps and design grids rule that out).
fn finite(value: Option<f64>) -> Result<f64, PixelError> {
    match value {
        Some(value) if value.is_finite() => Ok(value),
        Some(value) => Err(PixelError::NotFinite(value)),
        None => Err(PixelError::NotFinite(f64::NAN)),
    }
}
