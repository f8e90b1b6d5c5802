//! Cutting one planar surface into patches with shared vertices, and the geometry of
//! polygons (area, normal, centroid, planarity, triangulation).

use glam::DVec3;

use super::build::MeshError;
use super::{Mesh, Patch};

/// Area (m^2) and unit normal of a planar polygon, from the fan of triangles at its first
/// corner (coordinates taken relative to that corner, so large offsets lose no digits).
/// A degenerate polygon gives area 0 and a zero normal.
pub fn area_normal(p: &[DVec3]) -> (f64, DVec3) {
    let mut s = DVec3::ZERO;
    for i in 1..p.len().saturating_sub(1) {
        s += (p[i] - p[0]).cross(p[i + 1] - p[0]);
    }
    let len = s.length();
    if len > 0.0 && len.is_finite() {
        (len / 2.0, s / len)
    } else {
        (0.0, DVec3::ZERO)
    }
}

/// Area-weighted centroid of a planar polygon (the vertex mean if degenerate).
pub fn centroid(p: &[DVec3]) -> DVec3 {
    let mut c = DVec3::ZERO;
    let mut w = 0.0;
    for i in 1..p.len().saturating_sub(1) {
        let a = (p[i] - p[0]).cross(p[i + 1] - p[0]).length();
        c += a * (p[0] + p[i] + p[i + 1]) / 3.0;
        w += a;
    }
    if w > 0.0 {
        c / w
    } else {
        p.iter().copied().sum::<DVec3>() / p.len() as f64
    }
}

/// `ceil(x)` that does not round 4.000000000000001 up to 5 (so a 4 m wall at 0.25 m patches
/// gets 16 cells at any scale), and is at least 1.
pub fn cells(x: f64) -> usize {
    let n = (x * (1.0 - 1e-12)).ceil();
    if n.is_finite() && n >= 1.0 {
        n as usize
    } else {
        1
    }
}

/// Point `i` of `n` steps from `a` to `b`, computed from whichever end sorts first by its
/// bits, so the two polygons sharing an edge get bit-identical points on it (and the ends
/// come out exactly `a` and `b`).
pub fn edge_point(a: DVec3, b: DVec3, i: usize, n: usize) -> DVec3 {
    if i == 0 {
        return a;
    }
    if i == n {
        return b;
    }
    let key = |v: DVec3| [v.x.to_bits(), v.y.to_bits(), v.z.to_bits()];
    if key(a) <= key(b) {
        a + (b - a) * (i as f64 / n as f64)
    } else {
        b + (a - b) * ((n - i) as f64 / n as f64)
    }
}

/// Where patches go, and the rules for cutting them.
pub struct Cutter<'a> {
    pub mesh: &'a mut Mesh,
    pub patch_size_m: f64,
    pub max_aspect: f64,
    pub max_patches: usize,
}

impl Cutter<'_> {
    fn check_budget(&self, more: usize) -> Result<(), MeshError> {
        if self.mesh.patches.len().saturating_add(more) > self.max_patches {
            return Err(MeshError {
                message: format!(
                    "the mesh would exceed {} patches at patch_size {} m; raise [mesh] patch_size or max_patches",
                    self.max_patches, self.patch_size_m
                ),
            });
        }
        Ok(())
    }

    /// A planar convex quad `c` (counter-clockwise seen from the front, normal `n`) as an
    /// `nu x nv` grid of quads on its bilinear parametrisation. Cell counts keep every edge
    /// within the patch size and each cell's side ratio within `max_aspect`.
    pub fn quad(
        &mut self,
        c: [DVec3; 4],
        n: DVec3,
        refl: [f64; 3],
        obj: u32,
    ) -> Result<usize, MeshError> {
        let a = (c[1] - c[0]).length().max((c[2] - c[3]).length());
        let b = (c[3] - c[0]).length().max((c[2] - c[1]).length());
        let mut nu = cells(a / self.patch_size_m);
        let mut nv = cells(b / self.patch_size_m);
        let (cu, cv) = (a / nu as f64, b / nv as f64);
        if cu > self.max_aspect * cv {
            nu = cells(a / (self.max_aspect * cv));
        } else if cv > self.max_aspect * cu {
            nv = cells(b / (self.max_aspect * cu));
        }
        self.check_budget(nu.saturating_mul(nv))?;
        let base = self.mesh.vertices.len() as u32;
        for j in 0..=nv {
            let t = j as f64 / nv as f64;
            for i in 0..=nu {
                let s = i as f64 / nu as f64;
                let p = if j == 0 {
                    edge_point(c[0], c[1], i, nu)
                } else if j == nv {
                    edge_point(c[3], c[2], i, nu)
                } else if i == 0 {
                    edge_point(c[0], c[3], j, nv)
                } else if i == nu {
                    edge_point(c[1], c[2], j, nv)
                } else {
                    c[0] * ((1.0 - s) * (1.0 - t))
                        + c[1] * (s * (1.0 - t))
                        + c[2] * (s * t)
                        + c[3] * ((1.0 - s) * t)
                };
                self.mesh.vertices.push(p);
            }
        }
        let idx = |i: usize, j: usize| base + (j * (nu + 1) + i) as u32;
        for j in 0..nv {
            for i in 0..nu {
                let corners = vec![idx(i, j), idx(i + 1, j), idx(i + 1, j + 1), idx(i, j + 1)];
                self.push(corners, n, refl, obj);
            }
        }
        Ok(nu * nv)
    }

    /// A grid of rectangles of one plane: lines `la` x `lb` (local coordinates, sorted),
    /// cells (i, j) meshed where `exposed(i, j)`, `world(ua, ub)` the world point of local
    /// coordinates. Each interval between lines is cut so that no edge exceeds the patch
    /// size and, over the meshed cells, no side ratio exceeds `max_aspect`; vertices are
    /// shared across the whole grid. Corners go `(a, b)`, `(a+, b)`, `(a+, b+)`, `(a, b+)`,
    /// reversed when `flip`. Returns the patch count.
    #[allow(clippy::too_many_arguments)]
    pub fn grid(
        &mut self,
        la: &[f64],
        lb: &[f64],
        exposed: &dyn Fn(usize, usize) -> bool,
        world: &dyn Fn(f64, f64) -> DVec3,
        flip: bool,
        n: DVec3,
        refl: [f64; 3],
        obj: u32,
    ) -> Result<usize, MeshError> {
        let (na, nb) = (la.len() - 1, lb.len() - 1);
        // World lengths of the intervals (the placement is a rotation and a scale per axis,
        // so any row or column gives the same).
        let len_a: Vec<f64> = (0..na)
            .map(|i| (world(la[i + 1], lb[0]) - world(la[i], lb[0])).length())
            .collect();
        let len_b: Vec<f64> = (0..nb)
            .map(|j| (world(la[0], lb[j + 1]) - world(la[0], lb[j])).length())
            .collect();
        let used_a: Vec<bool> = (0..na).map(|i| (0..nb).any(|j| exposed(i, j))).collect();
        let used_b: Vec<bool> = (0..nb).map(|j| (0..na).any(|i| exposed(i, j))).collect();
        let mut ca: Vec<usize> = len_a.iter().map(|l| cells(l / self.patch_size_m)).collect();
        let mut cb: Vec<usize> = len_b.iter().map(|l| cells(l / self.patch_size_m)).collect();
        // A thin row forces its columns finer and the other way round; a few rounds settle
        // it (the thinnest interval is never cut further).
        for _ in 0..8 {
            let min_of = |len: &[f64], c: &[usize], used: &[bool]| {
                (0..len.len())
                    .filter(|&i| used[i])
                    .map(|i| len[i] / c[i] as f64)
                    .fold(f64::INFINITY, f64::min)
            };
            let (da, db) = (min_of(&len_a, &ca, &used_a), min_of(&len_b, &cb, &used_b));
            let mut changed = false;
            for (l, c) in len_a.iter().zip(&mut ca) {
                if l / *c as f64 > self.max_aspect * db {
                    *c = cells(l / (self.max_aspect * db));
                    changed = true;
                }
            }
            for (l, c) in len_b.iter().zip(&mut cb) {
                if l / *c as f64 > self.max_aspect * da {
                    *c = cells(l / (self.max_aspect * da));
                    changed = true;
                }
            }
            if !changed {
                break;
            }
        }
        // Fine lines: (coordinate, coarse interval).
        let fine = |l: &[f64], c: &[usize]| -> Vec<(f64, usize)> {
            let mut out = Vec::new();
            for (i, &k) in c.iter().enumerate() {
                for t in 0..k {
                    out.push((l[i] + (l[i + 1] - l[i]) * (t as f64 / k as f64), i));
                }
            }
            out.push((l[l.len() - 1], c.len()));
            out
        };
        let (fa, fb) = (fine(la, &ca), fine(lb, &cb));
        let count: usize = (0..nb)
            .flat_map(|j| (0..na).map(move |i| (i, j)))
            .filter(|&(i, j)| exposed(i, j))
            .map(|(i, j)| ca[i] * cb[j])
            .sum();
        self.check_budget(count)?;
        let w = fa.len();
        let mut index = vec![u32::MAX; w * fb.len()];
        let mut vertex = |mesh: &mut Mesh, i: usize, j: usize| -> u32 {
            let slot = &mut index[j * w + i];
            if *slot == u32::MAX {
                mesh.vertices.push(world(fa[i].0, fb[j].0));
                *slot = mesh.vertices.len() as u32 - 1;
            }
            *slot
        };
        for (j, &(_, cj)) in fb[..fb.len() - 1].iter().enumerate() {
            for (i, &(_, ci)) in fa[..w - 1].iter().enumerate() {
                if !exposed(ci, cj) {
                    continue;
                }
                let mut corners = vec![
                    vertex(self.mesh, i, j),
                    vertex(self.mesh, i + 1, j),
                    vertex(self.mesh, i + 1, j + 1),
                    vertex(self.mesh, i, j + 1),
                ];
                if flip {
                    corners.swap(1, 3);
                }
                self.push(corners, n, refl, obj);
            }
        }
        Ok(count)
    }

    /// A triangle (counter-clockwise seen from the front, normal `n`) as an `N x N` grid of
    /// similar triangles, N the smallest count that brings the longest edge within the patch
    /// size, or `min_rows` if larger (the triangles of one polygon share one N, so the points
    /// on their common edges coincide).
    pub fn triangle(
        &mut self,
        t: [DVec3; 3],
        n: DVec3,
        refl: [f64; 3],
        obj: u32,
        min_rows: usize,
    ) -> Result<usize, MeshError> {
        let k = self.rows(&t).max(min_rows);
        self.check_budget(k.saturating_mul(k))?;
        let base = self.mesh.vertices.len() as u32;
        // Vertex (i, j) = ((k - i - j) a + i b + j c) / k, rows j = 0..=k of k + 1 - j points.
        let mut row_start = Vec::with_capacity(k + 1);
        for j in 0..=k {
            row_start.push(self.mesh.vertices.len() as u32 - base);
            for i in 0..=(k - j) {
                let p = if j == 0 {
                    edge_point(t[0], t[1], i, k)
                } else if i == 0 {
                    edge_point(t[0], t[2], j, k)
                } else if i + j == k {
                    edge_point(t[1], t[2], j, k)
                } else {
                    let w0 = (k - i - j) as f64 / k as f64;
                    let w1 = i as f64 / k as f64;
                    let w2 = j as f64 / k as f64;
                    t[0] * w0 + t[1] * w1 + t[2] * w2
                };
                self.mesh.vertices.push(p);
            }
        }
        let idx = |i: usize, j: usize| base + row_start[j] + i as u32;
        for j in 0..k {
            for i in 0..(k - j) {
                self.push(vec![idx(i, j), idx(i + 1, j), idx(i, j + 1)], n, refl, obj);
                if i + j + 1 < k {
                    self.push(
                        vec![idx(i + 1, j), idx(i + 1, j + 1), idx(i, j + 1)],
                        n,
                        refl,
                        obj,
                    );
                }
            }
        }
        Ok(k * k)
    }

    /// Rows a triangle needs so that no edge exceeds the patch size.
    pub fn rows(&self, t: &[DVec3; 3]) -> usize {
        let longest = (t[1] - t[0])
            .length()
            .max((t[2] - t[1]).length())
            .max((t[0] - t[2]).length());
        cells(longest / self.patch_size_m)
    }

    /// Append a patch, area and centroid from its corners; the normal is the surface's.
    pub fn push(&mut self, corners: Vec<u32>, n: DVec3, refl: [f64; 3], obj: u32) {
        let pts: Vec<DVec3> = corners
            .iter()
            .map(|&c| self.mesh.vertices[c as usize])
            .collect();
        let (area, _) = area_normal(&pts);
        self.mesh.patches.push(Patch {
            corners,
            normal: n,
            area_m2: area,
            centroid: centroid(&pts),
            reflectance: refl,
            object: obj,
        });
    }
}

/// The largest distance of a corner from the polygon's plane, relative to its size.
pub fn non_planarity(p: &[DVec3], n: DVec3) -> f64 {
    let c = p.iter().copied().sum::<DVec3>() / p.len() as f64;
    let size = p.iter().map(|q| (*q - p[0]).length()).fold(0.0, f64::max);
    if size == 0.0 {
        return 0.0;
    }
    p.iter().map(|q| (*q - c).dot(n).abs()).fold(0.0, f64::max) / size
}

/// Whether a planar polygon is strictly convex, seen along `n`.
pub fn is_convex(p: &[DVec3], n: DVec3) -> bool {
    let k = p.len();
    (0..k).all(|i| {
        let a = p[i];
        let b = p[(i + 1) % k];
        let c = p[(i + 2) % k];
        (b - a).cross(c - b).dot(n) > 0.0
    })
}

/// Ear-clipping triangulation of a simple polygon projected on the plane of normal `n`.
/// Returns corner-index triples, counter-clockwise about `n`. Falls back to a fan for what
/// is left if no ear can be found (self-intersecting input).
pub fn ear_clip(p: &[DVec3], n: DVec3) -> Vec<[usize; 3]> {
    let t = n.any_orthonormal_vector();
    let b = n.cross(t);
    let q: Vec<(f64, f64)> = p.iter().map(|v| (v.dot(t), v.dot(b))).collect();
    let cross = |a: usize, m: usize, c: usize| {
        (q[m].0 - q[a].0) * (q[c].1 - q[a].1) - (q[m].1 - q[a].1) * (q[c].0 - q[a].0)
    };
    let inside = |x: usize, a: usize, m: usize, c: usize| {
        cross(a, m, x) >= 0.0 && cross(m, c, x) >= 0.0 && cross(c, a, x) >= 0.0
    };
    let mut idx: Vec<usize> = (0..p.len()).collect();
    let mut out = Vec::new();
    while idx.len() > 3 {
        let k = idx.len();
        let mut found = None;
        for i in 0..k {
            let (a, m, c) = (idx[(i + k - 1) % k], idx[i], idx[(i + 1) % k]);
            if cross(a, m, c) <= 0.0 {
                continue;
            }
            if idx.iter().any(|&x| {
                x != a
                    && x != m
                    && x != c
                    && q[x] != q[a]
                    && q[x] != q[m]
                    && q[x] != q[c]
                    && inside(x, a, m, c)
            }) {
                continue;
            }
            found = Some(i);
            break;
        }
        match found {
            Some(i) => {
                out.push([idx[(i + k - 1) % k], idx[i], idx[(i + 1) % k]]);
                idx.remove(i);
            }
            None => break,
        }
    }
    for i in 1..idx.len().saturating_sub(1) {
        out.push([idx[0], idx[i], idx[i + 1]]);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ear_clip_covers_a_star_exactly() {
        // A 10-pointed star (concave), tilted out of the xy plane.
        let r = crate::scene::rotation_from_deg(DVec3::new(20.0, -35.0, 10.0));
        let p: Vec<DVec3> = (0..20)
            .map(|i| {
                let a = i as f64 * std::f64::consts::PI / 10.0;
                let rad = if i % 2 == 0 { 1.0 } else { 0.4 };
                r * DVec3::new(rad * a.cos(), rad * a.sin(), 0.0)
            })
            .collect();
        let (area, n) = area_normal(&p);
        let tris = ear_clip(&p, n);
        assert_eq!(tris.len(), 18);
        let mut sum = 0.0;
        for t in tris {
            let (a, tn) = area_normal(&[p[t[0]], p[t[1]], p[t[2]]]);
            assert!(tn.dot(n) > 1.0 - 1e-12, "a triangle is flipped");
            sum += a;
        }
        assert!((sum - area).abs() < 1e-13 * area, "{sum} vs {area}");
    }

    #[test]
    fn edge_points_agree_from_both_ends() {
        let a = DVec3::new(0.1, -3.7, 2.2);
        let b = DVec3::new(5.3, 0.9, -1.4);
        for n in 1..12 {
            for i in 0..=n {
                assert_eq!(edge_point(a, b, i, n), edge_point(b, a, n - i, n));
            }
        }
        assert_eq!(edge_point(a, b, 0, 7), a);
        assert_eq!(edge_point(a, b, 7, 7), b);
    }

    #[test]
    fn cell_counts_ignore_rounding_noise() {
        assert_eq!(cells(4.0 / 0.25), 16);
        assert_eq!(cells(0.8 / 0.2), 4);
        assert_eq!(cells(4000.0 / 250.0), 16);
        assert_eq!(cells(16.000001), 17);
        assert_eq!(cells(0.0), 1);
        assert_eq!(cells(f64::NAN), 1);
    }
}
