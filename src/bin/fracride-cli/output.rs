//! Writing results: pretty JSON to the output, CSV files into a directory.

use crate::error::CliError;
use std::io::Write;
use std::path::Path;

/// Writes `json` pretty-printed, one trailing newline.
pub fn write_json(out: &mut dyn Write, json: &serde_json::Value) -> Result<(), CliError> {
    writeln!(out, "{}", serde_json::to_string_pretty(json)?)?;
    Ok(())
}

/// Writes one CSV file `name` into `dir` and names it on stderr; a file that cannot be written
/// is a run-time failure naming its path.
pub fn write_csv_file(
    dir: &Path,
    name: &str,
    header: &str,
    rows: &[String],
) -> Result<(), CliError> {
    let path = dir.join(name);
    let cannot_write = |error: std::io::Error| {
        CliError::runtime(format!("cannot write {}: {error}", path.display()))
    };
    let file = std::fs::File::create(&path).map_err(cannot_write)?;
    let mut file = std::io::BufWriter::new(file);
    writeln!(file, "{header}").map_err(cannot_write)?;
    for row in rows {
        writeln!(file, "{row}").map_err(cannot_write)?;
    }
    file.flush().map_err(cannot_write)?;
    eprintln!("wrote {}", path.display());
    Ok(())
}
