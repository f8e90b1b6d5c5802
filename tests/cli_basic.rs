//! `candela info`, `validate`, `convert` end to end: exit codes, messages, atomic outputs.

use std::path::Path;

use crate::util::{candela, candela_in, test_dir};
use candela::photometry::{Distribution, LuminaireInfo, Symmetry, dump};

/// A small asymmetric distribution as a JSON dump.
fn sample_dump() -> String {
    let c: Vec<f64> = (0..24).map(|k| k as f64 * 15.0).collect();
    let g: Vec<f64> = (0..=18).map(|k| k as f64 * 5.0).collect();
    let v = c
        .iter()
        .flat_map(|&cc| {
            g.iter().map(move |&gg| {
                let (cr, gr) = (f64::to_radians(cc), f64::to_radians(gg));
                500.0 * gr.cos() * (1.0 + 0.5 * cr.cos() + 0.25 * cr.sin())
            })
        })
        .collect();
    let mut info = LuminaireInfo::named("sample");
    info.lamp_flux_lm = Some(2000.0);
    let d = Distribution::new(c, g, v, Symmetry::None, info).unwrap();
    dump::to_json(&d)
}

fn stderr(o: &std::process::Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

fn stdout(o: &std::process::Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

#[test]
fn info_json_one_object_and_an_array_for_several() {
    let dir = test_dir("cli_info_json");
    std::fs::write(dir.join("a.json"), sample_dump()).unwrap();
    let o = candela_in(&dir, &["info", "a.json", "--json"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    for key in [
        "flux_lm",
        "lamp_flux_lm",
        "max_intensity_cd",
        "beam_angle_deg",
        "field_angle_deg",
        "symmetry",
        "format",
        "version",
    ] {
        assert!(v.get(key).is_some(), "missing {key}");
    }
    assert!(v["beam_angle_deg"].get("c0_c180").is_some());
    assert!(v["field_angle_deg"].get("c90_c270").is_some());
    // 500 cd cosine (with C terms that integrate to 0): 500 pi lm less the 5 degree chord error
    let flux = v["flux_lm"].as_f64().unwrap();
    assert!((flux - 500.0 * std::f64::consts::PI).abs() / (500.0 * std::f64::consts::PI) < 1e-3);
    let o = candela_in(&dir, &["info", "a.json", "a.json", "--json"]);
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v.as_array().map(|a| a.len()), Some(2));
    // human output says what beam and field mean
    let o = candela_in(&dir, &["info", "a.json"]);
    assert!(stdout(&o).contains("50 %"), "{}", stdout(&o));
}

#[test]
fn json_convert_round_trip_is_exact_and_stdin_works() {
    let dir = test_dir("cli_json_round_trip");
    let text = sample_dump();
    std::fs::write(dir.join("a.json"), &text).unwrap();
    let o = candela_in(&dir, &["convert", "a.json", "-o", "b.json"]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(std::fs::read_to_string(dir.join("b.json")).unwrap(), text);
    // stdin -> stdout
    let mut child = std::process::Command::new(env!("CARGO_BIN_EXE_candela"))
        .args(["convert", "-", "-o", "-", "--to", "json"])
        .current_dir(&dir)
        .stdin(std::process::Stdio::piped())
        .stdout(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    use std::io::Write;
    child
        .stdin
        .take()
        .unwrap()
        .write_all(text.as_bytes())
        .unwrap();
    let out = child.wait_with_output().unwrap();
    assert!(out.status.success());
    assert_eq!(String::from_utf8(out.stdout).unwrap(), text);
}

#[test]
fn depfile_lists_the_input() {
    let dir = test_dir("cli_depfile");
    std::fs::write(dir.join("a.json"), sample_dump()).unwrap();
    let o = candela_in(
        &dir,
        &["convert", "a.json", "-o", "b.json", "--depfile", "b.d"],
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let d = std::fs::read_to_string(dir.join("b.d")).unwrap();
    assert!(d.starts_with("b.json: \\\n  a.json\n"), "{d}");
}

/// The dump with its first intensity made negative.
fn negative(good: &str) -> String {
    let at = good.find("\"intensity_cd\": [").unwrap();
    let first = at + good[at..].find(|c: char| c.is_ascii_digit()).unwrap();
    format!("{}-{}", &good[..first], &good[first..])
}

fn assert_one_error(o: &std::process::Output, prefix: &str) {
    assert_eq!(o.status.code(), Some(1), "{}", stderr(o));
    let err = stderr(o);
    let lines: Vec<&str> = err.lines().collect();
    assert_eq!(lines.len(), 1, "{err}");
    assert!(lines[0].starts_with(prefix), "{err}");
    assert!(!err.contains("panicked"), "{err}");
}

#[test]
fn bad_input_gives_one_located_error_and_no_output() {
    let dir = test_dir("cli_bad_input");
    let good = sample_dump();
    let cases: Vec<(&str, String)> = vec![
        ("truncated.json", good[..good.len() / 2].to_string()),
        (
            "garbage.json",
            "{\"candela_artifact\": \"photometry\", \"version\": 1, \"distribution\": 7}".into(),
        ),
        (
            "wrong-artifact.json",
            good.replacen("\"photometry\"", "\"mesh\"", 1),
        ),
        ("empty.json", String::new()),
        ("negative.json", negative(&good)),
    ];
    for (name, text) in &cases {
        std::fs::write(dir.join(name), text).unwrap();
        let out = format!("{name}.ies");
        let o = candela_in(&dir, &["convert", name, "-o", &out]);
        assert_one_error(&o, &format!("{name}:"));
        assert!(stderr(&o).contains(": error: "), "{}", stderr(&o));
        assert!(!dir.join(&out).exists(), "{name}: output left behind");
        let o = candela_in(&dir, &["info", name]);
        assert_eq!(o.status.code(), Some(1), "{name}");
    }
    // serde's place: `file:line:column: error:`
    let o = candela_in(&dir, &["info", "truncated.json"]);
    let err = stderr(&o);
    let parts: Vec<&str> = err.splitn(4, ':').collect();
    assert!(
        parts[1].parse::<u32>().is_ok() && parts[2].parse::<u32>().is_ok(),
        "{err}"
    );
    // binary garbage, sniffed (no extension) -> read as LDT -> error, no panic
    std::fs::write(dir.join("noise"), [0u8, 159, 146, 150, 255, 0, 1, 2]).unwrap();
    let o = candela_in(&dir, &["info", "noise"]);
    assert_eq!(o.status.code(), Some(1));
    assert!(!stderr(&o).contains("panicked"));
    // missing file
    let o = candela_in(&dir, &["info", "nope.ies"]);
    assert_one_error(&o, "nope.ies: error:");
}

#[test]
fn wrong_command_lines_exit_2() {
    let dir = test_dir("cli_usage");
    std::fs::write(dir.join("a.json"), sample_dump()).unwrap();
    for args in [
        vec!["info"],
        vec!["convert", "a.json"],
        vec!["convert", "a.json", "-o", "out.xyz"],
        vec!["convert", "a.json", "-o", "a.ies", "--ies-version", "1995"],
        vec!["convert", "a.json", "-o", "-"],
        vec!["validate", "--frobnicate", "a.json"],
    ] {
        let o = candela_in(&dir, &args);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {}", stderr(&o));
    }
    assert!(!Path::new(&dir.join("out.xyz")).exists());
}

#[test]
fn validate_reports_and_strict_fails_on_warnings() {
    let dir = test_dir("cli_validate");
    std::fs::write(dir.join("a.json"), sample_dump()).unwrap();
    let o = candela_in(&dir, &["validate", "a.json"]);
    assert!(o.status.success(), "{}", stdout(&o));
    assert!(stdout(&o).contains("a.json: ok"), "{}", stdout(&o));
    // a lamp flux below the luminaire flux is a warning
    let t = sample_dump().replacen("\"lamp_flux_lm\": 2000.0", "\"lamp_flux_lm\": 100.0", 1);
    std::fs::write(dir.join("b.json"), t).unwrap();
    let o = candela_in(&dir, &["validate", "b.json"]);
    assert!(o.status.success());
    assert!(stdout(&o).contains("b.json: warning:"), "{}", stdout(&o));
    let o = candela_in(&dir, &["validate", "--strict", "b.json", "--json"]);
    assert_eq!(o.status.code(), Some(1));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["ok"], serde_json::Value::Bool(false));
    let _ = candela(&["--version"]);
}

#[test]
fn tilt_file_is_read_next_to_the_ies_file_and_a_missing_one_is_an_error() {
    let dir = test_dir("cli_tilt");
    std::fs::create_dir_all(dir.join("sub")).unwrap();
    let ies = "IESNA:LM-63-2002\r\n[TEST] t\r\n[TESTLAB] l\r\n[ISSUEDATE] d\r\n[MANUFAC] m\r\n\
               TILT=lamp.tlt\r\n1 1000 1 3 1 1 2 0 0 0\r\n1 1 10\r\n0 45 90\r\n0\r\n100 50 0\r\n";
    std::fs::write(dir.join("sub/a.ies"), ies).unwrap();
    let o = candela_in(&dir, &["convert", "sub/a.ies", "-o", "a.json"]);
    assert_eq!(o.status.code(), Some(1));
    assert_eq!(
        stderr(&o),
        "sub/a.ies:6:6: error: TILT file 'lamp.tlt' not found\n"
    );
    // the fixture, copied without its TILT file: the place of the name on line 7
    std::fs::copy(
        crate::util::fixture("ies/tilt-file.ies"),
        dir.join("tilt-file.ies"),
    )
    .unwrap();
    let o = candela_in(&dir, &["info", "tilt-file.ies"]);
    assert_eq!(o.status.code(), Some(1));
    assert_eq!(
        stderr(&o),
        "tilt-file.ies:7:6: error: TILT file 'tilt-file.tlt' not found\n"
    );
    assert!(!dir.join("a.json").exists());
    std::fs::write(
        dir.join("sub/lamp.tlt"),
        "1\r\n3\r\n0 45 90\r\n1 0.9 0.8\r\n",
    )
    .unwrap();
    let o = candela_in(&dir, &["info", "--json", "sub/a.ies"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["tilt"]["pairs"], 3);
    assert_eq!(v["tilt"]["file"], "lamp.tlt");
    let o = candela_in(
        &dir,
        &["convert", "sub/a.ies", "-o", "a.json", "--depfile", "a.d"],
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let dep = std::fs::read_to_string(dir.join("a.d")).unwrap();
    assert!(
        dep.contains("sub/a.ies") && dep.contains("sub/lamp.tlt"),
        "{dep}"
    );
    // the JSON dump keeps the tilt data, and IES output writes it inline
    let o = candela_in(&dir, &["convert", "a.json", "-o", "b.ies"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = std::fs::read_to_string(dir.join("b.ies")).unwrap();
    assert!(text.contains("TILT=INCLUDE"), "{text}");
}

/// Every file under `fixtures/<dir>/invalid`.
fn invalid_fixtures(dir: &str) -> Vec<std::path::PathBuf> {
    let d = crate::util::fixture(&format!("{dir}/invalid"));
    let mut v: Vec<_> = std::fs::read_dir(&d)
        .unwrap_or_else(|e| panic!("{}: {e}", d.display()))
        .map(|e| e.unwrap().path())
        .filter(|p| p.is_file() && !p.extension().is_some_and(|e| e == "md" || e == "py"))
        .collect();
    v.sort();
    v
}

fn check_invalid(dir: &str) {
    let out_dir = test_dir(&format!("cli_invalid_{dir}"));
    let files = invalid_fixtures(dir);
    assert!(!files.is_empty());
    let mut bad = Vec::new();
    for f in files {
        let rel = f
            .strip_prefix(crate::util::root())
            .unwrap()
            .to_str()
            .unwrap()
            .to_string();
        let out = out_dir.join("out.json");
        for args in [
            vec!["convert", rel.as_str(), "-o", out.to_str().unwrap()],
            vec!["info", rel.as_str()],
        ] {
            let o = candela(&args);
            let err = stderr(&o);
            let lines: Vec<&str> = err.lines().collect();
            let located = lines.len() == 1
                && lines[0]
                    .strip_prefix(&format!("{rel}:"))
                    .and_then(|rest| {
                        let mut it = rest.splitn(3, ':');
                        let line = it.next()?.parse::<u32>().ok()?;
                        let col = it.next()?.parse::<u32>().ok()?;
                        Some(line > 0 && col > 0 && it.next()?.starts_with(" error: "))
                    })
                    .unwrap_or(false);
            if o.status.code() != Some(1) || !located || out.exists() || err.contains("panicked") {
                bad.push(format!("{args:?}: exit {:?}: {err}", o.status.code()));
            }
            let _ = std::fs::remove_file(&out);
        }
    }
    assert!(bad.is_empty(), "{}", bad.join("\n"));
}

#[test]
fn invalid_ldt_fixtures_give_one_located_error_and_no_output() {
    check_invalid("ldt");
}

#[test]
fn quirky_but_valid_ldt_fixtures_are_read() {
    let d = crate::util::fixture("ldt");
    let mut files: Vec<_> = std::fs::read_dir(&d)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "ldt"))
        .collect();
    files.sort();
    assert!(!files.is_empty());
    for f in files {
        let o = candela(&["info", "--json", "--quiet", f.to_str().unwrap()]);
        assert!(o.status.success(), "{}: {}", f.display(), stderr(&o));
        let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
        assert!(v["flux_lm"].as_f64().unwrap() >= 0.0, "{}", f.display());
    }
}

#[test]
fn invalid_ies_fixtures_give_one_located_error_and_no_output() {
    check_invalid("ies");
}

#[test]
fn quirky_but_valid_ies_fixtures_are_read() {
    let d = crate::util::fixture("ies");
    let mut files: Vec<_> = std::fs::read_dir(&d)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e.eq_ignore_ascii_case("ies")))
        .collect();
    files.sort();
    assert!(!files.is_empty());
    for f in files {
        let o = candela(&["info", "--json", "--quiet", f.to_str().unwrap()]);
        assert!(o.status.success(), "{}: {}", f.display(), stderr(&o));
        let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
        assert!(v["flux_lm"].as_f64().unwrap() >= 0.0, "{}", f.display());
    }
}

#[test]
fn asymmetric_file_keeps_its_c0_direction_through_every_conversion() {
    // sample_dump(): I = 500 cos g (1 + 0.5 cos C + 0.25 sin C): C0 750, C90 625, C180 250,
    // C270 375 cd at nadir-ish angles, all different.
    let dir = test_dir("cli_orientation");
    std::fs::write(dir.join("a.json"), sample_dump()).unwrap();
    let chain = [
        ("a.json", "b.ies"),
        ("b.ies", "c.ldt"),
        ("c.ldt", "d.ies"),
        ("d.ies", "e.json"),
        ("e.json", "f.ldt"),
        ("f.ldt", "g.ies"),
        ("g.ies", "h.ldt"),
        ("h.ldt", "i.json"),
    ];
    for (from, to) in chain {
        let o = candela_in(&dir, &["convert", "--quiet", from, "-o", to]);
        assert!(o.status.success(), "{from} -> {to}: {}", stderr(&o));
    }
    let read = |n: &str| dump::from_json(&std::fs::read_to_string(dir.join(n)).unwrap()).unwrap();
    let (a, e, i) = (read("a.json"), read("e.json"), read("i.json"));
    use candela::photometry::IntensityModel;
    for d in [&e, &i] {
        for (c, want) in [(0.0, 750.0), (90.0, 625.0), (180.0, 250.0), (270.0, 375.0)] {
            let got = d.intensity_cd(c, 0.0);
            assert!((got - want).abs() < 1e-9, "C{c}: {got} vs {want}");
        }
        for c in (0..360).step_by(5) {
            for g in (0..=90).step_by(5) {
                let (x, y) = (
                    a.intensity_cd(c as f64, g as f64),
                    d.intensity_cd(c as f64, g as f64),
                );
                assert!((x - y).abs() < 1e-9 * x.max(1.0), "C{c} g{g}: {x} vs {y}");
            }
        }
    }
}
