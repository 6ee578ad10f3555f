//! `fracride-cli`: the scriptable face of the solver. See `fracride-cli --help`.
//!
//! Every command, its flags and its help live in one table (`commands::COMMANDS`); the model
//! flags come from the parameter table, so the CLI, the app and the URL state accept the same
//! names and ranges. A usage error exits with status 2, a run-time failure with status 1, each
//! with one line on stderr.

#![forbid(unsafe_code)]

mod batch;
mod bench;
mod comfort;
mod commands;
mod equivalent;
mod error;
mod explore;
mod fit;
mod flags;
mod frequency;
mod help;
mod hysteresis;
mod load;
mod merge;
mod output;
mod response;
mod road;
mod studies;

use error::CliError;
use flags::Flags;
use std::io::Write;
use std::process::ExitCode;

/// Finds the command in the table, parses its flags and runs it, writing to stdout.
fn run(args: &[String]) -> Result<(), CliError> {
    let Some(first) = args.first() else {
        return Err(CliError::usage("no command given (see --help)"));
    };
    let stdout = std::io::stdout();
    let mut out = std::io::BufWriter::new(stdout.lock());
    match first.as_str() {
        "--help" | "-h" => write!(out, "{}", help::general_usage())?,
        "--version" | "-V" => writeln!(out, "fracride-cli {}", env!("CARGO_PKG_VERSION"))?,
        name => {
            let command = commands::find(name).ok_or_else(|| help::unknown_command(name))?;
            let rest = &args[1..];
            if rest.iter().any(|arg| arg == "--help" || arg == "-h") {
                write!(out, "{}", help::command_usage(command))?;
            } else {
                let mut flags = Flags::parse(command, rest)?;
                (command.run)(&mut flags, &mut out)?;
            }
        }
    }
    out.flush()?;
    Ok(())
}

fn main() -> ExitCode {
    let args: Result<Vec<String>, CliError> = std::env::args_os()
        .skip(1)
        .map(|arg| {
            arg.into_string()
                .map_err(|arg| CliError::usage(format!("argument {arg:?} is not valid UTF-8")))
        })
        .collect();
    match args.and_then(|args| run(&args)) {
        Ok(()) => ExitCode::SUCCESS,
        Err(error) => error.report(),
    }
}
