//! The JSON dump of a distribution: `candela convert x.ies -o x.json`.
//!
//! ```json
//! {
//!   "candela_artifact": "photometry",
//!   "version": 1,
//!   "distribution": {
//!     "c_deg": [0.0, 90.0],            // stored C-planes, degrees
//!     "gamma_deg": [0.0, 45.0, 90.0],  // gamma angles, 0 = nadir
//!     "intensity_cd": [...],           // row-major, one row of gamma values per plane, cd
//!     "symmetry": "quadrant",          // none | rotational | c0_c180 | c90_c270 | quadrant
//!     "info": { "name", "manufacturer", "catalog_number", "source": {"format", "version"},
//!               "lamp_flux_lm" (null = absolute), "lamp_count", "lamp", "input_watts",
//!               "luminous_shape": {"shape": "rectangle", "length_m", "width_m", ...},
//!               "keywords": [["TEST", "..."], ...] },
//!     "details": { "photometric_type": "c" | "b" | "a", "original_grid", "tilt",
//!                  "ies": {...} | null, "ldt": {...} | null }
//!   }
//! }
//! ```
//!
//! Numbers are written with the shortest representation that reads back to the same f64
//! (serde_json, with `float_roundtrip` on the reading side), so dump -> read is exact. On
//! reading, the distribution's invariants are checked again.

use serde::{Deserialize, Serialize};

use super::Distribution;

/// The artifact tag.
pub const ARTIFACT: &str = "photometry";
/// The dump format version.
pub const VERSION: u32 = 1;

#[derive(Serialize)]
struct DumpOut<'a> {
    candela_artifact: &'static str,
    version: u32,
    distribution: &'a Distribution,
}

#[derive(Deserialize)]
struct DumpIn {
    candela_artifact: String,
    version: u32,
    distribution: Distribution,
}

/// Why a dump cannot be read: with a 1-based line and column when serde_json has one.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{message}")]
pub struct DumpError {
    /// 1-based line (0 when not known).
    pub line: usize,
    /// 1-based column (0 when not known).
    pub column: usize,
    /// What is wrong.
    pub message: String,
}

/// The dump text (pretty-printed, trailing newline).
pub fn to_json(d: &Distribution) -> String {
    let mut s = serde_json::to_string_pretty(&DumpOut {
        candela_artifact: ARTIFACT,
        version: VERSION,
        distribution: d,
    })
    .unwrap_or_default();
    s.push('\n');
    s
}

/// Read a dump back.
pub fn from_json(text: &str) -> Result<Distribution, DumpError> {
    let v: DumpIn = serde_json::from_str(text).map_err(|e| DumpError {
        line: e.line(),
        column: e.column(),
        message: e
            .to_string()
            .split(" at line ")
            .next()
            .unwrap_or("")
            .to_string(),
    })?;
    let whole = |message: String| DumpError {
        line: 1,
        column: 1,
        message,
    };
    if v.candela_artifact != ARTIFACT {
        return Err(whole(format!(
            "candela_artifact is '{}', expected '{ARTIFACT}'",
            v.candela_artifact
        )));
    }
    if v.version != VERSION {
        return Err(whole(format!(
            "dump version {} is not supported (this candela reads version {VERSION})",
            v.version
        )));
    }
    v.distribution
        .revalidate()
        .map_err(|e| whole(format!("invalid distribution: {e}")))
}
