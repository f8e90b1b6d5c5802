//! The stage functions that [`super::solve()`] and [`super::render()`] compose: load
//! luminaires -> mesh -> direct -> interreflect (with the checkpoint hook) -> grids; the
//! render stage's own pieces live in `pipeline::render`.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use glam::DVec3;

use super::error::RunWarning;
use super::settings::Settings;
use super::{PipelineError, mesh_stage};
use crate::mesh::Mesh;
use crate::photometry::Distribution;
use crate::radiosity::grid::{self, GridValue};
use crate::radiosity::stop::Checkpoint;
use crate::radiosity::{self, Direct, Geometry, Luminaire, Radiosity};
use crate::scene::Scene;

/// A progress callback: one short line per step ("meshing", "solving: iteration 12 …").
/// The library never draws; the CLI's spinner is one implementation.
pub type Progress<'a> = &'a dyn Fn(&str);

/// A progress callback that shows nothing.
pub fn silent(_: &str) {}

/// The scene file, its warnings (as [`RunWarning`]s) and the files it read.
pub fn load_scene(
    path: &Path,
    files_read: &mut Vec<PathBuf>,
    warnings: &mut Vec<RunWarning>,
) -> Result<Scene, PipelineError> {
    let (scene, scene_warnings, files) = crate::scene::load(path)?;
    warnings.extend(scene_warnings.into_iter().map(|w| RunWarning {
        file: Some(w.file),
        pos: w.pos,
        message: w.message,
    }));
    files_read.extend(files);
    Ok(scene)
}

/// Load every luminaire's photometry: (name, distribution, placed luminaire) per scene
/// luminaire; their warnings and the files read are appended.
pub fn load_luminaires(
    scene: &Scene,
    files_read: &mut Vec<PathBuf>,
    warnings: &mut Vec<RunWarning>,
) -> Result<Vec<(String, Arc<Distribution>, Luminaire)>, PipelineError> {
    let mut out = Vec::new();
    for l in &scene.luminaires {
        let loaded = crate::input::load(&l.file, &crate::input::LoadOptions::default())?;
        warnings.extend(loaded.warnings.iter().map(|w| RunWarning {
            file: Some(loaded.display.clone()),
            pos: w.pos,
            message: w.message.clone(),
        }));
        files_read.extend(loaded.files_read.iter().cloned());
        let d = Arc::new(loaded.distribution);
        let lum = Luminaire::new(
            d.clone(),
            l.position_m,
            l.rotation(),
            l.flux_scale * d.tilt_factor_at(l.tilt_deg()),
        );
        out.push((l.name.clone(), d, lum));
    }
    Ok(out)
}

/// The points that decide which patches can occlude: luminaire positions, and the grid
/// points when the run computes grids.
pub fn occlusion_points(scene: &Scene, with_grids: bool) -> Vec<DVec3> {
    let mut points: Vec<DVec3> = scene.luminaires.iter().map(|l| l.position_m).collect();
    if with_grids {
        for g in &scene.grids {
            points.extend(g.points());
        }
    }
    points
}

/// The mesh stage: the scene's patches, refined under the luminaires.
pub fn mesh(
    scene: &Scene,
    scene_file: &Path,
    luminaires: &[Luminaire],
    points: &[DVec3],
) -> Result<Mesh, PipelineError> {
    mesh_stage::mesh_scene(scene, luminaires, points)
        .map_err(|e| PipelineError::in_file(scene_file, e))
}

/// The geometry the direct and interreflection stages trace in.
pub fn geometry(mesh: &Mesh, points: &[DVec3], scene: &Scene) -> Geometry {
    mesh_stage::enclosed(Geometry::new(mesh, points), scene)
}

/// The direct stage: illuminance per patch from the photometric data, to relative error
/// `tolerance` per patch (`radiosity::direct_within`), or with each luminaire's flux
/// conserved on every patch (`radiosity::direct`) when `tolerance` is 0 (README, "Error
/// against run time").
pub fn direct(geometry: &Geometry, luminaires: &[Luminaire], tolerance: f64) -> Direct {
    if tolerance > 0.0 {
        radiosity::direct_within(geometry, luminaires, tolerance)
    } else {
        radiosity::direct(geometry, luminaires)
    }
}

/// The interreflection stage, with the render's histogram checkpoint when there is one.
pub fn interreflect(
    geometry: &Geometry,
    mesh: &Mesh,
    direct: &Direct,
    settings: &Settings,
    scene_file: &Path,
    checkpoint: Option<&mut dyn Checkpoint>,
) -> Result<Radiosity, PipelineError> {
    let reflectance: Vec<[f64; 3]> = mesh.patches.iter().map(|p| p.reflectance).collect();
    let opts = radiosity::SolveOptions {
        solver: settings.solver,
        stop: settings.stop.clone(),
        hierarchy_tolerance: settings.tolerance,
        ..Default::default()
    };
    radiosity::solve(geometry, &reflectance, direct, &opts, checkpoint)
        .map_err(|e| PipelineError::in_file(scene_file, e))
}

/// One grid's values.
#[derive(Debug, Clone)]
pub struct GridResult {
    /// The grid's name.
    pub name: String,
    /// Illuminance per point, in the grid's point order.
    pub values: Vec<GridValue>,
}

/// The grids stage: illuminance on every calculation grid of the scene, and the rays cast.
/// Both parts to the hierarchy's `tolerance`: the reflected part gathered through the
/// patch trees, the direct part by the budgeted point rule (a grid point is an output; a
/// patch only feeds the interreflection, so the direct stage's looser `--direct-tolerance`
/// is not the points'). On the office of issue 9 that rule is within 0.07 % RMS of a
/// brute-force integral on the work plane; the conserving point rule was 0.5 % RMS and
/// 0.36 % low in the mean.
pub fn grids(
    scene: &Scene,
    geometry: &Geometry,
    luminaires: &[Luminaire],
    radiosity: &Radiosity,
    tolerance: f64,
) -> (Vec<GridResult>, u64) {
    let mut out = Vec::new();
    let mut rays = 0;
    if scene.grids.is_empty() {
        return (out, rays);
    }
    let light = grid::GridLight::new(geometry, luminaires, radiosity, tolerance);
    for g in &scene.grids {
        let (values, r) = light.illuminance(&g.points(), g.normal());
        rays += r;
        out.push(GridResult {
            name: g.name.clone(),
            values,
        });
    }
    (out, rays)
}

/// `x,y,z,lux` with fixed decimals (0.1 mm and 0.1 mlx), `-0` normalised.
pub fn grid_csv(vals: &[GridValue]) -> String {
    use crate::util::fixed;
    let mut s = String::from("x,y,z,lux\n");
    for v in vals {
        let p = v.position;
        s.push_str(&format!(
            "{},{},{},{}\n",
            fixed(p.x, 4),
            fixed(p.y, 4),
            fixed(p.z, 4),
            fixed(v.lux, 4)
        ));
    }
    s
}

/// The files a run hands back to be written (atomically, all or none, by the caller).
#[derive(Debug, Clone, Default)]
pub struct Outputs {
    /// (path, bytes), in the order they were produced.
    pub files: Vec<(PathBuf, Vec<u8>)>,
    /// The command's main output, the target make names: it must end up newer than the
    /// inputs, so it is touched when its bytes did not change (see `util::AtomicOutputs`).
    pub main: Option<PathBuf>,
}

impl Outputs {
    /// Queue a secondary file.
    pub fn add(&mut self, path: impl Into<PathBuf>, bytes: impl Into<Vec<u8>>) {
        self.files.push((path.into(), bytes.into()));
    }
    /// Queue the main output.
    pub fn add_main(&mut self, path: impl Into<PathBuf>, bytes: impl Into<Vec<u8>>) {
        let path = path.into();
        self.main = Some(path.clone());
        self.files.push((path, bytes.into()));
    }
    /// The paths, in order (a depfile's targets).
    pub fn paths(&self) -> Vec<PathBuf> {
        self.files.iter().map(|(p, _)| p.clone()).collect()
    }
    /// The bytes queued for `path`.
    pub fn get(&self, path: &Path) -> Option<&[u8]> {
        self.files
            .iter()
            .find(|(p, _)| p == path)
            .map(|(_, b)| b.as_slice())
    }
}
