//! The random road through the commands: an undamped car's statistics are null with the
//! reason in every command that gives them, and a map's pixels are the `road` command's
//! exact RMS.

use crate::common::cli;
use fracride::analysis::comfort::random_road::in_range_statistics;
use fracride::{Params, RoadProfile};

/// The random road, the other parameters as given.
fn random(params: Params) -> Params {
    Params {
        road_profile: RoadProfile::Random,
        ..params
    }
}

#[test]
fn an_undamped_car_has_null_statistics_and_its_reason_in_every_command() {
    let undamped = random(Params {
        h1: 0.0,
        h2: 0.0,
        h3: 0.0,
        h4: 0.0,
        ..Params::default()
    });
    let reason = in_range_statistics(&undamped.check_ranges().unwrap())
        .unwrap_err()
        .to_string();
    // The commands: null with the reason, a note on stderr, exit 0.
    let flags = ["--h1", "0", "--h2", "0", "--h3", "0", "--h4", "0"];
    let (code, out, err) = cli(&[&["road", "--class", "C"][..], &flags].concat());
    assert_eq!(code, 0, "{err}");
    let json: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(json["unbounded"], reason.as_str());
    for output in json["outputs"].as_array().unwrap() {
        assert!(output["exact_rms"].is_null() && output["exact_rms_error_estimate"].is_null());
    }
    assert!(err.contains(&reason), "{err}");
    let (code, out, err) = cli(&[
        &[
            "map",
            "--road",
            "random",
            "--x",
            "alpha:0.5:1:2",
            "--y",
            "speed-kmh:50:100:2",
        ][..],
        &["--metric", "awz-rms"],
        &flags,
    ]
    .concat());
    assert_eq!(code, 0, "{err}");
    assert!(
        out.lines()
            .filter(|line| !line.starts_with('#'))
            .skip(1)
            .all(|line| line.ends_with(',')),
        "{out}"
    );
    assert!(err.contains(&reason), "{err}");
    let (code, out, err) = cli(&[
        &["pareto", "--road", "random", "--design", "alpha:0.5:1:2"][..],
        &["--design", "k2=k4:20000:30000:2"],
        &flags,
    ]
    .concat());
    assert_eq!(code, 0, "{err}");
    assert!(err.contains("unbounded"), "{err}");
    assert!(
        out.lines()
            .filter(|line| !line.starts_with('#'))
            .skip(1)
            .all(|line| !line.contains("inf")),
        "{out}"
    );
    let (code, out, err) = cli(&[&["equivalent", "--road", "random"][..], &flags].concat());
    assert_eq!(code, 0, "{err}");
    let json: serde_json::Value = serde_json::from_str(&out).unwrap();
    let random = &json["metrics"]["fractional"]["random_road"];
    assert!(random["awz_rms_mps2"].is_null(), "{random}");
    assert!(random["unbounded"].as_str().unwrap().contains("undamped"));
}

#[test]
fn a_maps_pixels_are_the_road_commands_exact_rms() {
    // And with the `road` command, at the lightly damped corner and the paper's order.
    let (_, out, _) = cli(&[
        "map",
        "--road",
        "random",
        "--x",
        "alpha:0.05:0.5:2",
        "--y",
        "h2=h4:100:2000:2",
        "--metric",
        "awz-rms",
    ]);
    for line in out.lines().filter(|line| !line.starts_with('#')).skip(1) {
        let fields: Vec<&str> = line.split(',').collect();
        let (_, road, _) = cli(&[
            "road", "--alpha", fields[0], "--h2", fields[1], "--h4", fields[1],
        ]);
        let json: serde_json::Value = serde_json::from_str(&road).unwrap();
        let awz = json["outputs"]
            .as_array()
            .unwrap()
            .iter()
            .find(|row| row["output"] == "awz")
            .unwrap()["exact_rms"]
            .as_f64()
            .unwrap();
        assert_eq!(fields[2].parse::<f64>().unwrap(), awz, "{line}");
    }
}
