//! All integration tests, in one binary (one link step).

mod catalog;
mod plot;
mod util;
