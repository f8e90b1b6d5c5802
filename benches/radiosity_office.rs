//! The open-plan office of issue 9 (fixtures/scenes/office.toml: 24 × 16 × 3 m, 40
//! luminaires, a table and a chair under each, a work-plane grid every 0.25 m), and the
//! same array pattern grown to other luminaire counts: seconds per stage (wall, and the
//! process's CPU seconds, which say more on a loaded machine), rays, samples, links, peak
//! memory, and the error of the patches' direct light and of the work plane against a
//! converged reference of the same mesh, at several direct-stage tolerances.
//!
//! `CANDELA_BENCH=office cargo bench --bench radiosity`, with
//!
//! * `CANDELA_BENCH_TOLERANCES=0.3,0.1,0.03` (the default): the direct stage's τ
//!   (`--direct-tolerance`); the hierarchy and the grids run at their default `--tolerance`
//!   1e-3 and the stop rule at the CLI's `error:1%`, as `candela solve` does;
//! * `CANDELA_BENCH_CASES=1:0.25,10:0.25,40:0.25,100:0.25,40:0.5,40:0.125` (the default):
//!   luminaires and `[mesh] patch_size` per case. 40 luminaires is the office file itself;
//!   other counts build the same 3.0 m × 3.2 m cells (each with its table and chair) on
//!   ⌈√(1.5 n)⌉ columns, the room grown to fit;
//! * `CANDELA_BENCH_REF=0.01,3e-4` (the default): the reference's direct τ and hierarchy
//!   (and grid) tolerance, stopped at `error:0.01%`; `none` skips it and the errors;
//! * `CANDELA_BENCH_REF_CHECK=3e-3,1e-4` (the default): on the first case only, a tighter
//!   reference, and how far the reference is from it; `none` skips it.
//!
//! Why that reference: τ = 1e-6 for the direct stage (this bench's earlier reference) is
//! not affordable at 100 luminaires. The work plane's direct part does not depend on the
//! direct stage's τ at all (grid points take the budgeted point rule at the hierarchy's
//! tolerance, README "Error against run time"), so the direct τ reaches the work plane only
//! through the interreflected part; τ = 0.01 is 3× below the tightest τ measured and the
//! hierarchy at 3e-4 is 3× below its default. On the smallest case (1 luminaire, a 6 ×
//! 3.2 m room, 4,729 patches at 0.25 m) the reference is 2.2e-3 (area-weighted) from the
//! tighter one in the patches' direct light, 9.1e-4 RMS and 2.9e-3 at the worst point on
//! the work plane, where τ = 0.03 is 1.0e-2, 3.0e-3 and 8.3e-3 from the reference: the
//! reference's own error is a quarter to a third of the smallest measured against it.
//!
//! Each case also has a `floor` row: the reference's direct stage with the hierarchy and
//! grids at their default, the part of the work plane's error that no direct τ removes (on
//! that room 2.5e-3 RMS, as much as τ = 0.1 and 0.03 show; on 10 luminaires 1.1e-3 against
//! 1.2e-3 at τ = 0.1 and 0.03). A `ref` row gives the reference's own cost.
//!
//! Cost: the direct stage grows faster than patches + luminaires (not analysed; every
//! luminaire of the open room reaches every patch, so the pairs grow as their product): at
//! τ = 0.3 over 1/10/40/100 luminaires at 0.25 m the least-squares exponent is 1.5 in CPU
//! seconds (the 1-luminaire room's 0.1 s is at the 10 ms tick's resolution) and 1.7 in
//! shadow rays; at τ = 0.1 over 1/10/40, 1.4 and 1.7 (measured 2026-12-22). The reference is most of each case's cost (614 of 1,070 CPU s for 100
//! luminaires at 0.5 m). Measured per case (CPU seconds, all its runs): 35 for 1
//! luminaire with the reference check, 112 for 10, 270 for the office at 0.5 m, 1,070 for
//! 100 luminaires at 0.5 m; each halving of the patch size cost 1.7-2.0× at τ = 0.3. So
//! the default cases take an estimated 3,800 CPU s, about 32 min on 2 idle cores (1,970
//! of it for 100 luminaires at 0.25 m, 920 for the office at 0.125 m); without `40:0.125`
//! about 24 min. Peak memory stays small: at τ = 0.3 1.5 GB for 100 luminaires at 0.25 m
//! (379,583 patches, 4.7 M links) and 1.0 GB for the office at 0.125 m (330,512 patches,
//! 2.0 M links); 1.8 GB for the reference of 100 luminaires at 0.5 m (183,043 patches,
//! 11.9 M links).
//!
//! Peak memory is the process's VmHWM, reset (`/proc/self/clear_refs`) before each run, so
//! it is that run's peak over what the process already held (the mesh, the earlier runs'
//! results); the measured runs go before the reference so that its larger peak does not
//! show in theirs (the reset also resets what `/usr/bin/time` reports as the maximum
//! resident size: the process's peak is the largest of the rows'). At the end: a Markdown
//! table, and the least-squares exponent of the direct stage's time and rays against
//! patches + luminaires over the cases that share the first case's patch size.

use std::path::Path;
use std::time::Instant;

use candela::radiosity::grid::{GridValue, illuminance_with};
use candela::radiosity::hierarchy::DEFAULT_TOLERANCE;
use candela::radiosity::{
    Direct, Geometry, Luminaire, SolveOptions, StopRule, direct_within, solve,
};
use glam::DVec3;

/// The scene text for `count` luminaires on the office's array pattern (3.0 m by 3.2 m
/// cells, each with its table and chair), the room grown to fit.
fn office_text(count: usize, dir: &Path) -> String {
    if count == 40 {
        return std::fs::read_to_string(dir.join("office.toml")).unwrap();
    }
    let cols = ((count as f64 * 1.5).sqrt().ceil() as usize).max(1);
    let rows = count.div_ceil(cols);
    let ldt = "../corpus/ldt/eulumdat-luminance__sample_01_isym1.ldt";
    let mut s = format!(
        "[room]\nsize = [{}, {}, 3.0]\nreflectance = {{ floor = 0.2, walls = 0.5, ceiling = 0.8 }}\n",
        3.0 * cols as f64,
        3.2 * rows as f64
    );
    for k in 0..count {
        let (i, j) = (k % cols, k / cols);
        let (x, y) = (1.5 + 3.0 * i as f64, 1.6 + 3.2 * j as f64);
        s += &format!("\n[[luminaire]]\nfile = \"{ldt}\"\nposition = [{x}, {y}, 2.95]\n");
        s += &format!(
            "\n[[object]]\nbuiltin = \"table\"\nname = \"table-{j}-{i}\"\nposition = [{x}, {y}, 0.0]\nreflectance = 0.5\n"
        );
        s += &format!(
            "\n[[object]]\nbuiltin = \"chair\"\nname = \"chair-{j}-{i}\"\nposition = [{x}, {}, 0.0]\nrotation_deg = [0, 0, 180]\nreflectance = 0.35\n",
            y - 0.8
        );
    }
    s + "\n[[grid]]\nname = \"workplane\"\nheight = 0.75\nspacing = 0.25\n"
}

fn env_list(name: &str, default: &str) -> Vec<String> {
    std::env::var(name)
        .unwrap_or_else(|_| default.into())
        .split(',')
        .map(|s| s.trim().to_string())
        .filter(|s| !s.is_empty())
        .collect()
}

/// A (direct τ, hierarchy τ) pair from an env var, or `None` for `none`.
fn env_pair(name: &str, default: &str) -> Option<(f64, f64)> {
    let v: Vec<f64> = env_list(name, default)
        .iter()
        .filter_map(|s| s.parse().ok())
        .collect();
    (v.len() == 2).then(|| (v[0], v[1]))
}

/// This process's CPU seconds, all threads, user + system (`/proc/self/stat`, in the
/// kernel's 100 Hz ticks).
fn cpu_s() -> f64 {
    let stat = std::fs::read_to_string("/proc/self/stat").unwrap_or_default();
    let after = stat.rsplit(')').next().unwrap_or("");
    let f: Vec<f64> = after
        .split_whitespace()
        .map(|x| x.parse().unwrap_or(0.0))
        .collect();
    // Fields 14 and 15 of stat(5) are utime and stime; `after` starts at field 3.
    f.get(11)
        .zip(f.get(12))
        .map_or(0.0, |(u, s)| (u + s) / 100.0)
}

/// Reset the process's peak resident size to its current size (Linux ≥ 4.0), so that the
/// next VmHWM reading is the next run's own peak.
fn reset_peak() {
    let _ = std::fs::write("/proc/self/clear_refs", "5");
}

/// Wall and CPU seconds of `f`.
fn timed<T>(f: impl FnOnce() -> T) -> (T, f64, f64) {
    let (t, c) = (Instant::now(), cpu_s());
    let out = f();
    (out, t.elapsed().as_secs_f64(), cpu_s() - c)
}

/// One case's scene, meshed: everything the runs at each tolerance share.
struct Setup {
    luminaires: Vec<Luminaire>,
    points: Vec<DVec3>,
    normal: DVec3,
    geom: Geometry,
    rho: Vec<[f64; 3]>,
    mesh_s: f64,
    mesh_cpu: f64,
}

fn setup(count: usize, patch_m: f64, dir: &Path) -> Setup {
    let text = office_text(count, dir) + &format!("\n[mesh]\npatch_size = {patch_m}\n");
    let scene = candela::scene::Scene::from_str(&text, dir).unwrap();
    let (mut files, mut warnings) = (Vec::new(), Vec::new());
    let luminaires: Vec<Luminaire> =
        candela::pipeline::stages::load_luminaires(&scene, &mut files, &mut warnings)
            .unwrap()
            .into_iter()
            .map(|(_, _, l)| l)
            .collect();
    let grid = &scene.grids[0];
    let points = grid.points();
    let extra = candela::pipeline::stages::occlusion_points(&scene, true);
    let ((geom, rho), mesh_s, mesh_cpu) = timed(|| {
        let mesh = candela::pipeline::mesh_stage::mesh_scene(&scene, &luminaires, &extra).unwrap();
        let geom = candela::pipeline::stages::geometry(&mesh, &extra, &scene);
        let rho: Vec<[f64; 3]> = mesh.patches.iter().map(|p| p.reflectance).collect();
        (geom, rho)
    });
    Setup {
        luminaires,
        points,
        normal: grid.normal(),
        geom,
        rho,
        mesh_s,
        mesh_cpu,
    }
}

/// One solve: its results and what it cost.
struct Run {
    direct: Direct,
    values: Vec<GridValue>,
    /// Wall seconds: direct, interreflection, grids.
    wall_s: [f64; 3],
    /// CPU seconds: direct, and the three stages together.
    direct_cpu: f64,
    cpu: f64,
    links: u64,
    peak_mb: f64,
    /// Lost direct flux, its stated round-off, and the closure as reported, over emitted.
    balance: (f64, f64, f64),
}

/// The direct stage at `direct_tau`, the interreflection (hierarchy at `tau`, stopped by
/// `stop`) and the work plane (at `tau`), as `candela solve` runs them.
fn run(s: &Setup, direct_tau: f64, tau: f64, stop: &str, vm_hwm_mb: fn() -> f64) -> Run {
    reset_peak();
    let (direct, wall, cpu) = timed(|| direct_within(&s.geom, &s.luminaires, direct_tau));
    after_direct(s, direct, (wall, cpu), tau, stop, vm_hwm_mb)
}

/// The interreflection and the work plane on `direct`, whose stage took `(wall, cpu)` s.
fn after_direct(
    s: &Setup,
    direct: Direct,
    (d_wall, d_cpu): (f64, f64),
    tau: f64,
    stop: &str,
    vm_hwm_mb: fn() -> f64,
) -> Run {
    let opts = SolveOptions {
        hierarchy_tolerance: tau,
        stop: StopRule::parse(stop).unwrap(),
        ..Default::default()
    };
    let (r, i_wall, i_cpu) = timed(|| solve(&s.geom, &s.rho, &direct, &opts, None).unwrap());
    let ((values, _), g_wall, g_cpu) =
        timed(|| illuminance_with(&s.geom, &s.luminaires, &r, &s.points, s.normal, tau));
    let b = r.balance;
    Run {
        direct,
        values,
        wall_s: [d_wall, i_wall, g_wall],
        direct_cpu: d_cpu,
        cpu: d_cpu + i_cpu + g_cpu,
        links: r.work.links,
        peak_mb: vm_hwm_mb(),
        balance: (
            b.lost_direct_lm / b.emitted_lm,
            b.direct_roundoff_lm / b.emitted_lm,
            b.reported().closure(),
        ),
    }
}

/// Work-plane RMS and worst relative error against the reference, over points outside
/// furniture.
fn grid_error(got: &[GridValue], reference: &[GridValue]) -> (f64, f64) {
    let (mut sq, mut worst, mut n) = (0.0, 0.0f64, 0usize);
    for (g, r) in got.iter().zip(reference) {
        if r.inside || r.lux <= 0.0 {
            continue;
        }
        let e = g.lux / r.lux - 1.0;
        sq += e * e;
        worst = worst.max(e.abs());
        n += 1;
    }
    ((sq / n.max(1) as f64).sqrt(), worst)
}

/// Area-weighted mean relative error of the patches' direct illuminance.
fn direct_error(g: &Geometry, got: &[f64], reference: &[f64]) -> f64 {
    let (mut num, mut den) = (0.0, 0.0);
    for i in 0..g.len() {
        num += (got[i] - reference[i]).abs() * g.areas_m2[i];
        den += reference[i] * g.areas_m2[i];
    }
    num / den
}

/// (direct error, work-plane RMS, work-plane worst) of `r` against `reference`.
fn errors(g: &Geometry, r: &Run, reference: &Run) -> (f64, f64, f64) {
    let (rms, worst) = grid_error(&r.values, &reference.values);
    (
        direct_error(g, &r.direct.lux, &reference.direct.lux),
        rms,
        worst,
    )
}

/// What a row measured.
#[derive(Clone, Copy, PartialEq)]
enum Kind {
    /// The direct stage at this τ, the rest at the defaults.
    Tau(f64),
    /// The reference's direct stage with the hierarchy and grids at their default: the
    /// work plane's error that is not the direct stage's.
    Floor,
    /// The reference itself (its cost; no errors).
    Reference,
}

impl std::fmt::Display for Kind {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Kind::Tau(t) => write!(f, "{t}"),
            Kind::Floor => f.write_str("floor"),
            Kind::Reference => f.write_str("ref"),
        }
    }
}

/// One row of the results: a case at one tolerance.
struct Row {
    luminaires: usize,
    patch_m: f64,
    patches: usize,
    kind: Kind,
    mesh_s: f64,
    run: Run,
    errors: Option<(f64, f64, f64)>,
}

const HEADER: [&str; 17] = [
    "lums",
    "patch_m",
    "patches",
    "tau",
    "mesh_s",
    "direct_s",
    "interr_s",
    "grid_s",
    "cpu_s",
    "direct_cpu",
    "d_rays",
    "d_samples",
    "links",
    "peak_MB",
    "d_err",
    "wp_rms",
    "wp_worst",
];

fn cells(r: &Row) -> [String; 17] {
    let [d, i, g] = r.run.wall_s;
    let e = |k: usize| {
        r.errors
            .map(|e| format!("{:.2e}", [e.0, e.1, e.2][k]))
            .unwrap_or_else(|| "–".into())
    };
    [
        r.luminaires.to_string(),
        r.patch_m.to_string(),
        r.patches.to_string(),
        r.kind.to_string(),
        format!("{:.2}", r.mesh_s),
        format!("{d:.2}"),
        format!("{i:.2}"),
        format!("{g:.2}"),
        format!("{:.1}", r.run.cpu),
        format!("{:.1}", r.run.direct_cpu),
        r.run.direct.rays.to_string(),
        r.run.direct.samples.to_string(),
        r.run.links.to_string(),
        format!("{:.0}", r.run.peak_mb),
        e(0),
        e(1),
        e(2),
    ]
}

fn print_line(c: &[String]) {
    let widths = [4, 7, 7, 6, 7, 8, 8, 7, 7, 10, 11, 11, 9, 8, 9, 9, 9];
    let line: Vec<String> = c
        .iter()
        .zip(widths)
        .map(|(s, w)| format!("{s:>w$}"))
        .collect();
    println!("{}", line.join(" "));
}

fn print_markdown(rows: &[Row]) {
    println!(
        "\n(direct τ `floor`: the reference's direct stage with the hierarchy and grids at {DEFAULT_TOLERANCE}, the work plane's error that is not the direct stage's; `ref`: the reference's own cost)"
    );
    println!(
        "\n| luminaires | patch m | patches | direct τ | mesh s | direct s | interr. s | grids s | CPU s (3 stages) | direct CPU s | direct rays | samples | links | peak MB | patch direct err | work plane RMS | work plane worst |"
    );
    println!("|{}", "---|".repeat(17));
    for r in rows {
        println!("| {} |", cells(r).join(" | "));
    }
}

/// Least-squares slope of `ln y` on `ln x`.
fn log_slope(pts: &[(f64, f64)]) -> f64 {
    let l: Vec<(f64, f64)> = pts
        .iter()
        .map(|&(x, y)| (x.ln(), y.max(1e-9).ln()))
        .collect();
    let n = l.len() as f64;
    let mx = l.iter().map(|p| p.0).sum::<f64>() / n;
    let my = l.iter().map(|p| p.1).sum::<f64>() / n;
    l.iter().map(|p| (p.0 - mx) * (p.1 - my)).sum::<f64>()
        / l.iter().map(|p| (p.0 - mx).powi(2)).sum::<f64>()
}

/// The direct stage's scaling exponents (wall, CPU, rays against patches + luminaires)
/// per tolerance, over the rows at the first row's patch size.
fn print_scaling(rows: &[Row], taus: &[f64]) {
    let Some(first) = rows.first() else { return };
    for &tau in taus {
        let same: Vec<&Row> = rows
            .iter()
            .filter(|r| r.patch_m == first.patch_m && r.kind == Kind::Tau(tau))
            .collect();
        if same.len() < 2 {
            continue;
        }
        let n = |r: &Row| (r.patches + r.luminaires) as f64;
        let fit = |y: &dyn Fn(&Row) -> f64| {
            log_slope(&same.iter().map(|r| (n(r), y(r))).collect::<Vec<_>>())
        };
        println!(
            "direct stage at τ = {tau} against patches + luminaires ({} cases at {} m): time exponent {:.2} (wall), {:.2} (CPU); rays exponent {:.2}",
            same.len(),
            first.patch_m,
            fit(&|r| r.run.wall_s[0]),
            fit(&|r| r.run.direct_cpu),
            fit(&|r| r.run.direct.rays as f64)
        );
    }
}

fn print_run(label: &str, s: &Setup, r: &Run) {
    println!(
        "     {label}: direct {:.1} s ({:.1} CPU), {} rays, {} samples; {} links; interreflection {:.1} s, grids {:.1} s; {:.1} CPU s; peak {:.0} MB; lost direct {:.2e} (stated {:.2e}), closure {:.1e}; {} patches",
        r.wall_s[0],
        r.direct_cpu,
        r.direct.rays,
        r.direct.samples,
        r.links,
        r.wall_s[1],
        r.wall_s[2],
        r.cpu,
        r.peak_mb,
        r.balance.0,
        r.balance.1,
        r.balance.2,
        s.geom.len()
    );
}

/// How far the reference is from a tighter one.
fn check_reference(s: &Setup, reference: &Run, tighter: (f64, f64), vm_hwm_mb: fn() -> f64) {
    let t = run(s, tighter.0, tighter.1, "error:0.001%", vm_hwm_mb);
    print_run(
        &format!(
            "tighter reference (direct {}, hierarchy {})",
            tighter.0, tighter.1
        ),
        s,
        &t,
    );
    let (d, rms, worst) = errors(&s.geom, reference, &t);
    println!(
        "     the reference against the tighter one: patch direct {d:.2e}, work plane RMS {rms:.2e}, worst {worst:.2e}"
    );
}

/// The runs of one case, at each τ, then the floor and the reference (when there is one),
/// with their errors against the reference.
fn case_rows(
    s: &Setup,
    (luminaires, patch_m): (usize, f64),
    taus: &[f64],
    reference: Option<(f64, f64)>,
    check: Option<(f64, f64)>,
    vm_hwm_mb: fn() -> f64,
) -> Vec<Row> {
    let mut runs: Vec<(Run, Kind)> = taus
        .iter()
        .map(|&tau| {
            let r = run(s, tau, DEFAULT_TOLERANCE, "error:1%", vm_hwm_mb);
            print_run(&format!("τ = {tau}"), s, &r);
            (r, Kind::Tau(tau))
        })
        .collect();
    let refr = reference.map(|(d, h)| {
        let r = run(s, d, h, "error:0.01%", vm_hwm_mb);
        print_run("reference", s, &r);
        r
    });
    if let (Some(tighter), Some(refr)) = (check, &refr) {
        check_reference(s, refr, tighter, vm_hwm_mb);
    }
    if let Some(rf) = &refr {
        reset_peak();
        let t = (rf.wall_s[0], rf.direct_cpu);
        let direct = rf.direct.clone();
        let r = after_direct(s, direct, t, DEFAULT_TOLERANCE, "error:1%", vm_hwm_mb);
        print_run(
            "floor: the reference's direct stage, hierarchy at its default",
            s,
            &r,
        );
        runs.push((r, Kind::Floor));
    }
    let mut rows: Vec<Row> = runs
        .into_iter()
        .map(|(run, kind)| Row {
            luminaires,
            patch_m,
            patches: s.geom.len(),
            kind,
            mesh_s: s.mesh_s,
            errors: refr.as_ref().map(|rf| errors(&s.geom, &run, rf)),
            run,
        })
        .collect();
    rows.extend(refr.map(|run| Row {
        luminaires,
        patch_m,
        patches: s.geom.len(),
        kind: Kind::Reference,
        mesh_s: s.mesh_s,
        errors: None,
        run,
    }));
    for r in &rows {
        print_line(&cells(r));
    }
    rows
}

pub fn run_all(vm_hwm_mb: fn() -> f64) {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("fixtures/scenes");
    let taus: Vec<f64> = env_list("CANDELA_BENCH_TOLERANCES", "0.3,0.1,0.03")
        .iter()
        .filter_map(|s| s.parse().ok())
        .collect();
    let cases: Vec<(usize, f64)> = env_list(
        "CANDELA_BENCH_CASES",
        "1:0.25,10:0.25,40:0.25,100:0.25,40:0.5,40:0.125",
    )
    .iter()
    .filter_map(|c| {
        let (n, p) = c.split_once(':')?;
        Some((n.parse().ok()?, p.parse().ok()?))
    })
    .collect();
    let reference = env_pair("CANDELA_BENCH_REF", "0.01,3e-4");
    let check = env_pair("CANDELA_BENCH_REF_CHECK", "3e-3,1e-4");
    println!(
        "threads: {}; hierarchy and grids at {DEFAULT_TOLERANCE}, stop error:1%; reference (direct τ, hierarchy τ): {reference:?}",
        rayon::current_num_threads()
    );
    print_line(&HEADER.map(String::from));
    let mut rows = Vec::new();
    for (k, &(count, patch_m)) in cases.iter().enumerate() {
        let s = setup(count, patch_m, &dir);
        println!(
            "     {count} luminaires, patch {patch_m} m: {} patches, {} grid points, mesh {:.1} s ({:.1} CPU)",
            s.geom.len(),
            s.points.len(),
            s.mesh_s,
            s.mesh_cpu
        );
        let check = check.filter(|_| k == 0);
        rows.extend(case_rows(
            &s,
            (count, patch_m),
            &taus,
            reference,
            check,
            vm_hwm_mb,
        ));
    }
    print_markdown(&rows);
    print_scaling(&rows, &taus);
}
