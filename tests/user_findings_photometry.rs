//! Issue 13.6, 8: radiometric files are shown in their own units, and an LDT whose Ng
//! does not match its data is refused instead of read with shifted values.

use crate::util::{candela_in, fixture, test_dir};

const UV: &str = "corpus/ies/photompy__B1_module_UV222.ies";

fn out(o: &std::process::Output) -> (String, String) {
    (
        String::from_utf8_lossy(&o.stdout).into_owned(),
        String::from_utf8_lossy(&o.stderr).into_owned(),
    )
}

#[test]
fn info_shows_a_radiometric_file_in_mw_and_says_so_in_json() {
    let dir = test_dir("findings_radiometric_info");
    let src = fixture(UV);
    let (text, err) = out(&candela_in(&dir, &["info", src.to_str().unwrap()]));
    assert!(text.contains(" mW (exact integral"), "{text}{err}");
    assert!(text.contains(" mW/sr at C"), "{text}");
    assert!(!text.contains(" lm") && !text.contains(" cd "), "{text}");
    let (json, _) = out(&candela_in(
        &dir,
        &["info", "--json", src.to_str().unwrap()],
    ));
    let v: serde_json::Value = serde_json::from_str(&json).unwrap();
    assert_eq!(v["units"]["intensity"], "mW/sr");
    assert_eq!(v["units"]["flux"], "mW");
    assert_eq!(v["units"]["flux_per_input_power"], "W/W");
    // A photometric file says cd and lm.
    let ldt = fixture("corpus/ldt/eulumdat-luminance__sample_01_isym1.ldt");
    let (json, _) = out(&candela_in(
        &dir,
        &["info", "--json", ldt.to_str().unwrap()],
    ));
    let v: serde_json::Value = serde_json::from_str(&json).unwrap();
    assert_eq!(v["units"]["intensity"], "cd");
}

#[test]
fn plots_and_catalog_pages_of_a_radiometric_file_use_its_units() {
    let dir = test_dir("findings_radiometric_pages");
    let src = fixture(UV);
    let o = candela_in(&dir, &["plot", src.to_str().unwrap(), "-o", "p.svg"]);
    assert!(o.status.success(), "{}", out(&o).1);
    let svg = std::fs::read_to_string(dir.join("p.svg")).unwrap();
    assert!(svg.contains(">mW/sr</text>"), "axis unit");
    assert!(
        !svg.contains(" lm,") && !svg.contains(" cd<"),
        "photometric units left"
    );
    let o = candela_in(&dir, &["catalog", src.to_str().unwrap(), "-o", "cat"]);
    assert!(o.status.success(), "{}", out(&o).1);
    let page = std::fs::read_to_string(dir.join("cat/photompy__B1_module_UV222.html")).unwrap();
    assert!(
        !page.contains("lm/W") && !page.contains("Efficacy"),
        "efficacy on a UV page"
    );
    assert!(page.contains("Radiant efficiency") && page.contains(" W/W"));
    assert!(page.contains(" mW<") && page.contains(" mW/sr<"));
    let csv = std::fs::read_to_string(dir.join("cat/catalog.csv")).unwrap();
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let row: Vec<&str> = lines.next().unwrap().split(',').collect();
    let col = |name: &str| row[header.iter().position(|h| *h == name).unwrap()];
    assert_eq!((col("units_intensity"), col("units_flux")), ("mW/sr", "mW"));
    assert_eq!(col("efficacy_lm_per_w"), "");
    // 12.6 W in (record B), the integrated flux in mW out.
    let flux_mw: f64 = col("flux_lm").parse().unwrap();
    let ratio: f64 = col("radiant_efficiency_w_per_w").parse().unwrap();
    assert!(
        (ratio - flux_mw * 1e-3 / 12.6).abs() < 1e-5,
        "{ratio} {flux_mw}"
    );
}

#[test]
fn an_ldt_whose_ng_disagrees_with_its_data_is_an_error_at_line_6() {
    let dir = test_dir("findings_ldt_ng_mismatch");
    let src = std::fs::read_to_string(fixture(
        "corpus/ldt/eulumdat-rs__road_luminaire_variant.ldt",
    ))
    .unwrap();
    let edited: Vec<String> = src
        .lines()
        .enumerate()
        .map(|(i, l)| {
            if i == 5 {
                "20".to_string()
            } else {
                l.to_string()
            }
        })
        .collect();
    std::fs::write(dir.join("ng20.ldt"), edited.join("\r\n") + "\r\n").unwrap();
    for cmd in ["validate", "info"] {
        let o = candela_in(&dir, &[cmd, "ng20.ldt"]);
        // validate reports on stdout, info on stderr.
        let (text, err) = out(&o);
        let err = text + &err;
        assert_eq!(o.status.code(), Some(1), "{cmd}: {err}");
        assert!(
            err.contains(
                "ng20.ldt:6:1: error: Ng = 20 does not match the data (140 values left over"
            ),
            "{cmd}: {err}"
        );
        assert!(err.contains("fit Ng = 25"), "{err}");
    }
    // The unedited file still reads.
    std::fs::write(dir.join("ok.ldt"), &src).unwrap();
    let o = candela_in(&dir, &["validate", "ok.ldt"]);
    assert!(o.status.success(), "{}", out(&o).1);
}

/// Issue 13.10: a lobe may cross the zenith as it crosses nadir, and a figure that is not
/// one lobe's width is named instead of printed.
#[test]
fn beam_and_field_angles_cross_the_zenith_and_name_batwings() {
    let dir = test_dir("findings_beam_zenith");
    let info = |rel: &str| -> serde_json::Value {
        let f = fixture(rel);
        let o = candela_in(&dir, &["info", "--json", "--quiet", f.to_str().unwrap()]);
        serde_json::from_slice(&o.stdout).unwrap()
    };
    // Peak at C0 gamma 132: the field lobe runs through the zenith, within a half circle.
    let up = info("corpus/ldt/qlumedit__floor_uplight.ldt");
    let field = up["field_angle_deg"]["c0_c180"].as_f64();
    assert!(field.is_some_and(|f| f > 90.0 && f < 180.0), "{up}");
    assert_eq!(up["field_shape"]["c0_c180"], "single");
    assert!(up["beam_angle_deg"]["c90_c270"].as_f64().is_some(), "{up}");
    // The roadway batwing: no 270-degree "field angle" next to a 30-degree beam.
    let bat = info("corpus/ies/cu-calc__1_RAB_roadway_quadrant.IES");
    for pair in ["c0_c180", "c90_c270"] {
        assert_eq!(bat["beam_shape"][pair], "batwing", "{bat}");
        assert_eq!(bat["field_shape"][pair], "over_180", "{bat}");
        assert!(bat["beam_angle_deg"][pair].is_null() && bat["field_angle_deg"][pair].is_null());
    }
    let f = fixture("corpus/ies/cu-calc__1_RAB_roadway_quadrant.IES");
    let text = String::from_utf8_lossy(
        &candela_in(&dir, &["info", "--quiet", f.to_str().unwrap()]).stdout,
    )
    .into_owned();
    assert!(text.contains("C0-C180 batwing"), "{text}");
}
