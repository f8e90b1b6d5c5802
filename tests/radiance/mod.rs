//! candela against Radiance (issues 14 and 15). Run when `rtrace` is on PATH or pyradiance
//! is installed; otherwise each test prints why it is skipped and returns.

pub mod common;
mod edge;
mod furnished_excess;
mod luminaire;
mod scenes;
mod shadows;
mod tilt;

use common::Radiance;

/// Radiance, or `None` after printing why the test is skipped.
pub fn radiance_or_skip(test: &str) -> Option<Radiance> {
    match Radiance::find() {
        Ok(r) => Some(r),
        Err(why) => {
            eprintln!("SKIPPED {test}: {why}");
            None
        }
    }
}
