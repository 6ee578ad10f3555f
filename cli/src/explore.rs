//! `map`, `pareto` and `merge`: the design space in batch, on every core of one machine or as
//! the shards of a batch scheduler's job array.
//!
//! A map's CSV has one row per pixel, x outer, `KEYX,KEYY,METRIC`; a design grid's one row per
//! design: its parameters, its objectives and `pareto` (1 on the non-dominated front). Both
//! are batch files (`batch`): a manifest before the rows, an end line with a checksum after.
//! Shard `I/N` computes every N-th row from row I, and `merge` joins the shards.

use crate::batch::{shard, Output};
use crate::commands::{BatchFlags, MapArgs, ParetoArgs};
use crate::error::CliError;
use crate::model_flags::ModelFlags;
use crate::suggest::closest;
use fracride::analysis::explore::batch_file::Body;
use fracride::analysis::explore::{
    non_dominated, Axis, DesignSpace, ExploreError, Manifest, MapSpec, Metric, PixelError, Shard,
};
use fracride::{InRangeParams, PARAMS};
use std::io::Write;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;

impl From<ExploreError> for CliError {
    fn from(error: ExploreError) -> Self {
        let hint = match &error {
            ExploreError::UnknownKey(key) => closest(key, PARAMS.iter().map(|spec| spec.key)),
            ExploreError::UnknownMetric(key) => {
                closest(key, Metric::ALL.iter().map(|metric| metric.spec().key))
            }
            _ => None,
        };
        match hint {
            Some(known) => Self::usage(format!("{error}; did you mean {known}?")),
            None => Self::usage(error.to_string()),
        }
    }
}

/// At most this many pixels' notes on stderr; the rest are counted.
const NOTES_SHOWN: usize = 10;

/// The most threads `--threads` accepts.
const MAX_THREADS: usize = 256;

fn threads(flags: &BatchFlags) -> Result<usize, CliError> {
    let range = format!("[1, {MAX_THREADS}]");
    match flags.threads {
        None => Ok(std::thread::available_parallelism().map_or(1, |n| n.get())),
        Some(n) if (1..=MAX_THREADS).contains(&n) => Ok(n),
        Some(n) => Err(CliError::usage(format!(
            "--threads = {n} is outside its valid range {range}"
        ))),
    }
}

/// The model flags, range-checked only: the maps need no time grid, so `dt` and `t-end` are
/// not checked against the excitation.
fn base_params(model: &ModelFlags) -> Result<InRangeParams, CliError> {
    Ok(model.unvalidated()?.check_ranges()?)
}

fn metric(key: &str) -> Result<Metric, CliError> {
    Metric::from_key(key.trim())
        .ok_or_else(|| ExploreError::UnknownMetric(key.trim().to_owned()).into())
}

/// Computes `compute(item)` for the items `0..count` held by `shard` on `threads`
/// threads, handing the results to `emit` in order, a batch at a time (so a map of any size
/// streams in bounded memory).
fn in_parallel<T: Send>(
    count: usize,
    shard: Shard,
    threads: usize,
    compute: impl Fn(usize) -> T + Sync,
    mut emit: impl FnMut(usize, T) -> Result<(), CliError>,
) -> Result<(), CliError> {
    let items: Vec<usize> = (shard.index..count).step_by(shard.count).collect();
    if threads == 1 {
        for &item in &items {
            emit(item, compute(item))?;
        }
        return Ok(());
    }
    // Each batch keeps every thread busy for a while and bounds what waits to be written.
    let batch = threads * 16;
    for chunk in items.chunks(batch) {
        let next = AtomicUsize::new(0);
        let results: Mutex<Vec<Option<T>>> = Mutex::new((0..chunk.len()).map(|_| None).collect());
        std::thread::scope(|scope| {
            for _ in 0..threads.min(chunk.len()) {
                scope.spawn(|| loop {
                    let k = next.fetch_add(1, Ordering::Relaxed);
                    let Some(&item) = chunk.get(k) else { break };
                    let value = compute(item);
                    results.lock().expect("no thread panics holding it")[k] = Some(value);
                });
            }
        });
        let results = results.into_inner().expect("no thread panicked");
        for (&item, value) in chunk.iter().zip(results) {
            emit(item, value.expect("every item of the batch is computed"))?;
        }
    }
    Ok(())
}

/// Notes on pixels without a value: the first few on stderr, then their number.
#[derive(Default)]
struct Notes {
    count: usize,
}

impl Notes {
    fn note(&mut self, what: impl FnOnce() -> String, error: &PixelError) {
        self.count += 1;
        if self.count <= NOTES_SHOWN {
            eprintln!("note: {}: no value: {error}", what());
        }
    }

    fn finish(self) {
        if self.count > NOTES_SHOWN {
            eprintln!("note: {} points in all have no value", self.count);
        }
    }
}

/// `map --list-metrics`: every metric with its unit and road.
fn list_metrics(out: &mut dyn Write) -> Result<(), CliError> {
    writeln!(
        out,
        "{:<18} {:<6} {:<7} description",
        "metric", "unit", "road"
    )?;
    for metric in Metric::ALL {
        let spec = metric.spec();
        let unit = if spec.unit.is_empty() { "1" } else { spec.unit };
        writeln!(
            out,
            "{:<18} {:<6} {:<7} {}",
            spec.key,
            unit,
            spec.road.key(),
            spec.label
        )?;
    }
    Ok(())
}

/// The map that `map`'s flags describe (also read back from a batch file's manifest).
pub fn map_spec(args: &MapArgs) -> Result<MapSpec, CliError> {
    let x = Axis::parse(&args.x, args.log_x)?;
    let y = Axis::parse(&args.y, args.log_y)?;
    let metric = metric(&args.metric)?;
    Ok(MapSpec::new(x, y, metric, base_params(&args.model)?)?)
}

/// `map`: CSV `KEYX,KEYY,METRIC`, one row per pixel, x outer, endpoints included.
pub fn map_csv(args: &MapArgs, out: &mut dyn Write) -> Result<(), CliError> {
    if args.list_metrics {
        return list_metrics(out);
    }
    let map = map_spec(args)?;
    let shard = shard(&args.batch)?;
    let threads = threads(&args.batch)?;
    let mut output = Output::new(args.batch.out.as_deref(), out)?;
    Manifest::of_map(&map, shard).write(output.writer())?;
    let mut body = Body::new(output.writer(), &map.csv_header())?;
    let mut notes = Notes::default();
    let ny = map.y.count;
    // Whole columns (one x) go to a thread; the shard's pixels of each column are computed.
    let held = |ix: usize| (0..ny).filter(move |iy| shard.holds(ix * ny + iy));
    in_parallel(
        map.x.count,
        Shard::WHOLE,
        threads,
        |ix| map.column(ix, held(ix)),
        |ix, values| {
            let xv = map.x.value(ix);
            for (iy, value) in held(ix).zip(values) {
                let yv = map.y.value(iy);
                if let Err(error) = &value {
                    notes.note(
                        || format!("{}={xv}, {}={yv}", map.x.name(), map.y.name()),
                        error,
                    );
                }
                body.row(&map.csv_row(ix, iy, value.as_ref().ok().copied()))?;
            }
            Ok(())
        },
    )?;
    body.finish()?;
    output.finish()?;
    notes.finish();
    Ok(())
}

/// The design grid that `pareto`'s flags describe (also read back from a manifest).
pub fn design_space(args: &ParetoArgs) -> Result<DesignSpace, CliError> {
    let axes = args
        .design
        .iter()
        .map(|design| Axis::parse(design, false))
        .collect::<Result<Vec<_>, _>>()?;
    let objectives = args
        .objectives
        .split(',')
        .map(metric)
        .collect::<Result<Vec<_>, _>>()?;
    Ok(DesignSpace::new(
        axes,
        objectives,
        base_params(&args.model)?,
    )?)
}

/// `pareto`: one row per design, its parameters, its objectives and `pareto`.
pub fn pareto_csv(args: &ParetoArgs, out: &mut dyn Write) -> Result<(), CliError> {
    let space = design_space(args)?;
    let shard = shard(&args.batch)?;
    let threads = threads(&args.batch)?;
    let mut output = Output::new(args.batch.out.as_deref(), out)?;
    let mut rows: Vec<(usize, Result<Vec<f64>, PixelError>)> = Vec::new();
    in_parallel(
        space.count(),
        shard,
        threads,
        |design| space.evaluate(design),
        |design, value| {
            rows.push((design, value));
            Ok(())
        },
    )?;
    let points: Vec<Option<Vec<f64>>> = rows
        .iter()
        .map(|(_, value)| value.as_ref().ok().cloned())
        .collect();
    let front = non_dominated(&points);
    Manifest::of_design_space(&space, shard).write(output.writer())?;
    let mut body = Body::new(output.writer(), &space.csv_header())?;
    let mut notes = Notes::default();
    for ((design, value), on_front) in rows.iter().zip(front) {
        if let Err(error) = value {
            notes.note(|| format!("design {design}"), error);
        }
        let objectives = value.as_ref().ok().map(Vec::as_slice);
        body.row(&space.csv_row(*design, objectives, on_front))?;
    }
    body.finish()?;
    output.finish()?;
    notes.finish();
    Ok(())
}
