//! The visible part of a luminaire's opening, seen from a receiver an occluder may shadow.
//!
//! The budgeted direct stage splits a shadowed pair's flux into two factors it can judge
//! apart: the unshadowed flux (the point-source law and the pieces, computed without a
//! ray) and the part of it that gets past the occluders, measured here. A probe first
//! casts rays from the receiver's extremes (a patch's corners) to the opening's rim: when
//! they agree, the pair is in full light or full shadow and costs those 16 rays at most.
//! Only a pair in a penumbra pays for more: shadow rays between points spread over the
//! patch and the opening together by a Halton sequence (bases 2, 3 on the patch; 5, 7, 11
//! on the opening), each weighted by the unshadowed integrand `I cos / d²` there, in
//! nested sets of [`LEVELS`] rays that stop once two successive estimates agree within the
//! pair's penumbra budget, and the binomial spread of the last is within it too. A nested
//! set reuses the rays of the one before it.
//!
//! Every ray of a pair lies in the shaft between the receiver and the opening
//! ([`super::shaft`]): a pair whose shaft meets no occluder triangle is in full light
//! without a ray (the capsule test of the callers, which decides how the budget is
//! shared, lets most pairs through), and one whose shaft meets only a few tests its rays
//! on those few, not on the whole BVH (the same answers, without descending the tree).
//!
//! Two designs before this one cost more or erred more: refining the whole pair where its
//! rays disagreed (every sub-source with its pieces and edge cuts, about a thousand rays
//! per penumbral pair on the office of issue 9), and a grid of opening cells times edge
//! cuts of the patch (accurate, but thousands of rays per penumbral pair again). Gauss
//! points on the patch times an opening grid missed slivers of light along a table's edge
//! (10-22 % of a floor patch's light in the small room of tests/direct_budget).

use std::sync::LazyLock;

use glam::DVec3;

use super::bvh::Blockers;
use super::direct_budget::Source;
use super::geometry::Geometry;
use super::luminaire::OpeningKind;
use super::shaft::{Shaft, opening_corners};

/// The shaft between `receiver` and `src`'s opening.
fn shaft(geom: &Geometry, src: &Source, receiver: Receiver) -> Shaft {
    let opening = opening_corners(src.lum);
    match receiver {
        Receiver::Patch(i) => Shaft::new(&geom.polys[i], geom.normals[i], &opening),
        Receiver::Point { at, normal, .. } => Shaft::new(&[at], normal, &opening),
    }
}

/// The patches a receiver's rays ignore: a patch's own (written into `own`), or the
/// point's.
fn skip_of<'a>(receiver: &Receiver<'a>, own: &'a mut [u32; 1]) -> &'a [u32] {
    match *receiver {
        Receiver::Patch(i) => {
            own[0] = i as u32;
            own
        }
        Receiver::Point { skip, .. } => skip,
    }
}

/// What can block one pair's shadow rays: the few occluder triangles in its shaft, tested
/// directly, or (when there are many) the whole BVH. Either gives each ray the same
/// answer: a triangle outside the shaft blocks no ray of the pair.
struct Occluders<'a> {
    geom: &'a Geometry,
    few: Option<Blockers>,
    skip: &'a [u32],
}

impl<'a> Occluders<'a> {
    fn new(
        geom: &'a Geometry,
        src: &Source,
        receiver: Receiver<'a>,
        own: &'a mut [u32; 1],
    ) -> Self {
        let skip = skip_of(&receiver, own);
        let few = geom
            .bvh
            .as_ref()
            .and_then(|bvh| bvh.blockers(&shaft(geom, src, receiver), skip));
        Occluders { geom, few, skip }
    }

    /// No triangle meets the shaft: no ray of the pair can be blocked.
    fn clear(&self) -> bool {
        self.geom.bvh.is_none() || self.few.as_ref().is_some_and(Blockers::is_empty)
    }

    /// Whether the segment from `a` to `b` is blocked ([`Geometry::blocked`]).
    fn blocked(&self, a: DVec3, b: DVec3) -> bool {
        match (&self.few, &self.geom.bvh) {
            (Some(few), Some(bvh)) => !few.is_empty() && bvh.occluded_by(few, a, b),
            _ => self.geom.blocked(a, b, self.skip),
        }
    }
}

/// Rays of the nested estimates of a patch's penumbra, coarse to fine. Doubling (not
/// quadrupling) lets a pair stop at 16 rays where its budget allows: on the office of
/// issue 9, with [16, 64, 256], 432 k of the 457 k penumbral pairs stopped at the first
/// comparison, 64 rays each, 29 M of the stage's 42 M rays.
pub const LEVELS: [usize; 6] = [8, 16, 32, 64, 128, 256];

/// The same for a point receiver: an output, which has no area for its shadow edges to
/// cross and is asked to a finer tolerance.
pub const POINT_LEVELS: [usize; 3] = [4, 16, 64];

/// A receiver: a patch (its index, for its sample points and to skip its own triangles)
/// or a single point.
#[derive(Debug, Clone, Copy)]
pub enum Receiver<'a> {
    /// Patch `i` of the geometry.
    Patch(usize),
    /// A point with its normal, lying on the patches `skip` (if any).
    Point {
        /// Position, m.
        at: DVec3,
        /// Unit normal.
        normal: DVec3,
        /// Patches the point lies on.
        skip: &'a [u32],
    },
}

/// What a visibility measurement found.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Visible {
    /// Visible part of the unshadowed flux, in [0, 1].
    pub fraction: f64,
    /// Estimated error of `fraction`: the change of the last refinement, or the binomial
    /// spread `√(f (1 − f) / n)` of its `n` rays (at least `1 / n`) where larger; 0 when
    /// the probe settled it.
    pub error: f64,
}

/// The visible part of `src`'s opening from `receiver`, refined while two levels differ by
/// more than `eps` (relative to the unshadowed flux); shadow rays counted in `rays`.
pub fn visible(
    geom: &Geometry,
    src: &Source,
    receiver: Receiver,
    eps: f64,
    rays: &mut u64,
) -> Visible {
    let mut own = [0];
    let occ = Occluders::new(geom, src, receiver, &mut own);
    if occ.clear() {
        // No occluder triangle meets the shaft: every ray gets through, as the probe's
        // would, without casting them.
        return Visible {
            fraction: 1.0,
            error: 0.0,
        };
    }
    let (lit, dark) = probe(geom, src, receiver, &occ, rays);
    if !(lit && dark) {
        let fraction = if dark { 0.0 } else { 1.0 };
        return Visible {
            fraction,
            error: 0.0,
        };
    }
    let levels: &[usize] = match receiver {
        Receiver::Patch(_) => &LEVELS,
        Receiver::Point { .. } => &POINT_LEVELS,
    };
    let mut sums = Sums::default();
    let mut got = Visible {
        fraction: 1.0,
        error: 0.0,
    };
    for (k, &n) in levels.iter().enumerate() {
        sums.extend_to(geom, src, receiver, &occ, n, rays);
        let v = sums.fraction();
        if k > 0 {
            // Two coarse sets agree by chance where their lit counts reduce to the same
            // fraction (4 of 8, 8 of 16, or none of either where the probe saw light):
            // the change is trusted only down to the spread of a fraction counted on that
            // many rays, and never below one ray's worth.
            let n = n as f64;
            let spread = (v * (1.0 - v) / n).max(0.0).sqrt().max(1.0 / n);
            got.error = (v - got.fraction).abs().max(spread);
        }
        got.fraction = v;
        if k > 0 && got.error <= eps {
            break;
        }
    }
    got
}

/// Running sums of a nested estimate: unshadowed and visible weight, and rays so far.
#[derive(Debug, Default)]
struct Sums {
    open: f64,
    seen: f64,
    done: usize,
}

impl Sums {
    fn fraction(&self) -> f64 {
        if self.open > 0.0 {
            self.seen / self.open
        } else {
            1.0
        }
    }

    /// Cast the rays `done..n` of the sequence.
    fn extend_to(
        &mut self,
        geom: &Geometry,
        src: &Source,
        receiver: Receiver,
        occ: &Occluders,
        n: usize,
        rays: &mut u64,
    ) {
        let lum = src.lum;
        for h in &HALTON[self.done..n.max(self.done)] {
            let (p, normal) = match receiver {
                Receiver::Patch(i) => {
                    let Some(p) = point_on(&geom.polys[i], (h[0], h[1])) else {
                        continue;
                    };
                    (p, geom.normals[i])
                }
                Receiver::Point { at, normal, .. } => (at, normal),
            };
            let s = point_in_opening(src, [h[2], h[3], h[4]]);
            let w = lum.illuminance_from_lx(s, 1.0, p, normal);
            if w <= 0.0 {
                continue;
            }
            self.open += w;
            *rays += 1;
            if !occ.blocked(s, p) {
                self.seen += w;
            }
        }
        self.done = self.done.max(n);
    }
}

/// The Halton points `1..=256` in the bases 2, 3 (on the patch) and 5, 7, 11 (on the
/// opening), computed once: [`LEVELS`] never asks for more.
static HALTON: LazyLock<Vec<[f64; 5]>> = LazyLock::new(|| {
    let n = LEVELS[LEVELS.len() - 1];
    (1..=n as u64)
        .map(|j| [2, 3, 5, 7, 11].map(|b| radical_inverse(j, b)))
        .collect()
});

/// The radical inverse of `j` in base `b` (the `j`-th Halton coordinate).
fn radical_inverse(mut j: u64, b: u64) -> f64 {
    let (mut x, mut scale) = (0.0, 1.0 / b as f64);
    while j > 0 {
        x += (j % b) as f64 * scale;
        j /= b;
        scale /= b as f64;
    }
    x
}

/// The point of polygon `poly` at `(u, v)` in [0, 1)²: a quad's bilinear map (even by
/// area on the rectangles and parallelograms the mesher makes), or a triangle of the fan
/// chosen by area and the point spread evenly in it; `None` for a degenerate polygon.
fn point_on(poly: &[DVec3], (u, v): (f64, f64)) -> Option<DVec3> {
    if poly.len() == 4 {
        let [p0, p1, p2, p3] = [poly[0], poly[1], poly[2], poly[3]];
        let p = p0 * ((1.0 - u) * (1.0 - v))
            + p1 * (u * (1.0 - v))
            + p2 * (u * v)
            + p3 * ((1.0 - u) * v);
        return Some(p);
    }
    if poly.len() < 3 {
        return None;
    }
    let area = |k: usize| 0.5 * (poly[k] - poly[0]).cross(poly[k + 1] - poly[0]).length();
    let total: f64 = (1..poly.len() - 1).map(area).sum();
    if total <= 0.0 {
        return None;
    }
    let mut at = u * total;
    let mut k = 1;
    while k + 2 < poly.len() && at > area(k) {
        at -= area(k);
        k += 1;
    }
    let u = (at / area(k).max(1e-300)).clamp(0.0, 1.0);
    let r = u.sqrt();
    let p = poly[0] * (1.0 - r) + poly[k] * (r * (1.0 - v)) + poly[k + 1] * (r * v);
    Some(p)
}

/// The point of `src`'s opening at `(s, t, h)` in [0, 1)³: a rectangle or box directly, an
/// ellipse (or elliptic cylinder, ellipsoid) through the concentric map of the square onto
/// the disc, spread evenly by area.
fn point_in_opening(src: &Source, [s, t, h]: [f64; 3]) -> DVec3 {
    let lum = src.lum;
    let (l, w) = lum.opening_m;
    let height = lum.opening_height_m;
    let (x, y, z) = match lum.opening_kind {
        OpeningKind::Rectangular => (s - 0.5, t - 0.5, h - 0.5),
        OpeningKind::Elliptic | OpeningKind::Ellipsoidal => {
            let (dx, dy) = concentric(s, t);
            let z = if lum.opening_kind == OpeningKind::Ellipsoidal {
                (h - 0.5) * (1.0 - dx * dx - dy * dy).max(0.0).sqrt()
            } else {
                h - 0.5
            };
            (0.5 * dx, 0.5 * dy, z)
        }
    };
    lum.position + lum.rotation * DVec3::new(x * l, y * w, z * height)
}

/// Shirley and Chiu's concentric map of the square [0, 1)² onto the unit disc.
fn concentric(s: f64, t: f64) -> (f64, f64) {
    let (a, b) = (2.0 * s - 1.0, 2.0 * t - 1.0);
    if a == 0.0 && b == 0.0 {
        return (0.0, 0.0);
    }
    let q = std::f64::consts::FRAC_PI_4;
    let (r, phi) = if a.abs() > b.abs() {
        (a, q * (b / a))
    } else {
        (b, 2.0 * q - q * (a / b))
    };
    (r * phi.cos(), r * phi.sin())
}

/// Whether any shadow ray between the receiver's extremes (a patch's corners, drawn a
/// hair toward its centroid) and the opening's rim (the ends of its axes, likewise) gets
/// through, and whether any is blocked. A shadow edge that crosses the patch separates
/// its corners even where it slips between the Gauss points (a sliver of light along a
/// table's edge, 16 % of a floor patch's light in the small room of tests/direct_budget).
fn probe(
    geom: &Geometry,
    src: &Source,
    receiver: Receiver,
    occ: &Occluders,
    rays: &mut u64,
) -> (bool, bool) {
    let lum = src.lum;
    let (l, w) = lum.opening_m;
    let ends = [(0.5, 0.0), (-0.5, 0.0), (0.0, 0.5), (0.0, -0.5)]
        .map(|(a, b)| lum.position + lum.rotation * DVec3::new(INSET * a * l, INSET * b * w, 0.0));
    let rim: &[DVec3] = if l > 0.0 || w > 0.0 {
        &ends
    } else {
        std::slice::from_ref(&lum.position)
    };
    let mut seen = (false, false);
    let mut from = |p: DVec3, normal: DVec3| {
        for &s in rim {
            if normal.dot(s - p) <= 0.0 {
                continue;
            }
            *rays += 1;
            if occ.blocked(s, p) {
                seen.1 = true;
            } else {
                seen.0 = true;
            }
            if seen.0 && seen.1 {
                return true;
            }
        }
        false
    };
    match receiver {
        Receiver::Patch(i) => {
            let c = geom.centroids[i];
            for &v in &geom.polys[i] {
                if from(c + (v - c) * INSET, geom.normals[i]) {
                    break;
                }
            }
        }
        Receiver::Point { at, normal, .. } => {
            from(at, normal);
        }
    }
    seen
}

/// How far toward the centre the probe's corners and rim points are drawn, so that a ray
/// does not run along the edge it starts from.
const INSET: f64 = 0.98;
