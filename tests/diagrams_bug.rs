//! TM-15-11 zone lumens and the B-U-G rating against the exact zone lumens of an
//! isotropic source (closed form per band), the `<=` boundary of the tables, and the street side.

use std::f64::consts::PI;

use crate::util::{candela_in, test_dir};
use candela::datasheet::bug::{BugRating, ZoneLumens, bug_report};
use candela::photometry::{Distribution, LuminaireInfo, Symmetry, dump};

/// A full-circle distribution on a 5 degree grid from I(C, gamma).
fn grid5(f: impl Fn(f64, f64) -> f64) -> Distribution {
    let c: Vec<f64> = (0..=72).map(|k| k as f64 * 5.0).collect();
    let g: Vec<f64> = (0..=36).map(|k| k as f64 * 5.0).collect();
    let v = c
        .iter()
        .flat_map(|&cc| g.iter().map(|&gg| f(cc, gg)).collect::<Vec<_>>())
        .collect();
    Distribution::new(c, g, v, Symmetry::None, LuminaireInfo::named("bug test")).unwrap()
}

/// The solid angle of a half-circle of C times the gamma band (a, b) in degrees.
fn half_band(a: f64, b: f64) -> f64 {
    PI * (a.to_radians().cos() - b.to_radians().cos())
}

fn close(got: f64, want: f64, rel: f64, what: &str) {
    assert!(
        (got - want).abs() <= rel * want.abs(),
        "{what}: {got} against {want}"
    );
}

#[test]
fn isotropic_source_zones_and_rating() {
    let d = grid5(|_, _| 1000.0);
    let r = bug_report(&d, 90.0);
    let z = r.zones;
    // Exact: 1000 cd times the zone's solid angle.
    let bands = [(0.0, 30.0), (30.0, 60.0), (60.0, 80.0), (80.0, 90.0)];
    let back = [z.BL, z.BM, z.BH, z.BVH];
    let front = [z.FL, z.FM, z.FH, z.FVH];
    for (k, &(a, b)) in bands.iter().enumerate() {
        close(back[k], 1000.0 * half_band(a, b), 0.005, "back");
        close(front[k], 1000.0 * half_band(a, b), 0.005, "front");
    }
    close(z.UL, 2000.0 * half_band(90.0, 100.0), 0.005, "UL");
    close(z.UH, 2000.0 * half_band(100.0, 180.0), 0.005, "UH");
    // The isotropic source's zone lumens, worked out by hand.
    for (got, want) in [
        (z.BL, 420.9),
        (z.BM, 1149.9),
        (z.BH, 1025.3),
        (z.BVH, 545.5),
        (z.UL, 1091.1),
        (z.UH, 5192.1),
    ] {
        close(got, want, 0.005, "published");
    }
    close(z.total_lm(), 4000.0 * PI, 1e-9, "total");
    // B3 (BH 1025 <= 2500, BM 1150 <= 2500), U5, G4 (FVH 545.5 within 750).
    assert!(r.quadrilateral);
    assert_eq!(r.rating.to_string(), "B3-U5-G4");
}

#[test]
fn cosine_downlight_is_b1_u0_g1() {
    let d = grid5(|_, g| {
        if g <= 90.0 {
            1000.0 * g.to_radians().cos()
        } else {
            0.0
        }
    });
    let z = ZoneLumens::of(&d, 90.0);
    // int cos g sin g dg = (sin^2 b - sin^2 a) / 2.
    let exact = |a: f64, b: f64| {
        let s = |x: f64| x.to_radians().sin().powi(2);
        1000.0 * PI * (s(b) - s(a)) / 2.0
    };
    for (got, (a, b), published) in [
        (z.BL, (0.0, 30.0), 392.7),
        (z.FM, (30.0, 60.0), 785.4),
        (z.FH, (60.0, 80.0), 345.3),
        (z.FVH, (80.0, 90.0), 47.4),
    ] {
        close(got, exact(a, b), 0.005, "cosine zone");
        close(got, published, 0.005, "cosine published");
    }
    // cos(90 deg) is 6e-17, not 0: the residue is not uplight.
    assert!(z.UL + z.UH < 1e-9);
    assert_eq!(BugRating::of(&z, false).to_string(), "B1-U0-G1");
    assert_eq!(BugRating::of(&z, true).to_string(), "B1-U0-G1");
}

/// Rotationally symmetric, `i0` cd between gamma 80 and 90 only (with 0.01 degree ramps
/// either side): FVH and BVH each hold i0 pi cos 80 lm.
fn very_high_band(i0: f64) -> Distribution {
    let g = vec![0.0, 79.99, 80.0, 90.0, 90.01, 180.0];
    let v = vec![0.0, 0.0, i0, i0, 0.0, 0.0];
    Distribution::new(
        vec![0.0],
        g,
        v,
        Symmetry::Rotational,
        LuminaireInfo::named("band"),
    )
    .unwrap()
}

#[test]
fn a_zone_at_exactly_its_limit_keeps_the_lower_rating() {
    let i0 = 10.0 / (PI * 80f64.to_radians().cos());
    let at = bug_report(&very_high_band(i0), 90.0);
    close(at.zones.FVH, 10.0, 1e-9, "FVH");
    assert_eq!(at.rating.g, 0, "{:?}", at.zones);
    let over = bug_report(&very_high_band(i0 * 1.001), 90.0);
    close(over.zones.FVH, 10.01, 1e-9, "FVH");
    assert_eq!(over.rating.g, 1);
}

#[test]
fn a_half_plane_distribution_is_all_in_front_and_turns_with_the_street_side() {
    let front_only = |c: f64, g: f64| {
        if c < 180.0 && g < 90.0 {
            1000.0 * c.to_radians().sin()
        } else {
            0.0
        }
    };
    let d = grid5(front_only);
    let z = ZoneLumens::of(&d, 90.0);
    assert_eq!([z.BL, z.BM, z.BH, z.BVH, z.UL, z.UH], [0.0; 6]);
    close(z.FL + z.FM + z.FH + z.FVH, z.total_lm(), 1e-12, "front");
    assert!(z.FL > 0.0 && z.FVH > 0.0);
    // Street side at C270 puts the light behind.
    let turned = ZoneLumens::of(&d, 270.0);
    for (a, b) in [
        (turned.BL, z.FL),
        (turned.BM, z.FM),
        (turned.BH, z.FH),
        (turned.BVH, z.FVH),
    ] {
        close(a, b, 1e-12, "turned");
    }
    assert_eq!([turned.FL, turned.FM, turned.FH, turned.FVH], [0.0; 4]);
    // The distribution rotated by 180 degrees, street side unchanged: the same swap.
    let rotated = grid5(|c, g| front_only((c + 180.0) % 360.0, g));
    let r = ZoneLumens::of(&rotated, 90.0);
    for (a, b) in [(r.BL, z.FL), (r.BH, z.FH), (r.BVH, z.FVH)] {
        close(a, b, 1e-9, "rotated");
    }
    assert!(!candela::datasheet::bug::is_quadrilateral(&d, 90.0));
}

#[test]
fn bug_json_names_the_zones_and_the_source() {
    let dir = test_dir("diagrams_bug_json");
    let mut info = LuminaireInfo::named("cosine");
    info.lamp_flux_lm = Some(4000.0);
    let c: Vec<f64> = vec![0.0];
    let g: Vec<f64> = (0..=36).map(|k| k as f64 * 5.0).collect();
    let v = g
        .iter()
        .map(|&x: &f64| {
            if x <= 90.0 {
                1000.0 * x.to_radians().cos()
            } else {
                0.0
            }
        })
        .collect();
    let d = Distribution::new(c, g, v, Symmetry::Rotational, info).unwrap();
    std::fs::write(dir.join("cos.json"), dump::to_json(&d)).unwrap();
    let o = candela_in(&dir, &["bug", "cos.json", "--json"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let j: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(j["rating"], "B1-U0-G1");
    assert_eq!(j["file"], "cos.json");
    assert_eq!(
        (j["b"].as_u64(), j["u"].as_u64(), j["g"].as_u64()),
        (Some(1), Some(0), Some(1))
    );
    let fl = j["zones_lm"]["FL"].as_f64().unwrap();
    close(fl, 392.7, 0.005, "json FL");
    for k in ["BL", "BM", "BH", "BVH", "FL", "FM", "FH", "FVH", "UL", "UH"] {
        assert!(j["zones_lm"][k].is_number(), "{k}");
    }
    assert!(
        j["thresholds_source"]
            .as_str()
            .unwrap()
            .contains("TM-15-11")
    );
    let bad = candela_in(&dir, &["bug", "missing.ies"]);
    assert_eq!(bad.status.code(), Some(1));
}
