//! The direct stage: inverse square and cosine, orientation and flux, flux on a floor
//! (AC-01..AC-03).

use super::*;

#[test]
fn ac01_inverse_square_and_cosine() {
    let m = box_room(DVec3::new(10.0, 10.0, 4.0), 1.0, 0.0);
    let src = DVec3::new(5.0, 5.0, 2.0);
    let g = Geometry::new(&m, &[src]);
    let l = [lum(isotropic(1000.0), src)];
    for (r, table) in [
        (0.0, 250.0),
        (1.0, 178.8854),
        (2.0, 88.3883),
        (3.0, 42.6692),
    ] {
        let d: f64 = (4.0_f64 + r * r).sqrt();
        let (eh, ev) = (1000.0 * 2.0 / d.powi(3), 1000.0 * r / d.powi(3));
        assert!((eh - table).abs() < 1e-4);
        let p = DVec3::new(5.0 + r, 5.0, 0.0);
        let (e, rays) = illuminance_at(&g, &l, p, DVec3::Z, &[]);
        assert!(rel(e, eh) < 1e-8, "r {r}: {e}");
        assert_eq!(rays, 0, "an empty convex room casts no shadow rays");
        if r > 0.0 {
            let (e, _) = illuminance_at(&g, &l, p, -DVec3::X, &[]);
            assert!(rel(e, ev) < 1e-8, "vertical r {r}: {e}");
        }
    }
}

#[test]
fn ac02_distribution_orientation_and_flux() {
    let m = box_room(DVec3::new(10.0, 10.0, 4.0), 1.0, 0.0);
    let src = DVec3::new(5.0, 5.0, 2.0);
    let g = Geometry::new(&m, &[src]);
    // (a) cosine distribution, 1° table.
    let cosine = rotational(|g: f64| 1000.0 * g.to_radians().cos().max(0.0), 1.0);
    let l = [lum(cosine, src)];
    for (r, want) in [(0.0, 250.0), (1.0, 160.0), (2.0, 62.5), (3.0, 23.6686391)] {
        let (e, _) = illuminance_at(&g, &l, DVec3::new(5.0 + r, 5.0, 0.0), DVec3::Z, &[]);
        assert!(rel(e, want) < 1e-3, "r {r}: {e}");
    }
    assert!(rel(l[0].flux_lm(), 1000.0 * std::f64::consts::PI) < 1e-3);
    // (b) asymmetric, 5° planes, 1° gamma.
    let cs: Vec<f64> = (0..=72).map(|k| k as f64 * 5.0).collect();
    let gs: Vec<f64> = (0..=180).map(|k| k as f64).collect();
    let mut tab = Vec::new();
    for &c in &cs {
        for &gm in &gs {
            let (c, gm): (f64, f64) = (c.to_radians(), gm.to_radians());
            tab.push((1000.0 * gm.cos() * (1.0 + 0.5 * c.cos() + 0.25 * c.sin())).max(0.0));
        }
    }
    let d = Distribution::new(cs, gs, tab, Symmetry::None, LuminaireInfo::named("a")).unwrap();
    let l = [lum(Arc::new(d), src)];
    for (x, y, want) in [
        (1.0, 0.0, 240.0),
        (0.0, 1.0, 200.0),
        (-1.0, 0.0, 80.0),
        (0.0, -1.0, 120.0),
        (1.0, 1.0, 170.0367),
    ] {
        let (e, _) = illuminance_at(&g, &l, src + DVec3::new(x, y, -2.0), DVec3::Z, &[]);
        assert!(rel(e, want) < 1e-3, "({x},{y}): {e}");
    }
    // Rotating the luminaire 90° about z turns C0 to +y.
    let mut turned = l[0].clone();
    turned.rotation = DMat3::from_rotation_z(std::f64::consts::FRAC_PI_2);
    let (e, _) = illuminance_at(
        &g,
        &[turned],
        src + DVec3::new(0.0, 1.0, -2.0),
        DVec3::Z,
        &[],
    );
    assert!(rel(e, 240.0) < 1e-3, "{e}");
}

#[test]
fn ac03_flux_on_a_floor() {
    // The 4 m × 4 m floor of a box, 16 × 16 patches, under 1000 cd at 2 m.
    let mut m = Mesh::default();
    add_rect(
        &mut m,
        DVec3::ZERO,
        DVec3::X * 4.0,
        DVec3::Y * 4.0,
        16,
        16,
        0.0,
        "floor",
    );
    let src = DVec3::new(2.0, 2.0, 2.0);
    let g = Geometry::new(&m, &[src]);
    let d = direct(&g, &[lum(isotropic(1000.0), src)]);
    assert!(rel(d.incident_lm, 2094.3951024) < 1e-4, "{}", d.incident_lm);
    assert_eq!(d.rays, 0);
    // Cell-centre grid, m = 8: 131.4010 lx mean.
    let mut s = 0.0;
    for a in 0..8 {
        for b in 0..8 {
            let p = DVec3::new((a as f64 + 0.5) * 0.5, (b as f64 + 0.5) * 0.5, 0.0);
            s += illuminance_at(&g, &[lum(isotropic(1000.0), src)], p, DVec3::Z, &[]).0;
        }
    }
    assert!(rel(s / 64.0, 131.4010) < 1e-6, "{}", s / 64.0);
    // One 1 m patch with the source 2 cm above its centre: adaptive splitting keeps the
    // flux right (Ω = 4 asin(ab / √((a²+4h²)(b²+4h²)))).
    let mut m = Mesh::default();
    add_rect(&mut m, DVec3::ZERO, DVec3::X, DVec3::Y, 1, 1, 0.0, "floor");
    let src = DVec3::new(0.5, 0.5, 0.02);
    let g = Geometry::new(&m, &[src]);
    let d = direct(&g, &[lum(isotropic(100.0), src)]);
    let h: f64 = 0.02;
    let omega = 4.0 * (1.0 / (1.0 + 4.0 * h * h)).asin();
    assert!(
        rel(d.incident_lm, 100.0 * omega) < 1e-3,
        "{} vs {}",
        d.incident_lm,
        100.0 * omega
    );
}
