//! goniophotometer log -> Distribution

use super::*;

#[test]
fn log_of_isotropic_and_cosine_sources_reproduces_intensity_and_flux() {
    use std::f64::consts::PI;
    let circle = steps(0.0, 345.0, 15.0);
    check_log_round_trip(
        "isotropic",
        |_, _| 1000.0,
        &circle,
        Symmetry::Rotational,
        4.0 * PI * 1000.0,
    );
    check_log_round_trip(
        "cosine",
        |_, g| {
            if g < 90.0 {
                1000.0 * g.to_radians().cos()
            } else {
                0.0
            }
        },
        &circle,
        Symmetry::Rotational,
        PI * 1000.0,
    );
    // AC-02 (b): asymmetric in C, flux still pi * 1000 (the C terms integrate to 0 over
    // the circle). The asymmetry grows with sin(gamma): the nadir is one direction and
    // reads the same on every plane, as a real luminaire does.
    check_log_round_trip(
        "AC-02(b)",
        |c, g| {
            let (c, g) = (c.to_radians(), g.to_radians());
            if g < std::f64::consts::FRAC_PI_2 {
                1000.0 * g.cos() * (1.0 + (0.5 * c.cos() + 0.25 * c.sin()) * g.sin())
            } else {
                0.0
            }
        },
        &circle,
        Symmetry::None,
        PI * 1000.0,
    );
    // Symmetric about both planes: detected as quadrant, stored 0..90.
    check_log_round_trip(
        "quadrant",
        |c, g| {
            let (c, g) = (c.to_radians(), g.to_radians());
            if g < std::f64::consts::FRAC_PI_2 {
                1000.0 * g.cos() * (1.0 + 0.5 * (2.0 * c).cos() * g.sin())
            } else {
                0.0
            }
        },
        &circle,
        Symmetry::Quadrant,
        PI * 1000.0,
    );
}

#[test]
fn log_repeats_gaps_outliers_negative_lux_and_distance_rule() {
    // Repeats: two readings at gamma 10 are averaged, the spread reported.
    let log = simple_log(&[
        (0.0, 0.0, 10.0),
        (0.0, 10.0, 8.0),
        (0.0, 10.0, 9.0),
        (0.0, 20.0, 7.0),
    ]);
    let c = from_gonio(&log, &GonioOptions::default()).unwrap();
    assert_eq!(c.distribution.plane_cd(0), &[1000.0, 850.0, 700.0]);
    assert_eq!(c.repeats.len(), 1);
    assert_eq!(c.repeats[0].spread_cd, 100.0);
    assert_eq!(c.repeats[0].lines, vec![3, 4]);
    assert_eq!(codes(&c), vec!["repeated"]);

    // Encoder jitter within 0.01 degree is one angle.
    let log = simple_log(&[
        (0.0, 0.0, 10.0),
        (0.004, 10.003, 8.0),
        (359.997, 19.998, 7.0),
    ]);
    let c = from_gonio(&log, &GonioOptions::default()).unwrap();
    assert_eq!(c.distribution.c_deg(), &[0.0]);
    assert_eq!(c.distribution.gamma_deg().len(), 3);

    // A gap on one plane is filled along gamma and warned about.
    let mut v = Vec::new();
    for c in [0.0, 90.0, 180.0, 270.0] {
        for g in [0.0, 10.0, 20.0, 30.0] {
            if !(c == 90.0 && g == 20.0) {
                v.push((c, g, 10.0 - g / 10.0 + c / 90.0));
            }
        }
    }
    let c = from_gonio(&simple_log(&v), &GonioOptions::default()).unwrap();
    assert_eq!(c.filled_points, 1);
    assert!(codes(&c).contains(&"gap".to_string()));
    assert!((c.distribution.intensity_cd(90.0, 20.0) - 900.0).abs() < 1e-9);
    // A plane missing its last angle is filled along C (cyclic).
    let v2: Vec<_> = v
        .iter()
        .copied()
        .filter(|p| !(p.0 == 0.0 && p.1 == 30.0))
        .collect();
    let c = from_gonio(&simple_log(&v2), &GonioOptions::default()).unwrap();
    // Neighbours C270 (10 - 3 + 3 = 10 lx) and C90 (8 lx): mean 9 lx = 900 cd.
    assert!((c.distribution.intensity_cd(0.0, 30.0) - 900.0).abs() < 1e-9);

    // An outlier (a digit slip) is flagged with its line; a narrow spot is not.
    let spot = gaussian_spot(6.0);
    let mut v: Vec<(f64, f64, f64)> = (0..=90)
        .map(|g| (0.0, g as f64, spot(g as f64) / 100.0 + 0.5))
        .collect();
    let c = from_gonio(&simple_log(&v), &GonioOptions::default()).unwrap();
    assert!(
        !codes(&c).contains(&"outlier".to_string()),
        "{:?}",
        c.warnings
    );
    v[40].2 *= 10.0;
    let c = from_gonio(&simple_log(&v), &GonioOptions::default()).unwrap();
    let w: Vec<_> = c.warnings.iter().filter(|w| w.code == "outlier").collect();
    assert_eq!(w.len(), 1, "{:?}", c.warnings);
    assert_eq!(w[0].pos.unwrap().line, 42);

    // Negative lux: used as 0, warned.
    let c = from_gonio(
        &simple_log(&[(0.0, 0.0, 5.0), (0.0, 90.0, -0.01)]),
        &GonioOptions::default(),
    )
    .unwrap();
    assert_eq!(c.distribution.plane_cd(0), &[500.0, 0.0]);
    let w = c
        .warnings
        .iter()
        .find(|w| w.code == "negative-lux")
        .unwrap();
    assert!(w.message.contains("used as 0"), "{}", w.message);
    // the log reader's own warning about the same readings says the same
    let text = "c_deg,gamma_deg,lux,distance_m\n0,0,5,10\n0,90,-0.01,10\n";
    let p = candela::formats::gonio::parse(text.as_bytes()).unwrap();
    let w = p
        .warnings
        .iter()
        .find(|w| w.code == "negative-lux")
        .unwrap();
    assert!(w.message.contains("used as 0"), "{}", w.message);

    // Distance rule: 10 m from a 2.5 m long luminaire.
    let mut log = simple_log(&[(0.0, 0.0, 5.0), (0.0, 90.0, 1.0)]);
    log.header.luminous_length_m = 2.5;
    let c = from_gonio(&log, &GonioOptions::default()).unwrap();
    let w = c
        .warnings
        .iter()
        .find(|w| w.code == "short-distance")
        .expect("distance warning");
    assert!(w.message.contains("12.5 m"), "{}", w.message);
}

#[test]
fn log_errors_name_the_line() {
    use candela::photometry::from_gonio::GonioError;
    let opt = GonioOptions::default();
    assert_eq!(from_gonio(&simple_log(&[]), &opt), Err(GonioError::Empty));
    let mut log = simple_log(&[(0.0, 0.0, 5.0), (0.0, 10.0, 5.0)]);
    log.header.distance_m = None;
    let e = from_gonio(&log, &opt).unwrap_err();
    assert!(e.to_string().starts_with("line 2: no distance"), "{e}");
    let mut log = simple_log(&[(0.0, 0.0, 5.0), (0.0, 10.0, 5.0)]);
    log.readings[1].incidence_deg = Some(90.0);
    assert!(
        from_gonio(&log, &opt)
            .unwrap_err()
            .to_string()
            .starts_with("line 3: incidence_deg 90")
    );
    let log = simple_log(&[(0.0, 200.0, 5.0)]);
    assert!(
        from_gonio(&log, &opt)
            .unwrap_err()
            .to_string()
            .contains("outside [0, 180]")
    );
    let log = simple_log(&[(0.0, 0.0, f64::NAN)]);
    assert!(
        from_gonio(&log, &opt)
            .unwrap_err()
            .to_string()
            .contains("not a finite number")
    );
    // Forced quadrant symmetry needs C0 and C90 (or mirror images).
    let log = simple_log(&[
        (0.0, 0.0, 5.0),
        (0.0, 10.0, 5.0),
        (45.0, 0.0, 5.0),
        (45.0, 10.0, 5.0),
    ]);
    let forced = GonioOptions {
        symmetry: Some(Symmetry::Quadrant),
        ..GonioOptions::default()
    };
    let e = from_gonio(&log, &forced).unwrap_err();
    // the user-facing name, not the Rust variant
    assert!(
        e.to_string()
            .contains("symmetry quadrant needs planes C0 and C90"),
        "{e}"
    );
    // One reading is no distribution (issue 13.24; tests/user_findings_gonio.rs).
    assert!(from_gonio(&simple_log(&[(0.0, 0.0, 5.0)]), &opt).is_err());
}

#[test]
fn forced_symmetry_averages_mirror_planes() {
    // C90 measured as 270 only; forced C0-C180 maps 270 onto 90 and averages 0..180 pairs.
    let v = [
        (0.0, 0.0, 10.0),
        (0.0, 90.0, 2.0),
        (180.0, 0.0, 12.0),
        (180.0, 90.0, 4.0),
        (270.0, 0.0, 11.0),
        (270.0, 90.0, 3.0),
        (300.0, 0.0, 9.0),
        (300.0, 90.0, 1.0),
        (60.0, 0.0, 11.0),
        (60.0, 90.0, 3.0),
    ];
    let forced = GonioOptions {
        symmetry: Some(Symmetry::C0C180),
        ..GonioOptions::default()
    };
    let c = from_gonio(&simple_log(&v), &forced).unwrap();
    let d = &c.distribution;
    assert_eq!(d.c_deg(), &[0.0, 60.0, 90.0, 180.0]);
    assert_eq!(d.plane_cd(1), &[1000.0, 200.0]); // mean of C60 and C300
    assert_eq!(c.symmetry_deviation_cd, 200.0);
    // Detection: the same data disagrees by 20% between mirrors, so no symmetry.
    let c = from_gonio(&simple_log(&v), &GonioOptions::default()).unwrap();
    assert_eq!(c.distribution.symmetry(), Symmetry::None);
    // Planes only on 0..90: quadrant, with a warning that it is assumed.
    let v = [
        (0.0, 0.0, 10.0),
        (0.0, 90.0, 6.0),
        (45.0, 0.0, 10.0),
        (45.0, 90.0, 5.0),
        (90.0, 0.0, 10.0),
        (90.0, 90.0, 4.0),
    ];
    let c = from_gonio(&simple_log(&v), &GonioOptions::default()).unwrap();
    assert_eq!(c.distribution.symmetry(), Symmetry::Quadrant);
    let w = c
        .warnings
        .iter()
        .find(|w| w.code == "symmetry-assumed")
        .unwrap();
    assert!(
        w.message.contains("symmetry quadrant is assumed"),
        "{}",
        w.message
    );
}
