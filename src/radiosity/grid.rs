//! Illuminance on calculation grids: direct from the luminaires to the output's tolerance
//! ([`super::direct_points`]; on the office of issue 9 within 0.07 % RMS of a brute-force
//! integral, where the conserving stage's point rule was 0.5 % RMS and 0.36 % low) plus
//! the light reflected by every patch, `E_ind(p) = Σ_j M_j F(p → j) V(p, j)`.
//!
//! `F(p → j)` is Lambert's contour formula near the patch and Gauss points on it farther
//! away (the same switches as the patch-to-patch kernels); visibility rays are cast only
//! when an occluder comes near the segment from the point to the patch. On meshes the
//! solver treats hierarchically, far and dim patches are taken a node at a time.

use glam::DVec3;
use rayon::prelude::*;

use super::direct_points::illuminance_within;
use super::form_factor::{FAR_RATIO, FAR2_RATIO, point_to_polygon, sample_points};
use super::geometry::Geometry;
use super::hierarchy::DEFAULT_TOLERANCE;
use super::hierarchy::points::{NodeExitance, reflected_at};
use super::hierarchy::tree::Tree;
use super::luminaire::Luminaire;
use super::result::{Radiosity, luminous};
use super::solve::DENSE_MAX_PATCHES;

/// One grid point's result.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GridValue {
    /// Where, m.
    pub position: DVec3,
    /// Total illuminance, lx.
    pub lux: f64,
    /// Its direct part, lx.
    pub direct_lux: f64,
    /// The point lies inside a solid object (a grid at 0.75 m through a chair's backrest):
    /// it gets 0 lx and is left out of [`stats`].
    pub inside: bool,
}

/// Illuminance at `points`, all with unit normal `normal`, and the rays cast. Above
/// [`DENSE_MAX_PATCHES`] the reflected part is gathered through the patch trees
/// ([`crate::radiosity::hierarchy::points`]) at the default tolerance, as the solve's
/// couplings are.
pub fn illuminance(
    geom: &Geometry,
    luminaires: &[Luminaire],
    rad: &Radiosity,
    points: &[DVec3],
    normal: DVec3,
) -> (Vec<GridValue>, u64) {
    illuminance_with(geom, luminaires, rad, points, normal, DEFAULT_TOLERANCE)
}

/// [`illuminance`] with the hierarchy's tolerance τ (`solve --tolerance`), which both
/// parts are held to: the direct part by the budgeted point rule
/// ([`super::direct_points`]), the reflected part through the patch trees. For several
/// grids of one solve, [`GridLight`] builds what they share once.
pub fn illuminance_with(
    geom: &Geometry,
    luminaires: &[Luminaire],
    rad: &Radiosity,
    points: &[DVec3],
    normal: DVec3,
    tolerance: f64,
) -> (Vec<GridValue>, u64) {
    GridLight::new(geom, luminaires, rad, tolerance).illuminance(points, normal)
}

/// What every grid of one solve shares: the luminaires with their intensity bounds, the
/// patches' luminous exitance and, above [`DENSE_MAX_PATCHES`], the patch tree with its
/// node sums (0.3 s on the 155k-patch office, which each grid rebuilt).
pub struct GridLight<'a> {
    geom: &'a Geometry,
    sources: Vec<super::direct_budget::Source<'a>>,
    m_lum: Vec<f64>,
    tree: Option<(Tree, NodeExitance)>,
    tolerance: f64,
}

impl<'a> GridLight<'a> {
    /// The light of the solve `rad` in `geom` from `luminaires`, for grids at the
    /// hierarchy's tolerance `tolerance`.
    pub fn new(
        geom: &'a Geometry,
        luminaires: &'a [Luminaire],
        rad: &Radiosity,
        tolerance: f64,
    ) -> Self {
        let m_lum: Vec<f64> = rad.exitance.iter().map(luminous).collect();
        let tree = (geom.len() > DENSE_MAX_PATCHES).then(|| {
            let tree = Tree::new(geom);
            let ex = NodeExitance::new(&tree, geom, &m_lum);
            (tree, ex)
        });
        GridLight {
            geom,
            sources: super::direct_budget::sources(luminaires),
            m_lum,
            tree,
            tolerance,
        }
    }

    /// Illuminance at `points`, all with unit normal `normal`, and the rays cast.
    pub fn illuminance(&self, points: &[DVec3], normal: DVec3) -> (Vec<GridValue>, u64) {
        let out: Vec<(GridValue, u64)> = points.par_iter().map(|&p| self.at(p, normal)).collect();
        let rays = out.iter().map(|x| x.1).sum();
        (out.into_iter().map(|x| x.0).collect(), rays)
    }

    /// One point's value and rays.
    fn at(&self, p: DVec3, normal: DVec3) -> (GridValue, u64) {
        let (geom, tolerance) = (self.geom, self.tolerance);
        if inside_solid(geom, p) {
            let zero = GridValue {
                position: p,
                lux: 0.0,
                direct_lux: 0.0,
                inside: true,
            };
            return (zero, INSIDE_PROBES.len() as u64);
        }
        let (direct_lux, rays) = illuminance_within(geom, &self.sources, p, normal, &[], tolerance);
        let leaf = |j: usize| patch_share(geom, &self.m_lum, p, normal, j);
        let (ind, more) = match &self.tree {
            Some((tree, ex)) => reflected_at(geom, tree, ex, tolerance, p, normal, &leaf),
            None => (0..geom.len()).fold((0.0, 0), |(e, r), j| {
                let (de, dr) = leaf(j);
                (e + de, r + dr)
            }),
        };
        (
            GridValue {
                position: p,
                lux: direct_lux + ind,
                direct_lux,
                inside: false,
            },
            rays + more + INSIDE_PROBES.len() as u64 * u64::from(geom.bvh.is_some()),
        )
    }
}

/// Directions probed by [`inside_solid`].
const INSIDE_PROBES: [DVec3; 3] = [DVec3::Z, DVec3::NEG_Z, DVec3::X];

/// Whether `p` is inside a solid: along each probe direction the first surface met is
/// seen from behind. Three directions must agree, so a point on a surface (the workplane
/// on a table top) or beside an open OBJ shell is not taken for inside.
pub fn inside_solid(geom: &Geometry, p: DVec3) -> bool {
    let Some(bvh) = &geom.bvh else {
        return false;
    };
    let reach = 2.0 * geom.scene_size_m.max(1e-300);
    INSIDE_PROBES.iter().all(|&dir| {
        bvh.intersect(p, dir, reach)
            .is_some_and(|(_, patch)| geom.normals[patch as usize].dot(dir) > 0.0)
    })
}

/// Illuminance at `p` (normal `normal`) from patch `j`'s luminous exitance `m_lum[j]`,
/// exactly (occlusion sampled by rays), and the rays cast.
pub fn patch_share(
    geom: &Geometry,
    m_lum: &[f64],
    p: DVec3,
    normal: DVec3,
    j: usize,
) -> (f64, u64) {
    if m_lum[j] <= 0.0 {
        return (0.0, 0);
    }
    let (c, nj, size) = (geom.centroids[j], geom.normals[j], geom.diameters_m[j]);
    // Behind the patch, or in its plane: a point on the table top (a workplane at the
    // table's height) gets no light from the table top itself. Rounding puts such a point
    // a few ulps off the plane, where the contour formula would see the patch edge-on
    // from inside and return up to 1.
    if nj.dot(p - c) <= 1e-12 * geom.scene_size_m.max(1e-300) {
        return (0.0, 0);
    }
    let d = (c - p).length();
    let f = if d > FAR_RATIO * size {
        let m = if d > FAR2_RATIO * size { 2 } else { 3 };
        sample_points(&geom.polys[j], m)
            .iter()
            .map(|&(q, w)| {
                let v = q - p;
                let r2 = v.length_squared();
                let (ca, cb) = (normal.dot(v), -nj.dot(v));
                if ca > 0.0 && cb > 0.0 {
                    w * ca * cb / (std::f64::consts::PI * r2 * r2)
                } else {
                    0.0
                }
            })
            .sum()
    } else {
        point_to_polygon(p, normal, &geom.polys[j])
    };
    if f <= 0.0 {
        return (0.0, 0);
    }
    let mut vis = 1.0;
    let mut rays = 0;
    if let Some(bvh) = &geom.bvh
        && bvh.near_segment(p, c, 0.5 * size, &[j as u32])
    {
        let pts = sample_points(&geom.polys[j], 2);
        let open = pts
            .iter()
            .filter(|(q, _)| !bvh.occluded(p, *q, &[j as u32]))
            .count();
        rays = pts.len() as u64;
        vis = open as f64 / pts.len() as f64;
    }
    (m_lum[j] * f * vis, rays)
}

/// Average, minimum, maximum and uniformity (min / average) of grid values, lx, over the
/// points not inside solids.
pub fn stats(values: &[GridValue]) -> (f64, f64, f64, f64) {
    let values: Vec<GridValue> = values.iter().filter(|v| !v.inside).copied().collect();
    let values = &values[..];
    if values.is_empty() {
        return (0.0, 0.0, 0.0, 0.0);
    }
    let sum: f64 = values.iter().map(|v| v.lux).sum();
    let avg = sum / values.len() as f64;
    let min = values.iter().map(|v| v.lux).fold(f64::INFINITY, f64::min);
    let max = values
        .iter()
        .map(|v| v.lux)
        .fold(f64::NEG_INFINITY, f64::max);
    let u = if avg > 0.0 { min / avg } else { 0.0 };
    (avg, min, max, u)
}
