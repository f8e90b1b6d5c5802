//! Exact unoccluded form-factor kernels, and the far-field kernel that takes over where the
//! exact ones lose their digits.
//!
//! * Point to polygon: Lambert's contour formula,
//!   `F = (1/2π) Σ_k γ_k n·(v_k × v_{k+1})/|v_k × v_{k+1}|` (vertices relative to the
//!   point), exact for any planar polygon wholly in front of the point.
//! * Polygon to polygon: the double contour (Stokes) form
//!   `A_i F_ij = (1/2π) ∮_i ∮_j ln r  dr_i · dr_j`, summed over edge pairs. Parallel edge
//!   pairs (all of them in an axis-aligned room) have a closed form; perpendicular pairs
//!   contribute nothing; other pairs integrate the closed-form inner line integral with
//!   Gauss–Legendre on a smoothstep substitution, which tames the log singularity where
//!   edges meet. Coordinates are shifted to patch i and scaled by the pair's size first,
//!   so the result does not depend on the scene's scale.
//! * Far field (centre distance > [`FAR_RATIO`] × the larger patch diameter): Gauss
//!   points on each patch (3×3, and 2×2 beyond [`FAR2_RATIO`]) with the point-to-point
//!   kernel `cos cos / (π r²)`. The closed forms cancel catastrophically far away (they
//!   return 0 at a ratio of 1e4 in f64); the far kernel's error at each switch is about
//!   1e-6 relative (measured by `print_far_errors`).
//! * A patch much smaller than its distance to the other's plane (a 1 mm² tile under a
//!   2 km plane) integrates the exact point-to-polygon kernel over 3×3 Gauss points.
//!
//! Both polygons are clipped to the other's front half-space first, so a patch that
//! straddles another's plane contributes only its visible part; pairs with nothing in
//! front (back-facing or coplanar) are 0 and callers skip them before calling.

use std::f64::consts::PI;
use std::sync::OnceLock;

use glam::DVec3;

/// Centre distance over the larger diameter beyond which the far-field kernel (3×3 Gauss
/// points per patch) is used; its relative error there is about 1e-6 and falls as r^-6.
pub const FAR_RATIO: f64 = 3.0;
/// Beyond this ratio 2×2 points per patch do (relative error below 1e-6, falling as r^-4).
pub const FAR2_RATIO: f64 = 12.0;
/// A patch smaller than this fraction of its distance to the other patch's plane is
/// integrated point by point (3×3 Gauss) with the exact point-to-polygon kernel.
pub const SMALL_RATIO: f64 = 0.05;

/// Gauss–Legendre nodes and weights on [0, 1] for `n` points (n ≤ 32), cached.
pub fn gauss_legendre(n: usize) -> &'static [(f64, f64)] {
    static TABLES: OnceLock<Vec<Vec<(f64, f64)>>> = OnceLock::new();
    let t = TABLES.get_or_init(|| (0..=32).map(compute_gauss).collect());
    &t[n.clamp(1, 32)]
}

fn compute_gauss(n: usize) -> Vec<(f64, f64)> {
    if n == 0 {
        return Vec::new();
    }
    let mut out = Vec::with_capacity(n);
    for i in 0..n {
        // Newton on P_n from the Chebyshev guess.
        let mut x = (PI * (i as f64 + 0.75) / (n as f64 + 0.5)).cos();
        let mut dp = 1.0;
        for _ in 0..100 {
            let (mut p0, mut p1) = (1.0, x);
            for k in 2..=n {
                let p2 = ((2 * k - 1) as f64 * x * p1 - (k - 1) as f64 * p0) / k as f64;
                p0 = p1;
                p1 = p2;
            }
            let pn = if n == 1 { x } else { p1 };
            let pm = if n == 1 { 1.0 } else { p0 };
            dp = n as f64 * (x * pn - pm) / (x * x - 1.0);
            let dx = pn / dp;
            x -= dx;
            if dx.abs() < 1e-16 {
                break;
            }
        }
        let w = 2.0 / ((1.0 - x * x) * dp * dp);
        out.push(((1.0 - x) * 0.5, w * 0.5));
    }
    out.sort_by(|a, b| a.0.total_cmp(&b.0));
    out
}

/// Area of a planar polygon.
pub fn polygon_area(poly: &[DVec3]) -> f64 {
    let mut s = DVec3::ZERO;
    for k in 1..poly.len().saturating_sub(1) {
        s += (poly[k] - poly[0]).cross(poly[k + 1] - poly[0]);
    }
    0.5 * s.length()
}

/// The part of `poly` on the front side of the plane through `p0` with normal `n`
/// (Sutherland–Hodgman). Points within a relative 1e-12 of the plane count as on it.
pub fn clip_front(poly: &[DVec3], p0: DVec3, n: DVec3, size: f64) -> Vec<DVec3> {
    let eps = 1e-12 * size;
    let d: Vec<f64> = poly.iter().map(|v| n.dot(*v - p0)).collect();
    if d.iter().all(|&x| x >= -eps) {
        return poly.to_vec();
    }
    let mut out = Vec::with_capacity(poly.len() + 2);
    for k in 0..poly.len() {
        let (a, b) = (poly[k], poly[(k + 1) % poly.len()]);
        let (da, db) = (d[k], d[(k + 1) % poly.len()]);
        if da >= -eps {
            out.push(a);
        }
        if (da >= -eps) != (db >= -eps) {
            let t = da / (da - db);
            out.push(a + (b - a) * t);
        }
    }
    if out.len() < 3 { Vec::new() } else { out }
}

/// Form factor from a differential area at `p` with unit normal `n` to a polygon
/// (any orientation), by Lambert's contour formula; the polygon is clipped to the front of
/// the point first. Exact for the unoccluded case.
pub fn point_to_polygon(p: DVec3, n: DVec3, poly: &[DVec3]) -> f64 {
    let size = poly
        .iter()
        .map(|v| (*v - p).length())
        .fold(0.0_f64, f64::max);
    let clipped = clip_front(poly, p, n, size);
    if clipped.len() < 3 {
        return 0.0;
    }
    let mut sum = 0.0;
    for k in 0..clipped.len() {
        let a = clipped[k] - p;
        let b = clipped[(k + 1) % clipped.len()] - p;
        let c = a.cross(b);
        let cl = c.length();
        if cl <= 1e-300 {
            continue;
        }
        let gamma = cl.atan2(a.dot(b));
        sum += gamma * n.dot(c) / cl;
    }
    (sum.abs() / (2.0 * PI)).min(1.0)
}

/// Sample points with area weights (summing to the area) on a planar polygon: an m×m
/// Gauss grid through the bilinear map of a quad, or m² sub-triangles with a 3-point
/// degree-2 rule each for anything else (fan-triangulated).
pub fn sample_points(poly: &[DVec3], m: usize) -> Vec<(DVec3, f64)> {
    let m = m.max(1);
    let mut out = Vec::new();
    if poly.len() == 4 {
        let g = gauss_legendre(m);
        let [p0, p1, p2, p3] = [poly[0], poly[1], poly[2], poly[3]];
        for &(u, wu) in g {
            for &(v, wv) in g {
                let p = p0 * ((1.0 - u) * (1.0 - v))
                    + p1 * (u * (1.0 - v))
                    + p2 * (u * v)
                    + p3 * ((1.0 - u) * v);
                let du = (p1 - p0) * (1.0 - v) + (p2 - p3) * v;
                let dv = (p3 - p0) * (1.0 - u) + (p2 - p1) * u;
                out.push((p, wu * wv * du.cross(dv).length()));
            }
        }
        return out;
    }
    for k in 1..poly.len().saturating_sub(1) {
        let (a, b, c) = (poly[0], poly[k], poly[k + 1]);
        let (e1, e2) = ((b - a) / m as f64, (c - a) / m as f64);
        let area = 0.5 * e1.cross(e2).length();
        for i in 0..m {
            for j in 0..m - i {
                // Upright sub-triangle, then the inverted one beside it.
                let o = a + e1 * i as f64 + e2 * j as f64;
                push_tri3(&mut out, o, o + e1, o + e2, area);
                if i + j + 1 < m {
                    push_tri3(&mut out, o + e1, o + e1 + e2, o + e2, area);
                }
            }
        }
    }
    out
}

fn push_tri3(out: &mut Vec<(DVec3, f64)>, a: DVec3, b: DVec3, c: DVec3, area: f64) {
    let w = area / 3.0;
    for (x, y, z) in [(4.0, 1.0, 1.0), (1.0, 4.0, 1.0), (1.0, 1.0, 4.0)] {
        out.push(((a * x + b * y + c * z) / 6.0, w));
    }
}

/// Largest distance from the centroid to a vertex, times two.
pub fn diameter(poly: &[DVec3]) -> f64 {
    let c = poly.iter().copied().sum::<DVec3>() / poly.len() as f64;
    2.0 * poly
        .iter()
        .map(|v| (*v - c).length())
        .fold(0.0_f64, f64::max)
}

/// A patch as the kernels see it, with its sample points computed once.
#[derive(Debug, Clone, Copy)]
pub struct PatchRef<'a> {
    /// Corners, counter-clockwise from the front.
    pub poly: &'a [DVec3],
    /// Unit normal.
    pub normal: DVec3,
    /// Centroid (mean of the corners).
    pub centroid: DVec3,
    /// [`diameter`].
    pub diameter: f64,
    /// `sample_points(poly, 2)`.
    pub samples2: &'a [(DVec3, f64)],
    /// `sample_points(poly, 3)`.
    pub samples3: &'a [(DVec3, f64)],
}

/// `A_i F_ij` between two planar polygons (counter-clockwise seen from their fronts) with
/// unit normals, unoccluded: the exact double-contour form near, the far-field quadrature
/// beyond [`FAR_RATIO`]. Symmetric in exact arithmetic; callers that need bit-exact
/// reciprocity call it with the pair in a fixed order.
pub fn coupling(pi: &[DVec3], ni: DVec3, pj: &[DVec3], nj: DVec3) -> f64 {
    let mk = |p: &[DVec3]| (sample_points(p, 2), sample_points(p, 3));
    let ((a2, a3), (b2, b3)) = (mk(pi), mk(pj));
    let r = |poly, normal, s2, s3| PatchRef {
        poly,
        normal,
        centroid: poly.iter().copied().sum::<DVec3>() / poly.len() as f64,
        diameter: diameter(poly),
        samples2: s2,
        samples3: s3,
    };
    coupling_ref(&r(pi, ni, &a2, &a3), &r(pj, nj, &b2, &b3))
}

/// [`coupling`] on prepared patches.
pub fn coupling_ref(a: &PatchRef, b: &PatchRef) -> f64 {
    let size = a.diameter.max(b.diameter);
    if size <= 0.0 {
        return 0.0;
    }
    let dist = (b.centroid - a.centroid).length();
    if dist > FAR2_RATIO * size {
        return far_samples(a.samples2, a.normal, b.samples2, b.normal);
    }
    if dist > FAR_RATIO * size {
        return far_samples(a.samples3, a.normal, b.samples3, b.normal);
    }
    // A patch small against its distance to the other's plane: integrate the exact
    // point-to-polygon kernel over it (the double contour would cancel its tiny edges).
    let (small, big) = if a.diameter <= b.diameter {
        (a, b)
    } else {
        (b, a)
    };
    if small.diameter < SMALL_RATIO * big.normal.dot(small.centroid - big.centroid).abs() {
        return small
            .samples3
            .iter()
            .map(|&(p, w)| w * point_to_polygon(p, small.normal, big.poly))
            .sum();
    }
    exact_coupling(a.poly, a.normal, b.poly, b.normal)
}

/// `Σ w_a w_b cos_a cos_b / (π r²)` over two sets of weighted points (front sides only).
pub fn far_samples(sa: &[(DVec3, f64)], ni: DVec3, sb: &[(DVec3, f64)], nj: DVec3) -> f64 {
    let mut sum = 0.0;
    for &(a, wa) in sa {
        for &(b, wb) in sb {
            let d = b - a;
            let r2 = d.length_squared();
            let ca = ni.dot(d);
            let cb = -nj.dot(d);
            if ca > 0.0 && cb > 0.0 {
                sum += wa * wb * ca * cb / (r2 * r2);
            }
        }
    }
    sum / PI
}

/// The far-field kernel: 2×2 Gauss points on each patch, `Σ w_a w_b cos_a cos_b / (π r²)`.
pub fn far_coupling(pi: &[DVec3], ni: DVec3, pj: &[DVec3], nj: DVec3) -> f64 {
    far_coupling_m(pi, ni, pj, nj, 2)
}

/// The far-field kernel with m×m Gauss points on each patch.
pub fn far_coupling_m(pi: &[DVec3], ni: DVec3, pj: &[DVec3], nj: DVec3, m: usize) -> f64 {
    far_samples(&sample_points(pi, m), ni, &sample_points(pj, m), nj)
}

/// The exact double-contour coupling, clipped to mutual front half-spaces.
pub fn exact_coupling(pi: &[DVec3], ni: DVec3, pj: &[DVec3], nj: DVec3) -> f64 {
    let ci = pi.iter().copied().sum::<DVec3>() / pi.len() as f64;
    let scale = diameter(pi).max(diameter(pj));
    if scale <= 0.0 {
        return 0.0;
    }
    // Normalised coordinates: origin at patch i, unit size.
    let to_local = |v: &DVec3| (*v - ci) / scale;
    let a: Vec<DVec3> = pi.iter().map(to_local).collect();
    let b: Vec<DVec3> = pj.iter().map(to_local).collect();
    let b = clip_front(&b, a[0], ni, 1.0);
    if b.len() < 3 {
        return 0.0;
    }
    let a = clip_front(&a, b[0], nj, 1.0);
    if a.len() < 3 {
        return 0.0;
    }
    let mut sum = 0.0;
    for k in 0..a.len() {
        let (a0, a1) = (a[k], a[(k + 1) % a.len()]);
        for l in 0..b.len() {
            sum += edge_pair(a0, a1, b[l], b[(l + 1) % b.len()]);
        }
    }
    // With both polygons counter-clockwise from their fronts the sum is positive.
    (sum / (2.0 * PI)).max(0.0) * scale * scale
}

/// First antiderivative of ½ ln(x² + h²) in x.
fn f1(x: f64, h: f64) -> f64 {
    let w = x * x + h * h;
    let lg = if w > 0.0 { 0.5 * x * w.ln() } else { 0.0 };
    let at = if h > 0.0 { h * (x / h).atan() } else { 0.0 };
    lg - x + at
}

/// Second antiderivative of ½ ln(x² + h²) in x.
fn f2(x: f64, h: f64) -> f64 {
    let w = x * x + h * h;
    let (lw, hl) = if w > 0.0 {
        (0.25 * w * w.ln(), 0.5 * h * h * w.ln())
    } else {
        (0.0, 0.0)
    };
    let at = if h > 0.0 { h * x * (x / h).atan() } else { 0.0 };
    lw - 0.25 * w - 0.5 * x * x + at - hl
}

/// `∫_a ∫_b ln r  dr_a · dr_b` over two segments.
fn edge_pair(a0: DVec3, a1: DVec3, b0: DVec3, b1: DVec3) -> f64 {
    let da = a1 - a0;
    let db = b1 - b0;
    let (la, lb) = (da.length(), db.length());
    if la <= 0.0 || lb <= 0.0 {
        return 0.0;
    }
    let (ua, ub) = (da / la, db / lb);
    let c = ua.dot(ub);
    if c.abs() < 1e-15 {
        return 0.0;
    }
    if ua.cross(ub).length_squared() < 1e-24 {
        // Parallel: ∫∫ ln r ds dt = f2(la-b1) - f2(-b1) - f2(la-b2) + f2(-b2), with b's
        // extent [b1, b2] measured along a from a0.
        let q0 = if c > 0.0 { b0 } else { b1 };
        let d = q0 - a0;
        let du = d.dot(ua);
        let h = (d - ua * du).length();
        let (t1, t2) = (du, du + lb);
        let j = f2(la - t1, h) - f2(-t1, h) - f2(la - t2, h) + f2(-t2, h);
        return c.signum() * j;
    }
    // Skew: Gauss on a (smoothstep substitution), closed-form inner integral along b.
    let mut s = 0.0;
    for &(x, w) in gauss_legendre(16) {
        let t = x * x * (3.0 - 2.0 * x);
        let jac = 6.0 * x * (1.0 - x);
        let p = a0 + da * t;
        let d = b0 - p;
        let du = d.dot(ub);
        let h = (d - ub * du).length();
        s += w * jac * (f1(du + lb, h) - f1(du, h));
    }
    c * s * la
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gauss_integrates_polynomials() {
        let g = gauss_legendre(5);
        let s: f64 = g.iter().map(|(x, w)| w * x.powi(9)).sum();
        assert!((s - 0.1).abs() < 1e-15, "{s}");
    }

    #[test]
    fn unit_squares_parallel_and_perpendicular() {
        let sq0 = [DVec3::ZERO, DVec3::X, DVec3::new(1.0, 1.0, 0.0), DVec3::Y];
        // Facing down at z = 1: counter-clockwise seen from below.
        let sq1 = [
            DVec3::Z,
            DVec3::new(0.0, 1.0, 1.0),
            DVec3::new(1.0, 1.0, 1.0),
            DVec3::new(1.0, 0.0, 1.0),
        ];
        let f = exact_coupling(&sq0, DVec3::Z, &sq1, -DVec3::Z);
        assert!((f - 0.1998248957).abs() < 1e-9, "{f}");
        // Perpendicular, common edge along x at y = 0: wall in y = 0 facing +y.
        let wall = [
            DVec3::ZERO,
            DVec3::new(0.0, 0.0, 1.0),
            DVec3::new(1.0, 0.0, 1.0),
            DVec3::X,
        ];
        let f = exact_coupling(&sq0, DVec3::Z, &wall, DVec3::Y);
        assert!((f - 0.2000437761).abs() < 1e-9, "{f}");
    }
}

#[cfg(test)]
mod far_tests {
    use super::*;
    /// Not a check: prints the far-field kernel's error against the exact one by distance,
    /// which is how the switch-over distances were chosen. Run with `--ignored --nocapture`.
    #[test]
    #[ignore = "prints a table for tuning; asserts nothing"]
    fn print_far_errors() {
        for m in [2, 3] {
            for c in [3.0, 5.0, 7.0, 10.0, 15.0, 20.0, 30.0] {
                let lo = [DVec3::ZERO, DVec3::X, DVec3::new(1.0, 1.0, 0.0), DVec3::Y];
                let hi = [
                    DVec3::Z * c,
                    DVec3::new(0.0, 1.0, c),
                    DVec3::new(1.0, 1.0, c),
                    DVec3::new(1.0, 0.0, c),
                ];
                let e = exact_coupling(&lo, DVec3::Z, &hi, -DVec3::Z);
                let f = far_coupling_m(&lo, DVec3::Z, &hi, -DVec3::Z, m);
                // Perpendicular, offset.
                let w = [
                    DVec3::new(0.0, c, 0.2),
                    DVec3::new(0.0, c, 1.2),
                    DVec3::new(1.0, c, 1.2),
                    DVec3::new(1.0, c, 0.2),
                ];
                let e2 = exact_coupling(&lo, DVec3::Z, &w, -DVec3::Y);
                let f2 = far_coupling_m(&lo, DVec3::Z, &w, -DVec3::Y, m);
                println!(
                    "m {m} c {c}: par {:.2e} perp {:.2e}",
                    (f - e) / e,
                    (f2 - e2) / e2
                );
            }
        }
    }
}
