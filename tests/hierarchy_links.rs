//! The hierarchy's links follow the error, not the mesh: a table on legs over a fine
//! floor, against the dense solve.
//!
//! Each leg's four side planes cut the floor across the whole room. A node that reaches
//! behind another's plane cannot be linked on its four-point kernel, and when such pairs
//! were split outright the floor went down to single patches along every one of those
//! planes, one row of links per leg face and floor patch in line with it (the office of
//! issue 9: 11 of its 13 M links). Held to a bound on their transfer instead, those pairs
//! link at large nodes, and the solve stays as close to the dense one.

use candela::mesh::Mesh;
use candela::radiosity::result::luminous;
use candela::radiosity::{
    Geometry, Luminaire, Radiosity, SolveOptions, Solver, StopRule, direct, solve,
};
use glam::{DMat3, DVec3};

use super::radiosity::{add_block, add_rect, isotropic};

/// 4 × 5 × 3 m: a floor of 0.125 m patches, coarser walls and ceiling, a table of a
/// 1.2 × 0.8 m top on four 5 cm legs, finely meshed.
fn table_on_a_fine_floor() -> (Mesh, DVec3) {
    let size = DVec3::new(4.0, 5.0, 3.0);
    let mut m = Mesh::default();
    let (x, y, z) = (DVec3::X * size.x, DVec3::Y * size.y, DVec3::Z * size.z);
    add_rect(&mut m, DVec3::ZERO, x, y, 32, 40, 0.3, "floor");
    add_rect(&mut m, z, y, x, 10, 8, 0.8, "ceiling");
    add_rect(&mut m, DVec3::ZERO, z, x, 6, 8, 0.5, "walls");
    add_rect(&mut m, y, x, z, 8, 6, 0.5, "walls");
    add_rect(&mut m, DVec3::ZERO, y, z, 10, 6, 0.5, "walls");
    add_rect(&mut m, x, z, y, 6, 10, 0.5, "walls");
    let (lo, hi) = (DVec3::new(1.4, 2.1, 0.0), DVec3::new(2.6, 2.9, 0.75));
    add_block(&mut m, DVec3::new(lo.x, lo.y, 0.7), hi, 10.0, 0.5, "table");
    for (ax, ay) in [
        (lo.x, lo.y),
        (hi.x - 0.05, lo.y),
        (lo.x, hi.y - 0.05),
        (hi.x - 0.05, hi.y - 0.05),
    ] {
        let foot = DVec3::new(ax, ay, 0.0);
        add_block(
            &mut m,
            foot,
            foot + DVec3::new(0.05, 0.05, 0.7),
            20.0,
            0.5,
            "table",
        );
    }
    (m, size)
}

fn solve_with(g: &Geometry, m: &Mesh, lum: &Luminaire, solver: Solver) -> Radiosity {
    let d = direct(g, std::slice::from_ref(lum));
    let opts = SolveOptions {
        solver,
        stop: StopRule::parse("error:0.0001%").unwrap(),
        ..Default::default()
    };
    let rho: Vec<[f64; 3]> = m.patches.iter().map(|p| p.reflectance).collect();
    solve(g, &rho, &d, &opts, None).unwrap()
}

/// Area-weighted relative L1 distance of the interreflected luminous exitance (the
/// direct part is the same in both).
fn reflected_l1(a: &Radiosity, b: &Radiosity, areas: &[f64]) -> f64 {
    let (mut num, mut den) = (0.0, 0.0);
    for (i, area) in areas.iter().enumerate() {
        let x = luminous(&a.exitance[i]) - luminous(&a.direct_exitance[i]);
        let y = luminous(&b.exitance[i]) - luminous(&b.direct_exitance[i]);
        num += (x - y).abs() * area;
        den += y.abs() * area;
    }
    num / den
}

#[test]
fn links_grow_with_the_error_asked_for_not_with_the_planes_cutting_the_floor() {
    let (m, size) = table_on_a_fine_floor();
    let src = DVec3::new(2.0, 2.5, 2.9);
    let lum = Luminaire::new(isotropic(300.0), src, DMat3::IDENTITY, 1.0);
    let g = Geometry::new(&m, &[src]).with_enclosure(size, vec![]);
    let n = g.len() as u64;
    let dense = solve_with(&g, &m, &lum, Solver::ConjugateGradient);
    let hier = solve_with(&g, &m, &lum, Solver::Hierarchical);
    let e = reflected_l1(&hier, &dense, &g.areas_m2);
    println!(
        "{n} patches, {} links ({:.1} per patch), {} visibility rays, reflected L1 {e:.2e}",
        hier.work.links,
        hier.work.links as f64 / n as f64,
        hier.work.visibility_rays
    );
    assert!(e < 5e-3, "reflected L1 {e}");
    // 21.6 links per patch; splitting every straddling pair gave 30.3 here (61,793 links,
    // reflected L1 3.1e-3 as now).
    assert!(hier.work.links < 26 * n, "{} links", hier.work.links);
}
