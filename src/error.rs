//! The library's error type: every failure names the file and the element that caused it.

use std::path::PathBuf;

/// What went wrong, with enough location to find it in the input.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// The input file is malformed or uses something snell does not support.
    /// `element` is a JSON path, a `node 3` / `accessor 7` style index, or `line 12`.
    #[error("{}: {element}: {message}", file.display())]
    BadInput {
        file: PathBuf,
        element: String,
        message: String,
    },
    /// A file could not be read or written.
    #[error("{}: {err}", file.display())]
    Io { file: PathBuf, err: std::io::Error },
    /// A command-line value or combination that cannot be honoured.
    #[error("{0}")]
    Usage(String),
    /// Anything else (output encoding, internal limits).
    #[error("{0}")]
    Other(String),
}

impl Error {
    /// Shorthand for [`Error::BadInput`].
    pub fn bad(
        file: impl Into<PathBuf>,
        element: impl Into<String>,
        message: impl Into<String>,
    ) -> Self {
        Error::BadInput {
            file: file.into(),
            element: element.into(),
            message: message.into(),
        }
    }

    /// Shorthand for [`Error::Io`].
    pub fn io(file: impl Into<PathBuf>, source: std::io::Error) -> Self {
        Error::Io {
            file: file.into(),
            err: source,
        }
    }

    /// Whether this error is the user's input (exit code 2) rather than an environment failure (1).
    /// A file that does not exist counts as input: the user named it.
    pub fn is_bad_input(&self) -> bool {
        match self {
            Error::BadInput { .. } | Error::Usage(_) => true,
            Error::Io { err, .. } => err.kind() == std::io::ErrorKind::NotFound,
            Error::Other(_) => false,
        }
    }
}

/// Result with the library's [`Error`].
pub type Result<T> = std::result::Result<T, Error>;
