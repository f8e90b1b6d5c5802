//! Issue 15's "+8 % in the shadows under the brightest luminaire": the floor's direct
//! light in the shadows of a desk and a chair centred under a downlight, patch by patch.
//! The luminaire sits over the chair seat's middle patch edge (x = 3) and the desk top's
//! (y = 3). Each floor patch's mean direct illuminance from candela's
//! conserving direct stage is set beside rtrace `-ab 0` averaged over 1024 low-discrepancy
//! points on the patch.

use glam::DVec3;

use super::common::{DIRECT, export, fixture, luminaires, work_dir};
use super::radiance_or_skip;
use candela::radiosity::{Geometry, direct};

/// `n` points of the R2 low-discrepancy sequence (Roberts 2018) over a quad, lifted
/// `lift` m off it along its normal, with their area weights (the bilinear map's
/// Jacobian, summing to 1: the refined mesh's transition patches are trapezoids). A
/// regular grid is no reference here: a shadow edge parallel to the patch's sides meets
/// every column of a grid at the same offset, so a 16 x 16 grid is off by up to 1/32 of
/// the contrast (4 % on the desk's shadow edge); R2's fraction of points on one side of a
/// straight edge is off by O(1/n).
fn quad_points(poly: &[DVec3], normal: DVec3, n: usize, lift: f64) -> (Vec<DVec3>, Vec<f64>) {
    let [a, b, c, d] = [poly[0], poly[1], poly[2], poly[3]];
    // The plastic number g (g^3 = g + 1) gives R2's steps 1/g and 1/g^2.
    let g = 1.324_717_957_244_746_f64;
    let (s1, s2) = (1.0 / g, 1.0 / (g * g));
    let (pts, w): (Vec<DVec3>, Vec<f64>) = (0..n)
        .map(|k| {
            let u = (0.5 + s1 * (k as f64 + 1.0)).fract();
            let v = (0.5 + s2 * (k as f64 + 1.0)).fract();
            let p = a * ((1.0 - u) * (1.0 - v))
                + b * (u * (1.0 - v))
                + c * (u * v)
                + d * ((1.0 - u) * v);
            let du = (b - a) * (1.0 - v) + (c - d) * v;
            let dv = (d - a) * (1.0 - u) + (c - b) * u;
            (p + normal * lift, du.cross(dv).length())
        })
        .unzip();
    let sum: f64 = w.iter().sum();
    (pts, w.iter().map(|x| x / sum).collect())
}

/// rtrace's direct illuminance averaged over `n` points of patch `i`, lx.
fn rtrace_patch_mean(
    rad: &super::common::Radiance,
    dir: &std::path::Path,
    geom: &Geometry,
    i: usize,
    n: usize,
) -> f64 {
    let (pts, w) = quad_points(&geom.polys[i], geom.normals[i], n, 1e-4);
    let r = rad.lux(dir, DIRECT, &pts, DVec3::Z, 0);
    r.iter().zip(&w).map(|(e, w)| e * w).sum()
}

#[test]
fn floor_direct_light_in_furniture_shadows_matches_rtrace() {
    let Some(rad) = radiance_or_skip("floor_shadows") else {
        return;
    };
    let dir = work_dir("floor_shadows");
    let downlight = fixture("corpus/ldt/eulumdat-luminance__sample_01_isym1.ldt");
    let text = format!(
        "[room]\nsize = [6, 6, 3]\nreflectance = {{ floor = 0.2, walls = 0.5, ceiling = 0.8 }}\n\n\
         [[luminaire]]\nfile = \"{downlight}\"\nposition = [3.0, 3.0, 2.75]\n\n\
         [[object]]\nbuiltin = \"table\"\nposition = [3.0, 3.0, 0.0]\nreflectance = 0.5\n\n\
         [[object]]\nbuiltin = \"chair\"\nposition = [3.0, 2.25, 0.0]\nrotation_deg = [0, 0, 180]\nreflectance = 0.5\n"
    );
    std::fs::write(dir.join("scene.toml"), &text).unwrap();
    let scene = candela::scene::load(&dir.join("scene.toml")).unwrap().0;
    export(&rad, &scene, &dir);
    let (_, lums) = luminaires(&scene, true);
    let extra: Vec<DVec3> = lums.iter().map(|l| l.position).collect();
    let mesh = candela::pipeline::mesh_stage::mesh_scene(&scene, &lums, &extra).unwrap();
    let geom = candela::pipeline::mesh_stage::enclosed(Geometry::new(&mesh, &extra), &scene);
    let d = direct(&geom, &lums);
    // Floor patches under and beside the furniture.
    let floor: Vec<usize> = (0..geom.len())
        .filter(|&i| {
            let c = geom.centroids[i];
            geom.normals[i].z > 0.99
                && c.z.abs() < 1e-9
                && (2.0..4.0).contains(&c.x)
                && (1.6..3.8).contains(&c.y)
                && geom.polys[i].len() == 4
        })
        .collect();
    assert!(floor.len() > 50, "only {} floor patches", floor.len());
    let k = 1024;
    let (mut pts, mut weights) = (Vec::new(), Vec::new());
    for &i in &floor {
        let (p, w) = quad_points(&geom.polys[i], geom.normals[i], k, 1e-4);
        pts.extend(p);
        weights.extend(w);
    }
    let r = rad.lux(&dir, DIRECT, &pts, DVec3::Z, 0);
    let (mut failures, mut worst) = (Vec::new(), 0.0f64);
    let (mut shade_c, mut shade_r) = (0.0, 0.0);
    let lit = r.iter().copied().fold(0.0, f64::max);
    for (n, &i) in floor.iter().enumerate() {
        let span = n * k..(n + 1) * k;
        let e_r: f64 = r[span.clone()]
            .iter()
            .zip(&weights[span])
            .map(|(e, w)| e * w)
            .sum();
        let e_c = d.lux[i];
        if e_r < 0.5 * lit {
            shade_c += e_c * geom.areas_m2[i];
            shade_r += e_r * geom.areas_m2[i];
        }
        let diff = e_c - e_r;
        worst = worst.max(diff.abs() / e_r.max(1.0));
        // 1024 R2 points place a shadow edge across the patch to about 1 % of its
        // lit-dark contrast: 1 % of the brightest point bounds that.
        if diff.abs() > 0.01 * e_r + 0.01 * lit + 0.1 {
            failures.push((i, e_c, e_r));
        }
    }
    // The first few failures with a 16 times finer reference, to tell candela's error from
    // the reference's.
    let report: Vec<String> = failures
        .iter()
        .take(6)
        .map(|&(i, e_c, e_r)| {
            format!(
                "floor patch {i} at {:.3?}: candela {e_c:.3} lx, rtrace {e_r:.3} lx ({:.3} lx on 16384 points)",
                geom.centroids[i],
                rtrace_patch_mean(&rad, &dir, &geom, i, 16384)
            )
        })
        .collect();
    eprintln!(
        "{} floor patches: shadowed flux candela {shade_c:.4} lm, rtrace {shade_r:.4} lm ({:+.3} %), worst {:.2} %",
        floor.len(),
        100.0 * (shade_c - shade_r) / shade_r,
        100.0 * worst
    );
    // Measured -0.49 % (-0.55 % on 256 points a patch: the reference's own noise is about
    // 0.1 %). That is the reference's: against candela's own point law the patch stage is
    // -0.39 % on these 1024 lifted points, -0.27 % on them unlifted and -0.025 % on 32768
    // unlifted points a patch (R2's share of a patch on each side of a shadow edge
    // converges slowly; the 0.1 mm lift adds the rest). It reads the same with the BVH's
    // slab test of before the issue-15 fix (the rotated chair's edges are a rounding away
    // from x = 3, so no ray runs exactly in their plane): this guards the shadows, it
    // does not reproduce that leak (`edge.rs` does).
    assert!(
        (shade_c - shade_r).abs() <= 0.01 * shade_r,
        "shadowed floor flux: candela {shade_c:.4} lm, rtrace {shade_r:.4} lm\n{}",
        report.join("\n")
    );
    assert!(
        failures.is_empty(),
        "{} of {} floor patches off:\n{}",
        failures.len(),
        floor.len(),
        report.join("\n")
    );
}
