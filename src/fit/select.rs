//! `--degree auto`: the degree with the smallest held-out error.
//!
//! The held-out error is generalised cross-validation (GCV, Craven and Wahba):
//! GCV = (RSS / m) / (1 - p / m)^2 for p coefficients on m samples, computed for every
//! degree from one QR factorisation ([`super::lsq::held_out`]). It was chosen over:
//! - exact leave-one-out CV (same factorisation, also computed): on a beam whose peak sits
//!   at gamma 0, the end of the range, the left-out peak sample must be extrapolated and
//!   dominates the score, which then swings by a factor of 5 between neighbouring degrees
//!   and stops a 6-degree spot at 0.3% error; GCV averages the leverage and is smooth;
//! - information criteria (AICc, BIC): they assume Gaussian errors of a known kind, while
//!   intensity tables carry rounding, meter noise and cut-off kinks;
//! - k-fold CV: random folds would make runs differ, and interleaved folds cost k solves
//!   for what GCV gives free.
//!
//! Among degrees whose score is within [`PARSIMONY`] of the best, or below [`RESOLUTION`]
//! of the peak, the lowest wins, so a flat minimum does not drift to needlessly high
//! degrees.
//!
//! A degree is only a candidate if it is also *stable*, two checks that the held-out
//! score cannot make because they are about the curve between the samples:
//! - the condition number of its design matrix is at most [`MAX_CONDITION`] (on the
//!   irregular gamma grids of real files, 0, 0.5, 1, ... then 5-degree steps, high
//!   degrees are ill-conditioned long before they run out of samples);
//! - between any two neighbouring samples (at the quarter points) the fit stays within
//!   the band spanned by their values, widened by half their difference plus
//!   [`EXCURSION`] of the peak ([`excursion`]). A polynomial that swings through a sparse
//!   stretch of the grid fits every sample and is still wrong; the first corpus run
//!   without this check had flux errors of 1e10 % on such files.
//!
//! Leverage is not a guard: at gamma 0 (the end of the range, where the beam of a downlight
//! peaks) the end sample's leverage passes 0.95 from about degree sqrt(m) on, yet that is
//! exactly where a narrow beam needs degree.

use super::basis::legendre_eval;
use super::lsq::held_out;

/// Relative slack on the best held-out error within which a lower degree is preferred.
pub const PARSIMONY: f64 = 0.01;

/// Held-out errors below this fraction of the curve's peak count as exact: photometric
/// files store intensities to 4-6 significant digits, so chasing smaller errors only adds
/// degrees (noise-free synthetic curves would otherwise always take the highest degree).
pub const RESOLUTION: f64 = 1e-5;

/// Largest condition number of the design matrix `auto` accepts.
pub const MAX_CONDITION: f64 = 1e3;

/// Excursion allowance between samples, as a fraction of the peak.
pub const EXCURSION: f64 = 0.02;

/// How far (as a fraction of `peak`) the polynomial with `coefficients` leaves, between
/// neighbouring samples (`x` sorted, values `b`), the band [min - w, max + w] of the two
/// samples' values, where w = half their difference + [`EXCURSION`] x peak. 0 when it never
/// does. The fit is taken clamped at 0, as it is evaluated.
pub fn excursion(coefficients: &[f64], x: &[f64], b: &[f64], peak: f64) -> f64 {
    let mut worst: f64 = 0.0;
    if peak <= 0.0 {
        return 0.0;
    }
    for i in 1..x.len() {
        let (x0, x1) = (x[i - 1], x[i]);
        if x1 <= x0 {
            continue;
        }
        let lo = b[i - 1].min(b[i]);
        let hi = b[i - 1].max(b[i]);
        let w = 0.5 * (hi - lo) + EXCURSION * peak;
        for t in [0.25, 0.5, 0.75] {
            let v = legendre_eval(coefficients, x0 + t * (x1 - x0)).max(0.0);
            let out = (lo - w - v).max(v - hi - w).max(0.0);
            worst = worst.max(out / peak);
        }
    }
    worst
}

/// The chosen degree and the GCV score (as an RMS, cd) of every candidate degree 0..=max
/// (infinite for degrees ruled out). `x` must be sorted. If no degree passes the
/// excursion check, the best well-conditioned one is taken (the caller reports the
/// excursion with the fit).
pub fn auto_degree(x: &[f64], b: &[f64], max_degree: usize) -> (usize, Vec<f64>) {
    let nested = held_out(x, b, max_degree);
    let peak = b.iter().map(|v| v.abs()).fold(0.0, f64::max);
    let raw: Vec<f64> = nested.degrees.iter().map(|h| h.gcv_rms).collect();
    // Adding a column never lowers sigma_max nor raises sigma_min (interlacing), so the
    // condition number grows with the degree: find the last acceptable degree by bisection.
    let (mut ok, mut bad) = (0usize, raw.len());
    while bad - ok > 1 {
        let mid = (ok + bad) / 2;
        if nested.condition(mid) <= MAX_CONDITION {
            ok = mid;
        } else {
            bad = mid;
        }
    }
    let conditioned: Vec<Option<bool>> = (0..raw.len()).map(|k| Some(k <= ok)).collect();
    let mut contained: Vec<Option<bool>> = vec![None; raw.len()];
    for strict in [true, false] {
        let mut stable = |k: usize| -> bool {
            if !raw[k].is_finite() {
                return false;
            }
            let c = conditioned[k] == Some(true);
            if !c || !strict {
                return c;
            }
            *contained[k].get_or_insert_with(|| {
                excursion(&nested.degrees[k].coefficients, x, b, peak) == 0.0
            })
        };
        let mut order: Vec<usize> = (0..raw.len()).collect();
        order.sort_by(|&a, &b| raw[a].total_cmp(&raw[b]).then(a.cmp(&b)));
        let Some(best_k) = order.into_iter().find(|&k| stable(k)) else {
            continue;
        };
        let limit = (raw[best_k] * (1.0 + PARSIMONY)).max(RESOLUTION * peak);
        let chosen = (0..best_k)
            .find(|&k| raw[k] <= limit && stable(k))
            .unwrap_or(best_k);
        let scores = (0..raw.len())
            .map(|k| {
                let ruled_out =
                    conditioned[k] == Some(false) || (strict && contained[k] == Some(false));
                if ruled_out { f64::INFINITY } else { raw[k] }
            })
            .collect();
        return (chosen, scores);
    }
    (0, raw)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn picks_the_true_degree_of_a_noisy_cubic() {
        let x: Vec<f64> = (0..61).map(|i| -1.0 + i as f64 / 30.0).collect();
        // Deterministic +-0.01 wiggle, much smaller than the cubic term.
        let b: Vec<f64> = x
            .iter()
            .enumerate()
            .map(|(i, t)| 2.0 * t * t * t - t + 0.5 + 0.01 * (((i * 37) % 11) as f64 / 5.0 - 1.0))
            .collect();
        let (d, cv) = auto_degree(&x, &b, 15);
        assert_eq!(d, 3, "{cv:?}");
    }

    #[test]
    fn flat_zero_curve_is_degree_zero() {
        let x: Vec<f64> = (0..10).map(|i| -1.0 + i as f64 / 4.5).collect();
        let (d, _) = auto_degree(&x, &[0.0; 10], 5);
        assert_eq!(d, 0);
    }
}
