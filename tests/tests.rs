//! All integration tests, in one binary (one link step).

mod render;
mod util;
