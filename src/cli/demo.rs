//! `candela demo`. (Being built.)

use std::process::ExitCode;

use super::{CliError, Ctx};

/// Arguments of `candela demo`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Inputs.
    pub inputs: Vec<std::path::PathBuf>,
}

/// Run `candela demo`.
pub fn run(args: &Args, ctx: &Ctx) -> Result<ExitCode, CliError> {
    let _ = (args, ctx);
    Err(CliError::failed("error: `candela demo` is not built yet"))
}
