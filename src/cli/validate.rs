//! `candela validate`. (Being built.)

use std::process::ExitCode;

use super::{CliError, Ctx};

/// Arguments of `candela validate`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Inputs.
    pub inputs: Vec<std::path::PathBuf>,
}

/// Run `candela validate`.
pub fn run(args: &Args, ctx: &Ctx) -> Result<ExitCode, CliError> {
    let _ = (args, ctx);
    Err(CliError::failed(
        "error: `candela validate` is not built yet",
    ))
}
