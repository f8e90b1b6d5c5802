//! All integration tests, in one binary (one link step).

mod fit;
mod util;
