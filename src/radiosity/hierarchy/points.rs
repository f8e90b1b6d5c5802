//! Reflected light at calculation-grid points, gathered through the patch trees.
//!
//! Summing every patch's exitance times its point-to-patch form factor costs points × n
//! kernels (and visibility tests); at 40k patches and a 500-point grid that is 20 million.
//! Here a point takes a whole node at once where the node is small against its distance
//! and its share is small against the room's mean irradiance, by the same rule as the
//! links between nodes ([`super::links`]) with the point as a receiver of no size, and the
//! node's exitance corrected to first order across it (its flux-weighted centroid). What
//! the rule sends down to single patches gets the exact kernel of
//! [`crate::radiosity::grid`].

use glam::DVec3;

use super::links::{S_MAX, node_kernel, unsure};
use super::tree::Tree;
use crate::radiosity::geometry::Geometry;

/// Node sums of luminous exitance: `S = Σ A M` and `V = Σ A M (y − c)`, and the room's
/// mean exitance, the scale of the accepted error (it is below the mean irradiance by the
/// mean reflectance, so the rule errs on the side of refining).
pub struct NodeExitance {
    flux: Vec<f64>,
    moment: Vec<DVec3>,
    h_ref: f64,
}

impl NodeExitance {
    /// Pull luminous exitance `m_lum` (per patch) up the tree.
    pub fn new(tree: &Tree, geom: &Geometry, m_lum: &[f64]) -> Self {
        let nodes = &tree.nodes;
        let mut flux = vec![0.0; nodes.len()];
        let mut moment = vec![DVec3::ZERO; nodes.len()];
        for k in (0..nodes.len()).rev() {
            let node = &nodes[k];
            if node.is_leaf() {
                flux[k] = m_lum[tree.patch_of_leaf(k as u32)] * node.area_m2;
            } else {
                for c in node.children {
                    let c = c as usize;
                    flux[k] += flux[c];
                    let m = moment[c] + (nodes[c].centroid - node.centroid) * flux[c];
                    moment[k] += m;
                }
            }
        }
        let exitance: f64 = m_lum.iter().zip(&geom.areas_m2).map(|(m, a)| m * a).sum();
        let area: f64 = geom.areas_m2.iter().sum();
        let h_ref = if area > 0.0 { exitance / area } else { 0.0 };
        NodeExitance {
            flux,
            moment,
            h_ref,
        }
    }
}

/// Reflected illuminance at `p` (normal `normal`) and the rays cast. `leaf` gives the
/// exact contribution of one patch (illuminance, rays) for what refinement sends down.
pub fn reflected_at(
    geom: &Geometry,
    tree: &Tree,
    ex: &NodeExitance,
    tolerance: f64,
    p: DVec3,
    normal: DVec3,
    leaf: &dyn Fn(usize) -> (f64, u64),
) -> (f64, u64) {
    let eps = 1e-12 * geom.scene_size_m.max(1e-300);
    let budget = tolerance * ex.h_ref;
    let mut e = 0.0;
    let mut rays = 0;
    let mut stack: Vec<u32> = tree.roots.iter().rev().copied().collect();
    while let Some(k) = stack.pop() {
        let node = &tree.nodes[k as usize];
        if ex.flux[k as usize] <= 0.0 || node.normal.dot(p - node.centroid) <= eps {
            continue; // dark, or the point is behind the node's plane
        }
        if node.is_leaf() {
            let (v, r) = leaf(tree.patch_of_leaf(k));
            e += v;
            rays += r;
            continue;
        }
        let corners = node.box_corners();
        let front = corners.iter().any(|c| normal.dot(*c - p) > eps);
        if !front {
            continue; // wholly behind the point's own plane
        }
        let straddles = corners.iter().any(|c| normal.dot(*c - p) < -eps);
        let r = (node.centroid - p).length();
        let s = node.radius_m / r;
        let split = |stack: &mut Vec<u32>| {
            stack.push(node.children[1]);
            stack.push(node.children[0]);
        };
        if s.is_nan() || s >= S_MAX {
            split(&mut stack);
            continue;
        }
        let (g, slope) = node_kernel(&[(p, 1.0)], normal, tree.points_of(k), node.normal);
        let a = node.area_m2.max(1e-300);
        if straddles {
            // As between nodes (`links::straddling`): the node reaches behind the point's
            // plane, so only a bound on all it can send is trusted, `cos ≤ h / r₀` at
            // both ends with `r₀ = r − R`; below the budget it is taken at the
            // quadrature's value, without the slope that would cross the kink.
            let r0 = r - node.radius_m;
            let top = corners
                .iter()
                .map(|c| normal.dot(*c - p))
                .fold(0.0, f64::max);
            let cos_p = (top / r0).min(1.0);
            let cos_n = (node.normal.dot(p - node.centroid) / r0).min(1.0);
            let bound = cos_p * cos_n / (std::f64::consts::PI * r0 * r0) * ex.flux[k as usize];
            if bound >= budget {
                split(&mut stack);
            } else {
                e += g * ex.flux[k as usize] / a;
            }
            continue;
        }
        let carried = g * ex.flux[k as usize] / a;
        if carried * s * s >= budget {
            split(&mut stack);
            continue;
        }
        let (v, cast) = visibility(geom, tree, k, p);
        rays += cast;
        let unsure = unsure(v, cast);
        if carried * (s * s + unsure) >= budget {
            split(&mut stack);
            continue;
        }
        e += v * (g * ex.flux[k as usize] + slope.dot(ex.moment[k as usize])) / a;
    }
    (e, rays)
}

/// Fraction of rays from `p` to node `k`'s quadrature points that get through.
fn visibility(geom: &Geometry, tree: &Tree, k: u32, p: DVec3) -> (f64, u64) {
    let Some(bvh) = &geom.bvh else {
        return (1.0, 0);
    };
    let node = &tree.nodes[k as usize];
    let group = node.group;
    let skip = |patch: u32| tree.group_of[patch as usize] == group;
    if !bvh.near_segment_except(p, node.centroid, node.radius_m, &skip) {
        return (1.0, 0);
    }
    let pts = tree.points_of(k);
    let open = pts
        .iter()
        .filter(|(q, _)| !bvh.occluded_except(p, *q, &skip))
        .count();
    (open as f64 / pts.len() as f64, pts.len() as u64)
}
