//! examples/Makefile: convert a folder of files, build a catalog, render a scene, with
//! depfiles; a second `make` does nothing, touching the scene reruns only the render.

use std::process::Command;

use crate::util;

fn make(out: &std::path::Path, targets: &[&str]) -> std::process::Output {
    Command::new("make")
        .arg("-C")
        .arg(util::root().join("examples"))
        .arg(format!("CANDELA={}", env!("CARGO_BIN_EXE_candela")))
        .arg(format!("OUT={}", out.display()))
        .args(targets)
        .output()
        .expect("run make")
}

#[test]
fn makefile_converts_catalogs_and_renders_then_is_up_to_date() {
    let out = util::test_dir("render_makefile");
    let r = make(&out, &["all"]);
    assert!(
        r.status.success(),
        "make failed:\n{}\n{}",
        String::from_utf8_lossy(&r.stdout),
        String::from_utf8_lossy(&r.stderr)
    );
    let ies: Vec<_> = std::fs::read_dir(out.join("ies"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "ies"))
        .collect();
    assert_eq!(ies.len(), 4, "{ies:?}");
    for p in &ies {
        let dep = std::fs::read_to_string(p.with_extension("ies.d")).unwrap();
        assert!(dep.contains(".ldt"), "{dep}");
    }
    assert!(out.join("catalog/index.html").is_file());
    assert!(out.join("room.png").is_file() && out.join("room/radiosity.csv").is_file());
    let dep = std::fs::read_to_string(out.join("room.d")).unwrap();
    assert!(
        dep.contains("room.toml") && dep.contains("sample_01_isym1.ldt"),
        "{dep}"
    );
    // Nothing to do the second time.
    let r = make(&out, &["all"]);
    let said = String::from_utf8_lossy(&r.stdout).to_string();
    assert!(
        r.status.success() && !said.contains(env!("CARGO_BIN_EXE_candela")),
        "second make ran something:\n{said}"
    );
}
