//! Scene errors in GNU form (`file:line:column: error: message`) and byte-offset positions.

use std::fmt;
use std::ops::Range;
use std::path::{Path, PathBuf};

pub use candela_formats::Pos;

/// The first problem that stopped a scene from loading.
///
/// `Display` gives `file:line:column: error: message` when the problem has a place in the
/// file, else `file: error: message`. `file` is the scene file, or an OBJ/MTL file it names.
#[derive(Debug, Clone, PartialEq)]
pub struct SceneError {
    /// The file the problem is in.
    pub file: PathBuf,
    /// Where in that file, when known.
    pub pos: Option<Pos>,
    /// What is wrong, for people.
    pub message: String,
}

impl SceneError {
    /// An error at a place in `file`.
    pub fn at(file: &Path, pos: Pos, message: impl Into<String>) -> Self {
        SceneError {
            file: file.to_path_buf(),
            pos: Some(pos),
            message: message.into(),
        }
    }
    /// An error about `file` as a whole.
    pub fn file(file: &Path, message: impl Into<String>) -> Self {
        SceneError {
            file: file.to_path_buf(),
            pos: None,
            message: message.into(),
        }
    }
}

impl fmt::Display for SceneError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.pos {
            Some(p) => write!(
                f,
                "{}:{}:{}: error: {}",
                self.file.display(),
                p.line,
                p.column,
                self.message
            ),
            None => write!(f, "{}: error: {}", self.file.display(), self.message),
        }
    }
}

impl std::error::Error for SceneError {}

/// The 1-based line and column (in characters) of byte `offset` in `text`.
pub fn pos_of(text: &str, offset: usize) -> Pos {
    let offset = offset.min(text.len());
    let mut line = 1u32;
    let mut line_start = 0usize;
    for (i, b) in text.as_bytes()[..offset].iter().enumerate() {
        if *b == b'\n' {
            line += 1;
            line_start = i + 1;
        }
    }
    // A span may start inside a multi-byte character only if the text is not UTF-8 aligned
    // there; step back to a boundary so the slice below cannot panic.
    let mut end = offset;
    while !text.is_char_boundary(end) {
        end -= 1;
    }
    let column = text[line_start..end].chars().count() as u32 + 1;
    Pos { line, column }
}

/// A scene that loads but is odd (an object outside the room, a material library that
/// cannot be read): which file, where, and what. `Display` gives the GNU form.
#[derive(Debug, Clone, PartialEq)]
pub struct SceneWarning {
    /// The scene or OBJ file it is about.
    pub file: PathBuf,
    /// Where in it, when a value is to blame.
    pub pos: Option<Pos>,
    /// What is odd.
    pub message: String,
}

impl fmt::Display for SceneWarning {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}:", self.file.display())?;
        if let Some(p) = self.pos {
            write!(f, "{}:{}:", p.line, p.column)?;
        }
        write!(f, " warning: {}", self.message)
    }
}

/// Turns spans of one text into positioned errors.
pub(crate) struct Ctx<'a> {
    pub text: &'a str,
    pub file: &'a Path,
}

impl Ctx<'_> {
    /// An error at the start of `span`.
    pub fn err(&self, span: Range<usize>, message: impl Into<String>) -> SceneError {
        SceneError::at(self.file, pos_of(self.text, span.start), message)
    }
    /// A warning at the start of `span`.
    pub fn warn(&self, span: Range<usize>, message: impl fmt::Display) -> SceneWarning {
        SceneWarning {
            file: self.file.to_path_buf(),
            pos: Some(pos_of(self.text, span.start)),
            message: message.to_string(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    #[test]
    fn offsets_become_lines_and_columns() {
        let t = "ab\ncdé\nf";
        assert_eq!(pos_of(t, 0), Pos::new(1, 1));
        assert_eq!(pos_of(t, 3), Pos::new(2, 1));
        assert_eq!(pos_of(t, 7), Pos::new(2, 4));
        assert_eq!(pos_of(t, 8), Pos::new(3, 1));
    }
}
