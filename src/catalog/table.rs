//! The figures as text: the table rows shared by the HTML pages, catalog.csv, and the
//! per-luminaire JSON summary.

use serde::Serialize;

use super::{Failure, Sheet};
use crate::photometry::metrics::{LobeShape, PlaneShapes};
use crate::photometry::report::{Opening, Planes};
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

const COLUMNS: usize = 44;

/// The CSV header: the JSON summary's keys, flattened (`beam_angle_deg.c0_c180` is
/// `beam_angle_deg_c0_c180`, the CIE flux code's N1..N5 are `cie_flux_code_n1`..`_n5`),
/// with the same values; units in names.
const CSV_HEADER: [&str; COLUMNS] = [
    "page",
    "source",
    "name",
    "manufacturer",
    "catalog_number",
    "format",
    "format_version",
    "symmetry",
    "units_intensity",
    "units_flux",
    "flux_lm",
    "lamp_flux_lm",
    "lor",
    "max_intensity_cd",
    "beam_angle_deg_c0_c180",
    "beam_angle_deg_c90_c270",
    "field_angle_deg_c0_c180",
    "field_angle_deg_c90_c270",
    "beam_shape_c0_c180",
    "beam_shape_c90_c270",
    "field_shape_c0_c180",
    "field_shape_c90_c270",
    "dff",
    "cie_flux_code_n1",
    "cie_flux_code_n2",
    "cie_flux_code_n3",
    "cie_flux_code_n4",
    "cie_flux_code_n5",
    "input_watts",
    "efficacy_lm_per_w",
    "radiant_efficiency_w_per_w",
    "lamp_count",
    "lamp",
    "luminous_opening_shape",
    "luminous_opening_length_m",
    "luminous_opening_width_m",
    "luminous_opening_height_m",
    "ugr_datasheet_crosswise",
    "ugr_datasheet_endwise",
    "max_luminance_65_cd_m2",
    "bug_rating",
    "road_type",
    "warning_count",
    "error",
];

/// A lobe shape's name (`single`, `batwing`, ...), as in JSON.
fn lobe_name(shape: LobeShape) -> String {
    serde_json::to_value(shape)
        .ok()
        .and_then(|v| v.as_str().map(str::to_string))
        .unwrap_or_default()
}

/// One luminaire's CSV fields, in [`CSV_HEADER`]'s order.
fn csv_row(s: &Sheet) -> [String; COLUMNS] {
    let f = &s.figures;
    let (l, wd, h) = f.size_m;
    let code = |i: usize| {
        f.cie_flux_code[i]
            .map(|n| n.to_string())
            .unwrap_or_default()
    };
    let (ugr_cw, ugr_ew) = s.tables.ugr_datasheet();
    [
        s.page.clone(),
        s.source.clone(),
        s.name(),
        s.info.manufacturer.clone(),
        s.info.catalog_number.clone(),
        s.info.source.format.clone(),
        s.info.source.version.clone(),
        symmetry_name(s),
        f.units.intensity().to_string(),
        f.units.flux().to_string(),
        csv_num(f.flux_lm, 1),
        csv_num(f.lamp_flux_lm, 1),
        csv_num(f.lor, 4),
        csv_num(Some(f.max_intensity_cd), 1),
        csv_num(f.beam_angle_deg[0], 1),
        csv_num(f.beam_angle_deg[1], 1),
        csv_num(f.field_angle_deg[0], 1),
        csv_num(f.field_angle_deg[1], 1),
        lobe_name(f.beam_shape[0]),
        lobe_name(f.beam_shape[1]),
        lobe_name(f.field_shape[0]),
        lobe_name(f.field_shape[1]),
        csv_num(f.dff, 4),
        code(0),
        code(1),
        code(2),
        code(3),
        code(4),
        csv_num(f.input_watts, 1),
        csv_num(f.efficacy_lm_per_w, 1),
        csv_num(f.radiant_efficiency, 5),
        fixed(s.info.lamp_count, 0),
        s.info.lamp.clone(),
        f.shape.to_string(),
        fixed(l, 3),
        fixed(wd, 3),
        fixed(h, 3),
        csv_num(ugr_cw, 1),
        csv_num(ugr_ew, 1),
        csv_num(s.tables.max_luminance_65_cd_m2(), 0),
        s.outdoor.bug_rating.clone(),
        s.outdoor.road_type.clone(),
        s.warnings.len().to_string(),
        String::new(),
    ]
}

/// catalog.csv: one row per luminaire in input order, then one per failed file (with
/// only `source` and `error` filled).
pub fn catalog_csv(sheets: &[Sheet], failures: &[Failure]) -> String {
    let mut out = String::new();
    csv_record(&mut out, CSV_HEADER.iter().copied());
    for s in sheets {
        csv_record(&mut out, csv_row(s).iter().map(String::as_str));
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

/// The datasheet UGR (4H x 8H, 70/50/20), as `info --json` gives it.
#[derive(Serialize)]
struct UgrJson {
    crosswise: Option<f64>,
    endwise: Option<f64>,
}

/// `<page>.json`: the keys and values of `info --json` where both have a figure (see
/// the README's "Report keys"), then what only a catalog has.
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
    /// The file's edition (`info`'s `version`; here `version` is the summary's own).
    format_version: &'a str,
    symmetry: String,
    units: crate::photometry::Units,
    flux_lm: Option<f64>,
    lamp_flux_lm: Option<f64>,
    lor: Option<f64>,
    dff: Option<f64>,
    cie_flux_code: [Option<i64>; 5],
    max_intensity_cd: f64,
    beam_angle_deg: Planes,
    field_angle_deg: Planes,
    beam_shape: PlaneShapes,
    field_shape: PlaneShapes,
    luminous_opening: Opening,
    lamp_count: f64,
    lamp: &'a str,
    input_watts: Option<f64>,
    efficacy_lm_per_w: Option<f64>,
    radiant_efficiency_w_per_w: Option<f64>,
    ugr_datasheet: Option<UgrJson>,
    max_luminance_65_cd_m2: Option<f64>,
    bug_rating: &'a str,
    road_type: &'a str,
    keywords: Vec<[&'a str; 2]>,
    warnings: &'a [String],
}

/// The per-luminaire JSON summary (`<page>.json`), numbers to 6 significant digits.
pub fn summary_json(s: &Sheet) -> String {
    let f = &s.figures;
    let r = |v: Option<f64>| v.filter(|x| x.is_finite()).map(|x| json_f64(x, 6));
    let pair = |v: [Option<f64>; 2]| Planes {
        c0_c180: r(v[0]),
        c90_c270: r(v[1]),
    };
    let shapes = |v: [LobeShape; 2]| PlaneShapes {
        c0_c180: v[0],
        c90_c270: v[1],
    };
    let (ugr_cw, ugr_ew) = s.tables.ugr_datasheet();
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
        dff: r(f.dff),
        cie_flux_code: f.cie_flux_code,
        max_intensity_cd: json_f64(f.max_intensity_cd, 6),
        beam_angle_deg: pair(f.beam_angle_deg),
        field_angle_deg: pair(f.field_angle_deg),
        beam_shape: shapes(f.beam_shape),
        field_shape: shapes(f.field_shape),
        luminous_opening: Opening {
            shape: f.shape.to_string(),
            length_m: json_f64(f.size_m.0, 6),
            width_m: json_f64(f.size_m.1, 6),
            height_m: json_f64(f.size_m.2, 6),
        },
        lamp_count: json_f64(s.info.lamp_count, 6),
        lamp: &s.info.lamp,
        input_watts: r(f.input_watts),
        efficacy_lm_per_w: r(f.efficacy_lm_per_w),
        radiant_efficiency_w_per_w: r(f.radiant_efficiency),
        ugr_datasheet: (ugr_cw.is_some() || ugr_ew.is_some()).then(|| UgrJson {
            crosswise: r(ugr_cw),
            endwise: r(ugr_ew),
        }),
        max_luminance_65_cd_m2: r(s.tables.max_luminance_65_cd_m2()),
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
