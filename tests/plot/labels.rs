//! Labels, titles and legends.

use super::*;

/// The texts inside `<g class="{class}">` as (x, fill, content).
fn texts_in(svg: &str, class: &str) -> Vec<(f64, String, String)> {
    let doc = usvg::roxmltree::Document::parse(svg).unwrap();
    doc.descendants()
        .filter(|n| n.has_tag_name("g") && n.attribute("class") == Some(class))
        .flat_map(|g| g.descendants().filter(|n| n.has_tag_name("text")))
        .map(|t| {
            (
                t.attribute("x").unwrap().parse().unwrap(),
                t.attribute("fill").unwrap_or("").to_string(),
                t.text().unwrap_or("").to_string(),
            )
        })
        .collect()
}

#[test]
fn polar_halves_are_labelled_on_their_sides() {
    let d = asymmetric();
    let opts = options(&d, vec![PlanePair::C0_C180, PlanePair::C90_C270]);
    let c = curves(&d);
    let lay = polar_layout(&c, &opts);
    let svg = polar_svg(&c, &opts);
    let halves = texts_in(&svg, "halves");
    let side = |label: &str| -> (f64, String) {
        let t = halves
            .iter()
            .find(|t| t.2 == label)
            .unwrap_or_else(|| panic!("no half label {label}: {halves:?}"));
        (t.0, t.1.clone())
    };
    for (label, right, color) in [
        ("C0", true, "#d55e00"),
        ("C180", false, "#d55e00"),
        ("C90", true, "#0072b2"),
        ("C270", false, "#0072b2"),
    ] {
        let (x, fill) = side(label);
        assert_eq!(x > lay.cx, right, "{label} at x {x}, centre {}", lay.cx);
        // Near the rim, not at the centre.
        assert!((x - lay.cx).abs() > 0.8 * lay.radius_px, "{label} at x {x}");
        assert_eq!(fill, color, "{label} in its pair's colour");
    }
    assert_eq!(halves.len(), 4);
    // Thumbnails stay bare.
    let mut thumb = opts.clone();
    thumb.thumbnail = true;
    assert!(texts_in(&polar_svg(&c, &thumb), "halves").is_empty());
}

#[test]
fn polar_document_title_uses_the_visible_title_fallback() {
    let mut d = asymmetric();
    d.luminaire_mut().name = "  ".into();
    let mut opts = options(&d, vec![PlanePair::C0_C180]);
    opts.title = Some(DiagramTitle {
        name: "lum.ies".into(),
        flux_lm: None,
    });
    let c = curves(&d);
    let svg = polar_svg(&c, &opts);
    assert!(
        svg.contains("<title>Polar intensity diagram: lum.ies</title>"),
        "{}",
        &svg[..300]
    );
    opts.title = None;
    let svg = polar_svg(&c, &opts);
    assert!(svg.contains("<title>Polar intensity diagram</title>"));
    // Through the CLI: a nameless file is titled by its file name, inside and out.
    let dir = crate::util::test_dir("plot_title");
    std::fs::write(
        dir.join("nameless.json"),
        candela::photometry::dump::to_json(&d),
    )
    .unwrap();
    let run = crate::util::candela_in(&dir, &["plot", "nameless.json", "-o", "p.svg"]);
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let svg = std::fs::read_to_string(dir.join("p.svg")).unwrap();
    assert!(svg.contains("<title>Polar intensity diagram: nameless.json</title>"));
}

/// Stroked shapes of colour `stroke` (case-insensitive) as their point lists.
fn stroked(svg: &str, stroke: &str) -> Vec<Vec<(f64, f64)>> {
    let doc = usvg::roxmltree::Document::parse(svg).unwrap();
    let num = |s: &str| s.trim().parse::<f64>().unwrap();
    doc.descendants()
        .filter(|n| {
            n.attribute("stroke")
                .is_some_and(|s| s.eq_ignore_ascii_case(stroke))
        })
        .filter_map(|n| {
            if let Some(p) = n.attribute("points") {
                Some(
                    p.split_whitespace()
                        .filter_map(|xy| xy.split_once(','))
                        .map(|(x, y)| (num(x), num(y)))
                        .collect(),
                )
            } else if n.has_tag_name("line") {
                let a = |k: &str| num(n.attribute(k).unwrap());
                Some(vec![(a("x1"), a("y1")), (a("x2"), a("y2"))])
            } else {
                None
            }
        })
        .collect()
}

#[test]
fn cartesian_legend_samples_carry_the_curves_dash() {
    let d = asymmetric();
    let opts = options(&d, vec![PlanePair::C0_C180, PlanePair::C90_C270]);
    let svg = cartesian_svg(&curves(&d), &opts).unwrap();
    let doc = usvg::roxmltree::Document::parse(&svg).unwrap();
    // The pieces of colour `stroke` in the legend row of `label`: left of the label text,
    // within a few pixels of its height.
    let pieces = |label: &str, stroke: &str| -> usize {
        let t = doc
            .descendants()
            .find(|n| n.has_tag_name("text") && n.text().map(str::trim) == Some(label))
            .unwrap_or_else(|| panic!("no legend text {label}"));
        let tx: f64 = t.attribute("x").unwrap().parse().unwrap();
        let ty: f64 = t.attribute("y").unwrap().parse().unwrap();
        stroked(&svg, stroke)
            .into_iter()
            .filter(|pts| {
                pts.iter()
                    .all(|&(x, y)| x < tx && x > tx - 40.0 && (y - ty).abs() < 12.0)
            })
            .count()
    };
    assert_eq!(pieces("C0-C180", "#d55e00"), 1, "solid sample: one stroke");
    assert!(
        pieces("C90-C270", "#0072b2") >= 2,
        "dashed sample: several dashes\n{svg}"
    );
}
