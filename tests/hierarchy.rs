//! The hierarchical solver: closure, agreement with the dense matrix, stiff enclosures,
//! openings, determinism and work counts.

use candela::mesh::Mesh;
use candela::radiosity::hierarchy::{DEFAULT_TOLERANCE, Hierarchy, closure_stop};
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
    // ...and the symmetric scaling puts every one back to 1, within the stop that keeps
    // the closure to a tenth of the links' budget (1e-4 here, at ρ = 0.5).
    let stop = closure_stop(&rho_of(&m), DEFAULT_TOLERANCE);
    assert!(stop <= 1e-4 && stop * 10.0 < h.closure_gap, "{stop}");
    let sums = h.gather(&vec![[1.0; 3]; g.len()]);
    for (s, a) in sums.iter().zip(&g.areas_m2) {
        assert!((s[0] / a - 1.0).abs() <= stop, "{}", s[0] / a);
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

#[test]
fn grid_through_the_trees_matches_the_exact_sum() {
    use candela::radiosity::grid::{illuminance, patch_share};
    let (m, size) = furnished(8.0);
    let src = DVec3::new(2.0, 2.5, 2.9);
    let lum = Luminaire::new(isotropic(300.0), src, DMat3::IDENTITY, 1.0);
    let mut pts = Vec::new();
    for a in 0..6 {
        for b in 0..7 {
            // One ulp above the block's top: where rounding puts a workplane at the
            // table's height.
            let z = f64::from_bits(0.75f64.to_bits() + 1);
            pts.push(DVec3::new(0.3 + 0.6 * a as f64, 0.3 + 0.7 * b as f64, z));
        }
    }
    let mut with_src = pts.clone();
    with_src.push(src);
    let g = Geometry::new(&m, &with_src).with_enclosure(size, vec![]);
    assert!(g.len() > candela::radiosity::solve::DENSE_MAX_PATCHES);
    let r = solve_on(&g, &m, &lum, Solver::Auto, "error:0.01%");
    let (vals, _) = illuminance(&g, std::slice::from_ref(&lum), &r, &pts, DVec3::Z);
    let m_lum: Vec<f64> = r.exitance.iter().map(luminous).collect();
    let mut on_top = 0;
    for v in &vals {
        let exact: f64 = (0..g.len())
            .map(|j| patch_share(&g, &m_lum, v.position, DVec3::Z, j).0)
            .sum();
        let tree = v.lux - v.direct_lux;
        assert!(
            (tree / exact - 1.0).abs() < 5e-3,
            "{:?}: {tree} vs {exact}",
            v.position
        );
        // Points on the block's top see none of it.
        let p = v.position;
        if (1.4..=2.6).contains(&p.x) && (2.1..=2.9).contains(&p.y) {
            on_top += 1;
            let above: f64 = (0..g.len())
                .map(|j| patch_share(&g, &m_lum, p + DVec3::Z * 1e-7, DVec3::Z, j).0)
                .sum();
            assert!(
                (exact / above - 1.0).abs() < 1e-3,
                "{p:?}: {exact} vs {above} just above"
            );
        }
    }
    assert!(on_top > 0);
}

/// Several grids through one `GridLight` (what `solve` does with a scene's grids) give the
/// same bits as each grid on its own, in either order: nothing one grid computes leaks
/// into the next.
#[test]
fn grids_sharing_one_light_match_grids_alone() {
    use candela::radiosity::grid::{GridLight, illuminance_with};
    let (m, size) = furnished(8.0);
    let src = DVec3::new(2.0, 2.5, 2.9);
    let lum = Luminaire::new(isotropic(300.0), src, DMat3::IDENTITY, 1.0);
    let floor: Vec<DVec3> = (0..5)
        .map(|a| DVec3::new(0.4 + 0.8 * a as f64, 1.3, 0.05))
        .collect();
    let wall: Vec<DVec3> = (0..5)
        .map(|b| DVec3::new(0.01, 0.5 + 0.9 * b as f64, 1.2))
        .collect();
    let mut extra = vec![src];
    extra.extend(&floor);
    extra.extend(&wall);
    let g = Geometry::new(&m, &extra).with_enclosure(size, vec![]);
    assert!(g.len() > candela::radiosity::solve::DENSE_MAX_PATCHES);
    let r = solve_on(&g, &m, &lum, Solver::Auto, "error:1%");
    let lums = std::slice::from_ref(&lum);
    let alone = |pts: &[DVec3], n: DVec3| illuminance_with(&g, lums, &r, pts, n, DEFAULT_TOLERANCE);
    let light = GridLight::new(&g, lums, &r, DEFAULT_TOLERANCE);
    let shared_wall = light.illuminance(&wall, DVec3::X);
    let shared_floor = light.illuminance(&floor, DVec3::Z);
    assert_eq!(shared_floor, alone(&floor, DVec3::Z));
    assert_eq!(shared_wall, alone(&wall, DVec3::X));
    assert!(shared_floor.0.iter().all(|v| v.lux > 0.0));
    assert!(shared_wall.0.iter().all(|v| v.lux > 0.0));
}

#[test]
fn grid_points_inside_a_solid_are_left_out() {
    use candela::radiosity::grid::{illuminance, inside_solid, stats};
    let (m, size) = furnished(2.0);
    let src = DVec3::new(2.0, 2.5, 2.9);
    let lum = Luminaire::new(isotropic(300.0), src, DMat3::IDENTITY, 1.0);
    let inside = DVec3::new(2.0, 2.5, 0.4);
    let on_top = DVec3::new(2.0, 2.5, 0.75);
    let open = DVec3::new(0.5, 0.5, 0.75);
    let g = Geometry::new(&m, &[src, inside, on_top, open]).with_enclosure(size, vec![]);
    assert!(inside_solid(&g, inside));
    assert!(!inside_solid(&g, on_top) && !inside_solid(&g, open));
    let r = solve_on(&g, &m, &lum, Solver::Auto, "error:1%");
    let pts = [inside, on_top, open];
    let (vals, _) = illuminance(&g, std::slice::from_ref(&lum), &r, &pts, DVec3::Z);
    assert!(vals[0].inside && vals[0].lux == 0.0);
    assert!(!vals[1].inside && vals[1].lux > 0.0);
    let (avg, min, _, _) = stats(&vals);
    assert_eq!(min, vals[1].lux.min(vals[2].lux));
    assert!((avg - 0.5 * (vals[1].lux + vals[2].lux)).abs() < 1e-12);
}

#[test]
fn auto_keeps_the_dense_matrix_for_a_bright_scene_without_a_room() {
    use candela::radiosity::solve::chosen_solver;
    let size = DVec3::new(4.0, 5.0, 3.0);
    let opts = SolveOptions::default();
    for (rho, enclosed, want) in [
        (0.9, true, Solver::Hierarchical),
        (0.9, false, Solver::ConjugateGradient),
        (0.5, false, Solver::Hierarchical),
    ] {
        let m = box_room(size, 6.0, rho);
        let mut g = Geometry::new(&m, &[]);
        if enclosed {
            g = g.with_enclosure(size, vec![]);
        }
        assert!(g.len() > candela::radiosity::solve::DENSE_MAX_PATCHES);
        assert_eq!(
            chosen_solver(&g, &rho_of(&m), &opts),
            want,
            "rho {rho}, enclosed {enclosed}"
        );
    }
    // Too big for the dense matrix: the hierarchy whatever the reflectance.
    let m = box_room(size, 6.0, 0.9);
    let g = Geometry::new(&m, &[]);
    let small = SolveOptions {
        matrix_budget_bytes: 1 << 20,
        ..Default::default()
    };
    assert_eq!(chosen_solver(&g, &rho_of(&m), &small), Solver::Hierarchical);
}
