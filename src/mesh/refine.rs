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
//! **The refined mesh is conforming** (no T-vertices), as radiosity meshers make it: edge
//! midpoints are shared between the two patches of an edge, and where only one side split,
//! the unsplit neighbour is cut so that the midpoint becomes one of its corners. Two passes
//! after the splitting levels:
//!
//! 1. *Balance* (2:1): a patch with an edge whose midpoint is itself split (a neighbour two
//!    levels finer) is split too, until every edge carries at most one hanging midpoint.
//! 2. *Conform*: each patch with hanging midpoints is replaced by a fixed template of
//!    pieces that have them as corners, the fewest that stay convex without a new vertex.
//!    A quad with one midpoint becomes a triangle and a quad (a chord to the nearer
//!    opposite corner); with two on opposite edges, two quads; with two on adjacent edges,
//!    the corner triangle between them, a quad and a triangle; with three, two quads and a
//!    triangle; with four, the usual four quads. A triangle with one becomes two, with two a
//!    triangle and a trapezoid, with three the usual four. Every piece is cut from a planar
//!    convex patch along chords between its boundary points, so it is planar, strictly
//!    convex and of positive area, and the pieces tile the patch exactly (area per object
//!    kept to rounding).
//!
//! Why conforming rather than keeping the T-vertices and interpolating their values: the
//! renderer (`render::shade`) gathers one value per vertex from the patches that share it
//! and Gouraud-interpolates along each patch's own corners. At a T-vertex the fine side
//! interpolates through the midpoint's own value while the coarse side interpolates its end
//! values, so the two sides of the edge disagree (a crack in shading), and pinning the
//! midpoint to the edge's interpolation would throw away the finer solution exactly where
//! refinement put it. A conforming mesh makes the shading continuous with no special case
//! in the renderer, keeps [`Mesh::validate`]'s invariants, and [`Mesh::hanging_vertices`]
//! checks it.
//!
//! The patch budget ([`RefineRule::max_patches`]) covers the final, conforming mesh: if the
//! balance and conform passes push the count over it, refinement is redone with a budget
//! lowered by the excess (illuminance values are cached by position, so a redo costs only
//! the bookkeeping), and if that does not converge the coarse mesh is returned.

use std::collections::{HashMap, HashSet};

use glam::DVec3;
use rayon::prelude::*;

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
    /// Calls of the illuminance function (one per distinct point and normal).
    pub evaluations: usize,
    /// Patches split at each level.
    pub splits_per_level: Vec<usize>,
    /// Patches split to balance the mesh (no edge two levels finer on one side).
    pub balance_splits: usize,
    /// Patches replaced by a template so that their neighbours' midpoints become corners.
    pub conformed: usize,
    /// Patches those templates added (pieces less the patches they replace): the refined
    /// mesh has `coarse + 3 * (splits + balance_splits) + conform_added` patches.
    pub conform_added: usize,
    /// Splitting stopped early at [`RefineRule::max_patches`].
    pub truncated: bool,
}

/// Refine with an illuminance that depends on the point only.
pub fn refine(mesh: &Mesh, illuminance: &(dyn Fn(DVec3) -> f64 + Sync), rule: &RefineRule) -> Mesh {
    refine_with_report(mesh, &|p, _n| illuminance(p), rule).0
}

/// Refine with the illuminance on a surface of unit normal `n` at point `p`: `E(p, n)`.
pub fn refine_oriented(mesh: &Mesh, illuminance: &Illuminance<'_>, rule: &RefineRule) -> Mesh {
    refine_with_report(mesh, illuminance, rule).0
}

/// The illuminance `E(p, n)` the rule judges by: evaluated in parallel, a level's points
/// at a time ([`Memo::prefetch`]).
pub type Illuminance<'a> = dyn Fn(DVec3, DVec3) -> f64 + Sync + 'a;

/// Illuminance values by (position, normal) bits: a vertex is shared only within one
/// surface, but a hand-built mesh may share it across normals; keyed by position so that a
/// redo under a lower budget (new vertex numbering) asks for nothing twice.
type Cache = HashMap<([u64; 3], [u64; 3]), f64>;

fn bits(v: DVec3) -> [u64; 3] {
    [v.x.to_bits(), v.y.to_bits(), v.z.to_bits()]
}

/// [`refine_oriented`], also saying how much work it did.
pub fn refine_with_report(
    mesh: &Mesh,
    illuminance: &Illuminance<'_>,
    rule: &RefineRule,
) -> (Mesh, RefineReport) {
    if rule.max_depth == 0 || mesh.patches.is_empty() {
        return (mesh.clone(), RefineReport::default());
    }
    let mut memo = Memo {
        f: illuminance,
        cache: Cache::new(),
        evaluations: 0,
    };
    let mut budget = rule.max_patches;
    let mut redone = false;
    // Each redo lowers the splitting budget by the excess; a handful is plenty (the excess
    // shrinks with the budget), and the coarse mesh is always within it or already over.
    for _ in 0..16 {
        let (m, mut report) = refine_once(mesh, &mut memo, rule, budget);
        if m.patches.len() <= rule.max_patches {
            report.truncated |= redone;
            report.evaluations = memo.evaluations;
            return (m, report);
        }
        redone = true;
        let excess = m.patches.len() - rule.max_patches;
        budget = budget.saturating_sub(excess.max(1));
        if budget <= mesh.patches.len() {
            break;
        }
    }
    let report = RefineReport {
        evaluations: memo.evaluations,
        truncated: true,
        ..RefineReport::default()
    };
    (mesh.clone(), report)
}

/// The illuminance function with its cache.
struct Memo<'a> {
    f: &'a Illuminance<'a>,
    cache: Cache,
    evaluations: usize,
}

impl Memo<'_> {
    fn at(&mut self, p: DVec3, n: DVec3) -> f64 {
        let f = self.f;
        let evaluations = &mut self.evaluations;
        *self.cache.entry((bits(p), bits(n))).or_insert_with(|| {
            *evaluations += 1;
            f(p, n)
        })
    }

    /// Evaluate the points of `wanted` not yet known, in parallel, in the order first
    /// asked (so the cache, and the count, are those that asking one by one would give).
    fn prefetch(&mut self, wanted: impl Iterator<Item = (DVec3, DVec3)>) {
        let mut seen = HashSet::new();
        let todo: Vec<(DVec3, DVec3)> = wanted
            .filter(|&(p, n)| {
                let key = (bits(p), bits(n));
                !self.cache.contains_key(&key) && seen.insert(key)
            })
            .collect();
        let f = self.f;
        let values: Vec<f64> = todo.par_iter().map(|&(p, n)| f(p, n)).collect();
        self.evaluations += todo.len();
        for ((p, n), v) in todo.into_iter().zip(values) {
            self.cache.insert((bits(p), bits(n)), v);
        }
    }
}

/// Whether `p` is too small for the rule to judge (its longest edge under twice the
/// smallest size).
fn too_small(m: &Mesh, p: &Patch, rule: &RefineRule) -> bool {
    let pts: Vec<DVec3> = p.corners.iter().map(|&c| m.vertices[c as usize]).collect();
    let k = pts.len();
    let longest = (0..k)
        .map(|j| (pts[(j + 1) % k] - pts[j]).length())
        .fold(0.0, f64::max);
    longest < 2.0 * rule.min_size_m
}

/// One refinement under a splitting budget: the levels, then balance and conform.
fn refine_once(
    mesh: &Mesh,
    e: &mut Memo,
    rule: &RefineRule,
    budget: usize,
) -> (Mesh, RefineReport) {
    let mut report = RefineReport::default();
    let mut m = mesh.clone();
    let mut e_max: f64 = 0.0;
    e.prefetch(m.patches.iter().flat_map(|p| {
        p.corners
            .iter()
            .map(|&c| (m.vertices[c as usize], p.normal))
    }));
    for p in &m.patches {
        for &c in &p.corners {
            let v = e.at(m.vertices[c as usize], p.normal);
            if v.is_finite() {
                e_max = e_max.max(v);
            }
        }
    }
    let floor = rule.floor_fraction * e_max;

    let mut active = vec![true; m.patches.len()];
    let mut mids: Mids = HashMap::new();
    let mut total = m.patches.len();
    for _level in 0..rule.max_depth {
        let patches = std::mem::take(&mut m.patches);
        let mut next = Vec::with_capacity(patches.len());
        let mut next_active = Vec::with_capacity(patches.len());
        let mut splits = 0usize;
        // Where every active patch has room to split, the loop below asks for all their
        // points: ask for them at once.
        let judged = active.iter().filter(|&&a| a).count();
        if total + 3 * judged <= budget {
            let m = &m;
            e.prefetch(
                patches
                    .iter()
                    .zip(&active)
                    .filter(|&(p, &act)| act && !too_small(m, p, rule))
                    .flat_map(|(p, _)| {
                        let corners = p.corners.iter().map(|&c| m.vertices[c as usize]);
                        corners
                            .chain(std::iter::once(p.centroid))
                            .map(|q| (q, p.normal))
                    }),
            );
        }
        for (p, act) in patches.into_iter().zip(active) {
            let room = total + 3 <= budget;
            if act && !room {
                report.truncated = true;
            }
            let split = act && room && {
                if too_small(&m, &p, rule) {
                    false
                } else {
                    let pts = p.corners.iter().map(|&c| m.vertices[c as usize]);
                    let mut es: Vec<f64> = pts.map(|q| e.at(q, p.normal)).collect();
                    es.push(e.at(p.centroid, p.normal));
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
    if mids.is_empty() {
        return (m, report);
    }

    // Balance: split patches next to a neighbour two or more levels finer.
    loop {
        let patches = std::mem::take(&mut m.patches);
        let mut next = Vec::with_capacity(patches.len());
        let mut changed = false;
        for p in patches {
            if total + 3 <= budget && unbalanced(&p, &mids) {
                changed = true;
                total += 3;
                report.balance_splits += 1;
                next.extend(split_patch(&mut m.vertices, &mut mids, &p));
            } else {
                next.push(p);
            }
        }
        m.patches = next;
        if !changed {
            break;
        }
    }

    // Conform: every hanging midpoint becomes a corner of the patch it hangs on.
    let patches = std::mem::take(&mut m.patches);
    let mut next = Vec::with_capacity(patches.len());
    for p in patches {
        let pieces = conform(&mut m.vertices, &mut mids, &p);
        if pieces.len() > 1 {
            report.conformed += 1;
            report.conform_added += pieces.len() - 1;
        }
        next.extend(pieces);
    }
    m.patches = next;
    (m, report)
}

/// Edge midpoints made so far: (lower vertex, higher vertex) -> midpoint vertex.
type Mids = HashMap<(u32, u32), u32>;

fn mid_of(mids: &Mids, a: u32, b: u32) -> Option<u32> {
    mids.get(&(a.min(b), a.max(b))).copied()
}

/// Whether an edge of `p` has a midpoint whose half-edges are split again.
fn unbalanced(p: &Patch, mids: &Mids) -> bool {
    let c = &p.corners;
    let k = c.len();
    (0..k).any(|e| {
        let (a, b) = (c[e], c[(e + 1) % k]);
        mid_of(mids, a, b)
            .is_some_and(|m| mid_of(mids, a, m).is_some() || mid_of(mids, m, b).is_some())
    })
}

/// `p` cut so that the midpoints hanging on its edges are corners (the templates in the
/// module documentation); `p` itself when none hangs.
fn conform(verts: &mut Vec<DVec3>, mids: &mut Mids, p: &Patch) -> Vec<Patch> {
    let c = &p.corners;
    let k = c.len();
    let m: Vec<Option<u32>> = (0..k).map(|e| mid_of(mids, c[e], c[(e + 1) % k])).collect();
    let h = m.iter().filter(|x| x.is_some()).count();
    if h == 0 {
        return vec![p.clone()];
    }
    if unbalanced(p, mids) {
        // Only when balancing ran out of budget: a fan from the centroid over every point
        // on the boundary (a convex polygon's interior point sees each segment).
        let mut ring = Vec::new();
        for e in 0..k {
            boundary(mids, c[e], c[(e + 1) % k], &mut ring);
        }
        verts.push(p.centroid);
        let ctr = verts.len() as u32 - 1;
        let n = ring.len();
        let pieces = (0..n)
            .map(|i| vec![ctr, ring[i], ring[(i + 1) % n]])
            .collect();
        return make(verts, p, pieces);
    }
    if h == k {
        return split_patch(verts, mids, p);
    }
    let cc = |i: usize| c[i % k];
    let mm = |i: usize| m[i % k].expect("template edges carry midpoints");
    let has = |i: usize| m[i % k].is_some();
    let pieces: Vec<Vec<u32>> = match (k, h) {
        (3, 1) => {
            let e = (0..3).find(|&i| has(i)).unwrap_or(0);
            vec![
                vec![mm(e), cc(e + 1), cc(e + 2)],
                vec![mm(e), cc(e + 2), cc(e)],
            ]
        }
        (3, _) => {
            // Two: the edge without, j; the hanging ones follow it.
            let j = (0..3).find(|&i| !has(i)).unwrap_or(0);
            let e = j + 1;
            vec![
                vec![mm(e), cc(e + 1), mm(e + 1)],
                vec![cc(e), mm(e), mm(e + 1), cc(e + 2)],
            ]
        }
        (_, 1) => {
            // A chord from the midpoint to the nearer opposite corner: a triangle and a
            // convex quad.
            let e = (0..4).find(|&i| has(i)).unwrap_or(0);
            let at = |i: u32| verts[i as usize];
            let to2 = (at(cc(e + 2)) - at(mm(e))).length();
            let to3 = (at(cc(e + 3)) - at(mm(e))).length();
            if to2 <= to3 {
                vec![
                    vec![mm(e), cc(e + 1), cc(e + 2)],
                    vec![cc(e), mm(e), cc(e + 2), cc(e + 3)],
                ]
            } else {
                vec![
                    vec![cc(e), mm(e), cc(e + 3)],
                    vec![mm(e), cc(e + 1), cc(e + 2), cc(e + 3)],
                ]
            }
        }
        (_, 2) if has(0) == has(2) => {
            let e = if has(0) { 0 } else { 1 };
            vec![
                vec![cc(e), mm(e), mm(e + 2), cc(e + 3)],
                vec![mm(e), cc(e + 1), cc(e + 2), mm(e + 2)],
            ]
        }
        (_, 2) => {
            let e = (0..4).find(|&i| has(i) && has(i + 1)).unwrap_or(0);
            vec![
                vec![mm(e), cc(e + 1), mm(e + 1)],
                vec![cc(e), mm(e), mm(e + 1), cc(e + 3)],
                vec![mm(e + 1), cc(e + 2), cc(e + 3)],
            ]
        }
        _ => {
            // Three: the edge without, j; the hanging ones a, b, c follow it.
            let j = (0..4).find(|&i| !has(i)).unwrap_or(0);
            let (a, b, cx) = (j + 1, j + 2, j + 3);
            vec![
                vec![cc(a), mm(a), mm(cx), cc(j + 4)],
                vec![mm(a), cc(b), mm(b), mm(cx)],
                vec![mm(b), cc(cx), mm(cx)],
            ]
        }
    };
    make(verts, p, pieces)
}

/// The points from `a` (included) towards `b` (excluded) along the edge, midpoints of
/// midpoints included, in order.
fn boundary(mids: &Mids, a: u32, b: u32, out: &mut Vec<u32>) {
    match mid_of(mids, a, b) {
        Some(m) => {
            boundary(mids, a, m, out);
            boundary(mids, m, b, out);
        }
        None => out.push(a),
    }
}

/// Patches on `corners` lists that inherit everything but their geometry from `p`.
fn make(verts: &[DVec3], p: &Patch, pieces: Vec<Vec<u32>>) -> Vec<Patch> {
    pieces
        .into_iter()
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

/// The four children of a patch, sharing edge midpoints through `mids`.
fn split_patch(verts: &mut Vec<DVec3>, mids: &mut Mids, p: &Patch) -> Vec<Patch> {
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
    make(verts, p, kids)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every template, on a skewed convex quad and a scalene triangle, for every subset of
    /// edges carrying a midpoint: the pieces tile the patch (area to rounding), are strictly
    /// convex with the patch's orientation, and have every midpoint as a corner.
    #[test]
    fn every_template_tiles_its_patch() {
        let shapes: [Vec<DVec3>; 2] = [
            vec![
                DVec3::new(0.0, 0.0, 0.0),
                DVec3::new(1.3, 0.1, 0.0),
                DVec3::new(1.1, 0.9, 0.0),
                DVec3::new(0.2, 0.7, 0.0),
            ],
            vec![
                DVec3::new(0.0, 0.0, 0.0),
                DVec3::new(1.0, 0.2, 0.0),
                DVec3::new(0.3, 0.8, 0.0),
            ],
        ];
        for pts in shapes {
            let k = pts.len();
            for subset in 0..(1u32 << k) {
                let mut verts = pts.clone();
                let mut mids = Mids::new();
                for e in 0..k {
                    if subset & (1 << e) != 0 {
                        let (a, b) = (e as u32, ((e + 1) % k) as u32);
                        verts.push((pts[a as usize] + pts[b as usize]) * 0.5);
                        mids.insert((a.min(b), a.max(b)), verts.len() as u32 - 1);
                    }
                }
                let corners: Vec<u32> = (0..k as u32).collect();
                let (area, normal) = area_normal(&pts);
                let p = Patch {
                    corners,
                    normal,
                    area_m2: area,
                    centroid: centroid(&pts),
                    reflectance: [0.5; 3],
                    object: 0,
                };
                let pieces = conform(&mut verts, &mut mids, &p);
                let sum: f64 = pieces.iter().map(|q| q.area_m2).sum();
                assert!((sum - area).abs() < 1e-14, "{k} corners, subset {subset:b}");
                for q in &pieces {
                    let c: Vec<DVec3> = q.corners.iter().map(|&i| verts[i as usize]).collect();
                    let n = c.len();
                    assert!((3..=4).contains(&n));
                    for j in 0..n {
                        let t = (c[(j + 1) % n] - c[j]).cross(c[(j + 2) % n] - c[(j + 1) % n]);
                        assert!(
                            t.dot(normal) > 1e-6,
                            "{k} corners, subset {subset:b}: {c:?}"
                        );
                    }
                }
                for &m in mids.values() {
                    assert!(pieces.iter().any(|q| q.corners.contains(&m)));
                }
                let expect = match (k, subset.count_ones()) {
                    (_, 0) => 1,
                    (3, 1) | (3, 2) => 2,
                    (3, _) => 4,
                    (_, 1) => 2,
                    (_, 2) if subset == 0b0101 || subset == 0b1010 => 2,
                    (_, 2) | (_, 3) => 3,
                    _ => 4,
                };
                assert_eq!(pieces.len(), expect, "{k} corners, subset {subset:b}");
            }
        }
    }
}
