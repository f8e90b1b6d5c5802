//! `candela info FILE... [--json]`: what a file holds, and its derived figures.
//!
//! Human output is a short summary per file; `--json` prints the
//! [`crate::photometry::report::InfoReport`] of one file as an object, of several as an
//! array. A file that cannot be read prints its error on stderr (and in `--json` has the
//! entry `{file, error}` at its argument's position); the others are still reported, and
//! the exit status is 1.

use std::path::PathBuf;
use std::process::ExitCode;

use super::load::{Loaded, load};
use super::tables::InfoFigures;
use super::{CliError, Ctx};
use crate::photometry::report::{ANGLE_DEFINITION, InfoReport, info_report};
use crate::photometry::{Symmetry, metrics, validate};
use crate::util::fixed;

/// Arguments of `candela info`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// IES, LDT, goniophotometer log (.csv) or JSON dump files (`-` for stdin).
    #[arg(required = true)]
    pub inputs: Vec<PathBuf>,
    /// Print JSON (an object for one file, an array for several).
    #[arg(long)]
    pub json: bool,
}

/// Report one loaded file, with every warning (reader, conversion, consistency checks).
pub fn report_of(l: &Loaded) -> (InfoReport, Vec<candela_formats::Warning>) {
    let m = metrics(&l.distribution);
    let mut warnings = l.warnings.clone();
    warnings.extend(validate::check(&l.distribution, &m));
    let r = info_report(&l.display.to_string_lossy(), &l.distribution, &m, &warnings);
    (r, warnings)
}

/// A beam or field angle, or what it is when it is not one lobe's width.
fn angle(x: Option<f64>, shape: crate::photometry::metrics::LobeShape) -> String {
    match shape.label() {
        Some(l) => l.to_string(),
        None => opt(x, 1, " deg"),
    }
}

fn opt(x: Option<f64>, decimals: usize, unit: &str) -> String {
    x.map(|v| format!("{}{unit}", fixed(v, decimals)))
        .unwrap_or_else(|| "-".into())
}

fn symmetry_text(s: Symmetry) -> &'static str {
    match s {
        Symmetry::None => "none (full circle)",
        Symmetry::Rotational => "rotational",
        Symmetry::C0C180 => "about the C0-C180 plane",
        Symmetry::C90C270 => "about the C90-C270 plane",
        Symmetry::Quadrant => "quadrant (both planes)",
    }
}

/// One `  key            value` line. A value of several lines (a [LUMINAIRE] with [MORE]
/// lines, a multi-line LDT field) goes on under the value column, so the keys stay a
/// column of their own.
fn field(key: &str, value: &str) -> String {
    let mut out = String::new();
    let mut lines = value.lines().map(str::trim_end);
    let first = lines.next().unwrap_or("");
    out.push_str(&format!("  {key:<15}{first}\n"));
    for more in lines {
        out.push_str(&format!("{:17}{more}\n", ""));
    }
    out
}

/// The human summary.
pub fn human(r: &InfoReport) -> String {
    let (cd, lm) = (r.units.intensity(), r.units.flux());
    let mut s = String::new();
    let mut line = |k: &str, v: String| s.push_str(&field(k, &v));
    line(
        "format",
        format!(
            "{} {}, type {}",
            r.format,
            r.version,
            r.photometric_type.letter()
        ),
    );
    line("luminaire", r.name.clone());
    if !r.units.is_photometric() {
        line(
            "units",
            format!("radiometric: intensities in {cd}, flux in {lm} (from [_INTENSITYUNITS])"),
        );
    }
    if !r.manufacturer.is_empty() {
        line("manufacturer", r.manufacturer.clone());
    }
    line(
        "grid",
        format!(
            "{} C-planes {}..{}, {} gamma angles {}..{}; symmetry {}",
            r.grid.c_planes,
            r.grid.c_range_deg[0],
            r.grid.c_range_deg[1],
            r.grid.gamma_angles,
            r.grid.gamma_range_deg[0],
            r.grid.gamma_range_deg[1],
            symmetry_text(r.symmetry)
        ),
    );
    line(
        "flux",
        format!(
            "{} {lm} (exact integral of the interpolated intensities)",
            fixed(r.flux_lm, 1)
        ),
    );
    line(
        "lamp flux",
        match r.lamp_flux_lm {
            Some(f) => format!(
                "{} {lm}, LOR {}",
                fixed(f, 1),
                opt(r.lor.map(|x| x * 100.0), 1, " %")
            ),
            None => "absolute photometry (no lamp flux, no LOR)".into(),
        },
    );
    line(
        "down / up",
        format!(
            "{} / {}",
            opt(r.dff.map(|x| x * 100.0), 1, " %"),
            opt(r.upward_fraction.map(|x| x * 100.0), 1, " %")
        ),
    );
    let code: Vec<String> = r
        .cie_flux_code
        .iter()
        .map(|n| n.map(|v| v.to_string()).unwrap_or_else(|| "-".into()))
        .collect();
    line("CIE flux code", code.join(" "));
    line(
        "max intensity",
        format!(
            "{} {cd} at C {} gamma {}",
            fixed(r.max_intensity_cd, 1),
            r.max_intensity_direction_deg.c,
            r.max_intensity_direction_deg.gamma
        ),
    );
    line(
        "beam angle",
        format!(
            "C0-C180 {}, C90-C270 {}",
            angle(r.beam_angle_deg.c0_c180, r.beam_shape.c0_c180),
            angle(r.beam_angle_deg.c90_c270, r.beam_shape.c90_c270)
        ),
    );
    line(
        "field angle",
        format!(
            "C0-C180 {}, C90-C270 {}",
            angle(r.field_angle_deg.c0_c180, r.field_shape.c0_c180),
            angle(r.field_angle_deg.c90_c270, r.field_shape.c90_c270)
        ),
    );
    line("", format!("({ANGLE_DEFINITION})"));
    let o = &r.luminous_opening;
    line(
        "opening",
        format!(
            "{} {} x {} x {} m (along C0 x C90 x height)",
            o.shape,
            fixed(o.length_m, 3),
            fixed(o.width_m, 3),
            fixed(o.height_m, 3)
        ),
    );
    if let Some(t) = &r.tilt {
        line(
            "tilt",
            format!(
                "{} angle/factor pairs, lamp geometry {}{}",
                t.pairs,
                t.lamp_geometry,
                t.file
                    .as_ref()
                    .map(|f| format!(", from {f}"))
                    .unwrap_or_default()
            ),
        );
    }
    s
}

/// One argument's result: its report with the datasheet and outdoor figures, or the
/// error that kept it from being read.
#[derive(Debug)]
enum Entry {
    Report(Box<Full>),
    Failed { file: String, error: String },
}

/// A report with the figures `info` adds to it.
#[derive(Debug)]
struct Full {
    report: InfoReport,
    figures: InfoFigures,
    bug_rating: String,
    road_type: String,
}

/// An entry in `--json`: the report's own keys, then `ugr_datasheet`,
/// `max_luminance_65_cd_m2`, `bug_rating` and `road_type`; or `{file, error}` for a file
/// that could not be read, so that the array's positions match the arguments.
#[derive(serde::Serialize)]
#[serde(untagged)]
enum EntryJson<'a> {
    Report {
        #[serde(flatten)]
        report: super::tables::InfoJson<'a>,
        bug_rating: &'a str,
        road_type: &'a str,
    },
    Failed {
        file: &'a str,
        error: &'a str,
    },
}

impl Entry {
    fn json(&self) -> EntryJson<'_> {
        match self {
            Entry::Report(f) => EntryJson::Report {
                report: f.figures.with_report(&f.report),
                bug_rating: &f.bug_rating,
                road_type: &f.road_type,
            },
            Entry::Failed { file, error } => EntryJson::Failed { file, error },
        }
    }
}

/// Run `candela info`.
pub fn run(args: &Args, ctx: &Ctx) -> Result<ExitCode, CliError> {
    let mut entries = Vec::new();
    let mut failed = false;
    for path in &args.inputs {
        match load(path) {
            Ok(l) => {
                let (r, warnings) = report_of(&l);
                for w in &warnings {
                    ctx.warn(&l.format_warning(w));
                }
                let o = crate::catalog::outdoor::outdoor_figures(&l.distribution);
                entries.push(Entry::Report(Box::new(Full {
                    figures: InfoFigures::of(&l.distribution),
                    report: r,
                    bug_rating: o.bug_rating,
                    road_type: o.road_type,
                })));
            }
            Err(e) => {
                eprintln!("{e}");
                failed = true;
                let file = if path.as_os_str() == "-" {
                    "<stdin>".to_string()
                } else {
                    path.to_string_lossy().into_owned()
                };
                entries.push(Entry::Failed {
                    file,
                    error: e.to_string(),
                });
            }
        }
    }
    let out = if args.json {
        let json: Vec<EntryJson> = entries.iter().map(Entry::json).collect();
        let v = if args.inputs.len() == 1 {
            serde_json::to_string_pretty(&json[0])
        } else {
            serde_json::to_string_pretty(&json)
        };
        v.map_err(|e| CliError::failed(format!("error: {e}")))? + "\n"
    } else {
        entries
            .iter()
            .filter_map(|e| match e {
                Entry::Report(f) => Some(format!(
                    "{}\n{}{}",
                    f.report.file,
                    human(&f.report),
                    f.figures.human()
                )),
                Entry::Failed { .. } => None,
            })
            .collect::<Vec<_>>()
            .join("\n")
    };
    crate::util::write_atomic(std::path::Path::new("-"), out.as_bytes())
        .map_err(|e| CliError::failed(format!("error: writing stdout: {e}")))?;
    Ok(if failed {
        ExitCode::from(1)
    } else {
        ExitCode::SUCCESS
    })
}
