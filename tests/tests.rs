//! All integration tests, in one binary (one link step).

mod cli_basic;
mod photometry;
mod util;
