//! The values of maps and design grids as they arrive, chunk by chunk, from wherever the
//! engine computes them; and which of them the views want this frame.

use crate::analysis::explore::{GridChunk, GridJob};
use crate::app::console::log_line;
use std::collections::{BTreeMap, VecDeque};

/// How many maps and grids are kept: the map and its coarse preview, the trade-off and its
/// current design, the root locus, the load sweep, and a few recent settings of each.
const CAPACITY: usize = 10;

/// One job's values so far.
#[derive(Clone, Debug, PartialEq)]
pub struct GridValues {
    /// What is computed.
    pub job: GridJob,
    /// `values_per_point` values per point; `None` where not computed yet or without value.
    values: Vec<Option<f64>>,
    /// Why points computed without values have none, by point.
    gaps: BTreeMap<usize, String>,
    /// Which chunks of `job.chunk_points()` points have arrived.
    done: Vec<bool>,
    /// When it was first wanted (the app's clock), ms.
    started_ms: Option<f64>,
    /// The longest frame while it was being computed, ms.
    longest_frame_ms: f64,
    /// From first wanted to complete, ms, once complete (the app's clock, at the end of the
    /// frame that took its last chunk in).
    fill_ms: Option<f64>,
    /// The computation time of its chunks where they ran (the worker), ms.
    compute_ms: f64,
    /// Frames drawn while it was being computed.
    frames: usize,
    /// See [`GridValues::revision`].
    revision: u64,
}

impl GridValues {
    fn new(job: GridJob) -> Self {
        let chunks = job.count().div_ceil(job.chunk_points());
        Self {
            values: vec![None; job.count() * job.values_per_point()],
            gaps: BTreeMap::new(),
            done: vec![false; chunks],
            job,
            started_ms: None,
            longest_frame_ms: 0.0,
            fill_ms: None,
            compute_ms: 0.0,
            frames: 0,
            revision: 0,
        }
    }

    /// Whether point `index` has been computed.
    pub fn has(&self, index: usize) -> bool {
        self.done
            .get(index / self.job.chunk_points())
            .copied()
            .unwrap_or(false)
    }

    /// The values of point `index` (`values_per_point` of them), if it has been computed.
    pub fn point(&self, index: usize) -> Option<&[Option<f64>]> {
        let per = self.job.values_per_point();
        self.has(index)
            .then(|| &self.values[index * per..(index + 1) * per])
    }

    /// Why point `index` has no value, if it has been computed without one.
    pub fn gap(&self, index: usize) -> Option<&str> {
        self.gaps.get(&index).map(String::as_str)
    }

    /// How many computed points have no value, and the first one's reason.
    pub fn gaps(&self) -> Option<(usize, &str)> {
        let (_, first) = self.gaps.first_key_value()?;
        Some((self.gaps.len(), first.as_str()))
    }

    /// Which state of which job these values are: a number the store gives anew whenever a
    /// job is created or a chunk arrives, so that equal revisions mean equal values (the
    /// heat map remakes its texture only when it changes).
    pub fn revision(&self) -> u64 {
        self.revision
    }

    /// The share of points computed, 0 to 1.
    pub fn fraction_done(&self) -> f64 {
        self.done.iter().filter(|&&done| done).count() as f64 / self.done.len().max(1) as f64
    }

    /// The time from first wanted to complete, ms, once complete: what a user waits for it.
    pub fn fill_ms(&self) -> Option<f64> {
        self.fill_ms
    }

    /// The computing time of its chunks where they ran (the worker, or the frame), ms.
    pub fn compute_ms(&self) -> f64 {
        self.compute_ms
    }

    /// Whether every point has been computed.
    pub fn is_complete(&self) -> bool {
        self.done.iter().all(|&done| done)
    }

    /// The chunks not yet computed, as point ranges, in order.
    pub fn missing(&self) -> impl Iterator<Item = (usize, usize)> + '_ {
        let chunk = self.job.chunk_points();
        let count = self.job.count();
        self.done
            .iter()
            .enumerate()
            .filter(|(_, &done)| !done)
            .map(move |(k, _)| (k * chunk, ((k + 1) * chunk).min(count)))
    }

    /// Stores the values of the chunk that starts at point `start`.
    fn insert(&mut self, start: usize, chunk: &GridChunk) {
        let per = self.job.values_per_point();
        let chunk_points = self.job.chunk_points();
        if start % chunk_points != 0 || start >= self.job.count() {
            return;
        }
        let first = start * per;
        let end = (first + chunk.values.len()).min(self.values.len());
        self.values[first..end].copy_from_slice(&chunk.values[..end - first]);
        self.done[start / chunk_points] = true;
        self.gaps.extend(chunk.gaps.iter().cloned());
    }

    /// Marks the chunk at `start` as computed without values (its computation failed).
    fn fail(&mut self, start: usize) {
        if let Some(done) = self.done.get_mut(start / self.job.chunk_points()) {
            *done = true;
        }
    }
}

/// The maps and grids computed or being computed, most recently wanted first.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct GridStore {
    grids: VecDeque<GridValues>,
    /// What the views asked for in the last frame drawn, most wanted first.
    wanted: Vec<GridJob>,
    /// The last revision given (see [`GridValues::revision`]).
    revision: u64,
}

impl GridStore {
    /// Forgets what was wanted: each frame's views say it anew.
    pub fn start_frame(&mut self) {
        self.wanted.clear();
    }

    /// Asks for `job`: its missing chunks are computed from the next frame on, after the
    /// recomputes the views show ([`GridStore::get`] gives what has arrived). The jobs wanted
    /// are kept first, so that forgetting the oldest never drops one of them.
    pub fn want(&mut self, job: &GridJob) {
        if !self.wanted.contains(job) {
            self.wanted.push(job.clone());
        }
        let grid = match self.grids.iter().position(|grid| &grid.job == job) {
            Some(index) => self.grids.remove(index).expect("found above"),
            None => {
                self.revision += 1;
                GridValues {
                    revision: self.revision,
                    ..GridValues::new(job.clone())
                }
            }
        };
        self.grids.push_front(grid);
        self.grids.truncate(CAPACITY.max(self.wanted.len()));
    }

    /// What has arrived of `job`, if it has been wanted.
    pub fn get(&self, job: &GridJob) -> Option<&GridValues> {
        self.grids.iter().find(|grid| &grid.job == job)
    }

    /// The chunks to compute, most wanted job first: `(job, start, end)`.
    pub fn missing(&self) -> Vec<(GridJob, usize, usize)> {
        self.wanted
            .iter()
            .filter_map(|job| self.grids.iter().find(|grid| &grid.job == job))
            .flat_map(|grid| {
                grid.missing()
                    .map(|(start, end)| (grid.job.clone(), start, end))
            })
            .collect()
    }

    /// Notes a frame that took `frame_ms` and ended at `now_ms`: it counts towards the longest
    /// frame of every wanted job still being computed. A job that has just completed is logged
    /// once to the console, with its time from first wanted to complete and that longest frame
    /// (the browser test reads the line).
    pub fn note_frame(&mut self, now_ms: f64, frame_ms: f64) {
        for grid in &mut self.grids {
            if !self.wanted.contains(&grid.job) {
                continue;
            }
            let started_ms = *grid.started_ms.get_or_insert(now_ms);
            if !grid.is_complete() {
                grid.longest_frame_ms = grid.longest_frame_ms.max(frame_ms);
                grid.frames += 1;
            } else if grid.fill_ms.is_none() {
                grid.fill_ms = Some(now_ms - started_ms);
                let kind = match grid.job {
                    GridJob::Map(_) => "map",
                    GridJob::Designs(_) => "design grid",
                    GridJob::Point { .. } => continue,
                    GridJob::Locus { .. } => "root locus",
                    GridJob::Load { .. } => "load sweep",
                    GridJob::Steps { .. } => "step responses",
                    GridJob::Benchmark { .. } => "benchmark",
                    GridJob::Loops { .. } => "hysteresis loops",
                    GridJob::Fit { .. } => "fits",
                    GridJob::SharedOrder { .. } => "shared-order fit",
                };
                log_line(&format!(
                    "fracride: {kind} of {} points complete in {:.0} ms over {} frames \
                     ({:.0} ms of computing); longest frame meanwhile {:.1} ms",
                    grid.job.count(),
                    now_ms - started_ms,
                    grid.frames,
                    grid.compute_ms,
                    grid.longest_frame_ms
                ));
            }
        }
    }

    /// Stores the values of one chunk, computed in `compute_ms`.
    pub fn insert(&mut self, job: &GridJob, start: usize, chunk: &GridChunk, compute_ms: f64) {
        if let Some(grid) = self.grids.iter_mut().find(|grid| &grid.job == job) {
            grid.insert(start, chunk);
            self.revision += 1;
            grid.revision = self.revision;
            grid.compute_ms += compute_ms;
        }
    }

    /// Marks one chunk as failed (it stopped the worker), so that it is not asked for again.
    pub fn fail(&mut self, job: &GridJob, start: usize) {
        if let Some(grid) = self.grids.iter_mut().find(|grid| &grid.job == job) {
            grid.fail(start);
            self.revision += 1;
            grid.revision = self.revision;
        }
    }
}
