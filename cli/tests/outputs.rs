//! What each command writes: the CSV columns and rows, the JSON keys, the files of a study,
//! the notes on stderr.

use crate::common::cli;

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
