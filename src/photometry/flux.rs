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
//! grids). Outside the measured gamma range the intensity is 0.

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

/// Flux in lm through the zone C in [`c_from_deg`, `c_to_deg`] (counter-clockwise, wrapping
/// through 360 when `c_from_deg > c_to_deg`; a span of 360 or more is the full circle) and
/// gamma in [`gamma_lo_deg`, `gamma_hi_deg`], exact for the bilinear interpolant.
///
/// The interpolant is linear in C between neighbouring planes, so over the part of each
/// plane interval inside the zone the C integral is the trapezoid of the profiles
/// interpolated at the clipped ends (exact), and the gamma integral of that combined
/// profile is [`integrate_profile`]. Zone boundaries may fall anywhere between samples:
/// no sample bin is put wholly in or out of a zone.
pub fn zone_flux_lm(
    d: &Distribution,
    c_from_deg: f64,
    c_to_deg: f64,
    gamma_lo_deg: f64,
    gamma_hi_deg: f64,
) -> f64 {
    let planes = d.expanded_planes();
    let profile = c_range_profile(&planes, d.gamma_deg().len(), c_from_deg, c_to_deg);
    integrate_profile(d.gamma_deg(), &profile, gamma_lo_deg, gamma_hi_deg)
}

/// `int I(C, g) dC` over a C range at each gamma node, for planes covering [0, 360].
fn c_range_profile(planes: &[(f64, Vec<f64>)], n: usize, from_deg: f64, to_deg: f64) -> Vec<f64> {
    let mut p = vec![0.0; n];
    if to_deg - from_deg >= 360.0 {
        add_c_interval(planes, 0.0, 360.0, &mut p);
        return p;
    }
    let (a, b) = (from_deg.rem_euclid(360.0), to_deg.rem_euclid(360.0));
    if a <= b {
        add_c_interval(planes, a, b, &mut p);
    } else {
        add_c_interval(planes, a, 360.0, &mut p);
        add_c_interval(planes, 0.0, b, &mut p);
    }
    p
}

/// Adds `int_a^b I(C, g) dC` (degrees in, radians in the measure) to `p`, 0 <= a <= b <= 360.
fn add_c_interval(planes: &[(f64, Vec<f64>)], a: f64, b: f64, p: &mut [f64]) {
    for w in planes.windows(2) {
        let (c0, c1) = (w[0].0, w[1].0);
        let (x0, x1) = (c0.max(a), c1.min(b));
        if x1 <= x0 || c1 <= c0 {
            continue;
        }
        let (t0, t1) = ((x0 - c0) / (c1 - c0), (x1 - c0) / (c1 - c0));
        let dc = (x1 - x0).to_radians();
        for (j, pj) in p.iter_mut().enumerate() {
            let (i0, i1) = (w[0].1[j], w[1].1[j]);
            let at = |t: f64| i0 + t * (i1 - i0);
            *pj += 0.5 * dc * (at(t0) + at(t1));
        }
    }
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

    fn planes(
        c_deg: Vec<f64>,
        rows: &[[f64; 2]],
        symmetry: crate::photometry::Symmetry,
    ) -> Distribution {
        let i: Vec<f64> = rows.iter().flat_map(|r| r.iter().copied()).collect();
        let info = crate::photometry::LuminaireInfo::named("zone test");
        Distribution::new(c_deg, vec![0.0, 180.0], i, symmetry, info).expect("valid")
    }

    #[test]
    fn zone_flux_of_an_isotropic_source_is_its_solid_angle() {
        let d = planes(
            vec![0.0],
            &[[1000.0, 1000.0]],
            crate::photometry::Symmetry::Rotational,
        );
        let rad = f64::to_radians;
        let exact = |c0: f64, c1: f64, g0: f64, g1: f64| {
            1000.0 * rad(c1 - c0) * (rad(g0).cos() - rad(g1).cos())
        };
        let got = zone_flux_lm(&d, 10.0, 100.0, 20.0, 75.0);
        assert!((got - exact(10.0, 100.0, 20.0, 75.0)).abs() < 1e-9 * got);
        // Wrapping through C 360 and the full circle.
        let wrap = zone_flux_lm(&d, 300.0, 30.0, 0.0, 90.0);
        assert!((wrap - exact(300.0, 390.0, 0.0, 90.0)).abs() < 1e-9 * wrap);
        let all = zone_flux_lm(&d, 0.0, 360.0, 0.0, 180.0);
        assert!((all - 4000.0 * std::f64::consts::PI).abs() < 1e-9 * all);
        assert!((all - luminous_flux_lm(&d)).abs() < 1e-9 * all);
    }

    #[test]
    fn zone_boundaries_between_planes_follow_the_interpolant() {
        // 1000 cd at C90 only, constant in gamma: I = 1000 C/90 on [0, 90], so
        // int_0^45 I dC = 1000 (pi/180) 45^2/180 and the lower hemisphere adds a factor 1.
        let z = [0.0, 0.0];
        let d = planes(
            vec![0.0, 90.0, 180.0, 270.0],
            &[z, [1000.0, 1000.0], z, z],
            crate::photometry::Symmetry::None,
        );
        let exact = 1000.0 * std::f64::consts::PI / 180.0 * 45.0 * 45.0 / 180.0;
        let got = zone_flux_lm(&d, 0.0, 45.0, 0.0, 90.0);
        assert!((got - exact).abs() < 1e-9 * exact, "{got} vs {exact}");
        // C 315 -> 45 through 360 sees only the rising half from C0.
        let wrap = zone_flux_lm(&d, 315.0, 45.0, 0.0, 90.0);
        assert!((wrap - exact).abs() < 1e-9 * exact);
        // The four quadrants add up to the total.
        let q: f64 = (0..4)
            .map(|k| zone_flux_lm(&d, 90.0 * k as f64, 90.0 * (k + 1) as f64, 0.0, 180.0))
            .sum();
        assert!((q - luminous_flux_lm(&d)).abs() < 1e-9 * q);
    }
}
