//! Why a pipeline run failed, as data: the CLI (`cli/error.rs`) turns it into one
//! `file:line:column: error: ...` line and an exit status.

use std::path::{Path, PathBuf};

use candela_formats::Pos;

use super::settings::SettingsError;
use crate::input::LoadError;
use crate::scene::SceneError;

/// A failed `solve` or `render` run.
#[derive(Debug, thiserror::Error)]
pub enum PipelineError {
    /// The scene file (or an OBJ/MTL file it names) did not load.
    #[error(transparent)]
    Scene(#[from] SceneError),
    /// A luminaire's photometric file did not load.
    #[error(transparent)]
    Load(#[from] LoadError),
    /// A setting (flag or scene value) is wrong.
    #[error(transparent)]
    Settings(#[from] SettingsError),
    /// A dump given to `--from` was computed from other inputs than this run's.
    #[error("{}: the dump was computed from another scene: {} changed; dump it again from this scene", file.display(), changed.join(", "))]
    Stale {
        /// The dump's fingerprint file.
        file: PathBuf,
        /// What changed, in the words of the scene file.
        changed: Vec<String>,
    },
    /// A failure tied to a file, with a place in it when known: a stage that cannot run on
    /// this scene, a dump that does not read back, an output that cannot be encoded.
    #[error("{}{}: {message}", file.display(), pos.map(|p| format!(":{}:{}", p.line, p.column)).unwrap_or_default())]
    InFile {
        /// The file.
        file: PathBuf,
        /// Where in it, when known.
        pos: Option<Pos>,
        /// What is wrong.
        message: String,
    },
}

impl PipelineError {
    /// A failure about `file` as a whole.
    pub fn in_file(file: &Path, message: impl std::fmt::Display) -> Self {
        PipelineError::InFile {
            file: file.to_path_buf(),
            pos: None,
            message: message.to_string(),
        }
    }
    /// A failure at a place in `file`.
    pub fn at(file: &Path, pos: Pos, message: impl std::fmt::Display) -> Self {
        PipelineError::InFile {
            file: file.to_path_buf(),
            pos: Some(pos),
            message: message.to_string(),
        }
    }
}

/// Something wrong but usable, met during a run: a reader's warning about a luminaire
/// file, a scene warning, or the gate's note that its stop came early.
#[derive(Debug, Clone, PartialEq)]
pub struct RunWarning {
    /// The file it is about (`None` for the run as a whole).
    pub file: Option<PathBuf>,
    /// Where in the file.
    pub pos: Option<Pos>,
    /// What is wrong.
    pub message: String,
}

impl RunWarning {
    /// The GNU form: `file:line:column: warning: ...` (or the bare message for a warning
    /// about the run as a whole; a text already in GNU form is kept as it is).
    pub fn to_line(&self) -> String {
        match &self.file {
            Some(f) => crate::util::gnu_line(f, self.pos, "warning", &self.message),
            None => self.message.clone(),
        }
    }
}
