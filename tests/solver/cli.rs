//! The CLI as a script sees it: output formats, help, and the exit statuses (2 for a usage
//! error, 1 for a run-time failure, each with one line on stderr; 0 and no message when the
//! reader of the output goes away).
//!
//! About 700 lines: one test per command or per convention that scripts rely on, each short;
//! the design-space commands' tests are in `explore.rs`, the batch runs' in `batch.rs`.

use crate::common::{cli, relative_max_error};
use std::process::Command;

#[test]
fn response_csv_has_the_documented_header_and_rows() {
    let (code, stdout, _) = cli(&["response", "--t-end", "1", "--dt", "0.01"]);
    assert_eq!(code, 0);
    let mut lines = stdout.lines();
    assert_eq!(
        lines.next(),
        Some("t_s,zc_m,theta_rad,z1_m,z2_m,zc_v_mps,theta_v_radps,z1_v_mps,z2_v_mps,zc_a_mps2,theta_a_radps2,z1_a_mps2,z2_a_mps2,travel1_m,travel2_m,tire_load1_n,tire_load2_n,awz_mps2,awx_mps2,awry_radps2")
    );
    let rows: Vec<&str> = lines.collect();
    assert_eq!(rows.len(), 101, "0 to t_end inclusive");
    assert!(rows.last().unwrap().starts_with("1,"));
    assert!(rows.iter().all(|row| row
        .split(',')
        .all(|v| v.parse::<f64>().unwrap().is_finite())));
}

#[test]
fn the_stepper_is_a_cross_check_from_the_cli() {
    let (code, laplace, _) = cli(&["response", "--t-end", "2", "--rear-input", "delayed"]);
    assert_eq!(code, 0);
    let (code, stepper, _) = cli(&[
        "response",
        "--t-end",
        "2",
        "--rear-input",
        "delayed",
        "--method",
        "stepper",
        "--substeps",
        "8",
    ]);
    assert_eq!(code, 0);
    let last = |csv: &str| -> Vec<f64> {
        csv.lines()
            .last()
            .unwrap()
            .split(',')
            .map(|v| v.parse().unwrap())
            .collect()
    };
    let (a, b) = (last(&laplace), last(&stepper));
    // Bounce displacement at t = 2 s: the two methods agree to the stepper's accuracy.
    assert!(
        (a[1] - b[1]).abs() < 1e-2 * a[1].abs().max(1e-3),
        "{} vs {}",
        a[1],
        b[1]
    );
}

#[test]
fn frf_modes_validate_comfort_hysteresis_run() {
    let (code, stdout, _) = cli(&["frf", "--points", "5"]);
    assert_eq!(code, 0);
    assert!(
        stdout.starts_with("f_hz,h_zc_z01_mpm,h_zc_z02_mpm,h_theta_z01_radpm,h_theta_z02_radpm,h_z1_z01_mpm,h_z1_z02_mpm,h_z2_z01_mpm,h_z2_z02_mpm\n")
    );
    // The five grid points, plus the points that bring each resonance peak within 1 %.
    let rows: Vec<f64> = stdout
        .lines()
        .skip(1)
        .map(|line| line.split(',').next().unwrap().parse().unwrap())
        .collect();
    assert!(rows.len() > 5, "{} rows", rows.len());
    assert!(
        rows.windows(2).all(|w| w[0] < w[1]),
        "frequencies not increasing"
    );
    use fracride::analysis::frequency::frf;
    let grid = frf::log_grid(frf::DEFAULT_F_MIN_HZ, frf::DEFAULT_F_MAX_HZ, 5).unwrap();
    assert!(grid
        .iter()
        .all(|f| rows.iter().any(|r| (r - f).abs() <= 1e-12 * f)));
    let (code, stdout, _) = cli(&["modes"]);
    assert_eq!(code, 0);
    let json: serde_json::Value = serde_json::from_str(&stdout).unwrap();
    assert!((json["excitation_hz"].as_f64().unwrap() - 3.888_888_9).abs() < 1e-6);
    assert_eq!(json["roots"].as_array().unwrap().len(), 4);
    assert!(json["frf_peaks"]["zc/z01"][0]["f_hz"].as_f64().is_some());
    let (code, stdout, stderr) = cli(&["validate", "--t-end", "5"]);
    assert_eq!(code, 0);
    assert!(stdout.starts_with("t_s,x1_m,x2_m,x3_m,x1_exact_m,x2_exact_m,x3_exact_m\n"));
    assert!(stderr.contains("max |x - x_exact|"));
    let (code, stdout, _) = cli(&["comfort", "--t-end", "5", "--from", "2"]);
    assert_eq!(code, 0);
    let json: serde_json::Value = serde_json::from_str(&stdout).unwrap();
    assert!(json["max_av_mps2"].as_f64().unwrap() > 0.0);
    assert_eq!(json["interval_s"][0].as_f64(), Some(2.0));
    let (code, stdout, stderr) = cli(&[
        "hysteresis",
        "--k",
        "1000",
        "--c",
        "100",
        "--order",
        "0.5",
        "--freq-hz",
        "1",
        "--amplitude",
        "0.01",
    ]);
    assert_eq!(code, 0);
    assert!(stdout.starts_with("y_m,force_n\n") && stderr.contains("loop energy"));
    let (code, stdout, _) = cli(&[
        "hysteresis",
        "--k",
        "1",
        "--c",
        "1",
        "--order",
        "1",
        "--freq-hz",
        "1",
        "--amplitude",
        "1",
        "--json",
    ]);
    assert_eq!(code, 0);
    assert!(stdout.contains("energy_closed_form_j"));
}

#[test]
fn studies_export_their_data() {
    let (code, stdout, _) = cli(&["study", "--list"]);
    assert_eq!(code, 0);
    for name in [
        "alpha",
        "suspension-stiffness",
        "suspension-damping",
        "beta",
        "tire-stiffness",
        "tire-damping",
        "speed",
        "amplitude",
        "wavelength",
        "validation",
        "hysteresis",
    ] {
        assert!(stdout.lines().any(|l| l.starts_with(name)), "{name}");
    }
    let dir = std::env::temp_dir().join(format!("fracride-study-{}", std::process::id()));
    let (code, _, stderr) = cli(&["study", "wavelength", "--out", dir.to_str().unwrap()]);
    assert_eq!(code, 0, "{stderr}");
    for suffix in ["time", "av", "spectra", "frf", "maxima"] {
        let text = std::fs::read_to_string(dir.join(format!("wavelength_{suffix}.csv"))).unwrap();
        assert!(text.lines().count() > 4, "{suffix}");
    }
    let time = std::fs::read_to_string(dir.join("wavelength_time.csv")).unwrap();
    assert!(
        time.starts_with("t_s,zc_m@1,theta_rad@1,"),
        "{}",
        &time[..80]
    );
    let maxima = std::fs::read_to_string(dir.join("wavelength_maxima.csv")).unwrap();
    // Four runs, excitation v/l at 70 km/h for l = 1, 3, 5, 10 m.
    let f: Vec<f64> = maxima
        .lines()
        .skip(1)
        .map(|l| l.split(',').nth(1).unwrap().parse().unwrap())
        .collect();
    let expected = [19.444, 6.481, 3.889, 1.944];
    assert!(
        f.iter().zip(expected).all(|(a, b)| (a - b).abs() < 1e-3),
        "{f:?}"
    );
    let (code, _, _) = cli(&["study", "hysteresis", "--out", dir.to_str().unwrap()]);
    assert_eq!(code, 0);
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn bad_input_exits_2_with_one_line_naming_the_parameter() {
    for (args, needle) in [
        (
            &["response", "--alpha", "1.5"][..],
            "alpha = 1.5 is outside its valid range (0, 1]",
        ),
        (&["response", "--beta", "0"], "beta = 0"),
        (&["response", "--speed-kmh", "-3"], "speed-kmh = -3"),
        (&["response", "--wavelength", "0"], "wavelength = 0"),
        (&["response", "--m", "0"], "m = 0"),
        (&["response", "--inertia", "-1"], "inertia = -1"),
        (&["response", "--k3", "0"], "k3 = 0"),
        (&["response", "--a", "0"], "a = 0"),
        (&["response", "--h4", "-5"], "h4 = -5"),
        (&["response", "--k1", "NaN"], "k1 = NaN"),
        (
            &["response", "--k2", "soft"],
            "--k2 = 'soft' is not a number",
        ),
        (&["response", "--t-end", "0"], "t-end = 0"),
        (&["response", "--dt", "0.05"], "dt = 0.05 s is too coarse"),
        (
            &[
                "response",
                "--speed-kmh",
                "200",
                "--wavelength",
                "0.5",
                "--dt",
                "0.005",
            ],
            "road excitation",
        ),
        (
            &["response", "--rear-input", "late"],
            "--rear-input = 'late'",
        ),
        (&["response", "--bogus", "1"], "unknown flag --bogus"),
        (&["response", "--method", "magic"], "--method = 'magic'"),
        (
            &[
                "hysteresis",
                "--k",
                "1",
                "--c",
                "1",
                "--order",
                "2",
                "--freq-hz",
                "1",
                "--amplitude",
                "1",
            ],
            "order = 2",
        ),
        (&["frf", "--f-min", "10", "--f-max", "1"], "f-min = 10"),
        (&["nonsense"], "unknown command"),
        (
            &["road", "--class", "Z"],
            "--road-class = 'Z' is not a valid ISO 8608 class",
        ),
        (&["bump", "--t-end", "0.1"], "needs t-end of at least"),
        (&["modes", "--locus", "gamma"], "--locus = 'gamma'"),
        (&["study", "nonsense"], "unknown study 'nonsense'"),
        (&[], "no command given"),
        (&["study"], "study needs a name"),
        (&["help", "nonsense"], "unknown command 'nonsense'"),
        (&["response", "--t-end"], "--t-end needs a value"),
        (&["response", "--iso"], "unknown flag --iso for response"),
        (
            &["validate", "--alpha", "0.5"],
            "unknown flag --alpha for validate",
        ),
        (&["modes", "--shapes=yes"], "--shapes takes no value"),
        (
            &["frf", "--points", "5", "--points", "6"],
            "--points is given twice",
        ),
        (&["hysteresis", "--k", "1"], "--c is required"),
        (&["response", "extra"], "unexpected argument 'extra'"),
    ] {
        let (code, stdout, stderr) = cli(args);
        assert_eq!(code, 2, "{args:?}");
        assert!(stdout.is_empty(), "{args:?}");
        assert_eq!(stderr.lines().count(), 1, "{args:?}: {stderr}");
        assert!(stderr.contains(needle), "{args:?}: {stderr}");
    }
}

#[test]
fn comfort_road_bump_and_mode_options_run() {
    let (code, stdout, _) = cli(&["comfort", "--iso", "--t-end", "5"]);
    assert_eq!(code, 0);
    let json: serde_json::Value = serde_json::from_str(&stdout).unwrap();
    assert!(json["channels"]["awz"]["rms"].as_f64().unwrap() > 0.0);
    assert!(json["verdict"].as_str().unwrap().contains("uncomfortable"));

    let (code, stdout, _) = cli(&["road", "--class", "B", "--t-end", "10"]);
    assert_eq!(code, 0);
    let json: serde_json::Value = serde_json::from_str(&stdout).unwrap();
    assert_eq!(json["class"], "B");
    let outputs = json["outputs"].as_array().unwrap();
    assert!(outputs.iter().any(|row| row["output"] == "tire_load1"));
    assert!(outputs
        .iter()
        .all(|row| row["exact_rms"].as_f64().unwrap() > 0.0));

    let (code, stdout, stderr) = cli(&["bump", "--speed-kmh", "30", "--t-end", "4"]);
    assert_eq!(code, 0, "{stderr}");
    assert!(stdout.starts_with("t_s,zc_m,"));
    assert!(stderr.contains("peak front dynamic tire load"));

    let (code, stdout, _) = cli(&["frf", "--points", "3", "--outputs"]);
    assert_eq!(code, 0);
    assert!(stdout
        .lines()
        .next()
        .unwrap()
        .ends_with(",h_tire_load2_z01_npm,h_tire_load2_z02_npm"));

    let (code, stdout, _) = cli(&["modes", "--shapes"]);
    assert_eq!(code, 0);
    let json: serde_json::Value = serde_json::from_str(&stdout).unwrap();
    assert!(json["roots"][0]["shape"]["zc"]["magnitude"]
        .as_f64()
        .is_some());

    let (code, stdout, _) = cli(&["modes", "--locus", "alpha", "--steps", "4"]);
    assert_eq!(code, 0);
    let json: serde_json::Value = serde_json::from_str(&stdout).unwrap();
    assert_eq!(json["locus"].as_array().unwrap().len(), 4);
}

/// A cheap run of every command; the test below fails when a command in the help has none.
const ONE_RUN_PER_COMMAND: &[&[&str]] = &[
    &["response", "--t-end", "1"],
    &["bump", "--t-end", "2"],
    &["road", "--t-end", "5"],
    &["frf", "--points", "3"],
    &["modes"],
    &["validate", "--t-end", "1"],
    &["comfort", "--t-end", "2"],
    &[
        "hysteresis",
        "--k",
        "1",
        "--c",
        "1",
        "--order",
        "0.5",
        "--freq-hz",
        "1",
        "--amplitude",
        "1",
    ],
    &["bench", "--runs", "1", "--t-end", "1"],
    &["digest", "--t-end", "1"],
    &["equivalent", "--t-end", "2"],
    &["map", "--x", "alpha:0.2:1:3", "--y", "h2:100:1000:2"],
    &[
        "pareto",
        "--design",
        "alpha:0.5:1:2",
        "--objectives",
        "zc-amplitude,z1-amplitude",
    ],
    &["merge", "ONE_MAP"],
    &["fit", "--data", "assets/data/fractional-damper.csv"],
    &["load", "--payload", "0:200:2"],
    &[
        "sdof", "--mass", "100", "--k", "0", "--h", "1000", "--order", "0.5", "--t-end", "1",
    ],
    &["study", "--list"],
    &["reproduce"],
    &["help"],
];

/// The command names of the general help's COMMANDS section.
fn commands_in_help() -> Vec<String> {
    let (code, stdout, _) = cli(&["--help"]);
    assert_eq!(code, 0);
    stdout
        .lines()
        .skip_while(|line| *line != "COMMANDS")
        .skip(1)
        .take_while(|line| !line.is_empty())
        .filter(|line| line.starts_with("  ") && !line.starts_with("   "))
        .filter_map(|line| line.split_whitespace().next())
        .map(str::to_owned)
        .collect()
}

#[test]
fn every_command_in_the_help_runs() {
    let commands = commands_in_help();
    assert!(commands.len() >= 12, "{commands:?}");
    for command in &commands {
        let args = ONE_RUN_PER_COMMAND
            .iter()
            .find(|args| args[0] == command.as_str())
            .unwrap_or_else(|| panic!("no test runs `{command}`"));
        // `merge` runs on a map written here.
        let one_map = std::env::temp_dir().join("fracride-cli-one-map.csv");
        let (_, map, _) = cli(ONE_RUN_PER_COMMAND.iter().find(|a| a[0] == "map").unwrap());
        std::fs::write(&one_map, map).unwrap();
        let args: Vec<&str> = args
            .iter()
            .map(|&arg| {
                if arg == "ONE_MAP" {
                    one_map.to_str().unwrap()
                } else {
                    arg
                }
            })
            .collect();
        let (code, stdout, stderr) = cli(&args);
        assert_eq!(code, 0, "{args:?}: {stderr}");
        assert!(!stdout.is_empty(), "{args:?}");
        if command == "reproduce" {
            assert!(
                stdout.starts_with("| claim |") && stdout.contains("`frf-natural-frequencies`")
            );
        }
    }
}

#[test]
fn help_describes_every_command_and_the_exit_statuses() {
    let (code, stdout, stderr) = cli(&["--help"]);
    assert_eq!(code, 0);
    assert!(stderr.is_empty());
    for needle in [
        "USAGE:",
        "MODEL FLAGS",
        "--alpha",
        "EXIT STATUS",
        "[--f-min HZ]",
    ] {
        assert!(stdout.contains(needle), "{needle}");
    }
    let (code, help_command, _) = cli(&["help"]);
    assert_eq!(code, 0);
    assert_eq!(help_command, stdout);
}

#[test]
fn per_command_help_lists_that_commands_flags() {
    let (code, frf, _) = cli(&["frf", "--help"]);
    assert_eq!(code, 0);
    for flag in [
        "--f-min HZ",
        "--f-max HZ",
        "--points N",
        "--outputs",
        "--alpha",
    ] {
        assert!(frf.contains(flag), "{flag}: {frf}");
    }
    assert!(!frf.contains("--locus"), "modes' flags are not frf's");
    let (code, same, _) = cli(&["help", "frf"]);
    assert_eq!(code, 0);
    assert_eq!(same, frf);
    let (code, hysteresis, _) = cli(&["help", "hysteresis"]);
    assert_eq!(code, 0);
    for flag in [
        "--k",
        "--c",
        "--order",
        "--freq-hz",
        "--amplitude",
        "--json",
    ] {
        assert!(hysteresis.contains(flag), "{flag}");
    }
    assert!(hysteresis.contains("(required)"));
    assert!(
        !hysteresis.contains("MODEL FLAGS"),
        "hysteresis takes no model flags"
    );
    let (code, study, _) = cli(&["study", "--help"]);
    assert_eq!(code, 0);
    assert!(study.contains("USAGE: fracride-cli study NAME"));
    assert!(study.contains("--rear-input paper|delayed") && study.contains("--list"));
}

#[test]
fn an_unknown_flag_or_command_suggests_the_closest() {
    for (args, suggestion) in [
        (&["response", "--alpah", "0.5"][..], "did you mean --alpha?"),
        (&["frf", "--point", "5"], "did you mean --points?"),
        (&["modes", "--shape"], "did you mean --shapes?"),
        (&["respnse"], "did you mean 'response'?"),
    ] {
        let (code, stdout, stderr) = cli(args);
        assert_eq!(code, 2, "{args:?}");
        assert!(stdout.is_empty());
        assert_eq!(stderr.lines().count(), 1, "{stderr}");
        assert!(stderr.contains(suggestion), "{args:?}: {stderr}");
    }
    let (code, _, stderr) = cli(&["response", "--bogus", "1"]);
    assert_eq!(code, 2);
    assert!(!stderr.contains("did you mean"), "{stderr}");
}

#[test]
fn version_prints_the_crate_version() {
    let (code, stdout, _) = cli(&["--version"]);
    assert_eq!(code, 0);
    assert_eq!(
        stdout,
        format!("fracride-cli {}\n", env!("CARGO_PKG_VERSION"))
    );
}

#[test]
fn a_run_time_failure_exits_1_with_one_line() {
    let file = std::env::temp_dir().join(format!("fracride-not-a-dir-{}", std::process::id()));
    std::fs::write(&file, "a file, not a directory").unwrap();
    let below_a_file = file.join("out");
    for args in [
        vec!["study", "speed", "--out", "/proc/forbidden-dir"],
        vec![
            "study",
            "hysteresis",
            "--out",
            below_a_file.to_str().unwrap(),
        ],
    ] {
        let (code, stdout, stderr) = cli(&args);
        assert_eq!(code, 1, "{args:?}: {stderr}");
        assert!(stdout.is_empty());
        assert_eq!(stderr.lines().count(), 1, "{args:?}: {stderr}");
        assert!(stderr.starts_with("error: cannot create"), "{stderr}");
    }
    std::fs::remove_file(&file).ok();
}

#[test]
fn a_closed_output_pipe_stops_the_command_quietly() {
    // `fracride-cli response | head -2`: the reader leaves after two lines, long before the
    // ~2 MB of CSV are written, and the command must neither report an error nor fail.
    use std::io::{BufRead, BufReader};
    use std::process::Stdio;
    let mut child = Command::new(env!("CARGO_BIN_EXE_fracride-cli"))
        .args(["response", "--t-end", "20", "--dt", "0.001"])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the CLI runs");
    let mut lines = BufReader::new(child.stdout.take().unwrap()).lines();
    assert!(lines.next().unwrap().unwrap().starts_with("t"));
    assert!(lines.next().is_some());
    drop(lines);
    let output = child.wait_with_output().unwrap();
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(stderr.is_empty(), "{stderr}");
    assert_eq!(output.status.code(), Some(0));
}

/// `digest` against the same run's CSV: the sum of squares of the bounce column, summed here
/// from the printed values (shortest round-trip form, so exact to the last bit).
#[test]
fn the_digest_sums_the_squares_of_the_printed_channels() {
    let (code, csv, stderr) = cli(&["response", "--alpha", "0.7", "--t-end", "2"]);
    assert_eq!(code, 0, "{stderr}");
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().expect("a header").split(',').collect();
    let column = header
        .iter()
        .position(|&name| name == "zc_m")
        .expect("zc_m");
    let from_csv: f64 = lines
        .map(|line| {
            line.split(',')
                .nth(column)
                .expect("a cell")
                .parse::<f64>()
                .expect("a number")
        })
        .map(|value| value * value)
        .sum();
    let (code, json, stderr) = cli(&["digest", "--alpha", "0.7", "--t-end", "2"]);
    assert_eq!(code, 0, "{stderr}");
    let digest: serde_json::Value = serde_json::from_str(&json).expect("JSON");
    let from_digest = digest["zc"].as_f64().expect("the bounce channel's key");
    assert!(
        (from_digest - from_csv).abs() <= 1e-12 * from_csv,
        "{from_digest} against {from_csv}"
    );
}

#[test]
fn equivalent_prints_the_springs_dashpots_and_both_cars() {
    let (code, stdout, stderr) = cli(&["equivalent", "--t-end", "10"]);
    assert_eq!(code, 0, "{stderr}");
    let json: serde_json::Value = serde_json::from_str(&stdout).unwrap();
    // Matched at v/l = 70 km/h / 5 m = 3.889 Hz.
    assert!((json["match_hz"].as_f64().unwrap() - 3.8889).abs() < 1e-3);
    for element in [
        "front-suspension",
        "rear-suspension",
        "front-tire",
        "rear-tire",
    ] {
        let e = &json["elements"][element];
        assert!(e["k_eq_n_per_m"].as_f64().unwrap() > 0.0, "{element}");
        assert!(e["c_eq_ns_per_m"].as_f64().unwrap() > 0.0, "{element}");
    }
    // k_eq = k + h ω^α cos(απ/2), c_eq = h ω^(α−1) sin(απ/2) for the front suspension.
    let omega = std::f64::consts::TAU * 70.0 / 3.6 / 5.0;
    let k = 22741.0 + 3800.0 * omega.sqrt() * std::f64::consts::FRAC_1_SQRT_2;
    let c = 3800.0 / omega.sqrt() * std::f64::consts::FRAC_1_SQRT_2;
    let front = &json["elements"]["front-suspension"];
    assert!((front["k_eq_n_per_m"].as_f64().unwrap() - k).abs() < 1e-9 * k);
    assert!((front["c_eq_ns_per_m"].as_f64().unwrap() - c).abs() < 1e-9 * c);
    // Matched at the excitation, the steady states agree; the bounce resonance does not.
    let metrics = &json["metrics"];
    let zc = |car: &str| metrics[car]["steady_amplitude"]["zc_m"].as_f64().unwrap();
    assert!((zc("fractional") - zc("viscous_equivalent")).abs() < 1e-12 * zc("fractional"));
    let peak = |car: &str| metrics[car]["bounce_peak"]["zc_per_z01"].as_f64().unwrap();
    assert!(peak("viscous_equivalent") > 1.5 * peak("fractional"));

    // --damper viscous-equivalent solves the equivalent car; frf keeps its columns.
    let (code, viscous, _) = cli(&["frf", "--points", "5", "--damper", "viscous-equivalent"]);
    assert_eq!(code, 0);
    let (_, fractional, _) = cli(&["frf", "--points", "5"]);
    assert_eq!(viscous.lines().next(), fractional.lines().next());
    assert_ne!(viscous, fractional);
    for args in [
        &[
            "response",
            "--t-end",
            "1",
            "--damper",
            "viscous-equivalent",
            "--match",
            "bounce",
        ][..],
        &[
            "comfort",
            "--t-end",
            "2",
            "--damper",
            "viscous-equivalent",
            "--fit-band",
            "0.5:20",
            "--weight",
            "wk",
        ][..],
        &[
            "road",
            "--t-end",
            "2",
            "--damper",
            "viscous-equivalent",
            "--match-hz",
            "2",
        ][..],
    ] {
        let (code, _, stderr) = cli(args);
        assert_eq!(code, 0, "{args:?}: {stderr}");
    }
    // --damper oustaloup:N solves the approximated car by the same methods: near the
    // fractional car, and not equal to it.
    let (code, approximated, stderr) =
        cli(&["response", "--t-end", "1", "--damper", "oustaloup:6"]);
    assert_eq!(code, 0, "{stderr}");
    let (_, exact, _) = cli(&["response", "--t-end", "1"]);
    assert_eq!(approximated.lines().next(), exact.lines().next());
    assert_ne!(approximated, exact);
    let column = |csv: &str, name: &str| -> Vec<f64> {
        let mut lines = csv.lines();
        let at = lines
            .next()
            .unwrap()
            .split(',')
            .position(|c| c == name)
            .unwrap();
        lines
            .map(|line| line.split(',').nth(at).unwrap().parse().unwrap())
            .collect()
    };
    let error = relative_max_error(&column(&approximated, "zc_m"), &column(&exact, "zc_m"), 0);
    assert!(error > 0.0 && error < 1e-2, "{error:e}");
    for command in ["comfort", "road"] {
        let (code, _, stderr) = cli(&[command, "--t-end", "2", "--damper", "oustaloup:4"]);
        assert_eq!(code, 0, "{command}: {stderr}");
    }
    // Each element's stiffness error, smaller at every frequency for the higher order.
    let errors = |order: &str| {
        let damper = format!("oustaloup:{order}");
        let (code, csv, stderr) = cli(&[
            "frf",
            "--points",
            "7",
            "--damper",
            &damper,
            "--element-errors",
        ]);
        assert_eq!(code, 0, "{stderr}");
        column(&csv, "error_front-suspension")
    };
    let (coarse, fine) = (errors("2"), errors("6"));
    assert_eq!(coarse.len(), 7);
    assert!(
        coarse.iter().zip(&fine).all(|(c, f)| 0.0 < *f && f < c),
        "{coarse:?} {fine:?}"
    );
    for (args, expected) in [
        (
            &["response", "--damper", "oustaloup:4", "--method", "stepper"][..],
            "--method laplace",
        ),
        (
            &["response", "--damper", "oustaloup:0"][..],
            "outside [1, 50]",
        ),
        (
            &["frf", "--element-errors"][..],
            "needs --damper oustaloup:N",
        ),
        (
            &["comfort", "--damper", "oustaloup:many"][..],
            "whole number in [1, 50]",
        ),
        (&["equivalent", "--match-hz", "0"][..], "(0, 1e4]"),
        (&["equivalent", "--match-hz", "-3"][..], "(0, 1e4]"),
        (&["equivalent", "--fit-band", "5:5"][..], "0 < F1 < F2"),
        (&["equivalent", "--fit-band", "0:5"][..], "0 < F1 < F2"),
        (&["equivalent", "--fit-band", "5"][..], "expected F1:F2"),
        (
            &["equivalent", "--match", "wheel"][..],
            "excitation, bounce",
        ),
        (&["equivalent", "--weight", "wk"][..], "--fit-band only"),
        (
            &["frf", "--damper", "springs"][..],
            "fractional, viscous-equivalent",
        ),
    ] {
        let (code, _, stderr) = cli(args);
        assert_eq!(code, 2, "{args:?}");
        assert_eq!(stderr.lines().count(), 1, "{args:?}: {stderr}");
        assert!(stderr.contains(expected), "{args:?}: {stderr}");
    }
}
