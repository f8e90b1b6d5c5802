//! Scene file and mesh: schema errors with positions, rotation order, grids, mesh areas,
//! vertex sharing, OBJ import, dumps, refinement, scale invariance.

use crate::util::{fixture, test_dir};
use candela::mesh::{self, Mesh, RefineRule};
use candela::scene::{self, Scene, SceneError};
use glam::DVec3;
use proptest::prelude::*;
use std::path::{Path, PathBuf};

mod dumps;
mod obj;
mod refinement;
mod room_mesh;
mod schema;
mod tilt;

fn scenes() -> PathBuf {
    fixture("scenes")
}

/// Parse a scene text in the fixtures/scenes folder (so relative paths resolve).
fn parse(text: &str) -> Result<Scene, SceneError> {
    Scene::from_str(text, &scenes())
}

fn err(text: &str) -> String {
    parse(text).expect_err("should fail").to_string()
}

const LUM: &str = "../corpus/ldt/eulumdat-luminance__sample_01_isym1.ldt";

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol * (1.0 + a.abs().max(b.abs()))
}

fn lum(rot: &str) -> scene::Luminaire {
    let s = parse(&format!(
        "[room]\nsize = [4, 5, 3]\n[[luminaire]]\nfile = \"{LUM}\"\nposition = [2, 2, 2]\nrotation_deg = {rot}\n"
    ))
    .unwrap();
    s.luminaires[0].clone()
}

fn same(a: DVec3, b: DVec3) -> bool {
    (a - b).length() < 1e-12
}

fn room_mesh(size: [f64; 3], patch: f64) -> Mesh {
    let s = parse(&format!(
        "[room]\nsize = [{}, {}, {}]\n[mesh]\npatch_size = {patch}\n",
        size[0], size[1], size[2]
    ))
    .unwrap();
    mesh::build(&s).unwrap()
}

fn write(dir: &Path, name: &str, text: &str) -> PathBuf {
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p
}
