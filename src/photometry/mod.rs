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
//! - dimensions: [`LuminousShape`] has `length_m` along C0 and `width_m` along C90, in the
//!   file's own angles. IES length (record A 9) lies along the 0-180 plane and width along
//!   90-270 (LM-63-2002: width, length, height in Y, X, Z). The EULUMDAT length (lines
//!   13/16) is read along **C90** and its width along C0: the luxpy corpus pairs hold the
//!   same intensities at the same C in .ldt and .ies, with the LDT length 300 mm written as
//!   IES *width* 0.300 (QLumEdit's exporter does the same); with LM-63's width along 90-270
//!   that puts the EULUMDAT length along C90 (European datasheets draw C0-C180 as the
//!   transverse plane of a linear luminaire). So IES width <-> LDT length, IES length <->
//!   LDT width, and the C angles are never rotated. "C0 along the length" therefore holds
//!   for files that follow LM-63's convention; an EULUMDAT file's long axis is its C90.
//!   The same luminaire exported "CIE" and "IESNA" style by one goniophotometer
//!   (MAXWELL-8-T4 in the corpus) differs by a 90 degree rotation, I_IESNA(C) =
//!   I_CIE(C + 90), not by a mirror: both keep C counter-clockwise. candela reads each
//!   file in its own angles and does not guess which convention a file followed.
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
pub mod from_gonio;
pub mod from_ies;
pub mod from_ldt;
mod gonio_checks;
mod info;
pub mod metrics;
mod model;
pub mod report;
pub mod shape;
pub mod to_ies;
pub mod to_ldt;
pub mod transform;
pub mod types_ab;
pub mod units;
pub mod validate;
pub(crate) mod value_pos;

pub use details::{PhotometricKind, SourceDetails, Tilt};
pub use distribution::{Distribution, DistributionError, Symmetry};
pub use error::PhotometryError;
pub use from_ies::from_ies;
pub use from_ldt::from_ldt;
pub use info::{LuminaireInfo, LuminousShape, SourceFormat};
pub use metrics::{Metrics, metrics};
pub use model::{IntensityModel, direction_to_c_gamma, direction_to_gamma};
pub use to_ies::to_ies;
pub use to_ldt::to_ldt;
pub use units::Units;
