//! All integration tests, in one binary (one link step).

mod formats_gonio;
mod formats_ldt;
mod scene;
mod util;
