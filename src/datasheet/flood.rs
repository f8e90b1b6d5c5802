//! Floodlight classification: the NEMA beam type of the horizontal and vertical beam
//! spreads.
//!
//! Spreads are read in type B angles (H to the right, V up, the aim at H = V = 0, as
//! [`crate::photometry::types_ab`] maps them): through the maximum intensity, along H at
//! the peak's V and along V at the peak's H, out to where the intensity falls to 10 % of
//! the maximum (the NEMA beam spread), found by bisection on the interpolated data.
//!
//! NEMA types by spread: 1 from 10 to under 18 deg, 2 to 29, 3 to 46, 4 to 70, 5 to 100,
//! 6 to 130, 7 from 130 up; below 10 deg there is no NEMA type. These limits are the ones
//! the IES Lighting Handbook tabulates for NEMA FL-11; no primary copy of that table was at
//! hand, so they are from it as remembered.

use serde::Serialize;

use crate::photometry::types_ab::ab_direction;
use crate::photometry::{IntensityModel, PhotometricKind, direction_to_c_gamma};

/// NEMA type of a beam spread in degrees, `None` below 10.
pub fn nema_type(spread_deg: f64) -> Option<u8> {
    const UPPER: [f64; 6] = [18.0, 29.0, 46.0, 70.0, 100.0, 130.0];
    if spread_deg.is_nan() || spread_deg < 10.0 {
        return None;
    }
    Some(UPPER.iter().position(|&u| spread_deg < u).unwrap_or(6) as u8 + 1)
}

/// A floodlight's beam.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct FloodClass {
    /// Peak intensity, cd.
    pub max_cd: f64,
    /// Where it is, (H, V) degrees.
    pub peak_hv_deg: (f64, f64),
    /// Horizontal spread to 10 % of the peak, degrees.
    pub h_spread_deg: f64,
    /// Vertical spread.
    pub v_spread_deg: f64,
    /// NEMA type of the horizontal spread.
    pub nema_h: Option<u8>,
    /// NEMA type of the vertical spread.
    pub nema_v: Option<u8>,
}

impl FloodClass {
    /// `NEMA 6H x 5V`, with `-` for a spread below NEMA 1.
    pub fn label(&self) -> String {
        let t = |v: Option<u8>| v.map_or("-".to_string(), |n| n.to_string());
        format!("NEMA {}H x {}V", t(self.nema_h), t(self.nema_v))
    }
}

fn intensity_hv(m: &dyn IntensityModel, h: f64, v: f64) -> f64 {
    let (x, y, z) = ab_direction(PhotometricKind::B, h, v);
    let (c, g) = direction_to_c_gamma(x, y, z);
    m.intensity_cd(c, g)
}

/// How far from `from` along `dir` (+1 or -1) the intensity first falls below `level`,
/// degrees, within 90 of the aim; `along_h` walks H, else V.
fn edge(m: &dyn IntensityModel, peak: (f64, f64), along_h: bool, dir: f64, level: f64) -> f64 {
    let at = |t: f64| {
        if along_h {
            intensity_hv(m, peak.0 + dir * t, peak.1)
        } else {
            intensity_hv(m, peak.0, peak.1 + dir * t)
        }
    };
    let start = if along_h { peak.0 } else { peak.1 };
    let limit = 90.0 - dir * start;
    let step = 0.25;
    let mut t = 0.0;
    while t < limit {
        let t1 = (t + step).min(limit);
        if at(t1) < level {
            let (mut lo, mut hi) = (t, t1);
            for _ in 0..40 {
                let mid = 0.5 * (lo + hi);
                if at(mid) < level {
                    hi = mid;
                } else {
                    lo = mid;
                }
            }
            return 0.5 * (lo + hi);
        }
        t = t1;
    }
    limit
}

/// The beam of `m` read as a floodlight, `None` without any intensity in front.
pub fn classify_flood(m: &dyn IntensityModel) -> Option<FloodClass> {
    let mut best = (0.0, (0.0, 0.0));
    for vi in -180..=180 {
        for hi in -180..=180 {
            let (h, v) = (hi as f64 * 0.5, vi as f64 * 0.5);
            let i = intensity_hv(m, h, v);
            if i > best.0 {
                best = (i, (h, v));
            }
        }
    }
    let (max_cd, peak) = best;
    if max_cd.is_nan() || max_cd <= 0.0 {
        return None;
    }
    let level = 0.1 * max_cd;
    let spread = |along_h| edge(m, peak, along_h, 1.0, level) + edge(m, peak, along_h, -1.0, level);
    let (h_spread_deg, v_spread_deg) = (spread(true), spread(false));
    Some(FloodClass {
        max_cd,
        peak_hv_deg: peak,
        h_spread_deg,
        v_spread_deg,
        nema_h: nema_type(h_spread_deg),
        nema_v: nema_type(v_spread_deg),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nema_types_follow_the_spread_table() {
        assert_eq!(nema_type(9.9), None);
        assert_eq!(nema_type(10.0), Some(1));
        assert_eq!(nema_type(17.9), Some(1));
        assert_eq!(nema_type(18.0), Some(2));
        assert_eq!(nema_type(45.9), Some(3));
        assert_eq!(nema_type(99.0), Some(5));
        assert_eq!(nema_type(130.0), Some(7));
    }
}
