//! Writing results: pretty JSON to the output, CSV files into a directory.

use crate::error::CliError;
use fracride::analysis::io::csv::{Column, Csv};
use std::io::Write;
use std::path::Path;

/// Writes `json` pretty-printed, one trailing newline.
pub fn write_json(out: &mut dyn Write, json: &serde_json::Value) -> Result<(), CliError> {
    writeln!(out, "{}", serde_json::to_string_pretty(json)?)?;
    Ok(())
}

/// Writes the table `columns` as the CSV file `name` into `dir` (see `fracride::analysis::io::csv`
/// for the column names) and names it on stderr.
pub fn write_csv_file(dir: &Path, name: &str, columns: &[Column]) -> Result<(), CliError> {
    write_file(dir, name, &Csv(columns))
}

/// Writes a CSV file of preformatted rows, for tables with text cells (a study's maxima name
/// the rear-input model, the loops the varied quantity).
pub fn write_text_csv_file(
    dir: &Path,
    name: &str,
    header: &str,
    rows: &[String],
) -> Result<(), CliError> {
    let mut text = format!("{header}\n");
    for row in rows {
        text.push_str(row);
        text.push('\n');
    }
    write_file(dir, name, &text)
}

/// Writes `contents` as the file `name` in `dir` and names it on stderr; a file that cannot
/// be written is a run-time failure naming its path.
fn write_file(dir: &Path, name: &str, contents: &dyn std::fmt::Display) -> Result<(), CliError> {
    let path = dir.join(name);
    let cannot_write = |error: std::io::Error| {
        CliError::runtime(format!("cannot write {}: {error}", path.display()))
    };
    let file = std::fs::File::create(&path).map_err(cannot_write)?;
    let mut file = std::io::BufWriter::new(file);
    write!(file, "{contents}").map_err(cannot_write)?;
    file.flush().map_err(cannot_write)?;
    eprintln!("wrote {}", path.display());
    Ok(())
}
