//! Where `map`, `pareto` and `merge` write: standard output as it is computed, or `--out
//! FILE`, written under a temporary name and renamed when complete. The file format is
//! `fracride::analysis::explore::batch_file`'s.

use crate::commands::BatchFlags;
use crate::error::CliError;
use fracride::analysis::explore::Shard;
use std::io::Write;
use std::path::{Path, PathBuf};

/// `--shard I/N`, the whole table without it.
pub fn shard(flags: &BatchFlags) -> Result<Shard, CliError> {
    match flags.shard.as_deref() {
        None => Ok(Shard::WHOLE),
        Some(text) => Shard::parse(text).ok_or_else(|| {
            CliError::usage(format!(
                "--shard = '{text}': expected I/N with 0 ≤ I < N, N ≥ 1 (e.g. 3/16)"
            ))
        }),
    }
}

/// Where a command's output goes: its standard output, or `--out FILE`, which is written as
/// a hidden temporary file beside it and renamed when complete, so that a job killed mid-way
/// leaves no `FILE` (and an older `FILE` stays whole until the new one replaces it).
pub enum Output<'a> {
    /// Standard output, as it is computed.
    Stream(&'a mut dyn Write),
    /// `--out FILE`.
    File(AtomicFile),
}

impl<'a> Output<'a> {
    /// `--out FILE` if it is given (its folder must exist), else `stdout`.
    pub fn new(out: Option<&str>, stdout: &'a mut dyn Write) -> Result<Self, CliError> {
        match out {
            None => Ok(Self::Stream(stdout)),
            Some(path) => Ok(Self::File(AtomicFile::create(Path::new(path))?)),
        }
    }

    /// The writer.
    pub fn writer(&mut self) -> &mut dyn Write {
        match self {
            Self::Stream(out) => *out,
            Self::File(file) => &mut file.writer,
        }
    }

    /// Flushes, and gives a file its name.
    pub fn finish(self) -> Result<(), CliError> {
        match self {
            Self::Stream(_) => Ok(()),
            Self::File(file) => file.commit(),
        }
    }
}

/// A file written under a temporary name and renamed to its own when [`Self::commit`]ted;
/// dropped before that, it removes the temporary file.
pub struct AtomicFile {
    target: PathBuf,
    temporary: PathBuf,
    writer: std::io::BufWriter<std::fs::File>,
    committed: bool,
}

impl AtomicFile {
    /// Creates the temporary file `.NAME.PID.tmp` beside `target`.
    ///
    /// # Errors
    /// A usage error when `target`'s folder does not exist or `target` is a folder; a run-time
    /// failure when the file cannot be created.
    pub fn create(target: &Path) -> Result<Self, CliError> {
        let shown = target.display();
        let name = target
            .file_name()
            .filter(|_| !target.is_dir())
            .ok_or_else(|| CliError::usage(format!("--out = '{shown}' is not a file name")))?;
        let folder = match target.parent() {
            Some(folder) if !folder.as_os_str().is_empty() => folder,
            _ => Path::new("."),
        };
        if !folder.is_dir() {
            return Err(CliError::usage(format!(
                "--out = '{shown}': the folder '{}' does not exist",
                folder.display()
            )));
        }
        let temporary = folder.join(format!(
            ".{}.{}.tmp",
            name.to_string_lossy(),
            std::process::id()
        ));
        let file = std::fs::File::create(&temporary).map_err(|error| {
            CliError::runtime(format!("cannot write {}: {error}", temporary.display()))
        })?;
        Ok(Self {
            target: target.to_owned(),
            temporary,
            writer: std::io::BufWriter::with_capacity(1 << 20, file),
            committed: false,
        })
    }

    fn commit(mut self) -> Result<(), CliError> {
        let failed = |error: std::io::Error| {
            CliError::runtime(format!("cannot write {}: {error}", self.target.display()))
        };
        self.writer.flush().map_err(failed)?;
        self.writer.get_ref().sync_all().map_err(failed)?;
        std::fs::rename(&self.temporary, &self.target).map_err(failed)?;
        self.committed = true;
        Ok(())
    }
}

impl Drop for AtomicFile {
    fn drop(&mut self) {
        if !self.committed {
            // Nothing to report: the command already fails with its own error.
            let _ = std::fs::remove_file(&self.temporary);
        }
    }
}
