//! Receivers nearer a luminaire than its sub-source grid can serve (issue 9): a ceiling a
//! few centimetres over a large opening, against the exact answer for a uniformly bright
//! square (Lambert's contour formula). The budgeted stage once read 1,038 lx on such
//! patches at one budget and 406 at another, aliasing of two capped grids; here the
//! capped grid alone erred by 30 % at τ = 0.1.

use candela::mesh::Mesh;
use candela::radiosity::direct_points::illuminance_at_within;
use candela::radiosity::form_factor::sample_points;
use candela::radiosity::{Geometry, direct_within};
use glam::{DMat3, DVec3};

use crate::radiosity::add_rect;
use crate::radiosity_direct::{exact_lux, lambert_square};

const SIDE_M: f64 = 0.6;
const I0_CD: f64 = 1000.0;
/// The opening's centre, facing up, 5 cm under the ceiling.
const CENTRE: DVec3 = DVec3::new(2.0, 2.0, 2.95);
const CEILING_M: f64 = 3.0;

/// Exact illuminance at a ceiling point: the mirror image of a floor point under the
/// same square facing down.
fn exact_at(p: DVec3) -> f64 {
    let mirrored = DVec3::new(p.x, p.y, 2.0 * CENTRE.z - p.z);
    exact_lux(SIDE_M, I0_CD, CENTRE, mirrored)
}

/// A 0.9 m square of 3 cm ceiling patches over the opening, facing down.
fn ceiling() -> (Geometry, candela::radiosity::Luminaire) {
    let mut lum = lambert_square(SIDE_M, I0_CD, CENTRE);
    lum.rotation = DMat3::from_rotation_x(std::f64::consts::PI);
    let mut m = Mesh::default();
    let o = DVec3::new(CENTRE.x - 0.45, CENTRE.y - 0.45, CEILING_M);
    add_rect(
        &mut m,
        o,
        DVec3::Y * 0.9,
        DVec3::X * 0.9,
        30,
        30,
        0.8,
        "ceiling",
    );
    (Geometry::new(&m, &[CENTRE]), lum)
}

/// Measured: mean 1.26e-2 and worst 4.8e-2 at τ = 0.1, mean 1.23e-2 and worst 1.9e-2 at
/// 0.03 (the capped grid alone: worst 0.30 at τ = 0.1). The mean stops falling at about
/// 1.3 % because a near receiver gets at most `near_field::MAX_SUB_SOURCES_NEAR` (128)
/// cells; 1024 gave 2.5e-3 at 0.03 (and cost the office's direct stage 110 s instead of
/// 17 when it was last tried there). It was 2.0e-2 while a cell's distance was measured
/// from the sphere around the patch, not from its plane: every cell under a patch then
/// counted as touching it.
#[test]
fn a_ceiling_over_a_large_opening_matches_the_exact_answer() {
    let (g, lum) = ceiling();
    for tol in [0.1, 0.03] {
        let got = direct_within(&g, std::slice::from_ref(&lum), tol);
        let (mut num, mut den, mut worst) = (0.0, 0.0, 0.0f64);
        for i in 0..g.len() {
            let pts = sample_points(&g.polys[i], 4);
            let want = pts.iter().map(|&(p, w)| w * exact_at(p)).sum::<f64>() / g.areas_m2[i];
            let e = (got.lux[i] - want).abs();
            (num, den, worst) = (num + e, den + want, worst.max(e / want));
        }
        eprintln!("tau {tol}: mean {:.2e}, worst {worst:.2e}", num / den);
        assert!(num / den < 0.015, "tau {tol}: mean {}", num / den);
        assert!(
            worst < 0.6 * tol.max(0.05) + 0.02,
            "tau {tol}: worst {worst}"
        );
    }
}

#[test]
fn a_point_on_a_ceiling_over_a_large_opening_matches_the_exact_answer() {
    let (g, lum) = ceiling();
    for tol in [0.1, 0.03] {
        for (x, y) in [(0.0, 0.0), (0.13, 0.07), (0.29, 0.0), (0.4, 0.35)] {
            let p = DVec3::new(CENTRE.x + x, CENTRE.y + y, CEILING_M);
            let lums = std::slice::from_ref(&lum);
            let (got, _) = illuminance_at_within(&g, lums, p, -DVec3::Z, tol);
            let want = exact_at(p);
            assert!(
                (got / want - 1.0).abs() < tol,
                "tau {tol} at {p}: {got} vs {want}"
            );
        }
    }
}
