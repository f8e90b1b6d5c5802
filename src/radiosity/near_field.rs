//! Sub-sources for receivers nearer a luminaire than its capped sub-source grid serves.
//!
//! The point-source law errs by about `LAW (c/d)²` for a cell of size c at d, so the
//! budgeted stage splits the opening into a grid of sub-sources as fine as a receiver's
//! budget asks. That grid is capped at [`super::luminaire::MAX_SUB_SOURCES`]: a ceiling
//! 5 cm over a 0.53 m disc gets cells of 6.6 cm, so each ceiling patch sees the nearest
//! cells as point sources. The patches over the table-chair room's downlight read 1,038
//! lx at one budget and 406 at another: the aliasing of two grids.
//!
//! A receiver nearer than five times the capped grid's cells splits the cells near it:
//! the cell of largest law error, `LAW (c/d)²` at its own distance d times its estimated
//! light there, is halved along each axis of the opening (its share of the intensity
//! divided among its children), until the errors sum to a quarter of the receiver's
//! budget or [`MAX_SUB_SOURCES_NEAR`] cells are made, up to [`MAX_LEVELS`] times per cell. The far
//! cells stay whole, so a receiver pays for the few cells under it, not for a fine grid
//! over the whole opening, and a cell that sends it nothing is never split. The cap
//! leaves about 1.3 % on a ceiling 5 cm over a 0.6 m opening (tests/direct_near.rs).

use std::cmp::Ordering;
use std::collections::BinaryHeap;

use glam::DVec3;

use super::direct_budget::{LAW, Source};
use super::luminaire::FIVE_TIMES;

/// Splits of a cell of the capped grid at most (cells 2^-6 of its size).
pub const MAX_LEVELS: u32 = 6;

/// Whether a receiver `near_m` from the opening, which asked for cells of `cell_m`, needs
/// the near cells split: the grid `counts` is capped (its cells come out larger than
/// asked) and the receiver is nearer than five times its cells, where the law errs by
/// more than 1 %. Farther receivers keep the capped grid, whose error then exceeds a
/// tight budget by less than that (splitting there cost thousands of sub-sources per
/// patch on every wall at τ = 1e-3).
pub(super) fn needed(src: &Source, counts: [usize; 3], cell_m: f64, near_m: f64) -> bool {
    let got = src
        .lum
        .opening_sizes_m()
        .iter()
        .zip(counts)
        .map(|(&s, n)| s / n.max(1) as f64)
        .fold(0.0f64, f64::max);
    got > cell_m * (1.0 + 1e-9) && near_m < FIVE_TIMES * got
}

/// The sub-sources (position, share) for the receiver `rx`: the grid `counts` with the
/// cells of largest law error split first (each cell's error `LAW (c/d)²` times its
/// estimated contribution `share I / d²`), until the errors sum to [`MODEL_SHARE`] of
/// `rel` of the estimated total or [`MAX_SUB_SOURCES_NEAR`] cells are made. A cell at
/// [`MAX_LEVELS`] is set aside and the others are still split (the cell of largest error
/// once stopped them all).
pub(super) fn sub_sources(
    src: &Source,
    counts: [usize; 3],
    rx: NearReceiver,
    rel: f64,
) -> Vec<(DVec3, f64)> {
    let s = src.lum.opening_sizes_m();
    let size = [0, 1, 2].map(|k| s[k] / counts[k].max(1) as f64);
    let mut heap = BinaryHeap::new();
    let (mut total, mut error) = (0.0, 0.0);
    let mut seq = 0u64;
    let mut push = |heap: &mut BinaryHeap<Queued>, c: Cell, total: &mut f64, error: &mut f64| {
        let q = judge(src, c, rx);
        *total += q.light;
        *error += q.error;
        seq += 1;
        heap.push(Queued { q, seq });
    };
    for (centre, share) in src.lum.sub_source_grid(counts) {
        let c = Cell {
            centre,
            size,
            share,
            level: 0,
        };
        push(&mut heap, c, &mut total, &mut error);
    }
    let mut done = Vec::new();
    while error > MODEL_SHARE * rel * total && heap.len() + done.len() < MAX_SUB_SOURCES_NEAR {
        let Some(top) = heap.pop() else {
            break;
        };
        if top.q.cell.level >= MAX_LEVELS || top.q.error <= 0.0 {
            done.push(top);
            continue;
        }
        total -= top.q.light;
        error -= top.q.error;
        for child in children(src, top.q.cell) {
            push(&mut heap, child, &mut total, &mut error);
        }
    }
    let mut cells: Vec<(u64, DVec3, f64)> = heap
        .into_iter()
        .chain(done)
        .map(|x| (x.seq, x.q.cell.centre, x.q.cell.share))
        .collect();
    // In the order the cells were made, whatever the heap's layout.
    cells.sort_by_key(|x| x.0);
    cells.into_iter().map(|(_, c, s)| (c, s)).collect()
}

/// A cell with its estimated light and law error at the receiver (same unit, any scale).
#[derive(Debug, Clone, Copy)]
struct Judged {
    cell: Cell,
    light: f64,
    error: f64,
}

/// A near receiver: a patch (its centroid, the radius of a sphere around it and its plane's
/// normal) or a point (radius 0).
#[derive(Debug, Clone, Copy)]
pub(super) struct NearReceiver {
    pub at: DVec3,
    pub radius_m: f64,
    pub normal: DVec3,
}

fn judge(src: &Source, cell: Cell, rx: NearReceiver) -> Judged {
    let half_diag =
        0.5 * (cell.size[0].powi(2) + cell.size[1].powi(2) + cell.size[2].powi(2)).sqrt();
    let largest = cell.size.iter().fold(0.0f64, |a, &b| a.max(b));
    let to = rx.at - cell.centre;
    // The law's error is set by how near the cell comes to the receiver's points, which
    // all lie in its plane: a patch wider than its height over the opening does not bring
    // its sphere's rim down to the cells under it (measured from the sphere, every cell
    // under a 3 cm ceiling patch 2 cm over the opening was taken as touching it).
    let rot = src.lum.rotation;
    let half_along_normal: f64 = (0..3)
        .map(|k| 0.5 * cell.size[k] * rx.normal.dot(rot.col(k)).abs())
        .sum();
    let to_plane = rx.normal.dot(to).abs() - half_along_normal;
    let to_sphere = to.length() - rx.radius_m - half_diag;
    let d = to_sphere.max(to_plane).max(1e-3 * largest.max(1e-6));
    let light = cell.share * src.lum.intensity_toward_cd(to) / (d * d);
    let law = (LAW * (largest / d).powi(2)).min(1.0);
    Judged {
        cell,
        light,
        error: light * law,
    }
}

/// A judged cell in the queue: largest error first, then the earlier made.
#[derive(Debug, Clone, Copy)]
struct Queued {
    q: Judged,
    seq: u64,
}

impl PartialEq for Queued {
    fn eq(&self, other: &Self) -> bool {
        self.cmp(other) == Ordering::Equal
    }
}
impl Eq for Queued {}
impl PartialOrd for Queued {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}
impl Ord for Queued {
    fn cmp(&self, other: &Self) -> Ordering {
        self.q
            .error
            .total_cmp(&other.q.error)
            .then(other.seq.cmp(&self.seq))
    }
}

/// A cell of the opening: world centre, local sizes, share of the intensity, level.
#[derive(Debug, Clone, Copy)]
struct Cell {
    centre: DVec3,
    size: [f64; 3],
    share: f64,
    level: u32,
}

/// The cell halved along each axis of the opening that has a size.
fn children(src: &Source, c: Cell) -> Vec<Cell> {
    let axes: Vec<usize> = (0..3).filter(|&k| c.size[k] > 0.0).collect();
    let n = 1usize << axes.len();
    let rot = src.lum.rotation;
    (0..n)
        .map(|m| {
            let mut offset = DVec3::ZERO;
            let mut size = c.size;
            for (bit, &k) in axes.iter().enumerate() {
                let sign = if m >> bit & 1 == 1 { 0.25 } else { -0.25 };
                offset[k] = sign * c.size[k];
                size[k] = 0.5 * c.size[k];
            }
            Cell {
                centre: c.centre + rot * offset,
                size,
                share: c.share / n as f64,
                level: c.level + 1,
            }
        })
        .collect()
}

/// The law's model understates a cell's error where the receiver sees the opening
/// obliquely (points beyond its edge, tests/direct_near.rs): the cells are split until
/// the model's errors sum to this part of the budget.
const MODEL_SHARE: f64 = 0.25;

/// Sub-sources for one near receiver at most.
pub const MAX_SUB_SOURCES_NEAR: usize = 128;
