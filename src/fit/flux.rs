//! Flux of any [`IntensityModel`], by one quadrature rule, so that the flux of a fit and of
//! the data it came from are compared like for like.
//!
//! Rule: Phi = integral over C of integral over gamma of I sin(gamma). In C, the trapezoid
//! rule over the planes of the full circle (exact for both models, which are linear in C
//! between planes). In gamma, 4-point Gauss-Legendre on each interval of the angle grid:
//! exact to rounding for the linear interpolation of a table times sin(gamma), and
//! converged for a polynomial of modest degree on a 5-degree or finer grid.

use crate::photometry::IntensityModel;

/// Gauss-Legendre nodes and weights on [-1, 1], 4 points.
const GL4: [(f64, f64); 4] = [
    (-0.861_136_311_594_052_6, 0.347_854_845_137_453_9),
    (-0.339_981_043_584_856_3, 0.652_145_154_862_546_1),
    (0.339_981_043_584_856_3, 0.652_145_154_862_546_1),
    (0.861_136_311_594_052_6, 0.347_854_845_137_453_9),
];

/// Integral of I(c, gamma) sin(gamma) d gamma (radians) along one plane, over the grid.
fn plane_integral(model: &dyn IntensityModel, c_deg: f64, gamma_deg: &[f64]) -> f64 {
    let mut sum = 0.0;
    for w in gamma_deg.windows(2) {
        let (a, b) = (w[0].to_radians(), w[1].to_radians());
        let half = 0.5 * (b - a);
        let mid = 0.5 * (a + b);
        for (t, wt) in GL4 {
            let g = mid + half * t;
            sum += wt * half * model.intensity_cd(c_deg, g.to_degrees()) * g.sin();
        }
    }
    sum
}

/// Luminous flux in lm of `model`, integrated over the gamma grid `gamma_deg` and the full
/// circle of planes `c_full_deg` (increasing, from 0 to 360 inclusive).
pub fn flux_lm(model: &dyn IntensityModel, c_full_deg: &[f64], gamma_deg: &[f64]) -> f64 {
    if c_full_deg.len() < 2 {
        return 2.0 * std::f64::consts::PI * plane_integral(model, 0.0, gamma_deg);
    }
    let values: Vec<f64> = c_full_deg
        .iter()
        .map(|&c| plane_integral(model, c, gamma_deg))
        .collect();
    let mut sum = 0.0;
    for i in 0..c_full_deg.len() - 1 {
        let dc = (c_full_deg[i + 1] - c_full_deg[i]).to_radians();
        sum += 0.5 * dc * (values[i] + values[i + 1]);
    }
    sum
}
