//! `candela demo [-o DIR]`: the built-in table-and-chair room, every stage, an HTML report.

use std::path::PathBuf;
use std::process::ExitCode;

use super::{CliError, Ctx};

/// Arguments of `candela demo`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Output folder.
    #[arg(short, long, default_value = "demo-out")]
    pub output: PathBuf,
    /// Print the JSON report (timings per stage, peak memory, final errors) on stdout.
    #[arg(long)]
    pub json: bool,
}

/// Run `candela demo`.
pub fn run(args: &Args, ctx: &Ctx) -> Result<ExitCode, CliError> {
    let (outcome, extra) =
        crate::pipeline::demo::run(&args.output, ctx.quiet).map_err(|e| CliError::failed(e.0))?;
    for w in &outcome.report.warnings {
        ctx.warn(w);
    }
    if args.json {
        println!(
            "{}",
            serde_json::to_string_pretty(&outcome.report).expect("report serialises")
        );
    } else if !ctx.quiet {
        eprintln!(
            "wrote {} files to {}; open {}",
            outcome.report.outputs.len() + extra.len(),
            args.output.display(),
            extra[0].display()
        );
    }
    Ok(ExitCode::SUCCESS)
}
