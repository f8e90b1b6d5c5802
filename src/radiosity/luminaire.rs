//! A luminaire placed in a scene: a distribution, a position, an orientation, a dimmer.

use std::sync::Arc;

use glam::{DMat3, DVec3};

use super::form_factor::gauss_legendre;
use crate::photometry::{IntensityModel, direction_to_c_gamma};

/// Below this many opening sizes a luminaire is split into sub-sources (the five-times rule:
/// the point-source law errs by about 1% at five times the opening's size).
pub const FIVE_TIMES: f64 = 5.0;
/// At most this many sub-sources per axis of the opening.
const MAX_SPLIT: usize = 16;

/// A luminaire in the scene.
#[derive(Clone)]
pub struct Luminaire {
    /// The intensity distribution, in the luminaire's frame.
    pub model: Arc<dyn IntensityModel>,
    /// Photometric centre, m.
    pub position: DVec3,
    /// Luminaire frame (x = C0, y = C90, z = up, gamma 0 = -z) to world.
    pub rotation: DMat3,
    /// Multiplies every intensity (dimming).
    pub flux_scale: f64,
    /// Luminous opening (length along C0, width along C90), m; (0, 0) for a point.
    pub opening_m: (f64, f64),
}

impl std::fmt::Debug for Luminaire {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Luminaire")
            .field("name", &self.model.info().name)
            .field("position", &self.position)
            .field("rotation", &self.rotation)
            .field("flux_scale", &self.flux_scale)
            .field("opening_m", &self.opening_m)
            .finish()
    }
}

impl Luminaire {
    /// A luminaire with the opening its file declares.
    pub fn new(
        model: Arc<dyn IntensityModel>,
        position: DVec3,
        rotation: DMat3,
        flux_scale: f64,
    ) -> Self {
        let (l, w, _) = model.info().luminous_shape.extent_m();
        Luminaire {
            model,
            position,
            rotation,
            flux_scale,
            opening_m: (l.max(0.0), w.max(0.0)),
        }
    }

    /// Intensity in cd towards a world direction (any length), dimming applied.
    pub fn intensity_toward_cd(&self, dir: DVec3) -> f64 {
        let local = self.rotation.transpose() * dir;
        let (c, g) = direction_to_c_gamma(local.x, local.y, local.z);
        self.model.intensity_cd(c, g) * self.flux_scale
    }

    /// Total flux in lm: Gauss quadrature of I dΩ over the sphere (gamma in 5° zones of
    /// 4 points, C in 5° sectors of 2 points), dimming applied.
    pub fn flux_lm(&self) -> f64 {
        let g4 = gauss_legendre(4);
        let g2 = gauss_legendre(2);
        let mut total = 0.0;
        for zone in 0..36 {
            for &(x, w) in g4 {
                let gamma = (zone as f64 + x) * 5.0;
                let sin = gamma.to_radians().sin();
                let mut ring = 0.0;
                for sector in 0..72 {
                    for &(y, v) in g2 {
                        let c = (sector as f64 + y) * 5.0;
                        ring += v * self.model.intensity_cd(c, gamma);
                    }
                }
                total += w * sin * ring;
            }
        }
        let step = 5f64.to_radians();
        total * step * step * self.flux_scale
    }

    /// The point sources that stand for this luminaire seen from `distance_m`: itself, or,
    /// nearer than five times its opening, a grid over the opening (in the luminaire's
    /// C0/C90 plane), each with an equal share of the intensity. Returns (position,
    /// share).
    pub fn sub_sources(&self, distance_m: f64) -> Vec<(DVec3, f64)> {
        let (l, w) = self.opening_m;
        let split = |size: f64| -> usize {
            if size <= 0.0 || distance_m >= FIVE_TIMES * size {
                1
            } else {
                ((FIVE_TIMES * size / distance_m.max(1e-12)).ceil() as usize).clamp(1, MAX_SPLIT)
            }
        };
        let (nl, nw) = (split(l), split(w));
        if nl == 1 && nw == 1 {
            return vec![(self.position, 1.0)];
        }
        let share = 1.0 / (nl * nw) as f64;
        let mut out = Vec::with_capacity(nl * nw);
        for a in 0..nl {
            for b in 0..nw {
                let x = ((a as f64 + 0.5) / nl as f64 - 0.5) * l;
                let y = ((b as f64 + 0.5) / nw as f64 - 0.5) * w;
                out.push((self.position + self.rotation * DVec3::new(x, y, 0.0), share));
            }
        }
        out
    }

    /// The largest side of the opening, m.
    pub fn opening_size_m(&self) -> f64 {
        self.opening_m.0.max(self.opening_m.1)
    }
}
