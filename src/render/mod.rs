//! Rendering the solved room: camera, visibility, smooth shading, tone mapping, false colour,
//! image files, and the brightness histograms the histogram gate watches.
//!
//! The stages inside: [`camera`] (a pinhole with a vertical field of view) -> [`raster`]
//! (z-buffer visibility, once per view) -> [`shade`] (vertex-gathered, Gouraud-interpolated
//! exitance; luminance = exitance / pi) -> [`tonemap`] / [`falsecolor`] (8-bit pictures) and
//! [`output`] (PNG, float `.hdr` of luminance). [`histogram`] holds the region masks and
//! means; [`gate`] the stopping rule built on them.
//!
//! Visibility is split from shading so that the gate can re-shade at every checkpoint for
//! the price of one pass over the pixels.

pub mod camera;
pub mod falsecolor;
pub mod font;
pub mod gate;
pub mod histogram;
pub mod output;
pub mod raster;
pub mod shade;
pub mod tonemap;

pub use camera::{Camera, CameraError, View};
pub use raster::{NO_PATCH, Visibility};
pub use shade::{Adjacency, Frame};

use crate::mesh::Mesh;

/// One view of one mesh, with the per-view work (visibility, adjacency) done once.
#[derive(Debug, Clone)]
pub struct Renderer<'a> {
    /// The mesh.
    pub mesh: &'a Mesh,
    /// The camera frame.
    pub view: camera::View,
    /// What each pixel sees.
    pub visibility: Visibility,
    /// Vertex -> patches.
    pub adjacency: Adjacency,
}

impl<'a> Renderer<'a> {
    /// Rasterise `mesh` through `camera`.
    pub fn new(mesh: &'a Mesh, camera: &Camera) -> Result<Self, CameraError> {
        let view = camera.view()?;
        let visibility = raster::rasterise(mesh, &view);
        let adjacency = Adjacency::new(mesh);
        Ok(Renderer {
            mesh,
            view,
            visibility,
            adjacency,
        })
    }

    /// Shade with per-patch exitance (lm/m^2 per channel); illuminance is derived from it by
    /// [`crate::radiosity::result::illuminance_lux`] (0 on black patches) when
    /// `illuminance_lux` is `None`.
    pub fn shade(&self, exitance: &[[f64; 3]], illuminance_lux: Option<&[f64]>) -> Frame {
        let derived;
        let ill = match illuminance_lux {
            Some(e) => e,
            None => {
                derived = crate::radiosity::result::illuminance_lux(self.mesh, exitance, None);
                &derived
            }
        };
        shade::shade(self.mesh, &self.adjacency, &self.visibility, exitance, ill)
    }
}
