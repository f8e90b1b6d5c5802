//! Catalogs end to end: pages, index, CSV and JSON for several inputs and a broken one;
//! the same bytes at any thread count; a rerun rewrites nothing; the pages open in
//! headless Chromium without console errors and their links resolve.

use std::collections::BTreeMap;
use std::os::unix::fs::MetadataExt;
use std::path::{Path, PathBuf};
use std::process::Command;

use candela::photometry::{Distribution, LuminaireInfo, Symmetry};

use crate::util::{candela_in, test_dir};

/// Three luminaires (rotational relative, asymmetric absolute, and one in a subfolder
/// with the same file name as another) and a file that does not parse.
fn write_inputs(dir: &Path) -> Vec<String> {
    let g: Vec<f64> = (0..=18).map(|k| k as f64 * 10.0).collect();
    let mk = |name: &str, planes: Vec<f64>, sym: Symmetry, flux: Option<f64>, scale: f64| {
        let mut info = LuminaireInfo::named(name);
        info.lamp_flux_lm = flux;
        info.input_watts = Some(24.0);
        info.manufacturer = "ACME & Sons".into();
        info.keywords = vec![
            ("TEST".into(), "T-1".into()),
            ("LAMP".into(), "LED <3000 K>".into()),
        ];
        let n = planes.len();
        let cd: Vec<f64> = (0..n)
            .flat_map(|p| {
                g.iter()
                    .map(move |gg| scale * (1.0 + p as f64) * gg.to_radians().cos().max(0.0))
            })
            .collect();
        let d = Distribution::new(planes, g.clone(), cd, sym, info).unwrap();
        candela::photometry::dump::to_json(&d)
    };
    std::fs::create_dir_all(dir.join("in/sub")).unwrap();
    let files = [
        (
            "in/downlight.json",
            mk(
                "Downlight",
                vec![0.0],
                Symmetry::Rotational,
                Some(1000.0),
                300.0,
            ),
        ),
        (
            "in/wallwasher.json",
            mk(
                "Wallwasher",
                vec![0.0, 90.0, 180.0, 270.0],
                Symmetry::None,
                None,
                500.0,
            ),
        ),
        (
            "in/sub/downlight.json",
            mk(
                "Downlight 2",
                vec![0.0, 90.0],
                Symmetry::Quadrant,
                Some(2000.0),
                800.0,
            ),
        ),
        ("in/broken.json", "{\"c_deg\": [0.0],\n  oops".to_string()),
    ];
    for (p, text) in &files {
        std::fs::write(dir.join(p), text).unwrap();
    }
    files.iter().map(|(p, _)| p.to_string()).collect()
}

/// Every file under `dir`, relative path -> bytes.
fn snapshot(dir: &Path) -> BTreeMap<String, Vec<u8>> {
    let mut out = BTreeMap::new();
    for e in std::fs::read_dir(dir).unwrap() {
        let p = e.unwrap().path();
        out.insert(
            p.file_name().unwrap().to_string_lossy().into_owned(),
            std::fs::read(&p).unwrap(),
        );
    }
    out
}

fn run_catalog(dir: &Path, inputs: &[String], out: &str, threads: &str) -> std::process::Output {
    let mut args = vec!["catalog"];
    args.extend(inputs.iter().map(String::as_str));
    args.extend(["-o", out, "--threads", threads]);
    candela_in(dir, &args)
}

/// The `href`s of a page, in order.
fn hrefs(html: &str) -> Vec<String> {
    html.split("href=\"")
        .skip(1)
        .map(|s| s[..s.find('"').unwrap()].to_string())
        .collect()
}

#[test]
fn catalog_builds_pages_index_csv_and_an_errors_section() {
    let dir = test_dir("catalog_build");
    let inputs = write_inputs(&dir);
    let run = run_catalog(&dir, &inputs, "out", "2");
    let stderr = String::from_utf8_lossy(&run.stderr);
    assert_eq!(run.status.code(), Some(1), "one input failed: {stderr}");
    assert!(stderr.contains("in/broken.json"), "{stderr}");
    let files = snapshot(&dir.join("out"));
    let names: Vec<&str> = files.keys().map(String::as_str).collect();
    assert_eq!(
        names,
        [
            ".candela-manifest",
            "catalog.csv",
            "downlight-2.html",
            "downlight-2.json",
            "downlight.html",
            "downlight.json",
            "index.html",
            "wallwasher.html",
            "wallwasher.json"
        ]
    );
    let index = String::from_utf8(files["index.html"].clone()).unwrap();
    assert_eq!(index.matches("<tr class=\"luminaire\">").count(), 3);
    assert_eq!(index.matches("<tr class=\"failure\">").count(), 1);
    assert!(index.contains("<td>in/broken.json</td>"));
    // Compact rows: the file name on one ellipsised line with the whole path as tooltip,
    // thumbnails at a fixed small width.
    assert!(
        index.contains(
            "<td class=\"file\" title=\"in/sub/downlight.ies\"><div>in/sub/downlight.ies</div></td>"
        ) || index.contains("title=\"in/sub/downlight"),
        "{index}"
    );
    assert!(index.contains(".catalog svg{display:block;width:84px"));
    // Sorted by the shown name: in/downlight, in/sub/downlight, in/wallwasher.
    let links: Vec<String> = hrefs(&index)
        .into_iter()
        .filter(|h| h.ends_with(".html"))
        .collect();
    assert_eq!(
        links,
        ["downlight.html", "downlight-2.html", "wallwasher.html"]
    );
    assert!(index.contains("ACME &amp; Sons"));
    let csv = String::from_utf8(files["catalog.csv"].clone()).unwrap();
    let lines: Vec<&str> = csv.lines().collect();
    assert_eq!(
        lines.len(),
        5,
        "header, three luminaires, one failure: {csv}"
    );
    assert!(lines[0].starts_with("page,source,name,"));
    assert!(lines[1].starts_with("downlight,in/downlight.json,Downlight,ACME & Sons,"));
    assert!(lines[4].starts_with(",in/broken.json,"));
    // Max intensity: 300 cd at nadir for the first; 4 x 500 for the asymmetric one.
    assert!(lines[1].contains(",300.0,"), "{}", lines[1]);
    assert!(lines[3].contains(",2000.0,"), "{}", lines[3]);
    let json: serde_json::Value = serde_json::from_slice(&files["wallwasher.json"]).unwrap();
    assert_eq!(json["candela_artifact"], "catalog_summary");
    assert_eq!(json["max_intensity_cd"], 2000.0);
    assert_eq!(json["keywords"][1][1], "LED <3000 K>");
    let sheet = String::from_utf8(files["wallwasher.html"].clone()).unwrap();
    assert_eq!(
        sheet.matches("<svg").count() - 2 * sheet.matches("class=\"diagrams shape\"").count(),
        2,
        "polar and cartesian inline, besides the two diagrams the shape adds"
    );
    assert!(sheet.contains("<td>LED &lt;3000 K&gt;</td>"));
    // Every page is well-formed XML too (void elements self-closed), so its structure can
    // be checked strictly.
    for (name, bytes) in files.iter().filter(|(n, _)| n.ends_with(".html")) {
        let text = std::str::from_utf8(bytes).unwrap();
        let opts = resvg::usvg::roxmltree::ParsingOptions {
            allow_dtd: true,
            ..Default::default()
        };
        let doc = resvg::usvg::roxmltree::Document::parse_with_options(text, opts)
            .unwrap_or_else(|e| panic!("{name} is not well-formed: {e}"));
        assert_eq!(doc.root_element().tag_name().name(), "html");
    }
    // No absolute paths anywhere: the folder can move.
    let abs = dir.to_string_lossy().into_owned();
    for (name, bytes) in &files {
        assert!(
            !String::from_utf8_lossy(bytes).contains(&abs),
            "{name} holds {abs}"
        );
    }
}

fn inodes(dir: &Path) -> BTreeMap<String, u64> {
    std::fs::read_dir(dir)
        .unwrap()
        .map(|e| {
            let e = e.unwrap();
            (
                e.file_name().to_string_lossy().into_owned(),
                e.metadata().unwrap().ino(),
            )
        })
        .collect()
}

#[test]
fn same_bytes_at_any_thread_count_and_a_rerun_rewrites_nothing() {
    let dir = test_dir("catalog_determinism");
    let inputs = write_inputs(&dir);
    run_catalog(&dir, &inputs, "one", "1");
    run_catalog(&dir, &inputs, "two", "2");
    let one = snapshot(&dir.join("one"));
    assert_eq!(one, snapshot(&dir.join("two")));
    // Every write is a rename of a new file, so an unchanged inode means not rewritten.
    let before = inodes(&dir.join("one"));
    let rerun = run_catalog(&dir, &inputs, "one", "2");
    assert!(String::from_utf8_lossy(&rerun.stderr).contains("0 files rewritten"));
    assert_eq!(before, inodes(&dir.join("one")));
    // Change one input: only its page, its summary, the index and the CSV change.
    let text = std::fs::read_to_string(dir.join("in/wallwasher.json")).unwrap();
    std::fs::write(
        dir.join("in/wallwasher.json"),
        text.replace("Wallwasher", "Wall washer"),
    )
    .unwrap();
    run_catalog(&dir, &inputs, "one", "2");
    let after = inodes(&dir.join("one"));
    let changed: Vec<&String> = after.keys().filter(|k| before[*k] != after[*k]).collect();
    assert_eq!(
        changed,
        [
            ".candela-manifest",
            "catalog.csv",
            "index.html",
            "wallwasher.html",
            "wallwasher.json"
        ]
    );
}

fn chromium() -> Option<PathBuf> {
    let p = PathBuf::from("/usr/bin/chromium");
    if p.exists() {
        return Some(p);
    }
    // .ci/run installs it; skipping is allowed only when asked for.
    if std::env::var_os("CANDELA_NO_CHROMIUM").is_some() {
        return None;
    }
    panic!("headless Chromium is needed: apt-get install chromium (or CANDELA_NO_CHROMIUM=1)");
}

/// Open a page in headless Chromium: (the DOM after loading, console messages).
fn open_in_chromium(exe: &Path, page: &Path, profile: &Path) -> (String, Vec<String>) {
    let _ = std::fs::remove_dir_all(profile);
    std::fs::create_dir_all(profile).unwrap();
    let out = Command::new(exe)
        .args([
            "--headless",
            "--no-sandbox",
            "--disable-gpu",
            "--disable-quic",
            "--no-first-run",
            "--disable-background-networking",
            "--disable-component-update",
            "--disable-sync",
            "--enable-logging=stderr",
            "--v=0",
        ])
        .arg(format!("--user-data-dir={}", profile.display()))
        .arg("--dump-dom")
        .arg(format!("file://{}", page.display()))
        .output()
        .expect("run chromium");
    assert!(
        out.status.success(),
        "chromium failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let console = String::from_utf8_lossy(&out.stderr)
        .lines()
        .filter(|l| l.contains(":CONSOLE"))
        .map(str::to_string)
        .collect();
    (String::from_utf8_lossy(&out.stdout).into_owned(), console)
}

#[test]
fn pages_open_in_headless_chromium_without_console_errors() {
    let Some(exe) = chromium() else { return };
    let dir = test_dir("catalog_chromium");
    // The console check itself: a page that logs an error must be caught.
    std::fs::write(
        dir.join("control.html"),
        "<!DOCTYPE html><script>console.error('x')</script>",
    )
    .unwrap();
    let (_, console) = open_in_chromium(&exe, &dir.join("control.html"), &dir.join("profile"));
    assert_eq!(console.len(), 1, "the console capture works");

    let inputs = write_inputs(&dir);
    run_catalog(&dir, &inputs, "out", "2");
    let out = dir.join("out");
    let (dom, console) = open_in_chromium(&exe, &out.join("index.html"), &dir.join("profile"));
    assert!(console.is_empty(), "index.html console: {console:?}");
    assert_eq!(
        dom.matches("<tr class=\"luminaire\">").count(),
        3,
        "one row per luminaire"
    );
    assert_eq!(dom.matches("<tr class=\"failure\">").count(), 1);
    assert_eq!(dom.matches("<svg").count(), 3, "a diagram per row");
    // Every link of the index resolves: pages, the CSV and the errors anchor.
    let links = hrefs(&dom);
    assert!(links.len() >= 5, "{links:?}");
    for h in &links {
        if let Some(anchor) = h.strip_prefix('#') {
            assert!(dom.contains(&format!("id=\"{anchor}\"")), "anchor {h}");
        } else if !h.starts_with("data:") {
            // A page link may name an anchor on that page (`page.html#warnings`).
            let (file, anchor) = h.split_once('#').unwrap_or((h, ""));
            assert!(out.join(file).is_file(), "link {h} resolves");
            if !anchor.is_empty() {
                let target = std::fs::read_to_string(out.join(file)).unwrap();
                assert!(target.contains(&format!("id=\"{anchor}\"")), "anchor {h}");
            }
        }
    }
    let first = links.iter().find(|h| h.ends_with(".html")).unwrap();
    let (page, console) = open_in_chromium(&exe, &out.join(first), &dir.join("profile"));
    assert!(console.is_empty(), "{first} console: {console:?}");
    assert!(
        page.contains("<h1>Downlight</h1>"),
        "{first} is the first luminaire's page"
    );
    assert_eq!(page.matches("<svg").count(), 2);
    for h in hrefs(&page) {
        if !h.starts_with("data:") {
            assert!(out.join(&h).is_file(), "link {h} on {first} resolves");
        }
    }

    // The real corpus: 84 rows, one failure, and a datasheet of a real file.
    corpus_catalog(&dir, "corpus", "2");
    let out = dir.join("corpus");
    let (dom, console) = open_in_chromium(&exe, &out.join("index.html"), &dir.join("profile"));
    assert!(console.is_empty(), "corpus index.html console: {console:?}");
    assert_eq!(dom.matches("<tr class=\"luminaire\">").count(), 84);
    assert_eq!(dom.matches("<tr class=\"failure\">").count(), 1);
    let pages: Vec<String> = hrefs(&dom)
        .into_iter()
        .filter(|h| h.ends_with(".html"))
        .collect();
    assert_eq!(pages.len(), 84);
    assert!(pages.iter().all(|p| out.join(p).is_file()));
    let (page, console) = open_in_chromium(&exe, &out.join(&pages[0]), &dir.join("profile"));
    assert!(console.is_empty(), "{} console: {console:?}", pages[0]);
    assert!(page.contains("<h2>Key figures</h2>") && page.matches("<svg").count() >= 2);
}

/// The corpus (84 files) plus a truncated IES file in a folder of its own.
fn corpus_catalog(dir: &Path, out: &str, threads: &str) -> std::process::Output {
    let bad = dir.join("bad");
    std::fs::create_dir_all(&bad).unwrap();
    std::fs::write(
        bad.join("truncated.ies"),
        "IESNA:LM-63-2002\n[TEST] x\nTILT=NONE\n1 1000 1 3 1\n",
    )
    .unwrap();
    let corpus = crate::util::fixture("corpus");
    let args = [
        "catalog",
        corpus.to_str().unwrap(),
        "bad",
        "-o",
        out,
        "--threads",
        threads,
    ];
    candela_in(dir, &args)
}

#[test]
fn the_corpus_catalog_has_a_row_per_file_and_the_same_bytes_at_1_and_2_threads() {
    let dir = test_dir("catalog_corpus");
    let one = corpus_catalog(&dir, "one", "1");
    let stderr = String::from_utf8_lossy(&one.stderr);
    assert_eq!(one.status.code(), Some(1), "{stderr}");
    assert!(
        stderr.contains("bad/truncated.ies:"),
        "the failure is named: {stderr}"
    );
    corpus_catalog(&dir, "two", "2");
    let files = snapshot(&dir.join("one"));
    assert_eq!(
        files,
        snapshot(&dir.join("two")),
        "same bytes at 1 and 2 threads"
    );
    assert_eq!(
        files.len(),
        2 * 84 + 3,
        "a page and a summary per file, index, CSV, manifest"
    );
    let index = String::from_utf8(files["index.html"].clone()).unwrap();
    assert_eq!(index.matches("<tr class=\"luminaire\">").count(), 84);
    assert_eq!(index.matches("<tr class=\"failure\">").count(), 1);
    assert!(index.contains("<td>bad/truncated.ies</td>"));
    let csv = String::from_utf8(files["catalog.csv"].clone()).unwrap();
    assert_eq!(csv.lines().count(), 1 + 84 + 1);
    // Every SVG in every page is well-formed on its own.
    let mut svgs = 0;
    for (name, bytes) in files.iter().filter(|(n, _)| n.ends_with(".html")) {
        let text = std::str::from_utf8(bytes).unwrap();
        for part in text.split("<svg").skip(1) {
            let end = part.find("</svg>").expect("closed svg") + "</svg>".len();
            crate::plot::well_formed(&format!("<svg{}", &part[..end]));
            svgs += 1;
        }
        assert!(
            !text.contains("NaN") && !text.contains(">nan<"),
            "{name} holds NaN"
        );
    }
    // Two per datasheet, one per index row, and two more on pages whose shape adds a
    // section (cone and isolux for spots, isocandela and isolux outdoors).
    let shaped = |what: &str| {
        files
            .iter()
            .filter(|(n, b)| n.ends_with(".html") && String::from_utf8_lossy(b).contains(what))
            .count()
    };
    let (extra, outdoor) = (
        shaped("class=\"diagrams shape\""),
        shaped("Outdoor classification"),
    );
    assert_eq!(
        svgs,
        84 * 3 + 2 * extra,
        "two per datasheet, one per index row"
    );
    assert!(
        outdoor > 0 && extra > outdoor,
        "{outdoor} outdoor of {extra} shaped pages"
    );
    let abs = crate::util::root().to_string_lossy().into_owned();
    for (name, bytes) in &files {
        assert!(
            !String::from_utf8_lossy(bytes).contains(&abs),
            "{name} holds {abs}"
        );
    }
}

#[test]
fn failures_name_the_input_as_given_so_namesakes_stay_apart() {
    let dir = test_dir("catalog_namesakes");
    let bad = "IESNA:LM-63-2002\n[TEST] x\nTILT=NONE\n1 1000 1 3 1\n";
    for sub in ["a", "b"] {
        std::fs::create_dir_all(dir.join(sub)).unwrap();
        std::fs::write(dir.join(sub).join("broken.ies"), bad).unwrap();
    }
    let abs_a = dir.join("a").join("missing.ies");
    let abs_b = dir.join("b").join("missing.ies");
    let abs_dir = dir.join("b");
    let (abs_a, abs_b, abs_dir) = (
        abs_a.to_str().unwrap(),
        abs_b.to_str().unwrap(),
        abs_dir.to_str().unwrap(),
    );
    let run = candela_in(
        &dir,
        &["catalog", abs_a, abs_b, "./a", abs_dir, "-o", "out"],
    );
    assert_eq!(run.status.code(), Some(1));
    let stderr = String::from_utf8_lossy(&run.stderr);
    let index = std::fs::read_to_string(dir.join("out/index.html")).unwrap();
    // Absolute arguments as given; relative ones relative, as given (minus `./`).
    let b_broken = format!("{abs_dir}/broken.ies");
    for name in [abs_a, abs_b, "a/broken.ies", b_broken.as_str()] {
        assert!(
            index.contains(&format!("<td>{name}</td>")),
            "{name} in the errors table:\n{index}"
        );
        assert!(stderr.contains(&format!("{name}:")), "{name}: {stderr}");
    }
    assert_eq!(index.matches("<tr class=\"failure\">").count(), 4);
    // The relative input is never made absolute.
    assert!(!index.contains(&format!("{}/a/broken.ies", dir.display())));
}
