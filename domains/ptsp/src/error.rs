//! The crate's error type.

use rhea_core::Location;

/// Why a map could not be read, generated or turned into a game.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[non_exhaustive]
pub enum PtspError {
    /// The map text is malformed; displays as `file:line:col: what was expected`.
    #[error("{location}: {message}")]
    Parse {
        /// Where the problem is.
        location: Location,
        /// What was expected; lowercase, no trailing period.
        message: String,
    },
    /// A map, generator or game parameter is out of range.
    #[error("{0}")]
    Invalid(String),
}

impl PtspError {
    pub(crate) fn parse(file: &str, line: usize, column: usize, message: impl Into<String>) -> PtspError {
        PtspError::Parse { location: Location { file: file.to_string(), line, column }, message: message.into() }
    }
}
