//! `candela plot`. (Being built.)

use std::process::ExitCode;

use super::{CliError, Ctx};

/// Arguments of `candela plot`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Inputs.
    pub inputs: Vec<std::path::PathBuf>,
}

/// Run `candela plot`.
pub fn run(args: &Args, ctx: &Ctx) -> Result<ExitCode, CliError> {
    let _ = (args, ctx);
    Err(CliError::failed("error: `candela plot` is not built yet"))
}
