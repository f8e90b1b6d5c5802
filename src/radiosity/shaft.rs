//! The shaft between a receiver and a luminaire's opening: a convex region holding every
//! shadow ray the direct stage can cast between them, tested against the occluder BVH.
//!
//! Every shadow ray of a (receiver, luminaire) pair runs from a point of the receiver (a
//! patch or a single point) to a point of the opening's box, so it lies in the convex
//! hull of the two (the union of the segments between two convex sets is their hull), and,
//! since a ray toward an opening point behind the receiver is never cast, in front of the
//! receiver's plane. The shaft bounds that hull the way Haines and Wallace's shaft culling
//! does (*Shaft culling for efficient ray-traced radiosity*, 1991): the box around both
//! bounding boxes, cut by the planes through an edge of one box and the parallel edge of
//! the other where the two boxes set neighbouring faces of the joint box, and by the
//! receiver's plane. An occluder triangle that lies wholly outside one of those planes
//! (or whose own plane has the whole hull on one side) cannot block any of the pair's
//! rays; when every triangle near the shaft is ruled out so, the pair is unshadowed and
//! costs no shadow ray at all.
//!
//! The test only ever rules triangles out with a margin: the shaft is grown by a relative
//! 1e-9 of its size, so that rounding in the ray-triangle test cannot let a ray hit what
//! the shaft ruled out. The one cut the other way is the receiver's plane, taken 1e-12 of
//! the size in front of the receiver: a triangle lying in the receiver's plane (a
//! neighbouring patch of the same table top) meets a ray leaving the plane only at its
//! start, which the shadow rays ignore.
//!
//! It is conservative, not exact: a triangle passing by a corner of the shaft, outside it
//! but outside no single plane, still counts as a possible blocker, and the pair then takes
//! its shadow rays as before.

use glam::DVec3;

use super::luminaire::Luminaire;

/// Cutting planes at most: three pairs of axes, four combinations of sides each.
const MAX_PLANES: usize = 12;
/// Hull points kept for the triangle-plane test: the receiver's corners (or its box's)
/// and the opening's eight.
const MAX_POINTS: usize = 16;
/// Growth of the shaft against rounding, relative to its size.
const GROW: f64 = 1e-9;
/// How far in front of the receiver's plane a triangle must reach to count, relative.
const FRONT: f64 = 1e-12;

/// The region that holds every shadow ray between a receiver and an opening.
#[derive(Debug, Clone)]
pub struct Shaft {
    /// The box around both, grown.
    lo: DVec3,
    hi: DVec3,
    /// Cutting planes `m · x <= d` (unit `m`), grown.
    planes: [(DVec3, f64); MAX_PLANES],
    n_planes: usize,
    /// The receiver's plane: something counts only where `normal · x > front`.
    normal: DVec3,
    front: f64,
    /// Points whose hull holds every ray, for the triangle-plane test.
    points: [DVec3; MAX_POINTS],
    n_points: usize,
    /// The growth margin, m.
    margin: f64,
}

impl Shaft {
    /// The shaft between the receiver with corners `receiver` (one point for a point
    /// receiver; all in one plane with unit `normal`) and the opening whose box has the
    /// corners `opening`.
    pub fn new(receiver: &[DVec3], normal: DVec3, opening: &[DVec3; 8]) -> Self {
        let (a_lo, a_hi) = bounds(receiver);
        let (b_lo, b_hi) = bounds(opening);
        let (lo, hi) = (a_lo.min(b_lo), a_hi.max(b_hi));
        let size = (hi - lo)
            .max_element()
            .max(lo.abs().max(hi.abs()).max_element());
        let margin = GROW * size.max(f64::MIN_POSITIVE);
        let mut planes = [(DVec3::ZERO, 0.0); MAX_PLANES];
        let mut n_planes = 0;
        for (i, j) in [(0, 1), (0, 2), (1, 2)] {
            for (si, sj) in [(1.0, 1.0), (1.0, -1.0), (-1.0, 1.0), (-1.0, -1.0)] {
                let face = |lo: DVec3, hi: DVec3, axis: usize, s: f64| {
                    if s > 0.0 { hi[axis] } else { lo[axis] }
                };
                let (ai, aj) = (face(a_lo, a_hi, i, si), face(a_lo, a_hi, j, sj));
                let (bi, bj) = (face(b_lo, b_hi, i, si), face(b_lo, b_hi, j, sj));
                // One box sets side si of axis i, the other side sj of axis j.
                let a_sets_i = (ai - bi) * si > 0.0;
                let b_sets_i = (bi - ai) * si > 0.0;
                let a_sets_j = (aj - bj) * sj > 0.0;
                let b_sets_j = (bj - aj) * sj > 0.0;
                if !(a_sets_i && b_sets_j || b_sets_i && a_sets_j) {
                    continue;
                }
                // The line through (ai, aj) and (bi, bj) in the (i, j) plane, its normal
                // toward the corner (si, sj).
                let (di, dj) = (bi - ai, bj - aj);
                let mut m = DVec3::ZERO;
                m[i] = dj;
                m[j] = -di;
                if m[i] * si + m[j] * sj < 0.0 {
                    m = -m;
                }
                let len = m.length();
                if len <= 0.0 || !len.is_finite() {
                    continue;
                }
                let m = m / len;
                let d = m[i] * ai + m[j] * aj;
                planes[n_planes] = (m, d + margin);
                n_planes += 1;
            }
        }
        let mut points = [DVec3::ZERO; MAX_POINTS];
        let mut n_points = 0;
        let corners_of_box;
        let rx: &[DVec3] = if receiver.len() <= MAX_POINTS - 8 {
            receiver
        } else {
            corners_of_box = box_corners(a_lo, a_hi);
            &corners_of_box
        };
        for &p in rx.iter().chain(opening) {
            points[n_points] = p;
            n_points += 1;
        }
        let lowest = receiver
            .iter()
            .map(|&p| normal.dot(p))
            .fold(f64::INFINITY, f64::min);
        Shaft {
            lo: lo - DVec3::splat(margin),
            hi: hi + DVec3::splat(margin),
            planes,
            n_planes,
            normal,
            front: lowest + FRONT * size,
            points,
            n_points,
            margin,
        }
    }

    /// Whether the box `[lo, hi]` may meet the shaft (false: it surely does not).
    #[inline]
    pub fn may_meet_box(&self, lo: DVec3, hi: DVec3) -> bool {
        if lo.cmpgt(self.hi).any() || hi.cmplt(self.lo).any() {
            return false;
        }
        for &(m, d) in &self.planes[..self.n_planes] {
            // The box's corner deepest inside the plane.
            let near = DVec3::select(m.cmpgt(DVec3::ZERO), lo, hi);
            if m.dot(near) > d {
                return false;
            }
        }
        let far = DVec3::select(self.normal.cmpgt(DVec3::ZERO), hi, lo);
        self.normal.dot(far) > self.front
    }

    /// Whether the triangle `v` may meet the shaft (false: no ray of the pair can hit it).
    pub fn may_meet_triangle(&self, v: [DVec3; 3]) -> bool {
        let lo = v[0].min(v[1]).min(v[2]);
        let hi = v[0].max(v[1]).max(v[2]);
        if !self.may_meet_box(lo, hi) {
            return false;
        }
        // Each plane, on the triangle's own corners (tighter than its box).
        for &(m, d) in &self.planes[..self.n_planes] {
            if v.iter().all(|&p| m.dot(p) > d) {
                return false;
            }
        }
        if v.iter().all(|&p| self.normal.dot(p) <= self.front) {
            return false;
        }
        // The triangle's plane with the whole hull on one side of it.
        let n = (v[1] - v[0]).cross(v[2] - v[0]);
        let len = n.length();
        if len > 0.0 && len.is_finite() {
            let n = n / len;
            let d = n.dot(v[0]);
            let pts = &self.points[..self.n_points];
            if pts.iter().all(|&p| n.dot(p) - d > self.margin)
                || pts.iter().all(|&p| n.dot(p) - d < -self.margin)
            {
                return false;
            }
        }
        true
    }
}

/// The eight corners of the box around `lum`'s opening (its length, width and height in
/// the luminaire's frame, centred on the photometric centre): a point luminaire's are all
/// its position.
pub fn opening_corners(lum: &Luminaire) -> [DVec3; 8] {
    let (l, w) = lum.opening_m;
    let h = lum.opening_height_m;
    let mut out = [lum.position; 8];
    for (k, c) in out.iter_mut().enumerate() {
        let s = |bit: usize| if k & bit != 0 { 0.5 } else { -0.5 };
        *c = lum.position + lum.rotation * DVec3::new(s(1) * l, s(2) * w, s(4) * h);
    }
    out
}

fn bounds(points: &[DVec3]) -> (DVec3, DVec3) {
    points.iter().fold(
        (DVec3::splat(f64::INFINITY), DVec3::splat(f64::NEG_INFINITY)),
        |(lo, hi), &p| (lo.min(p), hi.max(p)),
    )
}

fn box_corners(lo: DVec3, hi: DVec3) -> [DVec3; 8] {
    std::array::from_fn(|k| {
        DVec3::new(
            if k & 1 != 0 { hi.x } else { lo.x },
            if k & 2 != 0 { hi.y } else { lo.y },
            if k & 4 != 0 { hi.z } else { lo.z },
        )
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::radiosity::bvh::Bvh;
    use crate::radiosity::bvh::tests::lcg;
    use glam::DMat3;

    fn unit(s: &mut u64) -> DVec3 {
        loop {
            let v = DVec3::new(lcg(s), lcg(s), lcg(s)) * 2.0 - 1.0;
            let l = v.length();
            if l > 0.1 && l <= 1.0 {
                return v / l;
            }
        }
    }

    /// A random planar quad: a parallelogram (or, one time in three, an axis-aligned
    /// square, as the mesher makes), with its unit normal.
    fn quad(s: &mut u64) -> ([DVec3; 4], DVec3) {
        let c = DVec3::new(lcg(s), lcg(s), lcg(s)) * 4.0;
        let (u, v) = if lcg(s) < 0.33 {
            (DVec3::X * 0.3, DVec3::Y * 0.3)
        } else {
            let n = unit(s);
            let u = n.any_orthonormal_vector() * (0.05 + lcg(s));
            let v = n.cross(u).normalize() * (0.05 + lcg(s)) + u * (lcg(s) - 0.5);
            (u, v)
        };
        let n = u.cross(v).normalize();
        ([c, c + u, c + u + v, c + v], n)
    }

    fn opening(s: &mut u64) -> ([DVec3; 8], DVec3, DMat3, [f64; 3]) {
        let at = DVec3::new(lcg(s), lcg(s), lcg(s)) * 4.0;
        let rot = if lcg(s) < 0.5 {
            DMat3::IDENTITY
        } else {
            DMat3::from_axis_angle(unit(s), lcg(s) * 6.0)
        };
        let size = [lcg(s), lcg(s), lcg(s) * lcg(s)].map(|x| if x < 0.1 { 0.0 } else { x });
        let mut corners = [at; 8];
        for (k, c) in corners.iter_mut().enumerate() {
            let f = |bit: usize| if k & bit != 0 { 0.5 } else { -0.5 };
            *c = at + rot * DVec3::new(f(1) * size[0], f(2) * size[1], f(4) * size[2]);
        }
        (corners, at, rot, size)
    }

    /// The shaft never rules out a triangle that blocks a ray between a receiver point
    /// and an opening point (in front of the receiver), on random quads, openings and
    /// triangles; and it does rule some out, so the test is not vacuous.
    #[test]
    fn never_clear_where_a_ray_is_blocked() {
        let mut s = 11;
        let (mut cleared, mut blocked_seen) = (0, 0);
        for _ in 0..3000 {
            let (q, n) = quad(&mut s);
            let (corners, at, rot, size) = opening(&mut s);
            let tri = {
                let c = (q[0] + at) * 0.5 + unit(&mut s) * lcg(&mut s) * 1.5;
                let r = 0.05 + lcg(&mut s);
                [
                    c + unit(&mut s) * r,
                    c + unit(&mut s) * r,
                    c + unit(&mut s) * r,
                ]
            };
            let shaft = Shaft::new(&q, n, &corners);
            let may = shaft.may_meet_triangle(tri);
            let bvh = Bvh::from_triangles(&[(tri, 0)]);
            assert_eq!(bvh.meets_shaft(&shaft, &[]), may);
            assert!(bvh.meets_shaft(&shaft, &[1]) == may && !bvh.meets_shaft(&shaft, &[0]));
            let mut blocked = false;
            for _ in 0..400 {
                let (a, b) = (lcg(&mut s), lcg(&mut s));
                let p = q[0] + (q[1] - q[0]) * a + (q[3] - q[0]) * b;
                let local = DVec3::new(lcg(&mut s) - 0.5, lcg(&mut s) - 0.5, lcg(&mut s) - 0.5);
                let o = at + rot * (local * DVec3::from(size));
                if n.dot(o - p) > 0.0 && bvh.occluded(o, p, &[]) {
                    blocked = true;
                    break;
                }
            }
            if blocked {
                blocked_seen += 1;
                assert!(may, "shaft ruled out a blocker: {q:?} {corners:?} {tri:?}");
            }
            cleared += usize::from(!may);
        }
        assert!(
            cleared > 300 && blocked_seen > 300,
            "{cleared} {blocked_seen}"
        );
    }

    /// Among many triangles, a pair's rays tested on its few blockers get the answers
    /// the whole BVH gives, and a pair with none is never blocked.
    #[test]
    fn blockers_answer_as_the_tree_does() {
        let mut s = 3;
        let mut tris = Vec::new();
        for id in 0..400u32 {
            let c = DVec3::new(lcg(&mut s), lcg(&mut s), lcg(&mut s)) * 4.0;
            let r = 0.05 + 0.2 * lcg(&mut s);
            tris.push((
                [
                    c + unit(&mut s) * r,
                    c + unit(&mut s) * r,
                    c + unit(&mut s) * r,
                ],
                id,
            ));
        }
        let bvh = Bvh::from_triangles(&tris);
        let (mut few, mut blocked, mut empty) = (0, 0, 0);
        for _ in 0..1500 {
            let (q, n) = quad(&mut s);
            let (corners, at, rot, size) = opening(&mut s);
            let shaft = Shaft::new(&q, n, &corners);
            let Some(b) = bvh.blockers(&shaft, &[]) else {
                continue;
            };
            few += 1;
            empty += usize::from(b.is_empty());
            assert_eq!(b.is_empty(), !bvh.meets_shaft(&shaft, &[]));
            for _ in 0..50 {
                let (u, v) = (lcg(&mut s), lcg(&mut s));
                let p = q[0] + (q[1] - q[0]) * u + (q[3] - q[0]) * v;
                let local = DVec3::new(lcg(&mut s) - 0.5, lcg(&mut s) - 0.5, lcg(&mut s) - 0.5);
                let o = at + rot * (local * DVec3::from(size));
                if n.dot(o - p) <= 0.0 {
                    continue;
                }
                let tree = bvh.occluded(o, p, &[]);
                assert_eq!(bvh.occluded_by(&b, o, p), tree);
                blocked += usize::from(tree);
            }
        }
        assert!(
            few > 500 && empty > 50 && blocked > 1000,
            "{few} {empty} {blocked}"
        );
    }

    /// The same for point receivers and triangles that touch the hull: a triangle through
    /// the segment from the point to an opening corner is never ruled out.
    #[test]
    fn point_receiver_and_grazing_triangles() {
        let mut s = 5;
        for _ in 0..2000 {
            let p = DVec3::new(lcg(&mut s), lcg(&mut s), lcg(&mut s)) * 4.0;
            let (corners, ..) = opening(&mut s);
            let k = (lcg(&mut s) * 8.0) as usize;
            let n = (corners[k] - p).normalize() + unit(&mut s) * 0.5;
            let n = n.normalize();
            if n.dot(corners[k] - p) <= 0.0 {
                continue;
            }
            let shaft = Shaft::new(&[p], n, &corners);
            // A small triangle pierced by the segment from p to corner k, a third of the way.
            let c = p + (corners[k] - p) * lcg(&mut s).clamp(0.05, 0.95);
            let e = unit(&mut s);
            let f = e.cross(corners[k] - p).normalize();
            let r = 1e-3;
            let tri = [c + e * r, c - e * r + f * r, c - e * r - f * r];
            assert!(shaft.may_meet_triangle(tri), "{p:?} {corners:?} {tri:?}");
        }
    }

    /// A floor patch under a ceiling opening with a table beside the shaft is clear, and
    /// with the table's top across the shaft it is not; a neighbouring patch of a table
    /// top (the same plane) never shadows the patch.
    #[test]
    fn floor_and_table() {
        let opening = box_corners(DVec3::new(1.0, 1.0, 2.7), DVec3::new(1.6, 1.6, 2.75));
        let floor = [
            DVec3::new(1.0, 1.0, 0.0),
            DVec3::new(1.2, 1.0, 0.0),
            DVec3::new(1.2, 1.2, 0.0),
            DVec3::new(1.0, 1.2, 0.0),
        ];
        let shaft = Shaft::new(&floor, DVec3::Z, &opening);
        // The rectangle [x0, x1] x [-1, 5] at 0.75 m, as two triangles: may it shadow?
        let top = |x0: f64, x1: f64| {
            let c = |x: f64, y: f64| DVec3::new(x, y, 0.75);
            shaft.may_meet_triangle([c(x0, -1.0), c(x1, -1.0), c(x1, 5.0)])
                || shaft.may_meet_triangle([c(x0, -1.0), c(x1, 5.0), c(x0, 5.0)])
        };
        // The shaft at 0.75 m spans x in [1.0, 1.31].
        assert!(!top(1.33, 3.0));
        assert!(!top(-2.0, 0.99));
        assert!(top(1.3, 3.0));
        assert!(top(-2.0, 1.01));
        let table = [
            DVec3::new(0.0, 0.0, 0.75),
            DVec3::new(0.5, 0.0, 0.75),
            DVec3::new(0.5, 0.5, 0.75),
            DVec3::new(0.0, 0.5, 0.75),
        ];
        let on_table = Shaft::new(&table, DVec3::Z, &opening);
        let beside = [
            DVec3::new(0.5, 0.0, 0.75),
            DVec3::new(1.0, 0.0, 0.75),
            DVec3::new(1.0, 0.5, 0.75),
        ];
        assert!(!on_table.may_meet_triangle(beside));
        // The table's side, hanging from its edge: below the plane.
        let side = [
            DVec3::new(0.5, 0.0, 0.75),
            DVec3::new(0.5, 0.5, 0.75),
            DVec3::new(0.5, 0.5, 0.0),
        ];
        assert!(!on_table.may_meet_triangle(side));
    }
}
