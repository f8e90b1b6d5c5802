//! What the Radiance comparisons share (tests/radiance/ and benches/radiance.rs): finding
//! and running Radiance, the scenes of issue 15, and candela's answer on the same scene.
#![allow(dead_code)]

use std::io::Write as _;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::sync::Arc;

use candela::mesh::Mesh;
use candela::photometry::{Distribution, LuminaireInfo, Symmetry, dump};
use candela::radiance::{ExportOptions, export_scene, lux_of_rgb};
use candela::radiosity::direct::illuminance_at;
use candela::radiosity::grid::{GridValue, illuminance_with, inside_solid};
use candela::radiosity::monte_carlo::{PathOptions, PathTracer, PointEstimate};
use candela::radiosity::{
    Geometry, Luminaire, Radiosity, SolveOptions, Solver, StopRule, direct, solve,
};
use candela::scene::Scene;
use glam::DVec3;

/// The Radiance binaries and library folder.
pub struct Radiance {
    bin: Option<PathBuf>,
    lib: Option<PathBuf>,
}

fn on_path(prog: &str) -> Option<PathBuf> {
    let path = std::env::var_os("PATH")?;
    std::env::split_paths(&path)
        .map(|d| d.join(prog))
        .find(|p| p.is_file())
}

impl Radiance {
    /// `rtrace` on PATH (its `lib/` beside `bin/`, or RAYPATH as set), else the pyradiance
    /// wheel's; `Err` says why neither is there.
    pub fn find() -> Result<Radiance, String> {
        if let Some(rtrace) = on_path("rtrace") {
            let bin = rtrace.parent().map(Path::to_path_buf);
            let lib = bin
                .as_ref()
                .and_then(|b| b.parent())
                .map(|p| p.join("lib"))
                .filter(|l| l.join("source.cal").is_file());
            return Ok(Radiance { bin, lib });
        }
        let out = Command::new("python3")
            .args([
                "-c",
                "import pyradiance,os;print(os.path.dirname(pyradiance.__file__))",
            ])
            .output()
            .map_err(|e| format!("rtrace is not on PATH and python3 cannot run: {e}"))?;
        if !out.status.success() {
            return Err("rtrace is not on PATH and pyradiance is not installed \
                        (pip install pyradiance==1.3.1)"
                .into());
        }
        let dir = PathBuf::from(String::from_utf8_lossy(&out.stdout).trim());
        if !dir.join("bin").join("rtrace").is_file() {
            return Err(format!("no rtrace in {}", dir.join("bin").display()));
        }
        Ok(Radiance {
            bin: Some(dir.join("bin")),
            lib: Some(dir.join("lib")),
        })
    }

    /// A Radiance command run in `dir`, with PATH and RAYPATH set.
    pub fn command(&self, dir: &Path, prog: &str) -> Command {
        let mut c = match &self.bin {
            Some(b) => Command::new(b.join(prog)),
            None => Command::new(prog),
        };
        c.current_dir(dir);
        if let Some(b) = &self.bin {
            let mut paths = vec![b.clone()];
            if let Some(p) = std::env::var_os("PATH") {
                paths.extend(std::env::split_paths(&p));
            }
            c.env("PATH", std::env::join_paths(paths).unwrap());
        }
        if let Some(l) = &self.lib {
            c.env("RAYPATH", format!(".:{}", l.display()));
        }
        c
    }

    /// Run `prog args` in `dir` with `stdin`, and return its stdout (panics with stderr on
    /// failure).
    pub fn run(&self, dir: &Path, prog: &str, args: &[&str], stdin: &str) -> String {
        String::from_utf8(self.run_bytes(dir, prog, args, stdin)).unwrap()
    }

    /// [`Radiance::run`] for binary output (an octree).
    pub fn run_bytes(&self, dir: &Path, prog: &str, args: &[&str], stdin: &str) -> Vec<u8> {
        let mut child = self
            .command(dir, prog)
            .args(args)
            .stdin(Stdio::piped())
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .unwrap_or_else(|e| panic!("cannot run {prog}: {e}"));
        let mut input = child.stdin.take().unwrap();
        let text = stdin.to_string();
        let writer = std::thread::spawn(move || {
            let _ = input.write_all(text.as_bytes());
        });
        let out = child.wait_with_output().unwrap();
        writer.join().unwrap();
        assert!(
            out.status.success(),
            "{prog} {args:?} failed: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        out.stdout
    }

    /// `oconv FILES > scene.oct` in `dir`.
    pub fn oconv(&self, dir: &Path, files: &[&str]) {
        let oct = self.run_bytes(dir, "oconv", files, "");
        std::fs::write(dir.join("scene.oct"), oct).unwrap();
    }

    /// `rtrace -h -I OPTIONS scene.oct` at `points` (normal `normal`), in lx. `warmup`
    /// points run first and are dropped: with `-u+` they move the random sequence, which
    /// is how two "seeds" are had (rtrace has no seed option).
    pub fn lux(
        &self,
        dir: &Path,
        options: &[&str],
        points: &[DVec3],
        normal: DVec3,
        warmup: usize,
    ) -> Vec<f64> {
        let mut pts = String::new();
        let c = points.first().copied().unwrap_or(DVec3::ONE);
        for _ in 0..warmup {
            pts.push_str(&format!("{} {} {} {} {} {}\n", c.x, c.y, c.z, 0, 0, 1));
        }
        pts.push_str(&candela::radiance::scene::points_text(points, normal));
        let mut args = vec!["-h", "-I"];
        args.extend_from_slice(options);
        args.push("scene.oct");
        let out = self.run(dir, "rtrace", &args, &pts);
        let v: Vec<f64> = out
            .lines()
            .filter(|l| !l.trim().is_empty())
            .map(|l| {
                let x: Vec<f64> = l.split_whitespace().map(|t| t.parse().unwrap()).collect();
                lux_of_rgb([x[0], x[1], x[2]])
            })
            .collect();
        assert_eq!(v.len(), points.len() + warmup, "rtrace output: {out}");
        v[warmup..].to_vec()
    }
}

/// Direct light only, as the issue compares it.
pub const DIRECT: &[&str] = &[
    "-ab", "0", "-dj", "0", "-ds", "0.01", "-dt", "0", "-dc", "1",
];
/// Direct light with each source sampled once at its centre: the far-field (point-source)
/// law that candela applies beyond five opening sizes. With `-ds 0.01` rtrace averages the
/// distribution over the opening's angular size, 1.5 % off at 4 m at a sharp kink of a
/// 0.27 m opening's table.
pub const FAR_FIELD: &[&str] = &["-ab", "0", "-dj", "0", "-ds", "0", "-dt", "0", "-dc", "1"];
/// The coarse interreflection run of the tests. Correlated sampling (`-u-`) makes a run
/// repeatable: the same points give the same answer on every machine with the same
/// rtrace, so a test cannot pass or fail by the draw (with `-u+` a CI run drew the
/// furnished office's mean 3σ low and failed). A different warm-up count before the points
/// starts them at another place in the sequence: an independent estimate.
pub const COARSE: &[&str] = &[
    "-u-", "-ab", "6", "-ad", "256", "-as", "0", "-aa", "0", "-lw", "1e-4", "-dj", "0", "-ds",
    "0.01", "-dt", "0", "-dc", "1",
];
/// The high-quality run of the benchmark.
pub const FINE: &[&str] = &[
    "-u+", "-ab", "8", "-ad", "2048", "-as", "0", "-aa", "0", "-lw", "1e-5", "-dj", "0", "-ds",
    "0.01", "-dt", "0", "-dc", "1",
];

/// A fixture path as a TOML string.
pub fn fixture(rel: &str) -> String {
    let p = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("fixtures")
        .join(rel);
    p.display().to_string()
}

/// An isotropic point source of `cd` candela, written as a JSON dump into `dir`.
pub fn isotropic(dir: &Path, cd: f64) -> String {
    let d = Distribution::new(
        vec![0.0],
        vec![0.0, 90.0, 180.0],
        vec![cd; 3],
        Symmetry::Rotational,
        LuminaireInfo::named("isotropic"),
    )
    .unwrap();
    let p = dir.join("isotropic.json");
    std::fs::write(&p, dump::to_json(&d)).unwrap();
    p.display().to_string()
}

/// A closed OBJ box from `lo` to `hi` (faces counter-clockwise seen from outside).
pub fn obj_box(dir: &Path, name: &str, lo: DVec3, hi: DVec3) -> String {
    let v = |i: usize| {
        DVec3::new(
            if i & 1 == 0 { lo.x } else { hi.x },
            if i & 2 == 0 { lo.y } else { hi.y },
            if i & 4 == 0 { lo.z } else { hi.z },
        )
    };
    let mut s = String::new();
    for i in 0..8 {
        let p = v(i);
        s.push_str(&format!("v {} {} {}\n", p.x, p.y, p.z));
    }
    // 1-based: x bit 1, y bit 2, z bit 4.
    for f in [
        [1, 3, 4, 2],
        [5, 6, 8, 7],
        [1, 2, 6, 5],
        [3, 7, 8, 4],
        [1, 5, 7, 3],
        [2, 4, 8, 6],
    ] {
        s.push_str(&format!("f {} {} {} {}\n", f[0], f[1], f[2], f[3]));
    }
    let p = dir.join(format!("{name}.obj"));
    std::fs::write(&p, s).unwrap();
    p.display().to_string()
}

/// The scenes of issue 15's table.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Case {
    /// 6 x 6 x 3 m, 0.2 / 0.5 / 0.8, an isotropic point source.
    EmptyRoom,
    /// The same with a 2 x 2 x 0.75 m block (0.4).
    Block,
    /// The same with a floating 2 x 2 x 0.03 m plate.
    Plate,
    /// The same with one table and one chair.
    TableChair,
    /// 12 x 9 x 2.8 m, three wall washers.
    OfficeWashers,
    /// The same room, 16 luminaires of three kinds, no furniture.
    Office,
    /// The same with 6 desks and 6 chairs between the luminaire columns.
    FurnishedOffice,
    /// The same with the 6 desks and 6 chairs centred under the luminaire columns
    /// (x = 4.5, 7.5) and rows, as issue 15's office had them: sources and receivers share
    /// x and y with the furniture's patch edges (a chair seat's middle edge, a desk's).
    AlignedOffice,
    /// The furnished office reduced for a debug-build test: 6 x 4.5 x 2.8 m, four rotated
    /// downlights and the asymmetric luminaire, two desks under downlights and their
    /// chairs.
    SmallFurnished,
}

impl Case {
    /// Every case, in the table's order.
    pub const ALL: [Case; 9] = [
        Case::EmptyRoom,
        Case::Block,
        Case::Plate,
        Case::TableChair,
        Case::OfficeWashers,
        Case::Office,
        Case::FurnishedOffice,
        Case::AlignedOffice,
        Case::SmallFurnished,
    ];

    /// The table's row label.
    pub fn label(self) -> &'static str {
        match self {
            Case::EmptyRoom => "6x6x3 m empty room, isotropic point",
            Case::Block => "  + 2x2x0.75 m block (0.4)",
            Case::Plate => "  + floating 2x2x0.03 m plate",
            Case::TableChair => "  + one table and one chair",
            Case::OfficeWashers => "12x9x2.8 m room, 3 wall washers",
            Case::Office => "  16 luminaires, no furniture",
            Case::FurnishedOffice => "  16 luminaires, 6 desks, 6 chairs",
            Case::AlignedOffice => "  the same, under the luminaires",
            Case::SmallFurnished => "6x4.5x2.8 m, 5 luminaires, 2 desks",
        }
    }

    fn office(self) -> bool {
        matches!(
            self,
            Case::OfficeWashers | Case::Office | Case::FurnishedOffice | Case::AlignedOffice
        )
    }

    /// The scene file's text, with files written into `dir`; grids of `n x n` points on
    /// the work plane (0.8 m) and on the x = 0 wall (1 mm off it).
    pub fn toml(self, dir: &Path, n: u32) -> String {
        let size = match self {
            Case::SmallFurnished => [6.0, 4.5, 2.8],
            _ if self.office() => [12.0, 9.0, 2.8],
            _ => [6.0, 6.0, 3.0],
        };
        let mut s = format!(
            "[room]\nsize = [{}, {}, {}]\nreflectance = {{ floor = 0.2, walls = 0.5, ceiling = 0.8 }}\n\n",
            size[0], size[1], size[2]
        );
        s.push_str(&format!(
            "[[grid]]\nname = \"workplane\"\nheight = 0.8\ncount = [{n}, {n}]\n\n\
             [[grid]]\nname = \"wall\"\norigin = [0.001, 0.0, 0.0]\naxis_u = [0, 1, 0]\n\
             normal = [1, 0, 0]\nsize = [{}, {}]\ncount = [{n}, {n}]\n\n",
            size[1], size[2]
        ));
        let lum = |file: &str, p: [f64; 3], rz: f64| {
            format!(
                "[[luminaire]]\nfile = \"{file}\"\nposition = [{}, {}, {}]\nrotation_deg = [0, 0, {rz}]\n\n",
                p[0], p[1], p[2]
            )
        };
        if self == Case::SmallFurnished {
            let downlight = fixture("corpus/ldt/eulumdat-luminance__sample_01_isym1.ldt");
            let asym = fixture("corpus/ies/cu-calc__3_Deliver_indoor_asym360.IES");
            for (k, (x, y)) in [(1.5, 1.5), (4.5, 1.5), (1.5, 3.3), (4.5, 3.3)]
                .into_iter()
                .enumerate()
            {
                s.push_str(&lum(&downlight, [x, y, 2.75], 15.0 * k as f64));
            }
            s.push_str(&lum(&asym, [5.5, 2.25, 2.7], 90.0));
        } else if !self.office() {
            s.push_str(&lum(&isotropic(dir, 1000.0), [3.0, 3.0, 2.5], 0.0));
        }
        match self {
            Case::Block => {
                let f = obj_box(
                    dir,
                    "block",
                    DVec3::new(2.0, 2.0, 0.0),
                    DVec3::new(4.0, 4.0, 0.75),
                );
                s.push_str(&format!("[[object]]\nobj = \"{f}\"\nreflectance = 0.4\n\n"));
            }
            Case::Plate => {
                let f = obj_box(
                    dir,
                    "plate",
                    DVec3::new(2.0, 2.0, 1.2),
                    DVec3::new(4.0, 4.0, 1.23),
                );
                s.push_str(&format!("[[object]]\nobj = \"{f}\"\nreflectance = 0.4\n\n"));
            }
            Case::TableChair => s.push_str(
                "[[object]]\nbuiltin = \"table\"\nposition = [3.0, 2.6, 0.0]\nreflectance = 0.5\n\n\
                 [[object]]\nbuiltin = \"chair\"\nposition = [3.0, 3.4, 0.0]\nreflectance = 0.5\n\n",
            ),
            _ => {}
        }
        if self.office() {
            let downlight = fixture("corpus/ldt/eulumdat-luminance__sample_01_isym1.ldt");
            let washer = fixture("corpus/ies/cu-calc__8_RAB_wall_bilateral.IES");
            let asym = fixture("corpus/ies/cu-calc__3_Deliver_indoor_asym360.IES");
            // Washers along the y = 9 wall, pointed at it (their C90 side faces +y).
            for x in [3.0, 6.0, 9.0] {
                s.push_str(&lum(&washer, [x, 8.4, 2.7], 0.0));
            }
            if self != Case::OfficeWashers {
                for (k, (x, y)) in [1.5, 4.5, 7.5, 10.5]
                    .iter()
                    .flat_map(|x| [1.5, 4.0, 6.5].map(|y| (*x, y)))
                    .enumerate()
                {
                    s.push_str(&lum(&downlight, [x, y, 2.75], 15.0 * k as f64));
                }
                s.push_str(&lum(&asym, [11.5, 4.5, 2.7], 90.0));
            }
        }
        let desks: &[(f64, f64)] = match self {
            Case::FurnishedOffice => &[
                (3.0, 2.5),
                (6.0, 2.5),
                (9.0, 2.5),
                (3.0, 5.5),
                (6.0, 5.5),
                (9.0, 5.5),
            ],
            Case::SmallFurnished => &[(1.5, 1.5), (4.5, 3.3)],
            Case::AlignedOffice => &[
                (4.5, 1.5),
                (7.5, 1.5),
                (4.5, 4.0),
                (7.5, 4.0),
                (4.5, 6.5),
                (7.5, 6.5),
            ],
            _ => &[],
        };
        for (x, y) in desks {
            s.push_str(&format!(
                "[[object]]\nbuiltin = \"table\"\nposition = [{x}, {y}, 0.0]\nreflectance = 0.5\n\n\
                 [[object]]\nbuiltin = \"chair\"\nposition = [{x}, {}, 0.0]\nrotation_deg = [0, 0, 180]\nreflectance = 0.5\n\n",
                y - 0.75
            ));
        }
        s
    }

    /// The scene, loaded; its files are written into `dir`.
    pub fn scene(self, dir: &Path, n: u32) -> Scene {
        let text = self.toml(dir, n);
        std::fs::write(dir.join("scene.toml"), &text).unwrap();
        candela::scene::load(&dir.join("scene.toml")).unwrap().0
    }
}

/// The scene's luminaires and their photometry, every one a point when `point`.
pub fn luminaires(scene: &Scene, point: bool) -> (Vec<Arc<Distribution>>, Vec<Luminaire>) {
    let (mut files, mut warnings) = (Vec::new(), Vec::new());
    let loaded =
        candela::pipeline::stages::load_luminaires(scene, &mut files, &mut warnings).unwrap();
    loaded
        .into_iter()
        .map(|(_, d, mut l)| {
            if point {
                l.opening_m = (0.0, 0.0);
                l.opening_height_m = 0.0;
            }
            (d, l)
        })
        .unzip()
}

/// How candela solves a case.
#[derive(Debug, Clone)]
pub struct CandelaRun {
    /// Solver.
    pub solver: Solver,
    /// Stop rule.
    pub stop: &'static str,
    /// Patch size override, m.
    pub patch_size_m: Option<f64>,
    /// Refinement levels override.
    pub refine_depth: Option<u32>,
    /// Only the direct light (no solve): `lux` is the direct part too.
    pub direct_only: bool,
    /// Light reflected at most this many times (`rtrace -ab N`'s truncation) instead of
    /// the converged solve: the patches' exitance after `N - 1` Jacobi steps from their
    /// direct exitance, on the solver's own couplings (the hierarchy's or the dense
    /// matrix's).
    pub bounces: Option<u32>,
}

impl Default for CandelaRun {
    fn default() -> Self {
        CandelaRun {
            solver: Solver::Auto,
            stop: "error:0.05%",
            patch_size_m: None,
            refine_depth: None,
            direct_only: false,
            bounces: None,
        }
    }
}

/// The scene with `run`'s mesh settings, its luminaires as points, candela's mesh of it
/// and the geometry the transport sees.
pub fn prepare(scene: &Scene, run: &CandelaRun) -> (Scene, Vec<Luminaire>, Mesh, Geometry) {
    let mut scene = scene.clone();
    if let Some(p) = run.patch_size_m {
        let depth = scene.mesh.refine_depth;
        scene.mesh = candela::scene::MeshSettings::with_patch_size(p);
        scene.mesh.refine_depth = depth;
    }
    if let Some(d) = run.refine_depth {
        scene.mesh.refine_depth = d;
    }
    let (_, lums) = luminaires(&scene, true);
    let mut extra: Vec<DVec3> = lums.iter().map(|l| l.position).collect();
    for g in &scene.grids {
        extra.extend(g.points());
    }
    let mesh = candela::pipeline::mesh_stage::mesh_scene(&scene, &lums, &extra).unwrap();
    let geom = candela::pipeline::mesh_stage::enclosed(Geometry::new(&mesh, &extra), &scene);
    (scene, lums, mesh, geom)
}

/// candela's grids (in the scene's order) with every luminaire a point, and the patch count.
pub fn candela_grids(scene: &Scene, run: &CandelaRun) -> (Vec<Vec<GridValue>>, usize) {
    let (scene, lums, mesh, geom) = prepare(scene, run);
    if run.direct_only {
        let grids = scene
            .grids
            .iter()
            .map(|g| {
                g.points()
                    .into_iter()
                    .map(|p| {
                        let inside = inside_solid(&geom, p);
                        let e = illuminance_at(&geom, &lums, p, g.normal(), &[]).0;
                        GridValue {
                            position: p,
                            lux: e,
                            direct_lux: e,
                            inside,
                        }
                    })
                    .collect()
            })
            .collect();
        return (grids, geom.len());
    }
    let d = direct(&geom, &lums);
    let rho: Vec<[f64; 3]> = mesh.patches.iter().map(|p| p.reflectance).collect();
    let opts = SolveOptions {
        solver: run.solver,
        stop: StopRule::parse(run.stop).unwrap(),
        ..Default::default()
    };
    let rad = if let Some(n) = run.bounces {
        truncated(&geom, &d, &rho, n, run.solver, opts.hierarchy_tolerance)
    } else {
        solve(&geom, &rho, &d, &opts, None).unwrap()
    };
    let grids = scene
        .grids
        .iter()
        .map(|g| {
            illuminance_with(
                &geom,
                &lums,
                &rad,
                &g.points(),
                g.normal(),
                opts.hierarchy_tolerance,
            )
            .0
        })
        .collect();
    (grids, geom.len())
}

/// The Monte Carlo reference ([`candela::radiosity::monte_carlo`]) on the scene candela
/// meshes (every luminaire a point), per grid in the scene's order.
pub fn monte_carlo_grids(scene: &Scene, opts: &PathOptions) -> Vec<Vec<PointEstimate>> {
    let (scene, lums, mesh, geom) = prepare(scene, &CandelaRun::default());
    let rho: Vec<[f64; 3]> = mesh.patches.iter().map(|p| p.reflectance).collect();
    let tracer = PathTracer::new(&geom, &rho, &lums);
    scene
        .grids
        .iter()
        .map(|g| tracer.estimate_grid(&g.points(), g.normal(), opts))
        .collect()
}

/// The patches' radiosity with light reflected at most `bounces` times: `B_1 = ρ E`, then
/// `B_k+1 = ρ (E + G B_k / A)` on the couplings `solver` would use.
fn truncated(
    geom: &Geometry,
    d: &candela::radiosity::Direct,
    rho: &[[f64; 3]],
    bounces: u32,
    solver: Solver,
    tolerance: f64,
) -> Radiosity {
    use candela::radiosity::transport::Coupling;
    let first: Vec<[f64; 3]> = d
        .lux
        .iter()
        .zip(rho)
        .map(|(e, r)| r.map(|c| c * e))
        .collect();
    let mut b = first.clone();
    if bounces > 1 {
        let hierarchical = match solver {
            Solver::Hierarchical => true,
            Solver::Auto => geom.len() > candela::radiosity::solve::DENSE_MAX_PATCHES,
            _ => false,
        };
        let op: Box<dyn Coupling> = if hierarchical {
            let h = candela::radiosity::hierarchy::Hierarchy::new(geom, rho, &d.lux, tolerance);
            Box::new(h.0)
        } else {
            let (m, _) = candela::radiosity::transport::matrix(geom);
            Box::new(candela::radiosity::transport::DenseCoupling {
                g_m2: m,
                n: geom.len(),
            })
        };
        for _ in 1..bounces {
            let y = op.gather(&b);
            b = (0..b.len())
                .map(|i| {
                    let h = y[i].map(|v| v / geom.areas_m2[i]);
                    std::array::from_fn(|c| rho[i][c] * (d.lux[i] + h[c]))
                })
                .collect();
        }
    }
    Radiosity {
        exitance: b,
        direct_exitance: first,
        direct_lux: d.lux.clone(),
        ambient: [0.0; 3],
        log: Vec::new(),
        balance: Default::default(),
        work: Default::default(),
        solver: "none",
        stop_reason: candela::radiosity::stop::StopReason::Exact,
    }
}

/// Export `scene` (point sources) into `dir` and build its octree.
pub fn export(rad: &Radiance, scene: &Scene, dir: &Path) {
    let (dists, _) = luminaires(scene, true);
    let out = export_scene(
        scene,
        &dists,
        &ExportOptions {
            point_sources: true,
        },
    )
    .unwrap();
    for (name, text) in &out.files {
        std::fs::write(dir.join(name), text).unwrap();
    }
    rad.oconv(dir, &["scene.rad"]);
}

/// Mean of a slice.
pub fn mean(v: &[f64]) -> f64 {
    v.iter().sum::<f64>() / v.len().max(1) as f64
}

/// A fresh folder under target/radiance/.
pub fn work_dir(name: &str) -> PathBuf {
    let d = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("target")
        .join("radiance")
        .join(name);
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}
