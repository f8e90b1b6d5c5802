//! Hierarchical radiosity: couplings between groups of patches instead of every pair.
//!
//! The dense matrix costs n² kernels and, in a furnished room, n² visibility tests; at 10k
//! patches that is 50 million pairs. Most of them carry almost nothing each: a patch of
//! the far wall and a patch of the floor exchange the same light, to a fraction of a
//! percent, as their neighbours do. Following Hanrahan, Salzman and Aupperle (1991), the
//! patches of each planar group form a binary [`tree`], and [`links`] couples nodes at the
//! coarsest level whose transfer is accurate enough ("BF refinement"): the link count grows
//! about linearly with n rather than as n².
//!
//! The operator is `Ĝ = Wᵀ L W`: `W` pulls patch exitance up to the nodes (its flux and
//! first moment), `L` moves light along the links (each link both ways with one coupling
//! and the kernel's gradient), and `Wᵀ` pushes each node's irradiance down to its patches,
//! evaluated at each patch's own centroid to first order. With `L` symmetric, `Ĝ` is
//! symmetric, so the conjugate-gradient solver runs on it unchanged. Every pair of patches
//! is covered by exactly one link, and a link between two leaves is the dense matrix's own
//! entry, so as the tolerance goes to 0 the hierarchy becomes the dense matrix.
//!
//! The price is the approximation of the node kernels: the solution differs from the dense
//! one by about 0.2 % at the default tolerance (measured by `cargo bench --bench
//! radiosity`, the `true_err` column). Their row sums are off by a few 0.1 %; in a box room
//! a symmetric scaling holds them to the enclosure's exact closure (`hold_closure`), so a
//! stiff room neither gains nor loses light. The energy balance is computed from the
//! operator actually used.

pub mod links;
pub mod points;
pub mod tree;

use glam::DVec3;
use rayon::prelude::*;

use super::form_factor::point_to_polygon;
use super::geometry::Geometry;
use super::result::luminous;
use super::transport::{Coupling, PairWork};
use links::{Link, Oracle};
use tree::Tree;

/// The default τ: accepted error per link relative to the room's mean irradiance.
pub const DEFAULT_TOLERANCE: f64 = 1e-3;

/// Row sums within this relative distance of the enclosure's target are held to it; the
/// node kernels' own error stays well inside (a few percent at worst at the default τ).
pub const CLOSURE_BAND: f64 = 0.1;

/// The closure scaling's step in log d: `ω ln(target / sum) + β (previous step)`. The
/// plain symmetric Sinkhorn–Knopp step (ω = 1/2, β = 0) took 63 sweeps to 1e-12 on the
/// 10k-patch room; ω = 0.7 with heavy-ball momentum β = 0.2 takes 32 (measured there and
/// at 40k patches; the sweep keeps the best scaling it saw, so a scene where the
/// acceleration overshoots still ends no worse than it started).
const OMEGA: f64 = 0.7;
/// See [`OMEGA`].
const MOMENTUM: f64 = 0.2;

/// One link as its node's row sees it: 24 bytes (40 with an f64 slope, and the office's
/// 1.7 M links fill two rows each). The slope is a first-order correction, so f32's
/// relative 6e-8 is far below any tolerance; the coupling stays f64, as the dense
/// matrix's entries it becomes at τ = 0.
#[derive(Debug, Clone, Copy)]
struct RowEntry {
    /// Coupling G, m^2.
    g_m2: f64,
    /// Slope toward the other node, m, signed for this row's node receiving.
    slope_m: [f32; 3],
    /// The other node.
    other: u32,
}

impl RowEntry {
    fn new(other: u32, g_m2: f64, slope: DVec3) -> Self {
        RowEntry {
            g_m2,
            slope_m: slope.as_vec3().to_array(),
            other,
        }
    }

    fn slope(&self) -> DVec3 {
        DVec3::from(self.slope_m.map(f64::from))
    }
}

/// The tree, and the links as rows: for every node, the nodes it exchanges light with.
#[derive(Debug, Clone)]
pub struct Hierarchy {
    /// The patch trees.
    pub tree: Tree,
    /// Row starts into `row_entries`, one per node plus one.
    row_start: Vec<u32>,
    /// The rows' entries, in link order.
    row_entries: Vec<RowEntry>,
    /// Number of links (each counted once, though stored in two rows).
    pub links: u64,
    /// Per patch, the symmetric scaling `d` that holds the row sums of `D Ĝ D` to the
    /// enclosure's closure target; `None` when the scene is not a known enclosure.
    scale: Option<Vec<f64>>,
    /// Worst relative gap between a row sum and its target before scaling, over the
    /// patches held to it (0 unscaled).
    pub closure_gap: f64,
}

impl Hierarchy {
    /// Build the trees and refine the links. `rho` per patch and channel, `direct_lux` per
    /// patch: they set where refinement goes.
    pub fn new(
        geom: &Geometry,
        rho: &[[f64; 3]],
        direct_lux: &[f64],
        tolerance: f64,
    ) -> (Hierarchy, PairWork) {
        let tree = Tree::new(geom);
        let oracle_b = estimate_radiosity(geom, &tree, rho, direct_lux);
        let oracle = Oracle {
            b_est: &oracle_b.0,
            h_ref: oracle_b.1,
            tolerance,
        };
        let roots = &tree.roots;
        let pairs: Vec<(u32, u32)> = (0..roots.len())
            .flat_map(|a| (a + 1..roots.len()).map(move |b| (roots[a], roots[b])))
            .collect();
        let parts: Vec<(Vec<Link>, PairWork)> = pairs
            .par_iter()
            .map(|&(p, q)| links::refine(geom, &tree, &oracle, p, q))
            .collect();
        let mut work = PairWork::default();
        for (_, w) in &parts {
            work.add(w);
        }
        // Straight from the pairs' lists into the rows, in the same order (no third copy).
        let all = || parts.iter().flat_map(|(l, _)| l.iter());
        let nodes = tree.nodes.len();
        let mut count = vec![0u32; nodes + 1];
        for l in all() {
            count[l.p as usize + 1] += 1;
            count[l.q as usize + 1] += 1;
        }
        for k in 0..nodes {
            count[k + 1] += count[k];
        }
        let row_start = count.clone();
        let mut fill = count;
        let links = all().count() as u64;
        let mut row_entries = vec![RowEntry::new(0, 0.0, DVec3::ZERO); 2 * links as usize];
        for l in all() {
            row_entries[fill[l.p as usize] as usize] = RowEntry::new(l.q, l.g_m2, l.slope_m);
            fill[l.p as usize] += 1;
            // Seen from q, d points the other way and the kernel's gradient flips.
            row_entries[fill[l.q as usize] as usize] = RowEntry::new(l.p, l.g_m2, -l.slope_m);
            fill[l.q as usize] += 1;
        }
        drop(parts);
        let mut h = Hierarchy {
            tree,
            row_start,
            row_entries,
            links,
            scale: None,
            closure_gap: 0.0,
        };
        if let Some(openings) = &geom.enclosure {
            h.hold_closure(geom, openings, closure_stop(rho, tolerance));
        }
        (h, work)
    }

    /// Scale the operator symmetrically, `D Ĝ D`, so that each patch's row sum is what an
    /// enclosure demands: its area times (1 − its form factor to the openings). The node
    /// kernels' errors leave row sums off by a few 0.1 %, which a stiff room multiplies by
    /// ρ/(1 − ρ) (by 100 at ρ = 0.99); a closed room must neither gain nor lose light.
    /// Symmetric Sinkhorn–Knopp iteration `d ← d √(target / (d ∘ Ĝ d))` from `d = 1`,
    /// accelerated ([`OMEGA`]).
    fn hold_closure(&mut self, geom: &Geometry, openings: &[Vec<glam::DVec3>], stop: f64) {
        let n = geom.len();
        let target = closure_targets(geom, openings);
        let ones = vec![[1.0; 3]; n];
        let raw = self.gather_unscaled(&ones);
        // A patch far below its target is not a kernel error but a patch that really sees
        // less: one under a table leg, or pressed against another surface. It keeps its
        // couplings (d = 1) and the rest close around it. No patch can see more than its
        // hemisphere, so one above its target is held to it however far off it is (left
        // alone, such patches make light; the suspected source of the office's negative
        // lost_reflected in issue 9, not yet confirmed on the office).
        let held: Vec<bool> = raw
            .iter()
            .zip(&target)
            .map(|(r, t)| *t > 0.0 && r[0] / t - 1.0 > -CLOSURE_BAND)
            .collect();
        self.closure_gap = raw
            .iter()
            .zip(&target)
            .zip(&held)
            .filter(|(_, h)| **h)
            .map(|((r, t), _)| (r[0] / t - 1.0).abs())
            .fold(0.0, f64::max);
        let mut d = vec![1.0; n];
        let mut step = vec![0.0; n];
        let mut best = (f64::INFINITY, d.clone());
        for _ in 0..200 {
            let dx: Vec<[f64; 1]> = d.iter().map(|&v| [v]).collect();
            let r = self.gather_unscaled(&dx);
            let worst = (0..n)
                .filter(|&i| held[i])
                .map(|i| (d[i] * r[i][0] / target[i] - 1.0).abs())
                .fold(0.0, f64::max);
            if worst < best.0 {
                best = (worst, d.clone());
            }
            if worst < stop {
                break;
            }
            for i in 0..n {
                let sum = d[i] * r[i][0];
                if held[i] && sum > 0.0 {
                    let s = OMEGA * (target[i] / sum).ln() + MOMENTUM * step[i];
                    step[i] = s;
                    d[i] *= s.exp();
                }
            }
        }
        self.scale = Some(best.1);
    }
}

/// Where the closure scaling stops: every held row sum within this relative distance of
/// its target. A row sum off by `δ` changes a room's exitance by about `δ ρ / (1 − ρ)`,
/// so `δ < 0.1 τ (1 − ρ) / ρ` at the brightest reflectance keeps that to a tenth of the
/// links' own budget (1e-12, the floor, at τ = 0). To 1e-12 always, the office of issue
/// 9 took 105 sweeps and more than half of its interreflection stage.
pub fn closure_stop(rho: &[[f64; 3]], tolerance: f64) -> f64 {
    let rho_max = rho.iter().map(luminous).fold(0.0, f64::max).min(0.999);
    if rho_max > 0.0 {
        (0.1 * tolerance * (1.0 - rho_max) / rho_max).max(1e-12)
    } else {
        1e-12
    }
}

/// Per patch, the row sum `Σ_j G_ij` an enclosure demands, m²: its area times (1 − its
/// form factor to the openings, by the contour integral at its 2×2 Gauss points).
pub fn closure_targets(geom: &Geometry, openings: &[Vec<DVec3>]) -> Vec<f64> {
    (0..geom.len())
        .into_par_iter()
        .map(|i| {
            let out: f64 = openings
                .iter()
                .map(|o| {
                    geom.samples2[i]
                        .iter()
                        .map(|&(p, w)| w * point_to_polygon(p, geom.normals[i], o))
                        .sum::<f64>()
                })
                .sum();
            (geom.areas_m2[i] - out).max(0.0)
        })
        .collect()
}

/// Per node, the luminous radiosity refinement expects (direct exitance plus the closed-
/// room ambient level), and the room's mean irradiance.
fn estimate_radiosity(
    geom: &Geometry,
    tree: &Tree,
    rho: &[[f64; 3]],
    direct_lux: &[f64],
) -> (Vec<f64>, f64) {
    let area: f64 = geom.areas_m2.iter().sum();
    let flux: f64 = direct_lux
        .iter()
        .zip(&geom.areas_m2)
        .map(|(e, a)| e * a)
        .sum();
    let rho_l: Vec<f64> = rho.iter().map(luminous).collect();
    let rho_avg = if area > 0.0 {
        (rho_l
            .iter()
            .zip(&geom.areas_m2)
            .map(|(r, a)| r * a)
            .sum::<f64>()
            / area)
            .min(0.999)
    } else {
        0.0
    };
    let e_avg = if area > 0.0 { flux / area } else { 0.0 };
    let ambient = rho_avg * e_avg / (1.0 - rho_avg);
    let mut b = vec![0.0; tree.nodes.len()];
    for k in (0..tree.nodes.len()).rev() {
        let node = &tree.nodes[k];
        b[k] = if node.is_leaf() {
            let i = tree.patch_of_leaf(k as u32);
            rho_l[i] * (direct_lux[i] + ambient)
        } else {
            let [c0, c1] = node.children.map(|c| c as usize);
            let (a0, a1) = (tree.nodes[c0].area_m2, tree.nodes[c1].area_m2);
            (a0 * b[c0] + a1 * b[c1]) / (a0 + a1).max(1e-300)
        };
    }
    (b, e_avg + ambient)
}

impl Coupling for Hierarchy {
    fn gather(&self, x: &[[f64; 3]]) -> Vec<[f64; 3]> {
        match &self.scale {
            None => self.gather_unscaled(x),
            Some(d) => {
                let dx: Vec<[f64; 3]> = x.iter().zip(d).map(|(v, s)| v.map(|c| c * s)).collect();
                let mut y = self.gather_unscaled(&dx);
                for (v, s) in y.iter_mut().zip(d) {
                    *v = v.map(|c| c * s);
                }
                y
            }
        }
    }
}

impl Hierarchy {
    /// `Ĝ x` for `N` channels at once: pull (flux and its first moment per node), gather along the links
    /// (irradiance at each node's centroid and its gradient), push (each child takes its
    /// parent's irradiance at the child's own centroid). All sums run in a fixed order.
    fn gather_unscaled<const N: usize>(&self, x: &[[f64; N]]) -> Vec<[f64; N]> {
        let t = &self.tree;
        let nodes = &t.nodes;
        // Pull: S = Σ A B and V = Σ A B (y − c), children before parents.
        let mut flux = vec![[0.0; N]; nodes.len()];
        let mut moment = vec![[DVec3::ZERO; N]; nodes.len()];
        for k in (0..nodes.len()).rev() {
            let node = &nodes[k];
            if node.is_leaf() {
                let b = x[t.patch_of_leaf(k as u32)];
                flux[k] = b.map(|v| v * node.area_m2);
            } else {
                let mut s = [0.0; N];
                let mut v = [DVec3::ZERO; N];
                for c in node.children {
                    let c = c as usize;
                    let off = nodes[c].centroid - node.centroid;
                    for ch in 0..N {
                        s[ch] += flux[c][ch];
                        v[ch] += moment[c][ch] + off * flux[c][ch];
                    }
                }
                flux[k] = s;
                moment[k] = v;
            }
        }
        // Gather: irradiance at the centroid and its gradient, per node and channel.
        let gathered: Vec<([f64; N], [DVec3; N])> = (0..nodes.len())
            .into_par_iter()
            .with_min_len(1024)
            .map(|k| {
                let (s, e) = (self.row_start[k] as usize, self.row_start[k + 1] as usize);
                let mut h = [0.0; N];
                let mut grad = [DVec3::ZERO; N];
                for entry in &self.row_entries[s..e] {
                    let (o, g, slope) = (entry.other as usize, entry.g_m2, entry.slope());
                    let inv = 1.0 / nodes[o].area_m2.max(1e-300);
                    for ch in 0..N {
                        h[ch] += (g * flux[o][ch] + slope.dot(moment[o][ch])) * inv;
                        grad[ch] -= slope * (flux[o][ch] * inv);
                    }
                }
                let inv = 1.0 / nodes[k].area_m2.max(1e-300);
                (h.map(|v| v * inv), grad.map(|v| v * inv))
            })
            .collect();
        // Push, parents before children.
        let (mut h, mut grad): (Vec<[f64; N]>, Vec<[DVec3; N]>) = gathered.into_iter().unzip();
        for k in 0..nodes.len() {
            let node = &nodes[k];
            if node.is_leaf() {
                continue;
            }
            let (up, up_grad) = (h[k], grad[k]);
            for c in node.children {
                let c = c as usize;
                let off = nodes[c].centroid - node.centroid;
                for ch in 0..N {
                    h[c][ch] += up[ch] + up_grad[ch].dot(off);
                    grad[c][ch] += up_grad[ch];
                }
            }
        }
        // A patch's mean irradiance is the value at its centroid (the gradient averages out).
        let mut y = vec![[0.0; N]; x.len()];
        for (patch, &leaf) in t.leaf_of.iter().enumerate() {
            let a = nodes[leaf as usize].area_m2;
            y[patch] = h[leaf as usize].map(|v| v * a);
        }
        y
    }
}
