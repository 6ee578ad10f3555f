//! A problem with measured data, located by file, line and column: what the reading of a
//! table and the reduction of a rig test both report.

use std::fmt;

/// A problem with the data, located by file, line and column.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct DataError {
    /// The file's name.
    pub source: String,
    /// The line of the file (1 is the first), when one line is at fault.
    pub line: Option<usize>,
    /// The column at fault.
    pub column: String,
    /// What is wrong and what is valid.
    pub message: String,
}

impl fmt::Display for DataError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.line {
            Some(line) => write!(
                f,
                "{}: line {line}, column {}: {}",
                self.source, self.column, self.message
            ),
            None => write!(
                f,
                "{}: column {}: {}",
                self.source, self.column, self.message
            ),
        }
    }
}

impl std::error::Error for DataError {}

/// A cell's location, for the errors.
pub(super) struct Location<'a> {
    pub source: &'a str,
    pub line: Option<usize>,
    pub column: &'a str,
}

impl Location<'_> {
    pub fn error(&self, message: impl Into<String>) -> DataError {
        DataError {
            source: self.source.to_owned(),
            line: self.line,
            column: self.column.to_owned(),
            message: message.into(),
        }
    }
}
