//! The `candela` command: parse the command line, run the library, map errors to exit codes.

use std::process::ExitCode;

use clap::Parser;

fn main() -> ExitCode {
    let cli = candela::cli::Cli::parse();
    candela::cli::run(cli)
}
