//! The Monte Carlo reference (radiosity::monte_carlo) on analytic answers: the closed
//! enclosure's mean reflected illuminance (AC-09), its stated standard error against the
//! spread of reruns, and the same bytes on any number of threads.

use candela::radiosity::monte_carlo::{PathOptions, PathTracer, PointEstimate, mean_reflected};

use super::*;

/// `count` points drawn uniformly over the surface of `m` (every patch a parallelogram of
/// the same area in `box_room`), with their normals: their mean estimates the area mean
/// without bias, and their spread gives its standard error.
fn uniform_surface_points(m: &Mesh, count: usize, seed: u64) -> Vec<(DVec3, DVec3)> {
    let mut state = seed;
    let mut uniform = move || {
        // A 64-bit LCG (Knuth's MMIX constants) is plenty for placing points.
        state = state
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (state >> 11) as f64 / (1u64 << 53) as f64
    };
    (0..count)
        .map(|_| {
            let k = ((uniform() * m.patches.len() as f64) as usize).min(m.patches.len() - 1);
            let p = &m.patches[k];
            let c: Vec<DVec3> = p.corners.iter().map(|&k| m.vertices[k as usize]).collect();
            let (s, t) = (uniform(), uniform());
            (c[0] + (c[1] - c[0]) * s + (c[3] - c[0]) * t, p.normal)
        })
        .collect()
}

/// The area mean of the reflected illuminance over a closed uniform-ρ room with a point
/// source of flux Φ inside is exactly ρΦ / (A (1 − ρ)), whatever the room's shape.
fn enclosure_mean(rho: f64, points: usize) -> (f64, f64, f64, Vec<PointEstimate>) {
    let size = DVec3::new(4.0, 5.0, 3.0);
    let m = box_room(size, 2.0, rho);
    // Away from the walls: a source near one makes a bright spot that few paths find,
    // and the estimates' variance grows as the inverse square of its distance.
    let l = [lum(isotropic(100.0), DVec3::new(1.7, 2.6, 1.4))];
    let g = Geometry::new(&m, &[l[0].position]);
    let rho_v = reflectances(&m);
    let tracer = PathTracer::new(&g, &rho_v, &l);
    let pts = uniform_surface_points(&m, points, 11);
    let opts = PathOptions {
        paths_per_point: 1,
        seed: 5,
        ..Default::default()
    };
    let est = tracer.estimate(&pts, &opts);
    let area: f64 = g.areas_m2.iter().sum();
    let want = rho * l[0].flux_lm() / (area * (1.0 - rho));
    let n = est.len() as f64;
    let mean = est.iter().map(|e| e.reflected_lux).sum::<f64>() / n;
    // One path per random point: the estimates are independent and identically
    // distributed, so their spread gives the standard error of the mean, placement and
    // paths together.
    let var = est
        .iter()
        .map(|e| (e.reflected_lux - mean).powi(2))
        .sum::<f64>()
        / (n - 1.0);
    (mean, (var / n).sqrt(), want, est)
}

#[test]
fn monte_carlo_enclosure_mean_reflected_illuminance() {
    for (rho, points) in [(0.5, 100_000), (0.8, 200_000)] {
        let (mean, se, want, est) = enclosure_mean(rho, points);
        let (stated_mean, _) = mean_reflected(&est);
        println!(
            "rho {rho}: mean {mean:.4} lx +- {se:.4}, exact {want:.4}, {:+.3} %",
            100.0 * (mean / want - 1.0)
        );
        assert_eq!(stated_mean, mean);
        // Sharp enough to see a 1 % bias, and no more than 4 standard errors off.
        assert!(se < 3e-3 * want, "se {se} of {want}");
        assert!((mean - want).abs() < 4.0 * se, "{mean} vs {want} (se {se})");
    }
}

#[test]
fn monte_carlo_standard_error_matches_reruns() {
    // One point, 24 seeds: the spread of the estimates is the standard error the
    // estimator states (a forgotten square root or sample count would be off by 16x).
    let m = box_room(DVec3::new(4.0, 5.0, 3.0), 2.0, 0.5);
    let l = [lum(isotropic(100.0), DVec3::new(1.3, 2.1, 2.4))];
    let g = Geometry::new(&m, &[l[0].position]);
    let rho = reflectances(&m);
    let tracer = PathTracer::new(&g, &rho, &l);
    let p = [DVec3::new(2.0, 2.5, 0.8)];
    let runs: Vec<PointEstimate> = (0..24)
        .map(|seed| {
            let opts = PathOptions {
                paths_per_point: 256,
                seed,
                ..Default::default()
            };
            tracer.estimate_grid(&p, DVec3::Z, &opts)[0]
        })
        .collect();
    let n = runs.len() as f64;
    let mean = runs.iter().map(|e| e.reflected_lux).sum::<f64>() / n;
    let spread = (runs
        .iter()
        .map(|e| (e.reflected_lux - mean).powi(2))
        .sum::<f64>()
        / (n - 1.0))
        .sqrt();
    let stated = (runs.iter().map(|e| e.std_error_lx.powi(2)).sum::<f64>() / n).sqrt();
    println!("spread {spread:.4} lx, stated {stated:.4} lx");
    // 24 reruns know their spread to about 15 %: 0.6 to 1.6 is beyond 3 of those.
    assert!(
        spread > 0.6 * stated && spread < 1.6 * stated,
        "{spread} vs {stated}"
    );
}

#[test]
fn monte_carlo_same_numbers_on_any_thread_count() {
    let mut m = box_room(DVec3::new(3.0, 3.0, 2.5), 2.0, 0.5);
    add_block(
        &mut m,
        DVec3::new(1.0, 1.0, 0.0),
        DVec3::new(2.0, 2.0, 0.7),
        4.0,
        0.4,
        "block",
    );
    let l = [lum(isotropic(100.0), DVec3::new(1.5, 1.5, 2.2))];
    let pts: Vec<DVec3> = (0..9)
        .map(|k| DVec3::new(0.3 * (k % 3) as f64 + 0.6, 0.3 * (k / 3) as f64 + 0.6, 0.8))
        .collect();
    let mut extra = pts.clone();
    extra.push(l[0].position);
    let g = Geometry::new(&m, &extra);
    let rho = reflectances(&m);
    let tracer = PathTracer::new(&g, &rho, &l);
    let opts = PathOptions {
        paths_per_point: 64,
        ..Default::default()
    };
    let on = |threads: usize| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap()
            .install(|| tracer.estimate_grid(&pts, DVec3::Z, &opts))
    };
    let one = on(1);
    assert_eq!(one, on(3));
    assert!(
        one.iter()
            .all(|e| e.reflected_lux > 0.0 && e.std_error_lx > 0.0)
    );
}
