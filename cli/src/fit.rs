//! `fit`: element models fitted to measured data, and the fitted Kelvin element as the car's
//! model flags.

use crate::commands::FitArgs;
use crate::error::CliError;
use crate::output::write_json;
use fracride::analysis::fit::car::{fit_for_car, CarElements, CarPosition};
use fracride::analysis::fit::data::{parse_measurement, pool, Measurement};
use fracride::analysis::fit::{best_by_aic, fit_models, Model, ModelFit, StiffnessPoint};
use serde_json::{json, Map, Value};
use std::io::Write;

/// `fit`: JSON of the data, each model's fit and the best by AIC; with `--as`, the car's
/// values too, and with `--flags` only those as model flags.
pub fn fit_json(args: &FitArgs, out: &mut dyn Write) -> Result<(), CliError> {
    let files = &args.data;
    let models = match args.model.as_deref() {
        None | Some("all") => Model::ALL.to_vec(),
        Some(key) => vec![Model::from_key(key).ok_or_else(|| {
            CliError::usage(format!(
                "--model = '{key}' is not a model (valid: kelvin, viscous, zener, all)"
            ))
        })?],
    };
    let position = match args.position.as_deref() {
        None => None,
        Some(key) => Some(CarPosition::from_key(key).ok_or_else(|| {
            let valid: Vec<&str> = CarPosition::ALL.iter().map(|p| p.key()).collect();
            CliError::usage(format!(
                "--as = '{key}' is not a position (valid: {})",
                valid.join(", ")
            ))
        })?),
    };
    let flags_only = args.flags;
    if flags_only && position.is_none() {
        return Err(CliError::usage(
            "--flags needs --as POSITION: it prints the flags that put the fit into the car",
        ));
    }
    let mut measurements = Vec::with_capacity(files.len());
    for file in files {
        let text = std::fs::read_to_string(file)
            .map_err(|error| CliError::runtime(format!("cannot read {file}: {error}")))?;
        measurements
            .push(parse_measurement(file, &text).map_err(|e| CliError::usage(e.to_string()))?);
    }
    // Both suspensions or both tires: one data set per file, front first; otherwise every
    // file is part of one data set.
    let sets: Vec<Vec<StiffnessPoint>> = match position {
        Some(position) if position.elements().len() > 1 => measurements
            .iter()
            .map(|m| pool(std::slice::from_ref(m)))
            .collect::<Result<_, _>>(),
        _ => pool(&measurements).map(|points| vec![points]),
    }
    .map_err(|e| CliError::usage(e.to_string()))?;
    let car = match position {
        None => None,
        Some(position) => {
            let slices: Vec<&[StiffnessPoint]> = sets.iter().map(Vec::as_slice).collect();
            let car = fit_for_car(position, &slices).map_err(|e| CliError::usage(e.to_string()))?;
            Some(car)
        }
    };
    if flags_only {
        let car = car.expect("--flags is refused without --as");
        if let Some(problem) = car.out_of_range().first() {
            return Err(CliError::usage(format!(
                "{problem}; the element cannot go into the car as fitted"
            )));
        }
        for note in &car.notes {
            eprintln!("note: {note}");
        }
        writeln!(out, "{}", car.flags())?;
        return Ok(());
    }
    let mut json = if sets.len() == 1 {
        set_json(&measurements, &sets[0], &models)?
    } else {
        let mut parts = Vec::new();
        for (measurement, points) in measurements.iter().zip(&sets) {
            parts.push(Value::Object(set_json(
                std::slice::from_ref(measurement),
                points,
                &models,
            )?));
        }
        let mut json = Map::new();
        json.insert("sets".into(), Value::Array(parts));
        json
    };
    if let Some(car) = &car {
        json.insert("car".into(), car_json(car));
    }
    write_json(out, &Value::Object(json))
}

/// `data`, `fits` and `best` of one data set.
fn set_json(
    measurements: &[Measurement],
    points: &[StiffnessPoint],
    models: &[Model],
) -> Result<Map<String, Value>, CliError> {
    let fits = fit_models(points, models).map_err(|e| CliError::runtime(e.to_string()))?;
    let mut json = Map::new();
    json.insert("data".into(), data_json(measurements, points));
    json.insert("fits".into(), fits.iter().map(fit_json_value).collect());
    json.insert("best".into(), json!(best_by_aic(&fits).map(Model::key)));
    Ok(json)
}

fn data_json(measurements: &[Measurement], points: &[StiffnessPoint]) -> Value {
    let notes: Vec<&String> = measurements.iter().flat_map(|m| &m.notes).collect();
    let tests: Vec<&_> = measurements.iter().flat_map(|m| &m.tests).collect();
    json!({
        "files": measurements.iter().map(|m| &m.source).collect::<Vec<_>>(),
        "kinds": measurements.iter().map(|m| m.kind).collect::<Vec<_>>(),
        "frequencies_hz": points.iter().map(|p| p.f_hz).collect::<Vec<_>>(),
        "points": points,
        "tests": tests,
        "notes": notes,
    })
}

fn fit_json_value(fit: &ModelFit) -> Value {
    let mut params = Map::new();
    let mut std_errors = Map::new();
    for (name, value, se) in fit.named_params() {
        params.insert(name.into(), json!(value));
        std_errors.insert(name.into(), json!(se));
    }
    json!({
        "model": fit.model.key(),
        "params": params,
        "std_errors": std_errors,
        "relative_rms_residual": fit.relative_rms_residual,
        "aic": fit.aic,
        "bic": fit.bic,
    })
}

fn car_json(car: &CarElements) -> Value {
    let values: Map<String, Value> = car
        .values
        .iter()
        .map(|(id, value)| (id.spec().key.to_owned(), json!(value)))
        .collect();
    let std_errors: Map<String, Value> = car
        .values
        .iter()
        .zip(&car.std_errors)
        .map(|((id, _), se)| (id.spec().key.to_owned(), json!(se)))
        .collect();
    json!({
        "position": car.position,
        "model": Model::Kelvin.key(),
        "values": values,
        "std_errors": std_errors,
        "flags": car.flags(),
        "in_range": car.out_of_range().is_empty(),
        "notes": car.notes,
    })
}
