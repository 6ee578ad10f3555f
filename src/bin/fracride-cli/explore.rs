//! `map`, `pareto` and `merge`: the design space in batch, on every core of one machine or as
//! the shards of a batch scheduler's job array.
//!
//! A map's CSV has one row per pixel, x outer, `KEYX,KEYY,METRIC`; a design grid's one row per
//! design: its parameters, its objectives and `pareto` (1 on the non-dominated front). Shard
//! `I/N` computes every N-th row from row I, so `merge` can restore the whole table by the
//! rows' own coordinates, in any order of its files.

use crate::error::CliError;
use crate::flags::{closest, Flags};
use fracride::analysis::explore::{
    non_dominated, Axis, DesignSpace, ExploreError, MapSpec, Metric, PixelError,
};
use fracride::{InRangeParams, ParamId, PARAMS};
use std::io::{BufRead, Write};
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

/// `--shard I/N`: this job computes the rows `I, I+N, I+2N, …`.
#[derive(Clone, Copy, Debug)]
struct Shard {
    index: usize,
    count: usize,
}

impl Shard {
    fn parse(flags: &mut Flags) -> Result<Self, CliError> {
        let Some(text) = flags.take_text("shard") else {
            return Ok(Self { index: 0, count: 1 });
        };
        let bad = || {
            CliError::usage(format!(
                "--shard = '{text}': expected I/N with 0 ≤ I < N, N ≥ 1 (e.g. 3/16)"
            ))
        };
        let (index, count) = text.split_once('/').ok_or_else(bad)?;
        let index: usize = index.trim().parse().map_err(|_| bad())?;
        let count: usize = count.trim().parse().map_err(|_| bad())?;
        if count == 0 || index >= count {
            return Err(bad());
        }
        Ok(Self { index, count })
    }
}

fn threads(flags: &mut Flags) -> Result<usize, CliError> {
    let range = format!("[1, {MAX_THREADS}]");
    match flags.take_count("threads", &range)? {
        None => Ok(std::thread::available_parallelism().map_or(1, |n| n.get())),
        Some(n) if (1..=MAX_THREADS).contains(&n) => Ok(n),
        Some(n) => Err(CliError::usage(format!(
            "--threads = {n} is outside its valid range {range}"
        ))),
    }
}

/// The model flags, range-checked only: the maps need no time grid, so `dt` and `t-end` are
/// not checked against the excitation.
fn base_params(flags: &mut Flags) -> Result<InRangeParams, CliError> {
    Ok(flags.take_unvalidated_params()?.check_ranges()?)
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

/// `map`: CSV `KEYX,KEYY,METRIC`, one row per pixel, x outer, endpoints included.
pub fn map_csv(flags: &mut Flags, out: &mut dyn Write) -> Result<(), CliError> {
    if flags.switch("list-metrics") {
        return list_metrics(out);
    }
    let x = flags
        .take_text("x")
        .unwrap_or_else(|| "speed-kmh:20:150:128".into());
    let y = flags
        .take_text("y")
        .unwrap_or_else(|| "wavelength:0.5:20:128".into());
    let x = Axis::parse(&x, flags.switch("log-x"))?;
    let y = Axis::parse(&y, flags.switch("log-y"))?;
    let metric = metric(
        &flags
            .take_text("metric")
            .unwrap_or_else(|| "zc-amplitude".into()),
    )?;
    let shard = Shard::parse(flags)?;
    let threads = threads(flags)?;
    let map = MapSpec::new(x, y, metric, base_params(flags)?)?;
    writeln!(
        out,
        "{},{},{}",
        map.x.name(),
        map.y.name(),
        metric.spec().key
    )?;
    let mut notes = Notes::default();
    let ny = map.y.count;
    // Whole columns (one x) go to a thread; the shard's pixels of each column are computed.
    let held = |ix: usize| (0..ny).filter(move |iy| (ix * ny + iy) % shard.count == shard.index);
    in_parallel(
        map.x.count,
        Shard { index: 0, count: 1 },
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
                writeln!(out, "{}", map.csv_row(ix, iy, value.as_ref().ok().copied()))?;
            }
            Ok(())
        },
    )?;
    notes.finish();
    Ok(())
}

/// `pareto`: one row per design, its parameters, its objectives and `pareto`.
pub fn pareto_csv(flags: &mut Flags, out: &mut dyn Write) -> Result<(), CliError> {
    let designs = flags.take_all("design");
    let designs = if designs.is_empty() {
        vec![
            "alpha:0.1:1:10".to_owned(),
            "h2=h4:500:20000:10".to_owned(),
            "k2=k4:10000:60000:10".to_owned(),
        ]
    } else {
        designs
    };
    let axes = designs
        .iter()
        .map(|design| Axis::parse(design, false))
        .collect::<Result<Vec<_>, _>>()?;
    let objectives = flags
        .take_text("objectives")
        .unwrap_or_else(|| "awz-rms,tire-load1-rms".into());
    let objectives = objectives
        .split(',')
        .map(metric)
        .collect::<Result<Vec<_>, _>>()?;
    let shard = Shard::parse(flags)?;
    let threads = threads(flags)?;
    let space = DesignSpace::new(axes, objectives, base_params(flags)?)?;
    writeln!(out, "{}", space.csv_header())?;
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
    let mut notes = Notes::default();
    for ((design, value), on_front) in rows.iter().zip(front) {
        if let Err(error) = value {
            notes.note(|| format!("design {design}"), error);
        }
        let objectives = value.as_ref().ok().map(Vec::as_slice);
        writeln!(out, "{}", space.csv_row(*design, objectives, on_front))?;
    }
    notes.finish();
    Ok(())
}

/// One CSV file being merged: its header and its rows, read as they are needed.
struct ShardFile {
    name: String,
    lines: std::io::Lines<std::io::BufReader<std::fs::File>>,
    header: String,
}

fn open_shard(name: &str) -> Result<ShardFile, CliError> {
    let file = std::fs::File::open(name)
        .map_err(|error| CliError::usage(format!("cannot read {name}: {error}")))?;
    let mut lines = std::io::BufReader::new(file).lines();
    let header = match lines.next() {
        Some(line) => line.map_err(|error| CliError::runtime(format!("{name}: {error}")))?,
        None => {
            return Err(CliError::usage(format!(
                "{name} is empty: not a map or pareto CSV"
            )))
        }
    };
    Ok(ShardFile {
        name: name.to_owned(),
        lines,
        header,
    })
}

/// The coordinates that order a row: the leading `keys` numeric cells.
fn row_key(file: &str, line: &str, keys: usize) -> Result<Vec<f64>, CliError> {
    line.split(',')
        .take(keys)
        .map(|cell| {
            cell.parse::<f64>().map_err(|_| {
                CliError::usage(format!(
                    "{file}: '{line}' does not start with {keys} numbers"
                ))
            })
        })
        .collect()
}

fn compare(a: &[f64], b: &[f64]) -> std::cmp::Ordering {
    a.iter()
        .zip(b)
        .map(|(x, y)| x.total_cmp(y))
        .find(|ordering| ordering.is_ne())
        .unwrap_or(std::cmp::Ordering::Equal)
}

/// `merge`: the shards of one `map` or `pareto` run, as the unsharded run writes it.
pub fn merge_csv(flags: &mut Flags, out: &mut dyn Write) -> Result<(), CliError> {
    let names = flags.operands();
    if names.is_empty() {
        return Err(CliError::usage(
            "merge needs the shards' files: fracride-cli merge FILE…",
        ));
    }
    let mut files = names
        .iter()
        .map(|name| open_shard(name))
        .collect::<Result<Vec<_>, _>>()?;
    let header = files[0].header.clone();
    if let Some(other) = files.iter().find(|file| file.header != header) {
        return Err(CliError::usage(format!(
            "{} has the header '{}', {} has '{header}': not shards of one run",
            other.name, other.header, files[0].name
        )));
    }
    let columns: Vec<&str> = header.split(',').collect();
    writeln!(out, "{header}")?;
    if columns.last() == Some(&"pareto") {
        let designs = columns
            .iter()
            .take_while(|column| ParamId::from_key(column).is_some())
            .count();
        let objectives = columns.len() - 1 - designs;
        let mut rows: Vec<(Vec<f64>, Vec<String>)> = Vec::new();
        for file in &mut files {
            for line in file.lines.by_ref() {
                let line =
                    line.map_err(|error| CliError::runtime(format!("{}: {error}", file.name)))?;
                let key = row_key(&file.name, &line, designs)?;
                let cells: Vec<String> = line.split(',').map(str::to_owned).collect();
                if cells.len() != columns.len() {
                    return Err(CliError::usage(format!(
                        "{}: '{line}' has {} cells, the header {}",
                        file.name,
                        cells.len(),
                        columns.len()
                    )));
                }
                rows.push((key, cells));
            }
        }
        rows.sort_by(|a, b| compare(&a.0, &b.0));
        let points: Vec<Option<Vec<f64>>> = rows
            .iter()
            .map(|(_, cells)| {
                cells[designs..designs + objectives]
                    .iter()
                    .map(|cell| cell.parse::<f64>().ok())
                    .collect()
            })
            .collect();
        for ((_, cells), on_front) in rows.iter().zip(non_dominated(&points)) {
            let mut cells = cells.clone();
            *cells.last_mut().expect("a pareto row has cells") = u8::from(on_front).to_string();
            writeln!(out, "{}", cells.join(","))?;
        }
        return Ok(());
    }
    // A map: each shard is in order already, so a k-way merge streams them.
    let mut heads: Vec<Option<(Vec<f64>, String)>> = Vec::with_capacity(files.len());
    let next = |file: &mut ShardFile| -> Result<Option<(Vec<f64>, String)>, CliError> {
        match file.lines.next() {
            None => Ok(None),
            Some(line) => {
                let line =
                    line.map_err(|error| CliError::runtime(format!("{}: {error}", file.name)))?;
                Ok(Some((row_key(&file.name, &line, 2)?, line)))
            }
        }
    };
    for file in &mut files {
        heads.push(next(file)?);
    }
    loop {
        let smallest = heads
            .iter()
            .enumerate()
            .filter_map(|(i, head)| head.as_ref().map(|(key, _)| (i, key)))
            .min_by(|a, b| compare(a.1, b.1))
            .map(|(i, _)| i);
        let Some(i) = smallest else { break };
        let (_, line) = heads[i].take().expect("chosen among the present");
        writeln!(out, "{line}")?;
        heads[i] = next(&mut files[i])?;
    }
    Ok(())
}
