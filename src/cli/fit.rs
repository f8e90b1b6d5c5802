//! `candela fit`. (Being built.)

use std::process::ExitCode;

use super::{CliError, Ctx};

/// Arguments of `candela fit`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Inputs.
    pub inputs: Vec<std::path::PathBuf>,
}

/// Run `candela fit`.
pub fn run(args: &Args, ctx: &Ctx) -> Result<ExitCode, CliError> {
    let _ = (args, ctx);
    Err(CliError::failed("error: `candela fit` is not built yet"))
}
