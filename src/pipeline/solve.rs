//! `solve`: settings -> luminaires -> mesh -> direct -> interreflect -> grids, and the
//! report (energy balance, work, per-grid statistics). A restart (`--from`) reads the mesh
//! and direct stage of a dump whose fingerprint matches the scene.

use std::path::PathBuf;

use serde::Serialize;

use super::PipelineError;
use super::dump::Dump;
use super::error::RunWarning;
use super::fingerprint::Fingerprint;
use super::report::Timings;
use super::settings::{Command, Flags, Settings, SettingsError};
use super::stages::{self, GridResult, Outputs, Progress};
use crate::radiosity::{Direct, EnergyBalance, Geometry, Radiosity, Work, grid};
use crate::util::json_f64;

/// What `candela solve` asks for.
#[derive(Debug, Clone, Default)]
pub struct SolveRequest {
    /// The scene file.
    pub scene: PathBuf,
    /// The settings given on the command line.
    pub flags: Flags,
    /// Write this grid's illuminance (`x,y,z,lux`) to this file: the grid of
    /// `flags.grid`, or the scene's only grid.
    pub output: Option<PathBuf>,
    /// Dump folder.
    pub dump: Option<PathBuf>,
    /// Restart folder (a previous `solve --dump` or `render --dump`).
    pub from: Option<PathBuf>,
}

/// One grid in the report.
#[derive(Debug, Clone, Serialize)]
pub struct GridReport {
    /// The grid's name.
    pub name: String,
    /// Points.
    pub points: usize,
    /// Points inside solid objects: 0 lx in the CSV, left out of the statistics.
    pub inside_points: usize,
    /// Average illuminance, lx.
    pub average_lux: f64,
    /// Minimum, lx.
    pub min_lux: f64,
    /// Maximum, lx.
    pub max_lux: f64,
    /// Emin / Eavg.
    pub uniformity: f64,
}

/// The report of `candela solve` (`--json` prints it as it is).
#[derive(Debug, Clone, Serialize)]
pub struct SolveReport {
    /// The scene file as given.
    pub scene: String,
    /// Patches.
    pub patches: usize,
    /// Patches that can occlude.
    pub occluder_patches: usize,
    /// Luminaires.
    pub luminaires: usize,
    /// The solver that ran.
    pub solver: &'static str,
    /// Why it stopped.
    pub stop_reason: String,
    /// Iterations.
    pub iterations: u64,
    /// Estimated remaining error at the stop.
    pub error_estimate: f64,
    /// Emitted = absorbed + unshot + lost, per channel.
    pub energy: EnergyBalance,
    /// Lost flux per channel.
    pub lost_lm: [f64; 3],
    /// Relative closure of the balance.
    pub closure: f64,
    /// Work counters.
    pub work: Work,
    /// Rays cast in all.
    pub rays: u64,
    /// Rays cast for the grids.
    pub grid_rays: u64,
    /// Wall time per stage, s.
    pub stage_seconds: Vec<(String, f64)>,
    /// Per-grid statistics.
    pub grids: Vec<GridReport>,
}

/// What a solve run produced. Nothing is written: `outputs` holds the files.
#[derive(Debug)]
pub struct SolveOutcome {
    /// The report.
    pub report: SolveReport,
    /// Illuminance on every grid of the scene.
    pub grids: Vec<GridResult>,
    /// The grid CSV and the dump files, to be written together.
    pub outputs: Outputs,
    /// Every file read (for a depfile).
    pub files_read: Vec<PathBuf>,
    /// Warnings, typed.
    pub warnings: Vec<RunWarning>,
}

/// The grid that `-o` writes: `--grid`, else the scene's only one.
fn output_grid(
    req: &SolveRequest,
    settings: &Settings,
    scene: &crate::scene::Scene,
) -> Result<Option<String>, SettingsError> {
    if req.output.is_none() || settings.grid.is_some() {
        return Ok(settings.grid.clone());
    }
    match scene.grids.as_slice() {
        [g] => Ok(Some(g.name.clone())),
        [] => Err(SettingsError::flag(
            "-o",
            "needs a grid, and the scene has none",
        )),
        _ => Err(SettingsError::flag(
            "-o",
            "the scene has several grids: name one with --grid",
        )),
    }
}

/// Run `candela solve` without progress output.
pub fn solve(req: &SolveRequest) -> Result<SolveOutcome, PipelineError> {
    solve_with(req, &stages::silent)
}

/// Run `candela solve`, reporting progress to `progress`.
pub fn solve_with(req: &SolveRequest, progress: Progress) -> Result<SolveOutcome, PipelineError> {
    let mut t = Timings::new();
    let mut files_read = Vec::new();
    let mut warnings = Vec::new();
    let mut dump_files = Dump::new(req.dump.clone());
    progress("reading the scene");
    let scene = stages::load_scene(&req.scene, &mut files_read, &mut warnings)?;
    let settings = Settings::resolve(&req.flags, &scene, &req.scene, Command::Solve)?;
    let grid_name = output_grid(req, &settings, &scene)?;
    progress("reading luminaires");
    let lums = t.time("load", || {
        stages::load_luminaires(&scene, &mut files_read, &mut warnings)
    })?;
    let luminaires: Vec<_> = lums.into_iter().map(|(_, _, l)| l).collect();
    let points = stages::occlusion_points(&scene, true);
    let fingerprint = if req.from.is_some() || req.dump.is_some() {
        Some(
            Fingerprint::of_scene(&scene, &req.scene)?
                .with_direct_tolerance(settings.direct_tolerance),
        )
    } else {
        None
    };
    if let Some(f) = &fingerprint {
        dump_files.fingerprint(f);
    }

    let (mesh, geom, direct) = if let Some(dir) = &req.from {
        progress("reading the dump");
        Fingerprint::check_dump(dir, fingerprint.as_ref().expect("computed for --from"))?;
        let (mesh, lux, read) = t.time("read dump", || super::restart::read_mesh_direct(dir))?;
        files_read.extend(read);
        let geom = stages::geometry(&mesh, &points, &scene);
        let incident_lm = lux.iter().zip(&geom.areas_m2).map(|(e, a)| e * a).sum();
        let emitted_lm: f64 = luminaires.iter().map(|l| l.flux_lm()).sum();
        let direct = Direct {
            lux,
            emitted_lm,
            incident_lm,
            rays: 0,
            samples: 0,
            // The dump was made at this run's direct tolerance (the fingerprint says so):
            // its contract, τ of each patch's flux, or the conserving stage's round-off.
            error_lm: if settings.direct_tolerance > 0.0 {
                settings.direct_tolerance * incident_lm
            } else {
                crate::radiosity::direct::CONSERVING_ERROR * emitted_lm
            },
        };
        (mesh, geom, direct)
    } else {
        progress("meshing");
        let mesh = t.time("mesh", || {
            stages::mesh(&scene, &req.scene, &luminaires, &points)
        })?;
        let geom = stages::geometry(&mesh, &points, &scene);
        progress(&format!("direct light on {} patches", mesh.patches.len()));
        let direct = t.time("direct", || {
            stages::direct(&geom, &luminaires, settings.direct_tolerance)
        });
        (mesh, geom, direct)
    };

    progress("solving");
    let rad = t.time("interreflection", || {
        stages::interreflect(&geom, &mesh, &direct, &settings, &req.scene, None)
    })?;
    progress("grids");
    let (grids, grid_rays) = t.time("grids", || {
        stages::grids(&scene, &geom, &luminaires, &rad, settings.tolerance)
    });

    let mut outputs = Outputs::default();
    if let (Some(out), Some(name)) = (&req.output, &grid_name) {
        let g = grids.iter().find(|g| &g.name == name).expect("grid exists");
        outputs.add_main(out.clone(), stages::grid_csv(&g.values));
    }
    dump_files.mesh(&mesh);
    dump_files.solved(&mesh, &rad);
    dump_files.commit_into(&mut outputs);

    let report = make_report(req, &geom, luminaires.len(), &rad, grid_rays, &t, &grids);
    Ok(SolveOutcome {
        report,
        grids,
        outputs,
        files_read,
        warnings,
    })
}

fn make_report(
    req: &SolveRequest,
    geom: &Geometry,
    luminaires: usize,
    rad: &Radiosity,
    grid_rays: u64,
    t: &Timings,
    grids: &[GridResult],
) -> SolveReport {
    let j = |x: f64| json_f64(x, 9);
    // Losses within their stage's stated round-off are shown as 0, the round-off beside.
    let reported = rad.balance.reported();
    let mut energy = reported;
    energy.emitted_lm = j(energy.emitted_lm);
    energy.lost_direct_lm = j(energy.lost_direct_lm);
    energy.direct_roundoff_lm = j(energy.direct_roundoff_lm);
    for c in 0..3 {
        energy.absorbed_lm[c] = j(energy.absorbed_lm[c]);
        energy.unshot_lm[c] = j(energy.unshot_lm[c]);
        energy.lost_reflected_lm[c] = j(energy.lost_reflected_lm[c]);
        energy.reflected_roundoff_lm[c] = j(energy.reflected_roundoff_lm[c]);
    }
    SolveReport {
        scene: req.scene.display().to_string(),
        patches: geom.len(),
        occluder_patches: geom.occluder.iter().filter(|o| **o).count(),
        luminaires,
        solver: rad.solver,
        stop_reason: rad.stop_reason.to_string(),
        iterations: rad.work.iterations,
        error_estimate: j(rad.log.last().map(|l| l.error_estimate).unwrap_or(0.0)),
        lost_lm: reported.lost_lm().map(j),
        // The bookkeeping of the true terms; the shown losses may differ by their round-off.
        closure: json_f64(rad.balance.closure(), 3),
        energy,
        work: rad.work,
        rays: rad.work.rays() + grid_rays,
        grid_rays,
        stage_seconds: t
            .stages()
            .iter()
            .map(|(n, s)| (n.clone(), json_f64(*s, 3)))
            .collect(),
        grids: grids.iter().map(grid_report).collect(),
    }
}

fn grid_report(g: &GridResult) -> GridReport {
    let j = |x: f64| json_f64(x, 9);
    let (avg, min, max, u) = grid::stats(&g.values);
    GridReport {
        name: g.name.clone(),
        points: g.values.len(),
        inside_points: g.values.iter().filter(|x| x.inside).count(),
        average_lux: j(avg),
        min_lux: j(min),
        max_lux: j(max),
        uniformity: json_f64(u, 6),
    }
}
