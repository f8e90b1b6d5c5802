//! One curve as contiguous polynomial pieces.
//!
//! When a curve becomes more than one piece:
//! - **Dark tails.** A run of samples at either end that are 0 (at most [`super::DARK`] of
//!   the peak) is a zero piece; the polynomial spans the lit range plus the first dark
//!   sample, so it comes down to 0 there. One polynomial across that kink rings on both
//!   sides of it (a downlight above 90 degrees, an uplight below).
//! - **Gaps in the grid.** A step between neighbouring angles more than [`GAP`] times the
//!   median step (real files: 0 then 90, 92, ... 180) is a straight piece between the two
//!   samples, the data's own linear interpolation: no polynomial can be trusted across a
//!   stretch with no samples.
//! - **Kinks and cut-offs (auto only).** If the best stable single polynomial on a run
//!   misses a sample by more than [`SPLIT_MIN_ERROR`] of the peak, the run is split at its
//!   worst sample (each half keeping at least [`MIN_PIECE`] samples, the split sample shared),
//!   each half fitted the same way, and the split kept when the halves' combined held-out
//!   error is below [`SPLIT_GAIN`] times the single polynomial's. Noise does not split a
//!   curve (both sides have the same held-out error); a cut-off optic does.

use super::basis::{Domain, legendre_eval};
use super::{DegreeChoice, FitOptions, lsq, select};

/// Grid steps longer than this many times the median step are gaps.
pub const GAP: f64 = 4.0;
/// Fewest samples a split-off piece may have.
pub const MIN_PIECE: usize = 8;
/// A single polynomial missing a sample by less than this fraction of the peak is not split.
pub const SPLIT_MIN_ERROR: f64 = 0.005;
/// A split must bring the held-out error below this fraction of the unsplit one.
pub const SPLIT_GAIN: f64 = 0.5;

/// One polynomial piece: sum_k c_k P_k(x) on its gamma range.
#[derive(Debug, Clone, PartialEq)]
pub struct Piece {
    /// The gamma range.
    pub domain: Domain,
    /// Degree.
    pub degree: usize,
    /// Legendre coefficients c_0 .. c_degree.
    pub coefficients: Vec<f64>,
    /// Condition number of the design matrix (1 for zero and straight pieces).
    pub condition: f64,
}

impl Piece {
    /// The polynomial at `gamma_deg` (not clamped).
    pub fn raw_cd(&self, gamma_deg: f64) -> f64 {
        legendre_eval(&self.coefficients, self.domain.to_x(gamma_deg))
    }
    fn zero(lo: f64, hi: f64) -> Self {
        Piece {
            domain: Domain {
                lo_deg: lo,
                hi_deg: hi,
            },
            degree: 0,
            coefficients: vec![0.0],
            condition: 1.0,
        }
    }
    /// The straight line through (g0, v0) and (g1, v1): P_0 and P_1 on [g0, g1].
    fn straight(g0: f64, v0: f64, g1: f64, v1: f64) -> Self {
        Piece {
            domain: Domain {
                lo_deg: g0,
                hi_deg: g1,
            },
            degree: 1,
            coefficients: vec![0.5 * (v0 + v1), 0.5 * (v1 - v0)],
            condition: 1.0,
        }
    }
}

/// What fitting pieces said besides the pieces.
#[derive(Debug, Default)]
pub struct Notes {
    /// Pieces solved through the SVD because their matrix was rank deficient: (lo, hi, cond).
    pub rank_deficient: Vec<(f64, f64, f64)>,
    /// Polynomial pieces whose fit leaves the samples' band between samples: (lo, hi, excess).
    pub swinging: Vec<(f64, f64, f64)>,
    /// Pieces whose condition number is above [`select::MAX_CONDITION`]: (lo, hi, cond).
    pub ill_conditioned: Vec<(f64, f64, f64)>,
}

fn distinct(g: &[f64]) -> usize {
    if g.is_empty() {
        return 0;
    }
    1 + g.windows(2).filter(|w| w[1] != w[0]).count()
}

/// Mean value of the samples at the first (or last) angle of a sorted run.
fn end_value(g: &[f64], v: &[f64], last: bool) -> (f64, f64) {
    let at = if last { g[g.len() - 1] } else { g[0] };
    let (mut sum, mut n) = (0.0, 0.0);
    for (a, b) in g.iter().zip(v) {
        if *a == at {
            sum += b;
            n += 1.0;
        }
    }
    (at, sum / n)
}

/// One polynomial on a sorted run; returns it with its held-out score (GCV RMS, 0 when
/// there is no spare sample to score with).
fn single(g: &[f64], v: &[f64], opt: &FitOptions, notes: &mut Notes) -> (Piece, f64) {
    let domain = Domain {
        lo_deg: g[0],
        hi_deg: g[g.len() - 1],
    };
    let x: Vec<f64> = g.iter().map(|&t| domain.to_x(t)).collect();
    let n = distinct(g);
    let (degree, score) = match opt.degree {
        DegreeChoice::Fixed(d) => (d.min(n - 1), 0.0),
        DegreeChoice::Auto if n < 3 => (n - 1, 0.0),
        DegreeChoice::Auto => {
            let (d, scores) = select::auto_degree(&x, v, opt.max_auto_degree.min(n - 2));
            let s = scores[d];
            (d, if s.is_finite() { s } else { 0.0 })
        }
    };
    let s = lsq::solve(&x, v, degree);
    if s.rank_deficient {
        notes
            .rank_deficient
            .push((domain.lo_deg, domain.hi_deg, s.condition));
    } else if s.condition > select::MAX_CONDITION {
        notes
            .ill_conditioned
            .push((domain.lo_deg, domain.hi_deg, s.condition));
    }
    let peak = v.iter().cloned().fold(0.0, f64::max);
    let swing = select::excursion(&s.coefficients, &x, v, peak);
    if swing > 0.0 {
        notes.swinging.push((domain.lo_deg, domain.hi_deg, swing));
    }
    let piece = Piece {
        domain,
        degree,
        coefficients: s.coefficients,
        condition: s.condition,
    };
    (piece, score)
}

/// Pieces for a sorted run without gaps, and their combined held-out score.
fn run(g: &[f64], v: &[f64], opt: &FitOptions, peak: f64, notes: &mut Notes) -> (Vec<Piece>, f64) {
    let mut own = Notes::default();
    let (piece, score) = single(g, v, opt, &mut own);
    let n = g.len();
    let keep = |notes: &mut Notes, mut own: Notes| {
        notes.rank_deficient.append(&mut own.rank_deficient);
        notes.swinging.append(&mut own.swinging);
        notes.ill_conditioned.append(&mut own.ill_conditioned);
    };
    if opt.degree != DegreeChoice::Auto || distinct(g) < 2 * MIN_PIECE {
        keep(notes, own);
        return (vec![piece], score);
    }
    let errors: Vec<f64> = g
        .iter()
        .zip(v)
        .map(|(&t, &y)| (piece.raw_cd(t).max(0.0) - y).abs())
        .collect();
    let (worst, worst_err) =
        errors.iter().enumerate().fold(
            (0, 0.0),
            |acc, (i, &e)| if e > acc.1 { (i, e) } else { acc },
        );
    if worst_err <= SPLIT_MIN_ERROR * peak {
        keep(notes, own);
        return (vec![piece], score);
    }
    let split = worst.clamp(MIN_PIECE - 1, n - MIN_PIECE);
    let mut trial = Notes::default();
    let (left, sl) = run(&g[..=split], &v[..=split], opt, peak, &mut trial);
    let (right, sr) = run(&g[split..], &v[split..], opt, peak, &mut trial);
    let (nl, nr) = ((split + 1) as f64, (n - split) as f64);
    let combined = ((nl * sl * sl + nr * sr * sr) / (nl + nr)).sqrt();
    if combined < SPLIT_GAIN * score {
        keep(notes, trial);
        let mut pieces = left;
        pieces.extend(right);
        (pieces, combined)
    } else {
        keep(notes, own);
        (vec![piece], score)
    }
}

/// Contiguous pieces covering the sorted samples `g` (values `v`), first to last angle.
pub fn fit_pieces(g: &[f64], v: &[f64], opt: &FitOptions, notes: &mut Notes) -> Vec<Piece> {
    let n = g.len();
    let peak = v.iter().cloned().fold(0.0, f64::max);
    if distinct(g) == 1 {
        let mean = v.iter().sum::<f64>() / n as f64;
        let mut p = Piece::zero(g[0], g[0]);
        p.coefficients = vec![mean];
        return vec![p];
    }
    let mut pieces = Vec::new();
    // The lit range [a, b] (indices), with one dark sample on each side.
    let (mut a, mut b) = (0, n - 1);
    if opt.trim_dark_tails && peak > 0.0 {
        let dark = super::DARK * peak;
        let first_lit = v.iter().position(|&y| y > dark).unwrap_or(0);
        let last_lit = v.iter().rposition(|&y| y > dark).unwrap_or(n - 1);
        a = first_lit.saturating_sub(1);
        b = (last_lit + 1).min(n - 1);
        // Keep at least two angles in the lit range.
        if distinct(&g[a..=b]) < 2 {
            (a, b) = (0, n - 1);
        }
    }
    if g[a] > g[0] {
        pieces.push(Piece::zero(g[0], g[a]));
    }
    // Gaps inside the lit range.
    let mut steps: Vec<f64> = g[a..=b]
        .windows(2)
        .map(|w| w[1] - w[0])
        .filter(|s| *s > 0.0)
        .collect();
    steps.sort_by(f64::total_cmp);
    let median = steps[steps.len() / 2];
    let mut start = a;
    for i in a..b {
        let step = g[i + 1] - g[i];
        if step > GAP * median {
            if distinct(&g[start..=i]) >= 2 {
                pieces.extend(run(&g[start..=i], &v[start..=i], opt, peak, notes).0);
            }
            let (g0, v0) = end_value(&g[start..=i], &v[start..=i], true);
            let j = (i + 1..=b)
                .take_while(|&k| g[k] == g[i + 1])
                .last()
                .unwrap_or(i + 1);
            let (g1, v1) = end_value(&g[i + 1..=j], &v[i + 1..=j], false);
            pieces.push(Piece::straight(g0, v0, g1, v1));
            start = i + 1;
        }
    }
    if distinct(&g[start..=b]) >= 2 {
        pieces.extend(run(&g[start..=b], &v[start..=b], opt, peak, notes).0);
    }
    if g[b] < g[n - 1] {
        pieces.push(Piece::zero(g[b], g[n - 1]));
    }
    pieces
}
