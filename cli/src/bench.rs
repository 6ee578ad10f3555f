//! `bench`: how long a full recompute, the maps and the fits take; `digest`: a fingerprint of
//! a recompute's result.

use crate::commands::{BenchArgs, ModelOnlyArgs};
use crate::error::CliError;
use crate::output::write_json;
use fracride::analysis::explore::{Axis, MapSpec, Metric};
use fracride::analysis::fit::data::parse_measurement;
use fracride::analysis::fit::examples::{Format, Recipe};
use fracride::analysis::fit::{fit_models, Model};
use fracride::analysis::recompute::{Analyzer, ALPHA_SWEEP_RUNS};
use fracride::{Params, RoadClass, RoadProfile};
use std::io::Write;

/// `bench`: the median wall time of `--runs` full recomputes and of their parts, of as many
/// through the runs of an α sweep, and of three maps.
pub fn bench_json(args: &BenchArgs, out: &mut dyn Write) -> Result<(), CliError> {
    let runs = args.runs.unwrap_or(50);
    if !(1..=10_000).contains(&runs) {
        return Err(CliError::usage(format!(
            "--runs = {runs} is outside its valid range [1, 10000]"
        )));
    }
    let params = args.model.validated()?;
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
    // The app's α sweep while another slider moves: the current run and the four curves in
    // turn, each recompute with other orders than the one before.
    let mut sweep = Vec::with_capacity(runs);
    for run in 0..runs {
        let alpha = ALPHA_SWEEP_RUNS[run % ALPHA_SWEEP_RUNS.len()];
        let swept = Params { alpha, ..*params };
        let start = std::time::Instant::now();
        analyzer.analyze(&swept)?;
        sweep.push(start.elapsed().as_secs_f64() * 1e3);
    }
    let median = |values: &mut Vec<f64>| {
        values.sort_by(f64::total_cmp);
        values[values.len() / 2]
    };
    let (steady, random) = (default_steady_map()?, default_random_map()?);
    let light = lightly_damped_random_map()?;
    let (mut steady_map, mut random_map) = (Vec::new(), Vec::new());
    let mut light_map = Vec::new();
    for _ in 0..runs.min(20) {
        steady_map.push(time_map(&steady)?);
    }
    // The two random-road maps alternately, so that a drift of the machine's speed falls on
    // both alike.
    for _ in 0..runs.min(5) {
        random_map.push(time_map(&random)?);
        light_map.push(time_map(&light)?);
    }
    // The Payload view's sweep: 17 payloads, three models each.
    let mut load = Vec::with_capacity(runs);
    let payloads: Vec<f64> = (0..17).map(|k| 25.0 * k as f64).collect();
    let in_range = params.in_range();
    for _ in 0..runs {
        let start = std::time::Instant::now();
        fracride::analysis::damping::load::load_sweep(&in_range, &payloads)?;
        load.push(start.elapsed().as_secs_f64() * 1e3);
    }
    let (mut fit_table, mut fit_rig) = (Vec::new(), Vec::new());
    let (table, rig) = (FIT_TABLE_50.generate(), FIT_RIG_10000_ROWS.generate());
    for _ in 0..runs.min(20) {
        fit_table.push(time_fit(FIT_TABLE_50.name, &table)?);
        fit_rig.push(time_fit(FIT_RIG_10000_ROWS.name, &rig)?);
    }
    let json = serde_json::json!({
        "load_sweep_17_median_ms": median(&mut load),
        "recompute_median_ms": median(&mut total),
        "recompute_alpha_sweep_median_ms": median(&mut sweep),
        "map_steady_128x128_median_ms": median(&mut steady_map),
        "map_random_32x32_median_ms": median(&mut random_map),
        "map_random_light_32x32_median_ms": median(&mut light_map),
        "fit_three_models_50_median_ms": median(&mut fit_table),
        "fit_rig_10000_rows_median_ms": median(&mut fit_rig),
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

/// A fractional damper's table of 50 frequencies, 0.1–100 Hz, 1 % noise.
const FIT_TABLE_50: Recipe = Recipe {
    name: "bench-table.csv",
    model: Model::Kelvin,
    params: &[21000.0, 3500.0, 0.6],
    band_hz: (0.1, 100.0),
    frequencies: 50,
    noise: 0.01,
    seed: 1,
    format: Format::StorageLoss,
};

/// A rig record of 10 010 rows: 10 harmonic tests, 0.5–20 Hz, of 10 periods of 100 samples.
/// The same element, noise and seed as the table.
const FIT_RIG_10000_ROWS: Recipe = Recipe {
    name: "bench-rig.csv",
    band_hz: (0.5, 20.0),
    frequencies: 10,
    format: Format::RigRecords {
        periods: 10,
        samples_per_period: 100,
        amplitude_m: 0.005,
    },
    ..FIT_TABLE_50
};

/// The wall time of reading `text` and fitting the three models to it, ms.
fn time_fit(name: &str, text: &str) -> Result<f64, CliError> {
    let start = std::time::Instant::now();
    let measurement =
        parse_measurement(name, text).map_err(|error| CliError::runtime(error.to_string()))?;
    let fits = fit_models(&measurement.points, &Model::ALL)
        .map_err(|error| CliError::runtime(error.to_string()))?;
    let elapsed = start.elapsed().as_secs_f64() * 1e3;
    if fits
        .iter()
        .any(|fit| !fit.relative_rms_residual.is_finite())
    {
        return Err(CliError::runtime("a fit of the benchmark is not finite"));
    }
    Ok(elapsed)
}

/// The default map: `zc-amplitude` over speed 20–150 km/h × wavelength 0.5–20 m, 128×128.
fn default_steady_map() -> Result<MapSpec, CliError> {
    Ok(MapSpec::new(
        Axis::parse("speed-kmh:20:150:128", false)?,
        Axis::parse("wavelength:0.5:20:128", false)?,
        Metric::ZcAmplitude,
        Params::default().check_ranges()?,
    )?)
}

/// `awz-rms` over the axes `x` × `y` on a class C road.
fn class_c_awz_map(x: &str, y: &str) -> Result<MapSpec, CliError> {
    let base = Params {
        road_profile: RoadProfile::Random,
        road_class: RoadClass::C,
        ..Params::default()
    };
    Ok(MapSpec::new(
        Axis::parse(x, false)?,
        Axis::parse(y, false)?,
        Metric::AwzRms,
        base.check_ranges()?,
    )?)
}

/// `awz-rms` over α 0.1–1 × h2 500–20000 N·s^α/m on a class C road, 32×32.
fn default_random_map() -> Result<MapSpec, CliError> {
    class_c_awz_map("alpha:0.1:1:32", "h2:500:20000:32")
}

/// `awz-rms` over α 0.05–1 × h2 = h4 100–2000 N·s^α/m on a class C road, 32×32: its corner
/// of low order and light damping holds modes of ζ down to about 1e−4, which the
/// quadrature resolves with panels of their width.
fn lightly_damped_random_map() -> Result<MapSpec, CliError> {
    class_c_awz_map("alpha:0.05:1:32", "h2=h4:100:2000:32")
}

/// The wall time of one whole map on this thread, ms (every pixel must have a value).
fn time_map(map: &MapSpec) -> Result<f64, CliError> {
    let start = std::time::Instant::now();
    let mut sum = 0.0;
    for ix in 0..map.x.count {
        for value in map.column(ix, 0..map.y.count) {
            sum += value.map_err(|error| CliError::runtime(error.to_string()))?;
        }
    }
    let elapsed = start.elapsed().as_secs_f64() * 1e3;
    // The sum is used, so the optimiser cannot drop the work.
    if !sum.is_finite() {
        return Err(CliError::runtime("a map of the benchmark is not finite"));
    }
    Ok(elapsed)
}

/// `digest`: the fingerprint of a full recompute (see `Analysis::digest`), as JSON.
pub fn digest_json(args: &ModelOnlyArgs, out: &mut dyn Write) -> Result<(), CliError> {
    let params = args.model.validated()?;
    let analysis = Analyzer::new().analyze(&params)?;
    write_json(out, &serde_json::json!(analysis.digest()))
}
