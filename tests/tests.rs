//! All integration tests, in one binary (one link step).

mod cli_basic;
mod fit;
mod formats_gonio;
mod formats_ldt;
mod photometry;
mod util;
