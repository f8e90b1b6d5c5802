//! All integration tests, in one binary (one link step).

mod cli_basic;
mod formats_gonio;
mod formats_ldt;
mod photometry;
mod radiosity;
mod util;
