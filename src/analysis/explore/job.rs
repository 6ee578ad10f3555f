//! A batch of points to evaluate, cut into chunks that a compute worker answers one at a time:
//! a map's pixels, a design grid's designs, or one parameter set's objectives.

use super::{DesignSpace, Evaluator, MapSpec, Metric};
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

    /// Points per chunk: about 50 ms of work in the browser for a random-road chunk (a point
    /// integrates a thousand nodes) and under 10 ms for a steady-state one (a point solves
    /// once). Each chunk's reply is taken in by the page between its frames, so fewer, larger
    /// chunks keep the worker busy while the page draws; a recompute asked for meanwhile waits
    /// behind one chunk at most.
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

    /// The values of the points `start..end` (clamped to the job), `values_per_point` per
    /// point in order; `None` where a point has no value.
    pub fn evaluate(
        &self,
        evaluator: &mut Evaluator,
        start: usize,
        end: usize,
    ) -> Vec<Option<f64>> {
        let end = end.min(self.count());
        let start = start.min(end);
        match self {
            Self::Map(map) => {
                let ny = map.y.count;
                let mut values = Vec::with_capacity(end - start);
                let mut point = start;
                while point < end {
                    let (ix, iy) = (point / ny, point % ny);
                    let last = (end - ix * ny).min(ny);
                    values.extend(
                        map.column(evaluator, ix, iy..last)
                            .into_iter()
                            .map(Result::ok),
                    );
                    point = ix * ny + last;
                }
                values
            }
            Self::Designs(space) => (start..end)
                .flat_map(|design| match space.evaluate(evaluator, design) {
                    Ok(values) => values.into_iter().map(Some).collect(),
                    Err(_) => vec![None; space.objectives.len()],
                })
                .collect(),
            Self::Point { params, metrics } => match evaluator.evaluate(params, metrics) {
                Ok(values) => values.into_iter().map(Some).collect(),
                Err(_) => vec![None; metrics.len()],
            },
        }
    }
}
