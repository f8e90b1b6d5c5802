//! The scenes of issue 15 exported (`radiance::export_scene`, point sources) and computed
//! by both engines, on a work-plane grid at 0.8 m and a grid on the x = 0 wall.
//!
//! * Direct light: rtrace `-ab 0` against candela's direct grid, per point within 0.5 %
//!   (+1 mlx for points in full shadow).
//! * Interreflection: the interreflected part (total minus direct) against a coarse
//!   rtrace run (`-ab 6 -ad 256 -aa 0`) from two random sequences ("seeds"). The bound is
//!   the noise of their mean, estimated from the two runs' per-point differences:
//!   sigma_mean = sqrt(mean((R1 - R2)^2) / 2 / (2 N)); candela's mean must lie within
//!   4 sigma_mean + 0.5 % of Radiance's mean.

use super::common::work_dir;
use super::common::{COARSE, CandelaRun, Case, DIRECT, Radiance, candela_grids, export, mean};
use super::radiance_or_skip;

/// Per-point direct comparison of one case on a `n x n` grid, in a folder named after
/// `test` and the case (tests run in parallel: two sharing a folder wipe each other's
/// files); returns the points that differ and how.
fn direct_case(rad: &Radiance, test: &str, case: Case, n: u32) -> Vec<String> {
    let dir = work_dir(&format!("{test}_{case:?}"));
    let scene = case.scene(&dir, n);
    export(rad, &scene, &dir);
    let run = CandelaRun {
        direct_only: true,
        ..Default::default()
    };
    let (grids, _) = candela_grids(&scene, &run);
    let mut failures = Vec::new();
    for (g, values) in scene.grids.iter().zip(&grids) {
        let r = rad.lux(&dir, DIRECT, &g.points(), g.normal(), 0);
        for (v, e) in values.iter().zip(&r) {
            if v.inside {
                continue;
            }
            let diff = v.direct_lux - e;
            if diff.abs() > 0.005 * e.abs() + 1e-3 {
                failures.push(format!(
                    "{case:?} {} at {:.3?}: candela {:.4} lx, rtrace {:.4} lx ({:+.2} %)",
                    g.name,
                    v.position,
                    v.direct_lux,
                    e,
                    100.0 * diff / e
                ));
            }
        }
    }
    failures
}

fn check_direct(test: &str, cases: &[Case], n: u32) {
    let Some(rad) = radiance_or_skip(test) else {
        return;
    };
    let failures: Vec<String> = cases
        .iter()
        .flat_map(|&c| direct_case(&rad, test, c, n))
        .collect();
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn direct_matches_rtrace_in_the_small_rooms() {
    check_direct(
        "direct_small_rooms",
        &[Case::EmptyRoom, Case::Block, Case::Plate, Case::TableChair],
        5,
    );
}

#[test]
fn direct_matches_rtrace_in_the_offices() {
    check_direct(
        "direct_offices",
        &[Case::OfficeWashers, Case::Office, Case::FurnishedOffice],
        5,
    );
}

/// Warm-up counts of the coarse runs: each starts rtrace's correlated sequence elsewhere.
const WARMUPS: [usize; 4] = [0, 7, 13, 29];

/// Both engines' interreflected light on a case: (candela's mean, Radiance's mean, the
/// bound), over both grids' points that are not inside solids. Radiance's is the mean of
/// the [`WARMUPS`] runs; the bound is 4σ of that mean, σ from each point's spread over the
/// runs (with `-aa 0` the points are independent), plus 0.5 %.
pub fn interreflection(rad: &Radiance, case: Case, n: u32, run: &CandelaRun) -> (f64, f64, f64) {
    let dir = work_dir(&format!("inter_{case:?}"));
    let scene = case.scene(&dir, n);
    export(rad, &scene, &dir);
    let (grids, _) = candela_grids(&scene, run);
    let mut ours = Vec::new();
    let mut runs: Vec<Vec<f64>> = vec![Vec::new(); WARMUPS.len()];
    for (g, values) in scene.grids.iter().zip(&grids) {
        let pts = g.points();
        let d = rad.lux(&dir, DIRECT, &pts, g.normal(), 0);
        let r: Vec<Vec<f64>> = WARMUPS
            .iter()
            .map(|&w| rad.lux(&dir, COARSE, &pts, g.normal(), w))
            .collect();
        for (k, v) in values.iter().enumerate() {
            if !v.inside {
                ours.push(v.lux - v.direct_lux);
                for (run, all) in runs.iter_mut().zip(&r) {
                    run.push(all[k] - d[k]);
                }
            }
        }
    }
    let (points, m) = (ours.len() as f64, WARMUPS.len() as f64);
    let var_sum: f64 = (0..ours.len())
        .map(|k| {
            let at: Vec<f64> = runs.iter().map(|r| r[k]).collect();
            let mu = mean(&at);
            at.iter().map(|x| (x - mu).powi(2)).sum::<f64>() / (m - 1.0)
        })
        .sum();
    let sigma_mean = (var_sum / m).sqrt() / points;
    let theirs = mean(&runs.iter().map(|r| mean(r)).collect::<Vec<_>>());
    (mean(&ours), theirs, 4.0 * sigma_mean + 0.005 * theirs)
}

fn check_interreflection(test: &str, case: Case, n: u32) {
    let Some(rad) = radiance_or_skip(test) else {
        return;
    };
    if case == Case::FurnishedOffice {
        let failures = direct_case(&rad, test, case, n);
        assert!(failures.is_empty(), "{}", failures.join("\n"));
    }
    let (ours, theirs, bound) = interreflection(&rad, case, n, &CandelaRun::default());
    eprintln!(
        "{case:?}: candela {ours:.3} lx, Radiance {theirs:.3} lx ({:+.2} %), bound {:.2} %",
        100.0 * (ours - theirs) / theirs,
        100.0 * bound / theirs
    );
    assert!(
        (ours - theirs).abs() <= bound,
        "{case:?}: interreflected light {ours:.3} lx against Radiance's {theirs:.3} lx \
         ({:+.2} %), more than the bound {:.2} %",
        100.0 * (ours - theirs) / theirs,
        100.0 * bound / theirs
    );
}

#[test]
fn interreflection_within_radiance_noise_empty_room() {
    check_interreflection("inter_empty", Case::EmptyRoom, 4);
}

#[test]
fn interreflection_within_radiance_noise_table_and_chair() {
    check_interreflection("inter_table_chair", Case::TableChair, 4);
}

/// Issue 15's finding: with 16 luminaires, 6 desks and 6 chairs candela's interreflected
/// light was 3 % above Radiance's (and the direct light 8 % high in the desks' shadows).
/// The direct part is checked per point (0.5 %) in the furniture's shadows, where a shadow
/// ray in the plane of a patch edge used to pass (see `edge.rs`); the interreflected part
/// within the coarse runs' noise, which at this size is about 6 % (32 points, 4 runs): too
/// loose to catch 3 % alone (the benchmark's high-quality run is the 0.5 % check). It
/// failed once in CI when each run drew its own random numbers (`-u+`): candela's figure
/// was the bit-identical 148.012 lx, Radiance's two runs averaged 139.6 lx where eight more
/// ranged 142.8-153.0.
#[test]
fn furnished_office_interreflection_excess() {
    check_interreflection("furnished_office_excess", Case::FurnishedOffice, 4);
}

/// Issue 14, item 5: the demo room exported (luminaire as a point: rtrace's sampling of
/// the real 0.53 m disk at 4 opening sizes is itself 2-5 % off, high as a `ring` and low as
/// a 32-cornered polygon, where its point source agrees with candela to 0.01 %) gives
/// rtrace's direct work-plane illuminance within 1 % of candela's.
#[test]
fn exported_demo_room_direct_matches_candela() {
    let Some(rad) = radiance_or_skip("exported_demo_room") else {
        return;
    };
    let dir = work_dir("demo_room");
    let path = crate::util::fixture("scenes/table-chair.toml");
    let scene = candela::scene::load(&path).unwrap().0;
    let (dists, lums) = super::common::luminaires(&scene, true);
    let opts = candela::radiance::ExportOptions {
        point_sources: true,
    };
    let out = candela::radiance::export_scene(&scene, &dists, &opts).unwrap();
    for (name, text) in &out.files {
        std::fs::write(dir.join(name), text).unwrap();
    }
    rad.oconv(&dir, &["scene.rad"]);
    let mut extra: Vec<glam::DVec3> = lums.iter().map(|l| l.position).collect();
    let g = &scene.grids[0];
    extra.extend(g.points());
    let mesh = candela::mesh::build(&scene).unwrap();
    let geom = candela::radiosity::Geometry::new(&mesh, &extra);
    let pts = g.points();
    let r = rad.lux(&dir, DIRECT, &pts, g.normal(), 0);
    let mut failures = Vec::new();
    for (p, e) in pts.iter().zip(&r) {
        let c = candela::radiosity::direct::illuminance_at(&geom, &lums, *p, g.normal(), &[]).0;
        if candela::radiosity::grid::inside_solid(&geom, *p) {
            continue;
        }
        if (c - e).abs() > 0.01 * e + 1e-3 {
            failures.push(format!("{p:.3?}: candela {c:.3} lx, rtrace {e:.3} lx"));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
