//! The direct stage: every luminaire's distribution applied to every patch and every grid
//! point, `E = I(C, gamma) cos(theta) / d^2`, with shadow rays where the scene can occlude.
//!
//! A patch's illuminance is the mean over Gauss sample points (2×2 on a quad, more when a
//! luminaire is near compared to the patch's size: `m = ceil(2 × diameter / distance)` up to
//! 8 per side), so the flux it receives converges as the patch shrinks. Cosines are dot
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
            let m = samples_for(size, nearest);
            let pts = sample_points(&geom.polys[i], m);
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
