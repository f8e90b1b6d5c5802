//! The figures as text: the table rows shared by the HTML pages, catalog.csv, and the
//! per-luminaire JSON summary.

use serde::Serialize;

use super::{Failure, Sheet};
use crate::util::{fixed, json_f64};

/// A number at fixed decimals with its unit, or an en dash when unknown.
pub(crate) fn show(v: Option<f64>, decimals: usize, unit: &str) -> String {
    match v {
        Some(x) if x.is_finite() => {
            if unit.is_empty() {
                fixed(x, decimals)
            } else {
                format!("{} {unit}", fixed(x, decimals))
            }
        }
        _ => "\u{2013}".to_string(),
    }
}

fn csv_num(v: Option<f64>, decimals: usize) -> String {
    v.filter(|x| x.is_finite())
        .map(|x| fixed(x, decimals))
        .unwrap_or_default()
}

const COLUMNS: usize = 35;

/// The CSV header: the same figures as the index, one column per figure, units in names.
const CSV_HEADER: [&str; COLUMNS] = [
    "page",
    "source",
    "name",
    "manufacturer",
    "catalog_number",
    "format",
    "symmetry",
    "intensity_unit",
    "flux_unit",
    "flux_lm",
    "lamp_flux_lm",
    "lor_percent",
    "max_cd",
    "beam_c0_c180_deg",
    "beam_c90_c270_deg",
    "field_c0_c180_deg",
    "field_c90_c270_deg",
    "dff_percent",
    "cie_flux_code",
    "input_w",
    "efficacy_lm_per_w",
    "radiant_efficiency_w_per_w",
    "lamp_count",
    "lamp",
    "shape",
    "length_m",
    "width_m",
    "height_m",
    "ugr_crosswise",
    "ugr_endwise",
    "max_luminance_65_cd_m2",
    "bug_rating",
    "road_type",
    "warning_count",
    "error",
];

/// catalog.csv: one row per luminaire in input order, then one per failed file (with
/// only `source` and `error` filled).
pub fn catalog_csv(sheets: &[Sheet], failures: &[Failure]) -> String {
    let mut out = String::new();
    csv_record(&mut out, CSV_HEADER.iter().copied());
    for s in sheets {
        let f = &s.figures;
        let (l, wd, h) = f.size_m;
        let row: [String; COLUMNS] = [
            s.page.clone(),
            s.source.clone(),
            s.name(),
            s.info.manufacturer.clone(),
            s.info.catalog_number.clone(),
            s.info.source.format.clone(),
            symmetry_name(s),
            f.units.intensity().to_string(),
            f.units.flux().to_string(),
            csv_num(f.flux_lm, 1),
            csv_num(f.lamp_flux_lm, 1),
            csv_num(f.lor.map(|x| x * 100.0), 1),
            csv_num(Some(f.max_cd), 1),
            csv_num(f.beam_angle_deg[0], 1),
            csv_num(f.beam_angle_deg[1], 1),
            csv_num(f.field_angle_deg[0], 1),
            csv_num(f.field_angle_deg[1], 1),
            csv_num(f.dff.map(|x| x * 100.0), 1),
            f.cie_flux_code.clone().unwrap_or_default(),
            csv_num(f.input_watts, 1),
            csv_num(f.efficacy_lm_per_w, 1),
            csv_num(f.radiant_efficiency, 5),
            fixed(s.info.lamp_count, 0),
            s.info.lamp.clone(),
            f.shape.to_string(),
            fixed(l, 3),
            fixed(wd, 3),
            fixed(h, 3),
            csv_num(s.tables.ugr_datasheet().0, 1),
            csv_num(s.tables.ugr_datasheet().1, 1),
            csv_num(s.tables.max_luminance_65_cd_m2(), 0),
            s.outdoor.bug_rating.clone(),
            s.outdoor.road_type.clone(),
            s.warnings.len().to_string(),
            String::new(),
        ];
        csv_record(&mut out, row.iter().map(String::as_str));
    }
    for fail in failures {
        let mut row: Vec<String> = vec![String::new(); COLUMNS];
        row[1] = fail.source.clone();
        row[COLUMNS - 1] = fail.message.clone();
        csv_record(&mut out, row.iter().map(String::as_str));
    }
    out
}

/// One RFC 4180 record: fields with a comma or quote are quoted, quotes doubled; records
/// end with `\n`. Line breaks inside fields (multi-line names and keywords) become spaces,
/// so one line is one record for line-based tools.
fn csv_record<'a>(out: &mut String, fields: impl Iterator<Item = &'a str>) {
    for (i, f) in fields.enumerate() {
        if i > 0 {
            out.push(',');
        }
        let flat: String;
        let f = if f.contains(['\n', '\r']) {
            flat = f.replace("\r\n", " ").replace(['\n', '\r'], " ");
            flat.as_str()
        } else {
            f
        };
        if f.contains([',', '"']) {
            out.push('"');
            out.push_str(&f.replace('"', "\"\""));
            out.push('"');
        } else {
            out.push_str(f);
        }
    }
    out.push('\n');
}

/// `none`, `rotational`, `c0_c180`, ...
pub(crate) fn symmetry_name(s: &Sheet) -> String {
    serde_json::to_value(s.symmetry)
        .ok()
        .and_then(|v| v.as_str().map(str::to_string))
        .unwrap_or_default()
}

#[derive(Serialize)]
struct PairJson {
    c0_c180: Option<f64>,
    c90_c270: Option<f64>,
}

#[derive(Serialize)]
struct Summary<'a> {
    candela_artifact: &'static str,
    version: u32,
    page: &'a str,
    source: &'a str,
    name: String,
    manufacturer: &'a str,
    catalog_number: &'a str,
    format: &'a str,
    format_version: &'a str,
    symmetry: String,
    units: crate::photometry::Units,
    flux_lm: Option<f64>,
    lamp_flux_lm: Option<f64>,
    lor: Option<f64>,
    max_cd: f64,
    beam_angle_deg: PairJson,
    field_angle_deg: PairJson,
    dff: Option<f64>,
    cie_flux_code: Option<&'a str>,
    input_w: Option<f64>,
    efficacy_lm_per_w: Option<f64>,
    radiant_efficiency_w_per_w: Option<f64>,
    lamp_count: f64,
    lamp: &'a str,
    luminous_shape: &'static str,
    length_m: f64,
    width_m: f64,
    height_m: f64,
    bug_rating: &'a str,
    road_type: &'a str,
    keywords: Vec<[&'a str; 2]>,
    warnings: &'a [String],
}

/// The per-luminaire JSON summary (`<page>.json`), numbers to 6 significant digits.
pub fn summary_json(s: &Sheet) -> String {
    let f = &s.figures;
    let r = |v: Option<f64>| v.filter(|x| x.is_finite()).map(|x| json_f64(x, 6));
    let summary = Summary {
        candela_artifact: "catalog_summary",
        version: 1,
        page: &s.page,
        source: &s.source,
        name: s.name(),
        manufacturer: &s.info.manufacturer,
        catalog_number: &s.info.catalog_number,
        format: &s.info.source.format,
        format_version: &s.info.source.version,
        symmetry: symmetry_name(s),
        units: f.units,
        flux_lm: r(f.flux_lm),
        lamp_flux_lm: r(f.lamp_flux_lm),
        lor: r(f.lor),
        max_cd: json_f64(f.max_cd, 6),
        beam_angle_deg: PairJson {
            c0_c180: r(f.beam_angle_deg[0]),
            c90_c270: r(f.beam_angle_deg[1]),
        },
        field_angle_deg: PairJson {
            c0_c180: r(f.field_angle_deg[0]),
            c90_c270: r(f.field_angle_deg[1]),
        },
        dff: r(f.dff),
        cie_flux_code: f.cie_flux_code.as_deref(),
        input_w: r(f.input_watts),
        efficacy_lm_per_w: r(f.efficacy_lm_per_w),
        radiant_efficiency_w_per_w: r(f.radiant_efficiency),
        lamp_count: json_f64(s.info.lamp_count, 6),
        lamp: &s.info.lamp,
        luminous_shape: f.shape,
        length_m: json_f64(f.size_m.0, 6),
        width_m: json_f64(f.size_m.1, 6),
        height_m: json_f64(f.size_m.2, 6),
        bug_rating: &s.outdoor.bug_rating,
        road_type: &s.outdoor.road_type,
        keywords: s
            .info
            .keywords
            .iter()
            .map(|(k, v)| [k.as_str(), v.as_str()])
            .collect(),
        warnings: &s.warnings,
    };
    let mut out = serde_json::to_string_pretty(&summary).unwrap_or_default();
    out.push('\n');
    out
}
