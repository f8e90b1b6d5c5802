//! All integration tests, in one binary (one link step).

mod scene;
mod util;
