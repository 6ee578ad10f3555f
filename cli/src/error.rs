//! The two ways a command fails, and which library errors fall into which.
//!
//! The split is the exit status: a usage error (status 2) means the command line must change; a
//! run-time failure (status 1) means the same command line could succeed another time or on
//! another machine (a full disk, a forbidden directory) or that the solver itself failed.

use fracride::analysis::damping::hysteresis::HysteresisError;
use fracride::analysis::frequency::frf::FrfError;
use fracride::analysis::recompute::AnalysisError;
use fracride::analysis::response::SolveError;
use fracride::ParamError;
use std::process::ExitCode;

/// Why a command did not finish; each kind is printed as one line on stderr.
#[derive(Debug)]
pub enum CliError {
    /// Unknown command or flag, a bad value, an out-of-range parameter, a missing argument.
    Usage(String),
    /// A computation that failed, or an I/O error.
    Runtime(String),
    /// The reader of the output went away (`fracride-cli response | head`): nothing is wrong,
    /// so the command stops quietly, as the Unix tools do.
    OutputClosed,
}

impl CliError {
    /// A usage error from any message.
    pub fn usage(message: impl Into<String>) -> Self {
        Self::Usage(message.into())
    }

    /// A run-time failure from any message.
    pub fn runtime(message: impl Into<String>) -> Self {
        Self::Runtime(message.into())
    }

    /// Prints the one-line message and gives the exit status.
    pub fn report(&self) -> ExitCode {
        match self {
            Self::Usage(message) => {
                eprintln!("error: {message}");
                ExitCode::from(2)
            }
            Self::Runtime(message) => {
                eprintln!("error: {message}");
                ExitCode::from(1)
            }
            Self::OutputClosed => ExitCode::SUCCESS,
        }
    }
}

impl From<ParamError> for CliError {
    fn from(error: ParamError) -> Self {
        Self::usage(error.to_string())
    }
}

impl From<HysteresisError> for CliError {
    fn from(error: HysteresisError) -> Self {
        Self::usage(error.to_string())
    }
}

/// A bad grid or bad parameters come from the command line; nothing else can fail here.
impl From<FrfError> for CliError {
    fn from(error: FrfError) -> Self {
        Self::usage(error.to_string())
    }
}

/// Invalid parameters are the user's; a road without a transform or a non-finite inversion is
/// the solver's failure.
impl From<SolveError> for CliError {
    fn from(error: SolveError) -> Self {
        match error {
            SolveError::InvalidParams(_) => Self::usage(error.to_string()),
            _ => Self::runtime(error.to_string()),
        }
    }
}

impl From<AnalysisError> for CliError {
    fn from(error: AnalysisError) -> Self {
        match error {
            AnalysisError::Solve(error) => error.into(),
            AnalysisError::Frf(error) => error.into(),
        }
    }
}

/// A command line clap refuses, read back from a file (a batch file's manifest): the first
/// line of clap's message.
impl From<clap::Error> for CliError {
    fn from(error: clap::Error) -> Self {
        let message = error.to_string();
        let first_line = message.lines().next().unwrap_or_default();
        Self::usage(first_line.trim_start_matches("error: "))
    }
}

impl From<std::io::Error> for CliError {
    fn from(error: std::io::Error) -> Self {
        if error.kind() == std::io::ErrorKind::BrokenPipe {
            return Self::OutputClosed;
        }
        Self::runtime(error.to_string())
    }
}

impl From<serde_json::Error> for CliError {
    fn from(error: serde_json::Error) -> Self {
        Self::runtime(error.to_string())
    }
}
