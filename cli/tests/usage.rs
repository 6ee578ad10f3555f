//! The CLI as a script sees it: help, version, and the exit statuses (2 for a usage error, 1
//! for a run-time failure, each with its message on stderr; 0 and no message when the reader
//! of the output goes away).

use crate::common::{cli, cli_binary};
use std::process::Command;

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
        (
            &["road", "--class", "Z"],
            "--road-class = 'Z' is not a valid ISO 8608 class",
        ),
        (&["bump", "--t-end", "0.1"], "needs t-end of at least"),
        (&["modes", "--locus", "gamma"], "--locus = 'gamma'"),
        (&["study", "nonsense"], "unknown study 'nonsense'"),
    ] {
        let (code, stdout, stderr) = cli(args);
        assert_eq!(code, 2, "{args:?}");
        assert!(stdout.is_empty(), "{args:?}");
        assert_eq!(stderr.lines().count(), 1, "{args:?}: {stderr}");
        assert!(stderr.contains(needle), "{args:?}: {stderr}");
    }
}

/// What clap refuses before a command runs: its message names the flag, command or
/// argument, and ends with the pointer to the help.
#[test]
fn a_command_line_clap_refuses_exits_2_naming_what_is_wrong() {
    for (args, needle) in [
        (
            &["response", "--bogus", "1"][..],
            "unexpected argument '--bogus'",
        ),
        (&["nonsense"], "unrecognized subcommand 'nonsense'"),
        (&[], "requires a subcommand"),
        (
            &["study"],
            "required arguments were not provided:\n  <NAME>",
        ),
        (&["help", "nonsense"], "unrecognized subcommand 'nonsense'"),
        (
            &["response", "--t-end"],
            "a value is required for '--t-end <X>'",
        ),
        (&["response", "--iso"], "unexpected argument '--iso'"),
        (
            &["validate", "--alpha", "0.5"],
            "unexpected argument '--alpha'",
        ),
        (
            &["modes", "--shapes=yes"],
            "unexpected value 'yes' for '--shapes'",
        ),
        (
            &["frf", "--points", "5", "--points", "6"],
            "'--points <N>' cannot be used multiple times",
        ),
        (&["hysteresis", "--k", "1"], "not provided:\n  --c <C>"),
        (&["response", "extra"], "unexpected argument 'extra'"),
    ] {
        let (code, stdout, stderr) = cli(args);
        assert_eq!(code, 2, "{args:?}");
        assert!(stdout.is_empty(), "{args:?}");
        crate::common::assert_refused_by_clap(&stderr, needle);
    }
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
    &["fit", "--data", "../assets/data/fractional-damper.csv"],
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
        .skip_while(|line| *line != "Commands:")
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
        "Usage:",
        "MODEL FLAGS",
        "--alpha",
        "EXIT STATUS",
        "frf         CSV f_hz and |H|",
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
        "--f-min <HZ>",
        "--f-max <HZ>",
        "--points <N>",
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
    // The required flags are in the usage line, without brackets.
    assert!(hysteresis.contains("Usage: fracride-cli hysteresis [OPTIONS] --k <N/M> --c <C>"));
    assert!(
        !hysteresis.contains("MODEL FLAGS"),
        "hysteresis takes no model flags"
    );
    let (code, study, _) = cli(&["study", "--help"]);
    assert_eq!(code, 0);
    assert!(study.contains("Usage: fracride-cli study [OPTIONS] [NAME]"));
    assert!(study.contains("--rear-input <paper|delayed>") && study.contains("--list"));
}

#[test]
fn an_unknown_flag_or_command_suggests_the_closest() {
    for (args, suggestion) in [
        (
            &["response", "--alpah", "0.5"][..],
            "a similar argument exists: '--alpha'",
        ),
        (
            &["frf", "--point", "5"],
            "a similar argument exists: '--points'",
        ),
        (
            &["modes", "--shape"],
            "a similar argument exists: '--shapes'",
        ),
        (&["respnse"], "a similar subcommand exists: 'response'"),
    ] {
        let (code, stdout, stderr) = cli(args);
        assert_eq!(code, 2, "{args:?}");
        assert!(stdout.is_empty());
        crate::common::assert_refused_by_clap(&stderr, suggestion);
    }
    // clap's likeness (Jaro) finds `--b` in `--bogus`: a name like no flag's at all.
    let (code, _, stderr) = cli(&["response", "--xyzzy", "1"]);
    assert_eq!(code, 2);
    assert!(!stderr.contains("similar"), "{stderr}");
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
    let mut child = Command::new(cli_binary())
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
