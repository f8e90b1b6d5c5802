//! Brightness histograms and region means: what the histogram gate watches.
//!
//! The gate works on **linear luminance** (cd/m^2), never on tone-mapped 8-bit values: an
//! 8-bit histogram does not move at all for dark early images and its exposure would have to
//! be fixed before the brightness is known. The mean of a region is
//! the plain mean of its pixels' luminance, computed from the pixel values (not from bins), in
//! pixel order, so it is exact and reproducible. The 256-bin histogram is for `histogram.csv`:
//! log-spaced bins over one range ([`Histogram::fixed_range`], five decades below and above
//! the brightest pixel) set once and used for every region, so the columns compare bin by bin.
//! The gate's decision never depends on the bins, so no exposure or range choice can fake a
//! settled image.
//!
//! Regions (all fixed per view, computed once, independent of the radiosities):
//! the whole image; every pixel whose visible surface belongs to a named object (`table`);
//! an image rectangle; and the shadow of one object on another ("the chair's shadow": pixels
//! on the floor from which the segment to the luminaire hits the chair; tested against the
//! chair alone, so the table's shadow is not counted; with several luminaires a pixel is in
//! the shadow when the chair blocks every luminaire, the umbra).

use glam::DVec3;
use thiserror::Error;

use super::raster::{NO_PATCH, Visibility};
use super::shade::Frame;
use crate::mesh::Mesh;

/// What a region selects.
#[derive(Debug, Clone, PartialEq)]
pub enum RegionKind {
    /// Every pixel.
    Image,
    /// Pixels whose visible surface belongs to this object.
    Object(String),
    /// Pixels with x0 <= x < x1 and y0 <= y < y1.
    Rect {
        /// Left, pixels.
        x0: u32,
        /// Top, pixels.
        y0: u32,
        /// Right (exclusive), pixels.
        x1: u32,
        /// Bottom (exclusive), pixels.
        y1: u32,
    },
    /// Pixels on `receiver` from which `caster` blocks every luminaire.
    Shadow {
        /// The object casting the shadow (`chair`).
        caster: String,
        /// The object receiving it (`floor`).
        receiver: String,
    },
}

/// A named region.
#[derive(Debug, Clone, PartialEq)]
pub struct Region {
    /// Name, as in the convergence log's column header.
    pub name: String,
    /// What it selects.
    pub kind: RegionKind,
}

impl Region {
    /// `image`, the whole picture.
    pub fn image() -> Self {
        Region {
            name: "image".into(),
            kind: RegionKind::Image,
        }
    }
    /// All pixels of an object.
    pub fn object(name: &str) -> Self {
        Region {
            name: name.into(),
            kind: RegionKind::Object(name.into()),
        }
    }
    /// `CASTER_shadow`: the shadow of `caster` on `receiver`.
    pub fn shadow(caster: &str, receiver: &str) -> Self {
        Region {
            name: format!("{caster}_shadow"),
            kind: RegionKind::Shadow {
                caster: caster.into(),
                receiver: receiver.into(),
            },
        }
    }
}

/// Why a region cannot be built.
#[derive(Debug, Error, PartialEq)]
pub enum RegionError {
    /// The named object is not in the mesh.
    #[error("region `{region}`: no object named `{object}` in the scene (objects: {known})")]
    UnknownObject {
        /// Region name.
        region: String,
        /// Missing object.
        object: String,
        /// The objects there are.
        known: String,
    },
    /// A rectangle outside the image or empty.
    #[error("region `{0}`: rectangle is empty or outside the image")]
    BadRect(String),
}

/// The pixels of one region (indices, ascending).
#[derive(Debug, Clone, PartialEq)]
pub struct RegionMask {
    /// Region name.
    pub name: String,
    /// Pixel indices, ascending.
    pub pixels: Vec<u32>,
}

fn object_index(mesh: &Mesh, region: &str, name: &str) -> Result<u32, RegionError> {
    mesh.objects
        .iter()
        .position(|o| o == name)
        .map(|i| i as u32)
        .ok_or_else(|| RegionError::UnknownObject {
            region: region.into(),
            object: name.into(),
            known: mesh.objects.join(", "),
        })
}

/// Build the pixel masks of `regions` for one view. `luminaires_m` are the luminaire
/// positions (for shadow regions).
pub fn masks(
    mesh: &Mesh,
    vis: &Visibility,
    regions: &[Region],
    luminaires_m: &[DVec3],
) -> Result<Vec<RegionMask>, RegionError> {
    let obj_of = |i: usize| -> Option<u32> {
        let p = vis.patch[i];
        (p != NO_PATCH).then(|| mesh.patches[p as usize].object)
    };
    let mut out = Vec::with_capacity(regions.len());
    for r in regions {
        let pixels: Vec<u32> = match &r.kind {
            RegionKind::Image => (0..vis.len() as u32).collect(),
            RegionKind::Object(name) => {
                let o = object_index(mesh, &r.name, name)?;
                (0..vis.len())
                    .filter(|&i| obj_of(i) == Some(o))
                    .map(|i| i as u32)
                    .collect()
            }
            RegionKind::Rect { x0, y0, x1, y1 } => {
                if x0 >= x1 || y0 >= y1 || *x1 > vis.width || *y1 > vis.height {
                    return Err(RegionError::BadRect(r.name.clone()));
                }
                let mut v = Vec::new();
                for y in *y0..*y1 {
                    for x in *x0..*x1 {
                        v.push(y * vis.width + x);
                    }
                }
                v
            }
            RegionKind::Shadow { caster, receiver } => {
                let c = object_index(mesh, &r.name, caster)?;
                let rc = object_index(mesh, &r.name, receiver)?;
                let blocker = Blocker::new(mesh, c);
                (0..vis.len())
                    .filter(|&i| {
                        obj_of(i) == Some(rc)
                            && vis.front[i]
                            && !luminaires_m.is_empty()
                            && luminaires_m
                                .iter()
                                .all(|&l| blocker.blocks(vis.point[i], l))
                    })
                    .map(|i| i as u32)
                    .collect()
            }
        };
        out.push(RegionMask {
            name: r.name.clone(),
            pixels,
        });
    }
    Ok(out)
}

/// The triangles of one object, with their bounding box, for shadow segments.
struct Blocker {
    tris: Vec<[DVec3; 3]>,
    lo: DVec3,
    hi: DVec3,
}

impl Blocker {
    fn new(mesh: &Mesh, object: u32) -> Self {
        let mut tris = Vec::new();
        let mut lo = DVec3::splat(f64::INFINITY);
        let mut hi = DVec3::splat(f64::NEG_INFINITY);
        for p in mesh.patches.iter().filter(|p| p.object == object) {
            let v: Vec<DVec3> = p
                .corners
                .iter()
                .map(|&c| mesh.vertices[c as usize])
                .collect();
            for q in &v {
                lo = lo.min(*q);
                hi = hi.max(*q);
            }
            for i in 1..v.len().saturating_sub(1) {
                tris.push([v[0], v[i], v[i + 1]]);
            }
        }
        Blocker { tris, lo, hi }
    }

    /// Whether the open segment a -> b hits a triangle.
    fn blocks(&self, a: DVec3, b: DVec3) -> bool {
        let d = b - a;
        if !segment_hits_box(a, d, self.lo, self.hi) {
            return false;
        }
        self.tris.iter().any(|t| segment_hits_triangle(a, d, t))
    }
}

/// Slab test of the segment a + t d, t in [0, 1], against a box.
fn segment_hits_box(a: DVec3, d: DVec3, lo: DVec3, hi: DVec3) -> bool {
    let (mut t0, mut t1) = (0.0f64, 1.0f64);
    for k in 0..3 {
        if d[k].abs() < 1e-300 {
            if a[k] < lo[k] || a[k] > hi[k] {
                return false;
            }
            continue;
        }
        let (mut u, mut v) = ((lo[k] - a[k]) / d[k], (hi[k] - a[k]) / d[k]);
        if u > v {
            std::mem::swap(&mut u, &mut v);
        }
        t0 = t0.max(u);
        t1 = t1.min(v);
        if t0 > t1 {
            return false;
        }
    }
    true
}

/// Moller-Trumbore for the segment a + t d with t strictly inside (0, 1).
fn segment_hits_triangle(a: DVec3, d: DVec3, t: &[DVec3; 3]) -> bool {
    let e1 = t[1] - t[0];
    let e2 = t[2] - t[0];
    let p = d.cross(e2);
    let det = e1.dot(p);
    if det.abs() < 1e-18 {
        return false;
    }
    let inv = 1.0 / det;
    let s = a - t[0];
    let u = s.dot(p) * inv;
    if !(0.0..=1.0).contains(&u) {
        return false;
    }
    let q = s.cross(e1);
    let v = d.dot(q) * inv;
    if v < 0.0 || u + v > 1.0 {
        return false;
    }
    let tt = e2.dot(q) * inv;
    tt > 1e-9 && tt < 1.0 - 1e-9
}

/// Mean photometric luminance of a region's pixels, cd/m^2 (0 for an empty region).
pub fn mean_luminance(frame: &Frame, mask: &RegionMask) -> f64 {
    if mask.pixels.is_empty() {
        return 0.0;
    }
    let s: f64 = mask
        .pixels
        .iter()
        .map(|&i| frame.luminance(i as usize))
        .sum();
    s / mask.pixels.len() as f64
}

/// Number of histogram bins.
pub const BINS: usize = 256;

/// A 256-bin histogram of luminance on log-spaced bins over a fixed range.
#[derive(Debug, Clone, PartialEq)]
pub struct Histogram {
    /// Lower edge of bin 0, cd/m^2 (bin 0 also holds everything below, black included).
    pub lo_cd_m2: f64,
    /// Upper edge of the last bin, cd/m^2 (the last bin also holds everything above).
    pub hi_cd_m2: f64,
    /// Pixel counts.
    pub counts: Vec<u64>,
}

impl Histogram {
    /// The range for a run, set once from a reference frame: from 1e-3 times its brightest
    /// pixel to 10 times it (five decades), so brighter frames of the same run stay inside.
    pub fn fixed_range(frame: &Frame) -> (f64, f64) {
        let mx = (0..frame.luminance_cd_m2.len())
            .map(|i| frame.luminance(i))
            .fold(0.0f64, f64::max);
        let mx = if mx > 0.0 { mx } else { 1.0 };
        (mx * 1e-3, mx * 10.0)
    }

    /// The histogram of a region's pixels over [lo, hi].
    pub fn of(frame: &Frame, mask: &RegionMask, (lo, hi): (f64, f64)) -> Self {
        let mut counts = vec![0u64; BINS];
        let span = (hi / lo).ln();
        for &i in &mask.pixels {
            let l = frame.luminance(i as usize);
            let b = if l <= lo {
                0
            } else {
                (((l / lo).ln() / span * BINS as f64).floor() as usize).min(BINS - 1)
            };
            counts[b] += 1;
        }
        Histogram {
            lo_cd_m2: lo,
            hi_cd_m2: hi,
            counts,
        }
    }

    /// Lower edge of bin `b`, cd/m^2.
    pub fn edge(&self, b: usize) -> f64 {
        self.lo_cd_m2 * (self.hi_cd_m2 / self.lo_cd_m2).powf(b as f64 / BINS as f64)
    }
}
