//! All integration tests, in one binary (one link step).

mod radiosity;
mod util;
