//! The datasheet pages and the index, as self-contained HTML (inline CSS and SVG, no
//! scripts, no external resources), so they open from disk with nothing else around.
//! Void elements are self-closed and only XML's five entities are used, so every page is
//! also well-formed XML, which tests check with an XML parser.

use std::fmt::Write;

use super::table::{show, symmetry_name};
use super::{Failure, Sheet};
use crate::photometry::metrics::LobeShape;
use crate::plot::{FONT_FAMILY, ellipsize, escape};
use crate::util::fixed;

const STYLE: &str = "body{margin:1.5em auto;max-width:90em;padding:0 1em;color:#222;\
font-family:FONTS}\
h1{font-size:1.3em;margin:.2em 0}h2{font-size:1.15em;margin-top:1.5em}\
nav{font-size:.9em}.sub{color:#555;margin-top:0}\
table{border-collapse:collapse}th,td{padding:.25em .6em;border-bottom:1px solid #ddd;\
text-align:left;vertical-align:middle}th{background:#f4f4f4}\
td.num{text-align:right;white-space:nowrap}td.name{min-width:10em;max-width:20em}\
td.file{font-size:.8em;color:#555;min-width:14em;overflow-wrap:anywhere}\
.diagrams{display:flex;flex-wrap:wrap;gap:1em}figure{margin:0}\
figcaption{font-size:.85em;color:#555}svg{max-width:100%;height:auto}\
pre,.kw td{white-space:pre-wrap;margin:0}.errors td{color:#a00}.warnings li{color:#850}td.flag a{color:#850;white-space:nowrap}.catalog{font-size:.85em}.catalog td{padding:.1em .4em}.catalog th{padding:.3em .4em}.catalog svg{display:block;width:84px;max-width:none;height:auto}.catalog td.name{min-width:8em;max-width:15em}.catalog td:nth-child(3){max-width:9em}.catalog td.file{min-width:0;font-size:.85em}.catalog td.file div{max-width:9em;white-space:nowrap;overflow:hidden;text-overflow:ellipsis}";

fn head(out: &mut String, title: &str) {
    let _ = write!(
        out,
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\"/>\n\
         <meta name=\"viewport\" content=\"width=device-width, initial-scale=1\"/>\n\
         <link rel=\"icon\" href=\"data:,\"/>\n<title>{}</title>\n<style>{}</style>\n</head>\n<body>\n",
        escape(title),
        STYLE.replace("FONTS", FONT_FAMILY)
    );
}

/// An SVG to inline in HTML: without an XML declaration, if a backend wrote one.
fn inline_svg(svg: &str) -> &str {
    let s = svg.trim_start();
    if s.starts_with("<?xml") {
        s.find("?>").map(|i| s[i + 2..].trim_start()).unwrap_or(s)
    } else {
        s
    }
}

fn row(out: &mut String, label: &str, value: &str) {
    let _ = writeln!(
        out,
        "<tr><th>{}</th><td>{}</td></tr>",
        escape(label),
        escape(value)
    );
}

/// `54.4°`, what the figure is when it is not one lobe's width (`batwing`), or an en
/// dash.
fn degrees(v: Option<f64>, shape: LobeShape) -> String {
    match (v, shape) {
        (Some(x), LobeShape::Single) if x.is_finite() => format!("{}\u{b0}", fixed(x, 1)),
        (_, LobeShape::Batwing | LobeShape::Over180) => shape.label().unwrap_or_default().into(),
        _ => "\u{2013}".into(),
    }
}

/// A figure in the two plane pairs: `34.5° / 40.2°`, `batwing / 40.2°`.
fn pair(v: [Option<f64>; 2], shape: [LobeShape; 2]) -> String {
    let [a, b] = [degrees(v[0], shape[0]), degrees(v[1], shape[1])];
    if a == "\u{2013}" && b == a {
        a
    } else {
        format!("{a} / {b}")
    }
}

/// Efficacy in lm/W, or for a radiometric file its radiant efficiency in W/W.
fn flux_per_watt(f: &super::KeyFigures) -> String {
    match f.radiant_efficiency {
        Some(r) => show(Some(r), 4, "W/W"),
        None => show(f.efficacy_lm_per_w, 1, "lm/W"),
    }
}

/// The datasheet UGR, crosswise / endwise.
fn ugr_pair((cw, ew): (Option<f64>, Option<f64>)) -> String {
    match (cw, ew) {
        (None, None) => "\u{2013}".into(),
        _ => format!("{} / {}", super::ugr_value(cw), super::ugr_value(ew)),
    }
}

/// The "data warnings" block, above the figures so it is read first; nothing when the
/// data raised no warning.
fn warnings_html(out: &mut String, warnings: &[String]) {
    if warnings.is_empty() {
        return;
    }
    let _ = writeln!(
        out,
        "<section id=\"warnings\" class=\"warnings\">\n<h2>Data warnings ({})</h2>\n<ul>",
        warnings.len()
    );
    for w in warnings {
        let _ = writeln!(out, "<li>{}</li>", escape(w));
    }
    out.push_str("</ul>\n</section>\n");
}

/// The index's flag cell: the warning count, linked to the page's block; empty when
/// there are none, so that flagged rows stand out.
fn flag_cell(s: &Sheet) -> String {
    match s.warnings.len() {
        0 => "<td class=\"flag\"></td>".into(),
        n => format!(
            "<td class=\"flag\"><a href=\"{}.html#warnings\" title=\"{n} data warning{}\">\u{26a0} {n}</a></td>",
            s.page,
            if n == 1 { "" } else { "s" }
        ),
    }
}

/// The datasheet of one luminaire (`<page>.html`).
pub fn datasheet_html(s: &Sheet) -> String {
    let f = &s.figures;
    let name = s.name();
    let mut out = String::new();
    head(&mut out, &format!("{name}: datasheet"));
    let _ = writeln!(
        out,
        "<nav><a href=\"index.html\">Catalog</a> \u{b7} <a href=\"{}.json\">JSON summary</a></nav>",
        s.page
    );
    let _ = writeln!(out, "<h1>{}</h1>", escape(&name));
    let sub: Vec<&str> = [
        s.info.manufacturer.as_str(),
        s.info.catalog_number.as_str(),
        s.source.as_str(),
    ]
    .into_iter()
    .filter(|x| !x.trim().is_empty())
    .collect();
    let _ = writeln!(
        out,
        "<p class=\"sub\">{}</p>",
        escape(&sub.join(" \u{b7} "))
    );
    warnings_html(&mut out, &s.warnings);
    out.push_str("<section class=\"diagrams\">\n<figure class=\"polar\">\n");
    out.push_str(inline_svg(&s.polar_svg));
    out.push_str("<figcaption>Polar intensity diagram</figcaption>\n</figure>\n");
    out.push_str("<figure class=\"cartesian\">\n");
    out.push_str(inline_svg(&s.cartesian_svg));
    out.push_str("<figcaption>Intensity against gamma</figcaption>\n</figure>\n</section>\n");
    out.push_str(&super::outdoor::section_html(&s.shape_diagrams, &s.outdoor));

    out.push_str("<h2>Key figures</h2>\n<table class=\"figures\">\n");
    let (cd, lm) = (f.units.intensity(), f.units.flux());
    if !f.units.is_photometric() {
        row(
            &mut out,
            "Units",
            &format!("radiometric: intensities in {cd}, flux in {lm}"),
        );
    }
    row(&mut out, "Luminaire flux", &show(f.flux_lm, 0, lm));
    row(
        &mut out,
        "Light output ratio",
        &show(f.lor.map(|x| x * 100.0), 1, "%"),
    );
    row(
        &mut out,
        "Maximum intensity",
        &show(Some(f.max_intensity_cd), 1, cd),
    );
    row(
        &mut out,
        "Beam angle (50 %), C0-C180 / C90-C270",
        &pair(f.beam_angle_deg, f.beam_shape),
    );
    row(
        &mut out,
        "Field angle (10 %), C0-C180 / C90-C270",
        &pair(f.field_angle_deg, f.field_shape),
    );
    row(
        &mut out,
        "Downward flux fraction",
        &show(f.dff.map(|x| x * 100.0), 1, "%"),
    );
    row(
        &mut out,
        "CIE flux code",
        &f.cie_flux_code_text().unwrap_or_else(|| "\u{2013}".into()),
    );
    row(&mut out, "Input power", &show(f.input_watts, 1, "W"));
    row(
        &mut out,
        f.units.flux_per_input_power_name(),
        &flux_per_watt(f),
    );
    row(&mut out, "Symmetry", &symmetry_name(s));
    let format = format!("{} {}", s.info.source.format, s.info.source.version);
    row(&mut out, "File format", format.trim());
    out.push_str("</table>\n");

    out.push_str("<h2>Lamps</h2>\n<table class=\"lamps\">\n");
    row(&mut out, "Number of lamps", &fixed(s.info.lamp_count, 0));
    let lamp = if s.info.lamp.trim().is_empty() {
        "\u{2013}"
    } else {
        s.info.lamp.as_str()
    };
    row(&mut out, "Lamp", lamp);
    row(&mut out, "Rated lamp flux", &show(f.lamp_flux_lm, 0, lm));
    out.push_str("</table>\n");

    let (l, w, h) = f.size_m;
    out.push_str("<h2>Luminous opening</h2>\n<table class=\"dimensions\">\n");
    row(&mut out, "Shape", f.shape);
    row(&mut out, "Length (along C0)", &show(Some(l), 3, "m"));
    row(&mut out, "Width (along C90)", &show(Some(w), 3, "m"));
    row(&mut out, "Height", &show(Some(h), 3, "m"));
    out.push_str("</table>\n");

    out.push_str(&super::tables_html(&s.tables));

    if !s.info.keywords.is_empty() {
        out.push_str("<h2>Keywords</h2>\n<table class=\"kw\">\n");
        for (k, v) in &s.info.keywords {
            row(&mut out, k, v);
        }
        out.push_str("</table>\n");
    }
    out.push_str("</body>\n</html>\n");
    out
}

/// index.html: one row per luminaire (small diagram, key figures, link to its page), then
/// the files that failed.
pub fn index_html(sheets: &[Sheet], failures: &[Failure]) -> String {
    let mut out = String::new();
    head(&mut out, "Luminaire catalog");
    out.push_str("<h1>Luminaire catalog</h1>\n");
    let _ = writeln!(
        out,
        "<p class=\"sub\">{} luminaires{}. Figures as a table: <a href=\"catalog.csv\">catalog.csv</a>.</p>",
        sheets.len(),
        if failures.is_empty() {
            String::new()
        } else {
            format!(
                ", {} <a href=\"#errors\">file{} failed</a>",
                failures.len(),
                if failures.len() == 1 { "" } else { "s" }
            )
        }
    );
    out.push_str(
        "<table class=\"catalog\">\n<thead><tr><th>Diagram</th><th>Luminaire</th>\
         <th>Manufacturer</th><th>Flux</th><th>LOR</th><th>Max intensity</th>\
         <th>Beam angle</th><th>Field angle</th><th>CIE flux code</th><th>Power</th><th>Efficacy</th>\
         <th>UGR 4H\u{d7}8H</th><th>L \u{2265}65\u{b0}</th><th>BUG</th><th>Road type</th><th>Warnings</th><th>File</th></tr></thead>\n<tbody>\n",
    );
    for s in sheets {
        let f = &s.figures;
        let _ = write!(
            out,
            "<tr class=\"luminaire\"><td>{}</td><td class=\"name\"><a href=\"{}.html\" title=\"{}\">{}</a></td><td>{}</td>",
            inline_svg(&s.thumbnail_svg).trim_end(),
            s.page,
            escape(&s.name()),
            escape(&ellipsize(&s.name(), 70)),
            escape(&ellipsize(&s.info.manufacturer, 40))
        );
        let cells = [
            show(f.flux_lm, 0, f.units.flux()),
            show(f.lor.map(|x| x * 100.0), 1, "%"),
            show(Some(f.max_intensity_cd), 0, f.units.intensity()),
            pair(f.beam_angle_deg, f.beam_shape),
            pair(f.field_angle_deg, f.field_shape),
            f.cie_flux_code_text().unwrap_or_else(|| "\u{2013}".into()),
            show(f.input_watts, 1, "W"),
            flux_per_watt(f),
            ugr_pair(s.tables.ugr_datasheet()),
            show(s.tables.max_luminance_65_cd_m2(), 0, "cd/m\u{b2}"),
            s.outdoor.bug_rating.clone(),
            s.outdoor.road_type.clone(),
        ];
        for c in cells {
            let _ = write!(out, "<td class=\"num\">{}</td>", escape(&c));
        }
        out.push_str(&flag_cell(s));
        // One line (ellipsised by the style), the whole path as the tooltip.
        let _ = writeln!(
            out,
            "<td class=\"file\" title=\"{0}\"><div>{0}</div></td></tr>",
            escape(&s.source)
        );
    }
    out.push_str("</tbody>\n</table>\n");
    if !failures.is_empty() {
        let _ = writeln!(
            out,
            "<section id=\"errors\">\n<h2>Files that failed ({})</h2>\n<table class=\"errors\">",
            failures.len()
        );
        for fail in failures {
            let _ = writeln!(
                out,
                "<tr class=\"failure\"><td>{}</td><td><pre>{}</pre></td></tr>",
                escape(&fail.source),
                escape(&fail.message)
            );
        }
        out.push_str("</table>\n</section>\n");
    }
    out.push_str("</body>\n</html>\n");
    out
}
