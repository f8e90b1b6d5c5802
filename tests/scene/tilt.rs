//! A luminaire's TILT data in a scene: the lamp output is scaled by the factor at the angle
//! `rotation_deg` tilts its nadir from straight down, in the solve and in the Radiance
//! export. Light is linear in the source, so the tilted room is the untilted-data room
//! times the factor, to round-off.

use super::*;
use candela::pipeline::{self, SolveRequest};
use candela::radiance::{ExportOptions, export_scene};

/// TILT=INCLUDE, angles 0 45 90 180, factors 1 0.9 0.8 1.
const TILTED: &str = "corpus/ies/eulumdat-rs__TILT_TEST_SYNTHETIC.ies";

/// The fixture as `with.ies` and, with `TILT=NONE`, as `without.ies`, in `dir`.
fn luminaire_files(dir: &Path) {
    let text = std::fs::read_to_string(fixture(TILTED)).unwrap();
    std::fs::write(dir.join("with.ies"), &text).unwrap();
    let table = "TILT=INCLUDE\n1\n4\n0.0 45.0 90.0 180.0\n1.00 0.90 0.80 1.00\n";
    assert!(text.contains(table), "the fixture's TILT block changed");
    std::fs::write(dir.join("without.ies"), text.replace(table, "TILT=NONE\n")).unwrap();
}

fn scene_text(file: &str, rotation: [f64; 3]) -> String {
    format!(
        "[room]\nsize = [4.0, 5.0, 3.0]\nreflectance = 0.5\n\n\
         [[luminaire]]\nfile = \"{file}\"\nposition = [2.0, 2.5, 2.0]\nrotation_deg = {rotation:?}\n\n\
         [[grid]]\nname = \"floor\"\nheight = 0.0\nspacing = 0.5\n\n\
         [mesh]\npatch_size = 1.0\n"
    )
}

fn floor_average_lux(dir: &Path, file: &str, rotation: [f64; 3]) -> f64 {
    let path = dir.join(format!("{file}-{}.toml", rotation[0]));
    std::fs::write(&path, scene_text(file, rotation)).unwrap();
    let run = pipeline::solve(&SolveRequest {
        scene: path,
        ..Default::default()
    })
    .unwrap();
    run.report.grids[0].average_lux
}

#[test]
fn a_tilted_luminaire_emits_its_tilt_factor() {
    let dir = test_dir("scene_tilt");
    luminaire_files(&dir);
    // Tilted 60 degrees about x: 0.9 + (60 - 45) / 45 x (0.8 - 0.9).
    let (with, without) = (
        floor_average_lux(&dir, "with.ies", [60.0, 0.0, 0.0]),
        floor_average_lux(&dir, "without.ies", [60.0, 0.0, 0.0]),
    );
    let factor = 0.9 - 0.1 / 3.0;
    assert!(
        (with / without - factor).abs() < 1e-9,
        "{with} lx against {without} lx: ratio {}, want {factor}",
        with / without
    );
    // A turn about the vertical is no tilt: factor 1 at 0 degrees.
    let (with, without) = (
        floor_average_lux(&dir, "with.ies", [0.0, 0.0, 90.0]),
        floor_average_lux(&dir, "without.ies", [0.0, 0.0, 90.0]),
    );
    assert!((with / without - 1.0).abs() < 1e-9, "{with} vs {without}");
}

/// The Radiance export lights the same room: its `.dat` holds the intensities times the
/// factor (Radiance's own tilt.cal reads lamp geometries 2 and 3 at other angles).
#[test]
fn the_radiance_export_bakes_the_tilt_factor() {
    let dir = test_dir("scene_tilt_export");
    luminaire_files(&dir);
    let dat_values = |file: &str| -> Vec<f64> {
        let path = dir.join(format!("{file}.toml"));
        std::fs::write(&path, scene_text(file, [60.0, 0.0, 0.0])).unwrap();
        let scene = scene::load(&path).unwrap().0;
        let d = candela::input::load(&scene.luminaires[0].file, &Default::default())
            .unwrap()
            .distribution;
        let out = export_scene(&scene, &[d.into()], &ExportOptions::default()).unwrap();
        let (_, dat) = out.files.iter().find(|(n, _)| n.ends_with(".dat")).unwrap();
        let numbers: Vec<f64> = dat.split_whitespace().map(|t| t.parse().unwrap()).collect();
        // Past the header: 2 dimensions, each `first last n` or `0 0 n` and n angles.
        let mut at = 1;
        for _ in 0..2 {
            let (first, last, n) = (numbers[at], numbers[at + 1], numbers[at + 2]);
            at += 3 + if first == last { n as usize } else { 0 };
        }
        numbers[at..].to_vec()
    };
    let (with, without) = (dat_values("with.ies"), dat_values("without.ies"));
    assert_eq!(with.len(), without.len());
    assert!(without.iter().any(|v| *v > 0.0));
    for (a, b) in with.iter().zip(&without) {
        assert!(
            (a - b * (0.9 - 0.1 / 3.0)).abs() <= 1e-8 * b.abs(),
            "{a} vs {b}"
        );
    }
}
