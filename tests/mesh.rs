//! Mesh conformity after refinement (no T-vertices) and furniture faces cut where another
//! box of the same piece covers them (issue 5).

use std::sync::Arc;

use candela::mesh::{self, Mesh, RefineRule};
use candela::radiosity::Luminaire;
use candela::scene::{self, Scene};
use glam::DVec3;

use crate::util::fixture;

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol * a.abs().max(b.abs())
}

/// The table-chair demo scene with its luminaire loaded, meshed coarse and refined the way
/// `candela solve` does it.
fn table_chair() -> (Scene, Mesh, Mesh) {
    let (s, _, _) = scene::load(&fixture("scenes/table-chair.toml")).unwrap();
    let lums: Vec<Luminaire> = s
        .luminaires
        .iter()
        .map(|l| {
            let d = candela::cli::load::load(&l.file).unwrap().distribution;
            Luminaire::new(Arc::new(d), l.position_m, l.rotation(), l.flux_scale)
        })
        .collect();
    let points: Vec<DVec3> = lums.iter().map(|l| l.position).collect();
    let coarse = mesh::build(&s).unwrap();
    let fine = candela::pipeline::mesh_stage::mesh_scene(&s, &lums, &points).unwrap();
    (s, coarse, fine)
}

#[test]
#[ignore = "prints the figures for the report"]
fn mesh_figures_table_chair() {
    let (_, coarse, fine) = table_chair();
    println!(
        "table-chair: coarse {} patches ({} hanging vertices), refined {} patches ({} hanging vertices)",
        coarse.patches.len(),
        coarse.hanging_vertices().len(),
        fine.patches.len(),
        fine.hanging_vertices().len()
    );
    for (i, o) in fine.objects.iter().enumerate() {
        let n = fine.patches.iter().filter(|p| p.object == i as u32).count();
        let h = fine
            .hanging_vertices()
            .iter()
            .filter(|h| fine.patches[h.patch as usize].object == i as u32)
            .count();
        println!(
            "  {o}: {n} patches, {h} hanging, {:.6} m2",
            fine.object_area_m2(o)
        );
    }
}

fn room(text: &str) -> Mesh {
    mesh::build(&Scene::from_str(text, std::path::Path::new(".")).unwrap()).unwrap()
}

fn rule() -> RefineRule {
    RefineRule {
        threshold: 0.5,
        min_size_m: 0.02,
        max_depth: 3,
        floor_fraction: 0.01,
        max_patches: 1_000_000,
    }
}

/// A spotlight's footprint: a Gaussian pool of light on every surface, centred at (1.3,
/// 1.7) in plan, plus a dim ambient.
fn spot(p: DVec3, _n: DVec3) -> f64 {
    let r2 = (p.x - 1.3).powi(2) + (p.y - 1.7).powi(2);
    20.0 + 2000.0 * (-r2 / (2.0 * 0.3f64.powi(2))).exp()
}

fn object_areas(m: &Mesh) -> Vec<f64> {
    m.objects.iter().map(|o| m.object_area_m2(o)).collect()
}

#[test]
fn refined_mesh_has_no_hanging_vertices() {
    let m = room(
        "[room]\nsize = [4, 3, 2.5]\n[[object]]\nbuiltin = \"table\"\nposition = [1.4, 1.6, 0]\nrotation_deg = [0, 0, 20]\n[mesh]\npatch_size = 0.25\n",
    );
    assert!(m.hanging_vertices().is_empty());
    let (r, report) = mesh::refine_with_report(&m, &spot, &rule());
    r.validate().unwrap();
    // The spot splits at every level, balancing and conforming both have work to do.
    assert_eq!(report.splits_per_level.len(), 3, "{report:?}");
    assert!(report.splits_per_level.iter().all(|&s| s > 0), "{report:?}");
    assert!(
        report.balance_splits > 0 && report.conformed > 0,
        "{report:?}"
    );
    let hanging = r.hanging_vertices();
    assert!(
        hanging.is_empty(),
        "{} hanging, first {:?}",
        hanging.len(),
        hanging[0]
    );
    for (a, b) in object_areas(&m).iter().zip(object_areas(&r)) {
        assert!(close(*a, b, 1e-12), "{a} vs {b}");
    }
    // Every patch strictly convex (corners turn the same way as the normal).
    for i in 0..r.patches.len() {
        let c = r.corners(i);
        let k = c.len();
        for j in 0..k {
            let t = (c[(j + 1) % k] - c[j]).cross(c[(j + 2) % k] - c[(j + 1) % k]);
            assert!(
                t.dot(r.patches[i].normal) > 0.0,
                "patch {i} corner {j} not convex"
            );
        }
    }
    // Counting: each split adds 3 patches; the conform templates add the rest.
    let splits: usize = report.splits_per_level.iter().sum::<usize>() + report.balance_splits;
    assert!(r.patches.len() > m.patches.len() + 3 * splits);
}

#[test]
fn unrefined_mesh_shows_its_hanging_vertices() {
    // The check itself: a 2 x 1 strip of quads whose left one is split into four has one
    // T-vertex (the split's midpoint on the shared edge) until conformed.
    let mut m = Mesh {
        vertices: vec![
            DVec3::new(0.0, 0.0, 0.0),
            DVec3::new(1.0, 0.0, 0.0),
            DVec3::new(2.0, 0.0, 0.0),
            DVec3::new(2.0, 1.0, 0.0),
            DVec3::new(1.0, 1.0, 0.0),
            DVec3::new(0.0, 1.0, 0.0),
            DVec3::new(0.5, 0.0, 0.0),
            DVec3::new(1.0, 0.5, 0.0),
            DVec3::new(0.5, 1.0, 0.0),
            DVec3::new(0.0, 0.5, 0.0),
            DVec3::new(0.5, 0.5, 0.0),
        ],
        patches: Vec::new(),
        objects: vec!["floor".into()],
    };
    let quad = |c: [u32; 4], v: &[DVec3]| mesh::Patch {
        corners: c.to_vec(),
        normal: DVec3::Z,
        area_m2: (v[c[2] as usize] - v[c[0] as usize]).x * (v[c[2] as usize] - v[c[0] as usize]).y,
        centroid: (v[c[0] as usize] + v[c[2] as usize]) / 2.0,
        reflectance: [0.5; 3],
        object: 0,
    };
    let v = m.vertices.clone();
    m.patches = vec![
        quad([0, 6, 10, 9], &v),
        quad([6, 1, 7, 10], &v),
        quad([10, 7, 4, 8], &v),
        quad([9, 10, 8, 5], &v),
        quad([1, 2, 3, 4], &v),
    ];
    m.validate().unwrap();
    let h = m.hanging_vertices();
    assert_eq!(h.len(), 1, "{h:?}");
    assert_eq!((h[0].vertex, h[0].patch, h[0].edge), (7, 4, 3));
    // Across objects, meeting vertices are not shared and need not be.
    m.objects.push("rug".into());
    m.patches[4].object = 1;
    assert!(m.hanging_vertices().is_empty());
}

#[test]
fn refined_table_chair_room_is_conforming() {
    let (_, coarse, fine) = table_chair();
    fine.validate().unwrap();
    assert!(coarse.hanging_vertices().is_empty());
    assert!(fine.hanging_vertices().is_empty());
    assert!(fine.patches.len() > coarse.patches.len());
    for (a, b) in object_areas(&coarse).iter().zip(object_areas(&fine)) {
        assert!(close(*a, b, 1e-12), "{a} vs {b}");
    }
}

#[test]
fn conforming_refinement_keeps_the_patch_budget() {
    let m = room("[room]\nsize = [1, 1, 1]\n[mesh]\npatch_size = 0.25\n");
    for max_patches in [100, 120, 150, 200, 400] {
        let rule = RefineRule {
            max_patches,
            ..rule()
        };
        let (r, report) = mesh::refine_with_report(&m, &|p, _| 1.0 + 1000.0 * p.x * p.y, &rule);
        assert!(report.truncated);
        assert!(
            r.patches.len() <= max_patches,
            "{} > {max_patches}",
            r.patches.len()
        );
        r.validate().unwrap();
        assert!(r.hanging_vertices().is_empty());
        assert!(close(r.total_area_m2(), 6.0, 1e-13));
    }
}
