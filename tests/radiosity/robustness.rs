//! Degenerate and extreme geometry (AC-14), thread-count independence, the grid against the
//! patches and the dumps read back.

use super::*;

#[test]
fn ac14_grazing_sliver_tiny_huge_and_scale() {
    // Grazing: 1000 cd at height h over a point 1 m away horizontally.
    let m = box_room(DVec3::new(4.0, 4.0, 4.0), 1.0, 0.0);
    for (h, want) in [
        (0.1, 98.5185336842),
        (1e-3, 0.999998500002),
        (1e-6, 9.99999999998e-4),
    ] {
        let src = DVec3::new(1.0, 2.0, 1.0 + h);
        let g = Geometry::new(&m, &[src]);
        let (e, _) = illuminance_at(
            &g,
            &[lum(isotropic(1000.0), src)],
            DVec3::new(2.0, 2.0, 1.0),
            DVec3::Z,
            &[],
        );
        assert!(rel(e, want) < 1e-9, "h {h}: {e}");
    }
    // Tiny under huge: 1 mm² patch 1 m below the centre of a 2000 m × 2000 m plane.
    let small = square(
        DVec3::new(-5e-4, -5e-4, 0.0),
        DVec3::X * 1e-3,
        DVec3::Y * 1e-3,
    );
    let big = square(
        DVec3::new(-1000.0, -1000.0, 1.0),
        DVec3::Y * 2000.0,
        DVec3::X * 2000.0,
    );
    let g = coupling(&small, DVec3::Z, &big, -DVec3::Z);
    assert!(rel(g / 1e-6, 0.999999181691) < 1e-9, "{}", g / 1e-6);
    assert!(rel(g / 4e6, 2.499998e-13) < 1e-6, "{:e}", g / 4e6);
    // Scale invariance of F.
    let a = square(DVec3::ZERO, DVec3::X, DVec3::Y * 2.0);
    let b = square(DVec3::new(0.3, 0.0, 0.0), DVec3::Y * 2.0, DVec3::Z * 0.7);
    let f0 = coupling(&a, DVec3::Z, &b, DVec3::X);
    for s in [1e-3, 1e3] {
        let sa: Vec<DVec3> = a.iter().map(|v| *v * s).collect();
        let sb: Vec<DVec3> = b.iter().map(|v| *v * s).collect();
        let f = coupling(&sa, DVec3::Z, &sb, DVec3::X) / (s * s);
        assert!(rel(f, f0) < 1e-12, "scale {s}: {f} vs {f0}");
    }
    // A room with 1000:1 slivers solves without NaN and balances.
    let mut m = Mesh::default();
    add_rect(
        &mut m,
        DVec3::ZERO,
        DVec3::X,
        DVec3::Y,
        1,
        1000,
        0.7,
        "floor",
    );
    add_rect(&mut m, DVec3::Z, DVec3::Y, DVec3::X, 1, 1, 0.7, "ceiling");
    let l = [lum(isotropic(10.0), DVec3::new(0.5, 0.5, 0.5))];
    let (_, r) = run(&m, &l, &SolveOptions::default());
    assert!(
        r.exitance
            .iter()
            .flatten()
            .all(|v| v.is_finite() && *v >= 0.0)
    );
    assert!(r.balance.closure() < 1e-9);
}

#[test]
fn same_bits_on_one_and_two_threads() {
    let mut m = box_room(DVec3::new(3.0, 3.0, 2.5), 3.0, 0.6);
    add_block(
        &mut m,
        DVec3::new(1.0, 1.0, 0.0),
        DVec3::new(2.0, 1.5, 0.7),
        4.0,
        0.4,
        "table",
    );
    let l = [lum(isotropic(200.0), DVec3::new(1.5, 1.5, 2.4))];
    let go = |threads: usize, solver: Solver| {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        pool.install(|| {
            let opts = SolveOptions {
                solver,
                ..Default::default()
            };
            run(&m, &l, &opts).1
        })
    };
    for solver in [Solver::ConjugateGradient, Solver::Progressive] {
        let (a, b) = (go(1, solver), go(2, solver));
        assert_eq!(a.exitance, b.exitance);
        assert_eq!(a.direct_lux, b.direct_lux);
        assert_eq!(a.work, b.work);
    }
}

#[test]
fn grid_matches_patch_irradiance_and_dumps_read_back() {
    let rho = 0.6;
    let m = box_room(DVec3::new(3.0, 3.0, 3.0), 2.0, rho);
    let l = [lum(isotropic(100.0), DVec3::new(1.2, 1.4, 2.0))];
    let (g, r) = run(&m, &l, &SolveOptions::default());
    // Floor patch 7 spans [0.5,1.0] × [0.5,1.0]: the mean of a fine grid over it is its
    // irradiance B/ρ.
    let i = 7;
    let c = g.centroids[i];
    assert!((c - DVec3::new(0.75, 0.75, 0.0)).length() < 1e-12);
    let pts: Vec<DVec3> = (0..8)
        .flat_map(|a| (0..8).map(move |b| (a, b)))
        .map(|(a, b)| {
            DVec3::new(
                0.5 + (a as f64 + 0.5) / 16.0,
                0.5 + (b as f64 + 0.5) / 16.0,
                0.0,
            )
        })
        .collect();
    let (vals, rays) = candela::radiosity::grid::illuminance(&g, &l, &r, &pts, DVec3::Z);
    assert_eq!(rays, 0);
    let mean = vals.iter().map(|v| v.lux).sum::<f64>() / vals.len() as f64;
    let want = r.exitance[i][0] / rho;
    assert!(rel(mean, want) < 0.01, "{mean} vs {want}");
    // Round trip through the dumps.
    use candela::radiosity::dump;
    let f = std::path::Path::new("dump.csv");
    let n = m.patches.len();
    let lux = r.illuminance_lux(&m);
    let back = dump::read_radiosity(f, &dump::radiosity_csv(&m, &r.exitance, &lux), n).unwrap();
    assert_eq!(back.exitance, r.exitance);
    assert_eq!(back.illuminance_lux, lux);
    let direct = dump::direct_csv(&m, &r.direct_lux);
    assert_eq!(dump::read_direct(f, &direct, n).unwrap(), r.direct_lux);
    assert_eq!(
        dump::read_convergence(f, &dump::convergence_csv(&r.log)).unwrap(),
        r.log
    );
    assert!(dump::read_direct(f, &direct, 3).is_err());
}
