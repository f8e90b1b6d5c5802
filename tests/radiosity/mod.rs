//! The direct and interreflection stages against analytic answers
//! (point sources over planes, the closed enclosure, form factors of parallel and
//! perpendicular rectangles), on meshes built here.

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

mod direct_stage;
mod form_factors;
mod interreflection;
mod monte_carlo;
mod profile;
mod robustness;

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

fn square(o: DVec3, u: DVec3, v: DVec3) -> Vec<DVec3> {
    vec![o, o + u, o + u + v, o + v]
}
