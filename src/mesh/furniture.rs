//! Built-in furniture as axis-aligned boxes in the object's local frame, and the parts of
//! those boxes' faces that nobody can see.
//!
//! A face in contact with another box of the same piece (the table top's underside on the
//! legs, the seat's top under the backrest) is covered there: that area neither receives nor
//! emits light, and meshing it would let the solver pass light through the legs. So the
//! faces are not meshed box by box: [`face_grids`] gathers the faces of a piece that lie in
//! one plane facing one way (the seat's side and the legs' outer sides of a chair are one
//! flat surface) and cuts that plane into a grid of rectangles whose lines are the faces'
//! and the other boxes' edges; a rectangle is meshed when it lies on a face and no box is
//! in front of it. A face with holes thus becomes several rectangles of one grid, and its
//! vertices stay shared across the cuts (no T-vertices where a cut meets the patch grid).

use glam::DVec3;

use crate::scene::{Chair, Table};

/// An axis-aligned box, local frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Block {
    pub min: DVec3,
    pub max: DVec3,
}

/// One face of a block: corners counter-clockwise seen from outside.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Face {
    pub corners: [DVec3; 4],
    /// Outward axis: 0, 1, 2 for x, y, z.
    pub axis: usize,
    /// +1 for the face at `max`, -1 for the face at `min`.
    pub side: i8,
}

/// The six faces of a box, outward, in the order -x, +x, -y, +y, -z, +z.
pub fn box_faces(min: DVec3, max: DVec3) -> [Face; 6] {
    let mut out = [Face {
        corners: [DVec3::ZERO; 4],
        axis: 0,
        side: 1,
    }; 6];
    for k in 0..3 {
        let (a, b) = ((k + 1) % 3, (k + 2) % 3);
        for (s, side) in [(0usize, -1i8), (1, 1)] {
            let at = |ua: f64, ub: f64| {
                let mut p = DVec3::ZERO;
                p[k] = if side > 0 { max[k] } else { min[k] };
                p[a] = ua;
                p[b] = ub;
                p
            };
            let (a0, a1, b0, b1) = (min[a], max[a], min[b], max[b]);
            let corners = if side > 0 {
                [at(a0, b0), at(a1, b0), at(a1, b1), at(a0, b1)]
            } else {
                [at(a0, b0), at(a0, b1), at(a1, b1), at(a1, b0)]
            };
            out[2 * k + s] = Face {
                corners,
                axis: k,
                side,
            };
        }
    }
    out
}

/// The blocks of a table: the top, then the legs (-x-y, +x-y, +x+y, -x+y).
pub fn table_blocks(t: &Table) -> Vec<Block> {
    let (w, d) = (t.top_size_m[0] / 2.0, t.top_size_m[1] / 2.0);
    let under = t.height_m - t.top_thickness_m;
    let mut out = vec![Block {
        min: DVec3::new(-w, -d, under),
        max: DVec3::new(w, d, t.height_m),
    }];
    legs(
        &mut out,
        w - t.leg_inset_m,
        d - t.leg_inset_m,
        t.leg_size_m,
        under,
    );
    out
}

/// The blocks of a chair: the seat, the legs, the backrest (on the seat's +y edge).
pub fn chair_blocks(c: &Chair) -> Vec<Block> {
    let (w, d) = (c.seat_size_m[0] / 2.0, c.seat_size_m[1] / 2.0);
    let under = c.seat_height_m - c.seat_thickness_m;
    let mut out = vec![Block {
        min: DVec3::new(-w, -d, under),
        max: DVec3::new(w, d, c.seat_height_m),
    }];
    legs(&mut out, w, d, c.leg_size_m, under);
    out.push(Block {
        min: DVec3::new(-w, d - c.back_thickness_m, c.seat_height_m),
        max: DVec3::new(w, d, c.back_height_m),
    });
    out
}

/// Four square legs of side `s` from the floor to `top`, outer faces at x = ±ox, y = ±oy.
fn legs(out: &mut Vec<Block>, ox: f64, oy: f64, s: f64, top: f64) {
    for (sx, sy) in [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)] {
        let x = if sx < 0.0 {
            (-ox, -ox + s)
        } else {
            (ox - s, ox)
        };
        let y = if sy < 0.0 {
            (-oy, -oy + s)
        } else {
            (oy - s, oy)
        };
        out.push(Block {
            min: DVec3::new(x.0, y.0, 0.0),
            max: DVec3::new(x.1, y.1, top),
        });
    }
}

/// The exposed part of the box faces of one piece lying in one plane and facing one way:
/// a grid of rectangles (see the module documentation).
#[derive(Debug, Clone, PartialEq)]
pub struct FaceGrid {
    /// The plane's normal axis: 0, 1, 2 for x, y, z.
    pub axis: usize,
    /// +1: the faces look along +axis; -1: along -axis.
    pub side: i8,
    /// The plane's coordinate on `axis`, local frame, m.
    pub value: f64,
    /// Sorted grid lines along the in-plane axes `a = (axis + 1) % 3`...
    pub a: Vec<f64>,
    /// ...and `b = (axis + 2) % 3`, m.
    pub b: Vec<f64>,
    /// Whether cell (i, j) (between lines i, i + 1 of `a` and j, j + 1 of `b`) is meshed,
    /// at `j * (a.len() - 1) + i`.
    pub exposed: Vec<bool>,
    /// The box faces in this plane, as `[a0, a1, b0, b1]`.
    pub faces: Vec<[f64; 4]>,
    /// Of them, entirely covered by other boxes.
    pub hidden: usize,
    /// Of them, partly covered.
    pub partly_hidden: usize,
}

impl FaceGrid {
    /// The local point at `(ua, ub)` in the plane.
    pub fn point(&self, ua: f64, ub: f64) -> DVec3 {
        let mut p = DVec3::ZERO;
        p[self.axis] = self.value;
        p[(self.axis + 1) % 3] = ua;
        p[(self.axis + 2) % 3] = ub;
        p
    }

    /// Whether cell (i, j) is meshed.
    pub fn is_exposed(&self, i: usize, j: usize) -> bool {
        self.exposed[j * (self.a.len() - 1) + i]
    }

    /// The corners of a rectangle `[a0, a1] x [b0, b1]` of the plane, counter-clockwise
    /// seen from the side the faces look to (the order [`box_faces`] uses).
    pub fn rect(&self, a0: f64, a1: f64, b0: f64, b1: f64) -> [DVec3; 4] {
        let at = |ua, ub| self.point(ua, ub);
        if self.side > 0 {
            [at(a0, b0), at(a1, b0), at(a1, b1), at(a0, b1)]
        } else {
            [at(a0, b0), at(a0, b1), at(a1, b1), at(a1, b0)]
        }
    }
}

/// Tolerance for coordinates of these blocks: 1e-9 of the largest.
fn tolerance(blocks: &[Block]) -> f64 {
    let scale = blocks
        .iter()
        .map(|b| b.min.abs().max(b.max.abs()).max_element())
        .fold(0.0, f64::max);
    1e-9 * scale.max(1e-300)
}

/// Sorted, with values within `eps` of the previous kept one merged into it.
fn lines(mut v: Vec<f64>, eps: f64) -> Vec<f64> {
    v.sort_by(f64::total_cmp);
    let mut out: Vec<f64> = Vec::with_capacity(v.len());
    for x in v {
        if out.last().is_none_or(|&l| x - l > eps) {
            out.push(x);
        }
    }
    out
}

/// The planes of a piece's box faces, each as a grid of exposed rectangles, in the order
/// (axis, side, coordinate). Planes whose faces are all covered are included (with no
/// exposed cell), so their faces can be counted.
pub fn face_grids(blocks: &[Block]) -> Vec<FaceGrid> {
    let eps = tolerance(blocks);
    // (axis, side, value, block).
    let mut faces: Vec<(usize, i8, f64, usize)> = Vec::new();
    for (i, b) in blocks.iter().enumerate() {
        for k in 0..3 {
            faces.push((k, -1, b.min[k], i));
            faces.push((k, 1, b.max[k], i));
        }
    }
    faces.sort_by(|x, y| (x.0, x.1).cmp(&(y.0, y.1)).then(x.2.total_cmp(&y.2)));
    let mut out = Vec::new();
    let mut start = 0;
    while start < faces.len() {
        let (k, side, value, _) = faces[start];
        let mut end = start + 1;
        while end < faces.len()
            && (faces[end].0, faces[end].1) == (k, side)
            && faces[end].2 - value <= eps
        {
            end += 1;
        }
        let group: Vec<Block> = faces[start..end].iter().map(|f| blocks[f.3]).collect();
        start = end;
        let (a, b) = ((k + 1) % 3, (k + 2) % 3);
        // Boxes in front of the plane, touching or crossing it.
        let front: Vec<Block> = blocks
            .iter()
            .filter(|o| {
                if side > 0 {
                    o.min[k] <= value + eps && o.max[k] > value + eps
                } else {
                    o.max[k] >= value - eps && o.min[k] < value - eps
                }
            })
            .copied()
            .collect();
        let lo_a = group.iter().map(|g| g.min[a]).fold(f64::INFINITY, f64::min);
        let hi_a = group
            .iter()
            .map(|g| g.max[a])
            .fold(f64::NEG_INFINITY, f64::max);
        let lo_b = group.iter().map(|g| g.min[b]).fold(f64::INFINITY, f64::min);
        let hi_b = group
            .iter()
            .map(|g| g.max[b])
            .fold(f64::NEG_INFINITY, f64::max);
        let clip = |x: f64, lo: f64, hi: f64| x.clamp(lo, hi);
        let la = lines(
            group
                .iter()
                .chain(&front)
                .flat_map(|g| [clip(g.min[a], lo_a, hi_a), clip(g.max[a], lo_a, hi_a)])
                .collect(),
            eps,
        );
        let lb = lines(
            group
                .iter()
                .chain(&front)
                .flat_map(|g| [clip(g.min[b], lo_b, hi_b), clip(g.max[b], lo_b, hi_b)])
                .collect(),
            eps,
        );
        let inside = |g: &Block, ca: f64, cb: f64| {
            g.min[a] < ca && ca < g.max[a] && g.min[b] < cb && cb < g.max[b]
        };
        let (na, nb) = (la.len() - 1, lb.len() - 1);
        let mut exposed = vec![false; na * nb];
        let mut per_face = vec![(0usize, 0usize); group.len()];
        for j in 0..nb {
            let cb = 0.5 * (lb[j] + lb[j + 1]);
            for i in 0..na {
                let ca = 0.5 * (la[i] + la[i + 1]);
                let covered = front.iter().any(|o| inside(o, ca, cb));
                let mut on = false;
                for (g, count) in group.iter().zip(&mut per_face) {
                    if inside(g, ca, cb) {
                        on = true;
                        count.0 += 1;
                        count.1 += usize::from(!covered);
                    }
                }
                exposed[j * na + i] = on && !covered;
            }
        }
        out.push(FaceGrid {
            axis: k,
            side,
            value,
            a: la,
            b: lb,
            exposed,
            faces: group
                .iter()
                .map(|g| [g.min[a], g.max[a], g.min[b], g.max[b]])
                .collect(),
            hidden: per_face.iter().filter(|c| c.1 == 0).count(),
            partly_hidden: per_face.iter().filter(|c| c.1 > 0 && c.1 < c.0).count(),
        });
    }
    out
}
