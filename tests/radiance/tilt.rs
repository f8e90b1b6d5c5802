//! TILT data in `convert --to rad` (issue 14, item 3): the third file `NAME%.dat` and the
//! `tilt.cal` pattern, checked against the table itself and against Radiance: placed with
//! a tilt, the written luminaire gives the file's intensity times the tilt factor, and the
//! same light as ies2rad's luminaire for every lamp-to-luminaire geometry.

use std::path::{Path, PathBuf};

use candela::photometry::IntensityModel;
use glam::{DMat3, DVec3};

use super::common::{FAR_FIELD, Radiance, work_dir};
use super::radiance_or_skip;
use crate::util::{candela_in, fixture};

/// TILT=INCLUDE, geometry 1, angles 0 45 90 180, factors 1 0.9 0.8 1; one plane.
const TILTED: &str = "corpus/ies/eulumdat-rs__TILT_TEST_SYNTHETIC.ies";

/// `dir/in.ies`: the fixture with its lamp-to-luminaire geometry (line 8) set to `geometry`
/// and its 0.1 m box opening made a point (line 12), so that rtrace's `-ds 0` light is the
/// point-source law (a box's six faces are six sources 5 cm apart: 0.6 % at 4 m).
fn with_geometry(dir: &Path, geometry: u32) -> PathBuf {
    let text = std::fs::read_to_string(fixture(TILTED)).unwrap();
    let lines: Vec<String> = text
        .lines()
        .enumerate()
        .map(|(i, l)| match i {
            7 => geometry.to_string(),
            11 => l.replace("0.100 0.100 0.050", "0 0 0"),
            _ => l.into(),
        })
        .collect();
    let path = dir.join("in.ies");
    std::fs::write(&path, lines.join("\n") + "\n").unwrap();
    path
}

fn convert(dir: &Path, input: &Path, extra: &[&str]) {
    let mut args = vec!["convert", input.to_str().unwrap(), "-o", "lum.rad"];
    args.extend_from_slice(extra);
    let out = candela_in(dir, &args);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

/// The `%.dat` holds the TILT table: one dimension, the angles, then the factors; the
/// depfile names all three outputs.
#[test]
fn tilt_data_file_holds_the_table() {
    let dir = work_dir("rad_tilt_file");
    let input = with_geometry(&dir, 1);
    convert(&dir, &input, &["--depfile", "lum.d"]);
    let tilt = std::fs::read_to_string(dir.join("lum%.dat")).unwrap();
    let numbers: Vec<f64> = tilt
        .split_whitespace()
        .map(|t| t.parse().unwrap())
        .collect();
    // 1 dimension; uneven angles: "0 0 4" then the list; then the factors.
    assert_eq!(
        numbers,
        [
            1.0, 0.0, 0.0, 4.0, 0.0, 45.0, 90.0, 180.0, 1.0, 0.9, 0.8, 1.0
        ]
    );
    let rad = std::fs::read_to_string(dir.join("lum.rad")).unwrap();
    assert!(rad.contains("void brightdata lum_tilt\n4 noop lum%.dat tilt.cal tilt_ang\n"));
    assert!(rad.contains("lum_tilt brightdata lum_dist\n"));
    let dep = std::fs::read_to_string(dir.join("lum.d")).unwrap();
    for f in ["lum.rad", "lum.dat", "lum%.dat"] {
        assert!(dep.contains(f), "{f} missing from the depfile: {dep}");
    }
}

/// A file without TILT data gets no tilt file and no tilt pattern.
#[test]
fn no_tilt_data_no_tilt_file() {
    let dir = work_dir("rad_no_tilt");
    let input = fixture("corpus/ies/cu-calc__1_RAB_roadway_quadrant.IES");
    convert(&dir, &input, &[]);
    assert!(!dir.join("lum%.dat").exists());
    let rad = std::fs::read_to_string(dir.join("lum.rad")).unwrap();
    assert!(rad.contains("void brightdata lum_dist\n"), "{rad}");
}

/// rtrace's lux at 4 m along the luminaire's local (C, gamma) directions, the luminaire
/// placed by `xform ROTATION` (applied to points and normals alike).
fn lux_placed(
    rad: &Radiance,
    dir: &Path,
    file: &str,
    xform: &str,
    rot: DMat3,
    dirs: &[(f64, f64)],
) -> Vec<f64> {
    std::fs::write(dir.join("placed.rad"), format!("!xform {xform} {file}\n")).unwrap();
    rad.oconv(dir, &["placed.rad"]);
    dirs.iter()
        .map(|&(c, g)| {
            let (c, g) = (c.to_radians(), g.to_radians());
            let p = rot * (4.0 * DVec3::new(g.sin() * c.cos(), g.sin() * c.sin(), -g.cos()));
            rad.lux(dir, FAR_FIELD, &[p], -p.normalize(), 0)[0]
        })
        .collect()
}

const DIRS: [(f64, f64); 4] = [(0.0, 10.0), (60.0, 30.0), (150.0, 50.0), (250.0, 70.0)];

/// Tilted by 60 degrees, the luminaire (geometry 1: the factor is read at the angle of its
/// axis from the vertical) gives the file's intensity x 0.8667, the factor interpolated
/// between 45 (0.9) and 90 degrees (0.8); untilted, the intensity itself.
#[test]
fn rad_tilt_factor_follows_the_placement() {
    let Some(rad) = radiance_or_skip("rad_tilt_factor") else {
        return;
    };
    let dir = work_dir("rad_tilt_factor");
    let input = with_geometry(&dir, 1);
    convert(&dir, &input, &[]);
    let d = candela::cli::load::load(&input).unwrap().distribution;
    for (xform, rot, factor) in [
        ("-ry 0", DMat3::IDENTITY, 1.0),
        (
            "-ry 60",
            DMat3::from_rotation_y(60f64.to_radians()),
            0.9 - 0.1 / 3.0,
        ),
    ] {
        let got = lux_placed(&rad, &dir, "lum.rad", xform, rot, &DIRS);
        for (e, &(c, g)) in got.iter().zip(&DIRS) {
            let want = factor * d.intensity_cd(c, g) / 16.0;
            assert!(
                (e - want).abs() < 0.005 * want,
                "{xform}, C {c} gamma {g}: rtrace {e} lx, want {want} lx"
            );
        }
    }
}

/// For each lamp-to-luminaire geometry, placed with a compound tilt, candela's luminaire
/// and ies2rad's give the same light: the pattern reads the same angle.
#[test]
fn rad_tilt_matches_ies2rad_for_every_geometry() {
    let Some(rad) = radiance_or_skip("rad_tilt_geometries") else {
        return;
    };
    let rot = DMat3::from_rotation_z(30f64.to_radians())
        * DMat3::from_rotation_y(25f64.to_radians())
        * DMat3::from_rotation_x(50f64.to_radians());
    let xform = "-rx 50 -ry 25 -rz 30";
    for geometry in 1..=3 {
        let dir = work_dir(&format!("rad_tilt_geometry_{geometry}"));
        let input = with_geometry(&dir, geometry);
        convert(&dir, &input, &[]);
        rad.run(
            &dir,
            "ies2rad",
            &["-dm", "-c", "1", "1", "1", "-o", "theirs", "in.ies"],
            "",
        );
        let ours = lux_placed(&rad, &dir, "lum.rad", xform, rot, &DIRS);
        let theirs = lux_placed(&rad, &dir, "theirs.rad", xform, rot, &DIRS);
        for ((a, b), dir) in ours.iter().zip(&theirs).zip(&DIRS) {
            assert!(
                (a - b).abs() < 0.005 * b,
                "geometry {geometry}, {dir:?}: candela's {a} lx, ies2rad's {b} lx"
            );
        }
    }
}
