//! `candela solve SCENE.toml [--grid NAME -o grid.csv] [--stop RULE] [--solver NAME]
//! [--dump DIR] [--from DIR] [--threads N] [--json] [--depfile F]`: direct and interreflected light in a
//! scene, and the illuminance on its calculation grids.
//!
//! Prints, per grid, the average, minimum, maximum and uniformity (Emin/Eavg); the energy
//! balance (emitted = absorbed + unshot + lost, lost split into direct light that reached
//! no patch and reflected light that left through openings or the form factors' row sums);
//! and the time of each stage. `--json` prints the same as one JSON object, with the work
//! counters (rays cast, form-factor rows and pairs computed, pairs culled). Only what the
//! outputs need is computed: grids only when the scene has some; no shadow rays when
//! nothing can occlude; no form factors when nothing reflects.
//!
//! `-o grid.csv` (columns `x,y,z,lux`) writes the grid named by `--grid`, or the only grid.
//! `--dump DIR` writes fingerprint.json, mesh.obj, mesh.json, direct.csv, radiosity.csv,
//! convergence.csv. `--from DIR` reads mesh.json and direct.csv back (from `solve --dump`
//! or `render --dump`) and skips the mesh and direct stages, after checking the dump's
//! fingerprint against the scene (exit 1 naming what changed). `--depfile` needs `-o` or
//! `--dump` (a rule needs a target the run writes). Settings resolve as in `render`
//! ([`crate::pipeline::Settings::resolve`]); the default stop rule is
//! [`crate::radiosity::stop::DEFAULT_RULE`], since `histogram:` holds vacuously here.

use std::path::PathBuf;
use std::process::ExitCode;

use super::{CliError, Ctx};
use crate::pipeline::{self, Flags, SolveReport, SolveRequest};
use crate::util::fixed;

/// Arguments of `candela solve`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// The scene file (TOML).
    pub scene: PathBuf,
    /// The grid to write with `-o` (default: the only grid).
    #[arg(long)]
    pub grid: Option<String>,
    /// Write the grid's illuminance as CSV (`x,y,z,lux`).
    #[arg(short = 'o', long = "output")]
    pub output: Option<PathBuf>,
    /// Stop rule, e.g. `error:1%,seconds:10` (see the README).
    #[arg(long)]
    pub stop: Option<String>,
    /// `auto` (default: dense `cg` up to 2,500 patches, `hierarchical` beyond), `cg`,
    /// `hierarchical` or `progressive`.
    #[arg(long)]
    pub solver: Option<String>,
    /// The hierarchical solver's link tolerance: accepted error per link relative to the
    /// room's mean irradiance (default 1e-3; smaller is closer to the dense matrix, slower).
    #[arg(long, value_name = "X", allow_negative_numbers = true)]
    pub tolerance: Option<f64>,
    /// The direct stage's relative error per patch, as its error model states it
    /// (default 0.1, where the patches err by 1-2 % area-weighted); 0 asks for the conserving
    /// stage, every luminaire's flux on the patches to about 1e-6, slower.
    #[arg(long, value_name = "X", allow_negative_numbers = true)]
    pub direct_tolerance: Option<f64>,
    /// Write the stage dumps into this folder.
    #[arg(long)]
    pub dump: Option<PathBuf>,
    /// Reuse the mesh and direct stage dumped into this folder (mesh.json, direct.csv of a
    /// previous `solve --dump` or `render --dump`) instead of meshing and lighting again.
    #[arg(long)]
    pub from: Option<PathBuf>,
    /// Worker threads (default: all cores).
    #[arg(long)]
    pub threads: Option<usize>,
    /// Print the report as JSON.
    #[arg(long)]
    pub json: bool,
    /// Write a make depfile listing every file read.
    #[arg(long)]
    pub depfile: Option<PathBuf>,
    /// Write an isolux diagram (SVG) of the grid named by `--grid` (or the only grid),
    /// over the room's plan with the furniture outlined.
    #[arg(long, value_name = "SVG")]
    pub isolux: Option<PathBuf>,
}

/// Run `candela solve`.
pub fn run(args: &Args, ctx: &Ctx) -> Result<ExitCode, CliError> {
    if let Some(o) = &args.output {
        crate::util::check_extension(o, &["csv"]).map_err(|e| CliError::usage(e.to_string()))?;
    }
    if args.depfile.is_some() && args.output.is_none() && args.dump.is_none() {
        // A rule needs a target that the run writes; the scene is an input.
        return Err(CliError::usage(
            "--depfile needs an output to name as the target: give -o FILE or --dump DIR",
        ));
    }
    let req = SolveRequest {
        scene: args.scene.clone(),
        flags: Flags {
            stop: args.stop.clone(),
            solver: args.solver.clone(),
            tolerance: args.tolerance,
            direct_tolerance: args.direct_tolerance,
            grid: args.grid.clone(),
            ..Flags::default()
        },
        output: args.output.clone(),
        dump: args.dump.clone(),
        from: args.from.clone(),
    };
    let pb = super::progress::spinner(ctx.quiet);
    let show = |m: &str| pb.set_message(m.to_string());
    let outcome = super::with_threads(args.threads, || {
        pipeline::solve_with(&req, &show).map_err(CliError::from)
    });
    pb.finish_and_clear();
    let outcome = outcome?;
    for w in &outcome.warnings {
        ctx.warn(&w.to_line());
    }
    let mut outputs = outcome.outputs;
    if let Some(svg) = &args.isolux {
        outputs.add(svg.clone(), isolux_svg(args, &outcome.grids)?);
    }
    super::commit(&outputs, args.depfile.as_deref(), &outcome.files_read)?;
    if args.json {
        let s = serde_json::to_string_pretty(&outcome.report)
            .map_err(|e| CliError::failed(format!("error: {e}")))?;
        println!("{s}");
    } else {
        print_text(&outcome.report);
    }
    Ok(ExitCode::SUCCESS)
}

fn print_text(r: &SolveReport) {
    println!(
        "{}: {} patches ({} can occlude), {} luminaire(s)",
        r.scene, r.patches, r.occluder_patches, r.luminaires
    );
    let y = |x: &[f64; 3]| crate::radiosity::result::luminous(x);
    let e = &r.energy;
    println!(
        "energy (lm, luminous): emitted {} = absorbed {} + unshot {} + lost {} (direct light reaching no patch {} ± {}, reflected light leaving {} ± {}, 0 within the stated round-off); closure {:.1e}",
        fixed(e.emitted_lm, 3),
        fixed(y(&e.absorbed_lm), 3),
        fixed(y(&e.unshot_lm), 3),
        fixed(y(&r.lost_lm), 3),
        fixed(e.lost_direct_lm, 3),
        fixed(e.direct_roundoff_lm, 3),
        fixed(y(&e.lost_reflected_lm), 3),
        fixed(y(&e.reflected_roundoff_lm), 3),
        r.closure
    );
    println!(
        "solver: {}, {} iterations, stopped: {}, estimated error {:.2}%",
        r.solver,
        r.iterations,
        r.stop_reason,
        r.error_estimate * 100.0
    );
    println!(
        "work: {} rays ({} direct, {} visibility, {} grid), {} form-factor rows, {} pairs computed, {} culled",
        r.rays,
        r.work.direct_rays,
        r.work.visibility_rays,
        r.grid_rays,
        r.work.form_factor_rows,
        r.work.form_factor_pairs,
        r.work.pairs_culled
    );
    if r.work.links > 0 {
        println!(
            "hierarchy: {} links in place of {} patch pairs",
            r.work.links,
            r.patches * r.patches.saturating_sub(1) / 2
        );
    }
    let stages: Vec<String> = r
        .stage_seconds
        .iter()
        .map(|(n, s)| format!("{n} {} s", fixed(*s, 3)))
        .collect();
    println!("time: {}", stages.join(", "));
    for g in &r.grids {
        let inside = if g.inside_points > 0 {
            format!(", {} inside objects left out", g.inside_points)
        } else {
            String::new()
        };
        println!(
            "grid {} ({} points{inside}): average {} lx, min {} lx, max {} lx, uniformity {}",
            g.name,
            g.points,
            fixed(g.average_lux, 2),
            fixed(g.min_lux, 2),
            fixed(g.max_lux, 2),
            fixed(g.uniformity, 3)
        );
    }
}

/// The isolux plan of the solved grid (`--isolux`): the scene is read again for its plan
/// and furniture, which costs nothing next to the solve.
fn isolux_svg(args: &Args, grids: &[pipeline::stages::GridResult]) -> Result<String, CliError> {
    let (scene, _, _) =
        crate::scene::load(&args.scene).map_err(|e| CliError::failed(e.to_string()))?;
    let pairs: Vec<_> = grids
        .iter()
        .map(|g| (g.name.clone(), g.values.clone()))
        .collect();
    crate::plot::plan::solved_isolux(&scene, args.grid.as_deref(), &pairs).map_err(CliError::usage)
}
