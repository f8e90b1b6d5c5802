//! The pipeline end to end: `candela render` and `candela demo`, dumps, restarts, depfiles,
//! the JSON report, and the gate on the demo room against its converged solution.

use std::f64::consts::PI;
use std::path::Path;

use candela::pipeline::{self, RenderRequest};
use glam::DVec3;

use crate::util;

fn run_ok(dir: &Path, args: &[&str]) -> String {
    let out = util::candela_in(dir, args);
    assert!(
        out.status.success(),
        "candela {args:?} failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).unwrap()
}

#[test]
fn end_to_end_isotropic_floor_matches_analytic_luminance_in_the_hdr() {
    let dir = util::test_dir("render_e2e_floor");
    let scene = util::fixture("render/isotropic_floor.toml");
    let out = dir.join("floor.hdr");
    run_ok(
        &dir,
        &[
            "render",
            scene.to_str().unwrap(),
            "-o",
            out.to_str().unwrap(),
            "--quiet",
            "--hdr-units",
            "cd",
        ],
    );
    let img = image::open(&out).unwrap().to_rgb32f();
    let cam = super::floor_camera();
    let view = cam.view().unwrap();
    let src = DVec3::new(3.0, 3.0, 2.0);
    let mut worst: f64 = 0.0;
    for (x, y) in super::FLOOR_PIXELS {
        let d = view.ray_dir(f64::from(x) + 0.5, f64::from(y) + 0.5);
        let t = -view.eye.z / d.z;
        let p = view.eye + d * t;
        let d2 = (src - p).length_squared();
        let want = 0.5 * 1000.0 * (2.0 / d2.sqrt()) / d2 / PI;
        let got = f64::from(img.get_pixel(x, y)[1]);
        let rel = (got - want).abs() / want;
        worst = worst.max(rel);
        assert!(
            rel < 0.01,
            "pixel {x},{y} at {p}: {got} vs {want} cd/m^2 ({rel:.4})"
        );
    }
    eprintln!("end to end: worst relative luminance error {worst:.5}");
}

#[test]
fn dump_then_restart_renders_without_solving() {
    let dir = util::test_dir("render_dump_from");
    let scene = util::fixture("render/isotropic_floor.toml");
    let scene = scene.to_str().unwrap();
    let json = run_ok(
        &dir,
        &[
            "render",
            scene,
            "-o",
            "a.png",
            "--dump",
            "d",
            "--json",
            "--depfile",
            "a.d",
        ],
    );
    let rep: serde_json::Value = serde_json::from_str(&json).unwrap();
    let stages: Vec<&str> = rep["stages"]
        .as_array()
        .unwrap()
        .iter()
        .map(|s| s["stage"].as_str().unwrap())
        .collect();
    assert!(
        stages.contains(&"solve") && stages.contains(&"direct"),
        "{stages:?}"
    );
    assert!(rep["peak_memory_bytes"].as_u64().unwrap() > 1_000_000);
    for f in [
        "mesh.obj",
        "mesh.json",
        "direct.csv",
        "radiosity.csv",
        "convergence.csv",
        "gate.csv",
        "convergence.svg",
        "histogram.csv",
        "render.png",
        "render.hdr",
        "falsecolor-luminance.png",
        "falsecolor-illuminance.png",
    ] {
        assert!(dir.join("d").join(f).is_file(), "dump lacks {f}");
    }
    assert!(std::fs::read_dir(dir.join("d")).unwrap().any(|e| {
        e.unwrap()
            .file_name()
            .to_string_lossy()
            .ends_with("-polar.svg")
    }));
    let dep = std::fs::read_to_string(dir.join("a.d")).unwrap();
    assert!(dep.starts_with("a.png"), "{dep}");
    assert!(
        dep.contains("isotropic_floor.toml")
            && dep.contains("isotropic_1000cd.ies")
            && dep.contains("floor.obj"),
        "{dep}"
    );

    let json = run_ok(
        &dir,
        &["render", scene, "--from", "d", "-o", "b.png", "--json"],
    );
    let rep: serde_json::Value = serde_json::from_str(&json).unwrap();
    let stages: Vec<&str> = rep["stages"]
        .as_array()
        .unwrap()
        .iter()
        .map(|s| s["stage"].as_str().unwrap())
        .collect();
    assert!(
        !stages
            .iter()
            .any(|s| ["photometry", "mesh", "direct", "solve"].contains(s)),
        "{stages:?}"
    );
    let a = image::open(dir.join("a.png")).unwrap().to_rgb8();
    let b = image::open(dir.join("b.png")).unwrap().to_rgb8();
    assert_eq!(a.as_raw(), b.as_raw(), "restart renders the same picture");
}

#[test]
fn bad_command_lines_and_inputs_fail_cleanly() {
    let dir = util::test_dir("render_bad");
    let scene = util::fixture("render/isotropic_floor.toml");
    let scene = scene.to_str().unwrap();
    // A bad flag is a usage error (exit 2), in render as in solve.
    let out = util::candela_in(&dir, &["render", scene, "-o", "x.png", "--view", "nope"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("no view named `nope`"));
    let out = util::candela_in(
        &dir,
        &["render", scene, "-o", "x.png", "--stop", "histogram:banana"],
    );
    assert_ne!(out.status.code(), Some(0));
    let out = util::candela_in(
        &dir,
        &["render", scene, "-o", "x.png", "--false-color", "heat"],
    );
    assert_eq!(out.status.code(), Some(2));
    let out = util::candela_in(
        &dir,
        &["render", scene, "-o", "x.png", "--from", "missing-dir"],
    );
    assert_eq!(out.status.code(), Some(1));
    // The dump's fingerprint is read first (it decides whether the dump may be used).
    assert!(String::from_utf8_lossy(&out.stderr).contains("missing-dir/fingerprint.json"));
    assert!(!dir.join("x.png").exists(), "a failed run writes nothing");
}

fn demo_request(dir: &Path, stop: &str, every: Option<usize>) -> RenderRequest {
    let output = dir.join(format!("{}.png", stop.replace([':', '%', ','], "_")));
    let mut req = pipeline::render::request(&dir.join("scene.toml"), &output);
    req.flags.stop = Some(stop.into());
    req.flags.every = every;
    req
}

#[test]
fn demo_writes_every_stage_and_a_report() {
    let dir = util::test_dir("render_demo");
    let json = run_ok(&dir, &["demo", "-o", "out", "--json"]);
    let rep: serde_json::Value = serde_json::from_str(&json).unwrap();
    let out = dir.join("out");
    for f in [
        "scene.toml",
        "luminaire.ldt",
        "luminaire-downlight.json",
        "luminaire-downlight-polar.svg",
        "luminaire-downlight-fit.json",
        "luminaire-downlight-fit-residuals.csv",
        "mesh.obj",
        "mesh.json",
        "direct.csv",
        "radiosity.csv",
        "convergence.csv",
        "gate.csv",
        "convergence.svg",
        "histogram.csv",
        "render.png",
        "render.hdr",
        "falsecolor-illuminance.png",
        "report.html",
    ] {
        assert!(out.join(f).is_file(), "demo lacks {f}");
    }
    let html = std::fs::read_to_string(out.join("report.html")).unwrap();
    assert!(
        html.contains("table mean") && html.contains("chair_shadow mean"),
        "report has the regions"
    );
    assert!(
        html.matches("<tr").count() >= 3,
        "report has checkpoint rows"
    );
    // The report speaks to its reader, not of the code (issue 13 item 26).
    assert!(
        !html.contains("render::"),
        "report names an internal module"
    );
    assert!(rep["estimated_error"].as_f64().unwrap() <= 0.01);
    // The restart renders the other view from the dump without solving.
    run_ok(
        &dir,
        &[
            "render",
            "out/scene.toml",
            "--from",
            "out",
            "-o",
            "overview.png",
            "--view",
            "overview",
            "--quiet",
        ],
    );
    assert!(dir.join("overview.png").is_file());
}

/// The demo room at a coarser mesh with a chosen solver, written into `dir`.
fn demo_variant(dir: &Path, patch_size_m: f64, solver: &str) {
    let text = pipeline::demo::SCENE_TOML
        .replace("patch_size = 0.2", &format!("patch_size = {patch_size_m}"))
        .replace("[solve]\n", &format!("[solve]\nsolver = \"{solver}\"\n"));
    assert!(text.contains(solver));
    std::fs::write(dir.join("scene.toml"), text).unwrap();
    std::fs::write(dir.join("luminaire.ldt"), pipeline::demo::LUMINAIRE_LDT).unwrap();
}

/// Worst relative difference of the region means against a reference run.
fn region_error(o: &pipeline::RenderOutcome, reference: &pipeline::RenderOutcome) -> f64 {
    o.report
        .region_means_cd_m2
        .iter()
        .zip(&reference.report.region_means_cd_m2)
        .filter(|(_, c)| c.1 > 0.0)
        .map(|(a, c)| (a.1 - c.1).abs() / c.1)
        .fold(0.0, f64::max)
}

/// A checkpoint without its wall time: iteration, means, changes, stop.
type GateRow = (usize, Vec<f64>, Vec<Option<f64>>, bool);

fn gate_rows(o: &pipeline::RenderOutcome) -> Vec<GateRow> {
    o.gate
        .as_ref()
        .unwrap()
        .rows
        .iter()
        .map(|r| {
            (
                r.progress.iteration,
                r.mean_cd_m2.clone(),
                r.change.clone(),
                r.stop,
            )
        })
        .collect()
}

#[test]
fn demo_room_histogram_alone_versus_default_versus_converged() {
    for solver in ["progressive", "conjugate-gradient"] {
        let dir = util::test_dir(&format!("render_demo_rules_{solver}"));
        demo_variant(&dir, 0.3, solver);
        let conv = pipeline::render(&demo_request(&dir, "error:0.001%", None)).unwrap();
        let alone = pipeline::render(&demo_request(&dir, "histogram:1%", None)).unwrap();
        let both = pipeline::render(&demo_request(&dir, "histogram:1%,error:1%", None)).unwrap();
        let energy = pipeline::render(&demo_request(&dir, "error:1%", None)).unwrap();
        let it = |o: &pipeline::RenderOutcome| o.report.iterations.unwrap();
        eprintln!(
            "demo room ({solver}, {} patches): histogram alone stops at iteration {} (est. error {:?}, \
             true region error {:.5}); error:1% at {}; default at {} (true error {:.5}); converged at {}",
            conv.report.patches,
            it(&alone),
            alone.report.estimated_error,
            region_error(&alone, &conv),
            it(&energy),
            it(&both),
            region_error(&both, &conv),
            it(&conv)
        );
        assert!(
            it(&both) >= it(&energy),
            "the default stops no earlier than the energy rule"
        );
        assert!(both.report.estimated_error.unwrap() <= 0.01);
        assert!(
            region_error(&both, &conv) <= 0.01,
            "default within 1% of converged"
        );
        assert!(it(&alone) <= it(&both));
        if alone.report.estimated_error.unwrap() > 0.01 {
            assert!(
                alone
                    .report
                    .warnings
                    .iter()
                    .any(|w| w.contains("histogram rule stopped"))
            );
        }
        // The checkpoints and the stop reproduce exactly on a rerun.
        let again = pipeline::render(&demo_request(&dir, "histogram:1%,error:1%", None)).unwrap();
        assert_eq!(gate_rows(&both), gate_rows(&again));
        assert!(gate_rows(&both).iter().any(|r| r.3), "the gate stopped");
    }
}

#[test]
fn same_bytes_at_any_thread_count() {
    let dir = util::test_dir("render_threads");
    let scene = util::fixture("render/isotropic_floor.toml");
    let scene = scene.to_str().unwrap();
    for n in ["1", "2"] {
        run_ok(
            &dir,
            &[
                "render",
                scene,
                "-o",
                &format!("t{n}.hdr"),
                "--dump",
                &format!("d{n}"),
                "--threads",
                n,
                "--quiet",
            ],
        );
    }
    for f in [
        "radiosity.csv",
        "direct.csv",
        "render.png",
        "histogram.csv",
        "mesh.json",
    ] {
        assert_eq!(
            std::fs::read(dir.join("d1").join(f)).unwrap(),
            std::fs::read(dir.join("d2").join(f)).unwrap(),
            "{f}"
        );
    }
    assert_eq!(
        std::fs::read(dir.join("t1.hdr")).unwrap(),
        std::fs::read(dir.join("t2.hdr")).unwrap()
    );
}
