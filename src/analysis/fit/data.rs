//! Reading measured data from CSV, its kind detected from the header.
//!
//! Three headers are understood, SI units in the names as everywhere in the project:
//! `f_hz,storage_n_per_m,loss_n_per_m` (K′ and K″), `f_hz,magnitude_n_per_m,loss_angle_deg`
//! (|K*| and the loss angle), and the rig's time records `t_s,x_m,f_n` with an optional `test`
//! column naming each harmonic test. Other columns are ignored; blank lines and lines starting
//! with `#` are skipped. A file is read whole or not at all: the first bad cell stops it, and
//! its error names the line and the column.

pub use super::data_error::DataError;
use super::data_error::Location;
use super::rig::{reduce_test, RigTest};
use super::{StiffnessPoint, MIN_FREQUENCIES};

/// Which of the understood headers a file has.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum DataKind {
    /// `f_hz,storage_n_per_m,loss_n_per_m`.
    StorageLoss,
    /// `f_hz,magnitude_n_per_m,loss_angle_deg`.
    MagnitudeAngle,
    /// `t_s,x_m,f_n[,test]`.
    RigRecords,
}

/// One file's measurement, reduced to stiffness points.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct Measurement {
    /// The file's name, as given.
    pub source: String,
    /// The header's kind.
    pub kind: DataKind,
    /// One point per row of a table or per rig test.
    pub points: Vec<StiffnessPoint>,
    /// The rig tests, each reduced to its frequency and K* (empty for a table).
    pub tests: Vec<RigTest>,
    /// What was done to the data on the way (the periods dropped from each test).
    pub notes: Vec<String>,
}

const RIG_COLUMNS: [&str; 3] = ["t_s", "x_m", "f_n"];
const STORAGE_LOSS: [&str; 3] = ["f_hz", "storage_n_per_m", "loss_n_per_m"];
const MAGNITUDE_ANGLE: [&str; 3] = ["f_hz", "magnitude_n_per_m", "loss_angle_deg"];

/// Reads one file's text: detects its kind, checks every cell, and reduces rig records to
/// one stiffness point per test.
pub fn parse_measurement(source: &str, text: &str) -> Result<Measurement, DataError> {
    // A byte-order mark, as some spreadsheets write, is not part of the first column's name.
    let mut lines = text
        .trim_start_matches('\u{feff}')
        .lines()
        .enumerate()
        .map(|(index, line)| (index + 1, line.trim()))
        .filter(|(_, line)| !line.is_empty() && !line.starts_with('#'));
    let header_error = |column: &str, message: String| DataError {
        source: source.to_owned(),
        line: None,
        column: column.to_owned(),
        message,
    };
    let Some((header_line, header)) = lines.next() else {
        return Err(header_error(
            "-",
            "the file holds no header and no rows".into(),
        ));
    };
    let names: Vec<&str> = header.split(',').map(str::trim).collect();
    let (kind, wanted) = detect_kind(&names).map_err(|missing| DataError {
        line: Some(header_line),
        ..header_error(
            missing,
            format!("missing column {missing}; {}", HEADERS_HELP),
        )
    })?;
    let position = |name: &str| names.iter().position(|n| *n == name);
    let columns: Vec<usize> = wanted.iter().map(|name| position(name).unwrap()).collect();
    let test_column = (kind == DataKind::RigRecords)
        .then(|| position("test"))
        .flatten();
    let mut rows: Vec<(usize, [f64; 3], String)> = Vec::new();
    for (line, text) in lines {
        let cells: Vec<&str> = text.split(',').map(str::trim).collect();
        let mut values = [0.0; 3];
        for ((value, &column), name) in values.iter_mut().zip(&columns).zip(wanted) {
            let at = Location {
                source,
                line: Some(line),
                column: name,
            };
            *value = number(cells.get(column).copied(), &at)?;
        }
        let label = match test_column {
            Some(column) => match cells.get(column).copied().filter(|c| !c.is_empty()) {
                Some(label) => label.to_owned(),
                None => {
                    let at = Location {
                        source,
                        line: Some(line),
                        column: "test",
                    };
                    return Err(at.error("the test's name is missing"));
                }
            },
            None => "1".to_owned(),
        };
        rows.push((line, values, label));
    }
    match kind {
        DataKind::RigRecords => rig_measurement(source, rows),
        _ => table_measurement(source, kind, wanted, &rows),
    }
}

const HEADERS_HELP: &str = "the header must be t_s,x_m,f_n[,test] (rig records), \
     f_hz,storage_n_per_m,loss_n_per_m or f_hz,magnitude_n_per_m,loss_angle_deg";

/// The kind whose columns the header has, or the first column missing from the kind it comes
/// closest to.
fn detect_kind(names: &[&str]) -> Result<(DataKind, &'static [&'static str; 3]), &'static str> {
    let candidates = [
        (DataKind::RigRecords, &RIG_COLUMNS),
        (DataKind::StorageLoss, &STORAGE_LOSS),
        (DataKind::MagnitudeAngle, &MAGNITUDE_ANGLE),
    ];
    let present = |columns: &[&str; 3]| columns.iter().filter(|c| names.contains(c)).count();
    let (kind, columns) = candidates
        .iter()
        .max_by_key(|(_, columns)| present(columns))
        .expect("three candidates");
    match columns.iter().find(|c| !names.contains(c)) {
        None => Ok((*kind, columns)),
        Some(missing) => Err(missing),
    }
}

/// A finite number from a cell.
fn number(cell: Option<&str>, at: &Location) -> Result<f64, DataError> {
    let Some(cell) = cell.filter(|c| !c.is_empty()) else {
        return Err(at.error("the value is missing"));
    };
    match cell.parse::<f64>() {
        Ok(value) if value.is_finite() => Ok(value),
        _ => Err(at.error(format!("'{cell}' is not a finite number"))),
    }
}

fn table_measurement(
    source: &str,
    kind: DataKind,
    columns: &[&str; 3],
    rows: &[(usize, [f64; 3], String)],
) -> Result<Measurement, DataError> {
    let mut points = Vec::with_capacity(rows.len());
    for (line, [f_hz, a, b], _) in rows {
        let at = |column| Location {
            source,
            line: Some(*line),
            column,
        };
        if *f_hz <= 0.0 {
            return Err(at("f_hz").error(format!("frequency {f_hz} Hz must be positive")));
        }
        let point = match kind {
            DataKind::MagnitudeAngle => {
                if *a <= 0.0 {
                    return Err(at(columns[1]).error(format!("|K*| = {a} N/m must be positive")));
                }
                if !(-180.0 < *b && *b < 180.0) {
                    return Err(at(columns[2])
                        .error(format!("loss angle {b}° is outside (-180, 180) degrees")));
                }
                let (sin, cos) = b.to_radians().sin_cos();
                StiffnessPoint {
                    f_hz: *f_hz,
                    storage_n_per_m: a * cos,
                    loss_n_per_m: a * sin,
                }
            }
            _ => StiffnessPoint {
                f_hz: *f_hz,
                storage_n_per_m: *a,
                loss_n_per_m: *b,
            },
        };
        if point.modulus() <= 0.0 {
            return Err(at(columns[1]).error("K' and K'' are both zero: |K*| must be positive"));
        }
        points.push(point);
    }
    check_frequency_count(source, "f_hz", points.len())?;
    Ok(Measurement {
        source: source.to_owned(),
        kind,
        points,
        tests: Vec::new(),
        notes: Vec::new(),
    })
}

/// Refuses a data set of fewer than [`MIN_FREQUENCIES`] frequencies.
fn check_frequency_count(source: &str, column: &str, count: usize) -> Result<(), DataError> {
    if count < MIN_FREQUENCIES {
        let at = Location {
            source,
            line: None,
            column,
        };
        return Err(at.error(format!(
            "{count} frequencies; at least {MIN_FREQUENCIES} are needed to fit a model"
        )));
    }
    Ok(())
}

fn rig_measurement(
    source: &str,
    rows: Vec<(usize, [f64; 3], String)>,
) -> Result<Measurement, DataError> {
    // Tests in the order their first rows appear; a test's rows need not be contiguous.
    let mut labels: Vec<String> = Vec::new();
    let mut grouped: Vec<Vec<(usize, [f64; 3])>> = Vec::new();
    for (line, values, label) in rows {
        let index = match labels.iter().position(|l| *l == label) {
            Some(index) => index,
            None => {
                labels.push(label);
                grouped.push(Vec::new());
                labels.len() - 1
            }
        };
        grouped[index].push((line, values));
    }
    if labels.is_empty() {
        let at = Location {
            source,
            line: None,
            column: "t_s",
        };
        return Err(at.error("the file has a header but no rows"));
    }
    let mut tests = Vec::with_capacity(labels.len());
    let mut notes = Vec::new();
    for (label, rows) in labels.into_iter().zip(grouped) {
        let test = reduce_test(source, label, &rows)?;
        notes.push(test.note());
        tests.push(test);
    }
    Ok(Measurement {
        source: source.to_owned(),
        kind: DataKind::RigRecords,
        points: tests.iter().map(|t| t.point).collect(),
        tests,
        notes,
    })
}

/// The points of several files as one data set, refused when fewer than [`MIN_FREQUENCIES`]
/// (several rig files may each hold a single test).
pub fn pool(measurements: &[Measurement]) -> Result<Vec<StiffnessPoint>, DataError> {
    let points: Vec<StiffnessPoint> = measurements
        .iter()
        .flat_map(|m| m.points.iter().copied())
        .collect();
    let sources: Vec<&str> = measurements.iter().map(|m| m.source.as_str()).collect();
    let column = match measurements.first().map(|m| m.kind) {
        Some(DataKind::RigRecords) => "test",
        _ => "f_hz",
    };
    check_frequency_count(&sources.join(", "), column, points.len())?;
    Ok(points)
}
