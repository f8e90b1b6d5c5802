//! Issue 13.7: a catalog keeps what the reader and the consistency checks said about the
//! data. A datasheet of suspect data has a "data warnings" block, and index.html and
//! catalog.csv flag the row with the warning count.

use std::path::Path;

use crate::util::{candela_in, csv_fields, fixture, test_dir};

/// catalog.csv's header and rows (one record per line: the writer flattens line breaks).
fn csv_rows(csv: &str) -> (Vec<String>, Vec<Vec<String>>) {
    let mut lines = csv.lines().map(csv_fields);
    let header = lines.next().unwrap();
    (header, lines.collect())
}

fn build(dir: &Path) {
    for f in [
        "ldt/trailing_garbage.ldt",
        "corpus/ies/photompy__B1.5_module_UV222.ies",
        "corpus/ldt/eulumdat-luminance__sample_01_isym1.ldt",
    ] {
        let name = Path::new(f).file_name().unwrap();
        std::fs::copy(fixture(f), dir.join("in").join(name)).unwrap();
    }
    let o = candela_in(dir, &["catalog", "in", "-o", "out"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
}

#[test]
fn datasheets_of_suspect_data_show_their_warnings() {
    let dir = test_dir("findings_catalog_warnings");
    std::fs::create_dir_all(dir.join("in")).unwrap();
    build(&dir);
    let out = dir.join("out");
    let page = std::fs::read_to_string(out.join("trailing_garbage.html")).unwrap();
    assert!(
        page.contains(
            "<h2>Data warnings (1)</h2>\n<ul>\n<li>219:1: 4 value(s) after the last intensity"
        ),
        "{page}"
    );
    let uv = std::fs::read_to_string(out.join("photompy__B1.5_module_UV222.html")).unwrap();
    assert!(
        uv.contains("<li>intensities are in mW/sr, not candela"),
        "the consistency checks count too"
    );
    let clean =
        std::fs::read_to_string(out.join("eulumdat-luminance__sample_01_isym1.html")).unwrap();
    assert!(
        !clean.contains("Data warnings"),
        "a clean file has no block"
    );

    let index = std::fs::read_to_string(out.join("index.html")).unwrap();
    assert!(index.contains("<th>Warnings</th>"));
    assert!(
        index.contains("<a href=\"trailing_garbage.html#warnings\" title=\"1 data warning\">"),
        "{index}"
    );
    assert_eq!(index.matches("<td class=\"flag\"></td>").count(), 1);

    let (header, rows) = csv_rows(&std::fs::read_to_string(out.join("catalog.csv")).unwrap());
    let col = header.iter().position(|h| h == "warning_count").unwrap();
    let count = |page: &str| {
        rows.iter()
            .find(|r| r[0] == page)
            .map(|r| r[col].clone())
            .unwrap()
    };
    assert_eq!(count("trailing_garbage"), "1");
    assert_eq!(count("photompy__B1.5_module_UV222"), "1");
    assert_eq!(count("eulumdat-luminance__sample_01_isym1"), "0");

    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("trailing_garbage.json")).unwrap())
            .unwrap();
    assert_eq!(json["warnings"].as_array().map(Vec::len), Some(1));
}

/// Issue 13.5: a build into a folder that held a larger catalog removes the pages it no
/// longer lists, but only files candela wrote and nobody changed since.
#[test]
fn a_smaller_catalog_removes_the_pages_it_no_longer_lists() {
    let dir = test_dir("findings_catalog_stale");
    std::fs::create_dir_all(dir.join("in")).unwrap();
    build(&dir);
    let out = dir.join("out");
    let listed = |p: &str| out.join(p).is_file();
    assert!(listed("trailing_garbage.html") && listed("photompy__B1.5_module_UV222.json"));
    let manifest = std::fs::read_to_string(out.join(".candela-manifest")).unwrap();
    assert_eq!(manifest.lines().filter(|l| !l.starts_with('#')).count(), 8);

    // Someone's own page, and a datasheet edited by hand.
    std::fs::write(out.join("notes.html"), "<p>mine</p>\n").unwrap();
    let edited = out.join("photompy__B1.5_module_UV222.html");
    let mut page = std::fs::read_to_string(&edited).unwrap();
    page.push_str("<!-- checked by hand -->\n");
    std::fs::write(&edited, page).unwrap();

    let one = fixture("corpus/ldt/eulumdat-luminance__sample_01_isym1.ldt");
    let o = candela_in(&dir, &["catalog", one.to_str().unwrap(), "-o", "out"]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{err}");
    let mut left: Vec<String> = std::fs::read_dir(&out)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    left.sort();
    assert_eq!(
        left,
        [
            ".candela-manifest",
            "catalog.csv",
            "eulumdat-luminance__sample_01_isym1.html",
            "eulumdat-luminance__sample_01_isym1.json",
            "index.html",
            "notes.html",
            "photompy__B1.5_module_UV222.html",
        ]
    );
    assert!(
        err.contains("photompy__B1.5_module_UV222.html: warning: no longer in the catalog, but changed since candela wrote it; kept"),
        "{err}"
    );
    assert!(err.contains("3 stale removed"), "{err}");
    // The manifest now lists only this build's files: a third build removes nothing more
    // and leaves the hand-edited page alone again.
    let manifest = std::fs::read_to_string(out.join(".candela-manifest")).unwrap();
    assert!(!manifest.contains("photompy"), "{manifest}");
    let o = candela_in(&dir, &["catalog", one.to_str().unwrap(), "-o", "out"]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("0 files rewritten, 0 stale removed"), "{err}");
    assert!(edited.is_file());
}
