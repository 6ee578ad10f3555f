//! `validate`, `study` and `reproduce`: the paper's benchmark, studies and claims.

use crate::commands::{StudyArgs, ValidateArgs};
use crate::error::CliError;
use crate::output::{write_csv_file, write_text_csv_file};
use fracride::analysis::crosscheck::benchmark;
use fracride::analysis::damping::hysteresis;
use fracride::analysis::frequency::frf;
use fracride::analysis::io::csv::{self, Column, Csv};
use fracride::analysis::paper::{reproduction, studies};
use fracride::analysis::recompute::Analyzer;
use fracride::model::half_car::Dof;
use fracride::{Derivative, RearInput};
use std::io::Write;
use std::path::{Path, PathBuf};

/// `validate`: the 3-DOF benchmark as CSV, its largest error on stderr.
pub fn validate_csv(args: &ValidateArgs, out: &mut dyn Write) -> Result<(), CliError> {
    let t_end = args.t_end.unwrap_or(50.0);
    let dt = args.dt.unwrap_or(0.01);
    if !(t_end > 0.0 && t_end <= 600.0) {
        return Err(CliError::usage(format!(
            "--t-end = {t_end} is outside its valid range (0, 600] s"
        )));
    }
    if !(dt > 0.0 && dt <= 0.5) || t_end / dt > fracride::model::params::MAX_SAMPLES as f64 {
        return Err(CliError::usage(format!(
            "--dt = {dt} is outside its valid range (0, 0.5] s (and t-end/dt ≤ {})",
            fracride::model::params::MAX_SAMPLES
        )));
    }
    let result = benchmark::run(t_end, dt);
    write!(out, "{}", Csv(&csv::benchmark_columns(&result)))?;
    eprintln!("max |x - x_exact| = {:.3e}", result.max_error);
    Ok(())
}

/// What `study NAME` exports.
enum Export {
    /// The 3-DOF benchmark (Fig. 8).
    Validation,
    /// The fractional Kelvin loops (Fig. 2).
    Hysteresis,
    /// One of the parameter studies.
    Study(&'static studies::Study),
}

/// `study NAME --out DIR`, or `study --list`.
pub fn study_csv(args: &StudyArgs, out: &mut dyn Write) -> Result<(), CliError> {
    let name = match args.name.as_deref() {
        Some(name) if !args.list => name,
        // clap refuses `study` with neither a name nor `--list`.
        _ => return list_studies(out),
    };
    let names: Vec<&str> = studies::STUDIES
        .iter()
        .map(|s| s.key)
        .chain(["validation", "hysteresis"])
        .collect();
    let export = match name {
        "validation" => Export::Validation,
        "hysteresis" => Export::Hysteresis,
        key => Export::Study(studies::study(key).ok_or_else(|| {
            CliError::usage(format!(
                "unknown study '{key}'; one of: {}",
                names.join(", ")
            ))
        })?),
    };
    let dir = PathBuf::from(&args.out);
    let rear_input = match args.rear_input.as_deref() {
        None => RearInput::PaperPhaseLead,
        Some(key) => RearInput::from_key(key).ok_or_else(|| {
            CliError::usage(format!(
                "--rear-input = '{key}' is not a rear-input model; valid: paper, delayed"
            ))
        })?,
    };
    std::fs::create_dir_all(&dir)
        .map_err(|e| CliError::runtime(format!("cannot create {}: {e}", dir.display())))?;
    match export {
        Export::Validation => {
            let result = benchmark::run(50.0, 0.01);
            write_csv_file(&dir, "validation.csv", &csv::benchmark_columns(&result))?;
            eprintln!("max |x - x_exact| = {:.3e}", result.max_error);
        }
        Export::Hysteresis => export_hysteresis(&dir)?,
        Export::Study(study) => {
            let result = studies::run_study(study, rear_input, &mut Analyzer::new())?;
            export_study(&dir, &result)?;
        }
    }
    Ok(())
}

/// `study --list`: one line per study.
fn list_studies(out: &mut dyn Write) -> Result<(), CliError> {
    for s in studies::STUDIES {
        writeln!(
            out,
            "{:22} {} ({}): {} = {}",
            s.key,
            s.title,
            s.figures,
            s.swept_label(),
            list_values(&s.values)
        )?;
    }
    writeln!(
        out,
        "{:22} 3-DOF benchmark, numerical against analytic (Fig. 8)",
        "validation"
    )?;
    writeln!(
        out,
        "{:22} fractional Kelvin loops for varied k, c and α (Fig. 2)",
        "hysteresis"
    )?;
    Ok(())
}

/// The loops and energies of Fig. 2's cases.
fn export_hysteresis(dir: &Path) -> Result<(), CliError> {
    let mut rows = Vec::new();
    let mut energies = Vec::new();
    for (varied, k, c, order) in hysteresis::FIGURE_2_CASES {
        // The cases are the crate's own constants: a refusal here is the library's failure.
        let result = hysteresis::hysteresis_loop(k, c, order, 1.0, 0.01)
            .map_err(|e| CliError::runtime(e.to_string()))?;
        for (y, f) in result.displacement.iter().zip(&result.force) {
            rows.push(format!("{varied},{k},{c},{order},{y},{f}"));
        }
        energies.push(format!(
            "{varied},{k},{c},{order},{},{}",
            result.energy_j, result.energy_closed_form_j
        ));
    }
    write_text_csv_file(
        dir,
        "hysteresis_loops.csv",
        "varied,k_npm,c,order,y_m,force_n",
        &rows,
    )?;
    write_text_csv_file(
        dir,
        "hysteresis_energy.csv",
        "varied,k_npm,c,order,energy_j,energy_closed_form_j",
        &energies,
    )
}

/// The swept values as `a, b, c`.
fn list_values(values: &[f64]) -> String {
    values
        .iter()
        .map(|v| v.to_string())
        .collect::<Vec<_>>()
        .join(", ")
}

/// Writes the five CSV files of one study: time responses, a_v, spectra, FRF, maxima. The
/// time and a_v files hold one column per run and quantity, `zc_m@0.3`; the others one row
/// per run and frequency (or run), the run's swept value first.
fn export_study(dir: &Path, result: &studies::StudyResult) -> Result<(), CliError> {
    let key = result.study.key;
    let runs = &result.runs;
    let first = runs
        .first()
        .ok_or_else(|| CliError::runtime(format!("study {key} gave no runs")))?;
    let run_names: Vec<String> = result.study.values.iter().map(f64::to_string).collect();

    let mut columns = vec![csv::time_column(&first.response.t_s)];
    for (run, name) in runs.iter().zip(&run_names) {
        for derivative in [Derivative::Displacement, Derivative::Velocity] {
            for dof in Dof::ALL {
                let column = Column {
                    name: csv::channel_name(dof, derivative),
                    values: run.response.series(dof, derivative).to_vec(),
                };
                columns.push(column.of_run(name));
            }
        }
    }
    write_csv_file(dir, &format!("{key}_time.csv"), &columns)?;

    let mut columns = vec![csv::time_column(&first.response.t_s)];
    for (run, name) in runs.iter().zip(&run_names) {
        let running = run.comfort.running_av_mps2.clone();
        columns.push(Column::new("a_v", "m/s²", running).of_run(name));
    }
    write_csv_file(dir, &format!("{key}_av.csv"), &columns)?;

    let mut columns = [
        Column::new("value", "", Vec::new()),
        Column::new("f", "Hz", Vec::new()),
        Column::new("zc_amplitude", "m", Vec::new()),
        Column::new("theta_amplitude", "rad", Vec::new()),
    ];
    for (run, value) in runs.iter().zip(&result.study.values) {
        let [bounce, pitch] = &run.spectra;
        for (k, f) in bounce.f_hz.iter().enumerate() {
            let row = [
                *value,
                *f,
                bounce.amplitude[k],
                pitch.amplitude.get(k).copied().unwrap_or(0.0),
            ];
            for (column, cell) in columns.iter_mut().zip(row) {
                column.values.push(cell);
            }
        }
    }
    write_csv_file(dir, &format!("{key}_spectra.csv"), &columns)?;

    let mut columns = vec![
        Column::new("value", "", Vec::new()),
        Column::new("f", "Hz", Vec::new()),
    ];
    columns.extend(frf::FrfEntry::ALL.iter().map(|&entry| Column {
        name: csv::frf_name(entry),
        values: Vec::new(),
    }));
    for (run, value) in runs.iter().zip(&result.study.values) {
        for (f, h) in run.frf.f_hz.iter().zip(&run.frf.h) {
            let row = [*value, *f].into_iter().chain(h.iter().map(|v| v.norm()));
            for (column, cell) in columns.iter_mut().zip(row) {
                column.values.push(cell);
            }
        }
    }
    write_csv_file(dir, &format!("{key}_frf.csv"), &columns)?;

    let rows: Vec<String> = result
        .metrics
        .iter()
        .map(|m| {
            format!(
                "{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}",
                m.value,
                m.excitation_hz,
                m.max_av_mps2,
                m.steady_av_mps2,
                m.steady_amplitude[0],
                m.steady_amplitude[1],
                m.steady_amplitude[2],
                m.steady_amplitude[3],
                m.transient_peak[0],
                m.transient_peak[1],
                m.transient_peak[2],
                m.transient_peak[3],
                m.settling_s[0],
                m.settling_s[1],
                m.settling_s[2],
                m.settling_s[3],
                result.rear_input.key()
            )
        })
        .collect();
    write_text_csv_file(
        dir,
        &format!("{key}_maxima.csv"),
        "value,excitation_hz,max_av_mps2,steady_av_mps2,zc_steady_m,theta_steady_rad,z1_steady_m,z2_steady_m,\
         zc_transient_peak_m,theta_transient_peak_rad,z1_transient_peak_m,z2_transient_peak_m,\
         zc_settling_s,theta_settling_s,z1_settling_s,z2_settling_s,rear_input",
        &rows,
    )?;
    Ok(())
}

/// `reproduce`: the claims table of REPRODUCTION.md.
pub fn reproduce_markdown(out: &mut dyn Write) -> Result<(), CliError> {
    let paper = reproduction::StudySet::compute(RearInput::PaperPhaseLead)?;
    let delayed = reproduction::StudySet::compute(RearInput::Delayed)?;
    let (paper_checks, delayed_checks) = (
        reproduction::check_claims(&paper),
        reproduction::check_claims(&delayed),
    );
    write!(
        out,
        "{}",
        reproduction::report(&paper_checks, &delayed_checks)
    )?;
    Ok(())
}
