//! The direct and interreflection stages: visibility (BVH), luminaires, form factors,
//! solvers and stop rules.
//!
//! Flow: [`geometry::Geometry::new`] (polygons; which patches can occlude; BVH over the
//! occluders only) → [`direct::direct`] (illuminance per patch from the luminaires) →
//! [`solve::solve`] (interreflection) → [`result::Radiosity`] (exitance, log, energy
//! balance, work counters) → [`grid::illuminance`] for calculation grids, [`dump`] for
//! the CSV files.

pub mod bvh;
pub mod direct;
pub mod dump;
pub mod form_factor;
pub mod geometry;
pub mod grid;
pub mod hierarchy;
pub mod luminaire;
pub mod result;
pub mod solve;
pub mod stop;
pub mod transport;

pub use direct::{Direct, direct};
pub use geometry::Geometry;
pub use luminaire::Luminaire;
pub use result::{EnergyBalance, LogEntry, Radiosity, Work};
pub use solve::{SolveError, SolveOptions, Solver, solve};
pub use stop::{Checkpoint, StopRule, StopRuleError};
