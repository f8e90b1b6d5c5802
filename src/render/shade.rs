//! Shading: patch exitances to smooth per-pixel luminance and illuminance.
//!
//! Each patch carries one exitance (its centroid value). For a smooth picture every corner
//! gets the area-weighted mean of the patches that share that vertex, *on the same object and
//! facing the same way* (normals within 30 degrees): the floor does not bleed into the wall
//! at the skirting, nor a table top into its edge. The pixel then interpolates its triangle's
//! corner values (Gouraud), with perspective-correct weights from [`super::raster`].
//! Luminance of a diffuse surface is exitance / pi (cd/m^2 from lm/m^2).

use std::f64::consts::PI;

use super::raster::{NO_PATCH, Visibility};
use crate::mesh::Mesh;
use crate::radiosity::result::luminous;

/// Two patches share a smoothed vertex when their normals are within this (cos 30 deg).
const SMOOTH_COS: f64 = 0.866;

/// Per patch and corner, the gathered value (same order as `Patch::corners`).
#[derive(Debug, Clone)]
pub struct CornerValues {
    /// `values[patch][corner]`.
    pub values: Vec<Vec<[f64; 3]>>,
}

/// For every vertex, the patches that use it, in patch order.
#[derive(Debug, Clone)]
pub struct Adjacency {
    by_vertex: Vec<Vec<u32>>,
}

impl Adjacency {
    /// Build the vertex -> patches lists of `mesh`.
    pub fn new(mesh: &Mesh) -> Self {
        let mut by_vertex = vec![Vec::new(); mesh.vertices.len()];
        for (pi, p) in mesh.patches.iter().enumerate() {
            for &c in &p.corners {
                if let Some(list) = by_vertex.get_mut(c as usize) {
                    list.push(pi as u32);
                }
            }
        }
        Adjacency { by_vertex }
    }

    /// Gather per-patch values to the corners (area-weighted, same object and orientation).
    /// `per_patch.len()` must equal the number of patches.
    pub fn gather(&self, mesh: &Mesh, per_patch: &[[f64; 3]]) -> CornerValues {
        let values = mesh
            .patches
            .iter()
            .enumerate()
            .map(|(pi, p)| {
                p.corners
                    .iter()
                    .map(|&c| {
                        let mut sum = [0.0; 3];
                        let mut area = 0.0;
                        for &q in &self.by_vertex[c as usize] {
                            let pq = &mesh.patches[q as usize];
                            if pq.object != p.object || pq.normal.dot(p.normal) < SMOOTH_COS {
                                continue;
                            }
                            let v = per_patch[q as usize];
                            for k in 0..3 {
                                sum[k] += pq.area_m2 * v[k];
                            }
                            area += pq.area_m2;
                        }
                        if area > 0.0 {
                            sum.map(|s| s / area)
                        } else {
                            per_patch[pi]
                        }
                    })
                    .collect()
            })
            .collect();
        CornerValues { values }
    }
}

/// A shaded image in physical units. Row-major, top row first.
#[derive(Debug, Clone)]
pub struct Frame {
    /// Pixels.
    pub width: u32,
    /// Pixels.
    pub height: u32,
    /// Linear luminance per channel, cd/m^2 (0 where nothing is seen or from behind).
    pub luminance_cd_m2: Vec<[f64; 3]>,
    /// Illuminance on the visible surface, lux (0 where nothing is seen).
    pub illuminance_lux: Vec<f64>,
}

impl Frame {
    /// Photometric luminance (Rec. 709 weighted) of pixel `i`, cd/m^2.
    pub fn luminance(&self, i: usize) -> f64 {
        luminous(&self.luminance_cd_m2[i])
    }
}

/// Shade a visibility buffer: exitance per patch (lm/m^2 per channel) and illuminance per
/// patch (lux) become per-pixel luminance and illuminance.
pub fn shade(
    mesh: &Mesh,
    adjacency: &Adjacency,
    vis: &Visibility,
    exitance: &[[f64; 3]],
    illuminance: &[f64],
) -> Frame {
    let m = adjacency.gather(mesh, exitance);
    let e3: Vec<[f64; 3]> = illuminance.iter().map(|&e| [e, e, e]).collect();
    let e = adjacency.gather(mesh, &e3);
    let n = vis.len();
    let mut lum = vec![[0.0; 3]; n];
    let mut ill = vec![0.0; n];
    for i in 0..n {
        let p = vis.patch[i];
        if p == NO_PATCH {
            continue;
        }
        let (c, w) = (vis.corners[i], vis.weights[i]);
        let mv = &m.values[p as usize];
        let ev = &e.values[p as usize];
        let mut ex = [0.0; 3];
        for k in 0..3 {
            for ch in 0..3 {
                ex[ch] += w[k] * mv[c[k] as usize][ch];
            }
        }
        // A surface seen from behind shows its unlit back: black.
        if vis.front[i] {
            lum[i] = ex.map(|x| (x / PI).max(0.0));
            ill[i] = (0..3)
                .map(|k| w[k] * ev[c[k] as usize][0])
                .sum::<f64>()
                .max(0.0);
        }
    }
    Frame {
        width: vis.width,
        height: vis.height,
        luminance_cd_m2: lum,
        illuminance_lux: ill,
    }
}
