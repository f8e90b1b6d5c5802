//! Linear least squares on the Legendre design matrix: thin Householder QR, with the SVD
//! for the condition number and as the fallback when the matrix is rank deficient.
//!
//! nalgebra's `QR::solve` is for square systems only, so the least-squares solution is
//! written out: A = QR (thin), x = R^-1 (Q^T b). The normal equations A^T A x = A^T b are
//! never formed: they square the condition number.

use nalgebra::{DMatrix, DVector};

use super::basis::legendre_values;

/// The design matrix `A[i][k] = P_k(x_i)`, one row per sample.
pub fn design_matrix(x: &[f64], degree: usize) -> DMatrix<f64> {
    let mut a = DMatrix::zeros(x.len(), degree + 1);
    let mut row = Vec::with_capacity(degree + 1);
    for (i, &xi) in x.iter().enumerate() {
        legendre_values(xi, degree, &mut row);
        for (k, v) in row.iter().enumerate() {
            a[(i, k)] = *v;
        }
    }
    a
}

/// sigma_max / sigma_min of a matrix (infinite when sigma_min is 0).
pub fn condition_number(a: &DMatrix<f64>) -> f64 {
    let s = a.clone().singular_values();
    let max = s.iter().cloned().fold(0.0, f64::max);
    let min = s.iter().cloned().fold(f64::INFINITY, f64::min);
    if min > 0.0 { max / min } else { f64::INFINITY }
}

/// One least-squares solve.
#[derive(Debug, Clone)]
pub struct Solution {
    /// Coefficients of P_0 .. P_degree.
    pub coefficients: Vec<f64>,
    /// Condition number of the design matrix (singular values).
    pub condition: f64,
    /// True when singular values below sigma_max * max(m, n) * eps were dropped (SVD path).
    pub rank_deficient: bool,
}

/// Solve min |A c - b| for the Legendre basis of `degree` on the samples `x`.
/// The caller guarantees at least `degree + 1` samples.
pub fn solve(x: &[f64], b: &[f64], degree: usize) -> Solution {
    let a = design_matrix(x, degree);
    let rhs = DVector::from_column_slice(b);
    let s = a.clone().singular_values();
    let smax = s.iter().cloned().fold(0.0, f64::max);
    let smin = s.iter().cloned().fold(f64::INFINITY, f64::min);
    let condition = if smin > 0.0 {
        smax / smin
    } else {
        f64::INFINITY
    };
    // A relative rank tolerance: nalgebra's SVD `eps` is absolute, so scale it by sigma_max.
    let tol = smax * (a.nrows().max(a.ncols()) as f64) * f64::EPSILON;
    if smin > tol {
        let qr = a.clone().qr();
        let qtb = qr.q().transpose() * &rhs;
        if let Some(c) = qr.r().solve_upper_triangular(&qtb) {
            return Solution {
                coefficients: c.iter().copied().collect(),
                condition,
                rank_deficient: false,
            };
        }
    }
    let svd = a.svd(true, true);
    let c = svd
        .solve(&rhs, tol.max(f64::MIN_POSITIVE))
        .map(|c| c.iter().copied().collect())
        .unwrap_or_else(|_| vec![0.0; degree + 1]);
    Solution {
        coefficients: c,
        condition,
        rank_deficient: true,
    }
}

/// Held-out error estimates of one degree.
#[derive(Debug, Clone, PartialEq)]
pub struct HeldOut {
    /// Root mean square of the exact leave-one-out residuals, r_i / (1 - h_i).
    pub loocv_rms: f64,
    /// Generalised cross-validation as an RMS: sqrt(RSS / m) / (1 - p / m).
    pub gcv_rms: f64,
    /// The largest leverage h_i (1 means the fit passes through that sample whatever it is).
    pub max_leverage: f64,
    /// The least-squares coefficients at this degree (empty where the degree is unusable).
    pub coefficients: Vec<f64>,
}

/// Every degree 0..=max of one curve, from one QR factorisation.
#[derive(Debug, Clone)]
pub struct Nested {
    /// Per degree.
    pub degrees: Vec<HeldOut>,
    r: DMatrix<f64>,
}

impl Nested {
    /// Condition number of the design matrix at `degree`: its singular values are those of
    /// the leading (degree + 1) block of R, since Q has orthonormal columns.
    pub fn condition(&self, degree: usize) -> f64 {
        let k = degree + 1;
        condition_number(&self.r.view((0, 0), (k, k)).clone_owned())
    }
}

/// Held-out error of every degree 0..=max_degree from one QR factorisation.
///
/// The leading k columns of a Householder QR are the QR of the leading k columns, so one
/// factorisation at the highest degree gives every lower degree: the fitted values are
/// Q_k Q_k^T b and the leverages h_i = sum_{j<k} Q_ij^2. The leave-one-out residual of
/// sample i is then r_i / (1 - h_i) exactly (the PRESS identity); generalised
/// cross-validation replaces each h_i by their mean p / m. Degrees whose new column adds
/// (numerically) nothing are marked infinite.
pub fn held_out(x: &[f64], b: &[f64], max_degree: usize) -> Nested {
    let m = x.len();
    let a = design_matrix(x, max_degree);
    let qr = a.qr();
    let q = qr.q();
    let r = qr.r();
    let rmax = (0..=max_degree)
        .map(|k| r[(k, k)].abs())
        .fold(0.0, f64::max);
    let rhs = DVector::from_column_slice(b);
    let qtb = q.transpose() * &rhs;
    let mut fitted = vec![0.0; m];
    let mut leverage = vec![0.0; m];
    let mut out = Vec::with_capacity(max_degree + 1);
    let mut dependent = false;
    let dead = HeldOut {
        loocv_rms: f64::INFINITY,
        gcv_rms: f64::INFINITY,
        max_leverage: 1.0,
        coefficients: Vec::new(),
    };
    for k in 0..=max_degree {
        if r[(k, k)].abs() <= rmax * (m as f64) * 1e-13 {
            dependent = true;
        }
        for i in 0..m {
            fitted[i] += q[(i, k)] * qtb[k];
            leverage[i] += q[(i, k)] * q[(i, k)];
        }
        let p = (k + 1) as f64;
        if dependent || p >= m as f64 {
            out.push(dead.clone());
            continue;
        }
        // Back substitution on the leading block: R_k c = (Q^T b)_k.
        let mut c = vec![0.0; k + 1];
        for i in (0..=k).rev() {
            let mut acc = qtb[i];
            for j in i + 1..=k {
                acc -= r[(i, j)] * c[j];
            }
            c[i] = acc / r[(i, i)];
        }
        let mut rss = 0.0;
        let mut press = 0.0;
        let mut max_leverage: f64 = 0.0;
        for i in 0..m {
            let e = b[i] - fitted[i];
            rss += e * e;
            let h = leverage[i].min(1.0);
            max_leverage = max_leverage.max(h);
            let denom = 1.0 - h;
            press += if denom > 1e-12 {
                (e / denom).powi(2)
            } else {
                f64::INFINITY
            };
        }
        out.push(HeldOut {
            loocv_rms: (press / m as f64).sqrt(),
            gcv_rms: (rss / m as f64).sqrt() / (1.0 - p / m as f64),
            max_leverage,
            coefficients: c,
        });
    }
    Nested { degrees: out, r }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn recovers_an_exact_polynomial() {
        let x: Vec<f64> = (0..20).map(|i| -1.0 + i as f64 / 9.5).collect();
        let b: Vec<f64> = x.iter().map(|t| 1.0 + 2.0 * t - 3.0 * t * t).collect();
        let s = solve(&x, &b, 2);
        // 1 + 2x - 3x^2 = (1 - 1) P0 + 2 P1 - 2 P2.
        let expect = [0.0, 2.0, -2.0];
        for (c, e) in s.coefficients.iter().zip(expect) {
            assert!((c - e).abs() < 1e-12, "{c} vs {e}");
        }
        assert!(!s.rank_deficient);
    }

    #[test]
    fn rank_deficient_goes_through_svd_without_nan() {
        // Three samples at one x: only the constant is determined.
        let s = solve(&[0.2, 0.2, 0.2], &[1.0, 2.0, 3.0], 2);
        assert!(s.rank_deficient);
        assert!(s.coefficients.iter().all(|c| c.is_finite()));
    }

    #[test]
    fn loocv_is_exact_leave_one_out() {
        let x: Vec<f64> = (0..12).map(|i| -1.0 + i as f64 / 5.5).collect();
        let b: Vec<f64> = x
            .iter()
            .enumerate()
            .map(|(i, t)| t * t + 0.01 * ((i * 7 % 5) as f64 - 2.0))
            .collect();
        let fast = held_out(&x, &b, 3);
        // Brute force at degree 2.
        let mut sum = 0.0;
        for i in 0..x.len() {
            let xs: Vec<f64> = (0..x.len()).filter(|&j| j != i).map(|j| x[j]).collect();
            let bs: Vec<f64> = (0..x.len()).filter(|&j| j != i).map(|j| b[j]).collect();
            let s = solve(&xs, &bs, 2);
            let e = b[i] - super::super::basis::legendre_eval(&s.coefficients, x[i]);
            sum += e * e;
        }
        let brute = (sum / x.len() as f64).sqrt();
        let f = fast.degrees[2].loocv_rms;
        let c = &fast.degrees[2].coefficients;
        let s = solve(&x, &b, 2);
        for (a, b) in c.iter().zip(&s.coefficients) {
            assert!((a - b).abs() < 1e-12);
        }
        assert!((fast.condition(2) - s.condition).abs() < 1e-9 * s.condition);
        assert!((f - brute).abs() < 1e-12 * brute.max(1.0), "{f} vs {brute}");
    }
}
