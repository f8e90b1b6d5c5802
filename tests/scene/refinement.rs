//! refinement

use super::*;

#[test]
fn refinement_splits_only_where_illuminance_changes() {
    let m = room_mesh([4.0, 4.0, 3.0], 0.5);
    // A sharp edge of light on the floor at x = 1.1: E = 1000 for x < 1.1, 100 beyond; 500
    // everywhere off the floor.
    let e = |p: DVec3, n: DVec3| {
        if n.z == 1.0 {
            if p.x < 1.1 { 1000.0 } else { 100.0 }
        } else {
            500.0
        }
    };
    let rule = RefineRule {
        threshold: 0.5,
        min_size_m: 0.05,
        max_depth: 3,
        floor_fraction: 0.01,
        max_patches: 1_000_000,
    };
    let (r, report) = mesh::refine_with_report(&m, &e, &rule);
    r.validate().unwrap();
    assert!(close(r.total_area_m2(), m.total_area_m2(), 1e-13));
    // Level 0: the 8 floor patches in the column 1.0..1.5 straddle the edge.
    assert_eq!(report.splits_per_level[0], 8);
    assert_eq!(report.splits_per_level.len(), 3);
    // Only floor patches are finer; walls and ceiling untouched.
    let count = |mesh: &Mesh, o: u32| mesh.patches.iter().filter(|p| p.object == o).count();
    assert_eq!(count(&r, 1), count(&m, 1));
    assert_eq!(count(&r, 2), count(&m, 2));
    assert!(count(&r, 0) > count(&m, 0));
    // The finest floor patches straddling x = 1.1 are 1/8 of the original size.
    let smallest = r
        .patches
        .iter()
        .filter(|p| p.object == 0)
        .map(|p| p.area_m2)
        .fold(f64::INFINITY, f64::min);
    assert!(close(smallest, 0.25 / 64.0, 1e-12), "{smallest}");
    // Midpoints are shared between split neighbours: no two vertices at the same place on
    // the floor.
    let mut floor_pts: Vec<[u64; 3]> = r
        .patches
        .iter()
        .filter(|p| p.object == 0)
        .flat_map(|p| p.corners.iter().map(|&c| r.vertices[c as usize]))
        .map(|v| [v.x.to_bits(), v.y.to_bits(), v.z.to_bits()])
        .collect();
    floor_pts.sort();
    floor_pts.dedup();
    let floor_vertices: std::collections::BTreeSet<u32> = r
        .patches
        .iter()
        .filter(|p| p.object == 0)
        .flat_map(|p| p.corners.clone())
        .collect();
    assert_eq!(floor_pts.len(), floor_vertices.len());
    // A smooth field does not split anything.
    let flat = mesh::refine(&m, &|_| 300.0, &rule);
    assert_eq!(flat, m);
}

#[test]
fn table_chair_room_figures() {
    let (s, _, _) = scene::load(&scenes().join("table-chair.toml")).unwrap();
    let (m, report) = mesh::build_with_report(&s).unwrap();
    m.validate().unwrap();
    let room = 2.0 * (4.0 * 5.0 + 5.0 * 3.0 + 3.0 * 4.0);
    // Less the footprints of the legs under the top and seat, and of the backrest on it.
    let table =
        2.0 * (1.2 * 0.8 + 1.2 * 0.03 + 0.8 * 0.03) + 4.0 * 4.0 * 0.05 * 0.72 - 4.0 * 0.05 * 0.05;
    let chair = 2.0 * (0.45 * 0.45 + 0.45 * 0.04 + 0.45 * 0.04) - 0.45 * 0.04 - 4.0 * 0.04 * 0.04
        + 16.0 * 0.04 * 0.41
        + 2.0 * (0.45 * 0.4 + 0.04 * 0.4)
        + 0.45 * 0.04;
    assert!(close(m.total_area_m2(), room + table + chair, 1e-12));
    assert_eq!(report.hidden_faces, 17);
    assert!(report.slivers.is_empty() && report.warnings.is_empty());
    println!(
        "table-chair: {} patches, {} vertices, objects {:?}, hidden {} faces ({:.4} m2)",
        m.patches.len(),
        m.vertices.len(),
        m.objects,
        report.hidden_faces,
        report.hidden_area_m2
    );
    // Patch counts and build times at finer patch sizes (for the solve benchmarks).
    let text = std::fs::read_to_string(scenes().join("table-chair.toml")).unwrap();
    for ps in [0.2, 0.1, 0.05] {
        let s = parse(&text.replace("patch_size = 0.25", &format!("patch_size = {ps}"))).unwrap();
        let t = std::time::Instant::now();
        let m = mesh::build(&s).unwrap();
        let dt = t.elapsed().as_secs_f64();
        m.validate().unwrap();
        assert!(close(m.total_area_m2(), room + table + chair, 1e-12));
        println!(
            "table-chair at patch_size {ps}: {} patches, {} vertices, built in {:.1} ms",
            m.patches.len(),
            m.vertices.len(),
            dt * 1e3
        );
    }
}

#[test]
fn oddities_are_warnings() {
    let (_, w, _) = Scene::parse_named(
        &format!("[room]\nsize = [4, 5, 3]\n[[object]]\nbuiltin = \"table\"\nposition = [0.2, 1, 0]\n[[luminaire]]\nfile = \"{LUM}\"\nposition = [2, 2, 3.5]\n"),
        &scenes(),
        Path::new("s.toml"),
    )
    .unwrap();
    assert_eq!(w.len(), 2, "{w:?}");
    // Typed: file, position and message apart; Display is the GNU form.
    assert_eq!((w[0].pos.unwrap().line, w[0].pos.unwrap().column), (8, 12));
    assert_eq!(w[0].file, Path::new("s.toml"));
    assert!(w[0].message.starts_with("luminaire"), "{w:?}");
    assert!(
        w[1].to_string()
            .starts_with("s.toml:3:1: warning: object 'table' reaches outside the room"),
        "{w:?}"
    );
}

#[test]
fn refinement_stops_at_the_patch_budget() {
    let m = room_mesh([1.0, 1.0, 1.0], 0.5);
    let rule = RefineRule {
        max_patches: 30,
        ..RefineRule::default()
    };
    // A field that always varies: x * 1000 + 1.
    let (r, report) = mesh::refine_with_report(&m, &|p, _| 1.0 + 1000.0 * p.x, &rule);
    assert!(report.truncated);
    assert!(r.patches.len() <= 30, "{}", r.patches.len());
    r.validate().unwrap();
    assert!(close(r.total_area_m2(), 6.0, 1e-13));
}

#[test]
fn more_error_positions() {
    // Missing required key: the table that lacks it.
    let e = err("[room]\nsize = [4, 5, 3]\n[[luminaire]]\nposition = [1, 1, 1]\n");
    assert!(
        e.starts_with("scene.toml:3:") || e.starts_with("scene.toml:4:"),
        "{e}"
    );
    assert!(e.contains("missing field `file`"), "{e}");
    // Wrong array length.
    let e = err("[room]\nsize = [4, 5]\n");
    assert!(e.starts_with("scene.toml:2:8: error:"), "{e}");
    // NaN and infinity are TOML numbers, and still refused.
    let e = err("[room]\nsize = [4, nan, 3]\n");
    assert!(
        e.starts_with("scene.toml:2:8: error: room size must be finite"),
        "{e}"
    );
    let e = err("[room]\nsize = [4, 5, 3]\n[mesh]\npatch_size = inf\n");
    assert!(
        e.starts_with("scene.toml:4:14: error: patch_size must be > 0"),
        "{e}"
    );
    let e = err("[room]\nsize = [4, 5, 3]\n[solve]\nstop = \"error:1%\"\nsolvr = \"cg\"\n");
    assert!(
        e.starts_with("scene.toml:5:1: error: unknown field `solvr`"),
        "{e}"
    );
    let e = err("[[object]]\nbuiltin = \"chair\"\nback_height = 0.3\n");
    assert!(
        e.starts_with("scene.toml:3:15: error: back_height 0.3 must be above seat_height"),
        "{e}"
    );
    let e = err("[[object]]\nbuiltin = \"table\"\nscale = [1, 0, 1]\n");
    assert!(
        e.starts_with("scene.toml:3:9: error: scale must be > 0"),
        "{e}"
    );
    let e = err(
        "[[object]]\nbuiltin = \"table\"\n[camera]\nposition = [1, 1, 1]\nlook_at = [1, 1, 0]\n",
    );
    assert!(
        e.starts_with("scene.toml:5:11: error: up must not be parallel"),
        "{e}"
    );
    let e = err("");
    assert!(
        e.starts_with("scene.toml: error: the scene has no surfaces"),
        "{e}"
    );
}

#[test]
fn huge_and_tiny_extremes_do_not_blow_up() {
    // A 2000 m plane at the default patch size would be 64 million patches: refused.
    let s = parse("[room]\nsize = [2000, 2000, 1]\n").unwrap();
    let e = mesh::build(&s).unwrap_err().to_string();
    assert!(e.contains("would exceed 2000000 patches"), "{e}");
    let s = parse("[room]\nsize = [4, 5, 3]\n[mesh]\npatch_size = 1e-300\n").unwrap();
    assert!(mesh::build(&s).is_err());
    // The same plane with a coarse patch size and a 1 mm table in it: fine, no NaN.
    let s = parse(
        "[room]\nsize = [2000, 2000, 1]\n[[object]]\nbuiltin = \"table\"\nscale = 0.001\nposition = [1000, 1000, 0]\n[mesh]\npatch_size = 50\n",
    )
    .unwrap();
    let (m, report) = mesh::build_with_report(&s).unwrap();
    m.validate().unwrap();
    assert!(report.slivers.is_empty(), "{:?}", report.slivers);
    let table = m.object_area_m2("table");
    let want = 1e-6
        * (2.0 * (1.2 * 0.8 + 1.2 * 0.03 + 0.8 * 0.03) + 16.0 * 0.05 * 0.72 - 4.0 * 0.05 * 0.05);
    assert!(close(table, want, 1e-12), "{table} vs {want}");
}

#[test]
fn rotated_furniture_against_a_wall_hides_its_back() {
    // A table rotated 90 degrees about z stands with its 1.2 m side along y; pushed so its
    // top's +x edge... is flush with the wall x = 4: nothing hidden but the leg ends (the top
    // does not touch the floor). A box rotated onto its side: an OBJ cube against the wall.
    let d = test_dir("scene-wall");
    write(
        &d,
        "cube.obj",
        "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\nf 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n",
    );
    // Rotated 90 about x, the cube's -y face turns to face -z... placed in a corner: the
    // faces on the floor (z = 0) and the walls x = 0 and y = 0 are hidden.
    let s = Scene::from_str(
        "[room]\nsize = [3, 3, 3]\n[[object]]\nobj = \"cube.obj\"\nrotation_deg = [90, 0, 0]\nposition = [0, 1, 0]\n",
        &d,
    )
    .unwrap();
    let (m, report) = mesh::build_with_report(&s).unwrap();
    m.validate().unwrap();
    assert_eq!(report.hidden_faces, 3);
    assert!(close(m.object_area_m2("cube"), 3.0, 1e-12));
}

#[test]
fn open_faces_are_left_out() {
    let s = parse("[room]\nsize = [4, 5, 3]\nopen = [\"ceiling\", \"wall_x1\", \"ceiling\"]\n")
        .unwrap();
    let room = s.room.as_ref().unwrap();
    assert_eq!(
        room.open,
        [scene::RoomFace::Ceiling, scene::RoomFace::WallX1]
    );
    assert!(!room.is_closed());
    let m = mesh::build(&s).unwrap();
    assert!(close(m.total_area_m2(), 94.0 - 20.0 - 15.0, 1e-13));
    assert_eq!(m.object_area_m2("ceiling"), 0.0);
    assert!(m.patches.iter().all(|p| p.centroid.x < 4.0 - 1e-9));
    let e = err("[room]\nsize = [4, 5, 3]\nopen = [\"roof\"]\n");
    assert!(
        e.starts_with("scene.toml:3:9: error: unknown variant `roof`"),
        "{e}"
    );
}

#[test]
fn vertex_average_weights_by_area() {
    let m = room_mesh([0.5, 0.5, 0.5], 0.25);
    let vals: Vec<f64> = (0..m.patches.len()).map(|i| i as f64).collect();
    let avg = m.vertex_average(&vals);
    let vp = m.vertex_patches();
    // The floor's centre vertex: mean of the four floor patches 0..4.
    let centre = (0..m.vertices.len())
        .find(|&v| m.vertices[v] == DVec3::new(0.25, 0.25, 0.0))
        .unwrap();
    assert_eq!(vp[centre], [0, 1, 2, 3]);
    assert!(close(avg[centre], 1.5, 1e-15));
    // A corner vertex belongs to one patch.
    assert_eq!(vp[0].len(), 1);
    assert_eq!(avg[0], 0.0);
}

#[test]
fn missing_scene_file_is_a_clear_error() {
    let e = scene::load(Path::new("/nonexistent/x.toml"))
        .unwrap_err()
        .to_string();
    assert!(
        e.starts_with("/nonexistent/x.toml: error: cannot read the scene file"),
        "{e}"
    );
}

#[test]
fn two_sided_obj_faces_get_a_back() {
    let d = test_dir("scene-two-sided");
    write(
        &d,
        "q.obj",
        "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n",
    );
    let s = Scene::from_str(
        "[[object]]\nobj = \"q.obj\"\ntwo_sided = true\n[mesh]\npatch_size = 0.5\n",
        &d,
    )
    .unwrap();
    let (m, report) = mesh::build_with_report(&s).unwrap();
    m.validate().unwrap();
    assert_eq!(m.patches.len(), 8);
    assert_eq!(report.back_to_back, 1);
    assert!(m.patches[..4].iter().all(|p| p.normal == DVec3::Z));
    assert!(m.patches[4..].iter().all(|p| p.normal == DVec3::NEG_Z));
    let e = err("[[object]]\nbuiltin = \"table\"\ntwo_sided = true\n");
    assert!(
        e.starts_with("scene.toml:3:13: error: key 'two_sided' applies to OBJ objects only"),
        "{e}"
    );
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    /// Any box room, any patch size: patches cover the faces exactly, edges stay within
    /// the patch size, the mesh validates.
    #[test]
    fn prop_room_mesh_covers_exactly(x in 0.1..10.0f64, y in 0.1..10.0f64, z in 0.1..10.0f64, k in 1.0..30.0f64) {
        let patch = x.max(y).max(z) / k;
        let m = room_mesh([x, y, z], patch);
        m.validate().unwrap();
        let want = 2.0 * (x * y + y * z + z * x);
        prop_assert!((m.total_area_m2() - want).abs() <= 1e-12 * want);
        for i in 0..m.patches.len() {
            let c = m.corners(i);
            for j in 0..4 {
                prop_assert!((c[(j + 1) % 4] - c[j]).length() <= patch * (1.0 + 1e-12));
            }
        }
    }

    /// A table and a chair at any rotation and position keep their area and hidden-face
    /// count; their patches all lie on the side of their normal away from the box centre
    /// of their own block (outward), checked via validate and the area.
    #[test]
    fn prop_furniture_area_is_rotation_invariant(rz in -360.0..360.0f64, px in 1.0..3.0f64, py in 1.0..4.0f64) {
        let s = parse(&format!(
            "[room]\nsize = [4, 5, 3]\n[[object]]\nbuiltin = \"table\"\nposition = [{px}, {py}, 0]\nrotation_deg = [0, 0, {rz}]\n[[object]]\nbuiltin = \"chair\"\nposition = [{py}, {px}, 0]\nrotation_deg = [0, 0, {}]\n",
            -rz
        ))
        .unwrap();
        let (m, report) = mesh::build_with_report(&s).unwrap();
        m.validate().unwrap();
        prop_assert_eq!(report.hidden_faces, 17);
        let table = 2.0 * (1.2 * 0.8 + 1.2 * 0.03 + 0.8 * 0.03) + 16.0 * 0.05 * 0.72
            - 4.0 * 0.05 * 0.05;
        prop_assert!(close(m.object_area_m2("table"), table, 1e-12));
    }

    /// Garbage OBJ text never panics: it loads or fails with an error naming the file.
    #[test]
    fn prop_obj_garbage_does_not_panic(lines in proptest::collection::vec(
        prop_oneof![
            Just("v 0 0 0".to_string()),
            Just("v 1 0 0".to_string()),
            Just("v 0 1 1e3".to_string()),
            Just("vn 0 0 1".to_string()),
            Just("vt 0.5 0.5".to_string()),
            Just("o part".to_string()),
            Just("g".to_string()),
            Just("usemtl none".to_string()),
            Just("mtllib missing.mtl".to_string()),
            "f( -?[0-9]{1,2}(/[0-9]?(/[0-9])?)?){0,5}",
            "[a-z]{1,3} [0-9. -]{0,8}",
        ],
        0..12,
    )) {
        let d = test_dir("scene-obj-garbage");
        write(&d, "g.obj", &lines.join("\n"));
        match Scene::from_str("[[object]]\nobj = \"g.obj\"\n[mesh]\npatch_size = 10\n", &d) {
            Ok(s) => {
                if let Ok(m) = mesh::build(&s) {
                    m.validate().unwrap();
                }
            }
            Err(e) => prop_assert!(e.to_string().contains("g.obj"), "{}", e),
        }
    }
}

#[test]
fn obj_neighbours_share_vertices() {
    let d = test_dir("scene-obj-weld");
    // A unit square as two triangles: N = ceil(sqrt 2 / 0.5) = 3 rows each, 9 + 9 patches;
    // 10 + 10 vertices, of which the 4 on the diagonal are shared.
    write(
        &d,
        "tris.obj",
        "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3\nf 1 3 4\n",
    );
    let s = Scene::from_str(
        "[[object]]\nobj = \"tris.obj\"\n[mesh]\npatch_size = 0.5\n",
        &d,
    )
    .unwrap();
    let m = mesh::build(&s).unwrap();
    m.validate().unwrap();
    assert_eq!(m.patches.len(), 18);
    assert_eq!(m.vertices.len(), 16);
    // Two coplanar unit quads sharing an edge: 2x2 each, 9 + 9 vertices, 3 shared.
    write(
        &d,
        "quads.obj",
        "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 0 0\nv 2 1 0\nf 1 2 3 4\nf 2 5 6 3\n",
    );
    let s = Scene::from_str(
        "[[object]]\nobj = \"quads.obj\"\n[mesh]\npatch_size = 0.5\n",
        &d,
    )
    .unwrap();
    let m = mesh::build(&s).unwrap();
    m.validate().unwrap();
    assert_eq!(m.patches.len(), 8);
    assert_eq!(m.vertices.len(), 15);
    // The same two quads folded 90 degrees (a crease): not shared.
    write(
        &d,
        "fold.obj",
        "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 1 0 1\nv 1 1 1\nf 1 2 3 4\nf 2 5 6 3\n",
    );
    let s = Scene::from_str(
        "[[object]]\nobj = \"fold.obj\"\n[mesh]\npatch_size = 0.5\n",
        &d,
    )
    .unwrap();
    let m = mesh::build(&s).unwrap();
    assert_eq!(m.vertices.len(), 18);
}

#[test]
fn faces_on_the_floor_facing_up_are_lifted() {
    let d = test_dir("scene-rug");
    write(
        &d,
        "rug.obj",
        "v 1 1 0\nv 2 1 0\nv 2 2 0\nv 1 2 0\nf 1 2 3 4\n",
    );
    let s = Scene::from_str(
        "[room]\nsize = [4, 5, 3]\n[[object]]\nobj = \"rug.obj\"\n",
        &d,
    )
    .unwrap();
    let (m, report) = mesh::build_with_report(&s).unwrap();
    m.validate().unwrap();
    assert_eq!(report.lifted_faces, 1);
    let id = m.objects.iter().position(|o| o == "rug").unwrap() as u32;
    for p in m.patches.iter().filter(|p| p.object == id) {
        assert_eq!(p.normal, DVec3::Z);
        assert!((p.centroid.z - 5e-6).abs() < 1e-18, "{}", p.centroid.z);
    }
    assert!(close(m.object_area_m2("rug"), 1.0, 1e-14));
}
