//! A batch of points to evaluate, cut into chunks that a compute worker answers one at a time:
//! a map's pixels, a design grid's designs, or one parameter set's objectives.

use super::{evaluate_metrics, DesignSpace, MapSpec, Metric, PixelError};
use crate::model::params::InRangeParams;

/// What is evaluated, point by point.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub enum GridJob {
    /// Every pixel of a map, x outer (point `ix · ny + iy`), one value each.
    Map(MapSpec),
    /// Every design of a grid, the first axis outermost, one value per objective.
    Designs(DesignSpace),
    /// One parameter set's values of some metrics (the current design among the others).
    Point {
        /// The parameters.
        params: InRangeParams,
        /// The metrics, all on its road.
        metrics: Vec<Metric>,
    },
}

/// The values of a run of points and, for those without one, why.
#[derive(Clone, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct GridChunk {
    /// `values_per_point` values per point, in order; `None` where a point has no value.
    pub values: Vec<Option<f64>>,
    /// The points without values, as (index in the job, reason), in order.
    pub gaps: Vec<(usize, String)>,
}

impl GridChunk {
    fn push(&mut self, point: usize, outcome: Result<Vec<f64>, PixelError>, per_point: usize) {
        match outcome {
            Ok(values) => self.values.extend(values.into_iter().map(Some)),
            Err(error) => {
                self.values.extend(std::iter::repeat_n(None, per_point));
                self.gaps.push((point, error.to_string()));
            }
        }
    }
}

impl GridJob {
    /// Number of points.
    pub fn count(&self) -> usize {
        match self {
            Self::Map(map) => map.pixels(),
            Self::Designs(space) => space.count(),
            Self::Point { .. } => 1,
        }
    }

    /// Values per point.
    pub fn values_per_point(&self) -> usize {
        match self {
            Self::Map(_) => 1,
            Self::Designs(space) => space.objectives.len(),
            Self::Point { metrics, .. } => metrics.len(),
        }
    }

    /// Points per chunk: about 130 ms of work in the browser for a random-road chunk (a point
    /// evaluates the car at one to three thousand frequencies) and under 10 ms for a
    /// steady-state one (a point solves once). Each chunk's reply is taken in by the page
    /// between its frames, so fewer, larger chunks keep the fill from waiting on frames (a
    /// 32 × 32 random-road map in 128-point chunks took 2.0 s to fill for 0.54 s of
    /// computing); a recompute asked for meanwhile waits behind one chunk at most.
    pub fn chunk_points(&self) -> usize {
        let random = match self {
            Self::Map(map) => map.metric.is_random(),
            Self::Designs(space) => space.objectives.iter().any(|m| m.is_random()),
            Self::Point { metrics, .. } => metrics.iter().any(|m| m.is_random()),
        };
        if random {
            256
        } else {
            16384
        }
    }

    /// The values of the points `start..end` (clamped to the job), with the reasons of
    /// those that have none.
    pub fn evaluate(&self, start: usize, end: usize) -> GridChunk {
        let end = end.min(self.count());
        let start = start.min(end);
        let per_point = self.values_per_point();
        let mut chunk = GridChunk {
            values: Vec::with_capacity((end - start) * per_point),
            gaps: Vec::new(),
        };
        match self {
            Self::Map(map) => {
                let ny = map.y.count;
                let mut point = start;
                while point < end {
                    let (ix, iy) = (point / ny, point % ny);
                    let last = (end - ix * ny).min(ny);
                    for (k, value) in map.column(ix, iy..last).into_iter().enumerate() {
                        chunk.push(point + k, value.map(|v| vec![v]), per_point);
                    }
                    point = ix * ny + last;
                }
            }
            Self::Designs(space) => {
                for design in start..end {
                    chunk.push(design, space.evaluate(design), per_point);
                }
            }
            Self::Point { params, metrics } => {
                if start < end {
                    chunk.push(0, evaluate_metrics(params, metrics), per_point);
                }
            }
        }
        chunk
    }
}
