//! The IES TM-15-11 luminaire classification: lumens in the ten secondary solid angles,
//! and the Backlight-Uplight-Glare rating of Addendum A.
//!
//! Zone lumens are the exact flux of the distribution's bilinear interpolant through each
//! zone ([`crate::photometry::flux::zone_flux_lm`]): a zone boundary falling between two
//! samples splits the cell between them, so no sample bin is put wholly into one zone.
//! Intensities are those the file gives for its rated lamps (relative photometry is read
//! as cd of the rated lamp lumens, LDT cd/klm times the lamp flux), so the lumens are
//! luminaire lumens of the tested luminaire, untilted, as TM-15 asks.
//!
//! Orientation (LM-63 roadway convention): gamma from nadir; the front ("street side")
//! half is the half-circle of C centred on the street-side plane, C90 unless told
//! otherwise, so front = C in (0, 180) and back = C in (180, 360) by default.
//!
//! # Thresholds, and where they come from
//!
//! Maximum zone lumens for ratings 0 to 4; above the last the rating is 5. A zone at
//! exactly a limit takes that rating (`<=`, with a relative slack of 1e-9 so that rounding
//! in the integral cannot push an exact limit over).
//! - Backlight, TM-15-11 Addendum A Table A-1: BH 110/500/1000/2500/5000,
//!   BM 220/1000/2500/5000/8500, BL 110/500/1000/2500/5000.
//! - Uplight, Table A-2: UH and UL 0/10/50/500/1000.
//! - Glare, Table A-3 (asymmetric types I-IV): FVH and BVH 10/100/225/500/750,
//!   FH 660/1800/5000/7500/12000, BH 110/500/1000/2500/5000. For quadrilateral-symmetric
//!   luminaires (types V and VS) the same table with BH held to the FH limits.
//!
//! The glare values are those reproduced, citing TM-15-11 Tables, by California
//! Title 24 (2016) Table 130.2-B and by a Python BUG module; the G3/G4 FVH/BVH pair, 500/750
//! against 350/500, is unverified against the IES text (no primary copy was at hand); candela uses 500/750, the value those secondary sources agree on. The isotropic
//! source tells the two apart (FVH 545.5 lm: G4 here, G5 under 350/500).
//!
//! U0 means no uplight. The integral of a distribution whose upper-hemisphere samples are
//! all zero is exactly zero; a residue below [`UPLIGHT_ZERO_LM`] (values like
//! `1000 cos 90 deg` = 6e-14 cd in generated files) is treated as zero. Nothing else is
//! forgiven: 0.01 lm of real uplight is U1.

use serde::Serialize;

use crate::photometry::Distribution;
use crate::photometry::flux::zone_flux_lm;

/// Uplight below this many lumens counts as none (rounding residue, see the module doc).
pub const UPLIGHT_ZERO_LM: f64 = 1e-6;

/// Where the thresholds come from, as `bug --json` and the README state it.
pub const THRESHOLDS_SOURCE: &str = "IES TM-15-11 Addendum A Tables A-1 (backlight), \
A-2 (uplight), A-3 (glare), as reproduced in California Title 24 (2016) Table 130.2-B; \
FVH/BVH glare limits 10/100/225/500/750 lm; types V and VS hold BH to the FH glare limits";

/// Lumens in the ten TM-15 secondary solid angles.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[allow(non_snake_case)]
pub struct ZoneLumens {
    /// Back light, low: gamma 0-30, back half.
    pub BL: f64,
    /// Back light, mid: 30-60.
    pub BM: f64,
    /// Back light, high: 60-80.
    pub BH: f64,
    /// Back light, very high: 80-90.
    pub BVH: f64,
    /// Forward light, low: gamma 0-30, front half.
    pub FL: f64,
    /// Forward light, mid: 30-60.
    pub FM: f64,
    /// Forward light, high: 60-80.
    pub FH: f64,
    /// Forward light, very high: 80-90.
    pub FVH: f64,
    /// Uplight, low: gamma 90-100, full circle.
    pub UL: f64,
    /// Uplight, high: 100-180.
    pub UH: f64,
}

/// The gamma bands of the forward and back zones (L, M, H, VH), degrees.
const BANDS_DEG: [(f64, f64); 4] = [(0.0, 30.0), (30.0, 60.0), (60.0, 80.0), (80.0, 90.0)];

impl ZoneLumens {
    /// The zone lumens of `d`, with the street side (front) centred on the C-plane
    /// `street_side_c_deg` (90 in the LM-63 roadway convention).
    pub fn of(d: &Distribution, street_side_c_deg: f64) -> Self {
        let front = (street_side_c_deg - 90.0, street_side_c_deg + 90.0);
        let back = (street_side_c_deg + 90.0, street_side_c_deg + 270.0);
        let zone = |c: (f64, f64), b: (f64, f64)| zone_flux_lm(d, c.0, c.1, b.0, b.1);
        let [l, m, h, vh] = BANDS_DEG;
        ZoneLumens {
            BL: zone(back, l),
            BM: zone(back, m),
            BH: zone(back, h),
            BVH: zone(back, vh),
            FL: zone(front, l),
            FM: zone(front, m),
            FH: zone(front, h),
            FVH: zone(front, vh),
            UL: zone_flux_lm(d, 0.0, 360.0, 90.0, 100.0),
            UH: zone_flux_lm(d, 0.0, 360.0, 100.0, 180.0),
        }
    }

    /// (name, lumens) in the order TM-15 lists them.
    pub fn named(&self) -> [(&'static str, f64); 10] {
        [
            ("BL", self.BL),
            ("BM", self.BM),
            ("BH", self.BH),
            ("BVH", self.BVH),
            ("FL", self.FL),
            ("FM", self.FM),
            ("FH", self.FH),
            ("FVH", self.FVH),
            ("UL", self.UL),
            ("UH", self.UH),
        ]
    }

    /// The sum of all ten zones: the luminaire flux.
    pub fn total_lm(&self) -> f64 {
        self.named().iter().map(|(_, v)| v).sum()
    }
}

/// Maximum lumens for ratings 0..4 of one zone.
type Limits = [f64; 5];

const BACK_BL: Limits = [110.0, 500.0, 1000.0, 2500.0, 5000.0];
const BACK_BM: Limits = [220.0, 1000.0, 2500.0, 5000.0, 8500.0];
const BACK_BH: Limits = [110.0, 500.0, 1000.0, 2500.0, 5000.0];
const UP: Limits = [0.0, 10.0, 50.0, 500.0, 1000.0];
const GLARE_VH: Limits = [10.0, 100.0, 225.0, 500.0, 750.0];
const GLARE_FH: Limits = [660.0, 1800.0, 5000.0, 7500.0, 12000.0];
const GLARE_BH: Limits = [110.0, 500.0, 1000.0, 2500.0, 5000.0];

/// The rating 0..5 of `lm` against `limits` (the first limit it does not exceed).
fn rate(lm: f64, limits: &Limits) -> u8 {
    limits
        .iter()
        .position(|&max| lm <= max * (1.0 + 1e-9))
        .unwrap_or(5) as u8
}

/// A B-U-G rating.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub struct BugRating {
    /// Backlight, 0..5.
    pub b: u8,
    /// Uplight, 0..5.
    pub u: u8,
    /// Glare, 0..5.
    pub g: u8,
}

impl std::fmt::Display for BugRating {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "B{}-U{}-G{}", self.b, self.u, self.g)
    }
}

impl BugRating {
    /// The rating of `z`: the worst zone in each group. `quadrilateral` selects the glare
    /// table of types V and VS (BH held to the FH limits).
    pub fn of(z: &ZoneLumens, quadrilateral: bool) -> Self {
        let b = rate(z.BL, &BACK_BL)
            .max(rate(z.BM, &BACK_BM))
            .max(rate(z.BH, &BACK_BH));
        let up = |lm: f64| if lm < UPLIGHT_ZERO_LM { 0.0 } else { lm };
        let u = rate(up(z.UL), &UP).max(rate(up(z.UH), &UP));
        let bh_limits = if quadrilateral { &GLARE_FH } else { &GLARE_BH };
        let g = rate(z.FVH, &GLARE_VH)
            .max(rate(z.BVH, &GLARE_VH))
            .max(rate(z.FH, &GLARE_FH))
            .max(rate(z.BH, bh_limits));
        BugRating { b, u, g }
    }
}

/// Whether a distribution is quadrilateral-symmetric in the TM-15 sense (types V and VS):
/// in every forward/back gamma band the four quadrants about the street-side axis carry
/// the same lumens to within 5 % of the band's mean. A roadway luminaire, symmetric left
/// to right but not front to back, is not.
pub fn is_quadrilateral(d: &Distribution, street_side_c_deg: f64) -> bool {
    let s = street_side_c_deg;
    BANDS_DEG.iter().all(|&(lo, hi)| {
        let q: Vec<f64> = (0..4)
            .map(|k| {
                let a = s - 90.0 + 90.0 * k as f64;
                zone_flux_lm(d, a, a + 90.0, lo, hi)
            })
            .collect();
        let mean = q.iter().sum::<f64>() / 4.0;
        mean <= 0.0 || q.iter().all(|v| (v - mean).abs() <= 0.05 * mean)
    })
}

/// The street side a file most likely means: C90 (LM-63 roadway convention) unless the
/// half centred on C270 carries more than 1 % more of the downward flux, as files that
/// put the street toward C270 do (an asymmetric roadway optic throws most of its light
/// to the street). Symmetric files keep C90.
pub fn street_side_auto(d: &Distribution) -> f64 {
    let front = zone_flux_lm(d, 0.0, 180.0, 0.0, 90.0);
    let back = zone_flux_lm(d, 180.0, 360.0, 0.0, 90.0);
    if back > 1.01 * front { 270.0 } else { 90.0 }
}

/// A whole TM-15 report: the zones, the rating, and which glare table was used.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct BugReport {
    /// Zone lumens.
    pub zones: ZoneLumens,
    /// The rating.
    pub rating: BugRating,
    /// Whether the type V/VS glare table was used.
    pub quadrilateral: bool,
}

/// Zone lumens and the rating of `d` with the street side at `street_side_c_deg`, the
/// glare table chosen by [`is_quadrilateral`].
pub fn bug_report(d: &Distribution, street_side_c_deg: f64) -> BugReport {
    let zones = ZoneLumens::of(d, street_side_c_deg);
    let quadrilateral = is_quadrilateral(d, street_side_c_deg);
    BugReport {
        zones,
        rating: BugRating::of(&zones, quadrilateral),
        quadrilateral,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ratings_take_the_first_limit_not_exceeded() {
        assert_eq!(rate(10.0, &GLARE_VH), 0);
        assert_eq!(rate(10.01, &GLARE_VH), 1);
        assert_eq!(rate(750.0, &GLARE_VH), 4);
        assert_eq!(rate(750.1, &GLARE_VH), 5);
        assert_eq!(rate(0.0, &UP), 0);
        assert_eq!(rate(0.01, &UP), 1);
    }
}
