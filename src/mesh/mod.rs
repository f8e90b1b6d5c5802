//! Patches: the surfaces of a scene cut into pieces small enough to carry one radiosity.

use glam::DVec3;
use serde::{Deserialize, Serialize};

/// One patch: a planar triangle or quad with shared vertices.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Patch {
    /// Indices into [`Mesh::vertices`], counter-clockwise seen from the front (3 or 4).
    pub corners: Vec<u32>,
    /// Unit normal of the front (lit) side.
    pub normal: DVec3,
    /// Area, m^2.
    pub area_m2: f64,
    /// Centroid, m.
    pub centroid: DVec3,
    /// Diffuse reflectance per channel (r, g, b), each in [0, 1).
    pub reflectance: [f64; 3],
    /// Index into [`Mesh::objects`]: which scene object the patch belongs to.
    pub object: u32,
}

/// The patches of a scene.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct Mesh {
    /// Shared vertex positions, m.
    pub vertices: Vec<DVec3>,
    /// Patches.
    pub patches: Vec<Patch>,
    /// Object names (`floor`, `walls`, `table`...), indexed by [`Patch::object`].
    pub objects: Vec<String>,
}
