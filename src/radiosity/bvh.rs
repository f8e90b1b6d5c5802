//! A bounding-volume hierarchy over triangles, for shadow rays and form-factor visibility.
//!
//! Hand-written rather than taken from a crate: binned SAH build (12 bins on each axis),
//! two-sided Möller–Trumbore (the `bvh` crate culls back faces, which is wrong for
//! visibility), an any-hit query that stops at the first blocker inside the segment, and a
//! closest-hit query for the renderer. Everything in f64; every triangle remembers the patch
//! it came from, so callers can ignore the patches a segment starts and ends on.

use glam::DVec3;

use super::shaft::Shaft;
use crate::mesh::Mesh;

/// Leaves hold at most this many triangles.
const LEAF_MAX: usize = 4;
/// SAH bins per axis.
const BINS: usize = 12;

#[derive(Debug, Clone, Copy)]
struct Aabb {
    min: DVec3,
    max: DVec3,
}

impl Aabb {
    fn empty() -> Self {
        Aabb {
            min: DVec3::splat(f64::INFINITY),
            max: DVec3::splat(f64::NEG_INFINITY),
        }
    }
    fn grow(&mut self, p: DVec3) {
        self.min = self.min.min(p);
        self.max = self.max.max(p);
    }
    fn join(&mut self, b: &Aabb) {
        self.min = self.min.min(b.min);
        self.max = self.max.max(b.max);
    }
    fn area(&self) -> f64 {
        let d = self.max - self.min;
        if d.x < 0.0 {
            return 0.0;
        }
        2.0 * (d.x * d.y + d.y * d.z + d.z * d.x)
    }
    /// Entry parameter of the ray `o + t d` (`inv` = 1/d) into the box, if it enters
    /// within [0, t_max]. A ray parallel to an axis (`inv` infinite there) that runs in
    /// the plane of a box face gets 0 * inf = NaN on that axis: that slab is the whole
    /// line. (`f64::min`/`max` would return the other, same-signed infinity and reject
    /// the box, so a shadow ray in the plane of a patch edge slipped between the two
    /// patches: issue 15.)
    fn hit(&self, o: DVec3, inv: DVec3, t_max: f64) -> Option<f64> {
        let t = self.entry(o, inv, t_max);
        t.is_finite().then_some(t)
    }

    /// [`Aabb::hit`]'s entry parameter, or infinity for a miss.
    #[inline(always)]
    fn entry(&self, o: DVec3, inv: DVec3, t_max: f64) -> f64 {
        let t1 = (self.min - o) * inv;
        let t2 = (self.max - o) * inv;
        let slab = |a: f64, b: f64| {
            if a.is_nan() || b.is_nan() {
                (f64::NEG_INFINITY, f64::INFINITY)
            } else {
                (a.min(b), a.max(b))
            }
        };
        let (x, y, z) = (slab(t1.x, t2.x), slab(t1.y, t2.y), slab(t1.z, t2.z));
        let lo = DVec3::new(x.0, y.0, z.0);
        let hi = DVec3::new(x.1, y.1, z.1);
        let t_in = lo.x.max(lo.y).max(lo.z).max(0.0);
        let t_out = hi.x.min(hi.y).min(hi.z).min(t_max);
        // A small relative slack keeps rays that graze a flat box (a floor slab) inside it.
        if t_in <= t_out * (1.0 + 1e-12) + 1e-300 {
            t_in
        } else {
            f64::INFINITY
        }
    }
}

#[derive(Debug, Clone, Copy)]
struct Node {
    bounds: Aabb,
    /// Leaf: first triangle in `order`; interior: index of the left child (right = +1).
    start: u32,
    /// Triangles in a leaf; 0 for an interior node.
    count: u32,
}

#[derive(Debug, Clone, Copy)]
struct Tri {
    v0: DVec3,
    e1: DVec3,
    e2: DVec3,
    /// `|e1|² |e2|²`, for the parallel-ray test.
    e12: f64,
}

impl Tri {
    fn new(a: DVec3, b: DVec3, c: DVec3) -> Self {
        let (e1, e2) = (b - a, c - a);
        Tri {
            v0: a,
            e1,
            e2,
            e12: e1.length_squared() * e2.length_squared(),
        }
    }

    /// Two-sided Möller–Trumbore: the ray parameter of the hit, if any, in (t_min, t_max).
    #[inline]
    fn hit(&self, o: DVec3, d: DVec3, t_min: f64, t_max: f64) -> Option<f64> {
        self.hit_with(o, d, d.length_squared(), t_min, t_max)
    }

    /// [`Tri::hit`] with `|d|²` given.
    #[inline(always)]
    fn hit_with(&self, o: DVec3, d: DVec3, d2: f64, t_min: f64, t_max: f64) -> Option<f64> {
        let p = d.cross(self.e2);
        let det = self.e1.dot(p);
        // Two-sided: only a ray parallel to the plane is rejected.
        let scale = self.e12 * d2;
        if det * det <= 1e-30 * scale || det == 0.0 {
            return None;
        }
        let inv = 1.0 / det;
        let s = o - self.v0;
        let u = s.dot(p) * inv;
        if !(0.0..=1.0).contains(&u) {
            return None;
        }
        let q = s.cross(self.e1);
        let v = d.dot(q) * inv;
        if v < 0.0 || u + v > 1.0 {
            return None;
        }
        let t = self.e2.dot(q) * inv;
        (t > t_min && t < t_max).then_some(t)
    }
}

/// At most this many triangles in a [`Blockers`] list: past a few dozen, descending the
/// tree per ray is cheaper than testing them all.
pub const MAX_BLOCKERS: usize = 32;

/// The few triangles that may block the rays of one receiver-opening pair (indices into
/// the BVH's triangles), from [`Bvh::blockers`].
#[derive(Debug, Clone)]
pub struct Blockers {
    tris: [u32; MAX_BLOCKERS],
    len: usize,
}

impl Blockers {
    /// No triangle can block any ray of the pair.
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }
}

/// A BVH over triangles, each tagged with a patch id.
#[derive(Debug, Clone)]
pub struct Bvh {
    nodes: Vec<Node>,
    tris: Vec<Tri>,
    patch_of: Vec<u32>,
}

impl Bvh {
    /// A BVH over every patch of a mesh (quads split into two triangles).
    pub fn from_mesh(mesh: &Mesh) -> Self {
        let ids: Vec<u32> = (0..mesh.patches.len() as u32).collect();
        Self::from_patches(mesh, &ids)
    }

    /// A BVH over the given patches only (the occluders of a scene).
    pub fn from_patches(mesh: &Mesh, ids: &[u32]) -> Self {
        let mut tris = Vec::new();
        for &id in ids {
            let p = &mesh.patches[id as usize];
            let v: Vec<DVec3> = p
                .corners
                .iter()
                .map(|&c| mesh.vertices[c as usize])
                .collect();
            for k in 1..v.len().saturating_sub(1) {
                tris.push(([v[0], v[k], v[k + 1]], id));
            }
        }
        Self::from_triangles(&tris)
    }

    /// A BVH over explicit triangles with their patch ids.
    pub fn from_triangles(input: &[([DVec3; 3], u32)]) -> Self {
        let n = input.len();
        let mut boxes = Vec::with_capacity(n);
        let mut centres = Vec::with_capacity(n);
        for (t, _) in input {
            let mut b = Aabb::empty();
            for &p in t {
                b.grow(p);
            }
            centres.push((b.min + b.max) * 0.5);
            boxes.push(b);
        }
        let mut order: Vec<u32> = (0..n as u32).collect();
        let mut nodes = vec![Node {
            bounds: Aabb::empty(),
            start: 0,
            count: 0,
        }];
        if n > 0 {
            build(&mut nodes, 0, &mut order, 0, &boxes, &centres);
        }
        let tris = order
            .iter()
            .map(|&i| {
                let [a, b, c] = input[i as usize].0;
                Tri::new(a, b, c)
            })
            .collect();
        let patch_of = order.iter().map(|&i| input[i as usize].1).collect();
        Bvh {
            nodes,
            tris,
            patch_of,
        }
    }

    /// Number of triangles.
    pub fn len(&self) -> usize {
        self.tris.len()
    }

    /// No triangles at all.
    pub fn is_empty(&self) -> bool {
        self.tris.is_empty()
    }

    /// Whether anything blocks the open segment from `a` to `b`, ignoring triangles of the
    /// patches in `skip` (the patches the segment starts and ends on). Hits within a
    /// relative 1e-9 of either end do not count, so a point on a surface does not shadow
    /// itself.
    pub fn occluded(&self, a: DVec3, b: DVec3, skip: &[u32]) -> bool {
        self.occluded_unless(a, b, |p| skip.contains(&p))
    }

    /// [`Bvh::occluded`], ignoring every patch for which `skip` says yes (the hierarchy
    /// skips whole planar groups: a segment leaving a plane cannot cross it again).
    pub fn occluded_except(&self, a: DVec3, b: DVec3, skip: &impl Fn(u32) -> bool) -> bool {
        self.occluded_unless(a, b, skip)
    }

    /// The any-hit traversal of a shadow ray: both children's boxes tested at their
    /// parent, the nearer entered first and the farther kept for later, stopping at the
    /// first blocker. The answer does not depend on the order (any blocker will do).
    fn occluded_unless(&self, a: DVec3, b: DVec3, skip: impl Fn(u32) -> bool) -> bool {
        let Some(root) = self.nodes.first() else {
            return false;
        };
        let d = b - a;
        let d2 = d.length_squared();
        let inv = d.recip();
        let (t_min, t_max) = (1e-9, 1.0 - 1e-9);
        if self.tris.is_empty() || root.bounds.entry(a, inv, t_max).is_infinite() {
            return false;
        }
        let mut stack = [0u32; 64];
        let mut top = 0;
        let mut at = 0usize;
        loop {
            let node = &self.nodes[at];
            if node.count > 0 {
                let s = node.start as usize;
                for k in s..s + node.count as usize {
                    if self.tris[k].hit_with(a, d, d2, t_min, t_max).is_some()
                        && !skip(self.patch_of[k])
                    {
                        return true;
                    }
                }
            } else {
                let l = node.start as usize;
                let tl = self.nodes[l].bounds.entry(a, inv, t_max);
                let tr = self.nodes[l + 1].bounds.entry(a, inv, t_max);
                let (near, far, t_near, t_far) = if tl <= tr {
                    (l, l + 1, tl, tr)
                } else {
                    (l + 1, l, tr, tl)
                };
                if t_near.is_finite() {
                    if t_far.is_finite() {
                        stack[top] = far as u32;
                        top += 1;
                    }
                    at = near;
                    continue;
                }
            }
            if top == 0 {
                return false;
            }
            top -= 1;
            at = stack[top] as usize;
        }
    }

    /// Whether any triangle (other than those of `skip`) comes within `r` of the segment
    /// from `a` to `b`: a conservative test for "something might block a ray between two
    /// patches whose points lie within `r` of these centres". Tested on boxes grown by
    /// `r`, so it may say yes where the exact answer is no, never the other way round.
    pub fn near_segment(&self, a: DVec3, b: DVec3, r: f64, skip: &[u32]) -> bool {
        self.near_segment_except(a, b, r, &|p| skip.contains(&p))
    }

    /// [`Bvh::near_segment`], ignoring every patch for which `skip` says yes.
    pub fn near_segment_except(
        &self,
        a: DVec3,
        b: DVec3,
        r: f64,
        skip: &impl Fn(u32) -> bool,
    ) -> bool {
        let inv = (b - a).recip();
        let grow = DVec3::splat(r);
        let grown = |bx: &Aabb| Aabb {
            min: bx.min - grow,
            max: bx.max + grow,
        };
        self.any_hit(
            |bx| grown(bx).hit(a, inv, 1.0).is_some(),
            |k| {
                let t = &self.tris[k];
                let mut tb = Aabb::empty();
                for p in [t.v0, t.v0 + t.e1, t.v0 + t.e2] {
                    tb.grow(p);
                }
                grown(&tb).hit(a, inv, 1.0).is_some() && !skip(self.patch_of[k])
            },
        )
    }

    /// Whether any triangle (other than those of `skip`) may meet `shaft`: false when no
    /// shadow ray between the shaft's receiver and opening can be blocked (see
    /// [`super::shaft`]; conservative, so it may say yes where no ray is blocked).
    pub fn meets_shaft(&self, shaft: &Shaft, skip: &[u32]) -> bool {
        self.any_hit(
            |bx| shaft.may_meet_box(bx.min, bx.max),
            |k| {
                let t = &self.tris[k];
                !skip.contains(&self.patch_of[k])
                    && shaft.may_meet_triangle([t.v0, t.v0 + t.e1, t.v0 + t.e2])
            },
        )
    }

    /// The triangles (other than those of `skip`) that may meet `shaft`, when there are at
    /// most [`MAX_BLOCKERS`]: every ray of the shaft's pair that any triangle blocks is
    /// blocked by one of these, so the pair's rays need test only them
    /// ([`Bvh::occluded_by`]) instead of descending the tree each time. `None` when more.
    pub fn blockers(&self, shaft: &Shaft, skip: &[u32]) -> Option<Blockers> {
        let mut out = Blockers {
            tris: [0; MAX_BLOCKERS],
            len: 0,
        };
        if self.tris.is_empty() {
            return Some(out);
        }
        let mut stack = [0u32; 64];
        let mut top = 1;
        while top > 0 {
            top -= 1;
            let node = &self.nodes[stack[top] as usize];
            if !shaft.may_meet_box(node.bounds.min, node.bounds.max) {
                continue;
            }
            if node.count == 0 {
                stack[top] = node.start;
                stack[top + 1] = node.start + 1;
                top += 2;
                continue;
            }
            let s = node.start as usize;
            for k in s..s + node.count as usize {
                let t = &self.tris[k];
                if skip.contains(&self.patch_of[k])
                    || !shaft.may_meet_triangle([t.v0, t.v0 + t.e1, t.v0 + t.e2])
                {
                    continue;
                }
                if out.len == MAX_BLOCKERS {
                    return None;
                }
                out.tris[out.len] = k as u32;
                out.len += 1;
            }
        }
        Some(out)
    }

    /// [`Bvh::occluded`] for a segment of the pair whose [`Bvh::blockers`] these are:
    /// the same test, on those triangles only.
    pub fn occluded_by(&self, blockers: &Blockers, a: DVec3, b: DVec3) -> bool {
        let d = b - a;
        let d2 = d.length_squared();
        let (t_min, t_max) = (1e-9, 1.0 - 1e-9);
        blockers.tris[..blockers.len].iter().any(|&k| {
            self.tris[k as usize]
                .hit_with(a, d, d2, t_min, t_max)
                .is_some()
        })
    }

    /// Any-hit traversal: descend into nodes whose box `enter` accepts, and stop at the
    /// first triangle index `hit` accepts.
    fn any_hit(&self, enter: impl Fn(&Aabb) -> bool, hit: impl Fn(usize) -> bool) -> bool {
        if self.tris.is_empty() {
            return false;
        }
        let mut stack = [0u32; 64];
        let mut top = 1;
        while top > 0 {
            top -= 1;
            let node = &self.nodes[stack[top] as usize];
            if !enter(&node.bounds) {
                continue;
            }
            if node.count > 0 {
                let s = node.start as usize;
                if (s..s + node.count as usize).any(&hit) {
                    return true;
                }
            } else {
                stack[top] = node.start;
                stack[top + 1] = node.start + 1;
                top += 2;
            }
        }
        false
    }

    /// The nearest hit of the ray `origin + t dir` with `t` in (1e-9 |dir|-relative, t_max):
    /// its parameter and the patch id. `dir` need not be unit length; `t` is in its units.
    pub fn intersect(&self, origin: DVec3, dir: DVec3, t_max: f64) -> Option<(f64, u32)> {
        if self.tris.is_empty() {
            return None;
        }
        let inv = dir.recip();
        let mut best: Option<(f64, u32)> = None;
        let mut t_best = t_max;
        let mut stack = [0u32; 64];
        let mut top = 1;
        while top > 0 {
            top -= 1;
            let node = &self.nodes[stack[top] as usize];
            if node.bounds.hit(origin, inv, t_best).is_none() {
                continue;
            }
            if node.count > 0 {
                let s = node.start as usize;
                for k in s..s + node.count as usize {
                    if let Some(t) = self.tris[k].hit(origin, dir, 1e-9, t_best) {
                        // Ties go to the lower triangle index, so the answer is deterministic.
                        t_best = t;
                        best = Some((t, self.patch_of[k]));
                    }
                }
            } else {
                // Visit the nearer child first.
                let l = &self.nodes[node.start as usize].bounds;
                let r = &self.nodes[node.start as usize + 1].bounds;
                let tl = l.hit(origin, inv, t_best).unwrap_or(f64::INFINITY);
                let tr = r.hit(origin, inv, t_best).unwrap_or(f64::INFINITY);
                if tl <= tr {
                    stack[top] = node.start + 1;
                    stack[top + 1] = node.start;
                } else {
                    stack[top] = node.start;
                    stack[top + 1] = node.start + 1;
                }
                top += 2;
            }
        }
        best
    }
}

/// Build the subtree for `order[..]` (triangles `first..first+order.len()` of the final
/// order) into `nodes[at]`.
fn build(
    nodes: &mut Vec<Node>,
    at: usize,
    order: &mut [u32],
    first: usize,
    boxes: &[Aabb],
    centres: &[DVec3],
) {
    let mut bounds = Aabb::empty();
    let mut cb = Aabb::empty();
    for &i in order.iter() {
        bounds.join(&boxes[i as usize]);
        cb.grow(centres[i as usize]);
    }
    nodes[at].bounds = bounds;
    let n = order.len();
    let leaf = |nodes: &mut Vec<Node>| {
        nodes[at].start = first as u32;
        nodes[at].count = n as u32;
    };
    if n <= LEAF_MAX {
        leaf(nodes);
        return;
    }
    // Binned SAH on every axis; the cheapest split wins.
    let extent = cb.max - cb.min;
    let mut best: Option<(f64, usize, f64)> = None; // (cost, axis, split coordinate)
    for axis in 0..3 {
        if extent[axis] <= 0.0 {
            continue;
        }
        let mut bin_box = [Aabb::empty(); BINS];
        let mut bin_n = [0usize; BINS];
        let scale = BINS as f64 / extent[axis];
        for &i in order.iter() {
            let b = (((centres[i as usize][axis] - cb.min[axis]) * scale) as usize).min(BINS - 1);
            bin_n[b] += 1;
            bin_box[b].join(&boxes[i as usize]);
        }
        let mut left_area = [0.0; BINS];
        let mut left_n = [0usize; BINS];
        let mut acc = Aabb::empty();
        let mut cnt = 0;
        for k in 0..BINS - 1 {
            acc.join(&bin_box[k]);
            cnt += bin_n[k];
            left_area[k] = acc.area();
            left_n[k] = cnt;
        }
        let mut acc = Aabb::empty();
        let mut cnt = 0;
        for k in (1..BINS).rev() {
            acc.join(&bin_box[k]);
            cnt += bin_n[k];
            let (ln, rn) = (left_n[k - 1], cnt);
            if ln == 0 || rn == 0 {
                continue;
            }
            let cost = left_area[k - 1] * ln as f64 + acc.area() * rn as f64;
            if best.is_none_or(|(c, _, _)| cost < c) {
                best = Some((cost, axis, cb.min[axis] + k as f64 / scale));
            }
        }
    }
    let leaf_cost = bounds.area() * n as f64;
    let Some((cost, axis, split)) = best else {
        leaf(nodes);
        return;
    };
    // Splitting costs roughly one more box test; keep small nodes whole when it does not pay.
    if cost >= leaf_cost && n <= 16 {
        leaf(nodes);
        return;
    }
    // Partition; the same bin arithmetic as above decides the side.
    let scale = BINS as f64 / extent[axis];
    let bin_of =
        |i: u32| (((centres[i as usize][axis] - cb.min[axis]) * scale) as usize).min(BINS - 1);
    let split_bin = (((split - cb.min[axis]) * scale).round() as usize).min(BINS - 1);
    let mut mid = 0;
    for k in 0..n {
        if bin_of(order[k]) < split_bin {
            order.swap(k, mid);
            mid += 1;
        }
    }
    if mid == 0 || mid == n {
        mid = n / 2;
    }
    let left = nodes.len();
    nodes.push(Node {
        bounds: Aabb::empty(),
        start: 0,
        count: 0,
    });
    nodes.push(Node {
        bounds: Aabb::empty(),
        start: 0,
        count: 0,
    });
    nodes[at].start = left as u32;
    nodes[at].count = 0;
    let (lo, hi) = order.split_at_mut(mid);
    build(nodes, left, lo, first, boxes, centres);
    build(nodes, left + 1, hi, first + mid, boxes, centres);
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;

    /// A small deterministic generator of numbers in [0, 1) for the radiosity modules'
    /// randomised tests.
    pub(crate) fn lcg(s: &mut u64) -> f64 {
        *s = s
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (*s >> 11) as f64 / (1u64 << 53) as f64
    }

    #[test]
    fn matches_brute_force() {
        let mut s = 7;
        let mut tris = Vec::new();
        for id in 0..300u32 {
            let c = DVec3::new(lcg(&mut s), lcg(&mut s), lcg(&mut s)) * 10.0;
            let r = |s: &mut u64| DVec3::new(lcg(s) - 0.5, lcg(s) - 0.5, lcg(s) - 0.5);
            tris.push(([c + r(&mut s), c + r(&mut s), c + r(&mut s)], id));
        }
        let bvh = Bvh::from_triangles(&tris);
        let mut blocked = 0;
        for _ in 0..2000 {
            let a = DVec3::new(lcg(&mut s), lcg(&mut s), lcg(&mut s)) * 10.0;
            let b = DVec3::new(lcg(&mut s), lcg(&mut s), lcg(&mut s)) * 10.0;
            let d = b - a;
            let brute: Vec<(f64, u32)> = tris
                .iter()
                .filter_map(|(t, id)| {
                    let tri = Tri::new(t[0], t[1], t[2]);
                    tri.hit(a, d, 1e-9, 1.0 - 1e-9).map(|t| (t, *id))
                })
                .collect();
            assert_eq!(bvh.occluded(a, b, &[]), !brute.is_empty());
            blocked += usize::from(!brute.is_empty());
            let near = brute
                .iter()
                .cloned()
                .fold(None, |m: Option<(f64, u32)>, h| {
                    if m.is_none_or(|m| h.0 < m.0) {
                        Some(h)
                    } else {
                        m
                    }
                });
            let got = bvh.intersect(a, d, 1.0 - 1e-9);
            assert_eq!(got.map(|g| g.1), near.map(|n| n.1));
        }
        assert!(blocked > 100, "{blocked}");
    }

    #[test]
    fn two_sided_and_skip() {
        let t = [DVec3::ZERO, DVec3::X, DVec3::Y];
        let bvh = Bvh::from_triangles(&[(t, 5)]);
        let a = DVec3::new(0.2, 0.2, 1.0);
        let b = DVec3::new(0.2, 0.2, -1.0);
        assert!(bvh.occluded(a, b, &[]));
        assert!(bvh.occluded(b, a, &[]));
        assert!(!bvh.occluded(a, b, &[5]));
        // A segment ending on the triangle is not blocked by it.
        assert!(!bvh.occluded(a, DVec3::new(0.2, 0.2, 0.0), &[]));
    }
}
