//! `response` and `bump`: the time response CSV and its derived outputs.

use crate::commands::{ModelOnlyArgs, ResponseArgs};
use crate::equivalent::Damper;
use crate::error::CliError;
use fracride::analysis::comfort::random_road::{approximated_realization, realization_response};
use fracride::analysis::crosscheck::time_domain;
use fracride::analysis::io::csv::{self, Column, Csv};
use fracride::analysis::response;
use fracride::analysis::response::derived::{derived_series, static_tire_load_n, Derived};
use fracride::model::half_car::{Channel, Dof};
use fracride::model::iso8608::RandomRoad;
use fracride::model::params::ValidParams;
use fracride::{Derivative, RoadProfile};
use std::io::Write;

/// The time response of any road profile with its derived outputs.
pub struct FullResponse {
    /// The four coordinates, their derivatives and the weighted accelerations.
    pub response: response::Response,
    /// Travels and dynamic tire loads, in the order of `Derived::ALL`.
    pub derived: [Vec<f64>; 4],
}

/// Solves `params` on its road: the random road by harmonic superposition, the others by the
/// inverse Laplace transform.
pub fn full_response(params: &ValidParams) -> Result<FullResponse, CliError> {
    full_damped_response(&Damper::Car(*params))
}

/// [`full_response`] of the car `--damper` chose (the Oustaloup car by the same methods, with
/// its filters in place of `s^α`, `s^β`).
pub fn full_damped_response(damper: &Damper) -> Result<FullResponse, CliError> {
    let params = damper.params();
    let response = match params.road_profile {
        RoadProfile::Random => {
            let road = RandomRoad::new(params);
            if let Some(note) = &road.truncation {
                eprintln!("note: {note}");
            }
            match damper {
                Damper::Car(params) => realization_response(params, &road),
                Damper::Oustaloup(car) => approximated_realization(car, &road),
            }
        }
        RoadProfile::Sine | RoadProfile::Bump => {
            let mut solver = response::ResponseSolver::new();
            match damper {
                Damper::Car(params) => solver.solve(params)?,
                Damper::Oustaloup(car) => solver.solve_approximated(car)?,
            }
        }
    };
    let derived = derived_series(&response, params);
    Ok(FullResponse { response, derived })
}

/// `response`: the CSV by the chosen method.
pub fn response_csv(args: &ResponseArgs, out: &mut dyn Write) -> Result<(), CliError> {
    let method = args.method.as_deref().unwrap_or("laplace");
    let damper = crate::equivalent::damper(&args.damper, &args.model, |_| {})?;
    if method == "stepper" && matches!(damper, Damper::Oustaloup(_)) {
        return Err(CliError::usage(
            "--method stepper solves the exact fractional powers; the Oustaloup car is solved \
             by --method laplace",
        ));
    }
    write_response(&damper, method, args.substeps, out)
}

/// The columns of a response CSV, and the channels unbounded at `t = 0` for the note on
/// stderr.
struct ResponseTable {
    columns: Vec<Column>,
    unbounded: Vec<String>,
}

/// The table of the inverse-Laplace response with every derived column: time, the twelve
/// channels, travels and tire loads, the weighted accelerations.
fn laplace_table(damper: &Damper) -> Result<ResponseTable, CliError> {
    let FullResponse { response, derived } = full_damped_response(damper)?;
    let unbounded = response
        .unbounded_at_zero
        .iter()
        .map(|&(dof, derivative)| Channel { dof, derivative }.key())
        .collect();
    let mut columns = vec![csv::time_column(&response.t_s)];
    columns.extend(csv::channel_columns(|dof, derivative| {
        response.series(dof, derivative)
    }));
    columns.extend(csv::derived_columns(&derived));
    columns.extend(csv::weighted_columns(&response.weighted));
    Ok(ResponseTable { columns, unbounded })
}

/// The table of the BDF2 stepper: the four coordinates and their derivatives only.
fn stepper_table(params: &ValidParams, substeps: Option<usize>) -> Result<ResponseTable, CliError> {
    let substeps = substeps.unwrap_or(4);
    if !(1..=64).contains(&substeps) {
        return Err(CliError::usage(format!(
            "--substeps = {substeps} is outside its valid range [1, 64]"
        )));
    }
    let result = time_domain::simulate_stepped(params, substeps, time_domain::Scheme::Bdf2)?;
    let mut columns = vec![csv::time_column(&result.t_s)];
    columns.extend(csv::channel_columns(|dof, derivative| {
        result.series(dof, derivative)
    }));
    Ok(ResponseTable {
        columns,
        unbounded: Vec::new(),
    })
}

/// The response CSV of the car `damper` chose by `method`.
fn write_response(
    damper: &Damper,
    method: &str,
    substeps: Option<usize>,
    out: &mut dyn Write,
) -> Result<(), CliError> {
    let table = match method {
        "laplace" => laplace_table(damper)?,
        "stepper" => stepper_table(damper.params(), substeps)?,
        other => {
            return Err(CliError::usage(format!(
                "--method = '{other}' is not a method; valid: laplace (inverse Laplace, default), stepper (BDF2 convolution quadrature)"
            )))
        }
    };
    write!(out, "{}", Csv(&table.columns))?;
    if !table.unbounded.is_empty() {
        eprintln!(
            "note: {} unbounded at t = 0+ (the paper's rear road input jumps at t = 0); the t = 0 row holds the bounded part",
            table.unbounded.join(", ")
        );
    }
    Ok(())
}

/// `bump`: the response over one bump, with its peaks on stderr.
pub fn bump_csv(args: &ModelOnlyArgs, out: &mut dyn Write) -> Result<(), CliError> {
    let mut params = args.model.unvalidated()?;
    params.road_profile = RoadProfile::Bump;
    let params = params.validate()?;
    let FullResponse { response, derived } = full_response(&params)?;
    write_response(&Damper::Car(params), "laplace", None, out)?;
    for output in Derived::ALL {
        let peak = derived[output as usize]
            .iter()
            .fold(0.0_f64, |m, v| m.max(v.abs()));
        let reference = if output.is_tire_load() {
            format!(
                " ({:.0} % of the static load {:.0} N)",
                100.0 * peak / static_tire_load_n(&params, output.wheel()),
                static_tire_load_n(&params, output.wheel())
            )
        } else {
            String::new()
        };
        eprintln!(
            "peak {}: {peak:.4e} {}{reference}",
            output.label(),
            output.unit()
        );
    }
    let bounce = response.series(Dof::Bounce, Derivative::Acceleration);
    let peak = bounce.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
    eprintln!("peak body acceleration zc'': {peak:.4e} m/s²");
    Ok(())
}
