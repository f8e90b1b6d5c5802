//! The mesh as the transport sees it: polygons, and which patches can block anything.
//!
//! A patch whose plane has every vertex of the scene (and every luminaire and grid point)
//! on its front side, or in it, cannot block a segment between two such points: the
//! segment would have to cross the plane. The walls, floor and ceiling of a closed box
//! room are all such *boundary* patches; furniture is not. Only the other patches (the
//! occluders) go into the BVH, and when there are none the scene cannot occlude at all:
//! no shadow ray and no visibility ray is cast.

use std::collections::BTreeMap;

use glam::DVec3;

use super::bvh::Bvh;
use super::form_factor::{PatchRef, diameter, sample_points};
use crate::mesh::Mesh;

/// Patch polygons, sizes and the occluder BVH.
#[derive(Debug, Clone)]
pub struct Geometry {
    /// Corner positions per patch.
    pub polys: Vec<Vec<DVec3>>,
    /// Unit normals.
    pub normals: Vec<DVec3>,
    /// Areas, m^2.
    pub areas_m2: Vec<f64>,
    /// Centroids.
    pub centroids: Vec<DVec3>,
    /// Diameters (twice the largest centroid-to-corner distance), m.
    pub diameters_m: Vec<f64>,
    /// Per patch: can it block a segment between scene points?
    pub occluder: Vec<bool>,
    /// Per patch: its object (index into the mesh's object names).
    pub objects: Vec<u32>,
    /// When the scene is a box room with everything inside it: the room's openings. Then
    /// every patch's form factors must sum to 1 minus its form factor to the openings, a
    /// target the hierarchical solver holds its couplings to.
    pub enclosure: Option<Vec<Vec<DVec3>>>,
    /// BVH over the occluders only; `None` when the scene cannot occlude.
    pub bvh: Option<Bvh>,
    /// Size of the scene's bounding box (its diagonal), m.
    pub scene_size_m: f64,
    /// 2×2 Gauss sample points per patch (area weights).
    pub samples2: Vec<Vec<(DVec3, f64)>>,
    /// 3×3 Gauss sample points per patch.
    pub samples3: Vec<Vec<(DVec3, f64)>>,
}

impl Geometry {
    /// Prepare a mesh. `extra_points` are points light travels from or to besides the
    /// patches (luminaire positions, grid points): a plane with one of them behind it
    /// can occlude.
    pub fn new(mesh: &Mesh, extra_points: &[DVec3]) -> Self {
        let polys: Vec<Vec<DVec3>> = mesh
            .patches
            .iter()
            .map(|p| {
                p.corners
                    .iter()
                    .map(|&c| mesh.vertices[c as usize])
                    .collect()
            })
            .collect();
        let normals: Vec<DVec3> = mesh.patches.iter().map(|p| p.normal).collect();
        let areas_m2 = mesh.patches.iter().map(|p| p.area_m2).collect();
        let centroids = mesh.patches.iter().map(|p| p.centroid).collect();
        let diameters_m = polys.iter().map(|p| diameter(p)).collect();
        let mut lo = DVec3::splat(f64::INFINITY);
        let mut hi = DVec3::splat(f64::NEG_INFINITY);
        for v in mesh.vertices.iter().chain(extra_points) {
            lo = lo.min(*v);
            hi = hi.max(*v);
        }
        let scene_size_m = if lo.x <= hi.x {
            (hi - lo).length()
        } else {
            0.0
        };
        let occluder = classify(mesh, &polys, &normals, extra_points, scene_size_m);
        let ids: Vec<u32> = (0..polys.len() as u32)
            .filter(|&i| occluder[i as usize])
            .collect();
        let bvh = (!ids.is_empty()).then(|| Bvh::from_patches(mesh, &ids));
        let samples2 = polys.iter().map(|p| sample_points(p, 2)).collect();
        let samples3 = polys.iter().map(|p| sample_points(p, 3)).collect();
        Geometry {
            samples2,
            samples3,
            polys,
            normals,
            areas_m2,
            centroids,
            diameters_m,
            occluder,
            objects: mesh.patches.iter().map(|p| p.object).collect(),
            enclosure: None,
            bvh,
            scene_size_m,
        }
    }

    /// Declare the scene enclosed by the box `[0, size]` except for `openings`. Ignored
    /// (no enclosure) when a patch reaches outside the box, as an OBJ sticking through a
    /// wall would: its outer part sees the sky, not the room.
    pub fn with_enclosure(mut self, size_m: DVec3, openings: Vec<Vec<DVec3>>) -> Self {
        let tol = 1e-9 * self.scene_size_m.max(1e-300);
        let inside = self.polys.iter().flatten().all(|v| {
            v.cmpge(DVec3::splat(-tol)).all() && v.cmple(size_m + DVec3::splat(tol)).all()
        });
        self.enclosure = inside.then_some(openings);
        self
    }

    /// Number of patches.
    pub fn len(&self) -> usize {
        self.polys.len()
    }

    /// No patches.
    pub fn is_empty(&self) -> bool {
        self.polys.is_empty()
    }

    /// Whether anything in the scene can block light at all.
    pub fn can_occlude(&self) -> bool {
        self.bvh.is_some()
    }

    /// Whether patch `j` lies wholly behind (or in) the plane of patch `i`: then `i`
    /// cannot see it.
    pub fn behind(&self, i: usize, j: usize) -> bool {
        let (c, n) = (self.centroids[i], self.normals[i]);
        let eps = 1e-12 * self.scene_size_m.max(1e-300);
        self.polys[j].iter().all(|v| n.dot(*v - c) <= eps)
    }

    /// The fraction of rays between the two patches that get through, and the number of
    /// rays cast (0 when nothing comes near the pair's connecting volume).
    pub fn visibility(&self, i: usize, j: usize) -> (f64, u64) {
        let Some(bvh) = &self.bvh else {
            return (1.0, 0);
        };
        let (ci, cj) = (self.centroids[i], self.centroids[j]);
        let r = 0.5 * self.diameters_m[i].max(self.diameters_m[j]);
        let skip = [i as u32, j as u32];
        if !bvh.near_segment(ci, cj, r, &skip) {
            return (1.0, 0);
        }
        let (a, b) = (&self.samples2[i], &self.samples2[j]);
        let n = a.len().max(b.len());
        let mut open = 0;
        for k in 0..n {
            // Pair the points crosswise so the rays fan over the pair's volume.
            let p = a[k % a.len()].0;
            let q = b[(k * 3 + 1) % b.len()].0;
            if !bvh.occluded(p, q, &skip) {
                open += 1;
            }
        }
        (open as f64 / n as f64, n as u64)
    }

    /// Patch `i` prepared for the form-factor kernels.
    pub fn patch_ref(&self, i: usize) -> PatchRef<'_> {
        PatchRef {
            poly: &self.polys[i],
            normal: self.normals[i],
            centroid: self.centroids[i],
            diameter: self.diameters_m[i],
            samples2: &self.samples2[i],
            samples3: &self.samples3[i],
        }
    }

    /// Whether the segment from `a` to `b` is blocked, ignoring the patches in `skip`.
    pub fn blocked(&self, a: DVec3, b: DVec3, skip: &[u32]) -> bool {
        self.bvh.as_ref().is_some_and(|t| t.occluded(a, b, skip))
    }
}

/// Which patches can occlude: those with some scene point strictly behind their plane.
fn classify(
    mesh: &Mesh,
    polys: &[Vec<DVec3>],
    normals: &[DVec3],
    extra: &[DVec3],
    size: f64,
) -> Vec<bool> {
    let eps = 1e-9 * size.max(1e-300);
    let q = |x: f64| (x / (1e-9 * size.max(1e-300))).round() as i64;
    // One test per distinct plane (a box room's walls are 6 planes whatever the mesh).
    let mut planes: BTreeMap<[i64; 4], bool> = BTreeMap::new();
    let mut out = Vec::with_capacity(polys.len());
    for (poly, n) in polys.iter().zip(normals) {
        let Some(p0) = poly.first() else {
            out.push(false);
            continue;
        };
        let d = n.dot(*p0);
        let key = [q(n.x * size), q(n.y * size), q(n.z * size), q(d)];
        let occ = *planes.entry(key).or_insert_with(|| {
            mesh.vertices
                .iter()
                .chain(extra)
                .any(|v| n.dot(*v) - d < -eps)
        });
        out.push(occ);
    }
    out
}
