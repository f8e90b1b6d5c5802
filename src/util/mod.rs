//! Small shared helpers: deterministic number formatting, atomic writes.

mod atomic;
mod num;

pub use atomic::{AtomicOutputs, write_atomic};
pub use num::{fixed, json_f64};
