//! The `fit` command as a script sees it, on made-up records and on the shipped example data.

use crate::common::{cli, repository};

/// Writes `text` to a file of the test's own in the temporary folder and gives its path.
fn data_file(name: &str, text: &str) -> String {
    let path = std::env::temp_dir().join(format!("fracride-fit-{}-{name}", std::process::id()));
    std::fs::write(&path, text).unwrap();
    path.to_string_lossy().into_owned()
}

/// A rig record `t_s,x_m,f_n` of `periods` periods of 1 Hz with the force `force(t)`.
fn rig_text(periods: f64, force: impl Fn(f64) -> f64) -> String {
    let mut text = String::from("t_s,x_m,f_n\n");
    let samples = (periods * 40.0) as usize;
    for i in 0..=samples {
        let t = i as f64 / 40.0;
        let x = 0.01 * (std::f64::consts::TAU * t).sin();
        text.push_str(&format!("{t},{x},{}\n", force(t)));
    }
    text
}

#[test]
fn every_bad_data_case_exits_2_with_one_line_naming_the_place() {
    let table = "f_hz,storage_n_per_m,loss_n_per_m\n";
    let spring = |t: f64| 1000.0 * (std::f64::consts::TAU * t).sin();
    let mut repeated_time = rig_text(4.0, spring);
    repeated_time = repeated_time.replacen("\n0.05,", "\n0.025,", 1);
    let cases: Vec<(&str, String, &str)> = vec![
        (
            "missing-column",
            "f_hz,storage_n_per_m\n1,2\n".into(),
            "column loss_n_per_m",
        ),
        (
            "nan",
            format!("{table}1,100,10\n2,NaN,20\n3,100,30\n"),
            "line 3, column storage_n_per_m",
        ),
        (
            "text",
            format!("{table}1,100,10\n2,100,soft\n3,100,30\n"),
            "line 3, column loss_n_per_m",
        ),
        (
            "missing-value",
            format!("{table}1,100,10\n2,100\n3,100,30\n"),
            "line 3, column loss_n_per_m",
        ),
        (
            "two-frequencies",
            format!("{table}1,100,10\n2,100,20\n"),
            "column f_hz",
        ),
        (
            "negative-frequency",
            format!("{table}1,100,10\n-2,100,20\n3,100,30\n"),
            "line 3, column f_hz",
        ),
        ("time-not-increasing", repeated_time, "line 4, column t_s"),
        (
            "one-and-a-half-periods",
            rig_text(1.5, spring),
            "column t_s",
        ),
        ("constant-force", rig_text(4.0, |_| 50.0), "column f_n"),
    ];
    for (name, text, place) in cases {
        let file = data_file(&format!("{name}.csv"), &text);
        let (code, stdout, stderr) = cli(&["fit", "--data", &file]);
        assert_eq!(code, 2, "{name}: {stderr}");
        assert!(stdout.is_empty(), "{name}: nothing is half-printed");
        assert_eq!(stderr.lines().count(), 1, "{name}: {stderr}");
        assert!(stderr.contains(place), "{name}: {stderr}");
        std::fs::remove_file(file).unwrap();
    }
}

#[test]
fn the_json_has_the_documented_keys_and_the_best_model() {
    let file = repository().join("assets/data").join("viscous-damper.csv");
    let (code, stdout, stderr) = cli(&["fit", "--data", file.to_str().unwrap()]);
    assert_eq!(code, 0, "{stderr}");
    let json: serde_json::Value = serde_json::from_str(&stdout).unwrap();
    assert_eq!(json["data"]["frequencies_hz"].as_array().unwrap().len(), 8);
    assert!(json["data"]["notes"][0]
        .as_str()
        .unwrap()
        .contains("dropped"));
    let fits = json["fits"].as_array().unwrap();
    let models: Vec<&str> = fits.iter().map(|f| f["model"].as_str().unwrap()).collect();
    assert_eq!(models, ["kelvin", "viscous", "zener"]);
    for fit in fits {
        for key in ["relative_rms_residual", "aic", "bic"] {
            assert!(fit[key].is_number(), "{key}");
        }
        assert_eq!(
            fit["params"].as_object().unwrap().len(),
            fit["std_errors"].as_object().unwrap().len()
        );
    }
    assert!(fits[0]["params"]["k_n_per_m"].is_number());
    assert!(fits[0]["params"]["alpha"].is_number());
    // The recipe's viscous damper: c = 1500 N·s/m within a few standard errors.
    let (c, se) = (
        &fits[1]["params"]["c_ns_per_m"],
        &fits[1]["std_errors"]["c_ns_per_m"],
    );
    assert!((c.as_f64().unwrap() - 1500.0).abs() < 4.0 * se.as_f64().unwrap());
    assert_eq!(json["best"], "viscous");
}

#[test]
fn the_joint_fit_of_the_shipped_dampers_gives_the_cars_values_with_their_errors() {
    let data = repository().join("assets/data");
    let (front, rear) = (
        data.join("fractional-damper.csv"),
        data.join("fractional-damper-rear.csv"),
    );
    let (code, stdout, stderr) = cli(&[
        "fit",
        "--data",
        front.to_str().unwrap(),
        "--data",
        rear.to_str().unwrap(),
        "--as",
        "suspensions",
    ]);
    assert_eq!(code, 0, "{stderr}");
    let json: serde_json::Value = serde_json::from_str(&stdout).unwrap();
    let car = &json["car"];
    let keys = |object: &serde_json::Value| -> Vec<String> {
        object.as_object().unwrap().keys().cloned().collect()
    };
    assert_eq!(keys(&car["values"]), ["alpha", "h2", "h4", "k2", "k4"]);
    assert_eq!(keys(&car["std_errors"]), keys(&car["values"]));
    // The recipes' truth (front k = 21000, h = 3500; rear k = 18000, h = 2800; α = 0.6)
    // within 3 standard errors, and the joint order as sure as the precise rear record's.
    for (key, truth) in [
        ("k2", 21000.0),
        ("h2", 3500.0),
        ("k4", 18000.0),
        ("h4", 2800.0),
        ("alpha", 0.6),
    ] {
        let (value, se) = (
            car["values"][key].as_f64().unwrap(),
            car["std_errors"][key].as_f64().unwrap(),
        );
        assert!((value - truth).abs() < 3.0 * se, "{key} = {value} ± {se}");
    }
    let rear_alone = &json["sets"][1]["fits"][0];
    assert_eq!(rear_alone["model"], "kelvin");
    assert!(
        car["std_errors"]["alpha"].as_f64().unwrap()
            <= rear_alone["std_errors"]["alpha"].as_f64().unwrap()
    );
}

#[test]
fn fitted_suspensions_drive_the_car_through_their_flags() {
    let front = repository()
        .join("assets/data")
        .join("fractional-damper.csv");
    let rear = data_file(
        "rear.csv",
        "f_hz,storage_n_per_m,loss_n_per_m\n0.5,26000,5900\n2,31500,15100\n8,45000,39000\n20,62000,73000\n",
    );
    let (code, stdout, stderr) = cli(&[
        "fit",
        "--data",
        front.to_str().unwrap(),
        "--data",
        &rear,
        "--as",
        "suspensions",
        "--flags",
    ]);
    assert_eq!(code, 0, "{stderr}");
    assert!(
        stderr.contains("jointly"),
        "the shared order is said: {stderr}"
    );
    let flags: Vec<&str> = stdout.split_whitespace().collect();
    let names: Vec<&str> = flags.iter().step_by(2).copied().collect();
    assert_eq!(names, ["--k2", "--h2", "--k4", "--h4", "--alpha"]);
    let mut args = vec!["response", "--t-end", "0.5"];
    args.extend(&flags);
    let (code, response, stderr) = cli(&args);
    assert_eq!(code, 0, "{stderr}");
    assert_eq!(response.lines().count(), 1 + 101);
    std::fs::remove_file(rear).unwrap();
}

#[test]
fn an_order_outside_the_cars_range_is_refused_with_the_range() {
    // K″ grows like ω^1.3: the Kelvin fit's α = 1.3 is no order the car accepts.
    let mut text = String::from("f_hz,storage_n_per_m,loss_n_per_m\n");
    for f in [0.5f64, 1.0, 2.0, 4.0, 8.0] {
        let w = std::f64::consts::TAU * f;
        let (re, im) = (1.3 * std::f64::consts::FRAC_PI_2).sin_cos();
        text.push_str(&format!(
            "{f},{},{}\n",
            20000.0 + 100.0 * w.powf(1.3) * im,
            100.0 * w.powf(1.3) * re
        ));
    }
    let file = data_file("steep.csv", &text);
    let (code, stdout, stderr) = cli(&["fit", "--data", &file, "--as", "front-tire", "--flags"]);
    assert_eq!(code, 2);
    assert!(stdout.is_empty());
    assert!(
        stderr.contains("β") && stderr.contains("(0, 1]"),
        "{stderr}"
    );
    assert_eq!(stderr.lines().count(), 1);
    std::fs::remove_file(file).unwrap();
}
