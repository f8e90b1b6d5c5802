//! Form-factor rows and the cached matrix: the couplings `G_ij = A_i F_ij V_ij`.
//!
//! `G` is symmetric (reciprocity, `A_i F_ij = A_j F_ji`); every pair is evaluated with its
//! lower index first, so `G_ij` and `G_ji` are the same bits whichever row asks. Pairs that
//! cannot see each other (one wholly behind the other's plane, which includes coplanar
//! pairs) are culled before any kernel runs; a visibility fraction is cast only for pairs
//! whose connecting volume comes near an occluder.

use rayon::prelude::*;

use super::form_factor::coupling_ref;
use super::geometry::Geometry;

/// Work done computing couplings.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct PairWork {
    /// Form-factor rows computed.
    pub rows: u64,
    /// Pairs whose kernel was evaluated.
    pub pairs: u64,
    /// Pairs culled (back-facing or coplanar) without a kernel.
    pub culled: u64,
    /// Pairs that needed a visibility test.
    pub visibility_tested: u64,
    /// Visibility rays cast.
    pub rays: u64,
}

impl PairWork {
    /// Add another count.
    pub fn add(&mut self, o: &PairWork) {
        self.rows += o.rows;
        self.pairs += o.pairs;
        self.culled += o.culled;
        self.visibility_tested += o.visibility_tested;
        self.rays += o.rays;
    }
}

/// `G_ij` for one pair, `i != j`, or `None` when culled; adds to `work`.
pub fn pair(geom: &Geometry, i: usize, j: usize, work: &mut PairWork) -> Option<f64> {
    let (a, b) = if i < j { (i, j) } else { (j, i) };
    if geom.behind(a, b) || geom.behind(b, a) {
        work.culled += 1;
        return None;
    }
    work.pairs += 1;
    let g = coupling_ref(&geom.patch_ref(a), &geom.patch_ref(b));
    if g <= 0.0 {
        return Some(0.0);
    }
    let (v, rays) = geom.visibility(a, b);
    if rays > 0 {
        work.visibility_tested += 1;
        work.rays += rays;
    }
    Some(g * v)
}

/// Row `i` as (j, G_ij) for every j it couples to (G > 0), in j order.
pub fn row(geom: &Geometry, i: usize) -> (Vec<(u32, f64)>, PairWork) {
    let n = geom.len();
    let parts: Vec<(Vec<(u32, f64)>, PairWork)> = (0..n)
        .into_par_iter()
        .with_min_len(256)
        .fold(
            || (Vec::new(), PairWork::default()),
            |(mut v, mut w), j| {
                if j != i
                    && let Some(g) = pair(geom, i, j, &mut w)
                    && g > 0.0
                {
                    v.push((j as u32, g));
                }
                (v, w)
            },
        )
        .collect();
    // `fold` pieces come back in index order from `collect`, so the row is ordered.
    let mut out = Vec::new();
    let mut work = PairWork {
        rows: 1,
        ..Default::default()
    };
    for (v, w) in parts {
        out.extend(v);
        work.add(&w);
    }
    (out, work)
}

/// The full coupling matrix, dense and row-major (`n × n` f64), each pair computed once.
pub fn matrix(geom: &Geometry) -> (Vec<f64>, PairWork) {
    let n = geom.len();
    let mut m = vec![0.0; n * n];
    let works: Vec<PairWork> = m
        .par_chunks_mut(n.max(1))
        .enumerate()
        .map(|(i, row)| {
            let mut w = PairWork {
                rows: 1,
                ..Default::default()
            };
            for (j, slot) in row.iter_mut().enumerate().skip(i + 1) {
                if let Some(g) = pair(geom, i, j, &mut w) {
                    *slot = g;
                }
            }
            w
        })
        .collect();
    // Mirror the upper triangle, tile by tile.
    const T: usize = 64;
    for bi in (0..n).step_by(T) {
        for bj in (bi..n).step_by(T) {
            for i in bi..(bi + T).min(n) {
                for j in bj.max(i + 1)..(bj + T).min(n) {
                    m[j * n + i] = m[i * n + j];
                }
            }
        }
    }
    let mut work = PairWork::default();
    for w in &works {
        work.add(w);
    }
    (m, work)
}

/// A coupling operator: the flux each patch receives from given exitances,
/// `y_i = Σ_j Ĝ_ij x_j`, three channels. Symmetric, so conjugate gradient can use it.
pub trait Coupling: Sync {
    /// Apply the operator.
    fn gather(&self, x: &[[f64; 3]]) -> Vec<[f64; 3]>;
}

/// The dense matrix of [`matrix`].
#[derive(Debug, Clone)]
pub struct DenseCoupling {
    /// Row-major `n × n` couplings, m^2.
    pub g_m2: Vec<f64>,
    /// Patches.
    pub n: usize,
}

impl Coupling for DenseCoupling {
    /// Rows in parallel, each summed in order.
    fn gather(&self, x: &[[f64; 3]]) -> Vec<[f64; 3]> {
        self.g_m2
            .par_chunks(self.n.max(1))
            .map(|row| {
                let mut s = [0.0; 3];
                for (g, xj) in row.iter().zip(x) {
                    if *g != 0.0 {
                        s[0] += g * xj[0];
                        s[1] += g * xj[1];
                        s[2] += g * xj[2];
                    }
                }
                s
            })
            .collect()
    }
}
