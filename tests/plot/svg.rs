//! Well-formed, deterministic SVG; a fit drawn over markers; units and planes checked.

use super::*;

#[test]
fn svgs_are_well_formed_and_deterministic() {
    let mut d = asymmetric();
    d.luminaire_mut().name = "Spot <\"A&B\"> \u{e9}t\u{e9} \u{1}".into();
    d.luminaire_mut().lamp_flux_lm = Some(2000.0);
    let mut opts = options(&d, vec![PlanePair::C0_C180, PlanePair::C90_C270]);
    opts.title = Some(DiagramTitle {
        name: d.luminaire().name.clone(),
        flux_lm: Some(1234.6),
    });
    let c = curves(&d);
    for thumbnail in [false, true] {
        opts.thumbnail = thumbnail;
        let polar = polar_svg(&c, &opts);
        let cart = cartesian_svg(&c, &opts).unwrap();
        assert_eq!(well_formed(&polar), "svg");
        assert_eq!(well_formed(&cart), "svg");
        assert_eq!(polar, polar_svg(&c, &opts));
        assert_eq!(cart, cartesian_svg(&c, &opts).unwrap());
        // Text names a font list, never a bare generic family.
        assert!(polar.contains("font-family=\"DejaVu Sans, Liberation Sans, Arial"));
        assert!(!cart.contains("font-family=\"sans-serif\""));
        assert!(!polar.contains("-0.00"), "negative zero in coordinates");
    }
    opts.thumbnail = false;
    let polar = polar_svg(&c, &opts);
    // Relative photometry defaults to cd/klm: 1000 cd at 2000 lm is 500 cd/klm.
    assert!(polar.contains(">cd/klm</text>"));
    assert!(
        polar.contains(">1235 lm, max 500 cd/klm in C0-C180, C90-C270</text>"),
        "title figures"
    );
    assert!(polar.contains(">C90-C270</text>"), "legend");
    assert_eq!(polar_layout(&c, &opts).ticks.top(), 500.0);
    let cart = cartesian_svg(&c, &opts).unwrap();
    assert!(cart.contains("intensity (cd/klm)"));
}

/// A model standing in for a fit: the measured curve scaled by 0.9, so the curve and the
/// markers are told apart.
struct Scaled<'a>(&'a Distribution, f64);

impl IntensityModel for Scaled<'_> {
    fn intensity_cd(&self, c_deg: f64, gamma_deg: f64) -> f64 {
        self.0.intensity_cd(c_deg, gamma_deg) * self.1
    }
    fn info(&self) -> &LuminaireInfo {
        self.0.luminaire()
    }
}

#[test]
fn a_fit_is_a_curve_over_markers_at_the_measured_angles() {
    let d = isotropic(730.0);
    let fit = Scaled(&d, 0.9);
    let opts = options(&d, vec![PlanePair::C0_C180]);
    let c = Curves {
        measured: &d,
        measured_gamma_deg: d.gamma_deg(),
        fit: Some(&fit),
    };
    let svg = polar_svg(&c, &opts);
    well_formed(&svg);
    // One marker per measured angle on each half, plus the legend's.
    let markers = svg.matches("r=\"2.20\" fill=").count();
    assert_eq!(markers, 2 * d.gamma_deg().len());
    assert!(svg.contains(">fit</text>") && svg.contains(">measured</text>"));
    let lay = polar_layout(&c, &opts);
    let pix = render(&svg);
    // The curve (the fit) is at 0.9 of the measured radius, below the nadir.
    let expected = 0.9 * 730.0 / 800.0 * lay.radius_px;
    let below: Vec<_> = colored(&pix, orange)
        .into_iter()
        .filter(|(x, y, _)| (x - lay.cx).abs() < 0.6 && *y > lay.cy)
        .collect();
    let fit_px: Vec<_> = below
        .iter()
        .filter(|p| p.1 - lay.cy < expected + 3.0)
        .collect();
    let (sw, sy) = fit_px
        .iter()
        .fold((0.0, 0.0), |(a, b), p| (a + p.2, b + p.2 * p.1));
    assert!(
        (sy / sw - lay.cy - expected).abs() < 1.0,
        "fit curve at nadir"
    );
    let cart = cartesian_svg(&c, &opts).unwrap();
    well_formed(&cart);
    assert!(cart.matches("<circle").count() >= 2 * d.gamma_deg().len());
}

#[test]
fn unit_and_planes_are_checked() {
    let d = isotropic(100.0);
    assert!(Scale::for_luminaire(Some(Unit::CandelaPerKlm), d.luminaire()).is_err());
    assert!(PlanePair::parse_list("C0-C180,C45-C225").is_ok());
    assert!(PlanePair::parse_list("C0-C90").is_err());
}
