//! The CLI's side of loading: the `--symmetry` flag and thin wrappers over
//! [`crate::input::load`] that turn its [`LoadError`] into a [`CliError`].

use std::path::Path;

use candela_formats::Warning;

use super::CliError;
pub use crate::input::{InputFormat, LoadError, Loaded, format_of_extension, sniff};
use crate::photometry;

/// `--symmetry` of `convert` and `plot`: the symmetry a goniophotometer log is given, or
/// `auto` to detect it ([`crate::photometry::from_gonio`], step 4). Forcing one averages
/// each set of mirror-image planes into the stored plane: `rotational` averages every
/// plane, `quadrant` averages C, 180 - C, 180 + C and 360 - C into C (0..90), and `none`
/// keeps every measured plane as it is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, clap::ValueEnum)]
pub enum SymmetryArg {
    /// Detect within the tolerance (the default).
    #[default]
    Auto,
    /// No symmetry: keep every plane.
    None,
    /// Rotational about the vertical axis.
    Rotational,
    /// Symmetric about the C0-C180 plane.
    #[value(name = "c0-c180")]
    C0C180,
    /// Symmetric about the C90-C270 plane.
    #[value(name = "c90-c270")]
    C90C270,
    /// Symmetric about both.
    Quadrant,
}

impl SymmetryArg {
    /// The forced symmetry, `None` for `auto`.
    pub fn forced(self) -> Option<photometry::Symmetry> {
        use photometry::Symmetry as S;
        match self {
            SymmetryArg::Auto => Option::None,
            SymmetryArg::None => Some(S::None),
            SymmetryArg::Rotational => Some(S::Rotational),
            SymmetryArg::C0C180 => Some(S::C0C180),
            SymmetryArg::C90C270 => Some(S::C90C270),
            SymmetryArg::Quadrant => Some(S::Quadrant),
        }
    }
}

/// How to load: options that only some formats use.
#[derive(Debug, Clone, Copy, Default)]
pub struct LoadOptions {
    /// For goniophotometer logs: force this symmetry (`auto` detects). A forced symmetry
    /// on any other input is a usage error (exit 2): an IES or LDT file states its own
    /// symmetry, and silently ignoring the flag would hide a mistake.
    pub symmetry: SymmetryArg,
}

/// One warning in GNU form: `file:line:column: warning: ...` or `file: warning: ...`.
pub fn format_warning(path: &Path, w: &Warning) -> String {
    crate::util::gnu_line(path, w.pos, "warning", &w.message)
}

/// Load a path, choosing the format by extension or content.
pub fn load(path: &Path) -> Result<Loaded, CliError> {
    load_as(path, None)
}

/// Load a path as a given format (or by extension / content when `None`).
pub fn load_as(path: &Path, format: Option<InputFormat>) -> Result<Loaded, CliError> {
    let options = crate::input::LoadOptions {
        format,
        symmetry: None,
    };
    crate::input::load(path, &options).map_err(|e| CliError::from(&e))
}

/// Load a path (format by extension or content) with options.
pub fn load_with(path: &Path, options: &LoadOptions) -> Result<Loaded, CliError> {
    let options = crate::input::LoadOptions {
        format: None,
        symmetry: options.symmetry.forced(),
    };
    crate::input::load(path, &options).map_err(|e| CliError::from(&e))
}
