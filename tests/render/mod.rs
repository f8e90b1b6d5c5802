//! Rendering: analytic luminance from the float image, goldens, the histogram gate.

use std::f64::consts::PI;
use std::path::PathBuf;

use candela::mesh::{Mesh, Patch};
use candela::render::histogram::{self, Region};
use candela::render::{Camera, Renderer, falsecolor, output, tonemap};
use glam::DVec3;

use crate::util;

mod gate;
mod makefile;
mod pipeline;

/// Add an `nu` x `nv` grid of quads spanning origin + [0,1]u + [0,1]v (counter-clockwise seen
/// from `u x v`), vertices shared inside the face.
pub fn add_face(
    mesh: &mut Mesh,
    origin: DVec3,
    u: DVec3,
    v: DVec3,
    n: (usize, usize),
    rho: f64,
    object: &str,
) {
    let obj = match mesh.objects.iter().position(|o| o == object) {
        Some(i) => i as u32,
        None => {
            mesh.objects.push(object.into());
            (mesh.objects.len() - 1) as u32
        }
    };
    let (nu, nv) = n;
    let base = mesh.vertices.len() as u32;
    for j in 0..=nv {
        for i in 0..=nu {
            mesh.vertices
                .push(origin + u * (i as f64 / nu as f64) + v * (j as f64 / nv as f64));
        }
    }
    let normal = u.cross(v).normalize();
    let area = u.cross(v).length() / (nu * nv) as f64;
    let idx = |i: usize, j: usize| base + (j * (nu + 1) + i) as u32;
    for j in 0..nv {
        for i in 0..nu {
            let corners = vec![idx(i, j), idx(i + 1, j), idx(i + 1, j + 1), idx(i, j + 1)];
            let centroid = corners
                .iter()
                .map(|&c| mesh.vertices[c as usize])
                .sum::<DVec3>()
                / 4.0;
            mesh.patches.push(Patch {
                corners,
                normal,
                area_m2: area,
                centroid,
                reflectance: [rho; 3],
                object: obj,
            });
        }
    }
}

/// A closed box room [0,sx]x[0,sy]x[0,sz], faces facing inward, `per_m` patches per metre.
pub fn box_room(size: DVec3, per_m: f64, rho: [f64; 3]) -> Mesh {
    let mut m = Mesh::default();
    let n = |a: f64, b: f64| {
        (
            ((a * per_m).ceil() as usize).max(1),
            ((b * per_m).ceil() as usize).max(1),
        )
    };
    let (x, y, z) = (DVec3::X * size.x, DVec3::Y * size.y, DVec3::Z * size.z);
    add_face(
        &mut m,
        DVec3::ZERO,
        x,
        y,
        n(size.x, size.y),
        rho[0],
        "floor",
    );
    add_face(&mut m, z, y, x, n(size.y, size.x), rho[2], "ceiling");
    add_face(
        &mut m,
        DVec3::ZERO,
        z,
        x,
        n(size.z, size.x),
        rho[1],
        "walls",
    );
    add_face(&mut m, y, x, z, n(size.x, size.z), rho[1], "walls");
    add_face(
        &mut m,
        DVec3::ZERO,
        y,
        z,
        n(size.y, size.z),
        rho[1],
        "walls",
    );
    add_face(&mut m, x, z, y, n(size.z, size.y), rho[1], "walls");
    m
}

/// An axis-aligned closed box (outward faces) as one object.
pub fn add_box(mesh: &mut Mesh, lo: DVec3, hi: DVec3, per_m: f64, rho: f64, object: &str) {
    let d = hi - lo;
    let n = |a: f64, b: f64| {
        (
            ((a * per_m).ceil() as usize).max(1),
            ((b * per_m).ceil() as usize).max(1),
        )
    };
    let (x, y, z) = (DVec3::X * d.x, DVec3::Y * d.y, DVec3::Z * d.z);
    add_face(mesh, lo + z, x, y, n(d.x, d.y), rho, object);
    add_face(mesh, lo, y, x, n(d.y, d.x), rho, object);
    add_face(mesh, lo, x, z, n(d.x, d.z), rho, object);
    add_face(mesh, lo + y, z, x, n(d.z, d.x), rho, object);
    add_face(mesh, lo, z, y, n(d.z, d.y), rho, object);
    add_face(mesh, lo + x, y, z, n(d.y, d.z), rho, object);
}

/// Direct exitance of every patch from an isotropic point source (no occlusion): rho I cos / d^2.
pub fn direct_isotropic(mesh: &Mesh, source: DVec3, intensity_cd: f64) -> Vec<[f64; 3]> {
    mesh.patches
        .iter()
        .map(|p| {
            let d = source - p.centroid;
            let cos = (d.normalize().dot(p.normal)).max(0.0);
            let e = intensity_cd * cos / d.length_squared();
            p.reflectance.map(|r| r * e)
        })
        .collect()
}

#[test]
fn isotropic_source_over_diffuse_floor_matches_analytic_luminance_in_the_float_image() {
    // AC-01: I = 1000 cd at h = 2 m above a floor of reflectance 0.5; L = rho E / pi.
    let (h, i_cd, rho) = (2.0, 1000.0, 0.5);
    let src = DVec3::new(3.0, 3.0, h);
    let mut mesh = Mesh::default();
    add_face(
        &mut mesh,
        DVec3::ZERO,
        DVec3::X * 6.0,
        DVec3::Y * 6.0,
        (120, 120),
        rho,
        "floor",
    );
    let exitance = direct_isotropic(&mesh, src, i_cd);
    let cam = floor_camera();
    let r = Renderer::new(&mesh, &cam).unwrap();
    let frame = r.shade(&exitance, None);
    let dir = util::test_dir("render_analytic");
    let path = dir.join("floor.hdr");
    std::fs::write(
        &path,
        output::hdr_bytes(&frame.luminance_cd_m2, frame.width, frame.height),
    )
    .unwrap();
    let img = image::open(&path).unwrap().to_rgb32f();
    let vis = &r.visibility;
    let mut checked = 0;
    let mut worst: f64 = 0.0;
    for (x, y) in FLOOR_PIXELS {
        let i = (y * 240 + x) as usize;
        assert_ne!(
            vis.patch[i],
            candela::render::NO_PATCH,
            "pixel {x},{y} sees the floor"
        );
        let p = vis.point[i];
        let d2 = (src - p).length_squared();
        let want = rho * i_cd * (h / d2.sqrt()) / d2 / PI;
        let got = f64::from(img.get_pixel(x, y)[1]);
        let rel = (got - want).abs() / want;
        worst = worst.max(rel);
        assert!(
            rel < 0.01,
            "pixel {x},{y} at r = {:.2} m: {got} vs {want} cd/m^2",
            (p - DVec3::new(3.0, 3.0, 0.0)).length()
        );
        // The in-memory frame is much closer than the 8-bit-mantissa file.
        let mem = frame.luminance(i);
        assert!(
            (mem - want).abs() / want < 2e-3,
            "in memory {mem} vs {want}"
        );
        checked += 1;
    }
    assert_eq!(checked, 7);
    eprintln!("worst relative error read from floor.hdr: {worst:.5}");
}

/// The camera of fixtures/render/isotropic_floor.toml and of the analytic floor tests.
pub fn floor_camera() -> Camera {
    Camera {
        position: DVec3::new(3.0, 0.5, 2.5),
        look_at: DVec3::new(3.0, 3.5, 0.0),
        up: DVec3::Z,
        fov_deg: 70.0,
        width: 240,
        height: 180,
    }
}

/// The pixels the analytic floor tests check: each sees the floor.
pub const FLOOR_PIXELS: [(u32, u32); 7] = [
    (120, 90),
    (120, 70),
    (30, 150),
    (200, 120),
    (60, 100),
    (180, 170),
    (120, 175),
];

/// Compare an RGB8 picture with a golden PNG: at most `max_bad` pixels may differ by more
/// than `tol` in a channel. With CANDELA_BLESS=1 the golden is (re)written. On failure a
/// three-panel diff (golden | red mask | actual) goes to target/render-diffs/.
pub fn assert_golden(name: &str, rgb: &[u8], w: u32, h: u32, tol: u8, max_bad: usize) {
    let golden = util::fixture(&format!("render/{name}.png"));
    if std::env::var_os("CANDELA_BLESS").is_some() {
        std::fs::write(&golden, output::png_bytes(rgb, w, h).unwrap()).unwrap();
        return;
    }
    let want = image::open(&golden)
        .unwrap_or_else(|e| panic!("{}: {e} (CANDELA_BLESS=1 writes it)", golden.display()))
        .to_rgb8();
    assert_eq!((want.width(), want.height()), (w, h), "{name}: size");
    let mut bad = 0;
    let mut mask = vec![0u8; rgb.len()];
    for (k, (a, b)) in want.as_raw().chunks(3).zip(rgb.chunks(3)).enumerate() {
        if a.iter().zip(b).any(|(x, y)| x.abs_diff(*y) > tol) {
            bad += 1;
            mask[k * 3] = 255;
        }
    }
    if bad > max_bad {
        let dir: PathBuf = util::root().join("target").join("render-diffs");
        std::fs::create_dir_all(&dir).unwrap();
        let mut panel = vec![0u8; rgb.len() * 3];
        let row = w as usize * 3;
        for y in 0..h as usize {
            for (p, src) in [want.as_raw().as_slice(), &mask, rgb].iter().enumerate() {
                let o = y * row * 3 + p * row;
                panel[o..o + row].copy_from_slice(&src[y * row..(y + 1) * row]);
            }
        }
        let out = dir.join(format!("{name}.png"));
        std::fs::write(&out, output::png_bytes(&panel, w * 3, h).unwrap()).unwrap();
        panic!(
            "{name}: {bad} pixels differ by more than {tol} (diff in {})",
            out.display()
        );
    }
}

/// A small room with a table-like box, lit directly, for the goldens.
fn golden_scene() -> (Mesh, Vec<[f64; 3]>, Camera) {
    let mut mesh = box_room(DVec3::new(4.0, 5.0, 3.0), 4.0, [0.2, 0.5, 0.7]);
    add_box(
        &mut mesh,
        DVec3::new(1.5, 2.0, 0.0),
        DVec3::new(2.5, 3.0, 0.75),
        8.0,
        0.6,
        "table",
    );
    let src = DVec3::new(2.0, 2.5, 2.9);
    let ex = direct_isotropic(&mesh, src, 500.0);
    let cam = Camera {
        position: DVec3::new(0.4, 0.4, 1.6),
        look_at: DVec3::new(2.0, 2.5, 0.7),
        up: DVec3::Z,
        fov_deg: 60.0,
        width: 240,
        height: 180,
    };
    (mesh, ex, cam)
}

#[test]
fn tone_mapped_room_matches_golden() {
    let (mesh, ex, cam) = golden_scene();
    let r = Renderer::new(&mesh, &cam).unwrap();
    let frame = r.shade(&ex, None);
    let (rgb, _) = tonemap::tonemap(&frame, tonemap::Exposure::Auto);
    assert_golden("room_auto", &rgb, 240, 180, 2, 20);
}

#[test]
fn false_colour_room_matches_golden() {
    let (mesh, ex, cam) = golden_scene();
    let r = Renderer::new(&mesh, &cam).unwrap();
    let frame = r.shade(&ex, None);
    let (rgb, w, top) = falsecolor::falsecolor(
        &frame,
        &r.visibility,
        falsecolor::Quantity::Illuminance,
        None,
    );
    assert!(top > 0.0);
    assert_golden("room_falsecolor_lux", &rgb, w, 180, 2, 20);
}

#[test]
fn rendering_is_deterministic() {
    let (mesh, ex, cam) = golden_scene();
    let a = Renderer::new(&mesh, &cam).unwrap().shade(&ex, None);
    let b = Renderer::new(&mesh, &cam).unwrap().shade(&ex, None);
    assert_eq!(
        output::hdr_bytes(&a.luminance_cd_m2, 240, 180),
        output::hdr_bytes(&b.luminance_cd_m2, 240, 180)
    );
}

#[test]
fn shadow_region_is_where_the_box_hides_the_source() {
    let (mesh, _ex, cam) = golden_scene();
    let r = Renderer::new(&mesh, &cam).unwrap();
    let src = DVec3::new(2.0, 2.5, 2.9);
    let masks = histogram::masks(
        &mesh,
        &r.visibility,
        &[Region::object("table"), Region::shadow("table", "floor")],
        &[src],
    )
    .unwrap();
    assert!(!masks[0].pixels.is_empty());
    assert!(!masks[1].pixels.is_empty());
    // Every shadow pixel lies on the floor, under the table top's shadow cone: inside the
    // table footprint scaled from the source (h = 2.9 to a 0.75 m top).
    let s = 2.9 / (2.9 - 0.75);
    for &i in &masks[1].pixels {
        let p = r.visibility.point[i as usize];
        assert!(p.z.abs() < 1e-9);
        let dx = (p.x - 2.0).abs();
        let dy = (p.y - 2.5).abs();
        assert!(dx <= 0.5 * s + 1e-6 && dy <= 0.5 * s + 1e-6, "{p}");
    }
    let err =
        histogram::masks(&mesh, &r.visibility, &[Region::object("chair")], &[src]).unwrap_err();
    assert!(err.to_string().contains("no object named `chair`"), "{err}");
}
