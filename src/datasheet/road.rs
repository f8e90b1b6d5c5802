//! Roadway classification (IES RP-8 / IES Lighting Handbook): the lateral type from the
//! half-maximum isocandela trace against the longitudinal roadway lines, the longitudinal
//! class from where the maximum candela falls against the transverse roadway lines, and
//! the old cutoff class.
//!
//! Geometry, in mounting heights (MH) on the ground: the luminaire's street side is the
//! C-plane `street_side_c_deg` (C90 in the LM-63 roadway convention), the road runs along
//! the plane 90 degrees before it (C0). The direction (C, gamma) meets the ground at
//! x = tan g cos(C - C0) along the road and y = tan g sin(C - C0) toward the street; the
//! longitudinal roadway lines (LRL) are y = const, the transverse ones (TRL) x = const.
//!
//! - Longitudinal: |x| of the maximum candela (the largest node of the interpolant in the
//!   lower hemisphere, so exact for the data): very short below 1.0, short 1.0-2.25,
//!   medium 2.25-3.75, long 3.75-6.0, very long beyond (lower bounds inclusive).
//! - Lateral: the farthest street-side reach of the half-maximum trace between the TRLs
//!   of that longitudinal range (both directions along the road): type I up to 1.0 MH,
//!   II below 1.75, III up to 2.75, IV beyond. Type V when the distribution is circular
//!   (every C within 10 % of I_max of the C-average at every gamma below 90), VS when it
//!   is not but is square (I(C) and I(C + 90) within 10 % of I_max everywhere). These are the
//!   boundaries as remembered from IES RP-8 (no copy was at hand); the ones used are
//!   stated here and by `info --json`.
//! - Cutoff, in cd per 1000 lamp lumens (luminaire lumens for absolute photometry), at
//!   or above 90 degrees / at or above 80 degrees: full cutoff 0 / 100, cutoff 25 / 100,
//!   semi-cutoff 50 / 200, else non-cutoff. Acuity's product selection guide (pages
//!   corpus) states the same limits as percentages of lamp lumens (2.5 %, 5 %, 10 %, 20 %).

use serde::Serialize;

use crate::photometry::Distribution;
use crate::photometry::flux::luminous_flux_lm;

/// IES lateral distribution type.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub enum Lateral {
    /// Half-max trace within 1 MH of the luminaire's line.
    I,
    /// Below 1.75 MH street side.
    II,
    /// 1.75 to 2.75 MH.
    III,
    /// Beyond 2.75 MH.
    IV,
    /// Circular.
    V,
    /// Square.
    VS,
}

/// IES longitudinal (vertical) class.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Longitudinal {
    /// Max candela nearer than 1 MH.
    VeryShort,
    /// 1.0 to 2.25 MH.
    Short,
    /// 2.25 to 3.75 MH.
    Medium,
    /// 3.75 to 6.0 MH.
    Long,
    /// Beyond 6 MH.
    VeryLong,
}

/// The cutoff class (superseded by TM-15 BUG, still printed on datasheets).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Cutoff {
    /// Nothing at or above 90, at most 100 cd/klm at or above 80.
    FullCutoff,
    /// At most 25 / 100.
    Cutoff,
    /// At most 50 / 200.
    SemiCutoff,
    /// Anything else.
    NonCutoff,
}

/// A roadway classification and the figures it was read from.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct RoadClass {
    /// Lateral type.
    pub lateral: Lateral,
    /// Longitudinal class.
    pub longitudinal: Longitudinal,
    /// Cutoff class.
    pub cutoff: Cutoff,
    /// Maximum candela below the horizontal, cd.
    pub max_cd: f64,
    /// Where it meets the ground, MH (along the road, toward the street).
    pub max_at_mh: (f64, f64),
    /// Farthest street-side reach of the half-max trace within the longitudinal range, MH.
    pub half_max_reach_mh: f64,
}

impl RoadClass {
    /// `Type III, medium, cutoff`.
    pub fn label(&self) -> String {
        let long = match self.longitudinal {
            Longitudinal::VeryShort => "very short",
            Longitudinal::Short => "short",
            Longitudinal::Medium => "medium",
            Longitudinal::Long => "long",
            Longitudinal::VeryLong => "very long",
        };
        let cut = match self.cutoff {
            Cutoff::FullCutoff => "full cutoff",
            Cutoff::Cutoff => "cutoff",
            Cutoff::SemiCutoff => "semi-cutoff",
            Cutoff::NonCutoff => "non-cutoff",
        };
        format!("Type {:?}, {long}, {cut}", self.lateral)
    }
}

/// The direction (C, gamma) in degrees toward ground point (x, y) in MH.
fn toward(c0: f64, x: f64, y: f64) -> (f64, f64) {
    let g = x.hypot(y).atan().to_degrees();
    (c0 + y.atan2(x).to_degrees(), g)
}

/// The largest node below the horizontal: (cd, C, gamma).
fn max_node(d: &Distribution) -> (f64, f64, f64) {
    let mut best = (0.0, 0.0, 0.0);
    for (c, plane) in d.expanded_planes() {
        for (j, &g) in d.gamma_deg().iter().enumerate() {
            if g < 90.0 && plane[j] > best.0 {
                best = (plane[j], c, g);
            }
        }
    }
    best
}

fn longitudinal_of(x: f64) -> (Longitudinal, (f64, f64)) {
    match x {
        x if x < 1.0 => (Longitudinal::VeryShort, (0.0, 1.0)),
        x if x < 2.25 => (Longitudinal::Short, (1.0, 2.25)),
        x if x < 3.75 => (Longitudinal::Medium, (2.25, 3.75)),
        x if x < 6.0 => (Longitudinal::Long, (3.75, 6.0)),
        _ => (Longitudinal::VeryLong, (6.0, 8.0)),
    }
}

/// The farthest y in [0, 10] MH at which the intensity toward (x, y) is at least
/// `half`, refined by bisection; 0 when none is.
fn reach_at(d: &Distribution, c0: f64, x: f64, half: f64) -> f64 {
    use crate::photometry::IntensityModel;
    let inside = |y: f64| {
        let (c, g) = toward(c0, x, y);
        d.intensity_cd(c, g) >= half
    };
    let step = 0.05;
    let n = (10.0 / step) as usize;
    for k in (0..n).rev() {
        let y = k as f64 * step;
        if inside(y) {
            let (mut lo, mut hi) = (y, y + step);
            for _ in 0..30 {
                let mid = 0.5 * (lo + hi);
                if inside(mid) {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            return lo;
        }
    }
    0.0
}

/// The largest |I(C) - I(C + shift)| (or, with `shift` 0, |I(C) - mean over C|) below
/// the horizontal, on a 5 x 2.5 degree sweep.
fn asymmetry_cd(d: &Distribution, shift: f64) -> f64 {
    use crate::photometry::IntensityModel;
    let mut worst = 0.0f64;
    for gi in 0..36 {
        let g = gi as f64 * 2.5;
        let row: Vec<f64> = (0..72).map(|k| d.intensity_cd(k as f64 * 5.0, g)).collect();
        let mean = row.iter().sum::<f64>() / row.len() as f64;
        for (k, &v) in row.iter().enumerate() {
            let other = if shift == 0.0 {
                mean
            } else {
                d.intensity_cd(k as f64 * 5.0 + shift, g)
            };
            worst = worst.max((v - other).abs());
        }
    }
    worst
}

/// The cutoff class from the maxima at or above 90 and at or above 80 degrees.
fn cutoff_of(d: &Distribution) -> Cutoff {
    use crate::photometry::IntensityModel;
    let klm = d
        .luminaire()
        .lamp_flux_lm
        .filter(|f| f.is_finite() && *f > 0.0)
        .unwrap_or_else(|| luminous_flux_lm(d))
        / 1000.0;
    if klm.is_nan() || klm <= 0.0 {
        return Cutoff::FullCutoff;
    }
    // The interpolant is linear between nodes in gamma and in C, so its maximum over
    // gamma >= g0 is at a node above g0 or on the circle g0 itself, on a plane.
    let planes = d.expanded_planes();
    let max_from = |g0: f64| {
        let mut m = 0.0f64;
        for (c, row) in &planes {
            m = m.max(d.intensity_cd(*c, g0));
            for (j, &g) in d.gamma_deg().iter().enumerate() {
                if g >= g0 {
                    m = m.max(row[j]);
                }
            }
        }
        m / klm
    };
    let (up, high) = (max_from(90.0), max_from(80.0));
    if up <= 1e-6 && high <= 100.0 {
        Cutoff::FullCutoff
    } else if up <= 25.0 && high <= 100.0 {
        Cutoff::Cutoff
    } else if up <= 50.0 && high <= 200.0 {
        Cutoff::SemiCutoff
    } else {
        Cutoff::NonCutoff
    }
}

/// The roadway classification of `d` with the street side at `street_side_c_deg`.
pub fn classify_road(d: &Distribution, street_side_c_deg: f64) -> RoadClass {
    let c0 = street_side_c_deg - 90.0;
    let (max_cd, c, g) = max_node(d);
    let t = g.to_radians().tan();
    let phi = (c - c0).to_radians();
    let max_at_mh = (t * phi.cos(), t * phi.sin());
    let (longitudinal, (lo, hi)) = longitudinal_of(max_at_mh.0.abs());
    let half = 0.5 * max_cd;
    let mut reach = 0.0f64;
    let n = ((hi - lo) / 0.05).round() as usize;
    for k in 0..=n {
        let x = lo + (hi - lo) * k as f64 / n as f64;
        reach = reach.max(reach_at(d, c0, x, half).max(reach_at(d, c0, -x, half)));
    }
    let tol = 0.1 * max_cd;
    let lateral = if max_cd > 0.0 && asymmetry_cd(d, 0.0) <= tol {
        Lateral::V
    } else if max_cd > 0.0 && asymmetry_cd(d, 90.0) <= tol {
        Lateral::VS
    } else if reach <= 1.0 {
        Lateral::I
    } else if reach < 1.75 {
        Lateral::II
    } else if reach <= 2.75 {
        Lateral::III
    } else {
        Lateral::IV
    };
    RoadClass {
        lateral,
        longitudinal,
        cutoff: cutoff_of(d),
        max_cd,
        max_at_mh,
        half_max_reach_mh: reach,
    }
}
