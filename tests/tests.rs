//! All integration tests, in one binary (one link step).

mod catalog;
mod formats_gonio;
mod formats_ldt;
mod plot;
mod util;
