//! Issue 13.18: one vocabulary. `info --json`, the catalog's `<page>.json` and
//! catalog.csv use the same snake_case names for the same figures, with the same values:
//! the shape of the luminous opening, `max_intensity_cd`, `cie_flux_code` as N1..N5.

use serde_json::Value;

use crate::util::{candela_in, csv_fields, fixture, test_dir};

const FILES: [&str; 4] = [
    "corpus/ies/cu-calc__1_RAB_roadway_quadrant.IES",
    "corpus/ies/photometric-viewer__ies95_horizontal_cylinder_along_length.ies",
    "corpus/ies/photometric-viewer__ies95_ellipse_opening_along_width.ies",
    "corpus/ldt/eulumdat-luminance__sample_01_isym1.ldt",
];

/// Keys whose values must be the same in `info --json` and the catalog summary.
const SHARED: [&str; 22] = [
    "manufacturer",
    "catalog_number",
    "format",
    "symmetry",
    "units",
    "flux_lm",
    "lamp_flux_lm",
    "lor",
    "dff",
    "cie_flux_code",
    "max_intensity_cd",
    "beam_angle_deg",
    "field_angle_deg",
    "beam_shape",
    "field_shape",
    "luminous_opening",
    "lamp_count",
    "input_watts",
    "ugr_datasheet",
    "max_luminance_65_cd_m2",
    "bug_rating",
    "road_type",
];

/// The CSV columns that flatten an info key, with the decimals the CSV keeps.
const FLAT: [(&str, &str, i32); 17] = [
    ("flux_lm", "/flux_lm", 1),
    ("lor", "/lor", 4),
    ("dff", "/dff", 4),
    ("max_intensity_cd", "/max_intensity_cd", 1),
    ("beam_angle_deg_c0_c180", "/beam_angle_deg/c0_c180", 1),
    ("beam_angle_deg_c90_c270", "/beam_angle_deg/c90_c270", 1),
    ("field_angle_deg_c0_c180", "/field_angle_deg/c0_c180", 1),
    ("field_angle_deg_c90_c270", "/field_angle_deg/c90_c270", 1),
    ("cie_flux_code_n1", "/cie_flux_code/0", 0),
    ("cie_flux_code_n2", "/cie_flux_code/1", 0),
    ("cie_flux_code_n3", "/cie_flux_code/2", 0),
    ("cie_flux_code_n4", "/cie_flux_code/3", 0),
    ("cie_flux_code_n5", "/cie_flux_code/4", 0),
    ("input_watts", "/input_watts", 1),
    ("luminous_opening_length_m", "/luminous_opening/length_m", 3),
    ("luminous_opening_width_m", "/luminous_opening/width_m", 3),
    ("ugr_datasheet_crosswise", "/ugr_datasheet/crosswise", 1),
];

fn page_of(file: &str) -> String {
    let name = file.rsplit('/').next().unwrap();
    name[..name.rfind('.').unwrap()].to_string()
}

#[test]
fn info_the_catalog_json_and_the_csv_share_one_schema() {
    let dir = test_dir("findings_one_vocabulary");
    let paths: Vec<String> = FILES
        .iter()
        .map(|f| fixture(f).to_string_lossy().into_owned())
        .collect();
    let mut args = vec!["catalog", "-o", "out"];
    args.extend(paths.iter().map(String::as_str));
    let o = candela_in(&dir, &args);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let mut args = vec!["info", "--json", "--quiet"];
    args.extend(paths.iter().map(String::as_str));
    let info: Vec<Value> = serde_json::from_slice(&candela_in(&dir, &args).stdout).unwrap();

    let csv = std::fs::read_to_string(dir.join("out/catalog.csv")).unwrap();
    let mut lines = csv.lines();
    let header = csv_fields(lines.next().unwrap());
    let rows: Vec<Vec<String>> = lines.map(csv_fields).collect();
    for h in &header {
        assert!(
            h.chars()
                .all(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || c == '_'),
            "column {h}"
        );
    }
    let mut shapes = Vec::new();
    for (file, info) in FILES.iter().zip(&info) {
        let page = page_of(file);
        let summary: Value = serde_json::from_str(
            &std::fs::read_to_string(dir.join(format!("out/{page}.json"))).unwrap(),
        )
        .unwrap();
        for key in SHARED {
            assert_eq!(summary[key], info[key], "{page}: {key}");
            assert!(!info[key].is_null() || key.ends_with("_lm") || key == "lor");
        }
        assert_eq!(summary["format_version"], info["version"], "{page}");
        assert!(info["cie_flux_code"].is_array());
        shapes.push(
            info["luminous_opening"]["shape"]
                .as_str()
                .unwrap()
                .to_string(),
        );

        // The CSV row: the same figures at the CSV's decimals.
        let row = rows.iter().find(|r| r[0] == page).unwrap();
        let col = |name: &str| row[header.iter().position(|h| h == name).unwrap()].as_str();
        for (name, pointer, decimals) in FLAT {
            let want = info.pointer(pointer).unwrap();
            match want.as_f64() {
                None => assert_eq!(col(name), "", "{page}: {name}"),
                Some(w) => {
                    let got: f64 = col(name).parse().unwrap();
                    let half = 0.5 * 10f64.powi(-decimals) + 1e-9 * w.abs();
                    assert!((got - w).abs() <= half, "{page}: {name} {got} vs {w}");
                }
            }
        }
        assert_eq!(
            col("luminous_opening_shape"),
            info["luminous_opening"]["shape"]
        );
        assert_eq!(col("beam_shape_c0_c180"), info["beam_shape"]["c0_c180"]);
        assert_eq!(col("symmetry"), info["symmetry"]);
    }
    assert_eq!(
        shapes,
        [
            "box",
            "horizontal_cylinder_c0",
            "vertical_elliptic_cylinder",
            "vertical_cylinder"
        ]
    );
}
