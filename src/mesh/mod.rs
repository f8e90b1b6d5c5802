//! Patches: the surfaces of a scene cut into pieces small enough to carry one radiosity.
//!
//! [`build`] turns a [`crate::scene::Scene`] into a [`Mesh`]: the room's six faces (normals
//! into the room), the built-in furniture's boxes (normals out of the boxes; faces hidden
//! against the floor, a wall or another box of the same piece are not emitted) and OBJ
//! polygons. Every planar convex quad becomes an `n x m` grid of quads and every triangle an
//! `N x N` grid of similar triangles (N = 2^k is k rounds of midpoint splitting), with no
//! edge longer than `[mesh] patch_size`; the vertices of one surface are shared between its
//! patches, so a renderer can interpolate vertex radiosity (Gouraud). Vertices are not
//! shared across surfaces (radiosity is discontinuous at a room's corners), except within
//! an OBJ object between faces that meet in one plane (and the triangles of one split
//! polygon), where corners at bit-identical positions are welded.
//!
//! [`refine`] splits patches where the direct illuminance changes fast; [`dump`] writes
//! `mesh.obj` and `mesh.json`.

mod build;
pub mod dump;
mod furniture;
mod polygon;
mod refine;

use glam::DVec3;
use serde::{Deserialize, Serialize};

pub use build::{MeshError, MeshReport, SLIVER_ASPECT, build, build_with_report};
pub use refine::{RefineReport, RefineRule, refine, refine_oriented, refine_with_report};

/// One patch: a planar triangle or quad with shared vertices.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Patch {
    /// Indices into [`Mesh::vertices`], counter-clockwise seen from the front (3 or 4).
    pub corners: Vec<u32>,
    /// Unit normal of the front (lit) side.
    pub normal: DVec3,
    /// Area, m^2.
    pub area_m2: f64,
    /// Centroid, m.
    pub centroid: DVec3,
    /// Diffuse reflectance per channel (r, g, b), each in [0, 1).
    pub reflectance: [f64; 3],
    /// Index into [`Mesh::objects`]: which scene object the patch belongs to.
    pub object: u32,
}

/// The patches of a scene.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct Mesh {
    /// Shared vertex positions, m.
    pub vertices: Vec<DVec3>,
    /// Patches.
    pub patches: Vec<Patch>,
    /// Object names (`floor`, `walls`, `table`...), indexed by [`Patch::object`].
    pub objects: Vec<String>,
}

impl Mesh {
    /// Sum of all patch areas, m^2 (summed in patch order).
    pub fn total_area_m2(&self) -> f64 {
        self.patches.iter().map(|p| p.area_m2).sum()
    }

    /// Sum of the areas of the patches of object `name`, m^2.
    pub fn object_area_m2(&self, name: &str) -> f64 {
        match self.objects.iter().position(|o| o == name) {
            Some(i) => self
                .patches
                .iter()
                .filter(|p| p.object == i as u32)
                .map(|p| p.area_m2)
                .sum(),
            None => 0.0,
        }
    }

    /// The corner positions of patch `i`.
    pub fn corners(&self, i: usize) -> Vec<DVec3> {
        self.patches[i]
            .corners
            .iter()
            .map(|&c| self.vertices[c as usize])
            .collect()
    }

    /// For each vertex, the patches that have it as a corner, in patch order.
    pub fn vertex_patches(&self) -> Vec<Vec<u32>> {
        let mut out = vec![Vec::new(); self.vertices.len()];
        for (i, p) in self.patches.iter().enumerate() {
            for &c in &p.corners {
                out[c as usize].push(i as u32);
            }
        }
        out
    }

    /// Per-vertex values from per-patch values (for Gouraud shading): at each vertex, the
    /// area-weighted mean of the patches that have it as a corner (summed in patch order, so
    /// the result is deterministic). A vertex no patch uses gets 0.
    pub fn vertex_average(&self, per_patch: &[f64]) -> Vec<f64> {
        let mut sum = vec![0.0; self.vertices.len()];
        let mut weight = vec![0.0; self.vertices.len()];
        for (p, v) in self.patches.iter().zip(per_patch) {
            for &c in &p.corners {
                sum[c as usize] += p.area_m2 * v;
                weight[c as usize] += p.area_m2;
            }
        }
        sum.iter()
            .zip(&weight)
            .map(|(s, w)| if *w > 0.0 { s / w } else { 0.0 })
            .collect()
    }

    /// Check the invariants later stages rely on: 3 or 4 corners, indices in range, a unit
    /// normal agreeing with the corners' winding, a positive finite area matching the
    /// corners, planar quads, reflectances in [0, 1), object indices in range, finite
    /// vertices. Returns the first problem.
    pub fn validate(&self) -> Result<(), String> {
        for (i, v) in self.vertices.iter().enumerate() {
            if !v.is_finite() {
                return Err(format!("vertex {i} is not finite"));
            }
        }
        for (i, p) in self.patches.iter().enumerate() {
            let n = p.corners.len();
            if !(3..=4).contains(&n) {
                return Err(format!("patch {i} has {n} corners (3 or 4 expected)"));
            }
            if let Some(c) = p
                .corners
                .iter()
                .find(|&&c| c as usize >= self.vertices.len())
            {
                return Err(format!(
                    "patch {i} names vertex {c}, beyond the {} vertices",
                    self.vertices.len()
                ));
            }
            if (p.normal.length() - 1.0).abs() > 1e-9 {
                return Err(format!(
                    "patch {i} normal is not unit (length {})",
                    p.normal.length()
                ));
            }
            if !(p.area_m2.is_finite() && p.area_m2 > 0.0) {
                return Err(format!("patch {i} area {} is not positive", p.area_m2));
            }
            if !p.centroid.is_finite() {
                return Err(format!("patch {i} centroid is not finite"));
            }
            let c = self.corners(i);
            let (area, normal) = polygon::area_normal(&c);
            if (area - p.area_m2).abs() > 1e-9 * p.area_m2.max(area) {
                return Err(format!(
                    "patch {i} area {} differs from its corners' {area}",
                    p.area_m2
                ));
            }
            if normal.dot(p.normal) < 1.0 - 1e-9 {
                return Err(format!(
                    "patch {i} normal disagrees with its corners' winding"
                ));
            }
            let size = c.iter().map(|q| (*q - c[0]).length()).fold(0.0, f64::max);
            // Relative to the patch, plus a few ulps of the coordinates (a millimetre patch
            // a kilometre from the origin carries 1e-13 m of rounding).
            let ulps =
                8.0 * f64::EPSILON * c.iter().map(|q| q.abs().max_element()).fold(0.0, f64::max);
            for q in &c {
                if (*q - c[0]).dot(p.normal).abs() > 1e-9 * size + ulps {
                    return Err(format!("patch {i} is not planar"));
                }
            }
            if !p.reflectance.iter().all(|r| (0.0..1.0).contains(r)) {
                return Err(format!(
                    "patch {i} reflectance {:?} is outside [0, 1)",
                    p.reflectance
                ));
            }
            if p.object as usize >= self.objects.len() {
                return Err(format!(
                    "patch {i} names object {}, beyond the {} objects",
                    p.object,
                    self.objects.len()
                ));
            }
        }
        Ok(())
    }
}
