//! The physics half of issue 2: records -> Distribution, flux, metrics, writers, dumps.
//!
//! Most tests build records by hand, so they check the conversions alone; the corpus
//! tests at the end read real files through the readers.

use std::f64::consts::PI;

use candela::formats::ies::{
    IesFile, IesVersion, Keyword, PhotometricType, Tilt as IesTilt, TiltData, Units, WriteVersion,
};
use candela::formats::ldt::{LampSet, LdtFile};
use candela::photometry::flux::{integrate_profile, luminous_flux_lm};
use candela::photometry::{
    Distribution, IntensityModel, LuminaireInfo, LuminousShape, PhotometricKind, Symmetry, dump,
    from_ies, from_ldt, metrics, to_ies, to_ldt,
};

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

fn range(lo: f64, hi: f64, step: f64) -> Vec<f64> {
    let n = ((hi - lo) / step).round() as usize;
    (0..=n).map(|k| lo + k as f64 * step).collect()
}

/// A type C IES record with the given angles and rows.
fn ies(h: Vec<f64>, v: Vec<f64>, rows: Vec<Vec<f64>>) -> IesFile {
    IesFile {
        version: IesVersion::Lm63_2002,
        version_tag: "IESNA:LM-63-2002".into(),
        keywords: vec![
            Keyword {
                name: "TEST".into(),
                value: "T1".into(),
            },
            Keyword {
                name: "MANUFAC".into(),
                value: "Acme".into(),
            },
            Keyword {
                name: "LUMINAIRE".into(),
                value: "Test luminaire".into(),
            },
        ],
        label_lines: vec![],
        tilt: IesTilt::None,
        lamp_count: 1.0,
        lumens_per_lamp: 1000.0,
        multiplier: 1.0,
        photometric_type: PhotometricType::C,
        units: Units::Metres,
        width: 0.2,
        length: 0.3,
        height: 0.0,
        ballast_factor: 1.0,
        ballast_lamp_factor: 1.0,
        input_watts: 10.0,
        vertical_angles_deg: v,
        horizontal_angles_deg: h,
        candela: rows,
    }
}

fn dist(c: Vec<f64>, g: Vec<f64>, f: impl Fn(f64, f64) -> f64, s: Symmetry) -> Distribution {
    let v = c
        .iter()
        .flat_map(|&cc| g.iter().map(move |&gg| (cc, gg)))
        .map(|(cc, gg)| f(cc, gg))
        .collect();
    Distribution::new(c, g, v, s, LuminaireInfo::named("t")).unwrap()
}

// ---------------------------------------------------------------- flux

#[test]
fn isotropic_1000_cd_gives_4000_pi_lm() {
    for (c, s) in [
        (vec![0.0], Symmetry::Rotational),
        (range(0.0, 360.0, 30.0), Symmetry::None),
        (range(0.0, 90.0, 15.0), Symmetry::Quadrant),
        (range(90.0, 270.0, 45.0), Symmetry::C90C270),
    ] {
        let d = dist(c, range(0.0, 180.0, 10.0), |_, _| 1000.0, s);
        let f = luminous_flux_lm(&d);
        assert!(rel(f, 4000.0 * PI) < 1e-9, "{s:?}: {f}");
    }
}

/// The exact integral of the piecewise-linear interpolant of `f` through `g` (degrees),
/// times 2 pi, computed independently of candela's closed form: composite Simpson with
/// 2000 panels per segment, where the integrand is smooth.
fn interpolant_flux_reference(g: &[f64], f: impl Fn(f64) -> f64) -> f64 {
    let mut s = 0.0;
    for w in g.windows(2) {
        let (a, b) = (w[0].to_radians(), w[1].to_radians());
        let (fa, fb) = (f(w[0]), f(w[1]));
        let lin = |x: f64| (fa + (fb - fa) * (x - a) / (b - a)) * x.sin();
        let n = 2000;
        let h = (b - a) / n as f64;
        let mut acc = lin(a) + lin(b);
        for k in 1..n {
            acc += lin(a + k as f64 * h) * if k % 2 == 1 { 4.0 } else { 2.0 };
        }
        s += acc * h / 3.0;
    }
    2.0 * PI * s
}

#[test]
fn cosine_distribution_on_a_1_degree_grid() {
    // AC-02 (a): I = 1000 cos(gamma), flux = 1000 pi lm.
    let g = range(0.0, 90.0, 1.0);
    let d = dist(
        vec![0.0],
        g.clone(),
        |_, x| 1000.0 * x.to_radians().cos(),
        Symmetry::Rotational,
    );
    let f = luminous_flux_lm(&d);
    let exact = 1000.0 * PI;
    // The rule is exact for the interpolant: compare with an independent quadrature of it.
    let interp = interpolant_flux_reference(&g, |x| 1000.0 * x.to_radians().cos());
    assert!(rel(f, interp) < 1e-12, "{f} vs interpolant {interp}");
    // So the only error is the discretisation of cos by straight segments on 1 degree:
    // the chords lie below the concave cosine, by about h^2/12 = 2.5e-5 relative.
    let discretisation = (f - exact) / exact;
    println!("cosine, 1 degree grid: flux {f} lm, relative error {discretisation:e}");
    assert!(
        discretisation < 0.0 && discretisation > -3.0e-5,
        "{discretisation}"
    );
    assert!(discretisation.abs() < 1e-4); // the 0.01 %
}

#[test]
fn asymmetric_ac02b_keeps_flux_and_orientation() {
    // I = I0 cos g (1 + 0.5 cos C + 0.25 sin C): flux still pi I0.
    let f = |c: f64, g: f64| {
        let (c, g) = (c.to_radians(), g.to_radians());
        1000.0 * g.cos() * (1.0 + 0.5 * c.cos() + 0.25 * c.sin())
    };
    let d = dist(
        range(0.0, 360.0, 15.0),
        range(0.0, 90.0, 1.0),
        f,
        Symmetry::None,
    );
    // The trapezoid in C sums cos C and sin C to 0 on a uniform circle, so only the gamma
    // discretisation of the cosine remains.
    assert!(rel(luminous_flux_lm(&d), 1000.0 * PI) < 3e-5);
    // C90 (+y) is brighter than C270: C grows counter-clockwise.
    assert!((d.intensity_cd(90.0, 0.0) - 1250.0).abs() < 1e-9);
    assert!((d.intensity_cd(270.0, 0.0) - 750.0).abs() < 1e-9);
}

#[test]
fn zonal_integral_splits_segments_exactly() {
    // Integrate a linear profile over part of a segment: p(g) = g (degrees) on [0, 90].
    let g = [0.0, 90.0];
    let p = [0.0, 90.0];
    let got = integrate_profile(&g, &p, 30.0, 60.0);
    // int_{pi/6}^{pi/3} (180/pi) x sin x dx, with int x sin x = sin x - x cos x
    let prim = |x: f64| x.sin() - x * x.cos();
    let want = (180.0 / PI) * (prim(PI / 3.0) - prim(PI / 6.0));
    assert!(rel(got, want) < 1e-13);
}

// ---------------------------------------------------------------- metrics

#[test]
fn cosine_metrics_beam_field_and_cie_code() {
    let g = range(0.0, 180.0, 1.0);
    let mut d = dist(
        vec![0.0],
        g,
        |_, x| 1000.0 * x.to_radians().cos().max(0.0),
        Symmetry::Rotational,
    );
    d.luminaire_mut().lamp_flux_lm = Some(1000.0 * PI / 0.8);
    let m = metrics(&d);
    // beam: cos g = 0.5 at 60 deg -> 120; field: cos g = 0.1 at 84.26 -> 168.52
    let beam = m.beam_angle_deg.c0_c180.unwrap();
    let field = m.field_angle_deg.c90_c270.unwrap();
    assert!((beam - 120.0).abs() < 0.01, "{beam}");
    assert!(
        (field - 2.0 * 0.1f64.acos().to_degrees()).abs() < 0.01,
        "{field}"
    );
    // Flux through a cone of half-angle g is proportional to sin^2 g:
    // N1 = 1 - 0.75^2 = 43.75 -> 44, N2 = 75, N3 = 1 - 0.25^2 = 93.75 -> 94, N4 = 100, N5 = 80.
    assert_eq!(
        m.cie_flux_code,
        [Some(44), Some(75), Some(94), Some(100), Some(80)]
    );
    assert!((m.lor.unwrap() - 0.8).abs() < 1e-4);
    assert!((m.dff.unwrap() - 1.0).abs() < 1e-12);
    assert_eq!(m.max_intensity_cd, 1000.0);
    assert_eq!(m.max_direction_deg, (0.0, 0.0));
}

#[test]
fn beam_angle_is_relative_to_each_planes_own_maximum() {
    // C0-C180 peaks at 1000 cd, C90-C270 at 100 cd with the same shape: same angles.
    let d = dist(
        vec![0.0, 90.0],
        range(0.0, 90.0, 1.0),
        |c, g| (if c == 0.0 { 1000.0 } else { 100.0 }) * g.to_radians().cos(),
        Symmetry::Quadrant,
    );
    let m = metrics(&d);
    let (a, b) = (
        m.beam_angle_deg.c0_c180.unwrap(),
        m.beam_angle_deg.c90_c270.unwrap(),
    );
    assert!(
        (a - 120.0).abs() < 0.01 && (b - 120.0).abs() < 0.01,
        "{a} {b}"
    );
    // A downlight on 0..90 data: the field crossing is inside the data.
    assert!(m.field_angle_deg.c0_c180.unwrap() < 180.0);
}

// ---------------------------------------------------------------- IES records

#[test]
fn ies_multiplier_ballast_and_version_rules() {
    let base = || ies(vec![0.0], vec![0.0, 90.0], vec![vec![100.0, 50.0]]);
    let mut f = base();
    f.multiplier = 2.0;
    f.ballast_factor = 0.5;
    f.ballast_lamp_factor = 1.1; // 2002: future use, not applied (warned)
    let (d, w) = from_ies(&f).unwrap();
    assert_eq!(d.plane_cd(0), &[100.0, 50.0]);
    assert!(w.iter().any(|w| w.code == "future-use"));
    // 2019: the field is the file generation type and must not multiply.
    f.version = IesVersion::Lm63_2019;
    f.ballast_lamp_factor = 1.10000;
    let (d, w) = from_ies(&f).unwrap();
    assert_eq!(d.plane_cd(0), &[100.0, 50.0]);
    assert!(w.is_empty());
    // 1991: ballast-lamp photometric factor multiplies.
    f.version = IesVersion::Lm63_1991;
    let (d, _) = from_ies(&f).unwrap();
    assert!((d.plane_cd(0)[0] - 110.0).abs() < 1e-12);
}

#[test]
fn ies_horizontal_ranges_map_to_symmetries() {
    let v = vec![0.0, 45.0, 90.0];
    let rows = |n: usize| {
        (0..n)
            .map(|i| vec![10.0 + i as f64, 5.0, 0.0])
            .collect::<Vec<_>>()
    };
    let case = |h: Vec<f64>| {
        let n = h.len();
        from_ies(&ies(h, v.clone(), rows(n)))
    };
    let sym = |h: Vec<f64>| case(h).unwrap().0.symmetry();
    assert_eq!(sym(vec![0.0]), Symmetry::Rotational);
    assert_eq!(sym(vec![0.0, 45.0, 90.0]), Symmetry::Quadrant);
    assert_eq!(sym(vec![0.0, 90.0]), Symmetry::Quadrant); // partial: two angles
    assert_eq!(sym(range(0.0, 180.0, 45.0)), Symmetry::C0C180);
    assert_eq!(sym(range(90.0, 270.0, 45.0)), Symmetry::C90C270);
    assert_eq!(sym(range(0.0, 360.0, 45.0)), Symmetry::None);
    // A full circle that stops short of 360 wraps back to C0, with a warning.
    let (d, w) = case(range(0.0, 345.0, 15.0)).unwrap();
    assert_eq!(d.symmetry(), Symmetry::None);
    assert!(w.iter().any(|w| w.code == "no-360"));
    // Between C345 (row 23: 33 cd) and C360 = C0 (10 cd) the interpolation closes the circle.
    assert!((d.intensity_cd(352.5, 0.0) - 21.5).abs() < 1e-12);
    // Ranges LM-63 does not allow are errors, not guesses.
    assert!(case(vec![0.0, 45.0]).is_err());
    assert!(case(vec![10.0, 90.0]).is_err());
}

#[test]
fn ies_vertical_ranges() {
    for v in [
        range(0.0, 90.0, 5.0),
        range(0.0, 180.0, 5.0),
        range(90.0, 180.0, 5.0),
        {
            let mut v = range(0.0, 130.5, 0.5);
            v.push(180.0);
            v
        },
    ] {
        let n = v.len();
        let (d, _) = from_ies(&ies(vec![0.0], v.clone(), vec![vec![7.0; n]])).unwrap();
        assert_eq!(d.gamma_deg(), &v[..]);
        // dark outside the measured range
        if v[0] > 0.0 {
            assert_eq!(d.intensity_cd(0.0, 10.0), 0.0);
        }
    }
}

#[test]
fn ies_units_shapes_and_absolute_photometry() {
    let mut f = ies(vec![0.0], vec![0.0, 90.0], vec![vec![100.0, 0.0]]);
    f.units = Units::Feet;
    f.width = 1.0;
    f.length = 2.0;
    f.lumens_per_lamp = -1.0;
    f.lamp_count = 192.0;
    let (d, _) = from_ies(&f).unwrap();
    assert_eq!(d.info().lamp_flux_lm, None);
    assert_eq!(
        d.info().luminous_shape,
        LuminousShape::Rectangle {
            length_m: 2.0 * 0.3048,
            width_m: 0.3048
        }
    );
    assert_eq!(metrics(&d).lor, None);
    // 1995 round encoding: negative width, zero length = disk of diameter |width|.
    f.version = IesVersion::Lm63_1995;
    f.units = Units::Metres;
    f.width = -0.08;
    f.length = 0.0;
    let (d, _) = from_ies(&f).unwrap();
    assert_eq!(
        d.info().luminous_shape,
        LuminousShape::Ellipse {
            length_m: 0.08,
            width_m: 0.08
        }
    );
    // The same numbers in a 2002 file do not mean a disk.
    f.version = IesVersion::Lm63_2002;
    let (d, _) = from_ies(&f).unwrap();
    assert!(matches!(
        d.info().luminous_shape,
        LuminousShape::Other { .. }
    ));
}

#[test]
fn ies_tilt_is_kept_for_the_scene() {
    let mut f = ies(vec![0.0], vec![0.0, 90.0], vec![vec![100.0, 0.0]]);
    f.tilt = IesTilt::Include(TiltData {
        lamp_geometry: 1,
        angles_deg: vec![0.0, 45.0, 90.0],
        factors: vec![1.0, 0.9, 0.8],
    });
    let (d, _) = from_ies(&f).unwrap();
    let t = d.details().tilt.as_ref().unwrap();
    assert_eq!(t.factors, vec![1.0, 0.9, 0.8]);
    // Written back as TILT=INCLUDE; LDT cannot hold it and says so.
    let (rec, _) = to_ies(&d, WriteVersion::Lm63_2002);
    assert!(matches!(rec.tilt, IesTilt::Include(_)));
    let (_, w) = to_ldt(&d);
    assert!(w.iter().any(|w| w.message.contains("TILT")));
}

// ---------------------------------------------------------------- type B / A

/// Sample a type C function of gamma on a type A or B grid (aim at nadir).
fn ab_record(kind: PhotometricKind, h: Vec<f64>, v: Vec<f64>, f: impl Fn(f64) -> f64) -> IesFile {
    let rows = h
        .iter()
        .map(|&hh| {
            v.iter()
                .map(|&vv| {
                    let (x, y, z) = candela::photometry::types_ab::ab_direction(kind, hh, vv);
                    let (_, g) = candela::photometry::direction_to_c_gamma(x, y, z);
                    f(g)
                })
                .collect()
        })
        .collect();
    let mut r = ies(h, v, rows);
    r.photometric_type = match kind {
        PhotometricKind::A => PhotometricType::A,
        _ => PhotometricType::B,
    };
    r
}

#[test]
fn type_b_and_a_resample_to_c() {
    // A rotationally symmetric beam I = 1000 cos^2 gamma (front hemisphere), written as
    // type B / type A by sampling, read back: the C grid matches the analytic beam.
    let beam = |g: f64| 1000.0 * g.to_radians().cos().max(0.0).powi(2);
    for kind in [PhotometricKind::B, PhotometricKind::A] {
        for (h, v, sym) in [
            (
                range(-90.0, 90.0, 2.5),
                range(-90.0, 90.0, 2.5),
                Symmetry::None,
            ),
            (
                range(0.0, 90.0, 2.5),
                range(-90.0, 90.0, 2.5),
                Symmetry::C0C180,
            ),
            (
                range(0.0, 90.0, 2.5),
                range(0.0, 90.0, 2.5),
                Symmetry::Quadrant,
            ),
        ] {
            let rec = ab_record(kind, h, v, beam);
            let (d, w) = from_ies(&rec).unwrap();
            assert_eq!(d.symmetry(), sym, "{kind:?}");
            assert_eq!(d.details().photometric_type, kind);
            assert!(w.iter().any(|w| w.code == "resampled"));
            let mut worst: f64 = 0.0;
            for &c in d.c_deg() {
                for &g in d.gamma_deg() {
                    worst = worst.max((d.intensity_cd(c, g) - beam(g)).abs());
                }
            }
            // bilinear interpolation of a smooth 1000 cd beam on a 2.5 degree (H, V) grid
            assert!(worst < 2.0, "{kind:?} {sym:?}: worst {worst} cd");
            let flux = luminous_flux_lm(&d);
            assert!(
                rel(flux, 2000.0 * PI / 3.0) < 2e-3,
                "{kind:?} {sym:?}: {flux}"
            );
        }
    }
}

#[test]
fn symmetry_is_named_in_lowercase_in_messages() {
    let names: Vec<&str> = [
        Symmetry::None,
        Symmetry::Rotational,
        Symmetry::C0C180,
        Symmetry::C90C270,
        Symmetry::Quadrant,
    ]
    .iter()
    .map(|s| s.name())
    .collect();
    assert_eq!(
        names,
        ["none", "rotational", "c0-c180", "c90-c270", "quadrant"]
    );
    let e = Distribution::new(
        vec![0.0, 90.0],
        vec![0.0, 90.0],
        vec![1.0; 4],
        Symmetry::C90C270,
        LuminaireInfo::named("t"),
    )
    .unwrap_err();
    assert!(e.to_string().contains("symmetry c90-c270"), "{e}");
}

#[test]
fn type_b_writes_back_as_type_b() {
    let beam = |g: f64| 1000.0 * g.to_radians().cos().max(0.0);
    let rec = ab_record(
        PhotometricKind::B,
        range(-90.0, 90.0, 5.0),
        range(-90.0, 90.0, 5.0),
        beam,
    );
    let (d, _) = from_ies(&rec).unwrap();
    let (back, w) = to_ies(&d, WriteVersion::Lm63_2002);
    assert_eq!(back.photometric_type, PhotometricType::B);
    assert_eq!(back.horizontal_angles_deg, rec.horizontal_angles_deg);
    assert_eq!(back.vertical_angles_deg, rec.vertical_angles_deg);
    // The file's own numbers, not a resampling of the C grid they became.
    assert_eq!(back.candela, rec.candela);
    assert!(!w.iter().any(|w| w.code == "resampled"), "{w:?}");
    // Once the intensities change (here: scaled), the kept table no longer applies and
    // the writer samples the distribution, saying so.
    let values: Vec<f64> = d.intensities_cd().iter().map(|v| v * 2.0).collect();
    let scaled = Distribution::new(
        d.c_deg().to_vec(),
        d.gamma_deg().to_vec(),
        values,
        d.symmetry(),
        d.luminaire().clone(),
    )
    .unwrap()
    .with_details(d.details().clone());
    let (back2, w2) = to_ies(&scaled, WriteVersion::Lm63_2002);
    assert!(w2.iter().any(|w| w.code == "resampled"), "{w2:?}");
    let peak = back2
        .candela
        .iter()
        .flatten()
        .fold(0.0f64, |a, b| a.max(*b));
    assert!((peak - 2000.0).abs() < 20.0, "{peak}");
}

/// Corpus and fixture type A/B files written to IES keep every value and the flux exactly.
#[test]
fn type_ab_files_convert_to_ies_unchanged() {
    for name in [
        "corpus/ies/cu-calc__flood_2.1_typeB.IES",
        "corpus/ies/cu-calc__flood_2.2_typeB.ies",
        "ies/type-a-from-type-b.ies",
    ] {
        let p = crate::util::fixture(name);
        let text = std::fs::read(&p).unwrap();
        let src = candela::formats::ies::parse(&text).unwrap().value;
        let (d, _) = from_ies(&src).unwrap();
        assert_ne!(d.details().photometric_type, PhotometricKind::C, "{name}");
        let (back, w) = to_ies(&d, WriteVersion::Lm63_2002);
        assert!(!w.iter().any(|w| w.code == "resampled"), "{name}: {w:?}");
        assert_eq!(back.photometric_type, src.photometric_type, "{name}");
        assert_eq!(
            back.horizontal_angles_deg, src.horizontal_angles_deg,
            "{name}"
        );
        assert_eq!(back.vertical_angles_deg, src.vertical_angles_deg, "{name}");
        assert_eq!(back.candela, src.candela, "{name}");
        // through the written bytes and the reader again
        let bytes = candela::formats::ies::write(&back, WriteVersion::Lm63_2002);
        let again = candela::formats::ies::parse(bytes.as_bytes())
            .unwrap()
            .value;
        assert_eq!(again.candela, src.candela, "{name}");
        let (d2, _) = from_ies(&again).unwrap();
        let (f1, f2) = (luminous_flux_lm(&d), luminous_flux_lm(&d2));
        assert!(rel(f2, f1) < 1e-9, "{name}: {f1} lm -> {f2} lm");
    }
}

/// Our IES output reads back without warnings about the required keywords it wrote empty
/// (LM-63-2002: present, value optional); other empty keywords are still reported.
#[test]
fn written_required_keywords_left_empty_do_not_warn() {
    let rec = ldt(1, vec![0.0], vec![0.0, 90.0], vec![vec![100.0, 50.0]]);
    let (d, _) = from_ldt(&rec).unwrap();
    let (file, _) = to_ies(&d, WriteVersion::Lm63_2002);
    let testlab = file.keywords.iter().find(|k| k.name == "TESTLAB").unwrap();
    assert_eq!(testlab.value, "");
    let text = candela::formats::ies::write(&file, WriteVersion::Lm63_2002);
    let back = candela::formats::ies::parse(text.as_bytes()).unwrap();
    let codes: Vec<&str> = back.warnings.iter().map(|w| w.code.as_str()).collect();
    assert!(!codes.contains(&"empty-keyword"), "{codes:?}");
    assert!(!codes.contains(&"missing-keyword"), "{codes:?}");
    let with_empty_lamp = text.replacen("[TESTLAB]", "[LAMP]\r\n[TESTLAB]", 1);
    let back = candela::formats::ies::parse(with_empty_lamp.as_bytes()).unwrap();
    let empty: Vec<&str> = back
        .warnings
        .iter()
        .filter(|w| w.code == "empty-keyword")
        .map(|w| w.message.as_str())
        .collect();
    assert_eq!(empty, ["[LAMP] has an empty value"]);
}

// ---------------------------------------------------------------- LDT records

fn ldt(isym: i32, c: Vec<f64>, g: Vec<f64>, rows: Vec<Vec<f64>>) -> LdtFile {
    LdtFile {
        company: "Acme".into(),
        ityp: 3,
        isym,
        mc: c.len(),
        dc_deg: 0.0,
        ng: g.len(),
        dg_deg: 0.0,
        report_number: "R1".into(),
        luminaire_name: "Test".into(),
        luminaire_number: "N1".into(),
        file_name: "t.ldt".into(),
        date_user: "today".into(),
        length_mm: 300.0,
        width_mm: 200.0,
        height_mm: 50.0,
        luminous_length_mm: 300.0,
        luminous_width_mm: 200.0,
        luminous_height_mm: [0.0; 4],
        dff_percent: 100.0,
        lor_percent: 80.0,
        cfli: 1.0,
        tilt_deg: 0.0,
        lamp_sets: vec![LampSet {
            count: 2,
            lamp_type: "LED".into(),
            flux_lm: 2000.0,
            color: "3000".into(),
            cri: "80".into(),
            watts: 20.0,
        }],
        direct_ratios: [0.5; 10],
        c_angles_deg: c,
        gamma_angles_deg: g,
        intensities: rows,
    }
}

#[test]
fn ldt_scaling_and_isym3_order() {
    // Isym 3, Mc 4: the file stores C270, C0, C90 in that order.
    let f = ldt(
        3,
        vec![0.0, 90.0, 180.0, 270.0],
        vec![0.0, 90.0],
        vec![vec![1.0, 0.0], vec![2.0, 0.0], vec![3.0, 0.0]],
    );
    let (d, _) = from_ldt(&f).unwrap();
    assert_eq!(d.symmetry(), Symmetry::C90C270);
    assert_eq!(d.c_deg(), &[90.0, 180.0, 270.0]);
    // cd = cd/klm x CFLI x 2000/1000
    assert_eq!(d.intensity_cd(270.0, 0.0), 2.0);
    assert_eq!(d.intensity_cd(0.0, 0.0), 4.0);
    assert_eq!(d.intensity_cd(90.0, 0.0), 6.0);
    assert_eq!(d.intensity_cd(180.0, 0.0), 4.0); // mirror of C0 about C90-C270
    assert_eq!(d.info().lamp_flux_lm, Some(2000.0));
    // and back: the record stores C270, C0, C90 again with the same cd/klm
    let (back, _) = to_ldt(&d);
    assert_eq!(back.isym, 3);
    assert_eq!(back.intensities, f.intensities);
}

#[test]
fn ldt_isym_planes_and_absolute() {
    let g = vec![0.0, 90.0];
    let c24 = range(0.0, 345.0, 15.0);
    for (isym, rows, sym) in [
        (0, 24, Symmetry::None),
        (1, 1, Symmetry::Rotational),
        (2, 13, Symmetry::C0C180),
        (4, 7, Symmetry::Quadrant),
    ] {
        let f = ldt(isym, c24.clone(), g.clone(), vec![vec![10.0, 1.0]; rows]);
        let (d, _) = from_ldt(&f).unwrap();
        assert_eq!(d.symmetry(), sym);
        assert_eq!(d.c_deg().len(), rows);
    }
    let mut f = ldt(1, vec![0.0], g, vec![vec![500.0, 0.0]]);
    f.lamp_sets[0].count = -1;
    f.lamp_sets[0].flux_lm = 800.0;
    let (d, _) = from_ldt(&f).unwrap();
    assert_eq!(d.info().lamp_flux_lm, None);
    assert_eq!(d.plane_cd(0)[0], 400.0);
}

// ---------------------------------------------------------------- round trips, orientation

/// C0, C90, C180, C270 all different; gamma 0..180.
fn asymmetric() -> Distribution {
    let f = |c: f64, g: f64| {
        let (c, gr) = (c.to_radians(), g.to_radians());
        100.0 * (1.0 + gr.cos()) * (1.0 + 0.5 * c.cos() + 0.25 * c.sin() + 0.1 * (2.0 * c).cos())
    };
    let mut d = dist(
        range(0.0, 345.0, 15.0),
        range(0.0, 180.0, 5.0),
        f,
        Symmetry::None,
    );
    d.luminaire_mut().lamp_flux_lm = Some(2000.0);
    d
}

fn assert_same(a: &Distribution, b: &Distribution, tol: f64) {
    for c in (0..360).step_by(5) {
        for g in (0..=180).step_by(5) {
            let (x, y) = (
                a.intensity_cd(c as f64, g as f64),
                b.intensity_cd(c as f64, g as f64),
            );
            assert!(
                (x - y).abs() <= tol * x.abs().max(1.0),
                "C{c} g{g}: {x} vs {y}"
            );
        }
    }
    assert!(rel(luminous_flux_lm(a), luminous_flux_lm(b)) < 1e-4);
}

#[test]
fn asymmetric_distribution_keeps_c0_through_record_conversions() {
    let d = asymmetric();
    let (i0, i90, i180, i270) = (
        d.intensity_cd(0.0, 30.0),
        d.intensity_cd(90.0, 30.0),
        d.intensity_cd(180.0, 30.0),
        d.intensity_cd(270.0, 30.0),
    );
    assert!(i0 > i90 && i90 > i270 && i270 > i180);
    // IES -> LDT -> IES and LDT -> IES -> LDT at record level.
    let (rec_ies, _) = to_ies(&d, WriteVersion::Lm63_2002);
    assert_eq!(rec_ies.horizontal_angles_deg.last(), Some(&360.0));
    let (d1, _) = from_ies(&rec_ies).unwrap();
    assert_same(&d, &d1, 1e-12);
    let (rec_ldt, _) = to_ldt(&d1);
    let (d2, _) = from_ldt(&rec_ldt).unwrap();
    assert_same(&d, &d2, 1e-12);
    let (rec_ies2, _) = to_ies(&d2, WriteVersion::Lm63_2019);
    let (d3, _) = from_ies(&rec_ies2).unwrap();
    assert_same(&d, &d3, 1e-12);
    let (rec_ldt2, _) = to_ldt(&d3);
    let (d4, _) = from_ldt(&rec_ldt2).unwrap();
    assert_same(&d, &d4, 1e-12);
    assert!((d4.intensity_cd(90.0, 30.0) - i90).abs() < 1e-9);
    assert!((d4.intensity_cd(270.0, 30.0) - i270).abs() < 1e-9);
}

#[test]
fn json_dump_reads_back_exactly() {
    let d = asymmetric();
    let text = dump::to_json(&d);
    assert!(text.starts_with("{\n  \"candela_artifact\": \"photometry\",\n  \"version\": 1,"));
    let back = dump::from_json(&text).unwrap();
    assert_eq!(back, d);
    // values that do not print short survive too
    let odd = dist(
        vec![0.0],
        vec![0.0, 0.1, 90.0],
        |_, g| 1.0 / 3.0 + g * 1e-17,
        Symmetry::Rotational,
    );
    assert_eq!(dump::from_json(&dump::to_json(&odd)).unwrap(), odd);
    // a dump that breaks an invariant is refused
    let bad = text.replacen("\"symmetry\": \"none\"", "\"symmetry\": \"quadrant\"", 1);
    assert!(dump::from_json(&bad).is_err());
}

#[test]
fn absolute_ies_to_ldt_uses_integrated_flux_and_negative_count() {
    let mut f = ies(
        vec![0.0],
        range(0.0, 90.0, 5.0),
        vec![
            range(0.0, 90.0, 5.0)
                .iter()
                .map(|g| 500.0 * g.to_radians().cos())
                .collect(),
        ],
    );
    f.lumens_per_lamp = -1.0;
    f.lamp_count = 24.0;
    let (d, _) = from_ies(&f).unwrap();
    let (rec, w) = to_ldt(&d);
    assert_eq!(rec.lamp_sets[0].count, -24);
    assert!(rel(rec.lamp_sets[0].flux_lm, luminous_flux_lm(&d)) < 1e-12);
    assert!(w.iter().any(|w| w.code == "absolute"));
    let (back, _) = from_ldt(&rec).unwrap();
    assert_eq!(back.info().lamp_flux_lm, None);
    assert_same(&d, &back, 1e-12);
}

#[test]
fn ldt_length_lies_along_c90_and_maps_to_ies_width() {
    // luxpy's pair: LDT luminous length 300 mm, width 200 mm <-> IES width 0.300, length 0.200.
    let f = ldt(1, vec![0.0], vec![0.0, 90.0], vec![vec![100.0, 0.0]]);
    let (d, _) = from_ldt(&f).unwrap();
    assert_eq!(
        d.info().luminous_shape,
        LuminousShape::Rectangle {
            length_m: 0.2,
            width_m: 0.3
        }
    );
    let (rec, _) = to_ies(&d, WriteVersion::Lm63_2002);
    assert_eq!((rec.width, rec.length, rec.height), (0.3, 0.2, 0.0));
    let (back, _) = to_ldt(&from_ies(&rec).unwrap().0);
    assert_eq!(
        (back.luminous_length_mm, back.luminous_width_mm),
        (300.0, 200.0)
    );
    // circular: width 0, length = diameter
    let mut f = f;
    f.luminous_width_mm = 0.0;
    let (d, _) = from_ldt(&f).unwrap();
    assert_eq!(
        d.info().luminous_shape,
        LuminousShape::Ellipse {
            length_m: 0.3,
            width_m: 0.3
        }
    );
    let (back, _) = to_ldt(&d);
    assert_eq!(
        (back.luminous_length_mm, back.luminous_width_mm),
        (300.0, 0.0)
    );
}

mod corpus;

#[test]
fn isotropic_1000_cd_ies_file_gives_4000_pi_lm() {
    let text = "IESNA:LM-63-2002\r\n[TEST] t\r\n[TESTLAB] l\r\n[ISSUEDATE] d\r\n[MANUFAC] m\r\n\
                TILT=NONE\r\n1 -1 1 7 1 1 2 0 0 0\r\n1 1 0\r\n0 30 60 90 120 150 180\r\n0\r\n\
                1000 1000 1000 1000 1000 1000 1000\r\n";
    let f = candela::formats::ies::parse(text.as_bytes()).unwrap().value;
    let (d, _) = from_ies(&f).unwrap();
    assert!(rel(luminous_flux_lm(&d), 4000.0 * PI) < 1e-9);
    assert_eq!(metrics(&d).lor, None);
}
