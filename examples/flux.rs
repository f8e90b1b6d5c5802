//! Read photometric files (IES, LDT, JSON dump, fit JSON, goniophotometer log) with the
//! library and print each one's luminous flux.
//!
//! `cargo run --example flux -- fixtures/render/isotropic_1000cd.ies`

use std::path::Path;
use std::process::ExitCode;

use candela::input::{self, LoadOptions};
use candela::photometry;

fn main() -> ExitCode {
    let mut code = ExitCode::SUCCESS;
    for arg in std::env::args().skip(1) {
        match input::load(Path::new(&arg), &LoadOptions::default()) {
            Ok(loaded) => {
                let flux_lm = photometry::flux::luminous_flux_lm(&loaded.distribution);
                println!("{arg}: {flux_lm:.1} lm ({:?})", loaded.format);
                for w in &loaded.warnings {
                    eprintln!("{}", loaded.format_warning(w));
                }
            }
            Err(e) => {
                eprintln!("{e}");
                code = ExitCode::FAILURE;
            }
        }
    }
    code
}
