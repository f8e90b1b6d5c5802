//! All integration tests, in one binary (one link step).

mod formats_ies;
mod util;
