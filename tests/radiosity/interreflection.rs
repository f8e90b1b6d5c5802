//! The interreflection: enclosure averages (AC-09), stiff rooms, stop rules and the work
//! done.

use super::*;

#[test]
fn ac09_enclosure_average_illuminance() {
    let rho = 0.5;
    let m = box_room(DVec3::new(4.0, 5.0, 3.0), 2.0, rho);
    let src = DVec3::new(1.3, 2.1, 2.4);
    let l = [lum(isotropic(100.0), src)];
    let phi = l[0].flux_lm();
    let (g, r) = run(&m, &l, &SolveOptions::default());
    let area: f64 = g.areas_m2.iter().sum();
    let mean_e = (0..g.len())
        .map(|i| r.exitance[i][0] * g.areas_m2[i])
        .sum::<f64>()
        / (rho * area);
    let want = phi / (area * (1.0 - rho));
    assert!(rel(mean_e, want) < 5e-3, "{mean_e} vs {want}");
    assert!(r.balance.closure() < 1e-9, "{:e}", r.balance.closure());
    assert_eq!(r.work.rays(), 0);
}

fn cube_mean_error(rho: f64, solver: Solver, stop: &str) -> (f64, Radiosity) {
    let m = box_room(DVec3::ONE, 4.0, rho);
    let src = DVec3::new(0.5, 0.5, 0.9);
    let l = [lum(isotropic(100.0), src)];
    let phi = l[0].flux_lm();
    let opts = SolveOptions {
        solver,
        stop: StopRule::parse(stop).unwrap(),
        ..Default::default()
    };
    let (g, r) = run(&m, &l, &opts);
    let area: f64 = g.areas_m2.iter().sum();
    let total: f64 = (0..g.len()).map(|i| r.exitance[i][0] * g.areas_m2[i]).sum();
    // Exact: ΣBA = ρ Φ_incident / (1 − ρ) (Φ_incident: what the direct stage put down).
    let _ = area;
    let exact = rho * (phi - r.balance.lost_direct_lm) / (1.0 - rho);
    (rel(total, exact), r)
}

#[test]
fn stiff_enclosures_converge_and_log_iterations() {
    println!("rho    solver               iterations  est.error   true error");
    for rho in [0.9, 0.99, 0.999] {
        for solver in [Solver::ConjugateGradient, Solver::Progressive] {
            let (err, r) = cube_mean_error(rho, solver, "error:0.1%");
            let last = r.log.last().unwrap();
            println!(
                "{rho:<6} {:<20} {:>10}  {:>9.2e}  {:>9.2e}",
                r.solver, r.work.iterations, last.error_estimate, err
            );
            assert_eq!(r.stop_reason, StopReason::Converged);
            assert!(err < 5e-3, "rho {rho} {}: {err}", r.solver);
            assert!(r.balance.closure() < 1e-9, "{:e}", r.balance.closure());
            assert!(r.exitance.iter().flatten().all(|v| v.is_finite()));
        }
    }
}

#[test]
fn defaults_reach_one_percent_at_rho_099() {
    let (err, r) = cube_mean_error(0.99, Solver::Auto, stop_default());
    assert_eq!(r.stop_reason, StopReason::Converged);
    assert!(r.log.last().unwrap().error_estimate <= 0.01);
    assert!(err < 0.01, "{err}");
}

fn stop_default() -> &'static str {
    candela::radiosity::stop::DEFAULT_RULE
}

#[test]
fn no_needless_work() {
    // Every reflectance 0: no form factor at all.
    let m = box_room(DVec3::new(3.0, 3.0, 3.0), 2.0, 0.0);
    let l = [lum(isotropic(100.0), DVec3::splat(1.5))];
    let (_, r) = run(&m, &l, &SolveOptions::default());
    assert_eq!(r.solver, "none");
    assert_eq!(r.work.form_factor_rows + r.work.form_factor_pairs, 0);
    assert_eq!(r.work.rays(), 0);
    assert!(r.balance.closure() < 1e-9);
    // A block on the floor: shadow rays and visibility rays, and a shadow under it.
    let mut m = box_room(DVec3::new(3.0, 3.0, 3.0), 2.0, 0.5);
    add_block(
        &mut m,
        DVec3::new(1.0, 1.0, 0.5),
        DVec3::new(2.0, 2.0, 1.0),
        2.0,
        0.5,
        "block",
    );
    let src = DVec3::new(1.5, 1.5, 2.5);
    let g = Geometry::new(&m, &[src]);
    assert!(g.can_occlude());
    let walls = g.occluder.iter().filter(|o| !**o).count();
    assert_eq!(walls, 6 * 36, "room patches are not occluders");
    let (e, rays) = illuminance_at(
        &g,
        &[lum(isotropic(100.0), src)],
        DVec3::new(1.5, 1.5, 0.0),
        DVec3::Z,
        &[],
    );
    assert_eq!((e, rays), (0.0, 1));
    let (_, r) = run(&m, &[lum(isotropic(100.0), src)], &SolveOptions::default());
    assert!(r.work.direct_rays > 0 && r.work.visibility_rays > 0);
    assert!(r.work.pairs_culled > 0);
    assert!(r.balance.closure() < 1e-9);
}
/// A stiff furnished room (ρ = 0.95 everywhere, a block casting shadows): progressive
/// refinement with overshooting must reach `error:1%` within a bounded number of shots
/// and agree with conjugate gradient within 1%. Before the fix a patch holding negative
/// unshot flux overshot again on every pick, sent out nothing net, and was picked forever
/// (the demo room at ρ = 0.95 stalled with the unshot flux frozen).
#[test]
fn progressive_does_not_stall_in_a_stiff_furnished_room() {
    let rho = 0.95;
    let mut m = box_room(DVec3::new(3.0, 3.5, 2.5), 3.0, rho);
    add_block(
        &mut m,
        DVec3::new(1.0, 1.2, 0.7),
        DVec3::new(2.2, 2.0, 0.75),
        3.0,
        rho,
        "table",
    );
    add_block(
        &mut m,
        DVec3::new(0.4, 0.4, 0.0),
        DVec3::new(0.8, 0.8, 0.45),
        3.0,
        rho,
        "chair",
    );
    let l = [lum(isotropic(300.0), DVec3::new(1.5, 1.7, 2.4))];
    let n = m.patches.len() as u64;
    let budget = 400 * n;
    let solve_with = |solver, stop: &str| {
        let opts = SolveOptions {
            solver,
            stop: StopRule::parse(stop).unwrap(),
            ..Default::default()
        };
        run(&m, &l, &opts)
    };
    let (g, pr) = solve_with(
        Solver::Progressive,
        &format!("error:1%,iterations:{budget}"),
    );
    let (_, cg) = solve_with(Solver::ConjugateGradient, "error:0.01%");
    println!(
        "{n} patches: progressive {} shots ({:.1} sweeps), cg {} iterations",
        pr.work.iterations,
        pr.work.iterations as f64 / n as f64,
        cg.work.iterations
    );
    assert_eq!(pr.stop_reason, StopReason::Converged);
    assert!(pr.work.iterations < budget);
    assert!(pr.log.last().unwrap().error_estimate <= 0.01);
    let total = |r: &Radiosity| -> f64 {
        (0..g.len())
            .map(|i| r.exitance[i][0] * g.areas_m2[i])
            .sum::<f64>()
    };
    // Shooting leaves the unshot flux (times ρ/(1−ρ)) still to come; the ambient term
    // stands in for it, as the display does.
    let amb: f64 = pr.ambient[0] * g.areas_m2.iter().sum::<f64>();
    let e = rel(total(&pr) + amb * rho, total(&cg));
    let e_plain = rel(total(&pr), total(&cg));
    println!("total exitance vs cg: {e_plain:.4} plain, {e:.4} with ambient");
    assert!(e_plain < 0.01, "{e_plain}");
    assert!(pr.balance.closure() < 1e-9, "{:e}", pr.balance.closure());
    assert!(pr.exitance.iter().flatten().all(|v| v.is_finite()));
}
