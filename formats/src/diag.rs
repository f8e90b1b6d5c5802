//! Positions, warnings and errors shared by every reader.

use std::fmt;

/// A place in a text file: 1-based line and 1-based column (in characters).
#[derive(
    Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, serde::Serialize, serde::Deserialize,
)]
pub struct Pos {
    /// 1-based line number.
    pub line: u32,
    /// 1-based column, counted in characters of the decoded text.
    pub column: u32,
}

impl Pos {
    /// A position from a 1-based line and column.
    pub fn new(line: u32, column: u32) -> Self {
        Pos { line, column }
    }
}

impl fmt::Display for Pos {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}:{}", self.line, self.column)
    }
}

/// Something wrong with a file that the reader could still use.
///
/// `code` is a short stable identifier (for example `"bom"`, `"latin1"`, `"trailing-data"`)
/// so that tools and tests can match on it; `message` is for people.
#[derive(Debug, Clone, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub struct Warning {
    /// Stable short identifier of the kind of problem.
    pub code: String,
    /// Where in the file, when the problem has a place.
    pub pos: Option<Pos>,
    /// What is wrong, for people.
    pub message: String,
}

impl Warning {
    /// A warning with a place.
    pub fn at(pos: Pos, code: &str, message: impl Into<String>) -> Self {
        Warning {
            code: code.to_string(),
            pos: Some(pos),
            message: message.into(),
        }
    }
    /// A warning about the file as a whole.
    pub fn file(code: &str, message: impl Into<String>) -> Self {
        Warning {
            code: code.to_string(),
            pos: None,
            message: message.into(),
        }
    }
}

impl fmt::Display for Warning {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.pos {
            Some(p) => write!(f, "{p}: warning: {}", self.message),
            None => write!(f, "warning: {}", self.message),
        }
    }
}

/// The first thing in a file that a reader could not use.
///
/// `Display` gives `line:column: message`; the caller prefixes the file name to make the
/// GNU form `file:line:column: error: message`.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{pos}: {message}")]
pub struct ParseError {
    /// Where the reader stopped.
    pub pos: Pos,
    /// What it expected and what it found.
    pub message: String,
}

impl ParseError {
    /// An error at a place.
    pub fn new(pos: Pos, message: impl Into<String>) -> Self {
        ParseError {
            pos,
            message: message.into(),
        }
    }
}

/// A record read from a file, with the warnings met on the way.
#[derive(Debug, Clone, PartialEq)]
pub struct Parsed<T> {
    /// The record.
    pub value: T,
    /// What was wrong but usable, in file order.
    pub warnings: Vec<Warning>,
}
