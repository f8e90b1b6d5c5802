//! Link refinement: which pairs of nodes exchange light, and at what level.
//!
//! Every pair of group roots starts as a candidate. A candidate is culled when one node
//! lies wholly behind the other's plane; two leaves get the exact patch coupling (the same
//! kernel and visibility as the dense matrix); otherwise the pair is *linked* at this level
//! when both of these hold, and split (the larger node, by radius) when not:
//!
//! * the nodes are small against their distance: `s = (R_p + R_q) / r < S_MAX`;
//! * the flux the link carries, times its expected relative error, is small: with
//!   `F_pq = G / A_p` and radiosity estimates `b` (direct exitance plus the closed-room
//!   ambient level), `max(F_pq b_q, F_qp b_p) (s² + u) < τ H_ref` (a leaf's radius counts
//!   less in `s`, see `kernel_error_scale`), where `u` is what the
//!   visibility rays leave unsure (0 with no occluder near the pair; `min(v, 1 − v)` for a
//!   pair partly shadowed, `v` being the fraction of four rays that get through; 1/5 when
//!   all four agree, since a small occluder can slip between them) and `H_ref` the mean
//!   irradiance of the room; no ray is cast where even `u = 1` meets the budget. This is
//!   the "BF refinement" of hierarchical
//!   radiosity: bright, near or partly hidden transfers go down to patches, dim far ones
//!   stay at large nodes.
//! * a pair where one node straddles the other's plane is held to a bound on its whole
//!   transfer instead (`straddling`): most of those are far apart and grazing.
//!
//! Each pair of patches is covered by exactly one link (refinement partitions the product
//! of the two trees), and a link serves both directions with one coupling `G = A_p F_pq`,
//! so the operator stays symmetric, as conjugate gradient needs.

use glam::DVec3;

use super::tree::{Node, Tree};
use crate::radiosity::geometry::Geometry;
use crate::radiosity::transport::{PairWork, pair};

/// Largest `(R_p + R_q) / r` at which two nodes may be linked.
pub const S_MAX: f64 = 0.5;

/// A coupling between two nodes: `G = A_p F_pq = A_q F_qp`, occlusion included, and its
/// first-order variation across the two nodes.
///
/// With the kernel `k(x, y) = cos cos / (π r²)` and `d = y − x`, `slope = Σ w_a w_b ∇_d k`
/// over the quadrature points: moving the receiving point by `δ` changes the node
/// coupling by `−slope·δ`, moving the sending point by `+slope·δ`. A patch inside a large
/// receiving node thus gets the irradiance at its own position, not the node's mean, to
/// first order; without this the error of a link falls only as `s` rather than `s²`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Link {
    /// One node (the receiver for the sign of `slope_m`).
    pub p: u32,
    /// The other.
    pub q: u32,
    /// The coupling, m^2.
    pub g_m2: f64,
    /// `Σ w_a w_b ∇_d k`, m (zero between two patches: their coupling is exact).
    pub slope_m: DVec3,
}

/// What refinement needs besides the geometry.
pub struct Oracle<'a> {
    /// Luminous radiosity estimate per node, lm/m^2.
    pub b_est: &'a [f64],
    /// The room's mean irradiance, lx.
    pub h_ref: f64,
    /// τ: the accepted error per link, relative to `h_ref`.
    pub tolerance: f64,
}

enum Verdict {
    Culled,
    Link(f64, DVec3),
    Split,
}

/// Pairs covering at least this many patch pairs are split across threads.
const PARALLEL_PAIRS: usize = 1 << 14;

/// The links below one pair of nodes, in depth-first order (first children first). Large
/// pairs (the floor and the ceiling of a room hold most of the work) fork their two halves
/// onto rayon; the order of the result is the same however many threads ran.
pub fn refine(
    geom: &Geometry,
    tree: &Tree,
    oracle: &Oracle,
    p0: u32,
    q0: u32,
) -> (Vec<Link>, PairWork) {
    let count = |k: u32| {
        let n = &tree.nodes[k as usize];
        (n.end - n.start) as usize
    };
    let mut links = Vec::new();
    let mut work = PairWork::default();
    if count(p0) * count(q0) >= PARALLEL_PAIRS {
        if let Some([a, b]) = step(geom, tree, oracle, p0, q0, &mut links, &mut work) {
            let ((la, wa), (lb, wb)) = rayon::join(
                || refine(geom, tree, oracle, a.0, a.1),
                || refine(geom, tree, oracle, b.0, b.1),
            );
            links.extend(la);
            links.extend(lb);
            work.add(&wa);
            work.add(&wb);
        }
        return (links, work);
    }
    let mut stack = vec![(p0, q0)];
    while let Some((p, q)) = stack.pop() {
        if let Some([a, b]) = step(geom, tree, oracle, p, q, &mut links, &mut work) {
            // Pushed second-first, so the first child is refined first.
            stack.push(b);
            stack.push(a);
        }
    }
    (links, work)
}

/// One candidate pair: culled, linked (pushed onto `links`), or split into the two pairs
/// returned.
fn step(
    geom: &Geometry,
    tree: &Tree,
    oracle: &Oracle,
    p: u32,
    q: u32,
    links: &mut Vec<Link>,
    work: &mut PairWork,
) -> Option<[(u32, u32); 2]> {
    let (np, nq) = (&tree.nodes[p as usize], &tree.nodes[q as usize]);
    if np.is_leaf() && nq.is_leaf() {
        let (a, b) = (tree.patch_of_leaf(p), tree.patch_of_leaf(q));
        if let Some(g) = pair(geom, a, b, work)
            && g > 0.0
        {
            links.push(Link {
                p,
                q,
                g_m2: g,
                slope_m: DVec3::ZERO,
            });
        }
        return None;
    }
    match assess(geom, tree, oracle, p, q, work) {
        Verdict::Culled => {
            work.culled += 1;
            None
        }
        Verdict::Link(g, slope) => {
            if g > 0.0 {
                links.push(Link {
                    p,
                    q,
                    g_m2: g,
                    slope_m: slope,
                });
            }
            None
        }
        Verdict::Split => {
            let split_p = !np.is_leaf() && (nq.is_leaf() || np.radius_m >= nq.radius_m);
            Some(if split_p {
                let [c0, c1] = np.children;
                [(c0, q), (c1, q)]
            } else {
                let [c0, c1] = nq.children;
                [(p, c0), (p, c1)]
            })
        }
    }
}

/// Heights `n·(v − c)` of the corners of `node` (its patch's polygon for a leaf, its
/// bounding box otherwise) over `plane`: the largest, and whether any is clearly behind.
fn sides(geom: &Geometry, tree: &Tree, plane: &Node, k: u32) -> (f64, bool) {
    let node = &tree.nodes[k as usize];
    let eps = 1e-12 * geom.scene_size_m.max(1e-300);
    let (c, n) = (plane.centroid, plane.normal);
    let mut top = f64::NEG_INFINITY;
    let mut back = false;
    let mut see = |v: DVec3| {
        let d = n.dot(v - c);
        top = top.max(d);
        back |= d < -eps;
    };
    if node.is_leaf() {
        for v in &geom.polys[tree.patch_of_leaf(k)] {
            see(*v);
        }
    } else {
        for v in node.box_corners() {
            see(v);
        }
    }
    (top, back)
}

fn assess(
    geom: &Geometry,
    tree: &Tree,
    oracle: &Oracle,
    p: u32,
    q: u32,
    work: &mut PairWork,
) -> Verdict {
    let (np, nq) = (&tree.nodes[p as usize], &tree.nodes[q as usize]);
    let eps = 1e-12 * geom.scene_size_m.max(1e-300);
    let (q_top, q_back) = sides(geom, tree, np, q);
    let (p_top, p_back) = sides(geom, tree, nq, p);
    if q_top <= eps || p_top <= eps {
        return Verdict::Culled;
    }
    let d = nq.centroid - np.centroid;
    let r = d.length();
    let s = (np.radius_m + nq.radius_m) / r;
    // `s` is NaN for coincident centroids: that too must split.
    if s.is_nan() || s >= S_MAX {
        return Verdict::Split;
    }
    let budget = oracle.tolerance * oracle.h_ref;
    if q_back || p_back {
        return straddling(tree, oracle, p, q, (p_top, q_top), r, budget, work);
    }
    work.pairs += 1;
    let (g, slope) = node_kernel(tree.points_of(p), np.normal, tree.points_of(q), nq.normal);
    let carried =
        (g / np.area_m2 * oracle.b_est[q as usize]).max(g / nq.area_m2 * oracle.b_est[p as usize]);
    let s = kernel_error_scale(np, nq, r);
    if carried * s * s >= budget {
        return Verdict::Split;
    }
    if carried * (s * s + 1.0) < budget {
        // Even wholly hidden, the pair would err by less than the budget: no ray can
        // change the verdict, so none is cast (the link takes the open kernel).
        return Verdict::Link(g, slope);
    }
    let (v, rays) = visibility(geom, tree, p, q);
    if rays > 0 {
        work.visibility_tested += 1;
        work.rays += rays;
    }
    // What the rays cannot tell: a partly hidden pair's share of shadow, and for a pair
    // whose rays all agreed although an occluder is near, the 1/(n + 1) that n agreeing
    // rays leave open (a small occluder between two large nodes slips between four rays).
    let unsure = unsure(v, rays);
    if carried * (s * s + unsure) >= budget {
        return Verdict::Split;
    }
    Verdict::Link(g * v, slope * v)
}

/// A pair where one node reaches behind the other's plane (a floor node that a table
/// leg's side plane cuts). The four-point kernel sees a kink there, so its value is not
/// trusted; what is trusted is a bound on the whole transfer: with `h` the height of the
/// other node above a node's plane and `r₀ = r − R_p − R_q` the nearest the two can come,
/// `cos ≤ h / r₀` at each end and `G ≤ A_p A_q cos_p cos_q / (π r₀²)`. Where that bound
/// carries less than the budget the pair is linked at the quadrature's value without its
/// slope (the truth and the link both lie in `[0, bound]`, and a slope extrapolated across
/// the kink would push negative light to the far side); otherwise it splits. Splitting
/// such pairs outright, as before, cut the floor down to single patches along the plane of
/// every vertical furniture face, the room's whole length.
#[allow(clippy::too_many_arguments)]
fn straddling(
    tree: &Tree,
    oracle: &Oracle,
    p: u32,
    q: u32,
    (p_top, q_top): (f64, f64),
    r: f64,
    budget: f64,
    work: &mut PairWork,
) -> Verdict {
    let (np, nq) = (&tree.nodes[p as usize], &tree.nodes[q as usize]);
    let r0 = r - np.radius_m - nq.radius_m;
    let cos_p = (q_top / r0).min(1.0);
    let cos_q = (p_top / r0).min(1.0);
    let bound = np.area_m2 * nq.area_m2 * cos_p * cos_q / (std::f64::consts::PI * r0 * r0);
    let carried = (bound / np.area_m2 * oracle.b_est[q as usize])
        .max(bound / nq.area_m2 * oracle.b_est[p as usize]);
    if carried >= budget {
        return Verdict::Split;
    }
    work.pairs += 1;
    let (g, _) = node_kernel(tree.points_of(p), np.normal, tree.points_of(q), nq.normal);
    Verdict::Link(g, DVec3::ZERO)
}

/// The link's relative kernel error is `s²` with `s` this: `(R_p + R_q) / r` between two
/// inner nodes, where the push and pull carry the light across each node to first order
/// only; a leaf's patch is one exitance and one irradiance, so only the quadrature of its
/// four points errs there, by `(R / r)³` (degree 3 is exact on a rectangle, 2 on any
/// convex patch), and it counts as a node of radius `R √(R / r)`. Without this a small
/// patch (a table leg's side) drove every floor node near it down to single patches,
/// though splitting the floor could not shrink the leaf's own `R / r`.
fn kernel_error_scale(np: &Node, nq: &Node, r: f64) -> f64 {
    let eff = |n: &Node| {
        if n.is_leaf() {
            n.radius_m * (n.radius_m / r).sqrt()
        } else {
            n.radius_m
        }
    };
    (eff(np) + eff(nq)) / r
}

/// What `rays` visibility rays with open fraction `v` leave unsure: nothing without rays,
/// the smaller share of a split verdict, and 1/(n + 1) when all n agreed.
pub(crate) fn unsure(v: f64, rays: u64) -> f64 {
    if rays == 0 {
        0.0
    } else if v > 0.0 && v < 1.0 {
        v.min(1.0 - v)
    } else {
        1.0 / (rays as f64 + 1.0)
    }
}

/// `Σ w_a w_b k(y_b − x_a)` and `Σ w_a w_b ∇_d k` over two point sets, front sides only.
pub(crate) fn node_kernel(
    sa: &[(DVec3, f64)],
    na: DVec3,
    sb: &[(DVec3, f64)],
    nb: DVec3,
) -> (f64, DVec3) {
    let mut g = 0.0;
    let mut slope = DVec3::ZERO;
    for &(a, wa) in sa {
        for &(b, wb) in sb {
            let d = b - a;
            let r2 = d.length_squared();
            let (u, w) = (na.dot(d), -nb.dot(d));
            if u > 0.0 && w > 0.0 {
                let inv = 1.0 / (r2 * r2);
                let ww = wa * wb;
                g += ww * u * w * inv;
                slope += (na * w - nb * u - d * (4.0 * u * w / r2)) * (ww * inv);
            }
        }
    }
    (g / std::f64::consts::PI, slope / std::f64::consts::PI)
}

/// Fraction of four rays between the nodes' quadrature points that get through, and the
/// rays cast (none when no occluder comes near the pair). Both nodes' whole groups are
/// skipped: a segment that leaves a plane cannot cross it again.
fn visibility(geom: &Geometry, tree: &Tree, p: u32, q: u32) -> (f64, u64) {
    let Some(bvh) = &geom.bvh else {
        return (1.0, 0);
    };
    let (np, nq) = (&tree.nodes[p as usize], &tree.nodes[q as usize]);
    let (gp, gq) = (np.group, nq.group);
    let skip = |patch: u32| {
        let g = tree.group_of[patch as usize];
        g == gp || g == gq
    };
    let reach = np.radius_m.max(nq.radius_m);
    if !bvh.near_segment_except(np.centroid, nq.centroid, reach, &skip) {
        return (1.0, 0);
    }
    let (a, b) = (tree.points_of(p), tree.points_of(q));
    let n = a.len().max(b.len()).min(4);
    let mut open = 0;
    for k in 0..n {
        // Crosswise, so the rays fan over the pair's volume.
        let from = a[k % a.len()].0;
        let to = b[(k * 3 + 1) % b.len()].0;
        if !bvh.occluded_except(from, to, &skip) {
            open += 1;
        }
    }
    (open as f64 / n as f64, n as u64)
}
