//! The direct stage's energy balance and its sub-sources (issue 5): patch fluxes in a
//! closed room add up to the emitted flux; a large opening's sub-source grid covers its
//! length, width and height; the illuminance under a large Lambertian opening matches the
//! exact answer for a uniformly bright rectangle.

use std::sync::Arc;

use candela::mesh::Mesh;
use candela::photometry::{Distribution, IntensityModel, LuminaireInfo, LuminousShape, Symmetry};
use candela::radiosity::direct::illuminance_at;
use candela::radiosity::form_factor::point_to_polygon;
use candela::radiosity::luminaire::FIVE_TIMES;
use candela::radiosity::{Direct, Geometry, Luminaire, direct};
use glam::{DMat3, DVec3};

use crate::radiosity::{add_block, add_rect, box_room};

/// A rotationally symmetric table of `f(gamma)` at `step_deg`, with a luminous shape.
pub(crate) fn table(
    f: impl Fn(f64) -> f64,
    step_deg: f64,
    shape: LuminousShape,
) -> Arc<dyn IntensityModel> {
    let n = (180.0 / step_deg).round() as usize;
    let g: Vec<f64> = (0..=n).map(|k| k as f64 * step_deg).collect();
    let i: Vec<f64> = g.iter().map(|&x| f(x)).collect();
    let mut info = LuminaireInfo::named("t");
    info.luminous_shape = shape;
    Arc::new(Distribution::new(vec![0.0], g, i, Symmetry::Rotational, info).unwrap())
}

/// A downlight with some upward light and kinks every 5°: the shape of a measured table.
fn downlight(shape: LuminousShape) -> Arc<dyn IntensityModel> {
    table(
        |g: f64| 40.0 + 900.0 * g.to_radians().cos().max(0.0).powf(1.5),
        5.0,
        shape,
    )
}

fn rel_excess(d: &Direct) -> f64 {
    (d.incident_lm - d.emitted_lm) / d.emitted_lm
}

/// Stated tolerance of the direct stage's balance in a closed room without occluders.
const CLOSED_TOL: f64 = 1e-4;

#[test]
fn closed_room_point_luminaire_conserves_flux() {
    let m = box_room(DVec3::new(4.0, 5.0, 3.0), 4.0, 0.5);
    let at = DVec3::new(1.7, 2.2, 2.6);
    let g = Geometry::new(&m, &[at]);
    let l = Luminaire::new(downlight(LuminousShape::Point), at, DMat3::IDENTITY, 1.0);
    let d = direct(&g, &[l]);
    let e = rel_excess(&d);
    assert!(
        e.abs() < CLOSED_TOL,
        "incident {} emitted {} ({e:e})",
        d.incident_lm,
        d.emitted_lm
    );
    // An isotropic source sees only exact solid angles: 4π I to rounding.
    let iso = table(|_| 100.0, 90.0, LuminousShape::Point);
    let d = direct(&g, &[Luminaire::new(iso, at, DMat3::IDENTITY, 1.0)]);
    assert!(rel_excess(&d).abs() < 1e-12, "{:e}", rel_excess(&d));
}

#[test]
fn closed_room_large_opening_near_the_ceiling_conserves_flux() {
    // A 0.6 m box opening 0.1 m tall whose top is 5 cm under the ceiling, and a 0.6 m disk
    // 2 cm under it, tilted: the sub-source grids are at their finest on the ceiling.
    let m = box_room(DVec3::new(4.0, 4.0, 3.0), 4.0, 0.5);
    let boxed = LuminousShape::Box {
        length_m: 0.6,
        width_m: 0.6,
        height_m: 0.1,
    };
    let disk = LuminousShape::Ellipse {
        length_m: 0.6,
        width_m: 0.6,
    };
    let tilt = DMat3::from_rotation_x(0.3);
    for (shape, at, rot) in [
        (boxed, DVec3::new(2.0, 2.0, 2.9), DMat3::IDENTITY),
        (disk, DVec3::new(1.3, 2.4, 2.9), tilt),
    ] {
        let g = Geometry::new(&m, &[at]);
        let l = Luminaire::new(downlight(shape.clone()), at, rot, 1.0);
        let d = direct(&g, std::slice::from_ref(&l));
        let e = rel_excess(&d);
        assert!(
            e.abs() < CLOSED_TOL,
            "{shape:?}: {} vs {} ({e:e})",
            d.incident_lm,
            d.emitted_lm
        );
        // The per-point rule of the old stage mixed grids and gained flux; this one must
        // not (and must really have split the opening).
        assert!(l.sub_sources(0.05).len() > 16);
    }
}

#[test]
fn closed_room_with_a_block_balances_within_the_shadow_sampling() {
    // A table-like block casts a shadow: the floor's shadowed part and the block's lit
    // faces are sampled separately, so the balance holds to the shadow-edge sampling.
    let mut m = box_room(DVec3::new(4.0, 4.0, 3.0), 4.0, 0.5);
    add_block(
        &mut m,
        DVec3::new(1.3, 1.5, 0.7),
        DVec3::new(2.5, 2.3, 0.75),
        8.0,
        0.5,
        "block",
    );
    let at = DVec3::new(2.0, 2.0, 2.9);
    let g = Geometry::new(&m, &[at]);
    assert!(g.can_occlude());
    let iso = table(|_| 100.0, 90.0, LuminousShape::Point);
    let d = direct(&g, &[Luminaire::new(iso, at, DMat3::IDENTITY, 1.0)]);
    assert!(d.rays > 0);
    // Solid angle of an axis-aligned horizontal rectangle `h` below `at`: corner
    // rectangles, atan(xy / (h √(x² + y² + h²))) each (AC-03's formula, by corners).
    let omega_at = |x0: f64, x1: f64, y0: f64, y1: f64, h: f64| -> f64 {
        let c = |x: f64, y: f64| (x * y / (h * (x * x + y * y + h * h).sqrt())).atan();
        let (x0, x1, y0, y1) = (x0 - at.x, x1 - at.x, y0 - at.y, y1 - at.y);
        c(x1, y1) - c(x0, y1) - c(x1, y0) + c(x0, y0)
    };
    let omega = |x0, x1, y0, y1| omega_at(x0, x1, y0, y1, at.z);
    // Each floor patch against the exact solid angle of its lit part (the shadow is the
    // block top's outline projected from the source).
    let k = 2.9 / 2.15;
    let (sx0, sx1, sy0, sy1) = (
        2.0 + (1.3 - 2.0) * k,
        2.0 + (2.5 - 2.0) * k,
        2.0 + (1.5 - 2.0) * k,
        2.0 + (2.3 - 2.0) * k,
    );
    let (mut worst, mut floor) = (0.0f64, 0.0);
    for (i, p) in m.patches.iter().enumerate() {
        if p.object != 0 {
            continue;
        }
        let poly = &g.polys[i];
        let (x0, x1) = (
            poly.iter().map(|v| v.x).fold(9.0, f64::min),
            poly.iter().map(|v| v.x).fold(-9.0, f64::max),
        );
        let (y0, y1) = (
            poly.iter().map(|v| v.y).fold(9.0, f64::min),
            poly.iter().map(|v| v.y).fold(-9.0, f64::max),
        );
        let whole = omega(x0, x1, y0, y1);
        let mut w = whole;
        let (ix0, ix1, iy0, iy1) = (x0.max(sx0), x1.min(sx1), y0.max(sy0), y1.min(sy1));
        if ix0 < ix1 && iy0 < iy1 {
            w -= omega(ix0, ix1, iy0, iy1);
        }
        let got = d.lux[i] * p.area_m2;
        worst = worst.max((got - 100.0 * w).abs() / (100.0 * whole));
        floor += got;
    }
    eprintln!("worst floor patch error {worst:e} of its unshadowed flux");
    assert!(worst < 1e-2, "{worst}");
    // The block's top gets I Ω exactly (no shadow on it), and the floor loses as much.
    let top: f64 = m
        .patches
        .iter()
        .enumerate()
        .filter(|(_, p)| p.object == 3 && p.normal.z > 0.5)
        .map(|(k, p)| d.lux[k] * p.area_m2)
        .sum();
    let top_exact = 100.0 * omega_at(1.3, 2.5, 1.5, 2.3, 2.15);
    assert!(
        (top / top_exact - 1.0).abs() < 1e-12,
        "{top} vs {top_exact}"
    );
    let floor_exact = 100.0 * omega_at(0.0, 4.0, 0.0, 4.0, 2.9) - top_exact;
    assert!(
        (floor / floor_exact - 1.0).abs() < 1e-4,
        "{floor} vs {floor_exact}"
    );
    let e = rel_excess(&d);
    assert!(
        e.abs() < 2e-5,
        "{} vs {} ({e:e})",
        d.incident_lm,
        d.emitted_lm
    );
}

/// A uniformly bright square opening (side `a`, centred at `centre`, facing down) as a
/// Lambertian luminaire of `i0` cd on its axis.
pub(crate) fn lambert_square(a: f64, i0: f64, centre: DVec3) -> Luminaire {
    let model = table(
        |g: f64| i0 * g.to_radians().cos().max(0.0),
        0.5,
        LuminousShape::Rectangle {
            length_m: a,
            width_m: a,
        },
    );
    Luminaire::new(model, centre, DMat3::IDENTITY, 1.0)
}

/// Exact illuminance at `p` (normal +z) under the square: `E = L π F`, with `L = I0 / a²`
/// and F the point-to-polygon form factor (Lambert's contour formula).
pub(crate) fn exact_lux(a: f64, i0: f64, centre: DVec3, p: DVec3) -> f64 {
    let h = 0.5 * a;
    let sq = [
        centre + DVec3::new(-h, -h, 0.0),
        centre + DVec3::new(-h, h, 0.0),
        centre + DVec3::new(h, h, 0.0),
        centre + DVec3::new(h, -h, 0.0),
    ];
    i0 / (a * a) * std::f64::consts::PI * point_to_polygon(p, DVec3::Z, &sq)
}

#[test]
fn illuminance_under_a_large_lambertian_square_matches_the_exact_answer() {
    let (a, i0) = (1.0, 1000.0);
    for d in [0.4, 0.7, 1.0, 2.0, 3.5] {
        assert!(d < FIVE_TIMES * a);
        let centre = DVec3::new(2.0, 2.0, d);
        let lum = lambert_square(a, i0, centre);
        // A 4 cm floor patch under the centre and one under a corner.
        let mut m = Mesh::default();
        for o in [DVec3::new(1.98, 1.98, 0.0), DVec3::new(2.48, 2.48, 0.0)] {
            add_rect(
                &mut m,
                o,
                DVec3::X * 0.04,
                DVec3::Y * 0.04,
                1,
                1,
                0.0,
                "floor",
            );
        }
        let g = Geometry::new(&m, &[centre]);
        let res = direct(&g, std::slice::from_ref(&lum));
        for (k, o) in [DVec3::new(2.0, 2.0, 0.0), DVec3::new(2.5, 2.5, 0.0)]
            .into_iter()
            .enumerate()
        {
            let want = exact_lux(a, i0, centre, o);
            let (point, _) = illuminance_at(&g, std::slice::from_ref(&lum), o, DVec3::Z, &[]);
            assert!(
                (point / want - 1.0).abs() < 0.01,
                "d {d} point {k}: {point} vs {want}"
            );
            // The patch's mean against the exact mean (3×3 Gauss over the patch).
            let pts = candela::radiosity::form_factor::sample_points(&g.polys[k], 3);
            let mean = pts
                .iter()
                .map(|&(p, w)| w * exact_lux(a, i0, centre, p))
                .sum::<f64>()
                / g.areas_m2[k];
            let got = res.lux[k];
            assert!(
                (got / mean - 1.0).abs() < 0.01,
                "d {d} patch {k}: {got} vs {mean}"
            );
        }
        // The point-source law alone is off by more than that nearer than 2a.
        if d < 2.0 * a {
            let far = i0 / (d * d);
            assert!((far / exact_lux(a, i0, centre, DVec3::new(2.0, 2.0, 0.0)) - 1.0).abs() > 0.02);
        }
    }
}

#[test]
fn sub_sources_split_the_opening_height_and_keep_to_its_outline() {
    let boxed = Luminaire::new(
        downlight(LuminousShape::Box {
            length_m: 0.5,
            width_m: 0.5,
            height_m: 0.2,
        }),
        DVec3::new(1.0, 1.0, 2.0),
        DMat3::IDENTITY,
        1.0,
    );
    assert_eq!(boxed.opening_height_m, 0.2);
    assert_eq!(boxed.grid_counts(10.0), [1, 1, 1]);
    assert_eq!(boxed.grid_counts(0.5), [5, 5, 2]);
    let s = boxed.sub_sources(0.5);
    assert_eq!(s.len(), 50);
    let share: f64 = s.iter().map(|x| x.1).sum();
    assert!((share - 1.0).abs() < 1e-12);
    let zs: std::collections::BTreeSet<i64> =
        s.iter().map(|x| (x.0.z * 1e6).round() as i64).collect();
    assert_eq!(
        zs.into_iter().collect::<Vec<_>>(),
        vec![1_950_000, 2_050_000]
    );
    // The grid's centroid is the photometric centre.
    let c: DVec3 = s.iter().map(|x| x.0 * x.1).sum();
    assert!((c - boxed.position).length() < 1e-12);
    // A cylinder keeps the cells inside its circle; the total cap holds close up.
    let cyl = Luminaire::new(
        downlight(LuminousShape::VerticalCylinder {
            length_m: 0.5,
            width_m: 0.5,
            height_m: 0.1,
        }),
        DVec3::ZERO,
        DMat3::IDENTITY,
        1.0,
    );
    for (p, _) in cyl.sub_sources(0.3) {
        assert!(p.x * p.x + p.y * p.y <= 0.25 * 0.25 + 1e-12, "{p}");
    }
    let [a, b, c] = cyl.grid_counts(0.001);
    assert!(a * b * c <= candela::radiosity::luminaire::MAX_SUB_SOURCES);
}

#[test]
fn demo_room_direct_balance_is_not_negative() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let path = root.join("fixtures/scenes/table-chair.toml");
    let (scene, _, _) = candela::scene::load(&path).unwrap();
    let lums = crate::util::scene_luminaires(&scene);
    let mut extra: Vec<DVec3> = lums.iter().map(|l| l.position).collect();
    for g in &scene.grids {
        extra.extend(g.points());
    }
    let mesh = candela::pipeline::mesh_stage::mesh_scene(&scene, &lums, &extra).unwrap();
    let g = Geometry::new(&mesh, &extra);
    let d = direct(&g, &lums);
    // The room is closed, so nothing should be lost. Measured: lost = +9.4e-7 of the
    // emitted flux (it was -1.03e-3, -5.0 lm, with the per-point sub-source grids). The
    // residual is quadrature noise of either sign at about 1e-6 (5e-6 on finer meshes),
    // so the first bound has little margin: a mesh change can flip it.
    let lost = d.emitted_lm - d.incident_lm;
    assert!(
        lost >= -1e-6 * d.emitted_lm,
        "lost {lost} of {}",
        d.emitted_lm
    );
    assert!(
        lost.abs() < 1e-5 * d.emitted_lm,
        "lost {lost} of {}",
        d.emitted_lm
    );
}
