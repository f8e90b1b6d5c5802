//! Luminous flux, integrated exactly for the bilinear interpolant.
//!
//! The distribution is bilinear in (C, gamma): between two neighbouring planes it is linear
//! in C, and along each plane linear in gamma. The flux of a cell [C0, C1] x [g0, g1] is
//! `int int I(C, g) sin g dg dC`. Linear in C, so the C integral is exactly (C1 - C0) times
//! the mean of the two planes' profiles (the trapezoid in C is exact here); each profile is
//! linear in gamma, and for f(g) = f0 + (f1 - f0)(g - g0)/h
//!
//! `int_{g0}^{g1} f sin g dg = f0 cos g0 - f1 cos g1 + (f1 - f0)(sin g1 - sin g0)/h`,
//!
//! so each gamma segment contributes w0 f0 + w1 f1 with closed-form weights. The result is
//! the exact flux of the interpolant (not the zonal band sum, which is biased on coarse
//! grids; formats.md 5). Outside the measured gamma range the intensity is 0.

use super::Distribution;

/// The closed-form weights (w0, w1) with `int_{g0}^{g1} f sin g dg = w0 f0 + w1 f1` for f
/// linear on [g0, g1] (radians). Written around the midpoint m and half-width e so that
/// short segments do not lose digits: with k(e) = cos e - sin(e)/e,
/// w0 = cos m k + sin m sin e and w1 = -cos m k + sin m sin e.
pub fn segment_weights(g0: f64, g1: f64) -> (f64, f64) {
    let m = 0.5 * (g0 + g1);
    let e = 0.5 * (g1 - g0);
    if e == 0.0 {
        return (0.0, 0.0);
    }
    let k = if e.abs() < 1e-2 {
        let e2 = e * e;
        -e2 / 3.0 + e2 * e2 / 30.0 - e2 * e2 * e2 / 840.0
    } else {
        e.cos() - e.sin() / e
    };
    let (sm, cm) = m.sin_cos();
    let se = e.sin();
    (cm * k + sm * se, -cm * k + sm * se)
}

/// `int_{lo}^{hi} p(g) sin g dg` for p piecewise linear through (`g_deg`, `p`) and 0
/// outside [g_first, g_last]; bounds in degrees.
pub fn integrate_profile(g_deg: &[f64], p: &[f64], lo_deg: f64, hi_deg: f64) -> f64 {
    let mut sum = 0.0;
    for j in 0..g_deg.len().saturating_sub(1) {
        let (a, b) = (g_deg[j], g_deg[j + 1]);
        let (x0, x1) = (a.max(lo_deg), b.min(hi_deg));
        if x1 <= x0 {
            continue;
        }
        let at = |x: f64| p[j] + (p[j + 1] - p[j]) * (x - a) / (b - a);
        let (f0, f1) = (at(x0), at(x1));
        let (w0, w1) = segment_weights(x0.to_radians(), x1.to_radians());
        sum += w0 * f0 + w1 * f1;
    }
    sum
}

/// The profile integrated over C: `P(g) = int_0^{2 pi} I(C, g) dC` at each gamma node,
/// exact for the interpolant (linear in C between planes).
pub fn c_integrated_profile(d: &Distribution) -> Vec<f64> {
    let planes = d.expanded_planes();
    let n = d.gamma_deg().len();
    let mut p = vec![0.0; n];
    for w in planes.windows(2) {
        let dc = (w[1].0 - w[0].0).to_radians();
        for (j, pj) in p.iter_mut().enumerate() {
            *pj += 0.5 * dc * (w[0].1[j] + w[1].1[j]);
        }
    }
    p
}

/// Flux in lm through the gamma zone [lo, hi] degrees (0 = nadir).
pub fn zonal_flux_lm(d: &Distribution, profile: &[f64], lo_deg: f64, hi_deg: f64) -> f64 {
    integrate_profile(d.gamma_deg(), profile, lo_deg, hi_deg)
}

/// Total luminous flux in lm: the exact integral of the bilinear interpolant.
pub fn luminous_flux_lm(d: &Distribution) -> f64 {
    let p = c_integrated_profile(d);
    zonal_flux_lm(d, &p, 0.0, 180.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn weights_integrate_linear_functions_exactly() {
        // int_0^pi sin = 2, int_0^pi g sin g = pi.
        let (w0, w1) = segment_weights(0.0, std::f64::consts::PI);
        assert!((w0 + w1 - 2.0).abs() < 1e-14);
        assert!((w1 * std::f64::consts::PI - std::f64::consts::PI).abs() < 1e-14);
        // short segment near 1 rad, against the expanded closed form
        let (g0, g1) = (1.0, 1.0 + 1e-4);
        let (w0, w1) = segment_weights(g0, g1);
        let exact_sum = g0.cos() - g1.cos();
        assert!(((w0 + w1) - exact_sum).abs() < 1e-10 * exact_sum);
        // and the first moment: int (g - g0) sin g = w1 h
        let h = g1 - g0;
        let moment = (g1.sin() - g0.sin()) - h * g1.cos();
        assert!((w1 * h - moment).abs() < 1e-6 * moment);
    }
}
