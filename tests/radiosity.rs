//! The direct and interreflection stages against analytic answers
//! (../shared/research/analytic_cases.md AC-01..AC-14), on meshes built here.

use std::sync::Arc;

use candela::mesh::{Mesh, Patch};
use candela::photometry::{Distribution, IntensityModel, LuminaireInfo, Symmetry};
use candela::radiosity::direct::illuminance_at;
use candela::radiosity::form_factor::{coupling, exact_coupling, point_to_polygon};
use candela::radiosity::stop::StopReason;
use candela::radiosity::{
    Geometry, Luminaire, Radiosity, SolveOptions, Solver, StopRule, direct, solve, transport,
};
use glam::{DMat3, DVec3};

/// Append an `nu × nv` grid of quads spanning `origin + s u + t v` (s, t in [0, 1]); the
/// front faces `u × v`.
#[allow(clippy::too_many_arguments)]
pub fn add_rect(
    m: &mut Mesh,
    origin: DVec3,
    u: DVec3,
    v: DVec3,
    nu: usize,
    nv: usize,
    rho: f64,
    obj: &str,
) {
    let object = match m.objects.iter().position(|o| o == obj) {
        Some(k) => k as u32,
        None => {
            m.objects.push(obj.to_string());
            (m.objects.len() - 1) as u32
        }
    };
    let base = m.vertices.len() as u32;
    for b in 0..=nv {
        for a in 0..=nu {
            m.vertices
                .push(origin + u * (a as f64 / nu as f64) + v * (b as f64 / nv as f64));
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
                object,
            });
        }
    }
}

/// A closed box [0,sx]×[0,sy]×[0,sz], all faces inward, `n` patches per metre (at least 1
/// per side), uniform reflectance.
pub fn box_room(size: DVec3, per_m: f64, rho: f64) -> Mesh {
    let mut m = Mesh::default();
    let c = |x: f64| ((x * per_m).round() as usize).max(1);
    let (x, y, z) = (DVec3::X * size.x, DVec3::Y * size.y, DVec3::Z * size.z);
    add_rect(
        &mut m,
        DVec3::ZERO,
        x,
        y,
        c(size.x),
        c(size.y),
        rho,
        "floor",
    );
    add_rect(&mut m, z, y, x, c(size.y), c(size.x), rho, "ceiling");
    add_rect(
        &mut m,
        DVec3::ZERO,
        z,
        x,
        c(size.z),
        c(size.x),
        rho,
        "walls",
    );
    add_rect(&mut m, y, x, z, c(size.x), c(size.z), rho, "walls");
    add_rect(
        &mut m,
        DVec3::ZERO,
        y,
        z,
        c(size.y),
        c(size.z),
        rho,
        "walls",
    );
    add_rect(&mut m, x, z, y, c(size.z), c(size.y), rho, "walls");
    m
}

/// A solid axis-aligned block from `lo` to `hi`, faces outward.
pub fn add_block(m: &mut Mesh, lo: DVec3, hi: DVec3, per_m: f64, rho: f64, obj: &str) {
    let d = hi - lo;
    let c = |x: f64| ((x * per_m).round() as usize).max(1);
    let (x, y, z) = (DVec3::X * d.x, DVec3::Y * d.y, DVec3::Z * d.z);
    add_rect(m, lo, y, x, c(d.y), c(d.x), rho, obj); // bottom, facing -z
    add_rect(m, lo + z, x, y, c(d.x), c(d.y), rho, obj); // top
    add_rect(m, lo, x, z, c(d.x), c(d.z), rho, obj); // y = lo, facing -y
    add_rect(m, lo + y, z, x, c(d.z), c(d.x), rho, obj); // facing +y
    add_rect(m, lo, z, y, c(d.z), c(d.y), rho, obj); // x = lo, facing -x
    add_rect(m, lo + x, y, z, c(d.y), c(d.z), rho, obj); // facing +x
}

fn rotational(f: impl Fn(f64) -> f64, step: f64) -> Arc<dyn IntensityModel> {
    let n = (180.0 / step).round() as usize;
    let g: Vec<f64> = (0..=n).map(|k| k as f64 * step).collect();
    let i: Vec<f64> = g.iter().map(|&x| f(x)).collect();
    Arc::new(
        Distribution::new(
            vec![0.0],
            g,
            i,
            Symmetry::Rotational,
            LuminaireInfo::named("t"),
        )
        .unwrap(),
    )
}

pub fn isotropic(cd: f64) -> Arc<dyn IntensityModel> {
    rotational(|_| cd, 90.0)
}

fn lum(model: Arc<dyn IntensityModel>, at: DVec3) -> Luminaire {
    Luminaire::new(model, at, DMat3::IDENTITY, 1.0)
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

fn reflectances(m: &Mesh) -> Vec<[f64; 3]> {
    m.patches.iter().map(|p| p.reflectance).collect()
}

fn run(m: &Mesh, lums: &[Luminaire], opts: &SolveOptions) -> (Geometry, Radiosity) {
    let pts: Vec<DVec3> = lums.iter().map(|l| l.position).collect();
    let g = Geometry::new(m, &pts);
    let d = direct(&g, lums);
    let r = solve(&g, &reflectances(m), &d, opts, None).unwrap();
    (g, r)
}

#[test]
fn ac01_inverse_square_and_cosine() {
    let m = box_room(DVec3::new(10.0, 10.0, 4.0), 1.0, 0.0);
    let src = DVec3::new(5.0, 5.0, 2.0);
    let g = Geometry::new(&m, &[src]);
    let l = [lum(isotropic(1000.0), src)];
    for (r, table) in [
        (0.0, 250.0),
        (1.0, 178.8854),
        (2.0, 88.3883),
        (3.0, 42.6692),
    ] {
        let d: f64 = (4.0_f64 + r * r).sqrt();
        let (eh, ev) = (1000.0 * 2.0 / d.powi(3), 1000.0 * r / d.powi(3));
        assert!((eh - table).abs() < 1e-4);
        let p = DVec3::new(5.0 + r, 5.0, 0.0);
        let (e, rays) = illuminance_at(&g, &l, p, DVec3::Z, &[]);
        assert!(rel(e, eh) < 1e-8, "r {r}: {e}");
        assert_eq!(rays, 0, "an empty convex room casts no shadow rays");
        if r > 0.0 {
            let (e, _) = illuminance_at(&g, &l, p, -DVec3::X, &[]);
            assert!(rel(e, ev) < 1e-8, "vertical r {r}: {e}");
        }
    }
}

#[test]
fn ac02_distribution_orientation_and_flux() {
    let m = box_room(DVec3::new(10.0, 10.0, 4.0), 1.0, 0.0);
    let src = DVec3::new(5.0, 5.0, 2.0);
    let g = Geometry::new(&m, &[src]);
    // (a) cosine distribution, 1° table.
    let cosine = rotational(|g: f64| 1000.0 * g.to_radians().cos().max(0.0), 1.0);
    let l = [lum(cosine, src)];
    for (r, want) in [(0.0, 250.0), (1.0, 160.0), (2.0, 62.5), (3.0, 23.6686391)] {
        let (e, _) = illuminance_at(&g, &l, DVec3::new(5.0 + r, 5.0, 0.0), DVec3::Z, &[]);
        assert!(rel(e, want) < 1e-3, "r {r}: {e}");
    }
    assert!(rel(l[0].flux_lm(), 1000.0 * std::f64::consts::PI) < 1e-3);
    // (b) asymmetric, 5° planes, 1° gamma.
    let cs: Vec<f64> = (0..=72).map(|k| k as f64 * 5.0).collect();
    let gs: Vec<f64> = (0..=180).map(|k| k as f64).collect();
    let mut tab = Vec::new();
    for &c in &cs {
        for &gm in &gs {
            let (c, gm): (f64, f64) = (c.to_radians(), gm.to_radians());
            tab.push((1000.0 * gm.cos() * (1.0 + 0.5 * c.cos() + 0.25 * c.sin())).max(0.0));
        }
    }
    let d = Distribution::new(cs, gs, tab, Symmetry::None, LuminaireInfo::named("a")).unwrap();
    let l = [lum(Arc::new(d), src)];
    for (x, y, want) in [
        (1.0, 0.0, 240.0),
        (0.0, 1.0, 200.0),
        (-1.0, 0.0, 80.0),
        (0.0, -1.0, 120.0),
        (1.0, 1.0, 170.0367),
    ] {
        let (e, _) = illuminance_at(&g, &l, src + DVec3::new(x, y, -2.0), DVec3::Z, &[]);
        assert!(rel(e, want) < 1e-3, "({x},{y}): {e}");
    }
    // Rotating the luminaire 90° about z turns C0 to +y.
    let mut turned = l[0].clone();
    turned.rotation = DMat3::from_rotation_z(std::f64::consts::FRAC_PI_2);
    let (e, _) = illuminance_at(
        &g,
        &[turned],
        src + DVec3::new(0.0, 1.0, -2.0),
        DVec3::Z,
        &[],
    );
    assert!(rel(e, 240.0) < 1e-3, "{e}");
}

#[test]
fn ac03_flux_on_a_floor() {
    // The 4 m × 4 m floor of a box, 16 × 16 patches, under 1000 cd at 2 m.
    let mut m = Mesh::default();
    add_rect(
        &mut m,
        DVec3::ZERO,
        DVec3::X * 4.0,
        DVec3::Y * 4.0,
        16,
        16,
        0.0,
        "floor",
    );
    let src = DVec3::new(2.0, 2.0, 2.0);
    let g = Geometry::new(&m, &[src]);
    let d = direct(&g, &[lum(isotropic(1000.0), src)]);
    assert!(rel(d.incident_lm, 2094.3951024) < 1e-4, "{}", d.incident_lm);
    assert_eq!(d.rays, 0);
    // Cell-centre grid, m = 8: 131.4010 lx mean.
    let mut s = 0.0;
    for a in 0..8 {
        for b in 0..8 {
            let p = DVec3::new((a as f64 + 0.5) * 0.5, (b as f64 + 0.5) * 0.5, 0.0);
            s += illuminance_at(&g, &[lum(isotropic(1000.0), src)], p, DVec3::Z, &[]).0;
        }
    }
    assert!(rel(s / 64.0, 131.4010) < 1e-6, "{}", s / 64.0);
    // One 1 m patch with the source 2 cm above its centre: adaptive splitting keeps the
    // flux right (Ω = 4 asin(ab / √((a²+4h²)(b²+4h²)))).
    let mut m = Mesh::default();
    add_rect(&mut m, DVec3::ZERO, DVec3::X, DVec3::Y, 1, 1, 0.0, "floor");
    let src = DVec3::new(0.5, 0.5, 0.02);
    let g = Geometry::new(&m, &[src]);
    let d = direct(&g, &[lum(isotropic(100.0), src)]);
    let h: f64 = 0.02;
    let omega = 4.0 * (1.0 / (1.0 + 4.0 * h * h)).asin();
    assert!(
        rel(d.incident_lm, 100.0 * omega) < 1e-3,
        "{} vs {}",
        d.incident_lm,
        100.0 * omega
    );
}

fn square(o: DVec3, u: DVec3, v: DVec3) -> Vec<DVec3> {
    vec![o, o + u, o + u + v, o + v]
}

#[test]
fn ac04_ac05_point_to_rectangle() {
    let up = DVec3::Z;
    // Corner under a parallel rectangle a × b at c (facing down).
    for (a, b, c, want) in [(1.0, 1.0, 1.0, 0.1385316060), (2.0, 1.0, 1.0, 0.1673750099)] {
        let r = square(DVec3::Z * c, DVec3::Y * b, DVec3::X * a);
        assert!((point_to_polygon(DVec3::ZERO, up, &r) - want).abs() < 1e-9);
    }
    let r = square(DVec3::new(-0.5, -0.5, 1.0), DVec3::Y, DVec3::X);
    assert!((point_to_polygon(DVec3::ZERO, up, &r) - 0.2394564705).abs() < 1e-9);
    let r = square(DVec3::new(-2.0, -2.0, 2.0), DVec3::Y * 4.0, DVec3::X * 4.0);
    assert!((point_to_polygon(DVec3::ZERO, up, &r) - 0.5541264240).abs() < 1e-9);
    // Perpendicular: plane y = d, x in [0, w], z in [0, h].
    for (w, h, d, want) in [
        (1.0, 1.0, 1.0, 0.0557341970),
        (2.0, 1.0, 1.0, 0.0686972989),
        (1.0, 2.0, 1.0, 0.0950679412),
    ] {
        let r = square(DVec3::Y * d, DVec3::Z * h, DVec3::X * w);
        let f = point_to_polygon(DVec3::ZERO, up, &r);
        assert!((f - want).abs() < 1e-9, "{w} {h} {d}: {f}");
    }
}

#[test]
fn ac06_rectangle_pairs() {
    for (a, b, c, want) in [
        (1.0, 1.0, 1.0, 0.1998248957),
        (1.0, 1.0, 0.1, 0.8269945224),
        (1.0, 1.0, 10.0, 0.0031620568),
        (2.0, 1.0, 1.0, 0.2858753849),
        (1000.0, 1.0, 1.0, 0.4139341981),
    ] {
        let lo = square(DVec3::ZERO, DVec3::X * a, DVec3::Y * b);
        let hi = square(DVec3::Z * c, DVec3::Y * b, DVec3::X * a);
        let f = coupling(&lo, DVec3::Z, &hi, -DVec3::Z) / (a * b);
        assert!(rel(f, want) < 1e-6, "{a} {b} {c}: {f}");
    }
    // Common edge along y (length l) at x = 0: surface 1 in z = 0 of width w (x in [0,w]),
    // surface 2 in x = 0 of height h.
    for (w, h, l, f12, f21) in [
        (1.0, 1.0, 1.0, 0.2000437761, 0.2000437761),
        (1.0, 2.0, 1.0, 0.2328526028, 0.1164263014),
        (1.0, 1.0, 1000.0, 0.2927829010, 0.2927829010),
        (1000.0, 1.0, 1.0, 0.0002499999, 0.2499999204),
        (0.001, 1.0, 1.0, 0.4985920231, 0.0004985920),
    ] {
        let s1 = square(DVec3::ZERO, DVec3::X * w, DVec3::Y * l);
        let s2 = square(DVec3::ZERO, DVec3::Y * l, DVec3::Z * h);
        let g = coupling(&s1, DVec3::Z, &s2, DVec3::X);
        let (a, b) = (g / (w * l), g / (h * l));
        assert!((a - f12).abs() < 1e-9 + 1e-6 * f12, "{w} {h} {l}: F12 {a}");
        assert!((b - f21).abs() < 1e-9 + 1e-6 * f21, "{w} {h} {l}: F21 {b}");
    }
}

/// A regular polygon with the area of a disk of radius r (so the polygon's error is second
/// order in 1/n), counter-clockwise about `normal`.
fn disk(centre: DVec3, r: f64, n: usize, up: bool) -> Vec<DVec3> {
    let t = std::f64::consts::TAU / n as f64;
    let rr = r * (t / t.sin()).sqrt();
    (0..n)
        .map(|k| {
            let a = if up { k as f64 * t } else { -(k as f64) * t };
            centre + DVec3::new(rr * a.cos(), rr * a.sin(), 0.0)
        })
        .collect()
}

#[test]
fn ac07_disks() {
    let f = point_to_polygon(DVec3::ZERO, DVec3::Z, &disk(DVec3::Z, 1.0, 4096, false));
    assert!((f - 0.5).abs() < 1e-6, "{f}");
    for (r1, r2, h, want) in [(1.0, 1.0, 1.0, 0.3819660113), (0.5, 1.0, 1.0, 0.4688711259)] {
        let a = disk(DVec3::ZERO, r1, 256, true);
        let b = disk(DVec3::Z * h, r2, 256, false);
        let f = exact_coupling(&a, DVec3::Z, &b, -DVec3::Z) / (std::f64::consts::PI * r1 * r1);
        assert!((f - want).abs() < 1e-6, "{r1} {r2} {h}: {f}");
    }
}

#[test]
fn ac08_closure_and_reciprocity_in_a_closed_room() {
    let m = box_room(DVec3::new(1.0, 1.0, 1.0), 3.0, 0.5);
    let g = Geometry::new(&m, &[]);
    assert!(!g.can_occlude());
    let (gm, work) = transport::matrix(&g);
    let n = g.len();
    let mut worst: f64 = 0.0;
    for i in 0..n {
        let s: f64 = gm[i * n..(i + 1) * n].iter().sum::<f64>() / g.areas_m2[i];
        worst = worst.max((s - 1.0).abs());
        for j in 0..n {
            assert_eq!(gm[i * n + j], gm[j * n + i]);
        }
    }
    assert!(worst < 1e-9, "row-sum error {worst:e}");
    // Reciprocity of the kernel itself, called in both orders.
    let (i, j) = (0, n - 1);
    let gij = exact_coupling(&g.polys[i], g.normals[i], &g.polys[j], g.normals[j]);
    let gji = exact_coupling(&g.polys[j], g.normals[j], &g.polys[i], g.normals[i]);
    assert!(rel(gij, gji) < 1e-9);
    // Coplanar pairs (9 per face: 36 per face, 6 faces) are culled, not computed.
    assert_eq!(work.culled, 6 * 36);
    assert_eq!(work.rays, 0);
}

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

/// Not a check: prints where the pair work's time goes (kernels, visibility), for
/// profiling. Run with `--ignored --nocapture`.
#[test]
#[ignore = "prints a profile; asserts nothing"]
fn profile_pair_costs() {
    let mut m = box_room(DVec3::new(4.0, 5.0, 3.0), 4.5, 0.5);
    add_block(
        &mut m,
        DVec3::new(1.4, 2.1, 0.72),
        DVec3::new(2.6, 2.9, 0.75),
        4.5,
        0.5,
        "table",
    );
    add_block(
        &mut m,
        DVec3::new(1.8, 1.5, 0.0),
        DVec3::new(2.25, 1.95, 0.45),
        4.5,
        0.5,
        "chair",
    );
    let g = Geometry::new(&m, &[DVec3::new(2.0, 2.5, 2.9)]);
    let n = g.len();
    println!(
        "{n} patches, {} occluders",
        g.occluder.iter().filter(|o| **o).count()
    );
    let t = std::time::Instant::now();
    let mut k = 0u64;
    for i in 0..n {
        for j in i + 1..n {
            if !(g.behind(i, j) || g.behind(j, i)) {
                k += 1;
            }
        }
    }
    println!("behind: {:?} ({k} pairs kept)", t.elapsed());
    let t = std::time::Instant::now();
    let mut s = 0.0;
    for i in 0..n {
        for j in i + 1..n {
            if !(g.behind(i, j) || g.behind(j, i)) {
                s +=
                    candela::radiosity::form_factor::coupling_ref(&g.patch_ref(i), &g.patch_ref(j));
            }
        }
    }
    println!("coupling: {:?} ({s})", t.elapsed());
    let t = std::time::Instant::now();
    let (mut near, mut rays) = (0, 0);
    for i in 0..n {
        for j in i + 1..n {
            if !(g.behind(i, j) || g.behind(j, i)) {
                let (_, r) = g.visibility(i, j);
                rays += r;
                near += u64::from(r > 0);
            }
        }
    }
    println!(
        "visibility: {:?} ({near} pairs near, {rays} rays)",
        t.elapsed()
    );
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
