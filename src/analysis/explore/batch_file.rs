//! Batch files of maps and design grids: the manifest that says which run and which shard a
//! file holds, and the end line whose checksum proves it whole. `fracride-cli map`, `pareto`
//! and `merge` and the app's CSV export write them alike.
//!
//! A batch file is CSV between comment lines (starting with `#`):
//!
//! ```text
//! # fracride map 0.1.0
//! # spec: --x alpha:0.1:1:7 --y k2=k4:10000:90000:5 --metric travel1-amplitude
//! # model: --alpha 0.5 --k2 22741 … --road sine --road-class C --rear-input paper
//! # shard 2/3: 11 of 35 rows
//! alpha,k2=k4,travel1-amplitude
//! 0.1,30000,0.0123…
//! # end: 11 rows, fnv1a64 5f0c9d27a1b3e4c8
//! ```
//!
//! The first three lines are the run's identity: the version, the command's own flags and
//! every model flag, each in its shortest round-trip form, so that two files of one run have
//! them equal byte for byte and the flags after `spec:` and `model:` repeat the run. The
//! checksum is FNV-1a (64 bit) over the body: the column names and every row, each with its
//! newline. Shard `I/N` holds the rows `I, I+N, I+2N, …` of the whole table; the unsharded
//! run is shard `0/1`.

use super::{Axis, DesignSpace, MapSpec};
use crate::model::params::{Params, CHOICES, PARAMS};
use std::io::Write;

/// `--shard I/N`: this job computes the rows `I, I+N, I+2N, …`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Shard {
    /// `I`, in `0..count`.
    pub index: usize,
    /// `N`, at least 1.
    pub count: usize,
}

impl Shard {
    /// The whole table.
    pub const WHOLE: Self = Self { index: 0, count: 1 };

    /// `I/N`, if `0 ≤ I < N`.
    pub fn parse(text: &str) -> Option<Self> {
        let (index, count) = text.split_once('/')?;
        let index: usize = index.trim().parse().ok()?;
        let count: usize = count.trim().parse().ok()?;
        (count > 0 && index < count).then_some(Self { index, count })
    }

    /// Whether row `item` of the whole table is this shard's.
    pub fn holds(self, item: usize) -> bool {
        item % self.count == self.index
    }

    /// How many of the `total` rows are this shard's.
    pub fn rows_of(self, total: usize) -> usize {
        total.saturating_sub(self.index).div_ceil(self.count)
    }
}

/// What a batch file holds: a map's pixels or a design grid's designs.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// `map`.
    Map,
    /// `pareto`.
    Pareto,
}

impl Kind {
    /// The command that writes it.
    pub fn command(self) -> &'static str {
        match self {
            Self::Map => "map",
            Self::Pareto => "pareto",
        }
    }
}

/// The comment lines before a batch file's column names.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Manifest {
    /// `# fracride KIND VERSION`, `# spec: …`, `# model: …`: equal in every file of one run.
    pub identity: [String; 3],
    /// Which rows of the whole table the file holds.
    pub shard: Shard,
    /// The rows of the whole table.
    pub total: usize,
}

/// `KEY:FROM:TO:N` of an axis, in the form `Axis::parse` reads back to the same axis.
fn axis_text(axis: &Axis) -> String {
    format!("{}:{}:{}:{}", axis.name(), axis.from, axis.to, axis.count)
}

/// Every model flag with its value: the parameters not on an axis are these.
fn model_line(base: &Params) -> String {
    let mut flags: Vec<String> = PARAMS
        .iter()
        .map(|spec| format!("--{} {}", spec.key, base.get(spec.id)))
        .collect();
    flags.extend(
        CHOICES
            .iter()
            .map(|spec| format!("--{} {}", spec.key, base.choice(spec.id))),
    );
    format!("# model: {}", flags.join(" "))
}

fn version_line(kind: Kind) -> String {
    format!(
        "# fracride {} {}",
        kind.command(),
        env!("CARGO_PKG_VERSION")
    )
}

impl Manifest {
    /// The manifest of shard `shard` of `map`.
    pub fn of_map(map: &MapSpec, shard: Shard) -> Self {
        let log = |axis: &Axis, flag: &str| {
            if axis.log {
                format!(" --{flag}")
            } else {
                String::new()
            }
        };
        let spec = format!(
            "# spec: --x {}{} --y {}{} --metric {}",
            axis_text(&map.x),
            log(&map.x, "log-x"),
            axis_text(&map.y),
            log(&map.y, "log-y"),
            map.metric.spec().key
        );
        Self {
            identity: [version_line(Kind::Map), spec, model_line(&map.base)],
            shard,
            total: map.pixels(),
        }
    }

    /// The manifest of shard `shard` of `space`.
    pub fn of_design_space(space: &DesignSpace, shard: Shard) -> Self {
        let designs: Vec<String> = space
            .axes
            .iter()
            .map(|axis| format!("--design {}", axis_text(axis)))
            .collect();
        let objectives: Vec<&str> = space
            .objectives
            .iter()
            .map(|metric| metric.spec().key)
            .collect();
        let spec = format!(
            "# spec: {} --objectives {}",
            designs.join(" "),
            objectives.join(",")
        );
        Self {
            identity: [version_line(Kind::Pareto), spec, model_line(&space.base)],
            shard,
            total: space.count(),
        }
    }

    /// The rows the file holds.
    pub fn rows(&self) -> usize {
        self.shard.rows_of(self.total)
    }

    /// `# shard I/N: K of T rows`.
    pub fn shard_line(&self) -> String {
        format!(
            "# shard {}/{}: {} of {} rows",
            self.shard.index,
            self.shard.count,
            self.rows(),
            self.total
        )
    }

    /// Writes the four comment lines.
    ///
    /// # Errors
    /// Those of `out`.
    pub fn write(&self, out: &mut dyn Write) -> std::io::Result<()> {
        for line in &self.identity {
            writeln!(out, "{line}")?;
        }
        writeln!(out, "{}", self.shard_line())?;
        Ok(())
    }

    /// The manifest of the four lines of `lines`, or what is wrong with them.
    ///
    /// # Errors
    /// A sentence saying what is missing or malformed.
    pub fn parse(lines: &[String]) -> Result<(Kind, Self), String> {
        let [version, spec, model, shard] = lines else {
            return Err("not a fracride map or pareto file: it has no manifest".into());
        };
        let kind = [Kind::Map, Kind::Pareto]
            .into_iter()
            .find(|kind| version.starts_with(&format!("# fracride {} ", kind.command())))
            .ok_or("not a fracride map or pareto file: its first line is not '# fracride map …'")?;
        if !spec.starts_with("# spec: ") || !model.starts_with("# model: ") {
            return Err("its manifest lacks the '# spec:' or '# model:' line".into());
        }
        let bad_shard = || format!("its shard line '{shard}' is not '# shard I/N: K of T rows'");
        let rest = shard.strip_prefix("# shard ").ok_or_else(bad_shard)?;
        let (shard_text, counts) = rest.split_once(": ").ok_or_else(bad_shard)?;
        let counts = counts.strip_suffix(" rows").ok_or_else(bad_shard)?;
        let (rows, total) = counts.split_once(" of ").ok_or_else(bad_shard)?;
        let shard_value = Shard::parse(shard_text).ok_or_else(bad_shard)?;
        let rows: usize = rows.parse().map_err(|_| bad_shard())?;
        let total: usize = total.parse().map_err(|_| bad_shard())?;
        let manifest = Self {
            identity: [version.clone(), spec.clone(), model.clone()],
            shard: shard_value,
            total,
        };
        if manifest.rows() != rows {
            return Err(format!(
                "its shard line says {rows} rows, but shard {shard_text} of {total} holds {}",
                manifest.rows()
            ));
        }
        Ok((kind, manifest))
    }

    /// The command line (after the command's name) that the identity lines record.
    pub fn arguments(&self) -> Vec<String> {
        let spec = self.identity[1].trim_start_matches("# spec: ");
        let model = self.identity[2].trim_start_matches("# model: ");
        spec.split_whitespace()
            .chain(model.split_whitespace())
            .map(str::to_owned)
            .collect()
    }
}

/// FNV-1a, 64 bit: a checksum that a truncated or edited file fails, cheap enough to stream.
#[derive(Clone, Copy, Debug)]
pub struct Checksum(u64);

impl Default for Checksum {
    fn default() -> Self {
        Self(0xcbf2_9ce4_8422_2325)
    }
}

impl Checksum {
    /// Adds `bytes`.
    pub fn add(&mut self, bytes: &[u8]) {
        for &byte in bytes {
            self.0 = (self.0 ^ u64::from(byte)).wrapping_mul(0x0100_0000_01b3);
        }
    }

    /// Sixteen hex digits.
    pub fn hex(self) -> String {
        format!("{:016x}", self.0)
    }
}

/// The body of a batch file, written a line at a time: the column names, then the rows, then
/// the end line with their number and checksum.
pub struct Body<'a> {
    out: &'a mut dyn Write,
    checksum: Checksum,
    rows: usize,
}

impl<'a> Body<'a> {
    /// Starts the body with the column names.
    ///
    /// # Errors
    /// Those of `out`, here and in the other methods.
    pub fn new(out: &'a mut dyn Write, columns: &str) -> std::io::Result<Self> {
        let mut body = Self {
            out,
            checksum: Checksum::default(),
            rows: 0,
        };
        body.write_line(columns.as_bytes())?;
        Ok(body)
    }

    fn write_line(&mut self, line: &[u8]) -> std::io::Result<()> {
        self.checksum.add(line);
        self.checksum.add(b"\n");
        self.out.write_all(line)?;
        self.out.write_all(b"\n")?;
        Ok(())
    }

    /// Writes one row.
    pub fn row(&mut self, line: &str) -> std::io::Result<()> {
        self.row_bytes(line.as_bytes())
    }

    /// Writes one row of UTF-8 bytes.
    pub fn row_bytes(&mut self, line: &[u8]) -> std::io::Result<()> {
        self.rows += 1;
        self.write_line(line)
    }

    /// Writes the end line.
    pub fn finish(self) -> std::io::Result<()> {
        writeln!(self.out, "{}", end_line(self.rows, self.checksum))
    }
}

/// `# end: K rows, fnv1a64 HEX`.
pub fn end_line(rows: usize, checksum: Checksum) -> String {
    format!("# end: {rows} rows, fnv1a64 {}", checksum.hex())
}
