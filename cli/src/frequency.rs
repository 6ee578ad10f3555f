//! `frf` and `modes`: the frequency response and the complex natural frequencies.

use crate::commands::{FrfArgs, ModesArgs};
use crate::equivalent::Damper;
use crate::error::CliError;
use crate::output::write_json;
use fracride::analysis::explore::Axis;
use fracride::analysis::frequency::{frf, modes};
use fracride::analysis::io::csv::{self, Column, Csv};
use fracride::analysis::response::derived::Derived;
use fracride::model::half_car::{Dof, HalfCar};
use fracride::ParamId;
use std::io::Write;

/// `frf`: |H| of the eight FRF entries (and the derived outputs) on a log grid.
pub fn frf_csv(args: &FrfArgs, out: &mut dyn Write) -> Result<(), CliError> {
    let f_min = args.f_min.unwrap_or(frf::DEFAULT_F_MIN_HZ);
    let f_max = args.f_max.unwrap_or(frf::DEFAULT_F_MAX_HZ);
    let points = args.points.unwrap_or(frf::DEFAULT_POINTS);
    let (with_outputs, with_element_errors) = (args.outputs, args.element_errors);
    let damper = crate::equivalent::damper(&args.damper, &args.model, |_| {})?;
    let grid = frf::log_grid(f_min, f_max, points)?;
    let mut element_errors = Vec::new();
    let (params, result) = match damper {
        Damper::Car(_) if with_element_errors => {
            return Err(CliError::usage(
                "--element-errors needs --damper oustaloup:N (the errors of its filters)",
            ))
        }
        Damper::Car(params) => (params, frf::frf_with_peaks(&params, &grid).0),
        Damper::Oustaloup(car) => {
            if with_outputs {
                return Err(CliError::usage(
                    "--outputs is not available with --damper oustaloup:N (the tire loads would \
                     mix the exact and the approximated s^β)",
                ));
            }
            if with_element_errors {
                element_errors = grid.iter().map(|&f| car.element_errors(f)).collect();
            }
            let h = grid.iter().map(|&f| car.frf_at(f)).collect();
            (*car.params(), frf::Frf { f_hz: grid, h })
        }
    };
    let mut columns = vec![Column::new("f", "Hz", result.f_hz.clone())];
    for (index, &entry) in frf::FrfEntry::ALL.iter().enumerate() {
        columns.push(Column {
            name: csv::frf_name(entry),
            values: result.amplitude(index),
        });
    }
    if with_outputs {
        let derived: Vec<_> = result
            .f_hz
            .iter()
            .zip(&result.h)
            .map(|(&f, row)| fracride::analysis::frequency::harmonic::derived_frf(&params, f, row))
            .collect();
        // `derived_frf` gives each output per unit front road height, then per unit rear.
        for (index, output) in Derived::ALL.iter().enumerate() {
            for (wheel, input) in ["z01", "z02"].into_iter().enumerate() {
                let unit = format!("{}/m", output.unit());
                let values = derived.iter().map(|h| h[2 * index + wheel].norm());
                columns.push(Column::new(
                    &format!("h_{}_{input}", output.key()),
                    &unit,
                    values.collect(),
                ));
            }
        }
    }
    // The elements in `RationalCar::element_errors` order.
    for (index, element) in [
        "front-suspension",
        "rear-suspension",
        "front-tire",
        "rear-tire",
    ]
    .into_iter()
    .enumerate()
    .filter(|_| !element_errors.is_empty())
    {
        columns.push(Column::new(
            &format!("error_{element}"),
            "",
            element_errors.iter().map(|errors| errors[index]).collect(),
        ));
    }
    write!(out, "{}", Csv(&columns))?;
    Ok(())
}

/// `modes`: FRF peaks and the complex natural frequencies, or their locus over one order.
pub fn modes_json(args: &ModesArgs, out: &mut dyn Write) -> Result<(), CliError> {
    let ModesArgs {
        shapes,
        ref locus,
        from,
        to,
        steps,
        ref model,
    } = *args;
    let params = model.validated()?;
    let mode_json = |mode: &modes::Mode| {
        let mut value = serde_json::json!({
            "mode": modes::mode_name(mode.dominant),
            "s": mode.s,
            "f_d_hz": mode.f_d_hz,
            "f_n_hz": mode.f_n_hz,
            "zeta": mode.zeta,
        });
        if shapes {
            let shape: serde_json::Map<String, serde_json::Value> = Dof::ALL
                .iter()
                .zip(mode.shape)
                .map(|(dof, [re, im])| {
                    (
                        dof.key().to_owned(),
                        serde_json::json!({
                            "magnitude": re.hypot(im),
                            "phase_deg": im.atan2(re).to_degrees(),
                        }),
                    )
                })
                .collect();
            value["shape"] = serde_json::Value::Object(shape);
        }
        value
    };
    if let Some(key) = locus {
        let keys = key
            .split('=')
            .map(|name| {
                ParamId::from_key(name.trim()).ok_or_else(|| {
                    CliError::usage(format!(
                        "--locus = '{key}': '{name}' is not a parameter; valid: any model key \
                         (alpha, beta, payload, m, k2=k4, h2=h4, …)"
                    ))
                })
            })
            .collect::<Result<Vec<ParamId>, CliError>>()?;
        let is_order = matches!(keys[0], ParamId::Alpha | ParamId::Beta);
        let (default_from, default_to) = if is_order {
            (0.1, 1.0)
        } else {
            keys[0].spec().slider
        };
        let (from, to, steps) = (
            from.unwrap_or(default_from),
            to.unwrap_or(default_to),
            steps.unwrap_or(19),
        );
        if !(2..=1000).contains(&steps) {
            return Err(CliError::usage(format!(
                "--steps = {steps} is outside its valid range [2, 1000]"
            )));
        }
        let axis = Axis::new(keys, from, to, steps, false).map_err(|error| {
            CliError::usage(format!("--locus {key} --from {from} --to {to}: {error}"))
        })?;
        let values: Vec<f64> = (0..axis.count).map(|i| axis.value(i)).collect();
        let name = axis.name();
        let points: Vec<serde_json::Value> = modes::root_locus(&params, &axis.keys, &values)?
            .iter()
            .map(|point| {
                serde_json::json!({ name.as_str(): point.value, "roots": point.modes.iter().map(mode_json).collect::<Vec<_>>() })
            })
            .collect();
        write_json(out, &serde_json::json!({ "locus": points }))?;
        return Ok(());
    }
    let grid = frf::log_grid(
        frf::DEFAULT_F_MIN_HZ,
        frf::DEFAULT_F_MAX_HZ,
        frf::DEFAULT_POINTS,
    )?;
    let result = frf::frf(&params, &grid);
    let car = HalfCar::new(&params);
    let mut peaks = serde_json::Map::new();
    let mut seeds = Vec::new();
    for (entry, name) in frf::FrfEntry::ALL.iter().enumerate() {
        let entry_peaks = result.peaks(&car, entry);
        seeds.extend(entry_peaks.iter().map(|p| p.f_hz));
        peaks.insert(name.key(), serde_json::to_value(entry_peaks)?);
    }
    let roots = modes::natural_frequencies(&params, &seeds);
    let roots: Vec<serde_json::Value> = roots.iter().map(mode_json).collect();
    let json = serde_json::json!({
        "excitation_hz": params.excitation_hz(),
        "frf_peaks": peaks,
        "roots": roots,
    });
    write_json(out, &json)?;
    Ok(())
}
