//! All integration tests, in one binary (one link step).

mod plot;
mod util;
