//! `equivalent` and `--damper`: the viscous car matching the fractional one, and the
//! Oustaloup car, through the commands that solve.

use crate::common::{cli, relative_max_error};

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
