//! `candela validate FILE... [--strict] [--json]`: problems, as errors and warnings.
//!
//! The report goes to stdout: one line per problem in GNU form
//! (`file:line:column: warning: ...`, `file: error: ...`), then `file: ok`, `file: N
//! warning(s)` or `file: failed`. `--json` prints, per file, `{file, ok, errors, warnings}`
//! (an object for one file, an array for several). Exit 1 when a file has errors, or with
//! `--strict` warnings. Checks: everything the readers report, plus
//! [`crate::photometry::validate`] (header figures against the intensities).

use std::path::PathBuf;
use std::process::ExitCode;

use serde::Serialize;

use super::load::{format_warning, load};
use super::{CliError, Ctx};
use crate::photometry::{metrics, validate};

/// Arguments of `candela validate`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// IES, LDT or JSON dump files (`-` for stdin).
    #[arg(required = true)]
    pub inputs: Vec<PathBuf>,
    /// Fail (exit 1) on warnings too.
    #[arg(long)]
    pub strict: bool,
    /// Print JSON.
    #[arg(long)]
    pub json: bool,
}

#[derive(Debug, Serialize)]
struct FileResult {
    file: String,
    ok: bool,
    errors: Vec<String>,
    warnings: Vec<String>,
}

/// Run `candela validate`.
pub fn run(args: &Args, ctx: &Ctx) -> Result<ExitCode, CliError> {
    let _ = ctx;
    let mut results = Vec::new();
    for path in &args.inputs {
        let shown = if path.as_os_str() == "-" {
            "<stdin>".to_string()
        } else {
            path.to_string_lossy().into_owned()
        };
        match load(path) {
            Ok(l) => {
                let m = metrics(&l.distribution);
                let mut ws = l.warnings.clone();
                ws.extend(validate::check(&l.distribution, &m));
                let warnings: Vec<String> =
                    ws.iter().map(|w| format_warning(&l.display, w)).collect();
                results.push(FileResult {
                    file: shown,
                    ok: !args.strict || warnings.is_empty(),
                    errors: Vec::new(),
                    warnings,
                });
            }
            Err(e) => results.push(FileResult {
                file: shown,
                ok: false,
                errors: vec![e.to_string()],
                warnings: Vec::new(),
            }),
        }
    }
    let out = if args.json {
        let s = if results.len() == 1 {
            serde_json::to_string_pretty(&results[0])
        } else {
            serde_json::to_string_pretty(&results)
        };
        s.map_err(|e| CliError::failed(format!("error: {e}")))? + "\n"
    } else {
        let mut s = String::new();
        for r in &results {
            for e in &r.errors {
                s.push_str(e);
                s.push('\n');
            }
            for w in &r.warnings {
                s.push_str(w);
                s.push('\n');
            }
            let verdict = if !r.errors.is_empty() {
                "failed".to_string()
            } else if r.warnings.is_empty() {
                "ok".to_string()
            } else {
                format!("{} warning(s)", r.warnings.len())
            };
            s.push_str(&format!("{}: {verdict}\n", r.file));
        }
        s
    };
    crate::util::write_atomic(std::path::Path::new("-"), out.as_bytes())
        .map_err(|e| CliError::failed(format!("error: writing stdout: {e}")))?;
    Ok(if results.iter().all(|r| r.ok) {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(1)
    })
}
