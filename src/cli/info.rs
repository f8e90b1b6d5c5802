//! `candela info`. (Being built.)

use std::process::ExitCode;

use super::{CliError, Ctx};

/// Arguments of `candela info`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Inputs.
    pub inputs: Vec<std::path::PathBuf>,
}

/// Run `candela info`.
pub fn run(args: &Args, ctx: &Ctx) -> Result<ExitCode, CliError> {
    let _ = (args, ctx);
    Err(CliError::failed("error: `candela info` is not built yet"))
}
