//! A Monte Carlo estimate of the illuminance at points of the scene: a reference answer
//! for the radiosity solver that shares its geometry and luminaires but none of its
//! approximations.
//!
//! The radiosity solution is piecewise constant on patches, with form factors from
//! quadrature, visibility from a few rays per pair and, in large scenes, couplings between
//! groups of patches; dense, hierarchical and progressive solvers agree with each other
//! because they share all of that. This estimator shares only the patch polygons and
//! reflectances, the ray casting of [`super::bvh`] and the luminaires' intensity lookup,
//! and solves the rendering equation of the same Lambertian scene by path tracing from
//! each point: a cosine-weighted ray finds the surface seen, next-event estimation adds
//! the direct light there (a shadow ray to each point source), and the path continues with
//! another cosine-weighted bounce until Russian roulette ends it. No mesh enters the
//! answer: refining the patches changes the polygons' tiling, not the surfaces.
//!
//! Every estimate is unbiased, so the error is the stated standard error alone (checked on
//! a closed uniform-ρ room, whose mean reflected irradiance is exactly ρΦ / (A (1 − ρ)): the
//! 6 × 6 × 3 m room with its source 0.5 m under the ceiling came out +0.04 ± 0.08 % on 4
//! million surface points). The stated error is itself an estimate: where a source lies
//! near a surface, the rare paths that find its bright spot make the sample variance
//! noisy (six seeds spread 1.2 times as widely as each run stated on that room, 1.5 times
//! in an office whose downlights sit 5 cm under the ceiling). Each point
//! has its own random stream, seeded from the run's seed and the point's index, and the
//! points are estimated independently: the same seed gives the same numbers on any number
//! of threads.

pub mod sampling;

use glam::DVec3;
use rayon::prelude::*;

use super::bvh::Bvh;
use super::geometry::Geometry;
use super::luminaire::Luminaire;
use super::result::luminous;
use sampling::{Rng, cosine_direction};

/// How many paths, and from which seed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PathOptions {
    /// Paths per point. The standard error falls as one over its square root.
    pub paths_per_point: u32,
    /// The run's seed; each point's stream is mixed from it and the point's index.
    pub seed: u64,
    /// Bounces taken in full before Russian roulette may end a path.
    pub roulette_after: u32,
}

impl Default for PathOptions {
    fn default() -> Self {
        PathOptions {
            paths_per_point: 1024,
            seed: 1,
            roulette_after: 2,
        }
    }
}

/// One point's estimate.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PointEstimate {
    /// Where, m.
    pub position: DVec3,
    /// Direct illuminance from the luminaires, lx (exact for point sources: no sampling).
    pub direct_lux: f64,
    /// Illuminance from light reflected by the surfaces (any number of times), lx.
    pub reflected_lux: f64,
    /// Standard error of `reflected_lux`, lx: the paths' sample standard deviation over
    /// the square root of their number.
    pub std_error_lx: f64,
    /// Paths traced.
    pub paths: u32,
}

/// The scene as the path tracer sees it.
pub struct PathTracer<'a> {
    geom: &'a Geometry,
    reflectance: &'a [[f64; 3]],
    luminaires: &'a [Luminaire],
    /// Every patch, boundary patches too: a path must find the wall it hits, which the
    /// geometry's occluder BVH leaves out.
    surfaces: Bvh,
}

impl<'a> PathTracer<'a> {
    /// Prepare `geom` with per-patch `reflectance` (linear RGB) and `luminaires`.
    pub fn new(
        geom: &'a Geometry,
        reflectance: &'a [[f64; 3]],
        luminaires: &'a [Luminaire],
    ) -> Self {
        let mut tris = Vec::new();
        for (id, poly) in geom.polys.iter().enumerate() {
            for k in 1..poly.len().saturating_sub(1) {
                tris.push(([poly[0], poly[k], poly[k + 1]], id as u32));
            }
        }
        PathTracer {
            geom,
            reflectance,
            luminaires,
            surfaces: Bvh::from_triangles(&tris),
        }
    }

    /// Estimates at `points`, each with its own unit normal, in the points' order.
    pub fn estimate(&self, points: &[(DVec3, DVec3)], opts: &PathOptions) -> Vec<PointEstimate> {
        points
            .par_iter()
            .enumerate()
            .map(|(k, &(p, n))| self.estimate_one(k as u64, p, n, opts))
            .collect()
    }

    /// [`PathTracer::estimate`] for points sharing one normal (a calculation grid).
    pub fn estimate_grid(
        &self,
        points: &[DVec3],
        normal: DVec3,
        opts: &PathOptions,
    ) -> Vec<PointEstimate> {
        let n = normal.normalize();
        let pairs: Vec<(DVec3, DVec3)> = points.iter().map(|&p| (p, n)).collect();
        self.estimate(&pairs, opts)
    }

    fn estimate_one(&self, index: u64, p: DVec3, n: DVec3, opts: &PathOptions) -> PointEstimate {
        let mut rng = Rng::for_item(opts.seed, index);
        let paths = opts.paths_per_point.max(1);
        let (mut sum, mut sum2) = (0.0, 0.0);
        for _ in 0..paths {
            let x = self.reflected_sample(p, n, opts.roulette_after, &mut rng);
            sum += x;
            sum2 += x * x;
        }
        let k = paths as f64;
        let mean = sum / k;
        let var = if paths > 1 {
            ((sum2 - k * mean * mean) / (k - 1.0)).max(0.0)
        } else {
            0.0
        };
        PointEstimate {
            position: p,
            direct_lux: self.direct_at(p, n, None),
            reflected_lux: mean,
            std_error_lx: (var / k).sqrt(),
            paths,
        }
    }

    /// One path's estimate of the reflected illuminance at `p` (normal `n`), lx.
    ///
    /// With cosine-weighted directions, E = π E[L]; the radiance leaving a Lambertian
    /// patch j is ρ_j E(x) / π, so each hit contributes ρ_j times the illuminance there,
    /// the direct part now and the reflected part by continuing the path. A hit on a
    /// patch's back contributes nothing: patches reflect from their front only, as in the
    /// radiosity solution.
    fn reflected_sample(&self, p: DVec3, n: DVec3, roulette_after: u32, rng: &mut Rng) -> f64 {
        let reach = 2.0 * self.geom.scene_size_m.max(1e-300);
        let (mut origin, mut normal) = (p, n);
        let mut weight = [1.0f64; 3];
        let mut total = [0.0f64; 3];
        for bounce in 0u32.. {
            let dir = cosine_direction(normal, rng);
            let Some((t, patch)) = self.surfaces.intersect(origin, dir, reach) else {
                break;
            };
            let j = patch as usize;
            let nj = self.geom.normals[j];
            if nj.dot(dir) >= 0.0 {
                break;
            }
            let rho = self.reflectance[j];
            for c in 0..3 {
                weight[c] *= rho[c];
            }
            let x = origin + dir * t;
            let e = self.direct_at(x, nj, Some(patch));
            for c in 0..3 {
                total[c] += weight[c] * e;
            }
            if bounce + 1 >= roulette_after {
                // Survive with the path's largest channel weight (at most 1), and divide
                // by it: a grey path then carries weight 1 until it ends.
                let survive = weight.iter().fold(0.0f64, |a, &b| a.max(b)).min(1.0);
                if survive <= 0.0 || rng.uniform() >= survive {
                    break;
                }
                for w in &mut weight {
                    *w /= survive;
                }
            }
            origin = x;
            normal = nj;
        }
        luminous(&total)
    }

    /// Direct illuminance at `x` (unit normal `n`) from every luminaire's point sources,
    /// each behind a shadow ray; `on` is the patch `x` lies on (it cannot shadow `x`).
    fn direct_at(&self, x: DVec3, n: DVec3, on: Option<u32>) -> f64 {
        let skip: &[u32] = match &on {
            Some(j) => std::slice::from_ref(j),
            None => &[],
        };
        let mut e = 0.0;
        for lum in self.luminaires {
            for (s, share) in lum.sub_sources((lum.position - x).length()) {
                let e_s = lum.illuminance_from_lx(s, share, x, n);
                if e_s > 0.0 && !self.geom.blocked(s, x, skip) {
                    e += e_s;
                }
            }
        }
        e
    }
}

/// The mean of the points' reflected illuminance and its standard error, lx: the points'
/// estimates are independent, so the errors add in quadrature.
pub fn mean_reflected(estimates: &[PointEstimate]) -> (f64, f64) {
    let n = estimates.len().max(1) as f64;
    let mean = estimates.iter().map(|e| e.reflected_lux).sum::<f64>() / n;
    let var: f64 = estimates.iter().map(|e| e.std_error_lx.powi(2)).sum();
    (mean, var.sqrt() / n)
}
