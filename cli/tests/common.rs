//! Running the CLI, and what several test modules share.

use std::path::{Path, PathBuf};
use std::process::Command;

/// The CLI's binary, built by cargo for these tests.
pub fn cli_binary() -> &'static str {
    env!("CARGO_BIN_EXE_fracride-cli")
}

/// The repository's top folder (the example data are in `assets/data`).
pub fn repository() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("the CLI's package is a folder of the repository")
        .to_owned()
}

/// Runs the CLI with `args`: its exit status, standard output and standard error.
pub fn cli(args: &[&str]) -> (i32, String, String) {
    let output = Command::new(cli_binary())
        .args(args)
        .output()
        .expect("the CLI runs");
    (
        output.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&output.stdout).into_owned(),
        String::from_utf8_lossy(&output.stderr).into_owned(),
    )
}

/// The largest `|a − b|` from index `first` on, relative to the largest `|b|` there.
pub fn relative_max_error(a: &[f64], b: &[f64], first: usize) -> f64 {
    let peak = b.iter().skip(first).fold(0.0_f64, |m, v| m.max(v.abs()));
    let error = a
        .iter()
        .zip(b)
        .skip(first)
        .fold(0.0_f64, |m, (x, y)| m.max((x - y).abs()));
    error / peak
}

/// Checks that `stderr` is clap's refusal of a command line: its first line `error: …`
/// containing `needle`, and the pointer to the help last.
pub fn assert_refused_by_clap(stderr: &str, needle: &str) {
    let first = stderr.lines().next().unwrap_or_default();
    assert!(first.starts_with("error: "), "{stderr}");
    assert!(stderr.contains(needle), "{needle}: {stderr}");
    assert_eq!(
        stderr.lines().last(),
        Some("For more information, try '--help'."),
        "{stderr}"
    );
}
