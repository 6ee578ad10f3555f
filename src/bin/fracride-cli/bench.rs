//! `bench`: how long a full recompute takes; `digest`: a fingerprint of its result.

use crate::error::CliError;
use crate::flags::Flags;
use crate::output::write_json;
use fracride::analysis::recompute::Analyzer;
use std::io::Write;

/// `bench`: the median wall time of `--runs` full recomputes and of their parts.
pub fn bench_json(flags: &mut Flags, out: &mut dyn Write) -> Result<(), CliError> {
    let runs = flags.take_count("runs", "[1, 10000]")?.unwrap_or(50);
    if !(1..=10_000).contains(&runs) {
        return Err(CliError::usage(format!(
            "--runs = {runs} is outside its valid range [1, 10000]"
        )));
    }
    let params = flags.take_params()?;
    let mut analyzer = Analyzer::new();
    let mut total = Vec::with_capacity(runs);
    let mut parts: [Vec<f64>; 4] = Default::default();
    for _ in 0..runs {
        let start = std::time::Instant::now();
        let analysis = analyzer.analyze(&params)?;
        total.push(start.elapsed().as_secs_f64() * 1e3);
        let t = analysis.timings;
        for (part, value) in
            parts
                .iter_mut()
                .zip([t.response_ms, t.spectra_ms, t.frf_ms, t.comfort_ms])
        {
            part.push(value);
        }
    }
    let median = |values: &mut Vec<f64>| {
        values.sort_by(f64::total_cmp);
        values[values.len() / 2]
    };
    let json = serde_json::json!({
        "recompute_median_ms": median(&mut total),
        "runs": runs,
        "parts_median_ms": {
            "response_nilt_12_channels": median(&mut parts[0]),
            "spectra_zc_theta": median(&mut parts[1]),
            "frf_2000_points_peaks_roots": median(&mut parts[2]),
            "comfort_running_av": median(&mut parts[3]),
        },
        "samples": params.sample_count(),
    });
    write_json(out, &json)?;
    Ok(())
}

/// `digest`: the fingerprint of a full recompute (see `Analysis::digest`), as JSON.
pub fn digest_json(flags: &mut Flags, out: &mut dyn Write) -> Result<(), CliError> {
    let params = flags.take_params()?;
    let analysis = Analyzer::new().analyze(&params)?;
    write_json(out, &serde_json::json!(analysis.digest()))
}
