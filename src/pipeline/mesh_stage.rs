//! The mesh stage that `solve` and `render` share.
//!
//! Both commands must see one mesh for one scene, or a dump of one cannot feed the other
//! (`solve --from` checks the dumped mesh against the scene's). The stage builds the
//! scene's patches and refines them where the direct illuminance changes fast (the rule in
//! [`crate::mesh::RefineRule`]), judging the illuminance with the real luminaires.

use glam::DVec3;

use crate::mesh::{self, Mesh, MeshError, RefineRule};
use crate::radiosity::{self, Geometry, Luminaire};
use crate::scene::Scene;

/// `geometry` told about the scene's box room, if it has one (see
/// [`Geometry::with_enclosure`]).
pub fn enclosed(geometry: Geometry, scene: &Scene) -> Geometry {
    match &scene.room {
        Some(room) => geometry.with_enclosure(room.size_m, room.opening_polygons()),
        None => geometry,
    }
}

/// Mesh `scene` and refine it under `luminaires`. `extra_points` are the points (luminaire
/// positions, grid points) that decide which patches can occlude; they change what is
/// traced, never the illuminance, so the mesh does not depend on them.
pub fn mesh_scene(
    scene: &Scene,
    luminaires: &[Luminaire],
    extra_points: &[DVec3],
) -> Result<Mesh, MeshError> {
    let coarse = mesh::build(scene)?;
    let geometry = Geometry::new(&coarse, extra_points);
    let rule = RefineRule::from_settings(&scene.mesh);
    Ok(mesh::refine_oriented(
        &coarse,
        &|p, n| radiosity::direct::illuminance_at(&geometry, luminaires, p, n, &[]).0,
        &rule,
    ))
}
