//! The Fit panel's CSV: everything it shows.
//!
//! The table is the front (or only) data set: its measured points under the names the fit
//! reads (so that the file reads back as a stiffness table), each model's K′ and K″ at their
//! frequencies, and with two data sets the joint fit's. Comment lines (`#`, which pandas skips
//! with `comment='#'`) then hold the parameter table, the rear data set's points and curves
//! with two, and each rig test's samples with every model's force at their times.

use super::data_set::Fitted;
use super::draw::StiffnessOf;
use crate::analysis::fit::car::CarPosition;
use crate::analysis::fit::{Model, ModelFit, SharedOrderFit, StiffnessPoint};
use crate::analysis::io::csv::{Column, Csv};
use num_complex::Complex64;
use std::f64::consts::TAU;
use std::fmt::Write;

/// A column under the name given (the names here are already `quantity_unit`).
fn column(name: &str, values: Vec<f64>) -> Column {
    Column::new(name, "", values)
}

/// A data set's points and, for each `(tag, K*(ω))`, the fitted K′ and K″ at its frequencies.
fn points_table(points: &[StiffnessPoint], curves: &[(&str, StiffnessOf)]) -> String {
    let mut columns = vec![
        column("f_hz", points.iter().map(|p| p.f_hz).collect()),
        column("storage_n_per_m", points.iter().map(|p| p.storage_n_per_m).collect()),
        column("loss_n_per_m", points.iter().map(|p| p.loss_n_per_m).collect()),
    ];
    for (tag, stiffness) in curves {
        let at: Vec<Complex64> = points.iter().map(|p| stiffness(p.omega())).collect();
        columns.push(column("storage_n_per_m", at.iter().map(|k| k.re).collect()).of_run(tag));
        columns.push(column("loss_n_per_m", at.iter().map(|k| k.im).collect()).of_run(tag));
    }
    Csv(&columns).to_string()
}

/// `text` with every line commented out.
fn commented(text: &str) -> String {
    text.lines().map(|line| format!("# {line}\n")).collect()
}

/// The curves of a data set's three models and, for data set `index` of a joint fit, of its
/// joint element.
fn curves<'a>(
    fits: &'a [ModelFit],
    joint: Option<(&'a SharedOrderFit, usize)>,
) -> Vec<(&'static str, StiffnessOf<'a>)> {
    let mut curves: Vec<(&'static str, StiffnessOf<'a>)> = fits
        .iter()
        .map(|fit| {
            let curve: StiffnessOf<'a> =
                Box::new(move |omega| fit.model.stiffness(&fit.params, omega));
            (fit.model.key(), curve)
        })
        .collect();
    if let Some((joint, index)) = joint {
        let (k, h) = joint.elements[index];
        curves.push((
            "joint",
            Box::new(move |omega| Model::Kelvin.stiffness(&[k, h, joint.order], omega)),
        ));
    }
    curves
}

/// The panel's CSV (see the module documentation).
pub fn panel_csv(position: CarPosition, sets: &[Fitted], joint: Option<&SharedOrderFit>) -> String {
    let mut text = String::new();
    for (index, fitted) in sets.iter().enumerate() {
        let curves = curves(&fitted.fits, joint.map(|joint| (joint, index)));
        let table = points_table(&fitted.measurement.points, &curves);
        if index == 0 {
            text.push_str(&table);
        } else {
            text.push_str(&format!("# the rear data set, {}:\n", fitted.measurement.source));
            text.push_str(&commented(&table));
        }
    }
    text.push_str("# data_set,model,parameter,value,std_error,relative_rms_residual,aic,bic,chosen\n");
    for fitted in sets {
        for fit in &fitted.fits {
            // The car takes the Kelvin element of a single data set.
            let chosen = u8::from(fitted.best == Some(fit.model));
            for (name, value, se) in fit.named_params() {
                let _ = writeln!(
                    text,
                    "# {},{},{name},{value},{se},{},{},{},{chosen}",
                    fitted.measurement.source,
                    fit.model.key(),
                    fit.relative_rms_residual,
                    fit.aic,
                    fit.bic
                );
            }
        }
    }
    if let Some(joint) = joint {
        let mut rows: Vec<(&str, f64, f64)> = Vec::new();
        for (&(k_id, h_id), (&(k, h), &(se_k, se_h))) in position
            .elements()
            .iter()
            .zip(joint.elements.iter().zip(&joint.element_std_errors))
        {
            rows.push((k_id.spec().key, k, se_k));
            rows.push((h_id.spec().key, h, se_h));
        }
        rows.push((position.order().spec().key, joint.order, joint.order_std_error));
        for (name, value, se) in rows {
            let _ = writeln!(
                text,
                "# {},kelvin-shared-order,{name},{value},{se},{},{},{},1",
                position.key(),
                joint.relative_rms_residual,
                joint.aic,
                joint.bic
            );
        }
    }
    for fitted in sets {
        text.push_str(&loops(fitted));
    }
    text
}

/// A rig record's samples (the periods used, as drawn), with every model's steady force at
/// their times, as comment lines; nothing for a table.
fn loops(fitted: &Fitted) -> String {
    let tests = &fitted.measurement.tests;
    if tests.is_empty() {
        return String::new();
    }
    let mut columns = vec![
        column("test", Vec::new()),
        column("t_s", Vec::new()),
        column("x_m", Vec::new()),
        column("f_n", Vec::new()),
    ];
    columns.extend(fitted.fits.iter().map(|fit| column("f_n", Vec::new()).of_run(fit.model.key())));
    for (number, test) in tests.iter().enumerate() {
        let samples = &test.samples;
        let omega = TAU * test.point.f_hz;
        columns[0].values.extend(std::iter::repeat_n((number + 1) as f64, samples.t_s.len()));
        columns[1].values.extend(&samples.t_s);
        columns[2].values.extend(&samples.x_m);
        columns[3].values.extend(&samples.f_n);
        for (column, fit) in columns[4..].iter_mut().zip(&fitted.fits) {
            let stiffness = fit.model.stiffness(&fit.params, omega);
            column.values.extend(samples.t_s.iter().map(|&t| samples.force_at(stiffness, omega, t)));
        }
    }
    format!(
        "# the rig tests of {}, numbered in their order in the file:\n{}",
        fitted.measurement.source,
        commented(&Csv(&columns).to_string())
    )
}
