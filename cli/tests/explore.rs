//! `map`, `pareto` and `merge` as a script sees them: rows, headers, shards, bad input.

use crate::common::cli;

#[test]
fn map_writes_one_row_per_pixel_x_outer_with_the_ends_included() {
    let (code, stdout, _) = cli(&[
        "map",
        "--x",
        "speed-kmh:20:150:3",
        "--y",
        "wavelength:0.5:20:4",
        "--log-y",
    ]);
    assert_eq!(code, 0);
    // The CSV between the manifest and the end line (comment lines, `#` first).
    let lines: Vec<&str> = stdout
        .lines()
        .filter(|line| !line.starts_with('#'))
        .collect();
    assert_eq!(lines[0], "speed-kmh,wavelength,zc-amplitude");
    assert_eq!(lines.len(), 1 + 12);
    assert!(lines[1].starts_with("20,0.5,"));
    assert!(lines[4].starts_with("20,20,"));
    assert!(lines[5].starts_with("85,0.5,"));
    assert!(lines[12].starts_with("150,20,"));
    // Log spacing: 0.5, 0.5·40^(1/3) = 1.71, 0.5·40^(2/3) = 5.85, 20.
    let second: f64 = lines[2].split(',').nth(1).unwrap().parse().unwrap();
    assert!((second - 0.5 * 40f64.powf(1.0 / 3.0)).abs() < 1e-12);
    // The value is the steady zc amplitude that `modes` and the studies use: at 85 km/h on
    // 0.5 m the excitation is 47 Hz, far beyond the window's sampling; no hole.
    assert!(lines.iter().skip(1).all(|line| !line.ends_with(',')));
}

fn write_temp(name: &str, text: &str) -> String {
    let path = std::env::temp_dir().join(name);
    std::fs::write(&path, text).unwrap();
    path.to_str().unwrap().to_owned()
}

#[test]
fn merged_shards_equal_the_unsharded_output_byte_for_byte() {
    let map = [
        "map",
        "--x",
        "alpha:0.1:1:7",
        "--y",
        "k2=k4:10000:90000:5",
        "--metric",
        "travel1-amplitude",
    ];
    let (code, whole, _) = cli(&[&map[..], &["--threads", "1"]].concat());
    assert_eq!(code, 0);
    let (_, threaded, _) = cli(&[&map[..], &["--threads", "3"]].concat());
    assert_eq!(threaded, whole);
    let mut files = Vec::new();
    for shard in ["2/3", "0/3", "1/3"] {
        let (code, part, _) = cli(&[&map[..], &["--shard", shard]].concat());
        assert_eq!(code, 0);
        files.push(write_temp(
            &format!("fracride-map-shard-{}.csv", &shard[..1]),
            &part,
        ));
    }
    let (code, merged, stderr) = cli(&[
        &["merge"][..],
        &files.iter().map(String::as_str).collect::<Vec<_>>(),
    ]
    .concat());
    assert_eq!(code, 0, "{stderr}");
    assert_eq!(merged, whole);

    let pareto = [
        "pareto",
        "--road",
        "random",
        "--design",
        "alpha:0.2:1:3",
        "--design",
        "h2=h4:1000:9000:4",
        "--objectives",
        "awz-rms,tire-load1-rms,travel1-rms",
    ];
    let (code, whole, stderr) = cli(&pareto);
    assert_eq!(code, 0, "{stderr}");
    let lines: Vec<&str> = whole
        .lines()
        .filter(|line| !line.starts_with('#'))
        .collect();
    assert_eq!(
        lines[0],
        "alpha,h2,h4,awz-rms,tire-load1-rms,travel1-rms,pareto"
    );
    assert_eq!(lines.len(), 1 + 12);
    assert!(lines.iter().skip(1).any(|line| line.ends_with(",1")));
    let mut files = Vec::new();
    for shard in ["1/2", "0/2"] {
        let (_, part, _) = cli(&[&pareto[..], &["--shard", shard]].concat());
        files.push(write_temp(
            &format!("fracride-pareto-shard-{}.csv", &shard[..1]),
            &part,
        ));
    }
    let (code, merged, _) = cli(&[
        &["merge"][..],
        &files.iter().map(String::as_str).collect::<Vec<_>>(),
    ]
    .concat());
    assert_eq!(code, 0);
    assert_eq!(merged, whole);
}

#[test]
fn bad_maps_exit_2_with_one_line_naming_the_problem() {
    for (args, expected) in [
        (
            &["map", "--x", "speed:1:2:3"][..],
            "unknown parameter 'speed'",
        ),
        (
            &["map", "--metric", "bounce"][..],
            "unknown metric 'bounce'",
        ),
        (&["map", "--metric", "awz-rms"][..], "--road random"),
        (&["map", "--x", "alpha:0.1:1:1"][..], "[2, 100000]"),
        (&["map", "--x", "alpha:1:0.1:3"][..], "less than"),
        (&["map", "--x", "alpha:0.1:3:3"][..], "(0, 1]"),
        (
            &[
                "map",
                "--x",
                "speed-kmh:1:100:5000",
                "--y",
                "wavelength:1:10:5000",
            ][..],
            "10000000",
        ),
        (&["map", "--shard", "3/3"][..], "0 ≤ I < N"),
        (&["map", "--shard", "0/0"][..], "0 ≤ I < N"),
        (
            &["map", "--out", "/nonexistent-folder/map.csv"][..],
            "the folder '/nonexistent-folder' does not exist",
        ),
        (&["map", "--threads", "0"][..], "[1, 256]"),
        (&["pareto", "--objectives", "awz-rms"][..], "2 or 3"),
    ] {
        let (code, stdout, stderr) = cli(args);
        assert_eq!(code, 2, "{args:?}: {stderr}");
        assert!(stdout.is_empty(), "{args:?}");
        assert_eq!(stderr.lines().count(), 1, "{args:?}: {stderr}");
        assert!(stderr.contains(expected), "{args:?}: {stderr}");
    }
    // A merge of no files is clap's refusal: the missing argument named.
    let (code, stdout, stderr) = cli(&["merge"]);
    assert_eq!(code, 2);
    assert!(stdout.is_empty());
    crate::common::assert_refused_by_clap(&stderr, "<FILE>...");
    // The window's checks do not apply: a dt too coarse for the excitation is no error here.
    let (code, _, stderr) = cli(&[
        "map",
        "--x",
        "speed-kmh:100:150:2",
        "--y",
        "wavelength:0.5:1:2",
        "--dt",
        "0.1",
    ]);
    assert_eq!(code, 0, "{stderr}");
}

#[test]
fn list_metrics_names_each_metric_with_its_unit_and_road() {
    let (code, stdout, _) = cli(&["map", "--list-metrics"]);
    assert_eq!(code, 0);
    for key in [
        "zc-amplitude",
        "theta-amplitude",
        "av-steady",
        "awz-steady",
        "tire-load1-ratio",
        "awz-rms",
        "zca-rms",
        "travel1-rms",
        "travel2-rms",
        "tire-load1-rms",
        "tire-load2-rms",
        "iso-total-rms",
    ] {
        let line = stdout
            .lines()
            .find(|line| line.starts_with(&format!("{key} ")))
            .unwrap_or_else(|| panic!("{key}"));
        let road = if key.ends_with("-rms") {
            "random"
        } else {
            "sine"
        };
        assert!(line.contains(road), "{line}");
    }
    let (_, bench, _) = cli(&["bench", "--runs", "1", "--t-end", "1"]);
    let json: serde_json::Value = serde_json::from_str(&bench).unwrap();
    assert!(json["map_steady_128x128_median_ms"].as_f64().unwrap() > 0.0);
    assert!(json["map_random_32x32_median_ms"].as_f64().unwrap() > 0.0);
}
