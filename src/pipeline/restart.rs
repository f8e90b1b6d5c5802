//! Reading a dump back for `--from`: the mesh, the direct stage (`solve --from`) and the
//! radiosities (`render --from`), from either command's dump (they write the same schemas,
//! [`crate::radiosity::dump`]), with file:line:column errors. The dump's fingerprint is
//! checked first ([`super::fingerprint`]).

use std::path::{Path, PathBuf};

use candela_formats::Pos;

use super::PipelineError;
use crate::mesh::Mesh;
use crate::radiosity::dump::{self as rd, DumpError};

/// What `--from` reads back: the mesh, exitance and illuminance per patch, files read.
pub type SolvedDump = (Mesh, Vec<[f64; 3]>, Vec<f64>, Vec<PathBuf>);

impl From<DumpError> for PipelineError {
    fn from(e: DumpError) -> Self {
        PipelineError::at(&e.file, Pos::new(e.line as u32, e.column as u32), e.message)
    }
}

fn read_text(path: &Path, what: &str) -> Result<String, PipelineError> {
    std::fs::read_to_string(path)
        .map_err(|e| PipelineError::in_file(path, format!("cannot read the dumped {what}: {e}")))
}

/// Read a dump's mesh and radiosities for `render --from`.
pub fn read_solved(dir: &Path) -> Result<SolvedDump, PipelineError> {
    let mesh_path = dir.join("mesh.json");
    let mesh = read_mesh(&mesh_path)?;
    let path = dir.join(rd::RADIOSITY.file);
    let r = rd::read_radiosity(&path, &read_text(&path, "radiosities")?, mesh.patches.len())?;
    Ok((mesh, r.exitance, r.illuminance_lux, vec![mesh_path, path]))
}

/// Read a dump's mesh.json and direct.csv for `solve --from`: the direct illuminance per
/// patch.
pub fn read_mesh_direct(dir: &Path) -> Result<(Mesh, Vec<f64>, Vec<PathBuf>), PipelineError> {
    let mesh_path = dir.join("mesh.json");
    let mesh = read_mesh(&mesh_path)?;
    let path = dir.join(rd::DIRECT.file);
    let lux = rd::read_direct(
        &path,
        &read_text(&path, "direct stage")?,
        mesh.patches.len(),
    )?;
    Ok((mesh, lux, vec![mesh_path, path]))
}

fn read_mesh(mesh_path: &Path) -> Result<Mesh, PipelineError> {
    let text = read_text(mesh_path, "mesh")?;
    crate::mesh::dump::from_json(&text).map_err(|e| PipelineError::in_file(mesh_path, e.message))
}
