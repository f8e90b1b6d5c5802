//! The canonical intensity distribution: C-planes x gamma angles in cd, over the sphere.
//!
//! # Orientation convention
//!
//! Written down once here and relied on everywhere (README "Orientation"):
//! - CIE type C: gamma 0 points to nadir, 90 is horizontal, 180 is zenith;
//! - C0 lies along the luminaire's length axis, C90 across it;
//! - C grows counter-clockwise seen from above: in the luminaire's frame (x along C0,
//!   y along C90, z up) the direction of (C, gamma) is
//!   (sin gamma cos C, sin gamma sin C, -cos gamma). LM-63 type C measures horizontal
//!   angles counter-clockwise too, so IES H = C and V = gamma;
//! - IES and EULUMDAT use the same angles: conversion never rotates the C-planes (in the
//!   corpus pairs that hold one luminaire in both formats the intensities agree plane by
//!   plane at the same C, see tests/photometry.rs);
//! - dimensions: [`LuminousShape`] has `length_m` along C0 and `width_m` along C90. IES
//!   length (record A 9) lies along the 0-180 plane (LM-63-2002: width, length, height are
//!   measured in Y, X, Z, X being the 0-180 plane); EULUMDAT length (lines 13/16) is taken
//!   along C0 as well, so length maps to length. (luxpy's and QLumEdit's converters write the
//!   LDT length into the IES *width* field while keeping the angles; the luxpy corpus pairs
//!   show that swap. We follow the two specifications instead, and say so.)
//! - types A and B are resampled to C with the aim (H 0, V 0) at nadir ([`types_ab`]).
//!
//! Intensities are stored for the planes the source file stored, together with the
//! symmetry that completes the sphere; queries fold (C, gamma) into the stored range, so
//! no expansion happens unless a caller asks for it. Interpolation is bilinear in
//! (C, gamma), and every integral ([`flux`]) is exact for that interpolant.

pub mod details;
mod distribution;
pub mod dump;
mod error;
pub mod flux;
pub mod from_ies;
pub mod from_ldt;
mod info;
pub mod metrics;
mod model;
pub mod report;
pub mod shape;
pub mod to_ies;
pub mod to_ldt;
pub mod types_ab;
pub mod validate;

pub use details::{PhotometricKind, SourceDetails, Tilt};
pub use distribution::{Distribution, DistributionError, Symmetry};
pub use error::PhotometryError;
pub use from_ies::from_ies;
pub use from_ldt::from_ldt;
pub use info::{LuminaireInfo, LuminousShape, SourceFormat};
pub use metrics::{Metrics, metrics};
pub use model::{IntensityModel, direction_to_c_gamma};
pub use to_ies::to_ies;
pub use to_ldt::to_ldt;
