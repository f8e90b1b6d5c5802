//! Radiosity benchmark: the 4 × 5 × 3 m table-and-chair room (fixtures/scenes/table-chair.toml)
//! meshed to about 2k, 10k and 40k patches; seconds per stage, peak memory, and error
//! against run time for each solver (estimated error from the log, true error against a
//! conjugate-gradient solution converged to 1e-7, or at 40k patches, where the dense matrix
//! needs 13 GB, against the hierarchy at a hundredth of its default tolerance;
//! `CANDELA_BENCH_NO_REF=1` skips the reference, so `peak_MB` is the solver's own).
//!
//! Solvers: `CANDELA_BENCH_SOLVERS=hierarchical,cg,progressive` (the default, in that
//! order); scene: `CANDELA_BENCH_SCENE=empty-box.toml` (a file in fixtures/scenes).
//!
//! `CANDELA_BENCH=office` runs the open-plan office of issue 9 instead
//! (benches/radiosity_office.rs documents its settings).
//!
//! `cargo bench --bench radiosity` (sizes: `CANDELA_BENCH_SIZES=2000,10000`; the time
//! budget for the progressive solver: `CANDELA_BENCH_SECONDS=20`).

use std::time::Instant;

use candela::mesh::Mesh;
use candela::radiosity::result::luminous;
use candela::radiosity::stop::Checkpoint;
use candela::radiosity::{Geometry, Luminaire, SolveOptions, Solver, StopRule, direct, solve};
use glam::DVec3;

#[path = "radiosity_office.rs"]
mod office;

/// The table-and-chair room of fixtures/scenes/table-chair.toml at a patch size, and
/// its luminaires.
fn scene(patch_size_m: f64) -> (candela::scene::Scene, Mesh, Vec<Luminaire>) {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let dir = root.join("fixtures/scenes");
    let file = std::env::var("CANDELA_BENCH_SCENE").unwrap_or_else(|_| "table-chair.toml".into());
    let text = std::fs::read_to_string(dir.join(file)).unwrap();
    let text = text.replace("patch_size = 0.25", &format!("patch_size = {patch_size_m}"));
    let s = candela::scene::Scene::from_str(&text, &dir).unwrap();
    let mesh = candela::mesh::build(&s).unwrap();
    let (mut files, mut warnings) = (Vec::new(), Vec::new());
    let lums = candela::pipeline::stages::load_luminaires(&s, &mut files, &mut warnings)
        .unwrap()
        .into_iter()
        .map(|(_, _, l)| l)
        .collect();
    (s, mesh, lums)
}

fn vm_hwm_mb() -> f64 {
    std::fs::read_to_string("/proc/self/status")
        .ok()
        .and_then(|s| {
            s.lines()
                .find(|l| l.starts_with("VmHWM:"))
                .and_then(|l| l.split_whitespace().nth(1)?.parse::<f64>().ok())
        })
        .map(|kb| kb / 1024.0)
        .unwrap_or(0.0)
}

/// Records (seconds, true L1 error) at each checkpoint against a reference.
struct Tracker<'a> {
    start: Instant,
    reference: Option<&'a [f64]>,
    areas: &'a [f64],
    points: Vec<(u64, f64, f64)>,
}

fn l1(b: &[[f64; 3]], r: &[f64], a: &[f64]) -> f64 {
    let (mut num, mut den) = (0.0, 0.0);
    for i in 0..r.len() {
        num += (luminous(&b[i]) - r[i]).abs() * a[i];
        den += r[i] * a[i];
    }
    num / den
}

impl Checkpoint for Tracker<'_> {
    fn checkpoint(&mut self, iteration: u64, shown: &[[f64; 3]]) -> bool {
        if let Some(r) = self.reference {
            let e = l1(shown, r, self.areas);
            self.points
                .push((iteration, self.start.elapsed().as_secs_f64(), e));
        }
        true
    }
}

fn main() {
    if std::env::var("CANDELA_BENCH").as_deref() == Ok("office") {
        office::run_all(vm_hwm_mb);
        return;
    }
    let sizes: Vec<usize> = std::env::var("CANDELA_BENCH_SIZES")
        .unwrap_or_else(|_| "2000,10000,40000".into())
        .split(',')
        .filter_map(|s| s.trim().parse().ok())
        .collect();
    let pr_seconds: f64 = std::env::var("CANDELA_BENCH_SECONDS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(20.0);
    println!(
        "threads: {}; fixtures/scenes/table-chair.toml (its LDT luminaire)",
        rayon::current_num_threads()
    );
    println!(
        "{:>7} {:>20} {:>8} {:>8} {:>9} {:>6} {:>9} {:>9} {:>9} {:>10} {:>8}",
        "patches",
        "solver",
        "geom_s",
        "direct_s",
        "interr_s",
        "iters",
        "est_err",
        "true_err",
        "rays",
        "ff_pairs",
        "peak_MB"
    );
    let mut curves = Vec::new();
    for &target in &sizes {
        let (sc, m, lums) = scene((97.0 / target as f64).sqrt());
        let n = m.patches.len();
        let rho: Vec<[f64; 3]> = m.patches.iter().map(|p| p.reflectance).collect();
        let t = Instant::now();
        let pts: Vec<DVec3> = lums.iter().map(|l| l.position).collect();
        let g = candela::pipeline::mesh_stage::enclosed(Geometry::new(&m, &pts), &sc);
        let geom_s = t.elapsed().as_secs_f64();
        let t = Instant::now();
        let d = direct(&g, &lums);
        let direct_s = t.elapsed().as_secs_f64();
        // The reference: the dense matrix converged to 1e-7 where it fits in memory, else
        // the hierarchy at a hundredth of the default tolerance (which agrees with the dense
        // solution to about 0.2% where both can be run).
        let fits = n * n * 8 <= (1usize << 30);
        let reference_tolerance = 0.01 * candela::radiosity::hierarchy::DEFAULT_TOLERANCE;
        let reference: Option<Vec<f64>> =
            std::env::var("CANDELA_BENCH_NO_REF").is_err().then(|| {
                let opts = SolveOptions {
                    solver: if fits {
                        Solver::ConjugateGradient
                    } else {
                        Solver::Hierarchical
                    },
                    stop: StopRule::parse("error:0.00001%,iterations:200").unwrap(),
                    hierarchy_tolerance: reference_tolerance,
                    ..Default::default()
                };
                let r = solve(&g, &rho, &d, &opts, None).unwrap();
                r.exitance.iter().map(luminous).collect()
            });
        if !fits && reference.is_some() {
            println!(
                "{n:>7} (reference: hierarchical at tolerance {reference_tolerance:e}; the dense matrix would need {:.1} GB)",
                (n * n * 8) as f64 / 1e9
            );
        }
        let solvers: Vec<Solver> = std::env::var("CANDELA_BENCH_SOLVERS")
            .unwrap_or_else(|_| "hierarchical,cg,progressive".into())
            .split(',')
            .filter_map(|s| match s.trim() {
                "hierarchical" => Some(Solver::Hierarchical),
                "cg" => Some(Solver::ConjugateGradient),
                "progressive" => Some(Solver::Progressive),
                _ => None,
            })
            .collect();
        for solver in solvers {
            if solver == Solver::ConjugateGradient && !fits {
                println!(
                    "{n:>7} {:>20} (dense matrix would need {:.1} GB: skipped)",
                    solver.name(),
                    (n * n * 8) as f64 / 1e9
                );
                continue;
            }
            let stop = if solver == Solver::Progressive {
                format!("error:1%,seconds:{pr_seconds}")
            } else {
                "error:1%".into()
            };
            let opts = SolveOptions {
                solver,
                stop: StopRule::parse(&stop).unwrap(),
                ..Default::default()
            };
            let mut tr = Tracker {
                start: Instant::now(),
                reference: reference.as_deref(),
                areas: &g.areas_m2,
                points: Vec::new(),
            };
            let t = Instant::now();
            let r = solve(&g, &rho, &d, &opts, Some(&mut tr)).unwrap();
            let solve_s = t.elapsed().as_secs_f64();
            let true_err = reference
                .as_deref()
                .map(|rf| format!("{:.2e}", l1(&r.exitance, rf, &g.areas_m2)))
                .unwrap_or_else(|| "n/a".into());
            let est = r.log.last().map(|l| l.error_estimate).unwrap_or(0.0);
            println!(
                "{n:>7} {:>20} {geom_s:>8.3} {direct_s:>8.3} {solve_s:>9.3} {:>6} {est:>9.2e} {true_err:>9} {:>9} {:>10} {:>8.0}",
                r.solver,
                r.work.iterations,
                r.work.rays(),
                r.work.form_factor_pairs,
                vm_hwm_mb()
            );
            curves.push((n, r.solver, r.log.clone(), tr.points));
        }
    }
    println!(
        "\nerror against run time (est: the solver's log; true: L1 vs the converged reference, at checkpoints)"
    );
    for (n, solver, log, pts) in curves {
        println!("{n} patches, {solver}:");
        println!(
            "  {:>10} {:>9} {:>10} {:>10}",
            "iteration", "seconds", "est_err", "unshot"
        );
        let step = (log.len() / 12).max(1);
        for (k, e) in log.iter().enumerate() {
            if k % step == 0 || k + 1 == log.len() {
                println!(
                    "  {:>10} {:>9.3} {:>10.2e} {:>10.2e}",
                    e.iteration, e.elapsed_s, e.error_estimate, e.unshot_fraction
                );
            }
        }
        if !pts.is_empty() {
            println!("  {:>10} {:>9} {:>10}", "iteration", "seconds", "true_err");
            let step = (pts.len() / 12).max(1);
            for (k, (it, s, e)) in pts.iter().enumerate() {
                if k % step == 0 || k + 1 == pts.len() {
                    println!("  {it:>10} {s:>9.3} {e:>10.2e}");
                }
            }
        }
    }
}
