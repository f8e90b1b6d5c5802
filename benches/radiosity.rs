//! Radiosity benchmark: a 4 × 5 × 3 m room with a table and a chair (built from blocks),
//! meshed to about 2k, 10k and 40k patches; seconds per stage, peak memory, and error
//! against run time for each solver (estimated error from the log, true error against a
//! conjugate-gradient solution converged to 1e-7).
//!
//! `cargo bench --bench radiosity` (sizes: `CANDELA_BENCH_SIZES=2000,10000`; the time
//! budget for the progressive solver: `CANDELA_BENCH_SECONDS=20`).

use std::sync::Arc;
use std::time::Instant;

use candela::mesh::{Mesh, Patch};
use candela::photometry::{Distribution, LuminaireInfo, Symmetry};
use candela::radiosity::result::luminous;
use candela::radiosity::stop::Checkpoint;
use candela::radiosity::{Geometry, Luminaire, SolveOptions, Solver, StopRule, direct, solve};
use glam::{DMat3, DVec3};

#[allow(clippy::too_many_arguments)]
fn add_rect(m: &mut Mesh, o: DVec3, u: DVec3, v: DVec3, s: f64, rho: f64, obj: u32) {
    let nu = ((u.length() / s).round() as usize).max(1);
    let nv = ((v.length() / s).round() as usize).max(1);
    let base = m.vertices.len() as u32;
    for b in 0..=nv {
        for a in 0..=nu {
            m.vertices
                .push(o + u * (a as f64 / nu as f64) + v * (b as f64 / nv as f64));
        }
    }
    let normal = u.cross(v).normalize();
    let area = u.cross(v).length() / (nu * nv) as f64;
    for b in 0..nv {
        for a in 0..nu {
            let k = |a: usize, b: usize| base + (b * (nu + 1) + a) as u32;
            let corners = vec![k(a, b), k(a + 1, b), k(a + 1, b + 1), k(a, b + 1)];
            let centroid = corners
                .iter()
                .map(|&c| m.vertices[c as usize])
                .sum::<DVec3>()
                / 4.0;
            m.patches.push(Patch {
                corners,
                normal,
                area_m2: area,
                centroid,
                reflectance: [rho; 3],
                object: obj,
            });
        }
    }
}

/// A block without its bottom face (it stands on something).
fn add_block(m: &mut Mesh, lo: DVec3, hi: DVec3, s: f64, rho: f64, obj: u32, bottom: bool) {
    let d = hi - lo;
    let (x, y, z) = (DVec3::X * d.x, DVec3::Y * d.y, DVec3::Z * d.z);
    if bottom {
        add_rect(m, lo, y, x, s, rho, obj);
    }
    add_rect(m, lo + z, x, y, s, rho, obj);
    add_rect(m, lo, x, z, s, rho, obj);
    add_rect(m, lo + y, z, x, s, rho, obj);
    add_rect(m, lo, z, y, s, rho, obj);
    add_rect(m, lo + x, y, z, s, rho, obj);
}

fn room(s: f64) -> Mesh {
    let mut m = Mesh {
        objects: vec![
            "floor".into(),
            "ceiling".into(),
            "walls".into(),
            "table".into(),
            "chair".into(),
        ],
        ..Default::default()
    };
    let (x, y, z) = (DVec3::X * 4.0, DVec3::Y * 5.0, DVec3::Z * 3.0);
    add_rect(&mut m, DVec3::ZERO, x, y, s, 0.2, 0);
    add_rect(&mut m, z, y, x, s, 0.7, 1);
    add_rect(&mut m, DVec3::ZERO, z, x, s, 0.5, 2);
    add_rect(&mut m, y, x, z, s, 0.5, 2);
    add_rect(&mut m, DVec3::ZERO, y, z, s, 0.5, 2);
    add_rect(&mut m, x, z, y, s, 0.5, 2);
    // Table: 1.2 × 0.8 top, 0.03 thick, at 0.75, on 0.05 legs; centred at (2, 2.5).
    let t0 = DVec3::new(1.4, 2.1, 0.72);
    add_block(&mut m, t0, t0 + DVec3::new(1.2, 0.8, 0.03), s, 0.5, 3, true);
    for (lx, ly) in [(1.4, 2.1), (2.55, 2.1), (1.4, 2.85), (2.55, 2.85)] {
        let lo = DVec3::new(lx, ly, 0.0);
        add_block(
            &mut m,
            lo,
            lo + DVec3::new(0.05, 0.05, 0.72),
            s,
            0.5,
            3,
            false,
        );
    }
    // Chair: 0.45 seat at 0.45, 0.04 legs, backrest to 0.85.
    let c0 = DVec3::new(1.8, 1.5, 0.42);
    add_block(
        &mut m,
        c0,
        c0 + DVec3::new(0.45, 0.45, 0.03),
        s,
        0.4,
        4,
        true,
    );
    for (lx, ly) in [(1.8, 1.5), (2.21, 1.5), (1.8, 1.91), (2.21, 1.91)] {
        let lo = DVec3::new(lx, ly, 0.0);
        add_block(
            &mut m,
            lo,
            lo + DVec3::new(0.04, 0.04, 0.42),
            s,
            0.4,
            4,
            false,
        );
    }
    let b0 = DVec3::new(1.8, 1.5, 0.45);
    add_block(
        &mut m,
        b0,
        b0 + DVec3::new(0.45, 0.03, 0.40),
        s,
        0.4,
        4,
        false,
    );
    m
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
    let sizes: Vec<usize> = std::env::var("CANDELA_BENCH_SIZES")
        .unwrap_or_else(|_| "2000,10000,40000".into())
        .split(',')
        .filter_map(|s| s.trim().parse().ok())
        .collect();
    let pr_seconds: f64 = std::env::var("CANDELA_BENCH_SECONDS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(20.0);
    let dist = Distribution::new(
        vec![0.0],
        (0..=18).map(|k| k as f64 * 10.0).collect(),
        (0..=18)
            .map(|k| 1000.0 * (k as f64 * 10.0).to_radians().cos().max(0.0))
            .collect(),
        Symmetry::Rotational,
        LuminaireInfo::named("cosine 1000 cd"),
    )
    .unwrap();
    let lum = Luminaire::new(
        Arc::new(dist),
        DVec3::new(2.0, 2.5, 2.9),
        DMat3::IDENTITY,
        1.0,
    );
    println!(
        "threads: {}; luminaire: 1000 cd cosine (3142 lm) at (2, 2.5, 2.9)",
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
        let s = (94.0 / target as f64).sqrt() * 1.02;
        let m = room(s);
        let n = m.patches.len();
        let rho: Vec<[f64; 3]> = m.patches.iter().map(|p| p.reflectance).collect();
        let t = Instant::now();
        let g = Geometry::new(&m, &[lum.position]);
        let geom_s = t.elapsed().as_secs_f64();
        let t = Instant::now();
        let d = direct(&g, std::slice::from_ref(&lum));
        let direct_s = t.elapsed().as_secs_f64();
        // The reference, when the dense matrix fits.
        let fits = n * n * 8 <= (1usize << 30);
        let reference: Option<Vec<f64>> = fits.then(|| {
            let opts = SolveOptions {
                solver: Solver::ConjugateGradient,
                stop: StopRule::parse("error:0.00001%,iterations:200").unwrap(),
                ..Default::default()
            };
            let r = solve(&g, &rho, &d, &opts, None).unwrap();
            r.exitance.iter().map(luminous).collect()
        });
        for solver in [Solver::ConjugateGradient, Solver::Progressive] {
            if solver == Solver::ConjugateGradient && !fits {
                println!(
                    "{n:>7} {:>20} (dense matrix would need {:.1} GB: skipped)",
                    "conjugate-gradient",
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
