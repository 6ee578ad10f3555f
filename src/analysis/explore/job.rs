//! A batch of points to evaluate, cut into chunks that a compute worker answers one at a time:
//! a map's pixels, a design grid's designs, one parameter set's objectives, a root locus, a
//! load sweep, single masses' step responses, the 3-DOF benchmark, fractional elements' loops
//! or the element models fitted to a measurement.

use super::fit_values::{
    fit_values, shared_order_values, shared_order_values_per_point, FIT_VALUES,
};
use super::{evaluate_metrics, Axis, DesignSpace, MapSpec, Metric, PixelError};
use crate::analysis::crosscheck::benchmark;
use crate::analysis::damping::hysteresis::{hysteresis_loop, HysteresisLoop, LOOP_SAMPLES};
use crate::analysis::damping::load::{load_sweep, LoadModel, LoadPoint};
use crate::analysis::damping::sdof::Sdof;
use crate::analysis::fit::{fit_kelvin_shared_order, fit_model, Model, StiffnessPoint};
use crate::analysis::frequency::modes::{root_locus, Mode};
use crate::model::half_car::Dof;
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
    /// The roots as the axis' parameters step through its values, [`LOCUS_VALUES`] per
    /// point (see [`locus_roots`]); one chunk, since each step starts from the one before.
    Locus {
        /// The car.
        params: InRangeParams,
        /// What varies.
        axis: Axis,
    },
    /// The three models' ride at each payload of the axis, [`LOAD_VALUES`] per point (see
    /// [`load_points`]); one chunk.
    Load {
        /// The car (its payload is replaced by the axis' values).
        params: InRangeParams,
        /// The payloads: an axis of `payload`.
        payloads: Axis,
    },
    /// Unit-step responses of single masses on fractional elements, each on its own time
    /// scale ([`Sdof::time_scale_rad_s`]): point `i` is the scaled time
    /// `scaled_end · i / (count − 1)`, one value per element; one chunk.
    Steps {
        /// The elements with their masses.
        elements: Vec<Sdof>,
        /// The end of the scaled time axis (`ω t`).
        scaled_end: f64,
        /// Samples of each response, at least 2.
        count: usize,
    },
    /// The 3-DOF validation benchmark (`crosscheck::benchmark`): point `i` is the sample at
    /// `i · dt`, [`BENCHMARK_VALUES`] per point; one chunk.
    Benchmark {
        /// The end of the window, s.
        t_end_s: f64,
        /// The sampling interval, s.
        dt_s: f64,
    },
    /// Steady force–displacement loops of fractional Kelvin elements under one excitation
    /// (`damping::hysteresis`): point `i` is element `i`'s loop, [`LOOP_VALUES`] per point
    /// (see [`loop_of`]); one chunk.
    Loops {
        /// Each element's stiffness k (N/m), coefficient c (N·s^α/m) and order α.
        elements: Vec<[f64; 3]>,
        /// The excitation's frequency, Hz.
        freq_hz: f64,
        /// The excitation's amplitude, m.
        amplitude_m: f64,
    },
    /// Each model of [`Model::ALL`] fitted to a measurement's complex stiffness: point `i` is
    /// model `i`'s fit, [`FIT_VALUES`] per point (see [`model_fit_of`]); one chunk.
    Fit {
        /// The measured points.
        points: Vec<StiffnessPoint>,
    },
    /// Fractional Kelvin elements fitted to several data sets with one order shared by all
    /// (`fit::fit_kelvin_shared_order`, the car's one α for both suspensions): one point of
    /// [`shared_order_values_per_point`] values (see [`shared_order_fit_of`]); one chunk.
    ///
    /// [`shared_order_fit_of`]: super::shared_order_fit_of
    SharedOrder {
        /// The data sets, front first.
        sets: Vec<Vec<StiffnessPoint>>,
    },
}

/// Values per point of the benchmark: the time (s), then the three coordinates by the
/// inverse Laplace transform and the three of the modal sum (m).
pub const BENCHMARK_VALUES: usize = 7;

/// Values per point of a loop job: [`LOOP_SAMPLES`] displacements (m), as many forces (N),
/// then the loop's energy and its closed form (J).
pub const LOOP_VALUES: usize = 2 * LOOP_SAMPLES + 2;

/// A loop's values (see [`LOOP_VALUES`]).
fn loop_values(found: &HysteresisLoop) -> Vec<f64> {
    let mut values = Vec::with_capacity(LOOP_VALUES);
    values.extend(&found.displacement);
    values.extend(&found.force);
    values.push(found.energy_j);
    values.push(found.energy_closed_form_j);
    values
}

/// The loop of a point of a loop job, if its values are all there.
pub fn loop_of(values: &[Option<f64>]) -> Option<HysteresisLoop> {
    let values: Vec<f64> = values.iter().copied().collect::<Option<_>>()?;
    if values.len() != LOOP_VALUES {
        return None;
    }
    let (displacement, rest) = values.split_at(LOOP_SAMPLES);
    let (force, energies) = rest.split_at(LOOP_SAMPLES);
    Some(HysteresisLoop {
        displacement: displacement.to_vec(),
        force: force.to_vec(),
        energy_j: energies[0],
        energy_closed_form_j: energies[1],
    })
}

/// The most roots a locus point holds (the half car has four modes).
const LOCUS_ROOTS: usize = 4;

/// Values per point of a locus: for each of [`LOCUS_ROOTS`] roots `Re s`, `Im s` and the
/// index of its dominant degree of freedom in [`Dof::ALL`], `None` past the roots found.
pub const LOCUS_VALUES: usize = 3 * LOCUS_ROOTS;

/// Values of one model at one payload of a load sweep, in [`LoadPoint`]'s order.
const LOAD_QUANTITIES: usize = 6;

/// Values per point of a load sweep: [`LOAD_QUANTITIES`] for each of [`LoadModel::ALL`].
pub const LOAD_VALUES: usize = LOAD_QUANTITIES * LoadModel::ALL.len();

/// A locus point's values (see [`LOCUS_VALUES`]).
fn locus_values(modes: &[Mode]) -> Vec<Option<f64>> {
    (0..LOCUS_ROOTS)
        .flat_map(|k| match modes.get(k) {
            Some(mode) => [
                Some(mode.s[0]),
                Some(mode.s[1]),
                Some(mode.dominant as usize as f64),
            ],
            None => [None; 3],
        })
        .collect()
}

/// The roots of one locus point from its values: `(s, dominant)` each.
pub fn locus_roots(values: &[Option<f64>]) -> Vec<([f64; 2], Dof)> {
    values
        .chunks_exact(3)
        .filter_map(|root| match root {
            [Some(re), Some(im), Some(dof)] => {
                Dof::ALL.get(*dof as usize).map(|&dof| ([*re, *im], dof))
            }
            _ => None,
        })
        .collect()
}

/// A load point's values for every model (see [`LOAD_VALUES`]).
fn load_values(points: &[LoadPoint]) -> Vec<Option<f64>> {
    points
        .iter()
        .flat_map(|p| {
            [
                p.bounce_zeta,
                p.bounce_fn_hz,
                p.pitch_zeta,
                p.pitch_fn_hz,
                p.bounce_peak,
                p.bump_overshoot,
            ]
        })
        .collect()
}

/// The models' points at `payload_kg` from a load sweep's values, in [`LoadModel::ALL`]
/// order.
pub fn load_points(payload_kg: f64, values: &[Option<f64>]) -> Vec<(LoadModel, LoadPoint)> {
    LoadModel::ALL
        .iter()
        .zip(values.chunks_exact(LOAD_QUANTITIES))
        .map(|(&model, v)| {
            (
                model,
                LoadPoint {
                    payload_kg,
                    bounce_zeta: v[0],
                    bounce_fn_hz: v[1],
                    pitch_zeta: v[2],
                    pitch_fn_hz: v[3],
                    bounce_peak: v[4],
                    bump_overshoot: v[5],
                },
            )
        })
        .collect()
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
        self.push_partial(
            point,
            outcome.map(|v| v.into_iter().map(Some).collect()),
            per_point,
        );
    }

    /// As [`Self::push`], for points whose values may each be missing.
    fn push_partial(
        &mut self,
        point: usize,
        outcome: Result<Vec<Option<f64>>, PixelError>,
        per_point: usize,
    ) {
        match outcome {
            Ok(values) => self.values.extend(values),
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
            Self::Locus { axis, .. } => axis.count,
            Self::Load { payloads, .. } => payloads.count,
            Self::Steps { count, .. } => *count,
            Self::Benchmark { t_end_s, dt_s } => (t_end_s / dt_s).round() as usize + 1,
            Self::Loops { elements, .. } => elements.len(),
            Self::Fit { .. } => Model::ALL.len(),
            Self::SharedOrder { .. } => 1,
        }
    }

    /// Values per point.
    pub fn values_per_point(&self) -> usize {
        match self {
            Self::Map(_) => 1,
            Self::Designs(space) => space.objectives.len(),
            Self::Point { metrics, .. } => metrics.len(),
            Self::Locus { .. } => LOCUS_VALUES,
            Self::Load { .. } => LOAD_VALUES,
            Self::Steps { elements, .. } => elements.len(),
            Self::Benchmark { .. } => BENCHMARK_VALUES,
            Self::Loops { .. } => LOOP_VALUES,
            Self::Fit { .. } => FIT_VALUES,
            Self::SharedOrder { sets } => shared_order_values_per_point(sets.len()),
        }
    }

    /// Points per chunk: about 130 ms of work in the browser for a random-road chunk (a point
    /// evaluates the car at one to three thousand frequencies) and under 10 ms for a
    /// steady-state one (a point solves once). Each chunk's reply is taken in by the page
    /// between its frames, so fewer, larger chunks keep the fill from waiting on frames (a
    /// 32 × 32 random-road map in 128-point chunks took 2.0 s to fill for 0.54 s of
    /// computing), and the page keeps a few chunks in the worker at once; a recompute asked
    /// for meanwhile waits behind those.
    pub fn chunk_points(&self) -> usize {
        let random = match self {
            Self::Locus { .. }
            | Self::Load { .. }
            | Self::Steps { .. }
            | Self::Benchmark { .. }
            | Self::Loops { .. }
            | Self::Fit { .. }
            | Self::SharedOrder { .. } => return self.count().max(1),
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
            Self::Locus { params, axis } => {
                let values: Vec<f64> = (0..axis.count).map(|i| axis.value(i)).collect();
                match root_locus(params, &axis.keys, &values) {
                    Ok(points) => {
                        for (index, point) in points.iter().enumerate().take(end).skip(start) {
                            chunk.push_partial(index, Ok(locus_values(&point.modes)), per_point);
                        }
                    }
                    Err(error) => {
                        for index in start..end {
                            chunk.push(index, Err(error.clone().into()), per_point);
                        }
                    }
                }
            }
            Self::Load { params, payloads } => {
                let values: Vec<f64> = (start..end).map(|i| payloads.value(i)).collect();
                match load_sweep(params, &values) {
                    Ok(curves) => {
                        for (k, index) in (start..end).enumerate() {
                            let points: Vec<LoadPoint> =
                                curves.iter().map(|curve| curve.points[k]).collect();
                            chunk.push_partial(index, Ok(load_values(&points)), per_point);
                        }
                    }
                    Err(error) => {
                        for index in start..end {
                            chunk.push(index, Err(PixelError::Load(error.clone())), per_point);
                        }
                    }
                }
            }
            Self::Steps {
                elements,
                scaled_end,
                count,
            } => {
                let steps = count.saturating_sub(1).max(1) as f64;
                let responses: Vec<Vec<f64>> = elements
                    .iter()
                    .map(|element| {
                        let t_end = scaled_end / element.time_scale_rad_s();
                        element
                            .step_response(t_end, t_end / steps)
                            .map(|samples| samples.into_iter().map(|(_, x)| x).collect())
                            .unwrap_or_default()
                    })
                    .collect();
                for index in start..end {
                    let values = responses.iter().map(|r| r.get(index).copied()).collect();
                    chunk.push_partial(index, Ok(values), per_point);
                }
            }
            Self::Benchmark { t_end_s, dt_s } => {
                let result = benchmark::run(*t_end_s, *dt_s);
                for index in start..end.min(result.t_s.len()) {
                    let mut values = vec![result.t_s[index]];
                    values.extend(result.numerical.iter().map(|x| x[index]));
                    values.extend(result.exact.iter().map(|x| x[index]));
                    chunk.push(index, Ok(values), per_point);
                }
            }
            Self::Loops {
                elements,
                freq_hz,
                amplitude_m,
            } => {
                for (index, &[k, c, order]) in elements.iter().enumerate().take(end).skip(start) {
                    let found = hysteresis_loop(k, c, order, *freq_hz, *amplitude_m);
                    chunk.push(
                        index,
                        found.map(|found| loop_values(&found)).map_err(Into::into),
                        per_point,
                    );
                }
            }
            Self::Fit { points } => {
                for (index, &model) in Model::ALL.iter().enumerate().take(end).skip(start) {
                    let fitted = fit_model(points, model).map(|fit| fit_values(&fit));
                    chunk.push_partial(index, fitted.map_err(Into::into), per_point);
                }
            }
            Self::SharedOrder { sets } => {
                if start == 0 && end > 0 {
                    let sets: Vec<&[StiffnessPoint]> = sets.iter().map(Vec::as_slice).collect();
                    let fitted =
                        fit_kelvin_shared_order(&sets).map(|fit| shared_order_values(&fit));
                    chunk.push_partial(0, fitted.map_err(Into::into), per_point);
                }
            }
        }
        chunk
    }
}

#[cfg(test)]
mod tests {
    use super::super::fit_values::{model_fit_of, shared_order_fit_of, FIT_PARAMS};
    use super::*;
    use crate::analysis::fit::fit_models;

    /// A fractional Kelvin element's complex stiffness at eight frequencies, 0.5–20 Hz.
    fn kelvin_points() -> Vec<StiffnessPoint> {
        (0..8)
            .map(|i| {
                let f_hz = 0.5 * 40f64.powf(f64::from(i) / 7.0);
                let k = Model::Kelvin
                    .stiffness(&[20_000.0, 3_000.0, 0.6], std::f64::consts::TAU * f_hz);
                StiffnessPoint {
                    f_hz,
                    storage_n_per_m: k.re,
                    loss_n_per_m: k.im,
                }
            })
            .collect()
    }

    #[test]
    fn a_fit_job_gives_each_model_fit_as_fitted_in_place() {
        let points = kelvin_points();
        let job = GridJob::Fit {
            points: points.clone(),
        };
        let chunk = job.evaluate(0, job.count());
        assert!(chunk.gaps.is_empty(), "{:?}", chunk.gaps);
        let in_place = fit_models(&points, &Model::ALL).expect("every model fits");
        for (index, expected) in in_place.iter().enumerate() {
            assert!(expected.params.len() <= FIT_PARAMS);
            let values = &chunk.values[index * FIT_VALUES..(index + 1) * FIT_VALUES];
            assert_eq!(
                model_fit_of(expected.model, values).as_ref(),
                Some(expected)
            );
        }
        // A point with a value missing has no fit.
        let mut values = chunk.values[..FIT_VALUES].to_vec();
        values[0] = None;
        assert_eq!(model_fit_of(Model::Kelvin, &values), None);
    }

    #[test]
    fn a_shared_order_job_gives_the_joint_fit_made_in_place() {
        let front = kelvin_points();
        // A stiffer rear element of the same order, its points scaled by 1.3.
        let rear: Vec<StiffnessPoint> = front
            .iter()
            .map(|p| StiffnessPoint {
                storage_n_per_m: 1.3 * p.storage_n_per_m,
                loss_n_per_m: 1.3 * p.loss_n_per_m,
                ..*p
            })
            .collect();
        let job = GridJob::SharedOrder {
            sets: vec![front.clone(), rear.clone()],
        };
        let chunk = job.evaluate(0, job.count());
        assert!(chunk.gaps.is_empty(), "{:?}", chunk.gaps);
        assert_eq!(chunk.values.len(), 4 * 2 + 5);
        let in_place = fit_kelvin_shared_order(&[&front, &rear]).expect("fits");
        assert_eq!(
            shared_order_fit_of(2, &chunk.values),
            Some(in_place.clone())
        );
        // The data's own order, and the rear element 1.3 times the front.
        assert!((in_place.order - 0.6).abs() < 1e-8, "{}", in_place.order);
        let ((k_front, _), (k_rear, _)) = (in_place.elements[0], in_place.elements[1]);
        assert!((k_rear / k_front - 1.3).abs() < 1e-8);
        // The wrong number of sets, or a value missing, gives no fit.
        assert_eq!(shared_order_fit_of(3, &chunk.values), None);
        let mut values = chunk.values.clone();
        values[4 * 2] = None;
        assert_eq!(shared_order_fit_of(2, &values), None);
    }
}
