//! `fracride-cli`: the scriptable face of the solver. See `fracride-cli --help`.
//!
//! Every model flag comes from the parameter table (`fracride::model::params::PARAMS`), so the
//! CLI, the app and the URL state accept the same names and ranges. Bad input exits with
//! status 2 and one line on stderr naming the parameter, its value and the valid range.

use fracride::analysis::iso2631::{IsoComfort, WeightedChannel, COMFORT_SCALE};
use fracride::analysis::outputs::{derived_series, static_tire_load_n, Derived};
use fracride::analysis::random_road::{realization_response, statistics_rows};
use fracride::analysis::recompute::Analyzer;
use fracride::analysis::{
    benchmark, comfort, frf, hysteresis, modes, reproduction, response, studies, time_domain,
};
use fracride::model::half_car::{Dof, HalfCar};
use fracride::model::iso8608::{self, RandomRoad};
use fracride::model::params::{CHOICES, PARAMS};
use fracride::{Derivative, ParamId, Params, RearInput, RoadProfile};
use std::collections::BTreeMap;
use std::io::Write;
use std::process::ExitCode;

const USAGE: &str = "\
fracride-cli: the fractional half car (Su, Xie & Li 2025) by inverse Laplace transform

USAGE: fracride-cli COMMAND [FLAGS]

COMMANDS
  response    CSV t,zc,theta,z1,z2 and their velocities (_v) and accelerations (_a), then the
              suspension travels (travel1,2, m), dynamic tire loads (tire_load1,2, N) and the
              ISO 2631 weighted accelerations (awz, awx, awry), SI units; any --road
              [--method laplace|stepper] [--substeps N]: stepper is the independent BDF2
              convolution-quadrature solution with N internal steps per sample (default 4)
  bump        the response CSV over one cosine bump (--bump-height M, negative: pothole;
              --bump-length M); peaks of tire load and travel on stderr
  road        JSON: exact RMS of every output on an ISO 8608 random road, and the RMS of the
              seeded realization over the window                  [--class A..H] [--seed N]
  frf         CSV f_hz and |H| of the eight FRF entries            [--f-min HZ --f-max HZ --points N]
              [--outputs]: also travel1,2 (m/m) and tire_load1,2 (N/m) per unit input at z01, z02
  modes       JSON: excitation frequency, FRF peaks, complex natural frequencies
              [--shapes]: each mode's shape (|phi|, phase in degrees per DOF)
              [--locus alpha|beta --from X --to X --steps N]: the roots as the order varies
  validate    CSV of the 3-DOF benchmark, numerical and exact      [--t-end S --dt S] (50 s, 0.01 s)
  comfort     JSON: maximum running a_v, overall RMS, interval     [--from S --to S]
              [--iso]: ISO 2631-1 instead: weighted RMS, MTVV, VDV, crest factor per axis,
              the overall total and the comfort scale's verdict
  hysteresis  CSV y,force of one steady FK loop, energy on stderr  --k --c --order --freq-hz --amplitude [--json]
  bench       JSON: median wall time of a full default recompute  [--runs N]
  study NAME  CSV files of one of the paper's studies into --out DIR [--rear-input paper|delayed]
              (time responses, a_v, spectra, FRF, maxima); `study --list` names them
  reproduce   Markdown table: each of the paper's claims against this model (REPRODUCTION.md)

MODEL FLAGS (all optional; defaults: the paper's Table 1)
";

/// A user error: printed as one line, exit status 2.
struct UsageError(String);

impl<E: std::fmt::Display> From<E> for UsageError {
    fn from(error: E) -> Self {
        Self(error.to_string())
    }
}

/// `--name value` / `--name=value` pairs after the command.
struct Flags {
    values: BTreeMap<String, String>,
    switches: Vec<String>,
}

impl Flags {
    fn parse(args: &[String], switch_names: &[&str]) -> Result<Self, UsageError> {
        let mut values = BTreeMap::new();
        let mut switches = Vec::new();
        let mut iter = args.iter();
        while let Some(arg) = iter.next() {
            let Some(name) = arg.strip_prefix("--") else {
                return Err(UsageError(format!(
                    "unexpected argument '{arg}'; flags start with --"
                )));
            };
            if switch_names.contains(&name) {
                switches.push(name.to_owned());
                continue;
            }
            let (name, value) = match name.split_once('=') {
                Some((name, value)) => (name.to_owned(), value.to_owned()),
                None => {
                    let value = iter
                        .next()
                        .ok_or_else(|| UsageError(format!("--{name} needs a value")))?;
                    (name.to_owned(), value.clone())
                }
            };
            if values.insert(name.clone(), value).is_some() {
                return Err(UsageError(format!("--{name} is given twice")));
            }
        }
        Ok(Self { values, switches })
    }

    /// Takes a numeric flag, naming the flag and its range on a parse error.
    fn take_number(&mut self, name: &str, range: &str) -> Result<Option<f64>, UsageError> {
        match self.values.remove(name) {
            None => Ok(None),
            Some(text) => text.trim().parse::<f64>().map(Some).map_err(|_| {
                UsageError(format!(
                    "--{name} = '{text}' is not a number; valid range {range}"
                ))
            }),
        }
    }

    fn take_count(&mut self, name: &str, range: &str) -> Result<Option<usize>, UsageError> {
        match self.values.remove(name) {
            None => Ok(None),
            Some(text) => text.trim().parse::<usize>().map(Some).map_err(|_| {
                UsageError(format!(
                    "--{name} = '{text}' is not a whole number; valid range {range}"
                ))
            }),
        }
    }

    /// Refuses flags the command does not know, before anything is computed.
    fn check_known(&self, model_flags: bool, extra: &[&str]) -> Result<(), UsageError> {
        let known = |name: &str| {
            extra.contains(&name)
                || (model_flags
                    && (CHOICES.iter().any(|spec| spec.key == name)
                        || PARAMS.iter().any(|spec| spec.key == name)))
        };
        match self.values.keys().find(|name| !known(name)) {
            Some(name) => Err(UsageError(format!("unknown flag --{name} (see --help)"))),
            None => Ok(()),
        }
    }
}

/// Reads the model flags (every row of the parameter table and of the choices) and
/// validates.
fn take_params(flags: &mut Flags) -> Result<Params, UsageError> {
    let params = take_unvalidated_params(flags)?;
    params.validate()?;
    Ok(params)
}

fn take_unvalidated_params(flags: &mut Flags) -> Result<Params, UsageError> {
    let mut params = Params::default();
    for spec in PARAMS {
        if let Some(value) =
            flags.take_number(spec.key, &format!("{} {}", spec.valid, spec.unit))?
        {
            params.set(spec.id, value);
        }
    }
    for spec in CHOICES {
        if let Some(name) = flags.values.remove(spec.key) {
            if !params.set_choice(spec.id, &name) {
                let valid: Vec<&str> = spec.id.options().iter().map(|(key, _)| *key).collect();
                return Err(UsageError(format!(
                    "--{} = '{name}' is not a valid {} (valid: {})",
                    spec.key,
                    spec.label,
                    valid.join(", ")
                )));
            }
        }
    }
    Ok(params)
}

/// The time response of any road profile with its derived outputs.
struct FullResponse {
    response: response::Response,
    derived: [Vec<f64>; 4],
}

fn full_response(params: &Params) -> Result<FullResponse, UsageError> {
    let response = match params.road_profile {
        RoadProfile::Random => {
            let road = RandomRoad::new(params);
            if let Some(note) = &road.truncation {
                eprintln!("note: {note}");
            }
            realization_response(params, &road)?
        }
        RoadProfile::Sine | RoadProfile::Bump => response::simulate(params)?,
    };
    let derived = derived_series(&response, params);
    Ok(FullResponse { response, derived })
}

fn response_csv(flags: &mut Flags, out: &mut dyn Write) -> Result<(), UsageError> {
    let method = flags
        .values
        .remove("method")
        .unwrap_or_else(|| "laplace".to_owned());
    let substeps = flags.take_count("substeps", "[1, 64]")?;
    let params = take_params(flags)?;
    write_response(&params, &method, substeps, out)
}

/// The columns of a response CSV.
struct ResponseTable {
    t_s: Vec<f64>,
    values: [[Vec<f64>; 3]; 4],
    /// Further named columns (derived outputs, weighted accelerations).
    extra: Vec<(String, Vec<f64>)>,
    /// Channels unbounded at t = 0, for the note on stderr.
    unbounded: Vec<String>,
}

/// The response CSV of `params` by `method`; the stepper gives the four coordinates only.
fn write_response(
    params: &Params,
    method: &str,
    substeps: Option<usize>,
    out: &mut dyn Write,
) -> Result<(), UsageError> {
    let ResponseTable {
        t_s,
        values,
        extra,
        unbounded,
    } = match method {
            "laplace" => {
                let FullResponse { response, derived } = full_response(params)?;
                let unbounded = response
                    .unbounded_at_zero
                    .iter()
                    .map(|(dof, d)| format!("{}{}", dof.key(), d.suffix()))
                    .collect();
                let extra = Derived::ALL
                    .iter()
                    .map(|output| output.key().to_owned())
                    .zip(derived)
                    .chain(
                        WeightedChannel::ALL
                            .iter()
                            .map(|channel| channel.key().to_owned())
                            .zip(response.weighted),
                    )
                    .collect();
                ResponseTable {
                    t_s: response.t_s,
                    values: response.values,
                    extra,
                    unbounded,
                }
            }
            "stepper" => {
                let substeps = substeps.unwrap_or(4);
                if !(1..=64).contains(&substeps) {
                    return Err(UsageError(format!(
                        "--substeps = {substeps} is outside its valid range [1, 64]"
                    )));
                }
                let result =
                    time_domain::simulate_stepped(params, substeps, time_domain::Scheme::Bdf2)?;
                ResponseTable {
                    t_s: result.t_s,
                    values: result.values,
                    extra: Vec::new(),
                    unbounded: Vec::new(),
                }
            }
            other => {
                return Err(UsageError(format!(
                    "--method = '{other}' is not a method; valid: laplace (inverse Laplace, default), stepper (BDF2 convolution quadrature)"
                )))
            }
        };
    let mut header = vec!["t".to_owned()];
    for derivative in Derivative::ALL {
        for dof in Dof::ALL {
            header.push(format!("{}{}", dof.key(), derivative.suffix()));
        }
    }
    header.extend(extra.iter().map(|(name, _)| name.clone()));
    writeln!(out, "{}", header.join(","))?;
    for (k, t) in t_s.iter().enumerate() {
        let mut row = vec![t.to_string()];
        for derivative in Derivative::ALL {
            for dof in Dof::ALL {
                row.push(values[dof as usize][derivative as usize][k].to_string());
            }
        }
        row.extend(extra.iter().map(|(_, series)| series[k].to_string()));
        writeln!(out, "{}", row.join(","))?;
    }
    if !unbounded.is_empty() {
        eprintln!(
            "note: {} unbounded at t = 0+ (the paper's rear road input jumps at t = 0); the t = 0 row holds the bounded part",
            unbounded.join(", ")
        );
    }
    Ok(())
}

/// `bump`: the response over one bump, with its peaks on stderr.
fn bump_csv(flags: &mut Flags, out: &mut dyn Write) -> Result<(), UsageError> {
    let mut params = take_unvalidated_params(flags)?;
    params.road_profile = RoadProfile::Bump;
    params.validate()?;
    let FullResponse { response, derived } = full_response(&params)?;
    write_response(&params, "laplace", None, out)?;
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

/// `road`: the random road's exact statistics and the realization's.
fn road_json(flags: &mut Flags, out: &mut dyn Write) -> Result<(), UsageError> {
    if let Some(class) = flags.values.remove("class") {
        flags.values.insert("road-class".to_owned(), class);
    }
    let mut params = take_unvalidated_params(flags)?;
    params.road_profile = RoadProfile::Random;
    params.validate()?;
    let analysis = Analyzer::new().analyze(&params)?;
    for note in &analysis.notes {
        eprintln!("note: {note}");
    }
    let exact = analysis
        .random
        .as_ref()
        .ok_or_else(|| UsageError("the random road gave no statistics".to_owned()))?;
    let rms = |x: &[f64]| (x.iter().map(|v| v * v).sum::<f64>() / x.len().max(1) as f64).sqrt();
    let response = &analysis.response;
    let mut realized: Vec<f64> = Vec::new();
    for dof in Dof::ALL {
        for derivative in Derivative::ALL {
            realized.push(rms(response.series(dof, derivative)));
        }
    }
    realized.extend(response.weighted.iter().map(|x| rms(x)));
    realized.extend(analysis.derived.iter().map(|x| rms(x)));
    realized.push(analysis.comfort.overall_rms_mps2);
    realized.push(analysis.iso_comfort.total_mps2);
    let rows: Vec<serde_json::Value> = statistics_rows(exact)
        .into_iter()
        .zip(realized)
        .map(|((key, label, unit, value), realization)| {
            serde_json::json!({
                "output": key, "label": label, "unit": unit,
                "exact_rms": value, "realization_rms": realization,
            })
        })
        .collect();
    let (low, high) = iso8608::BAND_CYCLES_PER_M;
    let json = serde_json::json!({
        "class": params.road_class.key(),
        "gd_n0_m3": params.road_class.mean_gd_m3(),
        "gd_n0_range_m3": params.road_class.gd_range_m3(),
        "n0_cycles_per_m": iso8608::N0_CYCLES_PER_M,
        "waviness": iso8608::WAVINESS,
        "band_cycles_per_m": [low, high],
        "speed_kmh": params.speed_kmh,
        "road_rms_m": exact.road_rms_m,
        "seed": params.road_seed,
        "realization_window_s": params.t_end_s,
        "iso_verdict": fracride::analysis::iso2631::verdict(exact.iso_total_mps2),
        "outputs": rows,
    });
    writeln!(out, "{}", serde_json::to_string_pretty(&json)?)?;
    Ok(())
}

fn frf_csv(flags: &mut Flags, out: &mut dyn Write) -> Result<(), UsageError> {
    let f_min = flags
        .take_number("f-min", "(0, f-max)")?
        .unwrap_or(frf::DEFAULT_F_MIN_HZ);
    let f_max = flags
        .take_number("f-max", "(f-min, ∞)")?
        .unwrap_or(frf::DEFAULT_F_MAX_HZ);
    let points = flags
        .take_count("points", "[2, 1000000]")?
        .unwrap_or(frf::DEFAULT_POINTS);
    let with_outputs = flags.switches.iter().any(|s| s == "outputs");
    let params = take_params(flags)?;
    let grid = frf::log_grid(f_min, f_max, points)?;
    let result = frf::frf(&params, &grid)?;
    let mut names: Vec<String> = frf::FrfEntry::ALL.iter().map(|e| e.key()).collect();
    if with_outputs {
        for output in Derived::ALL {
            names.extend(["z01", "z02"].map(|input| format!("{}/{input}", output.key())));
        }
    }
    writeln!(out, "f_hz,{}", names.join(","))?;
    for (f, row) in result.f_hz.iter().zip(&result.h) {
        let mut amplitudes: Vec<String> = row.iter().map(|h| h.norm().to_string()).collect();
        if with_outputs {
            let derived = fracride::analysis::outputs::derived_frf(&params, *f, row);
            amplitudes.extend(derived.iter().map(|h| h.norm().to_string()));
        }
        writeln!(out, "{f},{}", amplitudes.join(","))?;
    }
    Ok(())
}

fn modes_json(flags: &mut Flags, out: &mut dyn Write) -> Result<(), UsageError> {
    let shapes = flags.switches.iter().any(|s| s == "shapes");
    let locus = flags.values.remove("locus");
    let from = flags.take_number("from", "(0, 1]")?;
    let to = flags.take_number("to", "(0, 1]")?;
    let steps = flags.take_count("steps", "[2, 1000]")?;
    let params = take_params(flags)?;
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
    if let Some(order) = locus {
        let id = match order.as_str() {
            "alpha" => ParamId::Alpha,
            "beta" => ParamId::Beta,
            other => {
                return Err(UsageError(format!(
                    "--locus = '{other}' is not an order; valid: alpha, beta"
                )))
            }
        };
        let (from, to, steps) = (from.unwrap_or(0.1), to.unwrap_or(1.0), steps.unwrap_or(19));
        if !(from > 0.0 && to <= 1.0 && from < to && (2..=1000).contains(&steps)) {
            return Err(UsageError(format!(
                "--from = {from}, --to = {to}, --steps = {steps}: need 0 < from < to ≤ 1 and 2 ≤ steps ≤ 1000"
            )));
        }
        let values: Vec<f64> = (0..steps)
            .map(|k| from + (to - from) * k as f64 / (steps - 1) as f64)
            .collect();
        let points: Vec<serde_json::Value> = modes::root_locus(&params, id, &values)?
            .iter()
            .map(|point| {
                serde_json::json!({ order.as_str(): point.value, "roots": point.modes.iter().map(mode_json).collect::<Vec<_>>() })
            })
            .collect();
        writeln!(
            out,
            "{}",
            serde_json::to_string_pretty(&serde_json::json!({ "locus": points }))?
        )?;
        return Ok(());
    }
    let grid = frf::log_grid(
        frf::DEFAULT_F_MIN_HZ,
        frf::DEFAULT_F_MAX_HZ,
        frf::DEFAULT_POINTS,
    )?;
    let result = frf::frf(&params, &grid)?;
    let car = HalfCar::new(&params);
    let mut peaks = serde_json::Map::new();
    let mut seeds = Vec::new();
    for (entry, name) in frf::FrfEntry::ALL.iter().enumerate() {
        let entry_peaks = result.peaks(&car, entry);
        seeds.extend(entry_peaks.iter().map(|p| p.f_hz));
        peaks.insert(name.key(), serde_json::to_value(entry_peaks)?);
    }
    let roots = modes::natural_frequencies(&params, &seeds)?;
    let roots: Vec<serde_json::Value> = roots.iter().map(mode_json).collect();
    let json = serde_json::json!({
        "excitation_hz": params.excitation_hz(),
        "frf_peaks": peaks,
        "roots": roots,
    });
    writeln!(out, "{}", serde_json::to_string_pretty(&json)?)?;
    Ok(())
}

const BENCHMARK_HEADER: &str = "t,x1,x2,x3,x1_exact,x2_exact,x3_exact";

/// The benchmark's CSV rows, numerical then exact.
fn benchmark_rows(result: &benchmark::BenchmarkResult) -> Vec<String> {
    (0..result.t_s.len())
        .map(|k| {
            let mut row = vec![result.t_s[k].to_string()];
            row.extend(result.numerical.iter().map(|x| x[k].to_string()));
            row.extend(result.exact.iter().map(|x| x[k].to_string()));
            row.join(",")
        })
        .collect()
}

fn validate_csv(flags: &mut Flags, out: &mut dyn Write) -> Result<(), UsageError> {
    let t_end = flags.take_number("t-end", "(0, 600] s")?.unwrap_or(50.0);
    let dt = flags.take_number("dt", "(0, 0.5] s")?.unwrap_or(0.01);
    if !(t_end > 0.0 && t_end <= 600.0) {
        return Err(UsageError(format!(
            "--t-end = {t_end} is outside its valid range (0, 600] s"
        )));
    }
    if !(dt > 0.0 && dt <= 0.5) || t_end / dt > fracride::model::params::MAX_SAMPLES as f64 {
        return Err(UsageError(format!(
            "--dt = {dt} is outside its valid range (0, 0.5] s (and t-end/dt ≤ {})",
            fracride::model::params::MAX_SAMPLES
        )));
    }
    let result = benchmark::run(t_end, dt);
    writeln!(out, "{BENCHMARK_HEADER}")?;
    for row in benchmark_rows(&result) {
        writeln!(out, "{row}")?;
    }
    eprintln!("max |x - x_exact| = {:.3e}", result.max_error);
    Ok(())
}

fn comfort_json(flags: &mut Flags, out: &mut dyn Write) -> Result<(), UsageError> {
    let from = flags.take_number("from", "[0, t-end) s")?;
    let to = flags.take_number("to", "(from, t-end] s")?;
    let params = take_params(flags)?;
    let from = from.unwrap_or(0.0);
    let to = to.unwrap_or(params.t_end_s);
    if !(from >= 0.0 && to > from && to <= params.t_end_s) {
        return Err(UsageError(format!(
            "--from = {from}, --to = {to}: need 0 ≤ from < to ≤ t-end = {} s",
            params.t_end_s
        )));
    }
    let FullResponse {
        response: result, ..
    } = full_response(&params)?;
    if flags.switches.iter().any(|s| s == "iso") {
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
        writeln!(out, "{}", serde_json::to_string_pretty(&json)?)?;
        return Ok(());
    }
    let value = comfort::comfort(&result, &params, comfort::DEFAULT_WINDOW_S, (from, to));
    let json = serde_json::json!({
        "max_av_mps2": value.max_av_mps2,
        "max_at_s": value.max_at_s,
        "overall_rms_mps2": value.overall_rms_mps2,
        "interval_s": [value.interval_s.0, value.interval_s.1],
        "running_window_s": value.window_s,
        "weighting": "none (paper eq. 31): a_v = sqrt(kx^2 (L theta'')^2 + kz^2 zc''^2)",
    });
    writeln!(out, "{}", serde_json::to_string_pretty(&json)?)?;
    Ok(())
}

fn hysteresis_csv(flags: &mut Flags, out: &mut dyn Write) -> Result<(), UsageError> {
    let mut required = |name: &str, range: &str| -> Result<f64, UsageError> {
        flags
            .take_number(name, range)?
            .ok_or_else(|| UsageError(format!("--{name} is required; valid range {range}")))
    };
    let k = required("k", "[0, 1e9] N/m")?;
    let c = required("c", "[0, 1e9] N·s^α/m")?;
    let order = required("order", "(0, 1]")?;
    let freq_hz = required("freq-hz", "(0, 1e4] Hz")?;
    let amplitude = required("amplitude", "(0, 1e3] m")?;
    let json = flags.switches.iter().any(|s| s == "json");
    let result = hysteresis::hysteresis_loop(k, c, order, freq_hz, amplitude)?;
    if json {
        writeln!(out, "{}", serde_json::to_string_pretty(&result)?)?;
    } else {
        writeln!(out, "y,force")?;
        for (y, f) in result.displacement.iter().zip(&result.force) {
            writeln!(out, "{y},{f}")?;
        }
        eprintln!(
            "loop energy {:.6e} J (closed form pi c omega^alpha sin(alpha pi/2) Y^2 = {:.6e} J)",
            result.energy_j, result.energy_closed_form_j
        );
    }
    Ok(())
}

fn bench_json(flags: &mut Flags, out: &mut dyn Write) -> Result<(), UsageError> {
    let runs = flags.take_count("runs", "[1, 10000]")?.unwrap_or(50);
    if !(1..=10_000).contains(&runs) {
        return Err(UsageError(format!(
            "--runs = {runs} is outside its valid range [1, 10000]"
        )));
    }
    let params = take_params(flags)?;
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
    writeln!(out, "{}", serde_json::to_string_pretty(&json)?)?;
    Ok(())
}

/// Writes one CSV file into `dir`.
fn write_csv(
    dir: &std::path::Path,
    name: &str,
    header: &str,
    rows: &[String],
) -> Result<(), UsageError> {
    let path = dir.join(name);
    let mut file = std::io::BufWriter::new(
        std::fs::File::create(&path)
            .map_err(|e| UsageError(format!("cannot write {}: {e}", path.display())))?,
    );
    writeln!(file, "{header}")?;
    for row in rows {
        writeln!(file, "{row}")?;
    }
    file.flush()?;
    eprintln!("wrote {}", path.display());
    Ok(())
}

fn study_csv(args: &[String], flags: &mut Flags) -> Result<(), UsageError> {
    let list = flags.switches.iter().any(|s| s == "list");
    let names: Vec<&str> = studies::STUDIES
        .iter()
        .map(|s| s.key)
        .chain(["validation", "hysteresis"])
        .collect();
    if list {
        for s in studies::STUDIES {
            println!(
                "{:22} {} ({}): {} = {}",
                s.key,
                s.title,
                s.figures,
                s.swept_label(),
                list_values(&s.values)
            );
        }
        println!(
            "{:22} 3-DOF benchmark, numerical against analytic (Fig. 8)",
            "validation"
        );
        println!(
            "{:22} fractional Kelvin loops for varied k, c and α (Fig. 2)",
            "hysteresis"
        );
        return Ok(());
    }
    let name = args
        .first()
        .filter(|a| !a.starts_with("--"))
        .ok_or_else(|| UsageError(format!("study needs a name; one of: {}", names.join(", "))))?;
    let dir =
        std::path::PathBuf::from(flags.values.remove("out").unwrap_or_else(|| ".".to_owned()));
    let rear_input = match flags.values.remove("rear-input") {
        None => RearInput::PaperPhaseLead,
        Some(key) => RearInput::from_key(&key).ok_or_else(|| {
            UsageError(format!(
                "--rear-input = '{key}' is not a rear-input model; valid: paper, delayed"
            ))
        })?,
    };
    std::fs::create_dir_all(&dir)
        .map_err(|e| UsageError(format!("cannot create {}: {e}", dir.display())))?;
    match name.as_str() {
        "validation" => {
            let result = benchmark::run(50.0, 0.01);
            let rows = benchmark_rows(&result);
            write_csv(&dir, "validation.csv", BENCHMARK_HEADER, &rows)?;
            eprintln!("max |x - x_exact| = {:.3e}", result.max_error);
        }
        "hysteresis" => {
            let mut rows = Vec::new();
            let mut energies = Vec::new();
            for (varied, k, c, order) in hysteresis::FIGURE_2_CASES {
                let result = hysteresis::hysteresis_loop(k, c, order, 1.0, 0.01)?;
                for (y, f) in result.displacement.iter().zip(&result.force) {
                    rows.push(format!("{varied},{k},{c},{order},{y},{f}"));
                }
                energies.push(format!(
                    "{varied},{k},{c},{order},{},{}",
                    result.energy_j, result.energy_closed_form_j
                ));
            }
            write_csv(
                &dir,
                "hysteresis_loops.csv",
                "varied,k,c,order,y,force",
                &rows,
            )?;
            write_csv(
                &dir,
                "hysteresis_energy.csv",
                "varied,k,c,order,energy_j,energy_closed_form_j",
                &energies,
            )?;
        }
        key => {
            let study = studies::study(key).ok_or_else(|| {
                UsageError(format!(
                    "unknown study '{key}'; one of: {}",
                    names.join(", ")
                ))
            })?;
            let result = studies::run_study(study, rear_input, &mut Analyzer::new())?;
            export_study(&dir, &result)?;
        }
    }
    Ok(())
}

fn list_values(values: &[f64]) -> String {
    values
        .iter()
        .map(|v| v.to_string())
        .collect::<Vec<_>>()
        .join(", ")
}

fn export_study(dir: &std::path::Path, result: &studies::StudyResult) -> Result<(), UsageError> {
    let key = result.study.key;
    let runs = &result.runs;
    let mut header = vec!["t".to_owned()];
    for (run, value) in runs.iter().zip(&result.study.values) {
        let _ = run;
        for derivative in [Derivative::Displacement, Derivative::Velocity] {
            for dof in Dof::ALL {
                header.push(format!("{}{}@{value}", dof.key(), derivative.suffix()));
            }
        }
    }
    let t_s = &runs[0].response.t_s;
    let rows: Vec<String> = (0..t_s.len())
        .map(|k| {
            let mut row = vec![t_s[k].to_string()];
            for run in runs {
                for derivative in [Derivative::Displacement, Derivative::Velocity] {
                    for dof in Dof::ALL {
                        row.push(run.response.series(dof, derivative)[k].to_string());
                    }
                }
            }
            row.join(",")
        })
        .collect();
    write_csv(dir, &format!("{key}_time.csv"), &header.join(","), &rows)?;

    let av_header = std::iter::once("t".to_owned())
        .chain(result.study.values.iter().map(|v| format!("av@{v}")))
        .collect::<Vec<_>>()
        .join(",");
    let rows: Vec<String> = (0..t_s.len())
        .map(|k| {
            std::iter::once(t_s[k].to_string())
                .chain(
                    runs.iter()
                        .map(|run| run.comfort.running_av_mps2[k].to_string()),
                )
                .collect::<Vec<_>>()
                .join(",")
        })
        .collect();
    write_csv(dir, &format!("{key}_av.csv"), &av_header, &rows)?;

    let mut rows = Vec::new();
    for (run, value) in runs.iter().zip(&result.study.values) {
        let [bounce, pitch] = &run.spectra;
        for (k, f) in bounce.f_hz.iter().enumerate() {
            rows.push(format!(
                "{value},{f},{},{}",
                bounce.amplitude[k],
                pitch.amplitude.get(k).copied().unwrap_or(0.0)
            ));
        }
    }
    write_csv(
        dir,
        &format!("{key}_spectra.csv"),
        "value,f_hz,zc_amplitude_m,theta_amplitude_rad",
        &rows,
    )?;

    let entries: Vec<String> = frf::FrfEntry::ALL.iter().map(|e| e.key()).collect();
    let mut rows = Vec::new();
    for (run, value) in runs.iter().zip(&result.study.values) {
        for (f, h) in run.frf.f_hz.iter().zip(&run.frf.h) {
            let amplitudes: Vec<String> = h.iter().map(|v| v.norm().to_string()).collect();
            rows.push(format!("{value},{f},{}", amplitudes.join(",")));
        }
    }
    write_csv(
        dir,
        &format!("{key}_frf.csv"),
        &format!("value,f_hz,{}", entries.join(",")),
        &rows,
    )?;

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
    write_csv(
        dir,
        &format!("{key}_maxima.csv"),
        "value,excitation_hz,max_av_mps2,steady_av_mps2,zc_steady_m,theta_steady_rad,z1_steady_m,z2_steady_m,\
         zc_transient_peak_m,theta_transient_peak_rad,z1_transient_peak_m,z2_transient_peak_m,\
         zc_settling_s,theta_settling_s,z1_settling_s,z2_settling_s,rear_input",
        &rows,
    )?;
    Ok(())
}

fn reproduce_markdown(out: &mut dyn Write) -> Result<(), UsageError> {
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

fn usage() -> String {
    let mut text = USAGE.to_owned();
    for spec in PARAMS {
        let unit = if spec.unit.is_empty() {
            String::new()
        } else {
            format!(" {}", spec.unit)
        };
        text.push_str(&format!(
            "  --{:<14} {} ({}), default {}{unit}, valid {}\n",
            spec.key, spec.label, spec.symbol, spec.default, spec.valid
        ));
    }
    for spec in CHOICES {
        let options: Vec<String> = spec
            .id
            .options()
            .iter()
            .map(|(key, label)| format!("{key} ({label})"))
            .collect();
        text.push_str(&format!(
            "  --{:<14} {}: {}; default {}\n",
            spec.key,
            spec.label,
            options.join(", "),
            Params::default().choice(spec.id)
        ));
    }
    text
}

fn run(args: &[String]) -> Result<(), UsageError> {
    let Some(command) = args.first() else {
        return Err(UsageError("no command given (see --help)".to_owned()));
    };
    let stdout = std::io::stdout();
    let mut out = std::io::BufWriter::new(stdout.lock());
    // `study NAME --out DIR`: the study's name comes before the flags.
    let flag_args: Vec<String> = if command == "study" {
        args[1..]
            .iter()
            .skip_while(|a| !a.starts_with("--"))
            .cloned()
            .collect()
    } else {
        args[1..].to_vec()
    };
    let mut flags = Flags::parse(&flag_args, &["json", "list", "iso", "shapes", "outputs"])?;
    let (model_flags, extra): (bool, &[&str]) = match command.as_str() {
        "response" => (true, &["method", "substeps"]),
        "modes" => (true, &["locus", "from", "to", "steps"]),
        "bump" => (true, &[]),
        "road" => (true, &["class"]),
        "frf" => (true, &["f-min", "f-max", "points"]),
        "validate" => (false, &["t-end", "dt"]),
        "comfort" => (true, &["from", "to"]),
        "hysteresis" => (false, &["k", "c", "order", "freq-hz", "amplitude"]),
        "bench" => (true, &["runs"]),
        "study" => (false, &["out", "rear-input"]),
        "reproduce" => (false, &[]),
        other => {
            return Err(UsageError(format!(
                "unknown command '{other}' (see --help)"
            )))
        }
    };
    flags.check_known(model_flags, extra)?;
    match command.as_str() {
        "response" => response_csv(&mut flags, &mut out)?,
        "frf" => frf_csv(&mut flags, &mut out)?,
        "modes" => modes_json(&mut flags, &mut out)?,
        "bump" => bump_csv(&mut flags, &mut out)?,
        "road" => road_json(&mut flags, &mut out)?,
        "validate" => validate_csv(&mut flags, &mut out)?,
        "comfort" => comfort_json(&mut flags, &mut out)?,
        "hysteresis" => hysteresis_csv(&mut flags, &mut out)?,
        "bench" => bench_json(&mut flags, &mut out)?,
        "study" => study_csv(&args[1..], &mut flags)?,
        "reproduce" => reproduce_markdown(&mut out)?,
        _ => unreachable!("commands are checked above"),
    }
    out.flush()?;
    Ok(())
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    if args.iter().any(|a| a == "--help" || a == "-h") || args.is_empty() {
        print!("{}", usage());
        return if args.is_empty() {
            ExitCode::from(2)
        } else {
            ExitCode::SUCCESS
        };
    }
    match run(&args) {
        Ok(()) => ExitCode::SUCCESS,
        Err(UsageError(message)) => {
            eprintln!("error: {message}");
            ExitCode::from(2)
        }
    }
}
