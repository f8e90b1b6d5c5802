//! The direct stage: every luminaire's distribution applied to every patch and every grid
//! point, `E = I(C, gamma) cos(theta) / d^2`, with shadow rays where the scene can occlude.
//!
//! A patch's illuminance is the mean over Gauss sample points: 2×2 on a quad, and a quad
//! nearer a luminaire than twice its diameter is split into four, recursively (up to 6
//! levels), until each piece is that far away; other polygons get `m = ceil(2 × diameter /
//! distance)` (2..8) sub-triangles per side. The flux a patch receives thus converges as
//! the patch shrinks, and stays accurate right under a luminaire mounted close to a
//! surface. Cosines are dot
//! products of f64 vectors; no angle is ever taken and then un-taken.

use glam::DVec3;
use rayon::prelude::*;

use super::form_factor::sample_points;
use super::geometry::Geometry;
use super::luminaire::Luminaire;

/// Most sample points per side of a patch.
const MAX_SAMPLES: usize = 8;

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
}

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
            let to_src = s - p;
            let d2 = to_src.length_squared();
            if d2 <= 0.0 {
                continue;
            }
            let dist = d2.sqrt();
            let cos = n.dot(to_src) / dist;
            if cos <= 0.0 {
                continue;
            }
            let i_cd = lum.intensity_toward_cd(-to_src) * share;
            if i_cd <= 0.0 {
                continue;
            }
            if geom.can_occlude() {
                rays += 1;
                if geom.blocked(s, p, skip) {
                    continue;
                }
            }
            e += i_cd * cos / d2;
        }
    }
    (e, rays)
}

/// Sample points per side for a patch of diameter `size` at `distance` from the nearest
/// luminaire.
fn samples_for(size: f64, distance: f64) -> usize {
    if distance <= 0.0 {
        return MAX_SAMPLES;
    }
    ((2.0 * size / distance).ceil() as usize).clamp(2, MAX_SAMPLES)
}

/// A quad nearer a luminaire than this many of its diameters is integrated adaptively.
const NEAR: f64 = 2.0;
/// Levels of quad splitting at most (4^6 pieces).
const MAX_DEPTH: u32 = 6;

/// 2×2 Gauss points on `q`, after splitting it into four at its edge midpoints for as long
/// as a luminaire is nearer than [`NEAR`] of the piece's diameter: the 1/d² peak under a
/// luminaire close to a surface gets points at its own scale.
fn adaptive_samples(
    q: [DVec3; 4],
    luminaires: &[Luminaire],
    depth: u32,
    out: &mut Vec<(DVec3, f64)>,
) {
    let c = (q[0] + q[1] + q[2] + q[3]) * 0.25;
    let size = super::form_factor::diameter(&q);
    let d = luminaires
        .iter()
        .map(|l| (l.position - c).length() - 0.5 * size)
        .fold(f64::INFINITY, f64::min);
    if depth == 0 || d >= NEAR * size {
        out.extend(sample_points(&q, 2));
        return;
    }
    let m = |a: DVec3, b: DVec3| (a + b) * 0.5;
    let (m01, m12, m23, m30) = (m(q[0], q[1]), m(q[1], q[2]), m(q[2], q[3]), m(q[3], q[0]));
    for sub in [
        [q[0], m01, c, m30],
        [m01, q[1], m12, c],
        [c, m12, q[2], m23],
        [m30, c, m23, q[3]],
    ] {
        adaptive_samples(sub, luminaires, depth - 1, out);
    }
}

/// Run the direct stage over every patch (in parallel; results in patch order).
pub fn direct(geom: &Geometry, luminaires: &[Luminaire]) -> Direct {
    let per_patch: Vec<(f64, u64, u64)> = (0..geom.len())
        .into_par_iter()
        .map(|i| {
            let size = geom.diameters_m[i];
            let c = geom.centroids[i];
            let nearest = luminaires
                .iter()
                .map(|l| (l.position - c).length() - 0.5 * size)
                .fold(f64::INFINITY, f64::min);
            let poly = &geom.polys[i];
            let pts = if poly.len() == 4 && nearest < NEAR * size {
                let mut out = Vec::new();
                let q = [poly[0], poly[1], poly[2], poly[3]];
                adaptive_samples(q, luminaires, MAX_DEPTH, &mut out);
                out
            } else {
                sample_points(poly, samples_for(size, nearest))
            };
            let (mut sum, mut wsum, mut rays) = (0.0, 0.0, 0);
            for &(p, w) in &pts {
                let (e, r) = illuminance_at(geom, luminaires, p, geom.normals[i], &[i as u32]);
                sum += w * e;
                wsum += w;
                rays += r;
            }
            let lux = if wsum > 0.0 { sum / wsum } else { 0.0 };
            (lux, rays, pts.len() as u64)
        })
        .collect();
    let lux: Vec<f64> = per_patch.iter().map(|x| x.0).collect();
    let incident_lm = lux.iter().zip(&geom.areas_m2).map(|(e, a)| e * a).sum();
    Direct {
        lux,
        emitted_lm: luminaires.iter().map(|l| l.flux_lm()).sum(),
        incident_lm,
        rays: per_patch.iter().map(|x| x.1).sum(),
        samples: per_patch.iter().map(|x| x.2).sum(),
    }
}
