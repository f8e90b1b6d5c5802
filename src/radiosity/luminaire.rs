//! A luminaire placed in a scene: a distribution, a position, an orientation, a dimmer.

use std::sync::Arc;

use glam::{DMat3, DVec3};

use super::form_factor::gauss_legendre;
use crate::photometry::{IntensityModel, LuminousShape};

/// Below this many opening sizes a luminaire is split into sub-sources (the five-times rule:
/// the point-source law errs by about 1% at five times the opening's size).
pub const FIVE_TIMES: f64 = 5.0;
/// At most this many sub-sources per axis of the opening.
const MAX_SPLIT: usize = 16;
/// At most this many sub-sources in all: nearer than the five-times rule can then honour,
/// the cells grow (equally on every axis) until the grid fits. The near field of a real
/// luminaire is not what its far-field distribution says anyway, and the direct stage's
/// cost is proportional to this count for every receiver that sees the grid.
pub const MAX_SUB_SOURCES: usize = 64;

/// The outline of the luminous opening across its height, which decides which cells of
/// the sub-source grid lie inside it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum OpeningKind {
    /// A rectangle or a box: every cell.
    Rectangular,
    /// An ellipse or a vertical (elliptic) cylinder: cells whose centre is inside the
    /// ellipse.
    Elliptic,
    /// An ellipsoid: cells whose centre is inside it.
    Ellipsoidal,
}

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
    /// Height of the luminous opening (along the luminaire's z), m: a box, cylinder or
    /// ellipsoid emits from its sides too; 0 for a flat opening.
    pub opening_height_m: f64,
    /// Which cells of the sub-source grid lie inside the opening.
    pub opening_kind: OpeningKind,
}

impl std::fmt::Debug for Luminaire {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Luminaire")
            .field("name", &self.model.info().name)
            .field("position", &self.position)
            .field("rotation", &self.rotation)
            .field("flux_scale", &self.flux_scale)
            .field("opening_m", &self.opening_m)
            .field("opening_height_m", &self.opening_height_m)
            .field("opening_kind", &self.opening_kind)
            .finish()
    }
}

impl Luminaire {
    /// A luminaire with the opening its file declares (its photometric centre at the
    /// centre of the opening's bounding box, as LM-63 and EULUMDAT place it).
    pub fn new(
        model: Arc<dyn IntensityModel>,
        position: DVec3,
        rotation: DMat3,
        flux_scale: f64,
    ) -> Self {
        let shape = &model.info().luminous_shape;
        let (l, w, h) = shape.extent_m();
        let opening_kind = match shape {
            LuminousShape::Ellipse { .. } | LuminousShape::VerticalCylinder { .. } => {
                OpeningKind::Elliptic
            }
            LuminousShape::Ellipsoid { .. } => OpeningKind::Ellipsoidal,
            _ => OpeningKind::Rectangular,
        };
        let size = |x: f64| if x.is_finite() { x.max(0.0) } else { 0.0 };
        Luminaire {
            model,
            position,
            rotation,
            flux_scale,
            opening_m: (size(l), size(w)),
            opening_height_m: size(h),
            opening_kind,
        }
    }

    /// Intensity in cd towards a world direction (any length), dimming applied.
    pub fn intensity_toward_cd(&self, dir: DVec3) -> f64 {
        let local = self.rotation.transpose() * dir;
        self.model.intensity_toward_cd(local.x, local.y, local.z) * self.flux_scale
    }

    /// Illuminance, lx, at `p` (unit normal `n`) from `share` of this luminaire's
    /// intensity emitted at `s` (a sub-source or the photometric centre): the point-source
    /// law `I cos / d²`, 0 where `p` faces away or the luminaire sends nothing. No
    /// visibility: callers cast their own shadow rays.
    pub fn illuminance_from_lx(&self, s: DVec3, share: f64, p: DVec3, n: DVec3) -> f64 {
        let to_src = s - p;
        let d2 = to_src.length_squared();
        if d2 <= 0.0 {
            return 0.0;
        }
        let cos = n.dot(to_src) / d2.sqrt();
        if cos <= 0.0 {
            return 0.0;
        }
        let i_cd = self.intensity_toward_cd(-to_src) * share;
        if i_cd <= 0.0 {
            return 0.0;
        }
        i_cd * cos / d2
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
    /// nearer than five times its opening, the grid of [`Luminaire::grid_counts`] over
    /// the opening (length, width and height), each with an equal share of the intensity.
    /// Returns (position, share); the shares sum to 1.
    ///
    /// This is the rule for one receiving point (grid points, mesh refinement). The direct
    /// stage's patch fluxes use one grid per luminaire and hemisphere instead, so that
    /// every patch sees the same emitter and the fluxes add up to what it emits.
    pub fn sub_sources(&self, distance_m: f64) -> Vec<(DVec3, f64)> {
        self.sub_source_grid(self.grid_counts(distance_m))
    }

    /// Cells per axis (length, width, height) for receivers `distance_m` away: cells no
    /// larger than `distance_m / FIVE_TIMES`, at most `MAX_SPLIT` per axis and
    /// [`MAX_SUB_SOURCES`] in all (the cells then grow alike on every axis until they
    /// fit). An axis of zero size gets one cell.
    pub fn grid_counts(&self, distance_m: f64) -> [usize; 3] {
        let sizes = self.opening_sizes_m();
        let counts_for = |cell: f64| -> [usize; 3] {
            sizes.map(|s| {
                if s <= 0.0 || cell.is_nan() || cell >= s {
                    1
                } else {
                    ((s / cell).ceil() as usize).clamp(1, MAX_SPLIT)
                }
            })
        };
        let mut cell = distance_m.max(0.0) / FIVE_TIMES;
        let largest = sizes.iter().fold(0.0f64, |a, &b| a.max(b));
        if largest <= 0.0 {
            return [1, 1, 1];
        }
        // Never finer than MAX_SPLIT cells on the largest axis.
        cell = cell.max(largest / MAX_SPLIT as f64);
        loop {
            let n = counts_for(cell);
            if n[0] * n[1] * n[2] <= MAX_SUB_SOURCES {
                return n;
            }
            cell *= 1.03;
        }
    }

    /// The centres of an `n[0] × n[1] × n[2]` grid of cells over the opening's bounding
    /// box (luminaire frame: length along C0, width along C90, height along z, centred on
    /// the photometric centre), keeping the cells whose centre lies inside the opening's
    /// outline; each kept cell has an equal share. Returns (world position, share).
    pub fn sub_source_grid(&self, n: [usize; 3]) -> Vec<(DVec3, f64)> {
        let n = n.map(|k| k.max(1));
        if n == [1, 1, 1] {
            return vec![(self.position, 1.0)];
        }
        let sizes = self.opening_sizes_m();
        let at = |k: usize, axis: usize| ((k as f64 + 0.5) / n[axis] as f64 - 0.5) * sizes[axis];
        let half = |axis: usize| 0.5 * sizes[axis];
        let inside = |x: f64, y: f64, z: f64| -> bool {
            let q = |v: f64, axis: usize| {
                if half(axis) > 0.0 {
                    (v / half(axis)).powi(2)
                } else {
                    0.0
                }
            };
            match self.opening_kind {
                OpeningKind::Rectangular => true,
                OpeningKind::Elliptic => q(x, 0) + q(y, 1) <= 1.0,
                OpeningKind::Ellipsoidal => q(x, 0) + q(y, 1) + q(z, 2) <= 1.0,
            }
        };
        let mut local = Vec::with_capacity(n[0] * n[1] * n[2]);
        for c in 0..n[2] {
            for a in 0..n[0] {
                for b in 0..n[1] {
                    let (x, y, z) = (at(a, 0), at(b, 1), at(c, 2));
                    if inside(x, y, z) {
                        local.push(DVec3::new(x, y, z));
                    }
                }
            }
        }
        if local.is_empty() {
            return vec![(self.position, 1.0)];
        }
        let share = 1.0 / local.len() as f64;
        local
            .into_iter()
            .map(|v| (self.position + self.rotation * v, share))
            .collect()
    }

    /// The opening's bounding box in the luminaire's frame: length (along C0), width
    /// (along C90) and height, m.
    pub fn opening_sizes_m(&self) -> [f64; 3] {
        [self.opening_m.0, self.opening_m.1, self.opening_height_m]
    }

    /// The largest side of the opening, m.
    pub fn opening_size_m(&self) -> f64 {
        self.opening_m
            .0
            .max(self.opening_m.1)
            .max(self.opening_height_m)
    }
}
