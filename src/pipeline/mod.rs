//! The pipeline: stages run on demand, artifact dumps, restarts from dumps.
//!
//! (Being built.)

pub mod chart;
pub mod report;
