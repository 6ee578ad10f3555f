//! `merge`: the shards of one `map` or `pareto` run joined into the file the unsharded run
//! writes, byte for byte, after checking that they are one run's, all there, each once and
//! whole.
//!
//! It reads every file twice and holds neither: the first pass (the files on every core)
//! checks each file's manifest, rows (their coordinates, cell count, numbers) and end line with
//! its checksum; the second writes the rows in the whole table's order, row `p` being the next
//! row of shard `p mod N`.
//! A pareto merge holds the objectives of every design, to recompute the front.

use crate::batch::Output;
use crate::commands::{self, MapArgs, MergeArgs, ParetoArgs};
use crate::error::CliError;
use crate::explore::{design_space, map_spec};
use fracride::analysis::explore::batch_file::{end_line, Body, Checksum, Kind};
use fracride::analysis::explore::{non_dominated, DesignSpace, Manifest, MapSpec, Shard};
use std::collections::{BTreeMap, BTreeSet};
use std::fs::File;
use std::io::{BufRead, BufReader, Write};

/// Lines of a manifest before the column names.
const MANIFEST_LINES: usize = 4;

/// The read buffer of the one file being checked.
const CHECK_BUFFER: usize = 1 << 20;

/// The read buffer of each of the files being merged, all open at once: 64 shards take 4 MB.
const MERGE_BUFFER: usize = 1 << 16;

/// What the rows of a run are: a map or a design grid, read back from its manifest.
enum Table {
    Map(MapSpec),
    Pareto(DesignSpace),
}

impl Table {
    /// The table the manifest's command line describes, read as that command reads it.
    fn of(kind: Kind, manifest: &Manifest) -> Result<Self, CliError> {
        let arguments = manifest.arguments();
        Ok(match kind {
            Kind::Map => Self::Map(map_spec(&commands::parse_flags::<MapArgs>(
                kind.command(),
                &arguments,
            )?)?),
            Kind::Pareto => Self::Pareto(design_space(&commands::parse_flags::<ParetoArgs>(
                kind.command(),
                &arguments,
            )?)?),
        })
    }

    fn columns(&self) -> String {
        match self {
            Self::Map(map) => map.csv_header(),
            Self::Pareto(space) => space.csv_header(),
        }
    }

    /// The row of `item` with no value: its coordinates, empty cells for the values.
    fn empty_row(&self, item: usize) -> String {
        match self {
            Self::Map(map) => map.csv_row(item / map.y.count, item % map.y.count, None),
            Self::Pareto(space) => space.csv_row(item, None, false),
        }
    }

    /// What is wrong with `line`, the row of `item`, if anything.
    fn check_row(&self, item: usize, line: &str, columns: usize) -> Result<(), String> {
        let cells = line.bytes().filter(|&byte| byte == b',').count() + 1;
        if cells != columns {
            return Err(format!("has {cells} cells, the header {columns}"));
        }
        // Every coordinate cell, one per key (a tied axis repeats its value).
        let (map_coordinates, design_coordinates);
        let coordinates: &[f64] = match self {
            Self::Map(map) => {
                let ny = map.y.count;
                map_coordinates = [map.x.value(item / ny), map.y.value(item % ny)];
                &map_coordinates
            }
            Self::Pareto(space) => {
                design_coordinates = space
                    .axes
                    .iter()
                    .zip(space.design_values(item))
                    .flat_map(|(axis, value)| axis.keys.iter().map(move |_| value))
                    .collect::<Vec<f64>>();
                &design_coordinates
            }
        };
        let mut cells = line.split(',');
        // Coordinates first: `zip` then stops before it takes a value cell.
        for (expected, cell) in coordinates.iter().zip(cells.by_ref()) {
            if cell.parse::<f64>().ok() != Some(*expected) {
                return Err(format!(
                    "is not row {item} of the table: '{cell}' where {expected} belongs"
                ));
            }
        }
        let values = columns - coordinates.len();
        for (k, cell) in cells.enumerate() {
            if matches!(self, Self::Pareto(_)) && k + 1 == values {
                if cell != "0" && cell != "1" {
                    return Err(format!("has pareto = '{cell}', not 0 or 1"));
                }
            } else if !cell.is_empty() && !cell.parse::<f64>().is_ok_and(f64::is_finite) {
                return Err(format!("holds '{cell}', not a number"));
            }
        }
        Ok(())
    }
}

/// One file of the set: its name and manifest.
struct ShardFile {
    name: String,
    manifest: Manifest,
}

/// Opens `name` with a read buffer of `capacity` bytes.
fn open(name: &str, capacity: usize) -> Result<BufReader<File>, String> {
    File::open(name)
        .map(|file| BufReader::with_capacity(capacity, file))
        .map_err(|error| format!("cannot read {name}: {error}"))
}

/// Reads one line into `line` (cleared first); `Ok(false)` at the end of the file.
fn read_line(reader: &mut impl BufRead, line: &mut String, name: &str) -> Result<bool, String> {
    line.clear();
    reader
        .read_line(line)
        .map(|read| read > 0)
        .map_err(|error| format!("{name}: {error}"))
}

/// The manifest of file `name`.
fn read_manifest(name: &str) -> Result<(Kind, ShardFile), String> {
    let mut reader = open(name, CHECK_BUFFER)?;
    let mut lines = Vec::with_capacity(MANIFEST_LINES);
    let mut line = String::new();
    while lines.len() < MANIFEST_LINES && read_line(&mut reader, &mut line, name)? {
        if !line.starts_with('#') {
            break;
        }
        lines.push(line.trim_end_matches('\n').to_owned());
    }
    let (kind, manifest) = Manifest::parse(&lines).map_err(|why| format!("{name}: {why}"))?;
    Ok((
        kind,
        ShardFile {
            name: name.to_owned(),
            manifest,
        },
    ))
}

/// The first flag whose value differs between two model or spec lines, for the message.
fn first_difference(ours: &Manifest, theirs: &Manifest) -> String {
    if ours.identity[0] != theirs.identity[0] {
        return format!(
            "'{}' against '{}'",
            theirs.identity[0].trim_start_matches("# "),
            ours.identity[0].trim_start_matches("# ")
        );
    }
    let (a, b) = (ours.arguments(), theirs.arguments());
    let pairs = |args: &[String]| -> Vec<(String, String)> {
        args.chunk_by(|_, next| !next.starts_with("--"))
            .map(|flag| (flag[0].clone(), flag[1..].join(" ")))
            .collect()
    };
    let (a, b) = (pairs(&a), pairs(&b));
    for (flag, value) in &b {
        match a.iter().find(|(other, _)| other == flag) {
            Some((_, other)) if other == value => {}
            Some((_, other)) => return format!("{flag} {value} against {other}"),
            None => return format!("{flag} {value}, which the other has not"),
        }
    }
    "a flag the other has and it has not".into()
}

/// Checks one file's body: its column names, each row's coordinates and numbers, its end line
/// with the number of rows and the checksum, and that nothing follows.
fn check_body(file: &ShardFile, table: &Table) -> Result<(), String> {
    let name = &file.name;
    let mut reader = open(name, CHECK_BUFFER)?;
    let mut line = String::new();
    for _ in 0..MANIFEST_LINES {
        read_line(&mut reader, &mut line, name)?;
    }
    let expected_columns = table.columns();
    if !read_line(&mut reader, &mut line, name)? || line.trim_end_matches('\n') != expected_columns
    {
        return Err(format!(
            "{name}: its column names are not '{expected_columns}'"
        ));
    }
    let mut checksum = Checksum::default();
    checksum.add(line.as_bytes());
    let columns = expected_columns.split(',').count();
    let expected_rows = file.manifest.rows();
    let shard = file.manifest.shard;
    let truncated = |rows: usize| {
        format!(
            "{name} (shard {}/{}): truncated after {rows} of {expected_rows} rows, no end \
             line (was its job killed? run it again)",
            shard.index, shard.count
        )
    };
    let mut rows = 0;
    loop {
        if !read_line(&mut reader, &mut line, name)? || !line.ends_with('\n') {
            return Err(truncated(rows));
        }
        if line.starts_with("# end: ") {
            break;
        }
        if rows == expected_rows {
            return Err(format!(
                "{name}: more than the {expected_rows} rows its manifest says"
            ));
        }
        let item = shard.index + rows * shard.count;
        table
            .check_row(item, line.trim_end_matches('\n'), columns)
            .map_err(|why| format!("{name}: row {} {why}", rows + 1))?;
        checksum.add(line.as_bytes());
        rows += 1;
    }
    if rows != expected_rows {
        return Err(truncated(rows));
    }
    let end = line.trim_end_matches('\n');
    if end != end_line(rows, checksum) {
        return Err(format!(
            "{name}: its end line '{end}' does not match its rows (their checksum is {}): \
             the file was changed or damaged",
            checksum.hex()
        ));
    }
    if read_line(&mut reader, &mut line, name)? {
        return Err(format!("{name}: has lines after its end line"));
    }
    Ok(())
}

/// [`check_body`] of every file, on every core (the files are independent; the results in
/// the files' order).
fn check_bodies(files: &[(usize, &ShardFile)], table: &Table) -> Vec<Result<(), String>> {
    let threads = std::thread::available_parallelism()
        .map_or(1, |n| n.get())
        .min(files.len())
        .max(1);
    let next = std::sync::atomic::AtomicUsize::new(0);
    let results: Vec<std::sync::Mutex<Option<Result<(), String>>>> =
        files.iter().map(|_| std::sync::Mutex::new(None)).collect();
    std::thread::scope(|scope| {
        for _ in 0..threads {
            scope.spawn(|| loop {
                let k = next.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
                let Some((_, file)) = files.get(k) else { break };
                let result = check_body(file, table);
                *results[k].lock().expect("no thread panics holding it") = Some(result);
            });
        }
    });
    results
        .into_iter()
        .map(|slot| {
            slot.into_inner()
                .expect("no thread panicked")
                .expect("every file is checked")
        })
        .collect()
}

/// `0, 3, 5` for a list of shard indices.
fn list(indices: &[usize]) -> String {
    let text: Vec<String> = indices.iter().map(usize::to_string).collect();
    text.join(", ")
}

/// The set of files, checked: one run, shards counted alike, each shard once, each file
/// whole. Every problem is one line; `allow_partial` lets missing shards pass.
struct Checked {
    kind: Kind,
    table: Table,
    /// The run's manifest, as the unsharded run writes it.
    whole: Manifest,
    /// The file of each shard index that is there.
    files: BTreeMap<usize, String>,
    /// The shard indices without a file.
    missing: Vec<usize>,
    shards: usize,
}

fn check(names: &[String], allow_partial: bool) -> Result<Checked, Vec<String>> {
    let mut problems = Vec::new();
    let mut read = Vec::new();
    for name in names {
        match read_manifest(name) {
            Ok(file) => read.push(file),
            Err(problem) => problems.push(problem),
        }
    }
    let Some((kind, first)) = read.first() else {
        return Err(problems);
    };
    let (kind, reference) = (*kind, first.manifest.clone());
    let same_run: Vec<&ShardFile> = read
        .iter()
        .filter_map(|(other_kind, file)| {
            if *other_kind != kind || file.manifest.identity != reference.identity {
                problems.push(format!(
                    "{} is not of the run of {}: {}",
                    file.name,
                    first.name,
                    first_difference(&reference, &file.manifest)
                ));
                None
            } else if file.manifest.shard.count != reference.shard.count {
                problems.push(format!(
                    "{} is shard {}/{}, {} of /{}: shards of one run are counted alike",
                    file.name,
                    file.manifest.shard.index,
                    file.manifest.shard.count,
                    first.name,
                    reference.shard.count
                ));
                None
            } else {
                Some(file)
            }
        })
        .collect();
    let table = match Table::of(kind, &reference) {
        Ok(table) => table,
        Err(error) => {
            let why = match error {
                CliError::Usage(why) | CliError::Runtime(why) => why,
                CliError::OutputClosed => String::new(),
            };
            problems.push(format!(
                "{}: its manifest is not a valid run: {why}",
                first.name
            ));
            return Err(problems);
        }
    };
    let shards = reference.shard.count;
    // One file per shard index; a second one for an index is a problem of its own.
    let mut candidates: BTreeMap<usize, &ShardFile> = BTreeMap::new();
    for file in same_run {
        let index = file.manifest.shard.index;
        match candidates.get(&index) {
            Some(earlier) => problems.push(format!(
                "shard {index}/{shards} is given twice: {} and {}",
                earlier.name, file.name
            )),
            None => {
                candidates.insert(index, file);
            }
        }
    }
    let candidates: Vec<(usize, &ShardFile)> = candidates.into_iter().collect();
    let checks = check_bodies(&candidates, &table);
    let mut files: BTreeMap<usize, String> = BTreeMap::new();
    let mut damaged = BTreeSet::new();
    for ((index, file), check) in candidates.iter().zip(checks) {
        match check {
            Ok(()) => {
                files.insert(*index, file.name.clone());
            }
            Err(problem) => {
                damaged.insert(*index);
                problems.push(problem);
            }
        }
    }
    let missing: Vec<usize> = (0..shards).filter(|i| !files.contains_key(i)).collect();
    // A shard whose file is there but damaged is named by its own problem already.
    let lost: Vec<usize> = missing
        .iter()
        .copied()
        .filter(|index| !damaged.contains(index))
        .collect();
    if !lost.is_empty() && !allow_partial {
        problems.push(format!(
            "missing shards {} of 0..{} (--allow-partial merges without them)",
            list(&lost),
            shards - 1
        ));
    }
    if !problems.is_empty() {
        return Err(problems);
    }
    let whole = Manifest {
        shard: Shard::WHOLE,
        ..reference
    };
    Ok(Checked {
        kind,
        table,
        whole,
        files,
        missing,
        shards,
    })
}

/// `merge`: the shards of one `map` or `pareto` run as the unsharded run writes it.
pub fn merge_csv(args: &MergeArgs, out: &mut dyn Write) -> Result<(), CliError> {
    let checked = match check(&args.files, args.allow_partial) {
        Ok(checked) => checked,
        Err(mut problems) => {
            let last = problems.pop().unwrap_or_default();
            for problem in problems {
                eprintln!("error: {problem}");
            }
            return Err(CliError::usage(last));
        }
    };
    let mut output = Output::new(args.out.as_deref(), out)?;
    checked.whole.write(output.writer())?;
    let total = checked.whole.total;
    let empty = if checked.missing.is_empty() {
        0
    } else {
        let shards = Shard {
            index: 0,
            count: checked.shards,
        };
        let empty: usize = checked
            .missing
            .iter()
            .map(|&index| Shard { index, ..shards }.rows_of(total))
            .sum();
        let note = format!(
            "missing shards {} of 0..{}: {empty} of {total} rows without values",
            list(&checked.missing),
            checked.shards - 1
        );
        writeln!(output.writer(), "# partial: {note}")?;
        eprintln!("note: {note}");
        empty
    };
    // Each shard's reader past its column names, by shard index (`None`: missing).
    let mut readers: Vec<Option<(String, BufReader<File>)>> =
        (0..checked.shards).map(|_| None).collect();
    for (&index, name) in &checked.files {
        let mut reader = open(name, MERGE_BUFFER).map_err(CliError::runtime)?;
        let mut line = String::new();
        for _ in 0..=MANIFEST_LINES {
            read_line(&mut reader, &mut line, name).map_err(CliError::runtime)?;
        }
        readers[index] = Some((name.clone(), reader));
    }
    // Row `item` into `line`, without its newline; rows are copied as bytes, checked already.
    let mut row = |item: usize, line: &mut Vec<u8>| -> Result<(), CliError> {
        line.clear();
        match &mut readers[item % checked.shards] {
            Some((name, reader)) => {
                reader
                    .read_until(b'\n', line)
                    .map_err(|error| CliError::runtime(format!("{name}: {error}")))?;
                if line.last() == Some(&b'\n') {
                    line.pop();
                }
            }
            None => line.extend_from_slice(checked.table.empty_row(item).as_bytes()),
        }
        Ok(())
    };
    let mut body = Body::new(output.writer(), &checked.table.columns())?;
    let mut line = Vec::new();
    match checked.kind {
        Kind::Map => {
            for item in 0..total {
                row(item, &mut line)?;
                body.row_bytes(&line)?;
            }
        }
        Kind::Pareto => {
            let Table::Pareto(space) = &checked.table else {
                unreachable!("a pareto file's table is a design space")
            };
            let objectives = space.objectives.len();
            let mut rows = Vec::with_capacity(total);
            for item in 0..total {
                row(item, &mut line)?;
                rows.push(String::from_utf8_lossy(&line).into_owned());
            }
            let points: Vec<Option<Vec<f64>>> = rows
                .iter()
                .map(|row| {
                    let cells: Vec<&str> = row.split(',').collect();
                    let values = &cells[cells.len() - 1 - objectives..cells.len() - 1];
                    values.iter().map(|cell| cell.parse::<f64>().ok()).collect()
                })
                .collect();
            for (row, on_front) in rows.iter().zip(non_dominated(&points)) {
                let kept = row.rsplit_once(',').map_or(row.as_str(), |(kept, _)| kept);
                body.row(&format!("{kept},{}", u8::from(on_front)))?;
            }
        }
    }
    body.finish()?;
    output.finish()?;
    if empty > 0 {
        eprintln!("note: wrote {total} rows, {empty} of them empty");
    }
    Ok(())
}
