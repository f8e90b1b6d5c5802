//! `candela convert IN -o OUT [--to ies|ldt|json] [--ies-version 2002|2019]
//! [--symmetry none|rotational|c0-c180|c90-c270|quadrant|auto] [--depfile FILE]`.
//!
//! Reads any input the loader knows, builds the distribution, and writes it as IES
//! (LM-63-2002 by default, or 2019), EULUMDAT, or the JSON dump
//! ([`crate::photometry::dump`]). The output format is `--to`, else the output's extension;
//! `-o -` writes to stdout and then needs `--to`. What the target cannot hold is reported
//! as warnings naming it. `--symmetry` forces the symmetry of a goniophotometer log
//! ([`super::load::SymmetryArg`]); on any other input it is a usage error. The output (and the depfile) are written atomically, and only
//! once everything has succeeded.

use std::path::PathBuf;
use std::process::ExitCode;

use candela_formats::{ies, ldt};

use super::load::{LoadOptions, SymmetryArg, format_warning, load_with};
use super::{CliError, Ctx, depfile};
use crate::photometry::{dump, to_ies, to_ldt};
use crate::util::check_extension;

/// Output formats.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Target {
    /// IES LM-63.
    Ies,
    /// EULUMDAT.
    Ldt,
    /// The candela JSON dump.
    Json,
    /// A Radiance luminaire: `NAME.rad` and `NAME.dat` beside it ([`crate::radiance`]).
    Rad,
    // PLUG-IN POINT: `Csv` (goniophotometer log) joins here with the gonio writer.
}

/// Arguments of `candela convert`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Input file (`-` for stdin).
    pub input: PathBuf,
    /// Output file (`-` for stdout).
    #[arg(short, long)]
    pub output: PathBuf,
    /// Output format (default: from the output's extension).
    #[arg(long, value_enum)]
    pub to: Option<Target>,
    /// IES edition to write.
    #[arg(long, default_value = "2002", value_parser = ["2002", "2019"])]
    pub ies_version: String,
    /// Symmetry of a goniophotometer log: detected (`auto`) or forced (mirror planes
    /// averaged). Only for logs.
    #[arg(long, value_enum, default_value_t = SymmetryArg::Auto)]
    pub symmetry: SymmetryArg,
    /// Write a make depfile listing every file read.
    #[arg(long)]
    pub depfile: Option<PathBuf>,
}

/// The format named by `--to`, else by the output's extension. An extension that names
/// another format than `--to` is refused, as is an extension convert cannot write
/// (`--to` may still name the format of a file without one, or of `-`).
fn target_of(args: &Args) -> Result<Target, CliError> {
    let ext = args
        .output
        .extension()
        .and_then(|e| e.to_str())
        .map(|e| e.to_ascii_lowercase());
    let by_ext = match ext.as_deref() {
        Some("ies") => Some(Target::Ies),
        Some("ldt") => Some(Target::Ldt),
        Some("json") => Some(Target::Json),
        Some("rad") => Some(Target::Rad),
        _ => None,
    };
    let name = |t: Target| format!("{t:?}").to_ascii_lowercase();
    match (args.to, by_ext) {
        (Some(t), Some(e)) if t != e => Err(CliError::usage(format!(
            "{}: the extension says {} but --to says {}",
            args.output.display(),
            name(e),
            name(t)
        ))),
        (Some(t), _) if ext.is_none() => Ok(t),
        (_, Some(e)) => Ok(e),
        (None, None) if ext.is_none() => Err(CliError::usage(format!(
            "cannot tell the output format from '{}': give --to ies|ldt|json|rad",
            args.output.display()
        ))),
        // Any other extension: ies, ldt, json and rad were matched above.
        _ => Err(CliError::usage(
            check_extension(&args.output, &["ies", "ldt", "json", "rad"])
                .err()
                .map(|e| e.to_string())
                .unwrap_or_default(),
        )),
    }
}

/// Run `candela convert`.
pub fn run(args: &Args, ctx: &Ctx) -> Result<ExitCode, CliError> {
    let target = target_of(args)?;
    let options = LoadOptions {
        symmetry: args.symmetry,
    };
    let loaded = load_with(&args.input, &options)?;
    let d = &loaded.distribution;
    if target == Target::Rad {
        return write_rad(args, d, &loaded.files_read, ctx);
    }
    let (text, w) = render(d, target, &args.ies_version);
    let mut warnings = loaded.warnings.clone();
    warnings.extend(w);
    if text.is_empty() {
        return Err(CliError::failed(format!(
            "{}: error: the {} writer produced nothing",
            args.output.display(),
            format!("{target:?}").to_lowercase()
        )));
    }
    write_text(
        &args.output,
        args.depfile.as_deref(),
        &text,
        &warnings,
        &loaded,
        ctx,
    )
}

/// Print the warnings against the input's name, then write `text` (and the depfile):
/// the last step of `convert` and `transform`.
pub fn write_text(
    output: &std::path::Path,
    depfile: Option<&std::path::Path>,
    text: &str,
    warnings: &[candela_formats::Warning],
    loaded: &crate::input::Loaded,
    ctx: &Ctx,
) -> Result<ExitCode, CliError> {
    for w in warnings {
        ctx.warn(&format_warning(&loaded.display, w));
    }
    super::write_with_depfile(output, text.as_bytes(), depfile, &loaded.files_read)?;
    Ok(ExitCode::SUCCESS)
}

/// The output text of a distribution as IES, LDT or JSON, and what the format could not
/// hold. Radiance writes two files and goes through `write_rad` instead.
pub fn render(
    d: &crate::photometry::Distribution,
    target: Target,
    ies_version: &str,
) -> (String, Vec<candela_formats::Warning>) {
    match target {
        Target::Json => (dump::to_json(d), Vec::new()),
        Target::Ies => {
            let v = if ies_version == "2019" {
                ies::WriteVersion::Lm63_2019
            } else {
                ies::WriteVersion::Lm63_2002
            };
            let (rec, w) = to_ies(d, v);
            (ies::write(&rec, v), w)
        }
        Target::Ldt => {
            let (rec, w) = to_ldt(d);
            (ldt::write(&rec), w)
        }
        Target::Rad => unreachable!("callers send rad to write_rad"),
    }
}

/// `--to rad`: `OUT.rad`, `OUT.dat` and, with TILT data, `OUT%.dat` beside it, committed
/// together (with the depfile).
fn write_rad(
    args: &Args,
    d: &crate::photometry::Distribution,
    files_read: &[PathBuf],
    ctx: &Ctx,
) -> Result<ExitCode, CliError> {
    use crate::radiance::{LuminaireOptions, to_rad};
    let out = &args.output;
    let stem = out.file_stem().and_then(|s| s.to_str()).unwrap_or("");
    if out.as_os_str() == "-" || stem.is_empty() {
        return Err(CliError::usage(format!(
            "--to rad writes two files (NAME.rad and NAME.dat): give -o NAME.rad, not '{}'",
            out.display()
        )));
    }
    let lum = to_rad(d, stem, &LuminaireOptions::default());
    for n in &lum.notes {
        ctx.warn(&format!("{}: warning: {n}", out.display()));
    }
    let rad_path = out.with_extension("rad");
    let dat_path = out.with_file_name(format!("{}.dat", lum.name));
    let mut outs = crate::util::AtomicOutputs::new();
    outs.add(&rad_path, lum.rad);
    outs.add(&dat_path, lum.dat);
    let mut written = vec![rad_path.clone(), dat_path];
    if let Some(tilt) = lum.tilt_dat {
        let tilt_path = out.with_file_name(format!("{}%.dat", lum.name));
        outs.add(&tilt_path, tilt);
        written.push(tilt_path);
    }
    if let Some(dep) = &args.depfile {
        outs.add(dep, depfile::render(&written, files_read));
    }
    outs.commit().map_err(|e| CliError::io(&rad_path, &e))?;
    Ok(ExitCode::SUCCESS)
}
