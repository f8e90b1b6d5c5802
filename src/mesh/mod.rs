//! Patches: the surfaces of a scene cut into pieces small enough to carry one radiosity.
//!
//! [`build`] turns a [`crate::scene::Scene`] into a [`Mesh`]: the room's six faces (normals
//! into the room), the built-in furniture's boxes (normals out of the boxes; faces against
//! the floor, a wall or the ceiling are not emitted, and the parts of faces covered by
//! another box of the same piece, such as the table top's underside on its legs, are cut
//! out; the faces of a piece lying in one plane are one surface) and OBJ polygons. Every planar convex quad becomes an `n x m` grid of quads and every triangle an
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
pub use refine::{
    Illuminance, RefineReport, RefineRule, refine, refine_oriented, refine_with_report,
};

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

/// A T-vertex: [`Mesh::hanging_vertices`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct HangingVertex {
    /// The vertex lying inside the edge.
    pub vertex: u32,
    /// The patch whose edge it lies in.
    pub patch: u32,
    /// Which edge: from corner `edge` to corner `edge + 1` (cyclic).
    pub edge: u8,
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

    /// Vertices that lie strictly inside an edge of another patch of the same surface
    /// (same object, normals within 1e-9, on the edge's line to 1e-9 of its length) without
    /// being one of its ends: T-vertices, where a Gouraud renderer's vertex values on the two
    /// sides of the edge disagree and shading shows a seam. A conforming mesh has none.
    /// Surfaces of different objects or orientations may meet anywhere (radiosity is
    /// discontinuous there, and the renderer does not smooth across them). Sorted by patch,
    /// edge, vertex.
    pub fn hanging_vertices(&self) -> Vec<HangingVertex> {
        let by_vertex = self.vertex_patches();
        let mut out = Vec::new();
        for (obj, _) in self.objects.iter().enumerate() {
            let mine: Vec<usize> = (0..self.patches.len())
                .filter(|&i| self.patches[i].object == obj as u32)
                .collect();
            // A uniform grid of cells as large as the object's longest edge: an edge's box
            // then meets at most 2 x 2 x 2 cells.
            let mut cell_m: f64 = 0.0;
            for &i in &mine {
                let c = self.corners(i);
                for j in 0..c.len() {
                    cell_m = cell_m.max((c[(j + 1) % c.len()] - c[j]).length());
                }
            }
            if !(cell_m > 0.0 && cell_m.is_finite()) {
                continue;
            }
            let cell = |p: DVec3| -> [i64; 3] {
                let q = (p / cell_m).floor();
                [q.x as i64, q.y as i64, q.z as i64]
            };
            let mut grid: std::collections::BTreeMap<[i64; 3], Vec<u32>> = Default::default();
            let mut seen = std::collections::BTreeSet::new();
            for &i in &mine {
                for &c in &self.patches[i].corners {
                    if seen.insert(c) {
                        grid.entry(cell(self.vertices[c as usize]))
                            .or_default()
                            .push(c);
                    }
                }
            }
            for &i in &mine {
                let p = &self.patches[i];
                let k = p.corners.len();
                for e in 0..k {
                    let (ia, ib) = (p.corners[e], p.corners[(e + 1) % k]);
                    let (a, b) = (self.vertices[ia as usize], self.vertices[ib as usize]);
                    let d = b - a;
                    let len2 = d.length_squared();
                    if len2.is_nan() || len2 <= 0.0 {
                        continue;
                    }
                    let tol = 1e-9 * len2.sqrt()
                        + 8.0 * f64::EPSILON * a.abs().max(b.abs()).max_element();
                    let (lo, hi) = (cell(a.min(b)), cell(a.max(b)));
                    let mut found = Vec::new();
                    for x in lo[0]..=hi[0] {
                        for y in lo[1]..=hi[1] {
                            for z in lo[2]..=hi[2] {
                                for &v in grid.get(&[x, y, z]).into_iter().flatten() {
                                    if v == ia || v == ib {
                                        continue;
                                    }
                                    let q = self.vertices[v as usize];
                                    let t = (q - a).dot(d) / len2;
                                    if !(t > 1e-9 && t < 1.0 - 1e-9) {
                                        continue;
                                    }
                                    if (a + d * t - q).length() > tol {
                                        continue;
                                    }
                                    let same_surface = by_vertex[v as usize].iter().any(|&o| {
                                        let o = &self.patches[o as usize];
                                        o.object == p.object && o.normal.dot(p.normal) > 1.0 - 1e-9
                                    });
                                    if same_surface {
                                        found.push(v);
                                    }
                                }
                            }
                        }
                    }
                    found.sort_unstable();
                    out.extend(found.into_iter().map(|vertex| HangingVertex {
                        vertex,
                        patch: i as u32,
                        edge: e as u8,
                    }));
                }
            }
        }
        out.sort_by_key(|h| (h.patch, h.edge, h.vertex));
        out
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
