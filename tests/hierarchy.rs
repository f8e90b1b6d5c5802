//! The hierarchical solver: closure, agreement with the dense matrix, stiff enclosures,
//! openings, determinism and work counts.

use candela::mesh::Mesh;
use candela::radiosity::hierarchy::{DEFAULT_TOLERANCE, Hierarchy};
use candela::radiosity::result::luminous;
use candela::radiosity::stop::StopReason;
use candela::radiosity::transport::Coupling;
use candela::radiosity::{
    Geometry, Luminaire, Radiosity, SolveOptions, Solver, StopRule, direct, solve,
};
use glam::{DMat3, DVec3};

use super::radiosity::{add_block, add_rect, box_room, isotropic};

fn rho_of(m: &Mesh) -> Vec<[f64; 3]> {
    m.patches.iter().map(|p| p.reflectance).collect()
}

fn solve_on(g: &Geometry, m: &Mesh, lum: &Luminaire, solver: Solver, stop: &str) -> Radiosity {
    let d = direct(g, std::slice::from_ref(lum));
    let opts = SolveOptions {
        solver,
        stop: StopRule::parse(stop).unwrap(),
        ..Default::default()
    };
    solve(g, &rho_of(m), &d, &opts, None).unwrap()
}

/// Area-weighted L1 distance of luminous exitance, relative.
fn l1(a: &Radiosity, b: &Radiosity, areas: &[f64]) -> f64 {
    let (mut num, mut den) = (0.0, 0.0);
    for ((ea, eb), area) in a.exitance.iter().zip(&b.exitance).zip(areas) {
        let (x, y) = (luminous(ea), luminous(eb));
        num += (x - y).abs() * area;
        den += y.abs() * area;
    }
    num / den
}

/// The room of the benchmark in small: 4 × 5 × 3 m with a table-sized block.
fn furnished(per_m: f64) -> (Mesh, DVec3) {
    let size = DVec3::new(4.0, 5.0, 3.0);
    let mut m = box_room(size, per_m, 0.5);
    add_block(
        &mut m,
        DVec3::new(1.4, 2.1, 0.0),
        DVec3::new(2.6, 2.9, 0.75),
        per_m,
        0.6,
        "table",
    );
    (m, size)
}

#[test]
fn closure_is_held_in_a_closed_room() {
    let size = DVec3::new(4.0, 5.0, 3.0);
    let m = box_room(size, 4.0, 0.5);
    let g = Geometry::new(&m, &[]).with_enclosure(size, vec![]);
    let lux = vec![100.0; g.len()];
    let (h, _) = Hierarchy::new(&g, &rho_of(&m), &lux, DEFAULT_TOLERANCE);
    // The node kernels alone leave row sums off by a few percent at worst...
    assert!(
        h.closure_gap > 1e-4 && h.closure_gap < 0.05,
        "{}",
        h.closure_gap
    );
    // ...and the symmetric scaling puts every one back to 1.
    let sums = h.gather(&vec![[1.0; 3]; g.len()]);
    for (s, a) in sums.iter().zip(&g.areas_m2) {
        assert!((s[0] / a - 1.0).abs() < 1e-9, "{}", s[0] / a);
    }
    // Far fewer links than the dense matrix has pairs.
    let pairs = (g.len() * (g.len() - 1) / 2) as u64;
    assert!(h.links * 10 < pairs, "{} links for {pairs} pairs", h.links);
}

#[test]
fn tolerance_zero_is_the_dense_matrix() {
    let (m, _) = furnished(2.0);
    let src = DVec3::new(2.0, 2.5, 2.9);
    let g = Geometry::new(&m, &[src]);
    let lux = vec![100.0; g.len()];
    let (h, _) = Hierarchy::new(&g, &rho_of(&m), &lux, 0.0);
    let (dense, _) = candela::radiosity::transport::matrix(&g);
    let n = g.len();
    let x: Vec<[f64; 3]> = (0..n)
        .map(|i| [1.0 + (i % 7) as f64, 2.0, 0.5 + (i % 3) as f64])
        .collect();
    let y = h.gather(&x);
    for i in 0..n {
        let want: f64 = (0..n).map(|j| dense[i * n + j] * x[j][0]).sum();
        assert!(
            (y[i][0] - want).abs() <= 1e-12 * want.abs().max(1e-300),
            "{i}"
        );
    }
}

#[test]
fn agrees_with_the_dense_solve_in_a_furnished_room() {
    let (m, size) = furnished(5.0);
    let src = DVec3::new(2.0, 2.5, 2.9);
    let lum = Luminaire::new(isotropic(300.0), src, DMat3::IDENTITY, 1.0);
    let g = Geometry::new(&m, &[src]).with_enclosure(size, vec![]);
    let dense = solve_on(&g, &m, &lum, Solver::ConjugateGradient, "error:0.0001%");
    let hier = solve_on(&g, &m, &lum, Solver::Hierarchical, "error:0.0001%");
    assert_eq!(hier.solver, "hierarchical");
    let e = l1(&hier, &dense, &g.areas_m2);
    assert!(e < 5e-3, "L1 {e}");
    assert!(
        hier.balance.closure() < 1e-9,
        "{:e}",
        hier.balance.closure()
    );
    assert!(hier.work.links > 0 && hier.work.rays() > 0);
    assert!(hier.work.form_factor_pairs < dense.work.form_factor_pairs / 4);
}

/// Σ B A against the enclosure's exact ρ Φ / (1 − ρ), on a mesh too big for `Auto` to
/// solve densely.
fn stiff_error(rho: f64) -> (f64, Radiosity) {
    let size = DVec3::new(4.0, 5.0, 3.0);
    let m = box_room(size, 6.0, rho);
    let src = DVec3::new(1.3, 2.1, 2.4);
    let lum = Luminaire::new(isotropic(100.0), src, DMat3::IDENTITY, 1.0);
    let g = Geometry::new(&m, &[src]).with_enclosure(size, vec![]);
    assert!(g.len() > candela::radiosity::solve::DENSE_MAX_PATCHES);
    let r = solve_on(&g, &m, &lum, Solver::Auto, "error:0.1%");
    let total: f64 = (0..g.len()).map(|i| r.exitance[i][0] * g.areas_m2[i]).sum();
    let incident = r.balance.emitted_lm - r.balance.lost_direct_lm;
    (
        (total - rho * incident / (1.0 - rho)).abs() / (rho * incident / (1.0 - rho)),
        r,
    )
}

#[test]
fn stiff_enclosures_converge_on_the_hierarchy() {
    println!("rho    solver        links  iterations  est.error  true error");
    for rho in [0.9, 0.99, 0.999] {
        let (err, r) = stiff_error(rho);
        println!(
            "{rho:<6} {:<12} {:>7} {:>10}  {:>9.2e}  {:>9.2e}",
            r.solver,
            r.work.links,
            r.work.iterations,
            r.log.last().unwrap().error_estimate,
            err
        );
        assert_eq!(r.solver, "hierarchical");
        assert_eq!(r.stop_reason, StopReason::Converged);
        assert!(err < 5e-3, "rho {rho}: {err}");
        assert!(r.exitance.iter().flatten().all(|v| v.is_finite()));
    }
}

#[test]
fn an_opening_lets_light_out() {
    // The room without its ceiling: the target row sums drop by the form factor to the
    // opening, and the solve agrees with the dense one.
    let size = DVec3::new(3.0, 3.0, 2.5);
    let mut m = Mesh::default();
    let (x, y, z) = (DVec3::X * size.x, DVec3::Y * size.y, DVec3::Z * size.z);
    let k = 6;
    add_rect(&mut m, DVec3::ZERO, x, y, k, k, 0.6, "floor");
    add_rect(&mut m, DVec3::ZERO, z, x, k, k, 0.6, "walls");
    add_rect(&mut m, y, x, z, k, k, 0.6, "walls");
    add_rect(&mut m, DVec3::ZERO, y, z, k, k, 0.6, "walls");
    add_rect(&mut m, x, z, y, k, k, 0.6, "walls");
    let opening = vec![z, z + x, z + x + y, z + y];
    let src = DVec3::new(1.5, 1.5, 2.0);
    let lum = Luminaire::new(isotropic(100.0), src, DMat3::IDENTITY, 1.0);
    let g = Geometry::new(&m, &[src]).with_enclosure(size, vec![opening]);
    let dense = solve_on(&g, &m, &lum, Solver::ConjugateGradient, "error:0.0001%");
    let hier = solve_on(&g, &m, &lum, Solver::Hierarchical, "error:0.0001%");
    let e = l1(&hier, &dense, &g.areas_m2);
    assert!(e < 5e-3, "L1 {e}");
    let lost = |r: &Radiosity| r.balance.lost_reflected_lm[0];
    assert!(lost(&dense) > 0.0);
    assert!((lost(&hier) / lost(&dense) - 1.0).abs() < 5e-3);
}

#[test]
fn same_bits_on_one_and_two_threads() {
    let (m, size) = furnished(4.0);
    let src = DVec3::new(2.0, 2.5, 2.9);
    let lum = Luminaire::new(isotropic(300.0), src, DMat3::IDENTITY, 1.0);
    let go = |threads: usize| {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        pool.install(|| {
            let g = Geometry::new(&m, &[src]).with_enclosure(size, vec![]);
            solve_on(&g, &m, &lum, Solver::Hierarchical, "error:0.1%")
        })
    };
    let (a, b) = (go(1), go(2));
    assert_eq!(a.exitance, b.exitance);
    assert_eq!(a.work, b.work);
}

#[test]
fn an_empty_room_casts_no_rays() {
    let size = DVec3::new(4.0, 5.0, 3.0);
    let m = box_room(size, 4.0, 0.5);
    let src = DVec3::new(2.0, 2.5, 2.9);
    let lum = Luminaire::new(isotropic(100.0), src, DMat3::IDENTITY, 1.0);
    let g = Geometry::new(&m, &[src]).with_enclosure(size, vec![]);
    let r = solve_on(&g, &m, &lum, Solver::Hierarchical, "error:1%");
    assert_eq!(r.work.rays(), 0);
    assert!(r.work.links > 0);
}
