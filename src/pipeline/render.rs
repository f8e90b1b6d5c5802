//! `render`: settings -> luminaires -> mesh -> direct -> interreflect (histogram-gated) ->
//! the picture, each stage only when its output is needed. A restart (`--from`) reads the
//! mesh and radiosities of a dump whose fingerprint matches the scene, and only renders.

use std::path::{Path, PathBuf};

use glam::DVec3;

use super::checkpoint::GateCheckpoint;
use super::dump::Dump;
use super::error::RunWarning;
use super::fingerprint::Fingerprint;
use super::report::{RunReport, Timings};
use super::settings::{Command, Flags, Settings};
use super::stages::{self, Outputs, Progress};
use super::{PipelineError, RenderRequest};
use crate::mesh::Mesh;
use crate::radiosity::stop::{StopCondition, StopReason, StopRule};
use crate::render::gate::{Gate, GateRule};
use crate::render::histogram::{self, Histogram, Region, RegionMask};
use crate::render::{Frame, Renderer, falsecolor, output, tonemap};
use crate::scene::Scene;
use crate::util::json_f64;

/// What a render run produced. Nothing is written: `outputs` holds the files.
#[derive(Debug)]
pub struct RenderOutcome {
    /// The `--json` report.
    pub report: RunReport,
    /// The gate and its log (`None` when restarted from a dump).
    pub gate: Option<Gate>,
    /// The picture and the dump files, to be written together.
    pub outputs: Outputs,
    /// Every file read (for a depfile).
    pub files_read: Vec<PathBuf>,
    /// Warnings, typed.
    pub warnings: Vec<RunWarning>,
}

/// The gate's regions: the whole image, every scene object, and every object's shadow on
/// the floor (when the room has one).
pub fn regions_of(scene: &Scene, mesh: &Mesh) -> Vec<Region> {
    let mut r = vec![Region::image()];
    for o in &scene.objects {
        r.push(Region::object(&o.name));
    }
    if mesh.objects.iter().any(|o| o == "floor") {
        for o in &scene.objects {
            r.push(Region::shadow(&o.name, "floor"));
        }
    }
    r
}

/// The histogram threshold and the error threshold of a rule.
pub fn thresholds(rule: &StopRule) -> (Option<f64>, Option<f64>) {
    let mut h = None;
    let mut e = None;
    for c in &rule.conditions {
        match *c {
            StopCondition::Histogram(x) => h = Some(x),
            StopCondition::Error(x) => e = Some(x),
            _ => {}
        }
    }
    (h, e)
}

/// Everything the last stage needs, however it was obtained.
struct Solved {
    mesh: Mesh,
    exitance: Vec<[f64; 3]>,
    illuminance_lux: Vec<f64>,
    gate: Option<Gate>,
    iterations: Option<usize>,
    /// The solver's unshot fraction and error estimate at its stop.
    last: Option<(f64, f64)>,
}

/// Run `candela render` without progress output.
pub fn render(req: &RenderRequest) -> Result<RenderOutcome, PipelineError> {
    render_with(req, &stages::silent)
}

/// Run `candela render`, reporting progress to `progress`.
pub fn render_with(
    req: &RenderRequest,
    progress: Progress,
) -> Result<RenderOutcome, PipelineError> {
    let mut t = Timings::new();
    let mut files_read: Vec<PathBuf> = Vec::new();
    let mut warnings: Vec<RunWarning> = Vec::new();
    let mut dump = Dump::new(req.dump.clone());

    progress("reading the scene");
    let scene = t.time("scene", || {
        stages::load_scene(&req.scene, &mut files_read, &mut warnings)
    })?;
    let settings = Settings::resolve(&req.flags, &scene, &req.scene, Command::Render)?;
    let camera = settings.camera.clone().expect("render resolves a camera");
    camera
        .view()
        .map_err(|e| PipelineError::in_file(&req.scene, e))?;
    let points = stages::occlusion_points(&scene, false);
    let fingerprint = if req.from.is_some() || req.dump.is_some() {
        Some(
            Fingerprint::of_scene(&scene, &req.scene)?
                .with_direct_tolerance(settings.direct_tolerance),
        )
    } else {
        None
    };
    if let Some(f) = &fingerprint {
        dump.fingerprint(f);
    }

    let solved = match &req.from {
        Some(from) => {
            progress("reading the dump");
            Fingerprint::check_dump(from, fingerprint.as_ref().expect("computed for --from"))?;
            let (mesh, exitance, lux, read) =
                t.time("read dump", || super::restart::read_solved(from))?;
            files_read.extend(read);
            files_read.extend(scene.luminaires.iter().map(|l| l.file.clone()));
            Solved {
                mesh,
                exitance,
                illuminance_lux: lux,
                gate: None,
                iterations: None,
                last: None,
            }
        }
        None => solve_gated(
            req,
            &scene,
            &settings,
            &camera,
            &points,
            progress,
            &mut t,
            &mut dump,
            &mut files_read,
            &mut warnings,
        )?,
    };

    progress("rendering");
    let (frame, vis, masks) = t.time("render", || -> Result<_, PipelineError> {
        let r = Renderer::new(&solved.mesh, &camera)
            .map_err(|e| PipelineError::in_file(&req.scene, e))?;
        let frame = r.shade(&solved.exitance, Some(&solved.illuminance_lux));
        let regions = regions_of(&scene, &solved.mesh);
        let masks = histogram::masks(&solved.mesh, &r.visibility, &regions, &points)
            .map_err(|e| PipelineError::in_file(&req.scene, e))?;
        Ok((frame, r.visibility, masks))
    })?;
    let mut outputs = Outputs::default();
    let view = camera
        .view()
        .map_err(|e| PipelineError::in_file(&req.scene, e))?;
    outputs.add_main(req.output.clone(), picture_bytes(req, &frame, &vis, &view)?);
    dump.images(&frame, &vis, &masks);
    if let Some(dir) = &req.dump {
        // The main picture may be one of the dump's own files (the demo's render.png).
        dump.forget(|name| dir.join(name) == req.output);
    }
    dump.commit_into(&mut outputs);

    let (stages, peak) = RunReport::timings(&t);
    let last_row = solved.gate.as_ref().and_then(|g| g.rows.last());
    let report = RunReport {
        stages,
        peak_memory_bytes: peak,
        patches: solved.mesh.patches.len(),
        iterations: solved.iterations,
        checkpoints: solved.gate.as_ref().map_or(0, |g| g.rows.len()),
        stop_rule: settings.stop_text.clone(),
        unshot_fraction: solved.last.map(|p| json_f64(p.0, 4)),
        estimated_error: solved.last.map(|p| json_f64(p.1, 4)),
        histogram_change: last_row
            .and_then(|r| r.max_change())
            .map(|c| json_f64(c, 4)),
        region_means_cd_m2: masks
            .iter()
            .map(|m| {
                let mean = histogram::mean_luminance(&frame, m);
                (m.name.clone(), json_f64(mean, 6))
            })
            .collect(),
        outputs: outputs
            .paths()
            .iter()
            .map(|p| p.display().to_string())
            .collect(),
        warnings: warnings.iter().map(RunWarning::to_line).collect(),
    };
    Ok(RenderOutcome {
        report,
        gate: solved.gate,
        outputs,
        files_read,
        warnings,
    })
}

/// Luminaires, mesh, direct and the histogram-gated interreflection.
#[allow(clippy::too_many_arguments)]
fn solve_gated(
    req: &RenderRequest,
    scene: &Scene,
    settings: &Settings,
    camera: &crate::render::Camera,
    points: &[DVec3],
    progress: Progress,
    t: &mut Timings,
    dump: &mut Dump,
    files_read: &mut Vec<PathBuf>,
    warnings: &mut Vec<RunWarning>,
) -> Result<Solved, PipelineError> {
    progress("reading luminaires");
    let lums = t.time("photometry", || {
        stages::load_luminaires(scene, files_read, warnings)
    })?;
    for (name, d, _) in &lums {
        dump.luminaire(name, d);
    }
    progress("meshing");
    let luminaires: Vec<_> = lums.into_iter().map(|(_, _, l)| l).collect();
    let mesh = t.time("mesh", || {
        stages::mesh(scene, &req.scene, &luminaires, points)
    })?;
    dump.mesh(&mesh);
    progress(&format!("direct light on {} patches", mesh.patches.len()));
    let geom = t.time("geometry", || stages::geometry(&mesh, points, scene));
    let direct = t.time("direct", || {
        stages::direct(&geom, &luminaires, settings.direct_tolerance)
    });

    let (hist_t, err_t) = thresholds(&settings.stop);
    let (result, mut gate) = {
        let gate_view =
            Renderer::new(&mesh, camera).map_err(|e| PipelineError::in_file(&req.scene, e))?;
        let masks = histogram::masks(
            &mesh,
            &gate_view.visibility,
            &regions_of(scene, &mesh),
            points,
        )
        .map_err(|e| PipelineError::in_file(&req.scene, e))?;
        let rule = GateRule {
            histogram: hist_t,
            error: None,
            every: settings.every,
        };
        let mut cp = GateCheckpoint::new(&gate_view, Gate::new(rule, masks), settings.every);
        cp.on_row = Some(Box::new(move |row| {
            let change = row
                .max_change()
                .map(|c| format!("{}%", crate::util::fixed(c * 100.0, 3)))
                .unwrap_or_else(|| "-".into());
            progress(&format!(
                "solving: iteration {}, image change {change}",
                row.progress.iteration
            ));
        }));
        progress("solving");
        let result = t.time("solve", || {
            stages::interreflect(&geom, &mesh, &direct, settings, &req.scene, Some(&mut cp))
        })?;
        (result, cp.gate)
    };
    let log = &result.log;
    let stop_it = (result.stop_reason == StopReason::Converged)
        .then(|| log.last().map(|l| l.iteration as usize))
        .flatten();
    gate.settle(
        |it| {
            log.iter()
                .find(|l| l.iteration as usize == it)
                .map(|l| (l.unshot_fraction, l.error_estimate))
        },
        err_t,
        stop_it,
    );
    if let Some(message) = gate.warning() {
        warnings.push(RunWarning {
            file: None,
            pos: None,
            message,
        });
    }
    dump.solved(&mesh, &result);
    dump.gate(&gate);
    Ok(Solved {
        illuminance_lux: result.illuminance_lux(&mesh),
        iterations: Some(result.work.iterations as usize),
        last: log.last().map(|l| (l.unshot_fraction, l.error_estimate)),
        exitance: result.exitance,
        gate: Some(gate),
        mesh,
    })
}

/// The bytes of the requested picture, by extension: `.hdr` float luminance, else PNG
/// (false colour when asked).
fn picture_bytes(
    req: &RenderRequest,
    frame: &Frame,
    vis: &crate::render::Visibility,
    view: &crate::render::View,
) -> Result<Vec<u8>, PipelineError> {
    let ext = req
        .output
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase);
    if ext.as_deref() == Some("hdr") {
        return Ok(output::hdr_bytes_in(
            &frame.luminance_cd_m2,
            frame.width,
            frame.height,
            req.hdr_units,
            Some(view),
        ));
    }
    let (rgb, w) = match req.false_color {
        Some(q) => {
            let (rgb, w, _) = falsecolor::falsecolor(frame, vis, q, req.false_color_top);
            (rgb, w)
        }
        None => (tonemap::tonemap(frame, req.exposure).0, frame.width),
    };
    output::png_bytes(&rgb, w, frame.height).map_err(|e| PipelineError::in_file(&req.output, e))
}

/// Histograms of every region at the fixed range of `reference`.
pub fn histograms(frame: &Frame, masks: &[RegionMask], range: (f64, f64)) -> Vec<Histogram> {
    masks
        .iter()
        .map(|m| Histogram::of(frame, m, range))
        .collect()
}

/// A render request with the settings left to the scene and the defaults.
pub fn request(scene: &Path, output: &Path) -> RenderRequest {
    RenderRequest {
        scene: scene.to_path_buf(),
        output: output.to_path_buf(),
        dump: None,
        from: None,
        flags: Flags::default(),
        false_color: None,
        exposure: tonemap::Exposure::Auto,
        false_color_top: None,
        hdr_units: Default::default(),
    }
}
