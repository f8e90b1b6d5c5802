//! Diagrams: well-formed SVG, deterministic bytes, and geometry checked on the pixels
//! resvg renders (the curve of an isotropic source is a circle of the expected radius;
//! each half-plane lies on its documented side).

use candela::photometry::{Distribution, IntensityModel, LuminaireInfo, Symmetry};
use candela::plot::{
    Curves, DiagramTitle, PlanePair, PlotOptions, Scale, Unit, cartesian_svg, polar_layout,
    polar_svg,
};
use resvg::{tiny_skia, usvg};

mod cli;
mod labels;
mod pixels;
mod svg;

/// Parse as XML (roxmltree, strict about well-formedness) and return the root's name.
pub fn well_formed(svg: &str) -> String {
    let doc = usvg::roxmltree::Document::parse(svg)
        .unwrap_or_else(|e| panic!("not well-formed XML: {e}\n{svg}"));
    doc.root_element().tag_name().name().to_string()
}

/// Render at natural size (one SVG unit = one pixel). No fonts are loaded: labels draw
/// nothing, which keeps them out of the colour measurements.
pub fn render(svg: &str) -> tiny_skia::Pixmap {
    let tree = usvg::Tree::from_str(svg, &usvg::Options::default()).expect("usvg parses");
    let size = tree.size().to_int_size();
    let mut pix = tiny_skia::Pixmap::new(size.width(), size.height()).unwrap();
    resvg::render(&tree, tiny_skia::Transform::identity(), &mut pix.as_mut());
    pix
}

/// How much of a pixel is the orange of the first plane pair (#d55e00): 1 for the pure
/// colour, 0 for white or any grey (red minus blue separates it from both).
fn orange(p: tiny_skia::PremultipliedColorU8) -> f64 {
    ((p.red() as f64 - p.blue() as f64) / 213.0).clamp(0.0, 1.0)
}

/// How much of a pixel is the blue of the second pair (#0072b2).
fn blue(p: tiny_skia::PremultipliedColorU8) -> f64 {
    ((p.blue() as f64 - p.red() as f64) / 178.0).clamp(0.0, 1.0)
}

/// Pixels with weight > 0 as (x, y, weight), pixel centres.
fn colored(
    pix: &tiny_skia::Pixmap,
    f: fn(tiny_skia::PremultipliedColorU8) -> f64,
) -> Vec<(f64, f64, f64)> {
    let w = pix.width() as usize;
    pix.pixels()
        .iter()
        .enumerate()
        .filter_map(|(i, p)| {
            let a = f(*p);
            (a > 0.05).then(|| ((i % w) as f64 + 0.5, (i / w) as f64 + 0.5, a))
        })
        .collect()
}

fn dist(c: Vec<f64>, g: Vec<f64>, cd: Vec<f64>, s: Symmetry, flux: Option<f64>) -> Distribution {
    let mut info = LuminaireInfo::named("test luminaire");
    info.lamp_flux_lm = flux;
    Distribution::new(c, g, cd, s, info).unwrap()
}

fn isotropic(cd: f64) -> Distribution {
    let g: Vec<f64> = (0..=36).map(|k| k as f64 * 5.0).collect();
    let n = g.len();
    dist(vec![0.0], g, vec![cd; n], Symmetry::Rotational, None)
}

/// C0 1000 cd, C90 600, C180 200, C270 100, constant to gamma 60 and dark from 90.
fn asymmetric() -> Distribution {
    let g = vec![0.0, 30.0, 60.0, 90.0];
    let row = |v: f64| vec![v, v, v, 0.0];
    let cd = [row(1000.0), row(600.0), row(200.0), row(100.0)].concat();
    dist(vec![0.0, 90.0, 180.0, 270.0], g, cd, Symmetry::None, None)
}

fn options(d: &Distribution, planes: Vec<PlanePair>) -> PlotOptions {
    let mut o = PlotOptions::for_luminaire(d.luminaire());
    o.planes = planes;
    o
}

fn curves(d: &Distribution) -> Curves<'_> {
    Curves {
        measured: d,
        measured_gamma_deg: d.gamma_deg(),
        fit: None,
    }
}
