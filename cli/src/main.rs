//! `fracride-cli`: the scriptable face of the solver. See `fracride-cli --help`.
//!
//! Every command, its flags and its help are declared once, for clap (`commands`); the model
//! flags come from the parameter table (`model_flags`), so the CLI, the app and the URL state
//! accept the same names and ranges. Each handler receives its command's parsed flags. A usage
//! error exits with status 2, a run-time failure with status 1.

#![forbid(unsafe_code)]

mod batch;
mod bench;
mod comfort;
mod commands;
mod equivalent;
mod error;
mod explore;
mod fit;
mod frequency;
mod hysteresis;
mod load;
mod merge;
mod model_flags;
mod output;
mod response;
mod road;
mod studies;
mod suggest;

use commands::Command;
use error::CliError;
use std::io::Write;
use std::process::ExitCode;

/// Runs `command`, writing its result to `out`.
fn run(command: &Command, out: &mut dyn Write) -> Result<(), CliError> {
    match command {
        Command::Response(args) => response::response_csv(args, out),
        Command::Bump(args) => response::bump_csv(args, out),
        Command::Road(args) => road::road_json(args, out),
        Command::Frf(args) => frequency::frf_csv(args, out),
        Command::Modes(args) => frequency::modes_json(args, out),
        Command::Validate(args) => studies::validate_csv(args, out),
        Command::Comfort(args) => comfort::comfort_json(args, out),
        Command::Hysteresis(args) => hysteresis::hysteresis_csv(args, out),
        Command::Load(args) => load::load_csv(args, out),
        Command::Sdof(args) => load::sdof_csv(args, out),
        Command::Fit(args) => fit::fit_json(args, out),
        Command::Bench(args) => bench::bench_json(args, out),
        Command::Digest(args) => bench::digest_json(args, out),
        Command::Equivalent(args) => equivalent::equivalent_json(args, out),
        Command::Map(args) => explore::map_csv(args, out),
        Command::Pareto(args) => explore::pareto_csv(args, out),
        Command::Merge(args) => merge::merge_csv(args, out),
        Command::Study(args) => studies::study_csv(args, out),
        Command::Reproduce => studies::reproduce_markdown(out),
    }
}

fn main() -> ExitCode {
    let command = commands::parse();
    let stdout = std::io::stdout();
    let mut out = std::io::BufWriter::new(stdout.lock());
    let result = run(&command, &mut out).and_then(|()| Ok(out.flush()?));
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(error) => error.report(),
    }
}
