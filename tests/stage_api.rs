//! The stage API that `solve` and `render` share (issue 12): one settings resolution (the
//! same mistake gives the same exit status and message in both), fingerprinted dumps that
//! `--from` refuses when the scene changed, and the library entry points.

use std::path::Path;
use std::process::Output;

use crate::util::{candela_in, fixture, test_dir};

/// A small furnished room: a 2 x 2.5 x 2 m box, a table, one isotropic source, a grid and
/// a camera; coarse patches so that a debug build solves it in well under a second.
fn room(luminaire_x: f64, table_x: f64, walls: f64) -> String {
    format!(
        "[room]\nsize = [2.0, 2.5, 2.0]\nreflectance = {{ floor = 0.2, walls = {walls}, ceiling = 0.7 }}\n\
         [[object]]\nbuiltin = \"table\"\nposition = [{table_x}, 1.25, 0.0]\n\
         [[luminaire]]\nname = \"lamp\"\nfile = \"{}\"\nposition = [{luminaire_x}, 1.25, 1.9]\n\
         [[grid]]\nname = \"workplane\"\nheight = 0.8\ncount = [4, 5]\n\
         [camera]\nposition = [1.8, 0.2, 1.5]\nlook_at = [1.0, 1.25, 0.5]\nfov_deg = 60\nsize = [32, 24]\n\
         [mesh]\npatch_size = 0.5\nrefine_depth = 0\n",
        fixture("render/isotropic_1000cd.ies").display()
    )
}

fn write(dir: &Path, name: &str, text: &str) -> String {
    std::fs::write(dir.join(name), text).unwrap();
    name.into()
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

fn ok(dir: &Path, args: &[&str]) -> Output {
    let out = candela_in(dir, args);
    assert!(out.status.success(), "{args:?}: {}", stderr(&out));
    out
}

/// `--stop bogus` is the command line's fault in both commands: exit 2, one "error:".
#[test]
fn bad_stop_flag_exits_2_in_solve_and_render() {
    let d = test_dir("stage-api-stop-flag");
    let s = write(&d, "scene.toml", &room(1.0, 1.0, 0.5));
    for cmd in [
        vec!["solve", &s, "--stop", "bogus"],
        vec!["render", &s, "-o", "x.png", "--stop", "bogus"],
    ] {
        let out = candela_in(&d, &cmd);
        let err = stderr(&out);
        assert_eq!(out.status.code(), Some(2), "{cmd:?}: {err}");
        assert!(err.starts_with("error: --stop: `bogus`"), "{err}");
        assert_eq!(err.matches("error: ").count(), 1, "{err}");
    }
    assert!(!d.join("x.png").exists());
}

/// The same bad rule in the scene file is the input's fault: exit 1 at the file, line and
/// column of the bad condition (inside the quoted string), in both commands.
#[test]
fn bad_stop_in_the_scene_exits_1_at_its_place() {
    let d = test_dir("stage-api-stop-scene");
    // Line 18, the value's quote at column 8: `error:1%,` is 9 characters, so the bad
    // condition starts at column 8 + 1 + 9 = 18.
    let text = format!(
        "{}[solve]\nstop = \"error:1%,bogus:2\"\n",
        room(1.0, 1.0, 0.5)
    );
    let line = text.lines().position(|l| l.starts_with("stop")).unwrap() + 1;
    let s = write(&d, "scene.toml", &text);
    for cmd in [vec!["solve", &s], vec!["render", &s, "-o", "x.png"]] {
        let out = candela_in(&d, &cmd);
        let err = stderr(&out);
        assert_eq!(out.status.code(), Some(1), "{cmd:?}: {err}");
        assert!(
            err.starts_with(&format!("scene.toml:{line}:18: error: [solve] stop:")),
            "{err}"
        );
        assert_eq!(err.matches("error: ").count(), 1, "{err}");
    }
}

/// Solver names are one vocabulary: the message lists the names `--help` uses, and a bad
/// name in the scene is an input error at its place.
#[test]
fn bad_solver_in_the_scene_exits_1_with_the_help_names() {
    let d = test_dir("stage-api-solver-scene");
    let text = format!("{}[solve]\nsolver = \"fast\"\n", room(1.0, 1.0, 0.5));
    let line = text.lines().position(|l| l.starts_with("solver")).unwrap() + 1;
    let s = write(&d, "scene.toml", &text);
    let out = candela_in(&d, &["solve", &s]);
    let err = stderr(&out);
    assert_eq!(out.status.code(), Some(1), "{err}");
    assert!(
        err.starts_with(&format!("scene.toml:{line}:10: error: [solve] solver:")),
        "{err}"
    );
    assert!(err.contains("auto, cg, hierarchical, progressive"), "{err}");
    let out = candela_in(&d, &["render", &s, "-o", "x.png", "--solver", "fast"]);
    assert_eq!(out.status.code(), Some(2), "{}", stderr(&out));
}

/// Unknown `--grid` and `--view` are usage errors alike.
#[test]
fn unknown_grid_and_view_exit_2() {
    let d = test_dir("stage-api-grid-view");
    let s = write(&d, "scene.toml", &room(1.0, 1.0, 0.5));
    let out = candela_in(&d, &["solve", &s, "--grid", "nope"]);
    assert_eq!(out.status.code(), Some(2), "{}", stderr(&out));
    assert!(stderr(&out).contains("grids: workplane"));
    let out = candela_in(&d, &["render", &s, "-o", "x.png", "--view", "nope"]);
    assert_eq!(out.status.code(), Some(2), "{}", stderr(&out));
    assert!(stderr(&out).contains("views: camera"));
}

/// `--threads 0` means all cores in both commands, and the bytes match one thread's.
#[test]
fn threads_zero_means_all_cores_in_both() {
    let d = test_dir("stage-api-threads");
    let s = write(&d, "scene.toml", &room(1.0, 1.0, 0.5));
    for n in ["0", "1"] {
        ok(
            &d,
            &["solve", &s, "-o", &format!("g{n}.csv"), "--threads", n],
        );
        ok(
            &d,
            &[
                "render",
                &s,
                "-o",
                &format!("r{n}.png"),
                "--threads",
                n,
                "-q",
            ],
        );
    }
    let read = |f: &str| std::fs::read(d.join(f)).unwrap();
    assert_eq!(read("g0.csv"), read("g1.csv"));
    assert_eq!(read("r0.png"), read("r1.png"));
}

/// A depfile needs a target the run writes; without `-o` or `--dump` the only candidate
/// would be the scene, which is an input (make would see a rule naming itself).
#[test]
fn solve_depfile_without_an_output_is_refused() {
    let d = test_dir("stage-api-depfile");
    let s = write(&d, "scene.toml", &room(1.0, 1.0, 0.5));
    let out = candela_in(&d, &["solve", &s, "--depfile", "x.d"]);
    assert_eq!(out.status.code(), Some(2), "{}", stderr(&out));
    assert!(stderr(&out).contains("--depfile"));
    assert!(!d.join("x.d").exists());
    ok(&d, &["solve", &s, "-o", "g.csv", "--depfile", "x.d"]);
    let dep = std::fs::read_to_string(d.join("x.d")).unwrap();
    assert!(dep.starts_with("g.csv:"), "{dep}");
    assert!(dep.contains("isotropic_1000cd.ies"), "{dep}");
}

/// A dump made before a luminaire or an object moved, or a reflectance changed, is
/// refused by both `--from`s, naming what changed; a dump of the same scene is accepted
/// by both and gives the bytes of a fresh run.
#[test]
fn stale_dumps_are_refused_and_fresh_ones_reproduce() {
    let d = test_dir("stage-api-stale");
    let s = write(&d, "scene.toml", &room(1.0, 1.0, 0.5));
    ok(&d, &["solve", &s, "-o", "fresh.csv", "--dump", "s"]);
    ok(&d, &["render", &s, "-o", "fresh.png", "--dump", "r", "-q"]);
    for dump in ["s", "r"] {
        ok(
            &d,
            &[
                "solve",
                &s,
                "--from",
                dump,
                "-o",
                &format!("from-{dump}.csv"),
            ],
        );
        ok(
            &d,
            &[
                "render",
                &s,
                "--from",
                dump,
                "-o",
                &format!("from-{dump}.png"),
                "-q",
            ],
        );
    }
    let read = |f: &str| std::fs::read(d.join(f)).unwrap();
    assert_eq!(read("from-s.csv"), read("fresh.csv"));
    assert_eq!(read("from-r.csv"), read("fresh.csv"));
    assert_eq!(read("from-r.png"), read("fresh.png"));
    // One schema per file, whichever command wrote it: the same version line and columns.
    for f in ["direct.csv", "radiosity.csv", "convergence.csv"] {
        let head = |dump: &str| -> Vec<String> {
            let text = std::fs::read_to_string(d.join(dump).join(f)).unwrap();
            text.lines().take(2).map(str::to_string).collect()
        };
        assert_eq!(head("s"), head("r"), "{f}");
        assert!(head("s")[0].starts_with("# candela_artifact: "), "{f}");
    }

    for (text, what) in [
        (room(0.6, 1.0, 0.5), "luminaire `lamp`"),
        (room(1.0, 0.7, 0.5), "the geometry of `table`"),
        (room(1.0, 1.0, 0.3), "the reflectance of `wall"),
    ] {
        let edited = write(&d, "edited.toml", &text);
        for dump in ["s", "r"] {
            for cmd in [
                vec!["solve", &edited, "--from", dump, "-o", "stale.csv"],
                vec!["render", &edited, "--from", dump, "-o", "stale.png", "-q"],
            ] {
                let out = candela_in(&d, &cmd);
                let err = stderr(&out);
                assert_eq!(out.status.code(), Some(1), "{cmd:?}: {err}");
                assert!(
                    err.contains(&format!("{dump}/fingerprint.json: error:")) && err.contains(what),
                    "{cmd:?}: {err}"
                );
                assert_eq!(err.matches("error: ").count(), 1, "{err}");
            }
        }
    }
    assert!(!d.join("stale.csv").exists() && !d.join("stale.png").exists());
}

/// A scene over its patch budget says so once, with one "error:".
#[test]
fn mesh_errors_carry_one_error_prefix() {
    let d = test_dir("stage-api-max-patches");
    let text =
        room(1.0, 1.0, 0.5).replace("patch_size = 0.5", "patch_size = 0.05\nmax_patches = 10");
    let s = write(&d, "scene.toml", &text);
    let out = candela_in(&d, &["solve", &s]);
    let err = stderr(&out);
    assert_eq!(out.status.code(), Some(1), "{err}");
    assert!(err.starts_with("scene.toml"), "{err}");
    assert_eq!(err.matches("error: ").count(), 1, "{err}");
}

/// The library's loader returns typed errors that name the file and the place.
#[test]
fn photometry_load_errors_are_typed() {
    use candela::input::{self, LoadError, LoadOptions};
    use candela::photometry;
    let d = test_dir("stage-api-load");
    let missing = d.join("missing.ies");
    let e = input::load(&missing, &LoadOptions::default()).unwrap_err();
    assert!(matches!(e, LoadError::Io { .. }), "{e:?}");
    assert_eq!(e.file(), missing.as_path());
    let bad = d.join("bad.ies");
    std::fs::write(&bad, "IESNA:LM-63-2002\nTILT=NONE\n1 1000 1 x\n").unwrap();
    let e = input::load(&bad, &LoadOptions::default()).unwrap_err();
    assert!(matches!(e, LoadError::Parse { .. }), "{e:?}");
    assert_eq!(e.pos().map(|p| p.line), Some(3), "{e:?}");
    let forced = LoadOptions {
        symmetry: Some(photometry::Symmetry::Quadrant),
        ..LoadOptions::default()
    };
    let e = input::load(&fixture("render/isotropic_1000cd.ies"), &forced).unwrap_err();
    assert!(
        matches!(e, LoadError::SymmetryNotApplicable { .. }),
        "{e:?}"
    );
}

/// `pipeline::solve` returns the files a run would write and writes none of them.
#[test]
fn pipeline_solve_writes_nothing() {
    use candela::pipeline::{self, SolveRequest};
    let d = test_dir("stage-api-writes-nothing");
    write(&d, "scene.toml", &room(1.0, 1.0, 0.5));
    let req = SolveRequest {
        scene: d.join("scene.toml"),
        output: Some(d.join("grid.csv")),
        dump: Some(d.join("dump")),
        ..Default::default()
    };
    let run = pipeline::solve(&req).unwrap();
    assert!(!d.join("grid.csv").exists() && !d.join("dump").exists());
    let csv = run.outputs.get(&d.join("grid.csv")).unwrap();
    assert_eq!(
        std::str::from_utf8(csv).unwrap().lines().count(),
        1 + 4 * 5,
        "header and one row per grid point"
    );
    for f in [
        "fingerprint.json",
        "mesh.json",
        "direct.csv",
        "radiosity.csv",
    ] {
        assert!(run.outputs.get(&d.join("dump").join(f)).is_some(), "{f}");
    }
    assert!(
        run.files_read
            .iter()
            .any(|p| p.ends_with("isotropic_1000cd.ies"))
    );
}
