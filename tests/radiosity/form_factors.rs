//! Form factors: point to rectangle, rectangle pairs, disks, closure and reciprocity
//! (AC-04..AC-08).

use super::*;

#[test]
fn ac04_ac05_point_to_rectangle() {
    let up = DVec3::Z;
    // Corner under a parallel rectangle a × b at c (facing down).
    for (a, b, c, want) in [(1.0, 1.0, 1.0, 0.1385316060), (2.0, 1.0, 1.0, 0.1673750099)] {
        let r = square(DVec3::Z * c, DVec3::Y * b, DVec3::X * a);
        assert!((point_to_polygon(DVec3::ZERO, up, &r) - want).abs() < 1e-9);
    }
    let r = square(DVec3::new(-0.5, -0.5, 1.0), DVec3::Y, DVec3::X);
    assert!((point_to_polygon(DVec3::ZERO, up, &r) - 0.2394564705).abs() < 1e-9);
    let r = square(DVec3::new(-2.0, -2.0, 2.0), DVec3::Y * 4.0, DVec3::X * 4.0);
    assert!((point_to_polygon(DVec3::ZERO, up, &r) - 0.5541264240).abs() < 1e-9);
    // Perpendicular: plane y = d, x in [0, w], z in [0, h].
    for (w, h, d, want) in [
        (1.0, 1.0, 1.0, 0.0557341970),
        (2.0, 1.0, 1.0, 0.0686972989),
        (1.0, 2.0, 1.0, 0.0950679412),
    ] {
        let r = square(DVec3::Y * d, DVec3::Z * h, DVec3::X * w);
        let f = point_to_polygon(DVec3::ZERO, up, &r);
        assert!((f - want).abs() < 1e-9, "{w} {h} {d}: {f}");
    }
}

#[test]
fn ac06_rectangle_pairs() {
    for (a, b, c, want) in [
        (1.0, 1.0, 1.0, 0.1998248957),
        (1.0, 1.0, 0.1, 0.8269945224),
        (1.0, 1.0, 10.0, 0.0031620568),
        (2.0, 1.0, 1.0, 0.2858753849),
        (1000.0, 1.0, 1.0, 0.4139341981),
    ] {
        let lo = square(DVec3::ZERO, DVec3::X * a, DVec3::Y * b);
        let hi = square(DVec3::Z * c, DVec3::Y * b, DVec3::X * a);
        let f = coupling(&lo, DVec3::Z, &hi, -DVec3::Z) / (a * b);
        assert!(rel(f, want) < 1e-6, "{a} {b} {c}: {f}");
    }
    // Common edge along y (length l) at x = 0: surface 1 in z = 0 of width w (x in [0,w]),
    // surface 2 in x = 0 of height h.
    for (w, h, l, f12, f21) in [
        (1.0, 1.0, 1.0, 0.2000437761, 0.2000437761),
        (1.0, 2.0, 1.0, 0.2328526028, 0.1164263014),
        (1.0, 1.0, 1000.0, 0.2927829010, 0.2927829010),
        (1000.0, 1.0, 1.0, 0.0002499999, 0.2499999204),
        (0.001, 1.0, 1.0, 0.4985920231, 0.0004985920),
    ] {
        let s1 = square(DVec3::ZERO, DVec3::X * w, DVec3::Y * l);
        let s2 = square(DVec3::ZERO, DVec3::Y * l, DVec3::Z * h);
        let g = coupling(&s1, DVec3::Z, &s2, DVec3::X);
        let (a, b) = (g / (w * l), g / (h * l));
        assert!((a - f12).abs() < 1e-9 + 1e-6 * f12, "{w} {h} {l}: F12 {a}");
        assert!((b - f21).abs() < 1e-9 + 1e-6 * f21, "{w} {h} {l}: F21 {b}");
    }
}

/// A regular polygon with the area of a disk of radius r (so the polygon's error is second
/// order in 1/n), counter-clockwise about `normal`.
fn disk(centre: DVec3, r: f64, n: usize, up: bool) -> Vec<DVec3> {
    let t = std::f64::consts::TAU / n as f64;
    let rr = r * (t / t.sin()).sqrt();
    (0..n)
        .map(|k| {
            let a = if up { k as f64 * t } else { -(k as f64) * t };
            centre + DVec3::new(rr * a.cos(), rr * a.sin(), 0.0)
        })
        .collect()
}

#[test]
fn ac07_disks() {
    let f = point_to_polygon(DVec3::ZERO, DVec3::Z, &disk(DVec3::Z, 1.0, 4096, false));
    assert!((f - 0.5).abs() < 1e-6, "{f}");
    for (r1, r2, h, want) in [(1.0, 1.0, 1.0, 0.3819660113), (0.5, 1.0, 1.0, 0.4688711259)] {
        let a = disk(DVec3::ZERO, r1, 256, true);
        let b = disk(DVec3::Z * h, r2, 256, false);
        let f = exact_coupling(&a, DVec3::Z, &b, -DVec3::Z) / (std::f64::consts::PI * r1 * r1);
        assert!((f - want).abs() < 1e-6, "{r1} {r2} {h}: {f}");
    }
}

#[test]
fn ac08_closure_and_reciprocity_in_a_closed_room() {
    let m = box_room(DVec3::new(1.0, 1.0, 1.0), 3.0, 0.5);
    let g = Geometry::new(&m, &[]);
    assert!(!g.can_occlude());
    let (gm, work) = transport::matrix(&g);
    let n = g.len();
    let mut worst: f64 = 0.0;
    for i in 0..n {
        let s: f64 = gm[i * n..(i + 1) * n].iter().sum::<f64>() / g.areas_m2[i];
        worst = worst.max((s - 1.0).abs());
        for j in 0..n {
            assert_eq!(gm[i * n + j], gm[j * n + i]);
        }
    }
    assert!(worst < 1e-9, "row-sum error {worst:e}");
    // Reciprocity of the kernel itself, called in both orders.
    let (i, j) = (0, n - 1);
    let gij = exact_coupling(&g.polys[i], g.normals[i], &g.polys[j], g.normals[j]);
    let gji = exact_coupling(&g.polys[j], g.normals[j], &g.polys[i], g.normals[i]);
    assert!(rel(gij, gji) < 1e-9);
    // Coplanar pairs (9 per face: 36 per face, 6 faces) are culled, not computed.
    assert_eq!(work.culled, 6 * 36);
    assert_eq!(work.rays, 0);
}
