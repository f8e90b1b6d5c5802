//! One schema per dump file (issue 12): direct.csv, radiosity.csv and convergence.csv carry
//! a version line, read back bit for bit (NaN included), and a file of another version, or
//! of an older candela without the line, is refused at file:1.

use std::path::Path;

use candela::mesh::{Mesh, Patch};
use candela::radiosity::LogEntry;
use candela::radiosity::dump::{self, CONVERGENCE, DIRECT, RADIOSITY};
use glam::DVec3;

use crate::util::{candela_in, fixture, test_dir};

/// Two unit squares: a grey one and a black one.
fn two_patches() -> Mesh {
    let mut m = Mesh {
        vertices: Vec::new(),
        patches: Vec::new(),
        objects: vec!["floor".into()],
    };
    for (x, rho) in [(0.0, 0.5), (1.0, 0.0)] {
        let base = m.vertices.len() as u32;
        for (dx, dy) in [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)] {
            m.vertices.push(DVec3::new(x + dx, dy, 0.0));
        }
        m.patches.push(Patch {
            corners: vec![base, base + 1, base + 2, base + 3],
            normal: DVec3::Z,
            area_m2: 1.0,
            centroid: DVec3::new(x + 0.5, 0.5, 0.0),
            reflectance: [rho; 3],
            object: 0,
        });
    }
    m
}

/// A NaN is written as `NaN` (never as 0) and reads back as NaN; every other value reads
/// back to the same bits.
#[test]
fn nan_round_trips() {
    let m = two_patches();
    let f = Path::new("x.csv");
    let exitance = [[0.1 + 0.2, f64::NAN, -0.0], [1e-300, 2.5, f64::INFINITY]];
    let lux = [f64::NAN, 7.0];
    let text = dump::radiosity_csv(&m, &exitance, &lux);
    assert!(
        text.lines().nth(2).unwrap().contains(",NaN,0,NaN"),
        "{text}"
    );
    let back = dump::read_radiosity(f, &text, 2).unwrap();
    assert_eq!(back.exitance[0][0].to_bits(), (0.1f64 + 0.2).to_bits());
    assert!(back.exitance[0][1].is_nan() && back.illuminance_lux[0].is_nan());
    assert_eq!(back.exitance[0][2].to_bits(), 0f64.to_bits());
    assert_eq!(back.exitance[1], exitance[1]);
    assert_eq!(back.illuminance_lux[1], 7.0);

    let log = [LogEntry {
        iteration: 3,
        elapsed_s: 0.25,
        unshot_fraction: 1e-3,
        error_estimate: f64::NAN,
    }];
    let text = dump::convergence_csv(&log);
    assert!(text.ends_with("3,0.25,0.001,NaN\n"), "{text}");
    let back = dump::read_convergence(f, &text).unwrap();
    assert!(back[0].error_estimate.is_nan());
    assert_eq!(back[0].unshot_fraction, 1e-3);

    // The direct stage gives no NaN: a direct.csv with one is refused at its place.
    let text = dump::direct_csv(&m, &[f64::NAN, 1.0]);
    let e = dump::read_direct(f, &text, 2).unwrap_err();
    assert_eq!((e.line, e.column), (3, 9), "{e}");
}

/// Each file's first two lines are its version line and its columns.
#[test]
fn every_file_starts_with_its_version_line() {
    let m = two_patches();
    for (text, a) in [
        (dump::direct_csv(&m, &[1.0, 2.0]), DIRECT),
        (
            dump::radiosity_csv(&m, &[[0.5; 3], [0.0; 3]], &[1.0, 2.0]),
            RADIOSITY,
        ),
        (dump::convergence_csv(&[]), CONVERGENCE),
    ] {
        let mut lines = text.lines();
        assert_eq!(
            lines.next().unwrap(),
            format!("# candela_artifact: {}, version: 1", a.name)
        );
        assert_eq!(lines.next().unwrap(), a.columns.join(","));
    }
}

/// The illuminance of a black patch is its direct illuminance, in the dump as in the
/// picture (the renderer's own rule once gave 0 there).
#[test]
fn black_patches_get_their_direct_illuminance() {
    let m = two_patches();
    let exitance = [[2.0; 3], [0.0; 3]];
    let lux = candela::radiosity::result::illuminance_lux(&m, &exitance, Some(&[3.0, 9.0]));
    assert_eq!(lux, vec![4.0, 9.0]);
    let without = candela::radiosity::result::illuminance_lux(&m, &exitance, None);
    assert_eq!(without, vec![4.0, 0.0]);
}

fn scene(dir: &Path) -> String {
    let text = format!(
        "[room]\nsize = [2.0, 2.5, 2.0]\nreflectance = 0.5\n\
         [[luminaire]]\nname = \"lamp\"\nfile = \"{}\"\nposition = [1.0, 1.25, 1.9]\n\
         [camera]\nposition = [1.8, 0.2, 1.5]\nlook_at = [1.0, 1.25, 0.5]\nfov_deg = 60\nsize = [16, 12]\n\
         [mesh]\npatch_size = 1.0\nrefine_depth = 0\n",
        fixture("render/isotropic_1000cd.ies").display()
    );
    std::fs::write(dir.join("scene.toml"), text).unwrap();
    "scene.toml".into()
}

/// A dump file of another version, or without the version line (an older candela's), is
/// refused by `--from` with exit 1 at file:1:1; nothing is written.
#[test]
fn a_header_mismatch_is_refused() {
    let d = test_dir("dump-schema-header");
    let s = scene(&d);
    let ok = |args: &[&str]| {
        let out = candela_in(&d, args);
        assert!(
            out.status.success(),
            "{args:?}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
    };
    ok(&["solve", &s, "--dump", "s"]);
    let original = std::fs::read_to_string(d.join("s/direct.csv")).unwrap();
    let rad = std::fs::read_to_string(d.join("s/radiosity.csv")).unwrap();
    let cases = [
        (
            "direct.csv",
            original.replacen("version: 1", "version: 2", 1),
            "expected `# candela_artifact: direct, version: 1`, found `# candela_artifact: direct, version: 2`",
            "solve",
        ),
        (
            "direct.csv",
            original.lines().skip(1).map(|l| format!("{l}\n")).collect(),
            "an older dump has no such line",
            "solve",
        ),
        (
            "radiosity.csv",
            rad.replacen("radiosity,", "direct,", 1),
            "found `# candela_artifact: direct, version: 1`",
            "render",
        ),
    ];
    for (file, text, want, cmd) in cases {
        ok(&["solve", &s, "--dump", "s"]);
        std::fs::write(d.join("s").join(file), text).unwrap();
        let args: Vec<&str> = match cmd {
            "solve" => vec!["solve", &s, "--from", "s", "--dump", "bad"],
            _ => vec!["render", &s, "--from", "s", "-o", "bad.png", "-q"],
        };
        let out = candela_in(&d, &args);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(1), "{err}");
        assert!(err.starts_with(&format!("s/{file}:1:1: error: ")), "{err}");
        assert!(err.contains(want), "{err}");
        assert!(!d.join("bad").exists() && !d.join("bad.png").exists());
    }
}

/// A TILT file is part of what a dump was computed from: editing it makes `--from` refuse
/// the dump, naming it.
#[test]
fn a_changed_tilt_file_makes_from_refuse() {
    let d = test_dir("dump-schema-tilt");
    for f in ["tilt-file.ies", "tilt-file.tlt"] {
        std::fs::copy(fixture(&format!("ies/{f}")), d.join(f)).unwrap();
    }
    let text = format!(
        "[room]\nsize = [2.0, 2.5, 2.0]\nreflectance = 0.5\n\
         [[luminaire]]\nname = \"lamp\"\nfile = \"{}\"\nposition = [1.0, 1.25, 1.9]\n\
         [mesh]\npatch_size = 1.0\nrefine_depth = 0\n",
        d.join("tilt-file.ies").display()
    );
    std::fs::write(d.join("scene.toml"), text).unwrap();
    let out = candela_in(&d, &["solve", "scene.toml", "--dump", "s"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let out = candela_in(&d, &["solve", "scene.toml", "--from", "s"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let tilt = std::fs::read_to_string(d.join("tilt-file.tlt")).unwrap();
    std::fs::write(d.join("tilt-file.tlt"), tilt.replace("0.90", "0.95")).unwrap();
    let out = candela_in(&d, &["solve", "scene.toml", "--from", "s"]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{err}");
    assert!(err.contains("the TILT file of luminaire `lamp`"), "{err}");
    assert!(!err.contains("photometric file"), "{err}");
}
