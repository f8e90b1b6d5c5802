//! The canonical intensity distribution: C-planes x gamma angles in cd, over the sphere.
//!
//! Conventions (CIE type C, written down once here and relied on everywhere):
//! - gamma 0 points to nadir, 90 is horizontal, 180 is zenith;
//! - C0 lies along the luminaire's length axis, C90 across it;
//! - C grows counter-clockwise seen from above: in the luminaire's frame (x along C0,
//!   y along C90, z up) the direction of (C, gamma) is
//!   (sin gamma cos C, sin gamma sin C, -cos gamma).
//!
//! Intensities are stored for the planes the source file stored, together with the
//! symmetry that completes the sphere; queries fold (C, gamma) into the stored range, so
//! no expansion happens unless a caller asks for it.

mod distribution;
pub mod from_gonio;
mod info;
mod model;

pub use distribution::{Distribution, DistributionError, Symmetry};
pub use info::{LuminaireInfo, LuminousShape, SourceFormat};
pub use model::{IntensityModel, direction_to_c_gamma};
