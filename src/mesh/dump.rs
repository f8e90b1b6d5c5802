//! `mesh.obj` (for looking at) and `mesh.json` (for reading back, exactly).
//!
//! mesh.json: `{"candela_artifact": "mesh", "version": 1, "objects": [names],
//! "vertices": [[x, y, z], ...], "patches": [{"corners", "normal", "area_m2", "centroid",
//! "reflectance", "object"}, ...]}`, one vertex or patch per line, numbers in the shortest
//! form that reads back to the same f64.
//!
//! mesh.obj: the vertices, then for each patch `g patch_N` and its face (1-based indices),
//! with `o NAME` whenever the object changes.

use std::fmt::Write;

use serde::Deserialize;

use super::build::MeshError;
use super::{Mesh, Patch};
use crate::util::shortest as num;

/// The mesh as Wavefront OBJ, patches as groups `patch_N` (N = index in [`Mesh::patches`]).
pub fn to_obj(mesh: &Mesh) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "# candela mesh: {} vertices, {} patches, {} objects",
        mesh.vertices.len(),
        mesh.patches.len(),
        mesh.objects.len()
    );
    for v in &mesh.vertices {
        let _ = writeln!(s, "v {} {} {}", num(v.x), num(v.y), num(v.z));
    }
    let mut current = None;
    for (i, p) in mesh.patches.iter().enumerate() {
        if current != Some(p.object) {
            current = Some(p.object);
            let name = mesh
                .objects
                .get(p.object as usize)
                .map(String::as_str)
                .unwrap_or("unknown");
            let _ = writeln!(s, "o {}", name.replace(char::is_whitespace, "_"));
        }
        let _ = writeln!(s, "g patch_{i}");
        s.push('f');
        for c in &p.corners {
            let _ = write!(s, " {}", c + 1);
        }
        s.push('\n');
    }
    s
}

/// The mesh as JSON that [`from_json`] reads back to an equal [`Mesh`].
pub fn to_json(mesh: &Mesh) -> String {
    let mut s = String::from("{\n  \"candela_artifact\": \"mesh\",\n  \"version\": 1,\n");
    let _ = writeln!(s, "  \"objects\": {},", j(&mesh.objects));
    s.push_str("  \"vertices\": [");
    for (i, v) in mesh.vertices.iter().enumerate() {
        s.push_str(if i == 0 { "\n    " } else { ",\n    " });
        s.push_str(&j(v));
    }
    s.push_str(if mesh.vertices.is_empty() {
        "],\n"
    } else {
        "\n  ],\n"
    });
    s.push_str("  \"patches\": [");
    for (i, p) in mesh.patches.iter().enumerate() {
        s.push_str(if i == 0 { "\n    " } else { ",\n    " });
        s.push_str(&j(p));
    }
    s.push_str(if mesh.patches.is_empty() {
        "]\n}\n"
    } else {
        "\n  ]\n}\n"
    });
    s
}

/// serde_json of a value (vectors, names and patches cannot fail to serialise).
fn j<T: serde::Serialize>(v: &T) -> String {
    serde_json::to_string(v).unwrap_or_default()
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct MeshFile {
    candela_artifact: String,
    version: u32,
    objects: Vec<String>,
    vertices: Vec<glam::DVec3>,
    patches: Vec<Patch>,
}

/// Read a mesh written by [`to_json`], and check it ([`Mesh::validate`]).
pub fn from_json(text: &str) -> Result<Mesh, MeshError> {
    let f: MeshFile = serde_json::from_str(text).map_err(|e| MeshError {
        message: format!("mesh.json: {e}"),
    })?;
    if f.candela_artifact != "mesh" {
        return Err(MeshError {
            message: format!("this is a '{}' artifact, not a mesh", f.candela_artifact),
        });
    }
    if f.version != 1 {
        return Err(MeshError {
            message: format!("mesh version {} is not supported (1 is)", f.version),
        });
    }
    let mesh = Mesh {
        vertices: f.vertices,
        patches: f.patches,
        objects: f.objects,
    };
    mesh.validate().map_err(|message| MeshError { message })?;
    Ok(mesh)
}
