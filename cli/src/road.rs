//! `road`: the ISO 8608 random road's exact statistics and the seeded realization's.

use crate::commands::RoadArgs;
use crate::equivalent::Damper;
use crate::error::CliError;
use crate::output::write_json;
use crate::response::{full_damped_response, FullResponse};
use fracride::analysis::comfort::iso2631::IsoComfort;
use fracride::analysis::comfort::random_road::{
    approximated_statistics, random_statistics, realization_resolution_note, statistics_rows,
};
use fracride::analysis::comfort::{comfort, DEFAULT_WINDOW_S};
use fracride::model::half_car::Dof;
use fracride::model::iso8608::{self, RandomRoad};
use fracride::{Derivative, RoadProfile};
use std::io::Write;

/// `road`: the random road's exact statistics and the realization's.
pub fn road_json(args: &RoadArgs, out: &mut dyn Write) -> Result<(), CliError> {
    let damper = crate::equivalent::damper(&args.damper, &args.model, |params| {
        params.road_profile = RoadProfile::Random;
    })?;
    let params = *damper.params();
    let exact = match &damper {
        Damper::Car(params) => random_statistics(params),
        Damper::Oustaloup(car) => approximated_statistics(car),
    };
    let FullResponse { response, derived } = full_damped_response(&damper)?;
    let rms = |x: &[f64]| (x.iter().map(|v| v * v).sum::<f64>() / x.len().max(1) as f64).sqrt();
    let mut realized: Vec<f64> = Vec::new();
    for dof in Dof::ALL {
        for derivative in Derivative::ALL {
            realized.push(rms(response.series(dof, derivative)));
        }
    }
    realized.extend(response.weighted.iter().map(|x| rms(x)));
    realized.extend(derived.iter().map(|x| rms(x)));
    let whole_record = (0.0, params.t_end_s);
    realized.push(comfort(&response, &params, DEFAULT_WINDOW_S, whole_record).overall_rms_mps2);
    realized.push(IsoComfort::of(&response, &params, whole_record).total_mps2);
    let finite = |value: f64| value.is_finite().then_some(value);
    let rows: Vec<serde_json::Value> = statistics_rows(exact.as_ref().ok())
        .into_iter()
        .zip(realized)
        .map(|(row, realization)| {
            serde_json::json!({
                "output": row.key, "label": row.label, "unit": row.unit,
                "exact_rms": finite(row.rms),
                "exact_rms_error_estimate": finite(row.error_estimate),
                "realization_rms": realization,
            })
        })
        .collect();
    let road = RandomRoad::new(&params);
    // The realization's own note (its truncation) is printed where it is made.
    let mut notes: Vec<String> = realization_resolution_note(&params, &road)
        .into_iter()
        .collect();
    if let Err(unbounded) = &exact {
        notes.push(format!(
            "{unbounded}: the exact RMS values are infinite (null)"
        ));
    }
    for note in &notes {
        eprintln!("note: {note}");
    }
    notes.splice(0..0, road.truncation.iter().cloned());
    let statistics = exact.as_ref().ok();
    let (low, high) = iso8608::BAND_CYCLES_PER_M;
    let json = serde_json::json!({
        "class": params.road_class.key(),
        "gd_n0_m3": params.road_class.mean_gd_m3(),
        "gd_n0_range_m3": params.road_class.gd_range_m3(),
        "n0_cycles_per_m": iso8608::N0_CYCLES_PER_M,
        "waviness": iso8608::WAVINESS,
        "band_cycles_per_m": [low, high],
        "speed_kmh": params.speed_kmh,
        "road_rms_m": statistics.map(|stats| stats.road_rms_m),
        "unbounded": exact.as_ref().err().map(ToString::to_string),
        "quadrature_evaluations": statistics.map(|stats| stats.evaluations),
        "notes": notes,
        "seed": params.road_seed,
        "realization_window_s": params.t_end_s,
        "iso_verdict": statistics.map(|stats| fracride::analysis::comfort::iso2631::verdict(stats.iso_total_mps2)),
        "outputs": rows,
    });
    write_json(out, &json)?;
    Ok(())
}
