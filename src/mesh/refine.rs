//! Finer patches where the direct illuminance changes fast.
//!
//! The rule: evaluate the illuminance E at a patch's corners and centroid. Split the patch
//! into four (quads at their edge midpoints and centre, triangles at their edge midpoints)
//! when `max(E) - min(E) > threshold * max(mean(E), floor_fraction * E_max)` and its longest
//! edge is at least `2 * min_size_m`; repeat on the children, up to `max_depth` levels.
//! `E_max` is the largest corner value over the whole mesh, so the dark corners of a room
//! (where a small absolute difference is a large relative one) are not cut finer than the
//! eye or the grid can tell. Defaults (from `[mesh]`): threshold 0.5 (the 1.5x neighbour
//! ratio AGi32 uses), min size patch_size / 8, 3 levels, floor fraction 0.01.
//!
//! Edge midpoints are shared between the two patches of an edge that both split, so
//! vertices stay shared; where only one side splits the midpoint is a T-vertex on the
//! unsplit neighbour's edge (the surface stays closed; a Gouraud renderer shows at most a
//! small seam there).

use std::collections::HashMap;

use glam::DVec3;

use super::polygon::{area_normal, centroid};
use super::{Mesh, Patch};
use crate::scene::MeshSettings;

/// When to split a patch (see the module documentation).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RefineRule {
    /// Relative spread of E over a patch that triggers a split.
    pub threshold: f64,
    /// Patches whose longest edge is below twice this are not split, m.
    pub min_size_m: f64,
    /// Levels of splitting at most (0 = no refinement).
    pub max_depth: u32,
    /// Below this fraction of the brightest corner, spreads are measured against it.
    pub floor_fraction: f64,
    /// Stop splitting once the mesh has this many patches.
    pub max_patches: usize,
}

impl RefineRule {
    /// The rule the `[mesh]` settings give.
    pub fn from_settings(s: &MeshSettings) -> Self {
        RefineRule {
            threshold: s.refine_threshold,
            min_size_m: s.refine_min_size_m,
            max_depth: s.refine_depth,
            floor_fraction: 0.01,
            max_patches: s.max_patches,
        }
    }
}

impl Default for RefineRule {
    fn default() -> Self {
        RefineRule::from_settings(&MeshSettings::default())
    }
}

/// What refinement did.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct RefineReport {
    /// Calls of the illuminance function.
    pub evaluations: usize,
    /// Patches split at each level.
    pub splits_per_level: Vec<usize>,
    /// Splitting stopped early at [`RefineRule::max_patches`].
    pub truncated: bool,
}

/// Refine with an illuminance that depends on the point only.
pub fn refine(mesh: &Mesh, illuminance: &dyn Fn(DVec3) -> f64, rule: &RefineRule) -> Mesh {
    refine_with_report(mesh, &|p, _n| illuminance(p), rule).0
}

/// Refine with the illuminance on a surface of unit normal `n` at point `p`: `E(p, n)`.
pub fn refine_oriented(
    mesh: &Mesh,
    illuminance: &dyn Fn(DVec3, DVec3) -> f64,
    rule: &RefineRule,
) -> Mesh {
    refine_with_report(mesh, illuminance, rule).0
}

/// [`refine_oriented`], also saying how much work it did.
pub fn refine_with_report(
    mesh: &Mesh,
    illuminance: &dyn Fn(DVec3, DVec3) -> f64,
    rule: &RefineRule,
) -> (Mesh, RefineReport) {
    let mut report = RefineReport::default();
    let mut m = mesh.clone();
    if rule.max_depth == 0 || m.patches.is_empty() {
        return (m, report);
    }
    // E at (vertex, normal): a vertex is shared only within one surface, but a hand-built
    // mesh may share it across normals.
    let mut cache: HashMap<(u32, [u64; 3]), f64> = HashMap::new();
    let key = |v: u32, n: DVec3| (v, [n.x.to_bits(), n.y.to_bits(), n.z.to_bits()]);
    let mut evals = 0usize;
    let mut at =
        |v: u32, n: DVec3, verts: &[DVec3], cache: &mut HashMap<(u32, [u64; 3]), f64>| -> f64 {
            *cache.entry(key(v, n)).or_insert_with(|| {
                evals += 1;
                illuminance(verts[v as usize], n)
            })
        };

    let mut e_max: f64 = 0.0;
    for p in &m.patches {
        for &c in &p.corners {
            let e = at(c, p.normal, &m.vertices, &mut cache);
            if e.is_finite() {
                e_max = e_max.max(e);
            }
        }
    }
    let floor = rule.floor_fraction * e_max;

    let mut active = vec![true; m.patches.len()];
    let mut mids: HashMap<(u32, u32), u32> = HashMap::new();
    let mut centre_evals = 0usize;
    for _level in 0..rule.max_depth {
        let patches = std::mem::take(&mut m.patches);
        let mut next = Vec::with_capacity(patches.len());
        let mut next_active = Vec::with_capacity(patches.len());
        let mut splits = 0usize;
        let mut total = patches.len();
        for (p, act) in patches.into_iter().zip(active) {
            let room = total + 3 <= rule.max_patches;
            if act && !room {
                report.truncated = true;
            }
            let split = act && room && {
                let pts: Vec<DVec3> = p.corners.iter().map(|&c| m.vertices[c as usize]).collect();
                let k = pts.len();
                let longest = (0..k)
                    .map(|j| (pts[(j + 1) % k] - pts[j]).length())
                    .fold(0.0, f64::max);
                if longest < 2.0 * rule.min_size_m {
                    false
                } else {
                    let mut es: Vec<f64> = p
                        .corners
                        .iter()
                        .map(|&c| at(c, p.normal, &m.vertices, &mut cache))
                        .collect();
                    centre_evals += 1;
                    es.push(illuminance(p.centroid, p.normal));
                    let lo = es.iter().copied().fold(f64::INFINITY, f64::min);
                    let hi = es.iter().copied().fold(f64::NEG_INFINITY, f64::max);
                    let mean = es.iter().sum::<f64>() / es.len() as f64;
                    let spread = hi - lo;
                    spread.is_finite() && spread > rule.threshold * mean.max(floor)
                }
            };
            if split {
                splits += 1;
                total += 3;
                for child in split_patch(&mut m.vertices, &mut mids, &p) {
                    next.push(child);
                    next_active.push(true);
                }
            } else {
                next.push(p);
                next_active.push(false);
            }
        }
        m.patches = next;
        active = next_active;
        report.splits_per_level.push(splits);
        if splits == 0 {
            break;
        }
    }
    report.evaluations = evals + centre_evals;
    (m, report)
}

/// The four children of a patch, sharing edge midpoints through `mids`.
fn split_patch(
    verts: &mut Vec<DVec3>,
    mids: &mut HashMap<(u32, u32), u32>,
    p: &Patch,
) -> Vec<Patch> {
    let mut mid = |a: u32, b: u32| -> u32 {
        let k = (a.min(b), a.max(b));
        *mids.entry(k).or_insert_with(|| {
            verts.push((verts[a as usize] + verts[b as usize]) * 0.5);
            verts.len() as u32 - 1
        })
    };
    let c = &p.corners;
    let kids: Vec<Vec<u32>> = if c.len() == 3 {
        let (ab, bc, ca) = (mid(c[0], c[1]), mid(c[1], c[2]), mid(c[2], c[0]));
        vec![
            vec![c[0], ab, ca],
            vec![ab, c[1], bc],
            vec![ca, bc, c[2]],
            vec![ab, bc, ca],
        ]
    } else {
        let (m01, m12, m23, m30) = (
            mid(c[0], c[1]),
            mid(c[1], c[2]),
            mid(c[2], c[3]),
            mid(c[3], c[0]),
        );
        let centre = c.iter().map(|&i| verts[i as usize]).sum::<DVec3>() * 0.25;
        verts.push(centre);
        let ctr = verts.len() as u32 - 1;
        vec![
            vec![c[0], m01, ctr, m30],
            vec![m01, c[1], m12, ctr],
            vec![ctr, m12, c[2], m23],
            vec![m30, ctr, m23, c[3]],
        ]
    };
    kids.into_iter()
        .map(|corners| {
            let pts: Vec<DVec3> = corners.iter().map(|&i| verts[i as usize]).collect();
            Patch {
                area_m2: area_normal(&pts).0,
                centroid: centroid(&pts),
                corners,
                normal: p.normal,
                reflectance: p.reflectance,
                object: p.object,
            }
        })
        .collect()
}
