//! The error a subcommand ends with, and its exit status.

use std::fmt;
use std::path::Path;

/// A failed run. `Display` is the whole message, already in `file:line:column: error: ...`
/// form where the failure has a place.
#[derive(Debug)]
pub struct CliError {
    message: String,
    code: u8,
}

impl CliError {
    /// A complete message and its exit status.
    fn with_code(message: String, code: u8) -> Self {
        CliError { message, code }
    }
    /// The input or the run failed (exit 1).
    pub fn failed(message: impl Into<String>) -> Self {
        CliError {
            message: message.into(),
            code: 1,
        }
    }
    /// The command line was wrong (exit 2).
    pub fn usage(message: impl Into<String>) -> Self {
        CliError {
            message: format!("error: {}", message.into()),
            code: 2,
        }
    }
    /// The command line asked a file for something it cannot do (exit 2):
    /// `file: error: message`.
    pub fn usage_in(path: &Path, message: impl fmt::Display) -> Self {
        CliError {
            message: format!("{}: error: {message}", path.display()),
            code: 2,
        }
    }
    /// A parse error in a file: `file:line:column: error: message`.
    pub fn parse(path: &Path, err: &candela_formats::ParseError) -> Self {
        CliError::failed(format!(
            "{}:{}:{}: error: {}",
            path.display(),
            err.pos.line,
            err.pos.column,
            err.message
        ))
    }
    /// A failure tied to a file but no place in it: `file: error: message`.
    pub fn in_file(path: &Path, message: impl fmt::Display) -> Self {
        CliError::failed(format!("{}: error: {message}", path.display()))
    }
    /// An I/O failure on a file.
    pub fn io(path: &Path, err: &std::io::Error) -> Self {
        CliError::failed(format!("{}: error: {err}", path.display()))
    }
    /// The exit status.
    pub fn exit_code(&self) -> u8 {
        self.code
    }
}

impl From<&crate::input::LoadError> for CliError {
    fn from(e: &crate::input::LoadError) -> Self {
        use crate::input::LoadError;
        let line = crate::util::gnu_line(e.file(), e.pos(), "error", &e.message());
        match e {
            LoadError::SymmetryNotApplicable { .. } => CliError::with_code(line, 2),
            _ => CliError::with_code(line, 1),
        }
    }
}

impl From<crate::input::LoadError> for CliError {
    fn from(e: crate::input::LoadError) -> Self {
        CliError::from(&e)
    }
}

impl From<&crate::pipeline::SettingsError> for CliError {
    fn from(e: &crate::pipeline::SettingsError) -> Self {
        use crate::pipeline::settings::Origin;
        match &e.origin {
            Origin::Flag(name) => CliError::with_code(format!("error: {name}: {}", e.message), 2),
            Origin::Scene { file, pos, key } => CliError::with_code(
                crate::util::gnu_line(file, *pos, "error", &format!("{key}: {}", e.message)),
                1,
            ),
        }
    }
}

impl From<crate::pipeline::PipelineError> for CliError {
    fn from(e: crate::pipeline::PipelineError) -> Self {
        use crate::pipeline::PipelineError as P;
        use crate::util::gnu_line;
        match &e {
            P::Scene(s) => CliError::with_code(gnu_line(&s.file, s.pos, "error", &s.message), 1),
            P::Load(l) => CliError::from(l),
            P::Settings(s) => CliError::from(s),
            P::Stale { file, .. } => {
                // The message after the file name, with one "error:".
                let text = e.to_string();
                let what = text
                    .strip_prefix(&format!("{}: ", file.display()))
                    .unwrap_or(&text);
                CliError::with_code(gnu_line(file, None, "error", what), 1)
            }
            P::InFile { file, pos, message } => {
                CliError::with_code(gnu_line(file, *pos, "error", message), 1)
            }
        }
    }
}

impl fmt::Display for CliError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message)
    }
}

impl std::error::Error for CliError {}
