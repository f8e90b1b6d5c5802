//! The direct and interreflection stages: visibility (BVH), luminaires, form factors,
//! solvers and stop rules.
//!
//! Flow: [`geometry::Geometry::new`] (polygons; which patches can occlude; BVH over the
//! occluders only) → [`direct_budget::direct_within`] (illuminance per patch from the luminaires, to an
//! error budget; [`direct::direct`] conserves flux exactly and is its reference) →
//! [`solve::solve`] (interreflection) → [`result::Radiosity`] (exitance, log, energy
//! balance, work counters) → [`grid::illuminance`] for calculation grids, [`dump`] for
//! the CSV files.

pub mod bound;
pub mod bvh;
pub mod direct;
pub mod direct_budget;
pub mod direct_points;
pub mod dump;
pub mod form_factor;
pub mod geometry;
pub mod grid;
pub mod hierarchy;
pub mod luminaire;
pub mod monte_carlo;
mod near_field;
mod penumbra;
pub mod result;
pub mod shaft;
pub mod solve;
pub mod stop;
pub mod transport;

pub use direct::{Direct, direct};
pub use direct_budget::direct_within;
pub use geometry::Geometry;
pub use luminaire::Luminaire;
pub use result::{EnergyBalance, LogEntry, Radiosity, Work};
pub use solve::{SolveError, SolveOptions, Solver, solve};
pub use stop::{Checkpoint, StopRule, StopRuleError};
