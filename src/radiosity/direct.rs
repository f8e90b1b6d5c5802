//! The direct stage: every luminaire's distribution applied to every patch and every grid
//! point, `E = I(C, gamma) cos(theta) / d^2`, with shadow rays where the scene can occlude.
//!
//! # Patch fluxes that add up to what the luminaires emit
//!
//! A patch's direct flux is `Σ_s share_s ∫ I dΩ` over the solid angle the patch subtends
//! at each sub-source `s` (the `I cos θ / d²` area integral written in the form that can
//! conserve energy). Two choices make the patch fluxes of a closed room add up to the
//! emitted flux:
//!
//! * **One emitter for every patch.** The sub-source grid (the five-times rule) is chosen
//!   once per luminaire and hemisphere, from the nearest patch on that side of the
//!   opening's plane, not per receiving point: receivers that saw different grids would
//!   see different emitters, and the fluxes would no longer integrate to the emitted flux
//!   (0.09% too much on the demo room). The two hemispheres get their own grids so that a
//!   ceiling a few centimetres above a downlight does not make the floor pay for a fine
//!   grid. This stays exact because each sub-source of a hemisphere's grid emits only into
//!   that hemisphere *as seen from itself*: patches are clipped, exactly, by the plane
//!   through each layer of sub-sources (a layer is one step along the opening's height),
//!   so the pieces of all patches tile each sub-source's half-sphere once. Each
//!   sub-source's share times the hemisphere's flux, summed, is the luminaire's flux.
//! * **Exact solid angles.** A patch (after clipping) is cut into pieces, and each piece's
//!   flux is `Ω · Σ_k w_k I_k / Σ_k w_k`: its exact solid angle (Van Oosterom–Strackee,
//!   per triangle) times the mean intensity over 2×2 Gauss points (3 on a triangle)
//!   weighted by `w_k = a_k cos θ_k / d_k²`. The 1/d² peak under a source close to a
//!   surface, where plain area quadrature errs most, is then exact; only the intensity's
//!   variation across a piece is sampled. Pieces nearer a sub-source than [`NEAR`] times
//!   their diameter (wider than about 1/NEAR rad as seen from it) are split into four,
//!   recursively (up to [`MAX_DEPTH`] levels), so a piece never spans much of the
//!   distribution.
//!
//! * **Shadow edges cut exactly.** Where furniture casts shadows, the shadowed part of a
//!   floor piece and the lit part of the table top are computed separately, so sampling
//!   the edge would miss or double a sliver (coherently along an edge parallel to the
//!   mesh: -2.6e-4 of the flux in a box with one block). A piece whose sample points
//!   disagree, or whose corners do where an occluder comes near its rays, is split (up to
//!   [`SHADOW_LEVELS`]); at the last level the edge is located by bisection along the
//!   piece's sides and the lit part's exact solid angle is taken.
//!
//! * **Finer pieces where the flux is.** A measured table is piecewise linear, with kinks
//!   every few degrees, and 2×2 points over a far 0.25 m patch (5° wide) miss them: 4e-5
//!   of the demo room's flux. A piece wider than [`MAX_ANGLE`] whose estimated flux
//!   (share × Ω × I at its centre) exceeds [`IMPORTANT`] of the luminaire's is split once
//!   more ([`ANGLE_LEVELS`]); the many faint pieces (the ceiling's share of a 64-source
//!   grid) are not, which keeps the cost at a few percent more samples.
//!
//! What is left (about 1e-6 of the emitted flux on the demo room at 0.25 m, 5e-6 at
//! 0.06 m, either sign) is that quadrature on the remaining pieces and shadow edges that
//! are not straight within a last-level piece; tests/radiosity_direct.rs measures it.
//!
//! Point illuminance (grid points, the mesh refinement) uses the per-point rule
//! [`Luminaire::sub_sources`], the most accurate answer for that point; grid points take
//! no part in the energy balance.
//!
//! Cosines are dot products of f64 vectors; no angle is ever taken and then un-taken.

use glam::DVec3;
use rayon::prelude::*;

use super::form_factor::{clip_front, diameter, sample_points};
use super::geometry::Geometry;
use super::luminaire::Luminaire;

/// What the direct stage found.
#[derive(Debug, Clone, PartialEq)]
pub struct Direct {
    /// Mean direct illuminance per patch, lx.
    pub lux: Vec<f64>,
    /// Flux the luminaires emit in total, lm.
    pub emitted_lm: f64,
    /// Flux landing on patches (sum of lux × area in patch order), lm.
    pub incident_lm: f64,
    /// Shadow rays cast.
    pub rays: u64,
    /// Sample points evaluated.
    pub samples: u64,
    /// How far `incident_lm` may be from the exact integral, lm: the budget the stage
    /// spent ([`super::direct_budget`]), or for this conserving stage ten times the
    /// largest gap measured ([`CONSERVING_ERROR`] of the emitted flux). The energy
    /// balance states it as the direct stage's round-off.
    pub error_lm: f64,
}

/// The conserving stage's stated round-off, relative to the emitted flux: ten times the
/// largest gap tests/radiosity_direct.rs measures (5e-6 at 0.06 m patches).
pub const CONSERVING_ERROR: f64 = 5e-5;

/// Illuminance at a point with unit normal `n` from all luminaires, and the shadow rays
/// cast. `skip` names the patch the point lies on (it cannot shadow its own point).
pub fn illuminance_at(
    geom: &Geometry,
    luminaires: &[Luminaire],
    p: DVec3,
    n: DVec3,
    skip: &[u32],
) -> (f64, u64) {
    let mut e = 0.0;
    let mut rays = 0;
    for lum in luminaires {
        let d = (lum.position - p).length();
        for (s, share) in lum.sub_sources(d) {
            let e_s = lum.illuminance_from_lx(s, share, p, n);
            if e_s <= 0.0 {
                continue;
            }
            if geom.can_occlude() {
                rays += 1;
                if geom.blocked(s, p, skip) {
                    continue;
                }
            }
            e += e_s;
        }
    }
    (e, rays)
}

/// A piece nearer a sub-source than this many of its diameters is split into four.
pub const NEAR: f64 = 2.0;
/// Levels of piece splitting near a sub-source at most.
pub const MAX_DEPTH: u32 = 8;
/// Extra levels of splitting for pieces a shadow edge crosses (their sample points, or
/// their corners where an occluder is near, disagree).
pub const SHADOW_LEVELS: u32 = 3;
/// A piece wider than this as seen from a sub-source (diameter over distance, rad)...
pub const MAX_ANGLE: f64 = 0.03;
/// ...that receives more than this fraction of the luminaire's flux is split...
pub const IMPORTANT: f64 = 3e-5;
/// ...up to this many levels.
pub const ANGLE_LEVELS: u32 = 1;

/// Sub-sources in one plane across the opening's height, all emitting into one
/// hemisphere (as seen from each of them).
#[derive(Debug, Clone)]
struct Layer {
    /// Normal of the plane through the layer: the layer emits into its front side.
    normal: DVec3,
    /// A point of that plane (the first sub-source).
    origin: DVec3,
    /// (position, share of the luminaire's intensity).
    sources: Vec<(DVec3, f64)>,
}

/// A luminaire as every patch of the direct stage sees it.
struct Emitter<'a> {
    lum: &'a Luminaire,
    layers: Vec<Layer>,
    /// The luminaire's flux, lm.
    flux_lm: f64,
}

/// Distance from `p` to a convex planar polygon with unit normal `n`.
fn distance_to_polygon(p: DVec3, poly: &[DVec3], n: DVec3) -> f64 {
    let h = n.dot(p - poly[0]);
    let q = p - n * h;
    let k = poly.len();
    let inside = (0..k).all(|e| {
        let (a, b) = (poly[e], poly[(e + 1) % k]);
        n.dot((b - a).cross(q - a)) >= 0.0
    });
    if inside {
        return h.abs();
    }
    (0..k)
        .map(|e| {
            let (a, b) = (poly[e], poly[(e + 1) % k]);
            let ab = b - a;
            let t = if ab.length_squared() > 0.0 {
                ((p - a).dot(ab) / ab.length_squared()).clamp(0.0, 1.0)
            } else {
                0.0
            };
            (p - (a + ab * t)).length()
        })
        .fold(f64::INFINITY, f64::min)
}

/// The luminaire's sub-source grids, one per hemisphere (below and above the opening's
/// plane), each fine enough for the nearest patch facing the luminaire on its side.
fn emitter<'a>(geom: &Geometry, lum: &'a Luminaire) -> Emitter<'a> {
    let up = (lum.rotation * DVec3::Z).normalize();
    let c = lum.position;
    let mut nearest = [f64::INFINITY; 2];
    for i in 0..geom.len() {
        let (poly, n) = (&geom.polys[i], geom.normals[i]);
        if poly.len() < 3 || n.dot(c - geom.centroids[i]) <= 0.0 {
            continue;
        }
        for (k, side) in [-1.0, 1.0].into_iter().enumerate() {
            let part = clip_front(poly, c, up * side, geom.diameters_m[i]);
            if part.len() >= 3 {
                nearest[k] = nearest[k].min(distance_to_polygon(c, &part, n));
            }
        }
    }
    let mut layers = Vec::new();
    for (k, side) in [-1.0, 1.0].into_iter().enumerate() {
        let grid = if nearest[k].is_finite() {
            lum.sub_source_grid(lum.grid_counts(nearest[k]))
        } else {
            vec![(c, 1.0)]
        };
        // The grid lists its cells layer by layer (height outermost).
        let tol = 1e-9 * lum.opening_size_m().max(1e-9);
        let mut current: Option<Layer> = None;
        for (s, share) in grid {
            match &mut current {
                Some(l) if (up.dot(s - l.origin)).abs() <= tol => l.sources.push((s, share)),
                _ => {
                    layers.extend(current.take());
                    current = Some(Layer {
                        normal: up * side,
                        origin: s,
                        sources: vec![(s, share)],
                    });
                }
            }
        }
        layers.extend(current);
    }
    Emitter {
        lum,
        layers,
        flux_lm: lum.flux_lm(),
    }
}

/// Solid angle of the planar polygon `poly` seen from `s`, signed by its orientation
/// (Van Oosterom–Strackee per fan triangle; the triple product from edge vectors keeps
/// its digits for small, far pieces).
pub(super) fn solid_angle(s: DVec3, poly: &[DVec3]) -> f64 {
    let a = poly[0] - s;
    let la = a.length();
    let mut sum = 0.0;
    for k in 1..poly.len() - 1 {
        let (b, c) = (poly[k] - s, poly[k + 1] - s);
        let triple = a.dot((b - a).cross(c - a));
        let (lb, lc) = (b.length(), c.length());
        let den = la * lb * lc + a.dot(b) * lc + a.dot(c) * lb + b.dot(c) * la;
        sum += 2.0 * triple.atan2(den);
    }
    sum
}

/// What one patch gathers: flux (lm), shadow rays, sample points.
#[derive(Default)]
pub(super) struct Gathered {
    pub(super) flux_lm: f64,
    pub(super) rays: u64,
    pub(super) samples: u64,
}

/// The point samples of a piece of patch `i` seen from the sub-source at `s`: solid-angle
/// weights `w = a cos / d^2` summed (`wsum`), intensity-weighted sums open (`num_open`)
/// and unshadowed (`num`), and whether any sample was lit or in shadow. Shadow rays only
/// when `shadows`.
pub(super) struct PieceSamples {
    pub(super) num: f64,
    pub(super) num_open: f64,
    pub(super) wsum: f64,
    pub(super) lit: bool,
    pub(super) dark: bool,
}

pub(super) fn sample_piece(
    geom: &Geometry,
    i: usize,
    lum: &Luminaire,
    s: DVec3,
    piece: &[DVec3],
    shadows: bool,
    out: &mut Gathered,
) -> PieceSamples {
    let n = geom.normals[i];
    let skip = [i as u32];
    let mut r = PieceSamples {
        num: 0.0,
        num_open: 0.0,
        wsum: 0.0,
        lit: false,
        dark: false,
    };
    let points = sample_points(piece, if piece.len() == 4 { 2 } else { 1 });
    out.samples += points.len() as u64;
    for (p, a) in points {
        let to_src = s - p;
        let d2 = to_src.length_squared();
        if d2 <= 0.0 {
            continue;
        }
        let cos = n.dot(to_src) / d2.sqrt();
        if cos <= 0.0 {
            continue;
        }
        let w = a * cos / d2;
        r.wsum += w;
        let i_cd = lum.intensity_toward_cd(-to_src);
        if i_cd <= 0.0 {
            continue;
        }
        r.num_open += w * i_cd;
        if shadows {
            out.rays += 1;
            if geom.blocked(s, p, &skip) {
                r.dark = true;
                continue;
            }
        }
        r.lit = true;
        r.num += w * i_cd;
    }
    r
}

/// Shadow rays to the piece's corners: (any lit, any dark). A straight shadow edge that
/// crosses the piece separates its corners even where it slips between the samples.
pub(super) fn corners_lit_dark(
    geom: &Geometry,
    i: usize,
    s: DVec3,
    piece: &[DVec3],
    out: &mut Gathered,
) -> (bool, bool) {
    let skip = [i as u32];
    let (mut lit, mut dark) = (false, false);
    for &c in piece {
        out.rays += 1;
        if geom.blocked(s, c, &skip) {
            dark = true;
        } else {
            lit = true;
        }
    }
    (lit, dark)
}

/// How far [`piece_flux`] may still split a piece.
#[derive(Debug, Clone, Copy)]
struct Budget {
    /// Splits made so far.
    level: u32,
    /// Splits left for shadow edges.
    shadow: u32,
    /// A piece wider than [`MAX_ANGLE`] that receives more than this (estimated) is split.
    important_lm: f64,
}

/// Flux from the sub-source at `s` (intensity `share` × the luminaire's) onto the planar
/// piece `piece` (a triangle or a quad) of patch `i`. The piece is split into four while
/// the sub-source is nearer than [`NEAR`] of its diameter (up to [`MAX_DEPTH`] levels),
/// while it is wide and bright (see [`MAX_ANGLE`]), and, when its sample points (and, where an occluder comes near its rays
/// ([`near_occluder`]), its corners) disagree about the shadow, up to [`SHADOW_LEVELS`]
/// more levels: the shadow edge's sampling error halves with each.
#[allow(clippy::too_many_arguments)]
fn piece_flux(
    geom: &Geometry,
    i: usize,
    lum: &Luminaire,
    s: DVec3,
    share: f64,
    piece: &[DVec3],
    budget: Budget,
    out: &mut Gathered,
) {
    let size = diameter(piece);
    let centre = piece.iter().copied().sum::<DVec3>() / piece.len() as f64;
    let dist = ((centre - s).length() - 0.5 * size).max(0.0);
    let wide = budget.level < ANGLE_LEVELS && size > MAX_ANGLE * dist && {
        let est = share * solid_angle(s, piece).abs() * lum.intensity_toward_cd(centre - s);
        est > budget.important_lm
    };
    if wide || budget.level < MAX_DEPTH && dist < NEAR * size {
        let next = Budget {
            level: budget.level + 1,
            ..budget
        };
        for sub in quarters(piece) {
            piece_flux(geom, i, lum, s, share, &sub, next, out);
        }
        return;
    }
    let PieceSamples {
        num,
        num_open,
        wsum,
        mut lit,
        mut dark,
    } = sample_piece(geom, i, lum, s, piece, geom.can_occlude(), out);
    // A straight shadow edge that crosses the piece separates its corners, even where
    // it slips between the sample points: test them too where an occluder is near.
    if budget.shadow > 0
        && geom.can_occlude()
        && (lit || dark)
        && !(lit && dark)
        && near_occluder(geom, i, s, piece)
    {
        let (l, d) = corners_lit_dark(geom, i, s, piece, out);
        lit |= l;
        dark |= d;
    }
    if budget.shadow > 0 && lit && dark {
        // A shadow edge crosses the piece, or may: sample its parts separately.
        let next = Budget {
            level: budget.level + 1,
            shadow: budget.shadow - 1,
            ..budget
        };
        for sub in quarters(piece) {
            piece_flux(geom, i, lum, s, share, &sub, next, out);
        }
        return;
    }
    if wsum <= 0.0 || num_open <= 0.0 {
        return;
    }
    // Out of splits on a shadow edge: cut the piece along the edge where its outline
    // changes from lit to dark, and take the lit part's exact solid angle.
    if geom.can_occlude()
        && (lit && dark || near_occluder(geom, i, s, piece))
        && let Some(part) = lit_part(geom, i, s, piece, &mut out.rays)
    {
        if part.len() >= 3 {
            out.flux_lm += share * solid_angle(s, &part).abs() * (num_open / wsum);
        }
        return;
    }
    if num > 0.0 {
        out.flux_lm += share * solid_angle(s, piece).abs() * (num / wsum);
    }
}

/// Bisection steps locating a shadow edge along a piece's side (2^-20 of the side).
pub(super) const EDGE_STEPS: u32 = 20;

/// What the corners of a piece say about its shadow from one sub-source.
#[derive(Debug, Clone, PartialEq)]
pub(super) enum Cut {
    /// Every corner sees the sub-source.
    Lit,
    /// No corner does.
    Dark,
    /// One straight shadow edge crosses it: the lit part, bounded by the lit corners and
    /// the two points where the edge crosses the sides.
    Part(Vec<DVec3>),
    /// The corners show more than one lit run (a shadow corner inside the piece).
    Complex,
}

/// The lit part of `piece` as seen from `s`, when one straight shadow edge crosses it:
/// the corners' visibility says which two sides the edge crosses, bisection finds where,
/// and the lit corners with those two points bound the lit part. `None` when the corners
/// do not show exactly one lit run and one dark run (a shadow corner inside the piece, or
/// none at all), and an empty polygon when every corner is dark.
pub(super) fn lit_part(
    geom: &Geometry,
    i: usize,
    s: DVec3,
    piece: &[DVec3],
    rays: &mut u64,
) -> Option<Vec<DVec3>> {
    match cut_to(geom, i, s, piece, EDGE_STEPS, rays) {
        Cut::Part(part) => Some(part),
        Cut::Dark => Some(Vec::new()),
        Cut::Lit | Cut::Complex => None,
    }
}

/// The shadow cut of `piece` from `s` with `steps` bisection steps per side: the edge is
/// placed to 2^-steps of the side, and the lit part's flux to about that share of the
/// piece's.
pub(super) fn cut_to(
    geom: &Geometry,
    i: usize,
    s: DVec3,
    piece: &[DVec3],
    steps: u32,
    rays: &mut u64,
) -> Cut {
    let skip = [i as u32];
    let mut open = |p: DVec3| {
        *rays += 1;
        !geom.blocked(s, p, &skip)
    };
    let k = piece.len();
    let vis: Vec<bool> = piece.iter().map(|&c| open(c)).collect();
    let changes = (0..k).filter(|&e| vis[e] != vis[(e + 1) % k]).count();
    match changes {
        0 if vis[0] => return Cut::Lit,
        0 => return Cut::Dark,
        2 => {}
        _ => return Cut::Complex,
    }
    let mut out = Vec::with_capacity(k + 2);
    for e in 0..k {
        let (a, b) = (piece[e], piece[(e + 1) % k]);
        if vis[e] {
            out.push(a);
        }
        if vis[e] != vis[(e + 1) % k] {
            // Bisect for the change, keeping `lo` on a's side.
            let (mut lo, mut hi) = (0.0, 1.0);
            for _ in 0..steps {
                let mid = 0.5 * (lo + hi);
                if open(a + (b - a) * mid) == vis[e] {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            out.push(a + (b - a) * (0.5 * (lo + hi)));
        }
    }
    Cut::Part(out)
}

/// Whether an occluder comes near the bundle of rays from `s` to `piece` (a capsule of the
/// piece's radius around the segment to its centre): then a shadow edge may cross the
/// piece although its sample points agree. Conservative; it costs only the corner rays
/// of [`piece_flux`] where it says yes (an object standing on the piece, such as a
/// backrest on a seat, must count, so the capsule runs all the way to the piece).
pub(super) fn near_occluder(geom: &Geometry, i: usize, s: DVec3, piece: &[DVec3]) -> bool {
    let Some(bvh) = &geom.bvh else {
        return false;
    };
    let centre = piece.iter().copied().sum::<DVec3>() / piece.len() as f64;
    bvh.near_segment(s, centre, 0.5 * diameter(piece), &[i as u32])
}

/// A quad split at its edge midpoints and centre, or a triangle at its edge midpoints.
pub(super) fn quarters(piece: &[DVec3]) -> Vec<Vec<DVec3>> {
    let m = |a: DVec3, b: DVec3| (a + b) * 0.5;
    if piece.len() == 4 {
        let q = piece;
        let c = (q[0] + q[1] + q[2] + q[3]) * 0.25;
        let (m01, m12, m23, m30) = (m(q[0], q[1]), m(q[1], q[2]), m(q[2], q[3]), m(q[3], q[0]));
        vec![
            vec![q[0], m01, c, m30],
            vec![m01, q[1], m12, c],
            vec![c, m12, q[2], m23],
            vec![m30, c, m23, q[3]],
        ]
    } else {
        let t = piece;
        let (m01, m12, m20) = (m(t[0], t[1]), m(t[1], t[2]), m(t[2], t[0]));
        vec![
            vec![t[0], m01, m20],
            vec![m01, t[1], m12],
            vec![m20, m12, t[2]],
            vec![m01, m12, m20],
        ]
    }
}

/// Everything patch `i` receives from the emitters.
fn gather(geom: &Geometry, i: usize, emitters: &[Emitter]) -> Gathered {
    let mut out = Gathered::default();
    let (poly, n) = (&geom.polys[i], geom.normals[i]);
    if poly.len() < 3 {
        return out;
    }
    let size = geom.diameters_m[i];
    for em in emitters {
        for layer in &em.layers {
            let part = clip_front(poly, layer.origin, layer.normal, size);
            if part.len() < 3 {
                continue;
            }
            // Quads stay whole; anything else is fanned into triangles.
            let pieces: Vec<Vec<DVec3>> = if part.len() == 4 {
                vec![part.clone()]
            } else {
                (1..part.len() - 1)
                    .map(|k| vec![part[0], part[k], part[k + 1]])
                    .collect()
            };
            for &(s, share) in &layer.sources {
                if n.dot(s - part[0]) <= 0.0 {
                    continue;
                }
                for piece in &pieces {
                    piece_flux(
                        geom,
                        i,
                        em.lum,
                        s,
                        share,
                        piece,
                        Budget {
                            level: 0,
                            shadow: SHADOW_LEVELS,
                            important_lm: IMPORTANT * em.flux_lm,
                        },
                        &mut out,
                    );
                }
            }
        }
    }
    out
}

/// Run the direct stage over every patch (in parallel; results in patch order).
pub fn direct(geom: &Geometry, luminaires: &[Luminaire]) -> Direct {
    let emitters: Vec<Emitter> = luminaires.iter().map(|l| emitter(geom, l)).collect();
    let per_patch: Vec<Gathered> = (0..geom.len())
        .into_par_iter()
        .map(|i| gather(geom, i, &emitters))
        .collect();
    let lux: Vec<f64> = per_patch
        .iter()
        .zip(&geom.areas_m2)
        .map(|(g, &a)| if a > 0.0 { g.flux_lm / a } else { 0.0 })
        .collect();
    let incident_lm = lux.iter().zip(&geom.areas_m2).map(|(e, a)| e * a).sum();
    let emitted_lm: f64 = luminaires.iter().map(|l| l.flux_lm()).sum();
    Direct {
        lux,
        emitted_lm,
        error_lm: CONSERVING_ERROR * emitted_lm,
        incident_lm,
        rays: per_patch.iter().map(|x| x.rays).sum(),
        samples: per_patch.iter().map(|x| x.samples).sum(),
    }
}
