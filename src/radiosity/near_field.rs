//! Sub-sources for receivers nearer a luminaire than its capped sub-source grid serves.
//!
//! The point-source law errs by about `LAW (c/d)²` for a cell of size c at d, so the
//! budgeted stage splits the opening into a grid of sub-sources as fine as a receiver's
//! budget asks. That grid is capped at [`super::luminaire::MAX_SUB_SOURCES`]: a ceiling
//! 5 cm over a 0.53 m disc gets cells of 6.6 cm, so each ceiling patch sees the nearest
//! cells as point sources. The patches over the table-chair room's downlight read 1,038
//! lx at one budget and 406 at another: the aliasing of two grids.
//!
//! A receiver the capped grid cannot serve within its budget splits the grid's cells
//! where they are near it: a cell whose law error `LAW (c/d)²` at its own distance d
//! exceeds the budget is split in two along each axis of the opening, up to
//! [`MAX_LEVELS`] times, its share of the intensity divided among its children. The far
//! cells stay whole, so a receiver pays for the few cells under it, not for a fine grid
//! over the whole opening.

use glam::DVec3;

use super::direct_budget::{LAW, Source};

/// Splits of a cell of the capped grid at most (cells 2^-6 of its size).
pub const MAX_LEVELS: u32 = 6;

/// Whether the sub-source grid `counts` is capped: its cells come out larger than
/// `cell_m` on some axis, so the five-times rule does not hold at that distance.
pub(super) fn grid_is_capped(src: &Source, counts: [usize; 3], cell_m: f64) -> bool {
    sizes(src)
        .iter()
        .zip(counts)
        .any(|(&s, n)| s / n.max(1) as f64 > cell_m * (1.0 + 1e-9))
}

fn sizes(src: &Source) -> [f64; 3] {
    let lum = src.lum;
    [lum.opening_m.0, lum.opening_m.1, lum.opening_height_m]
}

/// The sub-sources (position, share) for a receiver at `at` of radius `radius_m`: the
/// grid `counts` with its cells split where their law error exceeds `rel`.
pub(super) fn sub_sources(
    src: &Source,
    counts: [usize; 3],
    at: DVec3,
    radius_m: f64,
    rel: f64,
) -> Vec<(DVec3, f64)> {
    let s = sizes(src);
    let cell = [0, 1, 2].map(|k| s[k] / counts[k].max(1) as f64);
    let mut out = Vec::new();
    for (centre, share) in src.lum.sub_source_grid(counts) {
        let c = Cell {
            centre,
            size: cell,
            share,
            level: 0,
        };
        split(src, c, at, radius_m, rel, &mut out);
    }
    out
}

/// A cell of the opening: world centre, local sizes, share of the intensity, level.
#[derive(Debug, Clone, Copy)]
struct Cell {
    centre: DVec3,
    size: [f64; 3],
    share: f64,
    level: u32,
}

fn split(src: &Source, c: Cell, at: DVec3, radius_m: f64, rel: f64, out: &mut Vec<(DVec3, f64)>) {
    let half_diag = 0.5 * (c.size[0].powi(2) + c.size[1].powi(2) + c.size[2].powi(2)).sqrt();
    let largest = c.size.iter().fold(0.0f64, |a, &b| a.max(b));
    let d = (c.centre - at).length() - radius_m - half_diag;
    let fine = d > 0.0 && LAW * (largest / d).powi(2) <= rel;
    if fine || c.level >= MAX_LEVELS || largest <= 0.0 {
        out.push((c.centre, c.share));
        return;
    }
    let axes: Vec<usize> = (0..3).filter(|&k| c.size[k] > 0.0).collect();
    let children = 1usize << axes.len();
    let rot = src.lum.rotation;
    for m in 0..children {
        let mut offset = DVec3::ZERO;
        let mut size = c.size;
        for (bit, &k) in axes.iter().enumerate() {
            let sign = if m >> bit & 1 == 1 { 0.25 } else { -0.25 };
            offset[k] = sign * c.size[k];
            size[k] = 0.5 * c.size[k];
        }
        let child = Cell {
            centre: c.centre + rot * offset,
            size,
            share: c.share / children as f64,
            level: c.level + 1,
        };
        split(src, child, at, radius_m, rel, out);
    }
}
