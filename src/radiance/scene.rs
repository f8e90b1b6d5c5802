//! A scene as a Radiance scene: the geometry candela meshes, as polygons with `plastic`
//! materials of the same reflectance, the luminaires as [`super::luminaire`] files placed
//! with `xform`, and a points file per calculation grid.
//!
//! The polygons are the mesh's own surfaces before they are cut into patches (the scene
//! meshed at a patch size larger than the room, with refinement off), so Radiance sees
//! exactly the faces candela lights: furniture faces against the floor left out, the table
//! top's underside cut around the legs, OBJ faces lifted off the room's surfaces.
//!
//! Run from inside the folder (`xform` and `oconv` resolve the file names there):
//! `oconv scene.rad > scene.oct; rtrace -h -I -ab 0 scene.oct < GRID.pts`.

use std::fmt::Write as _;
use std::sync::Arc;

use glam::DVec3;

use super::luminaire::{LuminaireOptions, identifier, to_rad};
use crate::mesh::{self, Mesh};
use crate::photometry::Distribution;
use crate::scene::Scene;
use crate::util::shortest as num;

/// How to export.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ExportOptions {
    /// Every luminaire as a 1 mm sphere (see [`LuminaireOptions::point_source`]).
    pub point_sources: bool,
}

/// The files of an exported scene: (name inside the folder, contents), in a fixed order.
#[derive(Debug, Clone, PartialEq)]
pub struct RadScene {
    /// `scene.rad`, then each luminaire's `.rad` and `.dat`, then each grid's `.pts`.
    pub files: Vec<(String, String)>,
    /// What does not carry over, for people.
    pub notes: Vec<String>,
}

/// Why a scene cannot be exported.
#[derive(Debug, thiserror::Error)]
pub enum ExportError {
    /// The scene could not be meshed.
    #[error("cannot mesh the scene for Radiance: {0}")]
    Mesh(#[from] mesh::MeshError),
    /// Luminaires and distributions do not pair up.
    #[error("{luminaires} luminaires but {distributions} distributions")]
    Count {
        /// Scene luminaires.
        luminaires: usize,
        /// Distributions given.
        distributions: usize,
    },
}

/// Export `scene`, whose luminaires' photometry is `distributions` (one per
/// `scene.luminaires`, in order).
pub fn export_scene(
    scene: &Scene,
    distributions: &[Arc<Distribution>],
    opts: &ExportOptions,
) -> Result<RadScene, ExportError> {
    if distributions.len() != scene.luminaires.len() {
        return Err(ExportError::Count {
            luminaires: scene.luminaires.len(),
            distributions: distributions.len(),
        });
    }
    let mesh = surfaces(scene)?;
    let mut files = Vec::new();
    let mut notes = Vec::new();
    let mut text = String::from(
        "# candela: Radiance scene (run from this folder)\n\
         #   oconv scene.rad > scene.oct\n\
         #   rtrace -h -I -ab 0 scene.oct < GRID.pts   (lux = 179 (0.265 R + 0.670 G + 0.065 B))\n",
    );
    text.push_str(&geometry_text(&mesh));
    let mut lum_files = Vec::new();
    for (l, d) in scene.luminaires.iter().zip(distributions) {
        let name = identifier(&l.name);
        let lum = to_rad(
            d,
            &name,
            &LuminaireOptions {
                point_source: opts.point_sources,
                // The TILT factor at the placed tilt, baked in as candela's scene applies
                // it: Radiance's tilt.cal reads lamp geometries 2 and 3 at other angles.
                multiplier: l.flux_scale * d.tilt_factor_at(l.tilt_deg()),
                tilt: false,
                ..Default::default()
            },
        );
        notes.extend(
            lum.notes
                .iter()
                .map(|n| format!("luminaire {}: {n}", l.name)),
        );
        let p = l.position_m;
        let r = l.rotation_deg;
        let mut cmd = format!("!xform -n {name}");
        for (axis, a) in [("x", r.x), ("y", r.y), ("z", r.z)] {
            if a != 0.0 {
                let _ = write!(cmd, " -r{axis} {}", num(a));
            }
        }
        let _ = writeln!(
            text,
            "\n# luminaire {}\n{cmd} -t {} {} {} {name}.rad",
            l.name,
            num(p.x),
            num(p.y),
            num(p.z)
        );
        lum_files.push((format!("{name}.rad"), lum.rad));
        lum_files.push((format!("{name}.dat"), lum.dat));
    }
    files.push(("scene.rad".to_string(), text));
    files.extend(lum_files);
    for g in &scene.grids {
        files.push((
            format!("{}.pts", identifier(&g.name)),
            points_text(&g.points(), g.normal()),
        ));
    }
    Ok(RadScene { files, notes })
}

/// The scene's surfaces, each one polygon where candela's mesher keeps it whole.
fn surfaces(scene: &Scene) -> Result<Mesh, mesh::MeshError> {
    let mut coarse = scene.clone();
    let extent = scene
        .room
        .as_ref()
        .map(|r| r.size_m.length())
        .unwrap_or(100.0);
    coarse.mesh.patch_size_m = 4.0 * extent.max(1.0) + 1e3;
    coarse.mesh.max_aspect = 1e12;
    coarse.mesh.refine_depth = 0;
    mesh::build(&coarse)
}

/// Materials (one per object and reflectance, in first-use order) and polygons.
fn geometry_text(mesh: &Mesh) -> String {
    let mut materials: Vec<(u32, [f64; 3])> = Vec::new();
    let mut s = String::new();
    let mut body = String::new();
    for (i, p) in mesh.patches.iter().enumerate() {
        let key = (p.object, p.reflectance);
        let m = match materials.iter().position(|k| *k == key) {
            Some(m) => m,
            None => {
                let [r, g, b] = p.reflectance;
                let obj = identifier(&mesh.objects[p.object as usize]);
                let _ = writeln!(
                    s,
                    "void plastic {obj}_m{}\n0\n0\n5 {} {} {} 0 0\n",
                    materials.len(),
                    num(r),
                    num(g),
                    num(b)
                );
                materials.push(key);
                materials.len() - 1
            }
        };
        let obj = identifier(&mesh.objects[p.object as usize]);
        let corners: Vec<String> = p
            .corners
            .iter()
            .map(|&c| {
                let v = mesh.vertices[c as usize];
                format!("{} {} {}", num(v.x), num(v.y), num(v.z))
            })
            .collect();
        let _ = writeln!(
            body,
            "{obj}_m{m} polygon {obj}.{i}\n0\n0\n{}\n  {}\n",
            3 * corners.len(),
            corners.join("\n  ")
        );
    }
    s.push_str(&body);
    s
}

/// `x y z nx ny nz` per point, the format `rtrace -I` reads.
pub fn points_text(points: &[DVec3], normal: DVec3) -> String {
    let mut s = String::new();
    for p in points {
        let _ = writeln!(
            s,
            "{} {} {} {} {} {}",
            num(p.x),
            num(p.y),
            num(p.z),
            num(normal.x),
            num(normal.y),
            num(normal.z)
        );
    }
    s
}
