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
//! degrees. Leverage is not used as a guard: at gamma 0 (the end of the range, where the
//! beam of a downlight peaks) the leverage of the end sample passes 0.95 from about degree
//! sqrt(m) on, yet that is exactly where a narrow beam needs degree; ringing between
//! samples is what the tests check instead (midpoint errors of spot beams).

use super::lsq::held_out;

/// Relative slack on the best held-out error within which a lower degree is preferred.
pub const PARSIMONY: f64 = 0.01;

/// Held-out errors below this fraction of the curve's peak count as exact: photometric
/// files store intensities to 4-6 significant digits, so chasing smaller errors only adds
/// degrees (noise-free synthetic curves would otherwise always take the highest degree).
pub const RESOLUTION: f64 = 1e-5;

/// The chosen degree and the GCV score (as an RMS, cd) of every candidate degree 0..=max
/// (infinite for degrees ruled out).
pub fn auto_degree(x: &[f64], b: &[f64], max_degree: usize) -> (usize, Vec<f64>) {
    let scores: Vec<f64> = held_out(x, b, max_degree)
        .iter()
        .map(|h| h.gcv_rms)
        .collect();
    let best = scores.iter().cloned().fold(f64::INFINITY, f64::min);
    if !best.is_finite() {
        return (0, scores);
    }
    let peak = b.iter().map(|v| v.abs()).fold(0.0, f64::max);
    let limit = (best * (1.0 + PARSIMONY)).max(RESOLUTION * peak);
    let chosen = scores.iter().position(|&e| e <= limit).unwrap_or(0);
    (chosen, scores)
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
