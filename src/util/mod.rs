//! Small shared helpers: deterministic number formatting, diagnostic lines, and (for the
//! command line, which writes what the library hands it) atomic writes, the output-path
//! policy and make depfiles.

#[cfg(feature = "cli")]
mod atomic;
#[cfg(feature = "cli")]
pub mod depfile;
mod diag;
mod num;
#[cfg(feature = "cli")]
mod output;

#[cfg(feature = "cli")]
pub use atomic::{AtomicOutputs, write_atomic};
pub use diag::gnu_line;
pub use num::{fixed, json_f64, shortest};
#[cfg(feature = "cli")]
pub use output::check_extension;
