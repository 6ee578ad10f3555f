//! `comfort`: ride comfort, unweighted (the paper's eq. 31) or by ISO 2631-1.

use crate::commands::ComfortArgs;
use crate::error::CliError;
use crate::output::write_json;
use crate::response::{full_damped_response, FullResponse};
use fracride::analysis::comfort;
use fracride::analysis::comfort::iso2631::{IsoComfort, WeightedChannel, COMFORT_SCALE};
use fracride::numerics::signal::RecordStart;
use std::io::Write;

/// `comfort`: the running a_v and overall RMS over an interval, or the ISO evaluation.
pub fn comfort_json(args: &ComfortArgs, out: &mut dyn Write) -> Result<(), CliError> {
    let (from, to) = (args.from, args.to);
    let damper = crate::equivalent::damper(&args.damper, &args.model, |_| {})?;
    let params = *damper.params();
    let from = from.unwrap_or(0.0);
    let to = to.unwrap_or(params.t_end_s);
    if !(from >= 0.0 && to > from && to <= params.t_end_s) {
        return Err(CliError::usage(format!(
            "--from = {from}, --to = {to}: need 0 ≤ from < to ≤ t-end = {} s",
            params.t_end_s
        )));
    }
    let FullResponse {
        response: result, ..
    } = full_damped_response(&damper)?;
    if args.iso {
        let iso = IsoComfort::of(&result, &params, (from, to));
        let channels: serde_json::Map<String, serde_json::Value> = WeightedChannel::ALL
            .iter()
            .zip(&iso.channels)
            .map(|(channel, evaluation)| {
                (
                    channel.key().to_owned(),
                    serde_json::json!({
                        "label": channel.label(),
                        "unit": channel.unit(),
                        "rms": evaluation.rms,
                        "mtvv": evaluation.mtvv,
                        "vdv": evaluation.vdv,
                        "peak": evaluation.peak,
                        "crest_factor": evaluation.crest_factor,
                    }),
                )
            })
            .collect();
        let scale: Vec<serde_json::Value> = COMFORT_SCALE
            .iter()
            .map(|band| serde_json::json!({"reaction": band.reaction, "from_mps2": band.from_mps2, "to_mps2": if band.to_mps2.is_finite() { serde_json::json!(band.to_mps2) } else { serde_json::Value::Null }}))
            .collect();
        let json = serde_json::json!({
            "standard": "ISO 2631-1:1997, seated, comfort (Wk vertical at the seat, Wd fore-aft, We pitch)",
            "seat_offset_m": params.seat_offset_m,
            "channels": channels,
            "total_mps2": iso.total_mps2,
            "total_with_pitch_mps2": iso.total_with_pitch_mps2,
            "verdict": iso.verdict,
            "interval_s": [iso.interval_s.0, iso.interval_s.1],
            "comfort_scale": scale,
        });
        write_json(out, &json)?;
        return Ok(());
    }
    let value = comfort::comfort(&result, &params, comfort::DEFAULT_WINDOW_S, (from, to));
    let json = serde_json::json!({
        "max_av_mps2": value.max_av_mps2,
        "max_at_s": value.max_at_s,
        "overall_rms_mps2": value.overall_rms_mps2,
        "interval_s": [value.interval_s.0, value.interval_s.1],
        "running_window_s": value.window_s,
        "running_start": match comfort::start_of_record(params.road_profile) {
            RecordStart::ZeroBefore => "zero-before",
            RecordStart::AverageSoFar => "mean-so-far",
        },
        "weighting": "none (paper eq. 31): a_v = sqrt(kx^2 (L theta'')^2 + kz^2 zc''^2)",
    });
    write_json(out, &json)?;
    Ok(())
}
