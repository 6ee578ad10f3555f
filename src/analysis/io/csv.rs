//! CSV tables of results, with one column convention for the CLI and the app.
//!
//! Every column is named `quantity_unit`: lower-case ASCII, SI units, the unit spelt with `p`
//! for "per" and the power as a digit (`m`, `mps`, `mps2`, `rad`, `radps2`, `n`, `hz`, `s`).
//! The four coordinates are `zc`, `theta`, `z1`, `z2`; velocities and accelerations add `_v`
//! and `_a`: `t_s`, `zc_m`, `zc_v_mps`, `zc_a_mps2`, `theta_rad`, `theta_v_radps`, …
//! A table holding several runs suffixes each run's columns with `@run` (`zc_m@0.3`). Values
//! are written in Rust's shortest round-trip form.

use crate::analysis::crosscheck::benchmark::BenchmarkResult;
use crate::analysis::frequency::frf::FrfEntry;
use crate::analysis::response::derived::Derived;
use crate::model::half_car::{Channel, Derivative, Dof};
use crate::model::iso2631_weighting::WeightedChannel;
use std::fmt;

/// One column of a table: its name and its values.
#[derive(Clone, Debug, PartialEq)]
pub struct Column {
    /// The header, `quantity_unit` (see the module documentation).
    pub name: String,
    /// The values, one per row.
    pub values: Vec<f64>,
}

impl Column {
    /// A column named `quantity_unit` from a quantity and a display unit (`"m/s²"` → `mps2`;
    /// an empty unit gives the bare quantity).
    pub fn new(quantity: &str, unit: &str, values: Vec<f64>) -> Self {
        let unit = unit_token(unit);
        let name = if unit.is_empty() {
            quantity.to_owned()
        } else {
            format!("{quantity}_{unit}")
        };
        Self { name, values }
    }

    /// The same column of one run among several: its name suffixed with `@run`.
    pub fn of_run(self, run: &str) -> Self {
        Self {
            name: format!("{}@{run}", self.name),
            values: self.values,
        }
    }
}

/// A display unit as a column-name token: lower case, `/` as `p`, `²` as `2`, and `·` and
/// spaces dropped (`"m/s²"` → `mps2`, `"N"` → `n`, `"rad/m"` → `radpm`).
pub fn unit_token(unit: &str) -> String {
    unit.chars()
        .filter_map(|c| match c {
            '/' => Some('p'),
            '²' => Some('2'),
            '·' | ' ' => None,
            c => Some(c.to_ascii_lowercase()),
        })
        .collect()
}

/// The name of one response channel's column: `zc_m`, `zc_v_mps`, `theta_a_radps2`, ….
pub fn channel_name(dof: Dof, derivative: Derivative) -> String {
    Column::new(
        &format!("{}{}", dof.key(), derivative.suffix()),
        derivative.unit(dof),
        Vec::new(),
    )
    .name
}

/// The sample times, `t_s`.
pub fn time_column(t_s: &[f64]) -> Column {
    Column::new("t", "s", t_s.to_vec())
}

/// The twelve response channels, displacements of the four coordinates first, then their
/// velocities, then their accelerations; `series` gives a channel's samples.
pub fn channel_columns<'a>(series: impl Fn(Dof, Derivative) -> &'a [f64]) -> Vec<Column> {
    Derivative::ALL
        .into_iter()
        .flat_map(|derivative| Dof::ALL.map(|dof| Channel { dof, derivative }))
        .map(|channel| Column {
            name: channel_name(channel.dof, channel.derivative),
            values: series(channel.dof, channel.derivative).to_vec(),
        })
        .collect()
}

/// The suspension travels and dynamic tire loads, in [`Derived::ALL`] order
/// (`travel1_m`, …, `tire_load2_n`).
pub fn derived_columns(derived: &[Vec<f64>; 4]) -> Vec<Column> {
    Derived::ALL
        .iter()
        .zip(derived)
        .map(|(output, series)| Column::new(output.key(), output.unit(), series.clone()))
        .collect()
}

/// The ISO 2631 weighted accelerations, in [`WeightedChannel::ALL`] order (`awz_mps2`,
/// `awx_mps2`, `awry_radps2`).
pub fn weighted_columns(weighted: &[Vec<f64>; 3]) -> Vec<Column> {
    WeightedChannel::ALL
        .iter()
        .zip(weighted)
        .map(|(channel, series)| Column::new(channel.key(), channel.unit(), series.clone()))
        .collect()
}

/// The name of one FRF amplitude's column: `h_zc_z01_mpm`, `h_theta_z02_radpm`, ….
pub fn frf_name(entry: FrfEntry) -> String {
    Column::new(
        &format!("h_{}", entry.key().replace('/', "_")),
        entry.unit(),
        Vec::new(),
    )
    .name
}

/// The 3-DOF benchmark's columns: `t_s`, the numerical `x1_m`…`x3_m`, then the exact
/// `x1_exact_m`…`x3_exact_m`.
pub fn benchmark_columns(result: &BenchmarkResult) -> Vec<Column> {
    let numbered = |series: &[Vec<f64>; 3], suffix: &str| {
        series
            .iter()
            .enumerate()
            .map(|(index, values)| {
                Column::new(&format!("x{}{suffix}", index + 1), "m", values.clone())
            })
            .collect::<Vec<_>>()
    };
    let mut columns = vec![time_column(&result.t_s)];
    columns.extend(numbered(&result.numerical, ""));
    columns.extend(numbered(&result.exact, "_exact"));
    columns
}

/// A table as CSV: a header line, then one line per row, as many rows as the longest column
/// has, with empty cells where a column has ended. A header holding a comma is quoted.
/// `Display` writes it, so that it streams into any writer or becomes a `String`.
#[derive(Clone, Copy, Debug)]
pub struct Csv<'a>(pub &'a [Column]);

impl fmt::Display for Csv<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for (index, column) in self.0.iter().enumerate() {
            if index > 0 {
                f.write_str(",")?;
            }
            if column.name.contains(',') {
                write!(f, "\"{}\"", column.name)?;
            } else {
                f.write_str(&column.name)?;
            }
        }
        f.write_str("\n")?;
        let rows = self.0.iter().map(|c| c.values.len()).max().unwrap_or(0);
        for row in 0..rows {
            for (index, column) in self.0.iter().enumerate() {
                if index > 0 {
                    f.write_str(",")?;
                }
                if let Some(value) = column.values.get(row) {
                    write!(f, "{value}")?;
                }
            }
            f.write_str("\n")?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_follow_quantity_unit() {
        assert_eq!(channel_name(Dof::Bounce, Derivative::Displacement), "zc_m");
        assert_eq!(channel_name(Dof::Bounce, Derivative::Velocity), "zc_v_mps");
        assert_eq!(
            channel_name(Dof::Bounce, Derivative::Acceleration),
            "zc_a_mps2"
        );
        assert_eq!(
            channel_name(Dof::Pitch, Derivative::Velocity),
            "theta_v_radps"
        );
        assert_eq!(time_column(&[]).name, "t_s");
        assert_eq!(Column::new("tire_load1", "N", vec![]).name, "tire_load1_n");
        assert_eq!(Column::new("zeta", "", vec![]).name, "zeta");
        assert_eq!(
            Column::new("zc", "m", vec![]).of_run("0.3").name,
            "zc_m@0.3"
        );
        assert_eq!(frf_name(FrfEntry::ALL[0]), "h_zc_z01_mpm");
    }

    #[test]
    fn rows_follow_the_longest_column_with_empty_cells() {
        let columns = vec![
            Column {
                name: "a".to_owned(),
                values: vec![1.0, 2.0],
            },
            Column {
                name: "b, with comma".to_owned(),
                values: vec![0.5],
            },
        ];
        assert_eq!(
            Csv(&columns).to_string(),
            "a,\"b, with comma\"\n1,0.5\n2,\n"
        );
    }
}
