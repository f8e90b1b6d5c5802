//! Mesh conformity after refinement (no T-vertices) and furniture faces cut where another
//! box of the same piece covers them (issue 5).

use candela::mesh::{self, Mesh, RefineRule};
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
    let lums = crate::util::scene_luminaires(&s);
    let points: Vec<DVec3> = lums.iter().map(|l| l.position).collect();
    let coarse = mesh::build(&s).unwrap();
    let fine = candela::pipeline::mesh_stage::mesh_scene(&s, &lums, &points).unwrap();
    (s, coarse, fine)
}

#[test]
#[ignore = "prints the figures for the report"]
fn mesh_figures_table_chair() {
    let (s, coarse, fine) = table_chair();
    let lums = crate::util::scene_luminaires(&s);
    let points: Vec<DVec3> = lums.iter().map(|l| l.position).collect();
    let geometry = candela::radiosity::Geometry::new(&coarse, &points);
    let (_, report) = mesh::refine_with_report(
        &coarse,
        &|p, n| candela::radiosity::direct::illuminance_at(&geometry, &lums, p, n, &[]).0,
        &RefineRule::from_settings(&s.mesh),
    );
    println!("refinement: {report:?}");
    let (tris, quads): (Vec<_>, Vec<_>) = fine.patches.iter().partition(|p| p.corners.len() == 3);
    println!("refined: {} triangles, {} quads", tris.len(), quads.len());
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
    assert_eq!(
        r.patches.len(),
        m.patches.len() + 3 * splits + report.conform_added
    );
    assert!(report.conform_added >= report.conformed);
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

// ---- furniture: only exposed area is meshed ----

/// The analytic exposed area of the default table (scene docs: 1.2 x 0.8 m top, 0.03 m
/// thick, at 0.75 m, four 0.05 m legs inset 0.05 m) standing on the floor: the top's upper
/// face, its underside less the four leg footprints, its four edges, and the legs' sides.
fn table_exposed_m2() -> f64 {
    let (w, d, t, h, l) = (1.2, 0.8, 0.03, 0.75, 0.05);
    w * d + (w * d - 4.0 * l * l) + 2.0 * (w + d) * t + 4.0 * 4.0 * l * (h - t)
}

/// The default chair (0.45 m square seat, 0.04 m thick, at 0.45 m; four 0.04 m legs at its
/// corners; a 0.04 m backrest on the +y edge up to 0.85 m) on the floor: the seat's top less
/// the backrest's footprint, its underside less the legs', its edges, the legs' sides and
/// the backrest's two faces, two ends and top.
fn chair_exposed_m2() -> f64 {
    let (w, sh, st, l, bh, bt) = (0.45, 0.45, 0.04, 0.04, 0.85, 0.04);
    (w * w - w * bt)
        + (w * w - 4.0 * l * l)
        + 4.0 * w * st
        + 4.0 * 4.0 * l * (sh - st)
        + 2.0 * w * (bh - sh)
        + 2.0 * bt * (bh - sh)
        + w * bt
}

/// The boxes of the default table and chair in world coordinates, for placement `at`
/// without rotation.
fn table_boxes(at: DVec3) -> Vec<(DVec3, DVec3)> {
    let mut out = vec![(DVec3::new(-0.6, -0.4, 0.72), DVec3::new(0.6, 0.4, 0.75))];
    for (x, y) in [(-0.55, -0.35), (0.5, -0.35), (0.5, 0.3), (-0.55, 0.3)] {
        out.push((DVec3::new(x, y, 0.0), DVec3::new(x + 0.05, y + 0.05, 0.72)));
    }
    out.into_iter().map(|(a, b)| (a + at, b + at)).collect()
}

fn chair_boxes(at: DVec3) -> Vec<(DVec3, DVec3)> {
    let mut out = vec![(
        DVec3::new(-0.225, -0.225, 0.41),
        DVec3::new(0.225, 0.225, 0.45),
    )];
    for (x, y) in [
        (-0.225, -0.225),
        (0.185, -0.225),
        (0.185, 0.185),
        (-0.225, 0.185),
    ] {
        out.push((DVec3::new(x, y, 0.0), DVec3::new(x + 0.04, y + 0.04, 0.41)));
    }
    out.push((
        DVec3::new(-0.225, 0.185, 0.45),
        DVec3::new(0.225, 0.225, 0.85),
    ));
    out.into_iter().map(|(a, b)| (a + at, b + at)).collect()
}

/// No patch of `object` looks into solid: points just in front of its centroid and of an
/// 8 x 8 lattice over it (so a patch partly over a 0.05 m footprint is caught too) are
/// inside none of the piece's boxes.
fn assert_no_patch_faces_into(m: &Mesh, object: &str, boxes: &[(DVec3, DVec3)]) {
    let id = m.objects.iter().position(|o| o == object).unwrap() as u32;
    let mut n = 0;
    for (i, p) in m.patches.iter().enumerate() {
        if p.object != id {
            continue;
        }
        n += 1;
        let c = m.corners(i);
        let mut samples = vec![p.centroid];
        for u in 0..8 {
            for v in 0..8 {
                let (s, t) = ((u as f64 + 0.5) / 8.0, (v as f64 + 0.5) / 8.0);
                if c.len() == 4 {
                    samples.push(
                        c[0] * ((1.0 - s) * (1.0 - t))
                            + c[1] * (s * (1.0 - t))
                            + c[2] * (s * t)
                            + c[3] * ((1.0 - s) * t),
                    );
                } else if s + t < 1.0 {
                    samples.push(c[0] + (c[1] - c[0]) * s + (c[2] - c[0]) * t);
                }
            }
        }
        for q in samples {
            let q = q + 1e-6 * p.normal;
            for (lo, hi) in boxes {
                assert!(
                    !(q.cmpgt(*lo).all() && q.cmplt(*hi).all()),
                    "{object} patch {i} at {:?} faces into the box {lo:?}..{hi:?}",
                    p.centroid
                );
            }
        }
    }
    assert!(n > 0);
}

#[test]
fn furniture_meshes_only_exposed_area() {
    let (s, coarse, fine) = table_chair();
    let (_, report) = mesh::build_with_report(&s).unwrap();
    for m in [&coarse, &fine] {
        m.validate().unwrap();
        let t = m.object_area_m2("table");
        assert!(
            close(t, table_exposed_m2(), 1e-9),
            "{t} vs {}",
            table_exposed_m2()
        );
        let c = m.object_area_m2("chair");
        assert!(
            close(c, chair_exposed_m2(), 1e-9),
            "{c} vs {}",
            chair_exposed_m2()
        );
        // The scene: table at (2, 2.5), chair at (2, 3.3), neither rotated.
        assert_no_patch_faces_into(m, "table", &table_boxes(DVec3::new(2.0, 2.5, 0.0)));
        assert_no_patch_faces_into(m, "chair", &chair_boxes(DVec3::new(2.0, 3.3, 0.0)));
    }
    // Entirely hidden: 8 leg ends of the table; 8 of the chair and its backrest's bottom.
    // Partly: the table's underside, the seat's underside and top.
    assert_eq!(report.hidden_faces, 17);
    assert_eq!(report.partly_hidden_faces, 3);
    let hidden = 12.0 * 0.05 * 0.05 + 12.0 * 0.04 * 0.04 + 2.0 * 0.45 * 0.04;
    assert!(
        close(report.hidden_area_m2, hidden, 1e-9),
        "{}",
        report.hidden_area_m2
    );
    // The chair's coplanar faces (seat edge and leg sides, backrest ends) are one surface
    // each: no T-vertex where they meet.
    assert!(coarse.hanging_vertices().is_empty());
}

#[test]
fn covered_footprints_are_cut_at_any_placement() {
    // Rotated, scaled and with the legs flush with the edges: still only the exposed area,
    // scaled by the product of the in-plane scales of each face.
    let s = Scene::from_str(
        "[room]\nsize = [6, 6, 3]\n[[object]]\nbuiltin = \"table\"\nleg_inset = 0\nposition = [3, 3, 0]\nrotation_deg = [0, 0, 33]\nscale = [2, 1, 1]\n[mesh]\npatch_size = 0.2\n",
        std::path::Path::new("."),
    )
    .unwrap();
    let (m, report) = mesh::build_with_report(&s).unwrap();
    m.validate().unwrap();
    let (w, d, t, h, l) = (1.2, 0.8, 0.03, 0.75, 0.05);
    let want = 2.0 * w * d * 2.0 - 4.0 * l * l * 2.0
        + 2.0 * (w * 2.0) * t
        + 2.0 * d * t
        + 4.0 * (2.0 * l * 2.0 + 2.0 * l) * (h - t);
    let got = m.object_area_m2("table");
    assert!(close(got, want, 1e-9), "{got} vs {want}");
    assert_eq!(report.partly_hidden_faces, 1);
    // Flush legs: their outer sides continue the top's edges in one plane, one grid each.
    assert!(m.hanging_vertices().is_empty());
}
