//! `candela diff A B [--json] [--tolerance PCT] [--plot out.svg]`: whether two files
//! describe the same light ([`crate::compare`]).
//!
//! The report goes to stdout (text, or one JSON object with `--json`, which adds
//! `tolerance_pct` and `agree`). Exit 0 when the files agree within the tolerance, 1 when
//! they do not (or a file cannot be read), 2 for a bad command line, so `diff` can gate a
//! CI job or a make rule. `--plot` writes the two polar curves over each other.

use std::path::PathBuf;
use std::process::ExitCode;

use super::load::load;
use super::{CliError, Ctx};
use crate::compare::{Comparison, compare, plot::overlay_svg, to_text};
use crate::util::write_atomic;

/// Arguments of `candela diff`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// The reference file (IES, LDT or JSON).
    pub a: PathBuf,
    /// The file compared with it.
    pub b: PathBuf,
    /// Print JSON.
    #[arg(long)]
    pub json: bool,
    /// Largest worst-point difference (% of A's peak) and flux difference (%) that count
    /// as agreeing.
    #[arg(
        long,
        value_name = "PCT",
        default_value_t = 0.1,
        allow_negative_numbers = true
    )]
    pub tolerance: f64,
    /// Write the two polar curves, overlaid, to this SVG.
    #[arg(long, value_name = "SVG")]
    pub plot: Option<PathBuf>,
}

#[derive(serde::Serialize)]
struct JsonReport<'a> {
    a: String,
    b: String,
    tolerance_pct: f64,
    agree: bool,
    #[serde(flatten)]
    comparison: &'a Comparison,
}

/// Run `candela diff`.
pub fn run(args: &Args, ctx: &Ctx) -> Result<ExitCode, CliError> {
    if !(args.tolerance.is_finite() && args.tolerance >= 0.0) {
        return Err(CliError::usage(format!(
            "--tolerance {}: give a percentage of 0 or more",
            args.tolerance
        )));
    }
    if args.a.as_os_str() == "-" && args.b.as_os_str() == "-" {
        return Err(CliError::usage("only one of A and B can be stdin"));
    }
    let la = load(&args.a)?;
    let lb = load(&args.b)?;
    for w in la.warnings.iter().map(|w| la.format_warning(w)) {
        ctx.warn(&w);
    }
    for w in lb.warnings.iter().map(|w| lb.format_warning(w)) {
        ctx.warn(&w);
    }
    let c = compare(&la.distribution, &lb.distribution);
    let (an, bn) = (
        la.display.display().to_string(),
        lb.display.display().to_string(),
    );
    let agree = c.agrees(args.tolerance);
    if let Some(p) = &args.plot {
        let svg = overlay_svg(&la.distribution, &lb.distribution, &an, &bn);
        write_atomic(p, svg.as_bytes()).map_err(|e| CliError::io(p, &e))?;
    }
    let out = if args.json {
        let r = JsonReport {
            a: an,
            b: bn,
            tolerance_pct: args.tolerance,
            agree,
            comparison: &c,
        };
        serde_json::to_string_pretty(&r).map_err(|e| CliError::failed(format!("error: {e}")))?
            + "\n"
    } else {
        to_text(&c, &an, &bn, args.tolerance)
    };
    write_atomic(std::path::Path::new("-"), out.as_bytes())
        .map_err(|e| CliError::failed(format!("error: writing stdout: {e}")))?;
    Ok(if agree {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(1)
    })
}
