//! `candela solve` end to end: work counters, energy balance, determinism, errors.

use std::path::Path;

use crate::util::{candela_in, fixture, test_dir};

fn scene(dir: &Path, body: &str) -> String {
    let ldt = fixture("corpus/ldt/eulumdat-luminance__sample_01_isym1.ldt");
    let text = format!(
        "{body}\n[[luminaire]]\nfile = \"{}\"\nposition = [2.0, 2.5, 2.9]\n",
        ldt.display()
    );
    std::fs::write(dir.join("scene.toml"), text).unwrap();
    "scene.toml".into()
}

fn json(dir: &Path, args: &[&str]) -> serde_json::Value {
    let out = candela_in(dir, args);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).unwrap()
}

#[test]
fn empty_box_casts_no_rays_and_balances() {
    let d = test_dir("solve-empty-box");
    let s = scene(
        &d,
        "[room]\nsize = [4.0, 5.0, 3.0]\nreflectance = 0.5\n[[grid]]\nname = \"floor\"\nheight = 0.0\ncount = [8, 10]\n[mesh]\npatch_size = 0.5\n",
    );
    let v = json(&d, &["solve", &s, "--json"]);
    assert_eq!(v["work"]["direct_rays"], 0);
    assert_eq!(v["work"]["visibility_rays"], 0);
    assert_eq!(v["rays"], 0);
    assert!(v["work"]["pairs_culled"].as_u64().unwrap() > 0);
    assert!(v["closure"].as_f64().unwrap() < 1e-9);
    // Closed room: everything emitted is absorbed, up to the estimated error.
    let emitted = v["energy"]["emitted_lm"].as_f64().unwrap();
    let absorbed = v["energy"]["absorbed_lm"][1].as_f64().unwrap();
    assert!(
        (absorbed - emitted).abs() < 0.01 * emitted,
        "{absorbed} {emitted}"
    );
}

#[test]
fn black_room_computes_no_form_factors() {
    let d = test_dir("solve-black-room");
    let s = scene(
        &d,
        "[room]\nsize = [4.0, 5.0, 3.0]\nreflectance = 0.0\n[mesh]\npatch_size = 0.5\n",
    );
    let v = json(&d, &["solve", &s, "--json"]);
    assert_eq!(v["solver"], "none");
    assert_eq!(v["work"]["form_factor_rows"], 0);
    assert_eq!(v["work"]["form_factor_pairs"], 0);
    assert_eq!(v["rays"], 0);
    assert!(v["closure"].as_f64().unwrap() < 1e-9);
}

#[test]
fn open_ceiling_loses_light_and_still_balances() {
    let d = test_dir("solve-open-room");
    let s = scene(
        &d,
        "[room]\nsize = [4.0, 5.0, 3.0]\nreflectance = 0.6\nopen = [\"ceiling\"]\n[mesh]\npatch_size = 0.5\n",
    );
    let v = json(&d, &["solve", &s, "--json"]);
    assert!(v["energy"]["lost_reflected_lm"][0].as_f64().unwrap() > 1.0);
    assert!(v["closure"].as_f64().unwrap() < 1e-9);
}

#[test]
fn same_bytes_on_one_and_two_threads() {
    let d = test_dir("solve-threads");
    let s = scene(
        &d,
        "[room]\nsize = [4.0, 5.0, 3.0]\nreflectance = { floor = 0.2, walls = 0.5, ceiling = 0.7 }\n[[object]]\nbuiltin = \"table\"\nposition = [2.0, 2.5, 0.0]\n[[object]]\nbuiltin = \"chair\"\nposition = [2.0, 3.3, 0.0]\nreflectance = [0.45, 0.3, 0.2]\n[[grid]]\nname = \"workplane\"\nheight = 0.8\ncount = [8, 10]\n[mesh]\npatch_size = 0.5\n",
    );
    for t in ["1", "2"] {
        let out = candela_in(
            &d,
            &[
                "solve",
                &s,
                "-o",
                &format!("grid{t}.csv"),
                "--dump",
                &format!("dump{t}"),
                "--threads",
                t,
            ],
        );
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        let text = String::from_utf8_lossy(&out.stdout).to_string();
        assert!(text.contains("grid workplane (80 points)"), "{text}");
        assert!(text.contains("closure"), "{text}");
    }
    let read = |p: &str| std::fs::read(d.join(p)).unwrap();
    assert_eq!(read("grid1.csv"), read("grid2.csv"));
    for f in ["direct.csv", "radiosity.csv", "mesh.json", "mesh.obj"] {
        assert_eq!(
            read(&format!("dump1/{f}")),
            read(&format!("dump2/{f}")),
            "{f}"
        );
    }
    let grid = String::from_utf8(read("grid1.csv")).unwrap();
    assert!(grid.starts_with("x,y,z,lux\n"));
    assert_eq!(grid.lines().count(), 81);
}

#[test]
fn bad_stop_rule_names_its_column() {
    let d = test_dir("solve-bad-stop");
    let s = scene(&d, "[room]\nsize = [2.0, 2.0, 2.0]\nreflectance = 0.5\n");
    let out = candela_in(&d, &["solve", &s, "--stop", "error:1%,bogus:2"]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("column 10") && err.contains("bogus"), "{err}");
    let out = candela_in(&d, &["solve", &s, "--grid", "nope"]);
    assert_eq!(out.status.code(), Some(2));
}

/// `solve --from DIR` reuses the dumped mesh and direct stage: the same grid and
/// radiosity.csv bytes as the fresh solve, no direct rays, no direct-stage timing; a dump
/// from another mesh (another patch size) or another direct τ is refused with exit 1.
#[test]
fn from_dump_reuses_mesh_and_direct_stage() {
    let d = test_dir("solve-from-dump");
    let room = "[room]\nsize = [4.0, 5.0, 3.0]\nreflectance = { floor = 0.2, walls = 0.5, ceiling = 0.7 }\n[[object]]\nbuiltin = \"table\"\nposition = [2.0, 2.5, 0.0]\n[[grid]]\nname = \"workplane\"\nheight = 0.8\ncount = [8, 10]\n";
    let s = scene(&d, &format!("{room}[mesh]\npatch_size = 0.5\n"));
    let fresh = json(
        &d,
        &["solve", &s, "-o", "fresh.csv", "--dump", "a", "--json"],
    );
    let again = json(
        &d,
        &[
            "solve",
            &s,
            "--from",
            "a",
            "-o",
            "again.csv",
            "--dump",
            "b",
            "--json",
        ],
    );
    assert!(fresh["work"]["direct_rays"].as_u64().unwrap() > 0);
    assert_eq!(again["work"]["direct_rays"], 0);
    assert!(fresh["stage_seconds"].to_string().contains("\"direct\""));
    let text = again["stage_seconds"].to_string();
    assert!(!text.contains("\"direct\""), "{text}");
    assert_eq!(fresh["grids"], again["grids"]);
    let read = |p: &str| std::fs::read(d.join(p)).unwrap();
    assert_eq!(read("fresh.csv"), read("again.csv"));
    for f in ["radiosity.csv", "direct.csv", "mesh.json"] {
        assert_eq!(read(&format!("a/{f}")), read(&format!("b/{f}")), "{f}");
    }
    // Another patch size meshes differently: refused, exit 1, naming the [mesh] settings.
    std::fs::write(
        d.join("other.toml"),
        std::fs::read_to_string(d.join(&s))
            .unwrap()
            .replace("patch_size = 0.5", "patch_size = 0.3"),
    )
    .unwrap();
    let out = candela_in(&d, &["solve", "other.toml", "--from", "a"]);
    assert_eq!(out.status.code(), Some(1));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("fingerprint.json") && err.contains("[mesh] settings"),
        "{err}"
    );
    // The dump's direct light is at the default τ: another one is refused, naming it (the
    // conserving stage, τ = 0, is another one too), and writes no output.
    let from_at = |tau: &str, out: &str| {
        let args = [
            "solve",
            &s,
            "--from",
            "a",
            "--direct-tolerance",
            tau,
            "-o",
            out,
        ];
        candela_in(&d, &args)
    };
    for tau in ["0.3", "0"] {
        let out = from_at(tau, "x.csv");
        assert_eq!(out.status.code(), Some(1), "τ = {tau}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains("direct stage's tolerance"), "{err}");
        assert!(!d.join("x.csv").exists());
    }
    // The same τ given explicitly is the same dump.
    assert_eq!(from_at("0.1", "y.csv").status.code(), Some(0));
    assert_eq!(read("fresh.csv"), read("y.csv"));
}

/// `solve --depfile` lists the photometric file and its TILT file next to the scene.
#[test]
fn depfile_lists_luminaire_and_tilt_files() {
    let d = test_dir("solve-depfile-tilt");
    let ies = fixture("ies/tilt-file.ies");
    let tlt = fixture("ies/tilt-file.tlt");
    std::fs::write(
        d.join("scene.toml"),
        format!(
            "[room]\nsize = [4.0, 5.0, 3.0]\nreflectance = 0.5\n[mesh]\npatch_size = 0.5\n[[luminaire]]\nfile = \"{}\"\nposition = [2.0, 2.5, 2.9]\n",
            ies.display()
        ),
    )
    .unwrap();
    // A depfile needs a target the run writes (issue 13 item 3): here the dump.
    let out = candela_in(
        &d,
        &[
            "solve",
            "scene.toml",
            "--dump",
            "dump",
            "--depfile",
            "out.d",
            "-q",
        ],
    );
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let dep = std::fs::read_to_string(d.join("out.d")).unwrap();
    for f in [
        "scene.toml".to_string(),
        ies.display().to_string(),
        tlt.display().to_string(),
    ] {
        assert!(dep.contains(&f), "{f} missing from\n{dep}");
    }
}

/// The stall seen on the demo room at ρ = 0.95: progressive refinement froze (the same
/// patch picked forever, the unshot flux constant) and never reached `error:1%`. Now it
/// converges within a bounded shot count and agrees with conjugate gradient within 1%.
#[test]
fn progressive_reaches_one_percent_in_the_stiff_furnished_room() {
    let d = test_dir("solve-stiff-progressive");
    let s = scene(
        &d,
        "[room]\nsize = [4.0, 5.0, 3.0]\nreflectance = 0.95\n[[object]]\nbuiltin = \"table\"\nposition = [2.0, 2.5, 0.0]\nreflectance = 0.95\n[[object]]\nbuiltin = \"chair\"\nposition = [2.0, 3.3, 0.0]\nreflectance = 0.95\n[[grid]]\nname = \"workplane\"\nheight = 0.75\ncount = [4, 5]\n[mesh]\npatch_size = 0.3\n",
    );
    let pr = json(
        &d,
        &[
            "solve",
            &s,
            "--solver",
            "progressive",
            "--stop",
            "error:1%,iterations:200000",
            "--json",
        ],
    );
    let cg = json(
        &d,
        &[
            "solve",
            &s,
            "--solver",
            "cg",
            "--stop",
            "error:0.1%",
            "--json",
        ],
    );
    assert_eq!(pr["stop_reason"], "converged", "{pr}");
    assert!(pr["iterations"].as_u64().unwrap() < 200000);
    let avg = |v: &serde_json::Value| v["grids"][0]["average_lux"].as_f64().unwrap();
    let e = (avg(&pr) - avg(&cg)).abs() / avg(&cg);
    assert!(e < 0.01, "{} vs {}: {e}", avg(&pr), avg(&cg));
}

/// `render --dump` and `solve` mesh a scene through one stage, so a render's dump feeds
/// `solve --from` and gives the grid a fresh solve gives.
#[test]
fn render_dump_feeds_solve_from() {
    let d = test_dir("render-dump-feeds-solve");
    let room = "[room]\nsize = [4.0, 5.0, 3.0]\nreflectance = { floor = 0.2, walls = 0.5, ceiling = 0.7 }\n[[object]]\nbuiltin = \"table\"\nposition = [2.0, 2.5, 0.0]\n[[grid]]\nname = \"workplane\"\nheight = 0.8\ncount = [8, 10]\n[camera]\nposition = [3.6, 0.4, 1.7]\nlook_at = [2.0, 2.3, 0.5]\nfov_deg = 60\nsize = [64, 48]\n";
    let s = scene(&d, &format!("{room}[mesh]\npatch_size = 0.5\n"));
    let out = candela_in(&d, &["render", &s, "-o", "r.png", "--dump", "r", "-q"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let from = json(
        &d,
        &["solve", &s, "--from", "r", "-o", "from.csv", "--json"],
    );
    assert_eq!(from["work"]["direct_rays"], 0);
    let fresh = json(&d, &["solve", &s, "-o", "fresh.csv", "--json"]);
    assert_eq!(from["grids"], fresh["grids"]);
}

#[test]
fn tolerance_trades_links_for_accuracy() {
    let d = test_dir("solve-tolerance");
    let s = scene(
        &d,
        "[room]\nsize = [4.0, 5.0, 3.0]\n[[object]]\nbuiltin = \"table\"\nposition = [2.0, 2.5, 0.0]\n[[grid]]\nname = \"work\"\nheight = 0.8\ncount = [8, 10]\n[mesh]\npatch_size = 0.15\n",
    );
    let run = |t: &str| {
        json(
            &d,
            &[
                "solve",
                &s,
                "--solver",
                "hierarchical",
                "--tolerance",
                t,
                "--json",
            ],
        )
    };
    let (coarse, fine, dense) = (
        run("1e-2"),
        run("1e-4"),
        json(&d, &["solve", &s, "--solver", "cg", "--json"]),
    );
    let links = |v: &serde_json::Value| v["work"]["links"].as_u64().unwrap();
    assert!(
        links(&coarse) < links(&fine),
        "{} vs {}",
        links(&coarse),
        links(&fine)
    );
    assert_eq!(links(&dense), 0);
    let avg = |v: &serde_json::Value| v["grids"][0]["average_lux"].as_f64().unwrap();
    for v in [&coarse, &fine] {
        let e = (avg(v) / avg(&dense) - 1.0).abs();
        assert!(e < 5e-3, "{} vs {}", avg(v), avg(&dense));
    }
    assert!((avg(&fine) - avg(&dense)).abs() <= (avg(&coarse) - avg(&dense)).abs() + 1e-9);
    let bad = candela_in(&d, &["solve", &s, "--tolerance", "nan"]);
    assert_eq!(bad.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&bad.stderr).contains("--tolerance"));
}

#[test]
fn solve_dump_feeds_render_from() {
    let d = test_dir("solve-dump-feeds-render");
    let room = "[room]\nsize = [4.0, 5.0, 3.0]\nreflectance = { floor = 0.0, walls = 0.5, ceiling = 0.7 }\n[[object]]\nbuiltin = \"table\"\nposition = [2.0, 2.5, 0.0]\n[camera]\nposition = [3.6, 0.4, 1.7]\nlook_at = [2.0, 2.3, 0.5]\nfov_deg = 60\nsize = [64, 48]\n";
    let s = scene(&d, &format!("{room}[mesh]\npatch_size = 0.5\n"));
    let ok = |args: &[&str]| {
        let out = candela_in(&d, args);
        assert!(
            out.status.success(),
            "{args:?}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
    };
    // The same solve twice, once dumped by each command (a black floor: its illuminance
    // comes from direct.csv).
    ok(&["solve", &s, "--stop", "error:0.01%", "--dump", "s"]);
    ok(&[
        "render",
        &s,
        "--stop",
        "error:0.01%",
        "-o",
        "r.png",
        "--dump",
        "r",
        "-q",
    ]);
    for (out, from) in [("from-s.png", "s"), ("from-r.png", "r")] {
        ok(&["render", &s, "--from", from, "-o", out, "-q"]);
    }
    for (out, from) in [("fc-s.png", "s"), ("fc-r.png", "r")] {
        let args = [
            "render",
            &s,
            "--from",
            from,
            "-o",
            out,
            "--false-color",
            "illuminance",
            "-q",
        ];
        ok(&args);
    }
    let read = |f: &str| std::fs::read(d.join(f)).unwrap();
    assert_eq!(read("from-s.png"), read("from-r.png"));
    assert_eq!(read("fc-s.png"), read("fc-r.png"));
    // A solve dump whose radiosity.csv is cut short names the file and the line.
    let text = std::fs::read_to_string(d.join("s/radiosity.csv")).unwrap();
    let cut: String = text.lines().take(3).map(|l| format!("{l}\n")).collect();
    std::fs::write(d.join("s/radiosity.csv"), cut).unwrap();
    let bad = candela_in(&d, &["render", &s, "--from", "s", "-o", "bad.png", "-q"]);
    assert_eq!(bad.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&bad.stderr).contains("radiosity.csv"));
    assert!(!d.join("bad.png").exists());
}
