//! Visibility by rasterisation with a z-buffer: for every pixel, which patch is seen and
//! where on it (perspective-correct barycentric weights of three of its corners).
//!
//! Visibility depends only on the mesh and the camera, never on the radiosities, so it is
//! computed once per view and reused at every checkpoint of the histogram gate, where only
//! the cheap shading pass runs again. The pass is sequential in patch order with a strict
//! depth test, so ties (coplanar patches, shared edges) go to the lower patch index and the
//! result is the same on every run and thread count. Pixels are sampled at their centres;
//! edges are inclusive, so shared edges leave no cracks.

use glam::DVec3;

use super::camera::View;
use crate::mesh::Mesh;

/// Marks a pixel that sees no surface.
pub const NO_PATCH: u32 = u32::MAX;

/// Closest camera-space depth drawn, m: geometry nearer than this is clipped away.
const NEAR_M: f64 = 1e-4;

/// What each pixel sees. Row-major, top row first.
#[derive(Debug, Clone)]
pub struct Visibility {
    /// Pixels.
    pub width: u32,
    /// Pixels.
    pub height: u32,
    /// The visible patch, or [`NO_PATCH`].
    pub patch: Vec<u32>,
    /// Which corners of the patch (positions in `Patch::corners`) the weights refer to.
    pub corners: Vec<[u8; 3]>,
    /// Perspective-correct barycentric weights of those corners (sum 1).
    pub weights: Vec<[f64; 3]>,
    /// The visible world point, m (zero where nothing is seen).
    pub point: Vec<DVec3>,
    /// Whether the patch is seen from its front (lit) side.
    pub front: Vec<bool>,
}

impl Visibility {
    /// Number of pixels.
    pub fn len(&self) -> usize {
        self.patch.len()
    }
    /// Whether the image has no pixels (never, for a checked camera).
    pub fn is_empty(&self) -> bool {
        self.patch.is_empty()
    }
}

/// A clip-space vertex: camera-space position and barycentric weights of the source triangle.
#[derive(Clone, Copy)]
struct ClipVertex {
    cam: DVec3,
    bary: DVec3,
}

/// Rasterise every patch of `mesh` seen through `view`.
pub fn rasterise(mesh: &Mesh, view: &View) -> Visibility {
    let n = view.width as usize * view.height as usize;
    let mut vis = Visibility {
        width: view.width,
        height: view.height,
        patch: vec![NO_PATCH; n],
        corners: vec![[0; 3]; n],
        weights: vec![[0.0; 3]; n],
        point: vec![DVec3::ZERO; n],
        front: vec![false; n],
    };
    // Inverse depth per pixel: larger is nearer; 0 is "nothing yet".
    let mut inv_depth = vec![0.0f64; n];
    for (pi, patch) in mesh.patches.iter().enumerate() {
        let k = patch.corners.len();
        if k < 3 {
            continue;
        }
        let front = patch.normal.dot(view.eye - patch.centroid) > 0.0;
        // Fan triangulation: (0, i, i+1).
        for i in 1..k - 1 {
            let tri = [0u8, i as u8, (i + 1) as u8];
            let world = tri.map(|c| mesh.vertices[patch.corners[c as usize] as usize]);
            draw_triangle(view, &world, |px, inv_z, bary| {
                if inv_z > inv_depth[px] {
                    inv_depth[px] = inv_z;
                    vis.patch[px] = pi as u32;
                    vis.corners[px] = tri;
                    vis.weights[px] = bary;
                    vis.point[px] = world[0] * bary[0] + world[1] * bary[1] + world[2] * bary[2];
                    vis.front[px] = front;
                }
            });
        }
    }
    vis
}

/// Clip a triangle to the near plane, project it and call `plot(pixel, 1/depth, weights)`
/// for every pixel centre it covers.
fn draw_triangle(view: &View, world: &[DVec3; 3], mut plot: impl FnMut(usize, f64, [f64; 3])) {
    let src = [
        ClipVertex {
            cam: view.to_camera(world[0]),
            bary: DVec3::X,
        },
        ClipVertex {
            cam: view.to_camera(world[1]),
            bary: DVec3::Y,
        },
        ClipVertex {
            cam: view.to_camera(world[2]),
            bary: DVec3::Z,
        },
    ];
    if src.iter().all(|v| v.cam.z <= NEAR_M) {
        return;
    }
    // Sutherland-Hodgman against z >= NEAR_M: at most 4 vertices out.
    let mut poly: Vec<ClipVertex> = Vec::with_capacity(4);
    for i in 0..3 {
        let a = src[i];
        let b = src[(i + 1) % 3];
        let a_in = a.cam.z >= NEAR_M;
        let b_in = b.cam.z >= NEAR_M;
        if a_in {
            poly.push(a);
        }
        if a_in != b_in {
            let t = (NEAR_M - a.cam.z) / (b.cam.z - a.cam.z);
            poly.push(ClipVertex {
                cam: a.cam + (b.cam - a.cam) * t,
                bary: a.bary + (b.bary - a.bary) * t,
            });
        }
    }
    for i in 1..poly.len().saturating_sub(1) {
        fill(view, [poly[0], poly[i], poly[i + 1]], &mut plot);
    }
}

/// Scan-convert one clipped triangle with edge functions and perspective-correct weights.
fn fill(view: &View, v: [ClipVertex; 3], plot: &mut impl FnMut(usize, f64, [f64; 3])) {
    let s = v.map(|c| view.to_pixel(c.cam));
    let area = edge(s[0], s[1], s[2]);
    if area.abs() < 1e-12 || !area.is_finite() {
        return;
    }
    let w = f64::from(view.width);
    let h = f64::from(view.height);
    let min_x = s.iter().map(|p| p.0).fold(f64::INFINITY, f64::min);
    let max_x = s.iter().map(|p| p.0).fold(f64::NEG_INFINITY, f64::max);
    let min_y = s.iter().map(|p| p.1).fold(f64::INFINITY, f64::min);
    let max_y = s.iter().map(|p| p.1).fold(f64::NEG_INFINITY, f64::max);
    if max_x < 0.0 || max_y < 0.0 || min_x > w || min_y > h {
        return;
    }
    // Pixel centres i + 0.5 inside [min, max].
    let x0 = (min_x - 0.5).ceil().max(0.0) as usize;
    let x1 = ((max_x - 0.5).floor().min(w - 1.0)) as isize;
    let y0 = (min_y - 0.5).ceil().max(0.0) as usize;
    let y1 = ((max_y - 0.5).floor().min(h - 1.0)) as isize;
    if x1 < x0 as isize || y1 < y0 as isize {
        return;
    }
    let inv_z = v.map(|c| 1.0 / c.cam.z);
    for y in y0..=y1 as usize {
        let py = y as f64 + 0.5;
        for x in x0..=x1 as usize {
            let p = (x as f64 + 0.5, py);
            let l0 = edge(s[1], s[2], p) / area;
            let l1 = edge(s[2], s[0], p) / area;
            let l2 = edge(s[0], s[1], p) / area;
            if l0 < 0.0 || l1 < 0.0 || l2 < 0.0 {
                continue;
            }
            // Screen-space weights -> perspective-correct ones.
            let q = [l0 * inv_z[0], l1 * inv_z[1], l2 * inv_z[2]];
            let iz = q[0] + q[1] + q[2];
            if iz <= 0.0 {
                continue;
            }
            let b = (v[0].bary * q[0] + v[1].bary * q[1] + v[2].bary * q[2]) / iz;
            plot(y * view.width as usize + x, iz, [b.x, b.y, b.z]);
        }
    }
}

/// Twice the signed area of (a, b, c) in pixel coordinates.
fn edge(a: (f64, f64), b: (f64, f64), c: (f64, f64)) -> f64 {
    (b.0 - a.0) * (c.1 - a.1) - (b.1 - a.1) * (c.0 - a.0)
}
