//! Shared helpers for the integration tests.
#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// The repository root.
pub fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// A fixture path relative to `fixtures/`.
pub fn fixture(rel: &str) -> PathBuf {
    root().join("fixtures").join(rel)
}

/// Run the `candela` binary with arguments, in `dir`.
pub fn candela_in(dir: &Path, args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_candela"))
        .args(args)
        .current_dir(dir)
        .output()
        .expect("run candela")
}

/// Run the `candela` binary with arguments, in the repository root.
pub fn candela(args: &[&str]) -> Output {
    candela_in(&root(), args)
}

/// A fresh empty folder under target/ for one test.
pub fn test_dir(name: &str) -> PathBuf {
    let d = root().join("target").join("test-dirs").join(name);
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// The file names in a fixture folder, sorted: for tests that check every fixture is listed.
pub fn fixture_names(rel: &str) -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(fixture(rel))
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    names
}

/// A scene's luminaires, loaded and placed as the pipeline does it.
pub fn scene_luminaires(scene: &candela::scene::Scene) -> Vec<candela::radiosity::Luminaire> {
    let (mut files, mut warnings) = (Vec::new(), Vec::new());
    candela::pipeline::stages::load_luminaires(scene, &mut files, &mut warnings)
        .unwrap()
        .into_iter()
        .map(|(_, _, l)| l)
        .collect()
}

/// One RFC 4180 record (quoted fields may hold commas and doubled quotes).
pub fn csv_fields(line: &str) -> Vec<String> {
    let (mut out, mut cur, mut quoted) = (Vec::new(), String::new(), false);
    let mut chars = line.chars().peekable();
    while let Some(c) = chars.next() {
        match (c, quoted) {
            ('"', true) if chars.peek() == Some(&'"') => {
                cur.push('"');
                chars.next();
            }
            ('"', _) => quoted = !quoted,
            (',', false) => out.push(std::mem::take(&mut cur)),
            _ => cur.push(c),
        }
    }
    out.push(cur);
    out
}
