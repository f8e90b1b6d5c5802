//! `candela render SCENE.toml -o OUT.png`: solve (unless restarted from a dump) with the
//! histogram gate, and render one view.

use std::path::PathBuf;
use std::process::ExitCode;

use super::{CliError, Ctx};
use crate::pipeline::{self, Flags, RenderRequest};
use crate::render::falsecolor::Quantity;
use crate::render::tonemap::Exposure;

/// Arguments of `candela render`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// The scene file (TOML).
    pub scene: PathBuf,
    /// The picture: `.png` (tone-mapped sRGB, or false colour with --false-color) or `.hdr`
    /// (linear radiance for Radiance tools, cd/m^2 / 179; see --hdr-units).
    #[arg(short, long)]
    pub output: PathBuf,
    /// Write every stage's artifact into this folder.
    #[arg(long, value_name = "DIR")]
    pub dump: Option<PathBuf>,
    /// Restart from a dump: reuse its mesh and radiosities, render only (no solve).
    #[arg(long, value_name = "DIR")]
    pub from: Option<PathBuf>,
    /// Stop rule, e.g. `histogram:1%,error:1%` (the default), `histogram:1%` (the method's
    /// rule alone; warns when its estimated error is larger), `error:0.5%`.
    #[arg(long, value_name = "RULE")]
    pub stop: Option<String>,
    /// Histogram checkpoint every K iterations of the solver (default: one sweep for
    /// progressive refinement, every iteration for conjugate gradient).
    #[arg(long, value_name = "K")]
    pub every: Option<usize>,
    /// Solver: auto (dense conjugate gradient up to 2,500 patches, hierarchical beyond),
    /// cg, hierarchical or progressive (default: the scene's `[solve] solver`, else auto).
    #[arg(long, value_name = "NAME")]
    pub solver: Option<String>,
    /// The hierarchical solver's link tolerance (default 1e-3; see `solve --tolerance`).
    #[arg(long, value_name = "X", allow_negative_numbers = true)]
    pub tolerance: Option<f64>,
    /// The direct stage's relative error per patch, as its error model states it
    /// (default 0.1, where the patches err by 1-2 % area-weighted); 0 asks for the conserving
    /// stage, every luminaire's flux on the patches to about 1e-6, slower.
    #[arg(long, value_name = "X", allow_negative_numbers = true)]
    pub direct_tolerance: Option<f64>,
    /// The view to render (a `[[view]]` name; default the first).
    #[arg(long, value_name = "NAME")]
    pub view: Option<String>,
    /// Write a false-colour view of luminance or illuminance instead of the tone-mapped one.
    #[arg(long, value_name = "QUANTITY", value_parser = parse_quantity)]
    pub false_color: Option<Quantity>,
    /// Luminance shown as white, cd/m^2 (default: automatic, the log-average at 18% grey);
    /// with --false-color, the top of the scale (in cd/m^2 or lx).
    #[arg(long, value_name = "X")]
    pub exposure: Option<f64>,
    /// Print a JSON report (timings per stage, peak memory, final errors) on stdout.
    #[arg(long)]
    pub json: bool,
    /// Write a make depfile listing every file read.
    #[arg(long, value_name = "FILE")]
    pub depfile: Option<PathBuf>,
    /// Worker threads (default or 0: all cores); results are the same at any count.
    #[arg(long, value_name = "N")]
    pub threads: Option<usize>,
    /// Also write the scene as a Radiance scene into this folder (scene.rad, luminaires,
    /// a points file per grid).
    #[arg(long, value_name = "DIR")]
    pub export_rad: Option<PathBuf>,
    /// Pixel values of a `.hdr`: `radiance` (cd/m^2 / 179, as Radiance tools read them) or
    /// `cd` (candela's own cd/m^2).
    #[arg(long, value_name = "UNITS", default_value = "radiance", value_parser = parse_hdr_units)]
    pub hdr_units: crate::render::output::HdrUnits,
}

/// `radiance` or `cd`.
pub fn parse_hdr_units(s: &str) -> Result<crate::render::output::HdrUnits, String> {
    use crate::render::output::HdrUnits;
    match s {
        "radiance" => Ok(HdrUnits::Radiance),
        "cd" => Ok(HdrUnits::CandelaPerM2),
        _ => Err(format!("`{s}` is not radiance or cd")),
    }
}

/// `luminance` or `illuminance`.
pub fn parse_quantity(s: &str) -> Result<Quantity, String> {
    match s {
        "luminance" => Ok(Quantity::Luminance),
        "illuminance" => Ok(Quantity::Illuminance),
        _ => Err(format!("`{s}` is not luminance or illuminance")),
    }
}

/// Check an exposure value.
pub fn exposure(x: Option<f64>) -> Result<Option<f64>, CliError> {
    match x {
        Some(v) if !(v.is_finite() && v > 0.0) => Err(CliError::usage(format!(
            "--exposure must be a positive number, not {v}"
        ))),
        v => Ok(v),
    }
}

/// Run `candela render`.
pub fn run(args: &Args, ctx: &Ctx) -> Result<ExitCode, CliError> {
    crate::util::check_extension(&args.output, &["png", "hdr"])
        .map_err(|e| CliError::usage(e.to_string()))?;
    let exposure_value = exposure(args.exposure)?;
    if let Some(dir) = &args.export_rad {
        super::export_rad::export_rad(&args.scene, dir, ctx)?;
    }
    let req = RenderRequest {
        scene: args.scene.clone(),
        output: args.output.clone(),
        dump: args.dump.clone(),
        from: args.from.clone(),
        flags: Flags {
            stop: args.stop.clone(),
            solver: args.solver.clone(),
            tolerance: args.tolerance,
            direct_tolerance: args.direct_tolerance,
            every: args.every,
            view: args.view.clone(),
            ..Flags::default()
        },
        false_color: args.false_color,
        exposure: match (args.false_color, exposure_value) {
            (None, Some(w)) => Exposure::White(w),
            _ => Exposure::Auto,
        },
        false_color_top: args.false_color.and(exposure_value),
        hdr_units: args.hdr_units,
    };
    let pb = super::progress::spinner(ctx.quiet);
    let show = |m: &str| pb.set_message(m.to_string());
    let outcome = super::with_threads(args.threads, || {
        pipeline::render_with(&req, &show).map_err(CliError::from)
    });
    pb.finish_and_clear();
    let outcome = outcome?;
    for w in &outcome.warnings {
        ctx.warn(&w.to_line());
    }
    super::commit(
        &outcome.outputs,
        args.depfile.as_deref(),
        &outcome.files_read,
    )?;
    if args.json {
        println!(
            "{}",
            serde_json::to_string_pretty(&outcome.report).expect("report serialises")
        );
    }
    Ok(ExitCode::SUCCESS)
}
