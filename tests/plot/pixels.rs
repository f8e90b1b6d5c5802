//! Curves checked on the pixels resvg renders: radius, sides, the upper half.

use super::*;

#[test]
fn isotropic_curve_is_a_circle_of_the_expected_radius() {
    let d = isotropic(730.0);
    let opts = options(&d, vec![PlanePair::C0_C180]);
    let c = curves(&d);
    let lay = polar_layout(&c, &opts);
    // 730 cd on rings of 200: the outer ring is 800 cd.
    assert_eq!(lay.ticks.top(), 800.0);
    assert_eq!(lay.range_deg, 180.0, "an isotropic source has up-light");
    let expected = 730.0 / 800.0 * lay.radius_px;
    let svg = polar_svg(&c, &opts);
    assert_eq!(well_formed(&svg), "svg");
    let pix = render(&svg);
    // Inside the outer ring plus a margin: the legend below holds the same colour.
    let px: Vec<_> = colored(&pix, orange)
        .into_iter()
        .filter(|(x, y, _)| (x - lay.cx).hypot(y - lay.cy) < lay.radius_px + 10.0)
        .collect();
    assert!(px.len() > 500, "the curve is drawn: {} px", px.len());
    // Weighted mean distance from the centre, in 24 sectors of 15 degrees around the
    // circle (the ends at the zenith, where the path starts and stops, included).
    let mut worst = 0.0f64;
    for k in 0..24 {
        let mid = (k as f64 * 15.0).to_radians();
        let (mut sw, mut sr) = (0.0, 0.0);
        for &(x, y, w) in &px {
            let a = (y - lay.cy).atan2(x - lay.cx);
            let diff = (a - mid + std::f64::consts::PI).rem_euclid(std::f64::consts::TAU)
                - std::f64::consts::PI;
            if diff.abs() < 3f64.to_radians() {
                sw += w;
                sr += w * ((x - lay.cx).powi(2) + (y - lay.cy).powi(2)).sqrt();
            }
        }
        assert!(sw > 3.0, "sector {k} has curve pixels");
        let r = sr / sw;
        worst = worst.max((r - expected).abs());
        assert!(
            (r - expected).abs() < 1.0,
            "sector at {} deg: radius {r:.2} px, expected {expected:.2}",
            k * 15
        );
    }
    eprintln!("isotropic circle: radius {expected:.2} px, worst sector off by {worst:.3} px");
}

#[test]
fn half_planes_lie_on_their_documented_sides() {
    let d = asymmetric();
    let opts = options(&d, vec![PlanePair::C0_C180, PlanePair::C90_C270]);
    let c = curves(&d);
    let lay = polar_layout(&c, &opts);
    assert_eq!(lay.range_deg, 90.0, "no up-light: lower half only");
    assert_eq!(lay.ticks.top(), 1000.0);
    let svg = polar_svg(&c, &opts);
    well_formed(&svg);
    let pix = render(&svg);
    // The farthest curve pixel on each side, from the centre: C0 (1000 cd) right and
    // C180 (200) left for the solid orange curve; C90 (600) right, C270 (100) left for the
    // dashed blue one.
    let reach = |f: fn(tiny_skia::PremultipliedColorU8) -> f64, right: bool| -> f64 {
        colored(&pix, f)
            .iter()
            .filter(|(x, _, w)| {
                *w > 0.5
                    && if right {
                        *x > lay.cx + 3.0
                    } else {
                        *x < lay.cx - 3.0
                    }
            })
            .map(|(x, y, _)| (x - lay.cx).hypot(y - lay.cy))
            // The legend, below the diagram, holds the same colours.
            .filter(|d| *d < lay.radius_px + 10.0)
            .fold(0.0, f64::max)
    };
    let r = lay.radius_px;
    let near = |got: f64, cd: f64| (got - cd / 1000.0 * r).abs() < 2.5;
    let (o_right, o_left) = (reach(orange, true), reach(orange, false));
    let (b_right, b_left) = (reach(blue, true), reach(blue, false));
    assert!(near(o_right, 1000.0), "C0 on the right: {o_right:.1} px");
    assert!(near(o_left, 200.0), "C180 on the left: {o_left:.1} px");
    assert!(near(b_right, 600.0), "C90 on the right: {b_right:.1} px");
    assert!(near(b_left, 100.0), "C270 on the left: {b_left:.1} px");
    // Downwards: nothing of the curves above the horizontal.
    let above = colored(&pix, orange)
        .iter()
        .chain(colored(&pix, blue).iter())
        .filter(|(_, y, w)| *w > 0.5 && *y < lay.cy - 3.0)
        .count();
    assert_eq!(above, 0, "curve pixels above the horizontal");
}
#[test]
fn the_upper_half_is_drawn_only_when_there_is_up_light() {
    let g: Vec<f64> = (0..=18).map(|k| k as f64 * 10.0).collect();
    // cos(90 deg) is 6e-17, not zero: that is no up-light.
    let down: Vec<f64> = g
        .iter()
        .map(|x| 1000.0 * x.to_radians().cos().max(0.0))
        .collect();
    let mut up = down.clone();
    up[17] = 0.5; // 0.5 cd at gamma 170
    for (cd, range) in [(down, 90.0), (up, 180.0)] {
        let d = dist(vec![0.0], g.clone(), cd, Symmetry::Rotational, None);
        let opts = options(&d, vec![PlanePair::C0_C180]);
        let lay = polar_layout(&curves(&d), &opts);
        assert_eq!(lay.range_deg, range);
        let cart = cartesian_svg(&curves(&d), &opts).unwrap();
        assert_eq!(
            cart.contains("\n-180\n"),
            range > 90.0,
            "cartesian gamma axis"
        );
    }
}

/// The farthest curve pixel from the centre on one side (more than 3 px off the vertical
/// axis, inside the outer ring: the legend shares the colours).
fn reach(
    pix: &tiny_skia::Pixmap,
    lay: &candela::plot::PolarLayout,
    f: fn(tiny_skia::PremultipliedColorU8) -> f64,
    right: bool,
) -> f64 {
    colored(pix, f)
        .iter()
        .filter(|(x, _, w)| {
            *w > 0.5
                && if right {
                    *x > lay.cx + 3.0
                } else {
                    *x < lay.cx - 3.0
                }
        })
        .map(|(x, y, _)| (x - lay.cx).hypot(y - lay.cy))
        .filter(|d| *d < lay.radius_px + 10.0)
        .fold(0.0, f64::max)
}

#[test]
fn real_asymmetric_files_draw_c0_and_c90_on_the_right() {
    // Every corpus file whose halves differ: predicted reach of each half from the data,
    // measured reach from the pixels.
    let mut checked = 0;
    let mut dirs: Vec<_> = ["ies", "ldt"]
        .iter()
        .flat_map(|d| std::fs::read_dir(crate::util::fixture("corpus").join(d)).unwrap())
        .map(|e| e.unwrap().path())
        .collect();
    dirs.sort();
    for path in dirs {
        let Ok(loaded) = candela::cli::load::load(&path) else {
            continue;
        };
        let d = loaded.distribution;
        if d.symmetry() == Symmetry::Rotational {
            continue;
        }
        let opts = options(&d, vec![PlanePair::C0_C180, PlanePair::C90_C270]);
        let c = curves(&d);
        let lay = polar_layout(&c, &opts);
        let gammas: Vec<f64> = (0..=lay.range_deg as usize).map(|g| g as f64).collect();
        // Predicted: the farthest point of the half more than `off` px off the axis. Pixels
        // more than 3 px off come from path points more than 2 px off (the stroke is 2 px
        // wide), so the measurement lies between the predictions for 4 and 2 px.
        let predict = |c_deg: f64, right: bool, off: f64| -> f64 {
            gammas
                .iter()
                .map(|&g| {
                    let (x, y) = lay.point(d.intensity_cd(c_deg, g) * opts.scale.per_cd, g, right);
                    (x - lay.cx, y - lay.cy)
                })
                .filter(|(x, _)| x.abs() > off)
                .map(|(x, y)| x.hypot(y))
                .fold(0.0, f64::max)
        };
        let pix = render(&polar_svg(&c, &opts));
        for (c_deg, f) in [(0.0, orange as fn(_) -> f64), (90.0, blue as fn(_) -> f64)] {
            let right = (predict(c_deg, true, 4.0), predict(c_deg, true, 2.0));
            let left = (
                predict(c_deg + 180.0, false, 4.0),
                predict(c_deg + 180.0, false, 2.0),
            );
            if (right.0 - left.0).abs() < 0.15 * lay.radius_px {
                continue;
            }
            let (got_r, got_l) = (reach(&pix, &lay, f, true), reach(&pix, &lay, f, false));
            let name = path.file_name().unwrap().to_string_lossy();
            let within = |got: f64, (lo, hi): (f64, f64)| got > lo - 1.5 && got < hi + 1.5;
            assert!(
                within(got_r, right) && within(got_l, left),
                "{name} C{c_deg}: right {got_r:.1} px (data {right:.1?}), left {got_l:.1} px (data {left:.1?})"
            );
            checked += 1;
        }
    }
    assert!(
        checked >= 5,
        "only {checked} asymmetric plane pairs in the corpus"
    );
    eprintln!("{checked} asymmetric plane pairs checked on their sides");
}
