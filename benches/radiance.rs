//! Issue 15's table: candela against Radiance at high quality, per scene, with both
//! engines' direct and interreflected work-plane and wall illuminance, time and cost.
//!
//! `cargo bench --bench radiance -- [CASE...] [--n N] [--solver auto|cg|hierarchical|progressive]
//! [--patch M] [--refine D] [--stop RULE] [--coarse] [--bounces N] [--ad N] [--seed K]
//! [--fresh] [--paths N] [--mc-seed K] [--mc-seeds R]`
//!
//! `--ad N` replaces the quality's `-ad`. `--seed K` moves rtrace's random sequence by K
//! warm-up rays (rtrace has no seed option; its reruns are not bit-identical either), for
//! another estimate of its noise.
//!
//! `--bounces N` compares light reflected at most N times: candela's patches after N - 1
//! Jacobi steps from their direct exitance against `rtrace -ab N` (`--bounces 8` is
//! Radiance's own truncation at the high-quality `-ab 8`; candela's converged answer
//! exceeds it by about ρ^8 of the interreflected part).
//!
//! Radiance's answers are kept per case, grid size and quality under
//! `target/radiance/ref/` and reused (rad s = 0) unless `--fresh`, so candela's settings
//! can be bisected against one expensive run. Per point, both engines' values go to
//! `target/radiance/bench_CASE/points.csv`.
//!
//! The third answer, `mc`, is candela's own scene (the same patches, reflectances and point
//! luminaires) by Monte Carlo path tracing (`radiosity::monte_carlo`), `--paths N` per
//! point (default 4096) from seed `--mc-seed K`: unbiased, so it settles which engine is
//! right to its stated standard error (`mc se %`, of the mean). `c-mc` and `r-mc` are
//! candela's and Radiance's interreflected part against it, `cRMS` candela's per-point RMS
//! against it with the MC noise taken out in quadrature (`mcRMS`, the per-point standard
//! error's RMS, is that noise). `--mc-seeds R` averages R runs from seeds K..K+R-1 and
//! prints their means and the standard error their spread gives: where a source lies
//! near a surface (the small rooms' ceiling is 0.5 m above theirs) the rare paths that
//! find the bright spot make the paths' variance itself noisy, so the stated error of one
//! run is only an estimate (six seeds on the empty room: 0.051 % from their spread, 0.043
//! % stated).
//!
//! CASE is a name of `Case` (`FurnishedOffice`, ...); default every case. `--coarse` uses the
//! tests' Radiance settings instead of `-ab 8 -ad 2048 -aa 0 -lw 1e-5`. Radiance's
//! interreflected part is its total minus its `-ab 0` run. Targets (issue 15): every row
//! within 0.5 % on the interreflected part; on the furnished office the total within
//! 0.5 % in the mean and 1 % RMS per point. Measured figures: README, "Checked against
//! Radiance".

#[path = "../tests/radiance/common.rs"]
mod common;

use std::time::Instant;

use candela::radiosity::Solver;
use candela::radiosity::grid::GridValue;
use candela::radiosity::monte_carlo::{PathOptions, PointEstimate, mean_reflected};
use common::Case;
use common::{
    COARSE, CandelaRun, DIRECT, FINE, Radiance, candela_grids, export, mean, monte_carlo_grids,
};

struct Args {
    cases: Vec<Case>,
    n: u32,
    run: CandelaRun,
    coarse: bool,
    fresh: bool,
    seed: usize,
    ad: Option<String>,
    mc: PathOptions,
    mc_seeds: u64,
}

fn parse() -> Args {
    let mut a = Args {
        cases: Vec::new(),
        n: 8,
        run: CandelaRun::default(),
        coarse: false,
        fresh: false,
        seed: 0,
        ad: None,
        mc: PathOptions {
            paths_per_point: 4096,
            ..Default::default()
        },
        mc_seeds: 1,
    };
    let mut it = std::env::args().skip(1);
    while let Some(x) = it.next() {
        let mut val = || it.next().expect("option needs a value");
        match x.as_str() {
            "--bench" => {}
            "--n" => a.n = val().parse().unwrap(),
            "--patch" => a.run.patch_size_m = Some(val().parse().unwrap()),
            "--refine" => a.run.refine_depth = Some(val().parse().unwrap()),
            "--stop" => a.run.stop = Box::leak(val().into_boxed_str()),
            "--coarse" => a.coarse = true,
            "--fresh" => a.fresh = true,
            "--seed" => a.seed = val().parse().unwrap(),
            "--ad" => a.ad = Some(val()),
            "--paths" => a.mc.paths_per_point = val().parse().unwrap(),
            "--mc-seed" => a.mc.seed = val().parse().unwrap(),
            "--mc-seeds" => a.mc_seeds = val().parse::<u64>().unwrap().max(1),
            "--bounces" => a.run.bounces = Some(val().parse().unwrap()),
            "--solver" => {
                a.run.solver = match val().as_str() {
                    "cg" => Solver::ConjugateGradient,
                    "hierarchical" => Solver::Hierarchical,
                    "progressive" => Solver::Progressive,
                    _ => Solver::Auto,
                }
            }
            name => match Case::ALL.iter().find(|c| format!("{c:?}") == name) {
                Some(c) => a.cases.push(*c),
                None => panic!("unknown argument {name}"),
            },
        }
    }
    if a.cases.is_empty() {
        a.cases = Case::ALL.to_vec();
    }
    a
}

fn main() {
    let args = parse();
    let rad = match Radiance::find() {
        Ok(r) => r,
        Err(why) => {
            eprintln!("radiance bench skipped: {why}");
            return;
        }
    };
    let mut quality: Vec<&str> = if args.coarse { COARSE } else { FINE }.to_vec();
    let ab_n = args.run.bounces.map(|n| n.to_string());
    if let Some(n) = &ab_n {
        let ab = quality.iter().position(|o| *o == "-ab").unwrap();
        quality[ab + 1] = n;
    }
    if let Some(ad) = &args.ad {
        let k = quality.iter().position(|o| *o == "-ad").unwrap();
        quality[k + 1] = ad;
    }
    header();
    for case in &args.cases {
        let dir = common::work_dir(&format!("bench_{case:?}"));
        let scene = case.scene(&dir, args.n);
        export(&rad, &scene, &dir);
        let t = Instant::now();
        let (grids, patches) = candela_grids(&scene, &args.run);
        let cand_s = t.elapsed().as_secs_f64();
        let t = Instant::now();
        let runs: Vec<Vec<Vec<PointEstimate>>> = (0..args.mc_seeds)
            .map(|k| {
                let opts = PathOptions {
                    seed: args.mc.seed + k,
                    ..args.mc
                };
                monte_carlo_grids(&scene, &opts)
            })
            .collect();
        let mc = average_runs(&runs);
        let mc_s = t.elapsed().as_secs_f64();
        let key = format!(
            "{case:?}_n{}_{}{}{}{}",
            args.n,
            if args.coarse { "coarse" } else { "fine" },
            ab_n.as_ref().map(|n| format!("_ab{n}")).unwrap_or_default(),
            if args.seed > 0 {
                format!("_seed{}", args.seed)
            } else {
                String::new()
            },
            args.ad
                .as_ref()
                .map(|a| format!("_ad{a}"))
                .unwrap_or_default()
        );
        let (reference, rad_s) = radiance_reference(&rad, &dir, &scene, &quality, &key, &args);
        let mut all = Sums::default();
        let mut csv = String::from(
            "grid,x_m,y_m,z_m,cand_direct_lx,cand_lx,rad_direct_lx,rad_lx,mc_direct_lx,mc_reflected_lx,mc_se_lx\n",
        );
        let mut per_grid = Vec::new();
        for (((g, values), (d, tot)), m) in scene.grids.iter().zip(&grids).zip(&reference).zip(&mc)
        {
            let mut sums = Sums::default();
            for (k, v) in values.iter().enumerate() {
                if v.inside {
                    continue;
                }
                sums.add(v.direct_lux, v.lux, d[k], tot[k], &m[k]);
                all.add(v.direct_lux, v.lux, d[k], tot[k], &m[k]);
                let p = v.position;
                csv.push_str(&format!(
                    "{},{},{},{},{},{},{},{},{},{},{}\n",
                    g.name,
                    p.x,
                    p.y,
                    p.z,
                    v.direct_lux,
                    v.lux,
                    d[k],
                    tot[k],
                    m[k].direct_lux,
                    m[k].reflected_lux,
                    m[k].std_error_lx
                ));
            }
            per_grid.push((format!("    {}", g.name), sums));
        }
        std::fs::write(dir.join("points.csv"), csv).unwrap();
        row(case.label(), patches, &all, [cand_s, rad_s, mc_s]);
        for (name, sums) in &per_grid {
            row(name, patches, sums, [f64::NAN; 3]);
        }
        if runs.len() > 1 {
            seed_spread(&runs, &grids, args.mc.seed);
        }
    }
}

/// The runs' estimates averaged point by point (their standard errors in quadrature).
fn average_runs(runs: &[Vec<Vec<PointEstimate>>]) -> Vec<Vec<PointEstimate>> {
    let k = runs.len() as f64;
    (0..runs[0].len())
        .map(|g| {
            (0..runs[0][g].len())
                .map(|i| {
                    let mut e = runs[0][g][i];
                    e.reflected_lux = runs.iter().map(|r| r[g][i].reflected_lux).sum::<f64>() / k;
                    e.std_error_lx = runs
                        .iter()
                        .map(|r| r[g][i].std_error_lx.powi(2))
                        .sum::<f64>()
                        .sqrt()
                        / k;
                    e.paths = runs.iter().map(|r| r[g][i].paths).sum();
                    e
                })
                .collect()
        })
        .collect()
}

/// Each run's mean reflected illuminance over the points not inside solids, and the
/// standard error of their average from their spread beside the one the runs state.
fn seed_spread(runs: &[Vec<Vec<PointEstimate>>], grids: &[Vec<GridValue>], seed: u64) {
    let means: Vec<(f64, f64)> = runs
        .iter()
        .map(|r| {
            let pts: Vec<PointEstimate> = r
                .iter()
                .zip(grids)
                .flat_map(|(est, values)| {
                    est.iter()
                        .zip(values)
                        .filter(|(_, v)| !v.inside)
                        .map(|(e, _)| *e)
                })
                .collect();
            mean_reflected(&pts)
        })
        .collect();
    let k = means.len() as f64;
    let m = means.iter().map(|x| x.0).sum::<f64>() / k;
    let spread = (means.iter().map(|x| (x.0 - m).powi(2)).sum::<f64>() / (k - 1.0) / k).sqrt();
    let stated = means.iter().map(|x| x.1.powi(2)).sum::<f64>().sqrt() / k;
    let list: Vec<String> = means.iter().map(|x| format!("{:.3}", x.0)).collect();
    println!(
        "    mc seeds {seed}..{}: {} lx; se of their mean {:.3} % from the spread, {:.3} % stated",
        seed + runs.len() as u64 - 1,
        list.join(", "),
        100.0 * spread / m,
        100.0 * stated / m
    );
}

fn header() {
    println!(
        "{:<36} {:>6} {:>8} {:>8} {:>8} {:>8} {:>8} {:>8} {:>6} {:>7} {:>7} {:>7} {:>6} {:>6} {:>6} {:>6} {:>6} {:>6}",
        "scene",
        "patch",
        "dir cand",
        "dir rad",
        "dir %",
        "ind cand",
        "ind rad",
        "ind mc",
        "se %",
        "c-mc %",
        "r-mc %",
        "c-r %",
        "RMS %",
        "cRMS %",
        "mcRMS",
        "cand s",
        "rad s",
        "mc s"
    );
}

/// The three answers' per-point values over some points.
#[derive(Default)]
struct Sums {
    cd: Vec<f64>,
    ci: Vec<f64>,
    rd: Vec<f64>,
    ri: Vec<f64>,
    mi: Vec<f64>,
    mse2: Vec<f64>,
    /// candela's total against Radiance's, relative, squared.
    rel2: Vec<f64>,
    /// candela's total against the Monte Carlo total, relative, squared.
    rel2_mc: Vec<f64>,
    /// The Monte Carlo standard error relative to its total, squared.
    noise2_mc: Vec<f64>,
}

impl Sums {
    fn add(&mut self, c_dir: f64, c_tot: f64, r_dir: f64, r_tot: f64, m: &PointEstimate) {
        self.cd.push(c_dir);
        self.ci.push(c_tot - c_dir);
        self.rd.push(r_dir);
        self.ri.push(r_tot - r_dir);
        self.mi.push(m.reflected_lux);
        self.mse2.push(m.std_error_lx.powi(2));
        self.rel2.push(((c_tot - r_tot) / r_tot).powi(2));
        let m_tot = m.direct_lux + m.reflected_lux;
        self.rel2_mc.push(((c_tot - m_tot) / m_tot).powi(2));
        self.noise2_mc.push((m.std_error_lx / m_tot).powi(2));
    }
}

/// One row; `secs` are candela's, Radiance's and the Monte Carlo's seconds.
fn row(label: &str, patches: usize, s: &Sums, secs: [f64; 3]) {
    let mc = mean(&s.mi);
    let mc_se = s.mse2.iter().sum::<f64>().sqrt() / s.mi.len().max(1) as f64;
    let c_rms = (mean(&s.rel2_mc) - mean(&s.noise2_mc)).max(0.0).sqrt();
    println!(
        "{:<36} {:>6} {:>8.3} {:>8.3} {:>+8.3} {:>8.3} {:>8.3} {:>8.3} {:>6.3} {:>+7.3} {:>+7.3} {:>+7.3} {:>6.3} {:>6.3} {:>6.3} {:>6.1} {:>6.1} {:>6.1}",
        label,
        patches,
        mean(&s.cd),
        mean(&s.rd),
        pct(mean(&s.cd), mean(&s.rd)),
        mean(&s.ci),
        mean(&s.ri),
        mc,
        100.0 * mc_se / mc,
        pct(mean(&s.ci), mc),
        pct(mean(&s.ri), mc),
        pct(mean(&s.ci), mean(&s.ri)),
        100.0 * mean(&s.rel2).sqrt(),
        100.0 * c_rms,
        100.0 * mean(&s.noise2_mc).sqrt(),
        secs[0],
        secs[1],
        secs[2],
    );
}

/// One grid's direct and total illuminance per point, lx.
type GridAnswer = (Vec<f64>, Vec<f64>);

/// Radiance's direct and total illuminance per grid point (every point, inside solids
/// too), and the seconds rtrace took. Kept in `target/radiance/ref/KEY.txt` and read
/// from there unless `fresh`: candela's settings can then be bisected against one
/// high-quality Radiance run (0 s when read back).
fn radiance_reference(
    rad: &Radiance,
    dir: &std::path::Path,
    scene: &candela::scene::Scene,
    quality: &[&str],
    key: &str,
    args: &Args,
) -> (Vec<GridAnswer>, f64) {
    let cache = dir.parent().unwrap().join("ref");
    std::fs::create_dir_all(&cache).unwrap();
    let file = cache.join(format!("{key}.txt"));
    if !args.fresh
        && let Ok(text) = std::fs::read_to_string(&file)
    {
        let mut out: Vec<GridAnswer> = vec![(vec![], vec![]); scene.grids.len()];
        for line in text.lines() {
            let f: Vec<&str> = line.split_whitespace().collect();
            let g: usize = f[0].parse().unwrap();
            out[g].0.push(f[2].parse().unwrap());
            out[g].1.push(f[3].parse().unwrap());
        }
        let complete = out
            .iter()
            .zip(&scene.grids)
            .all(|(o, g)| o.0.len() == g.points().len());
        if complete {
            return (out, 0.0);
        }
    }
    let t = Instant::now();
    let mut out = Vec::new();
    let mut text = String::new();
    for (gi, g) in scene.grids.iter().enumerate() {
        let pts = g.points();
        let d = rad.lux(dir, DIRECT, &pts, g.normal(), 0);
        let tot = rad.lux(dir, quality, &pts, g.normal(), args.seed);
        for k in 0..pts.len() {
            text.push_str(&format!("{gi} {k} {:e} {:e}\n", d[k], tot[k]));
        }
        out.push((d, tot));
    }
    std::fs::write(&file, text).unwrap();
    (out, t.elapsed().as_secs_f64())
}

fn pct(a: f64, b: f64) -> f64 {
    100.0 * (a - b) / b
}
