//! candela: photometric data from the goniophotometer to the rendered room.
//!
//! The stages, each a module with a typed artifact in and out: [`photometry`] (reading a
//! file into the canonical [`photometry::Distribution`]), [`fit`] (polynomial fits),
//! [`plot`] (SVG diagrams), [`catalog`] (datasheets), [`scene`] (the TOML scene), [`mesh`]
//! (patches), [`radiosity`] (direct and interreflection stages), [`render`] (images and
//! the histogram gate), and [`pipeline`], which composes them as `candela solve` and
//! `candela render` do, with dumps that can be read back.
//!
//! The library never prints and never exits; the `candela` binary does that. Its
//! dependencies (clap, indicatif) sit behind the default `cli` feature, so
//! `default-features = false` gives the library alone.
//!
//! # Read a photometric file and print its flux
//!
//! [`input::load`] reads IES (with its TILT file), EULUMDAT, the JSON dumps, fit JSON
//! and goniophotometer logs, by extension or content:
//!
//! ```
//! use std::path::Path;
//! use candela::input::{self, LoadOptions};
//! use candela::photometry;
//!
//! let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("fixtures/render/isotropic_1000cd.ies");
//! let loaded = input::load(&path, &LoadOptions::default())?;
//! let flux_lm = photometry::flux::luminous_flux_lm(&loaded.distribution);
//! println!("{}: {flux_lm:.1} lm", path.display());
//! // 1000 cd in every direction: 4 pi 1000 lm.
//! assert!((flux_lm - 4000.0 * std::f64::consts::PI).abs() < 1e-6 * flux_lm);
//! # Ok::<(), input::LoadError>(())
//! ```
//!
//! # From a scene file to grid illuminance
//!
//! [`pipeline::solve()`] runs every stage a grid needs and returns the grids, the report
//! and the files it would write; it writes nothing itself.
//!
//! ```
//! use candela::pipeline::{self, SolveRequest};
//!
//! // A black 2 m cube with a 1000 cd isotropic source 1 m above one grid point: no light
//! // comes back from the walls, so the point gets I / d^2 = 1000 lx.
//! let ies = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
//!     .join("fixtures/render/isotropic_1000cd.ies");
//! let dir = tempfile::tempdir()?;
//! let scene = dir.path().join("scene.toml");
//! std::fs::write(&scene, format!(r#"
//! [room]
//! size = [2.0, 2.0, 2.0]
//! reflectance = 0.0
//!
//! [[luminaire]]
//! file = "{}"
//! position = [1.0, 1.0, 1.5]
//!
//! [[grid]]
//! name = "middle"
//! height = 0.5
//! count = [1, 1]
//! "#, ies.display()))?;
//!
//! let run = pipeline::solve(&SolveRequest { scene, ..Default::default() })?;
//! let lux = run.grids[0].values[0].lux;
//! assert!((lux - 1000.0).abs() < 1e-3, "{lux} lx");
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
#![forbid(unsafe_code)]

pub mod catalog;
#[cfg(feature = "cli")]
#[doc(hidden)]
pub mod cli;
pub mod compare;
pub mod datasheet;
pub mod fit;
pub mod input;
pub mod mesh;
pub mod photometry;
pub mod pipeline;
pub mod plot;
pub mod radiance;
pub mod radiosity;
pub mod render;
pub mod scene;
pub(crate) mod util;

pub use candela_formats as formats;
