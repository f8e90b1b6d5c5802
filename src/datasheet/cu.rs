//! Coefficients of utilisation by the IES zonal cavity method, and the EULUMDAT direct
//! ratios.
//!
//! CU is the fraction of the lamp lumens (luminaire lumens for absolute photometry) that
//! reaches the work plane, directly and after interreflection, in a room of cavity ratio
//! RCR = 5 h_rc (L + W) / (L W) with effective ceiling cavity reflectance rho_cc, walls
//! rho_w and floor cavity rho_fc (0.20 for the standard table). The formulas are the IES
//! Lighting Handbook's (zonal-cavity method), written out:
//!
//! - direct ratio D_G = sum_{N=1..9} K_N Phi_N / Phi_down over the 10 degree zones below
//!   the horizontal, with zonal multipliers K_N = exp(-A_N RCR^B_N);
//! - form factor ceiling cavity -> floor cavity
//!   f = 0.026 + 0.503 e^(-0.270 RCR) + 0.470 e^(-0.119 RCR);
//! - C1 = (1 - rho_w)(1 - f^2) RCR / (2.5 rho_w (1 - f^2) + RCR f (1 - rho_w)),
//!   C2 = (1 - rho_cc)(1 + f) / (1 + rho_cc f), C3 the same with rho_fc, C0 = C1 + C2 + C3;
//! - CU = 2.5 rho_w C1 C3 (1 - D_G) phi_d / (RCR (1 - rho_w)(1 - rho_fc) C0)
//!   + rho_cc C2 C3 phi_u / ((1 - rho_cc)(1 - rho_fc) C0)
//!   + [1 - rho_fc C3 (C1 + C2) / ((1 - rho_fc) C0)] D_G phi_d / (1 - rho_fc);
//! - at RCR 0 its limit, CU = (phi_d + rho_cc phi_u) / (1 - rho_cc rho_fc).
//!
//! The zone fluxes are exact integrals of the interpolated distribution ([`super::zonal`]).
//!
//! EULUMDAT direct ratios (line 27, room indices k = 0.60 .. 5.00) are the same D_G at the
//! cavity ratio of the same room: k = L W / (h (L + W)) and RCR = 5 h (L + W) / (L W) give
//! RCR = 5 / k, so DR(k) = D_G(5 / k). This is an estimate, not the CIE 52 method (whose
//! tables were not at hand): against the direct ratios that real corpus LDT headers carry
//! it is within 0.01-0.05 for most files (qlumedit road and fluorescent luminaires,
//! eulumdat-luminance sample_07, eulumdat-rs two lamp sets) but up to 0.11 low for a
//! narrow downlight (luxpy Isym1). So `cu` prints it, labelled, and LDT output keeps
//! writing zeros.

use super::zonal::zonal_summary;
use crate::photometry::Distribution;

/// Zonal multiplier constants A_N, B_N for the zones 0-10 .. 80-90 degrees.
const A: [f64; 9] = [0.0, 0.041, 0.070, 0.100, 0.136, 0.190, 0.315, 0.640, 2.100];
const B: [f64; 9] = [0.0, 0.98, 1.05, 1.12, 1.16, 1.25, 1.25, 1.25, 0.80];

/// The (ceiling cavity, wall) reflectance columns of the standard CU table.
pub const COLUMNS: [(f64, f64); 18] = [
    (0.8, 0.7),
    (0.8, 0.5),
    (0.8, 0.3),
    (0.8, 0.1),
    (0.7, 0.7),
    (0.7, 0.5),
    (0.7, 0.3),
    (0.7, 0.1),
    (0.5, 0.5),
    (0.5, 0.3),
    (0.5, 0.1),
    (0.3, 0.5),
    (0.3, 0.3),
    (0.3, 0.1),
    (0.1, 0.5),
    (0.1, 0.3),
    (0.1, 0.1),
    (0.0, 0.0),
];

/// Effective floor cavity reflectance of the standard table.
pub const FLOOR_CAVITY: f64 = 0.2;

/// The room indices of the EULUMDAT direct ratios.
pub const ROOM_INDICES: [f64; 10] = [0.6, 0.8, 1.0, 1.25, 1.5, 2.0, 2.5, 3.0, 4.0, 5.0];

/// How a luminaire's flux leaves it, as fractions of the lamp lumens.
#[derive(Debug, Clone, PartialEq)]
pub struct FluxFractions {
    /// Downward, phi_d.
    pub down: f64,
    /// Upward, phi_u.
    pub up: f64,
    /// The nine downward 10 degree zones as fractions of the downward flux.
    pub zone_share: [f64; 9],
}

impl FluxFractions {
    /// From a distribution: lamp lumens, or luminaire lumens for absolute photometry.
    pub fn of(d: &Distribution) -> FluxFractions {
        let z = zonal_summary(d);
        let total: f64 = z.zones.iter().map(|q| q.lm).sum();
        let base = d
            .luminaire()
            .lamp_flux_lm
            .filter(|l| *l > 0.0)
            .unwrap_or(total);
        let down_lm: f64 = z.zones[..9].iter().map(|q| q.lm).sum();
        let up_lm: f64 = z.zones[9..].iter().map(|q| q.lm).sum();
        let mut zone_share = [0.0; 9];
        if down_lm > 0.0 {
            for (s, q) in zone_share.iter_mut().zip(&z.zones) {
                *s = q.lm / down_lm;
            }
        }
        let frac = |x: f64| if base > 0.0 { x / base } else { 0.0 };
        FluxFractions {
            down: frac(down_lm),
            up: frac(up_lm),
            zone_share,
        }
    }

    /// The direct ratio D_G at a room cavity ratio.
    pub fn direct_ratio(&self, rcr: f64) -> f64 {
        (0..9)
            .map(|n| (-A[n] * rcr.powf(B[n])).exp() * self.zone_share[n])
            .sum()
    }
}

/// CU at one room cavity ratio and reflectance combination.
pub fn cu(f: &FluxFractions, rcr: f64, rho_cc: f64, rho_w: f64, rho_fc: f64) -> f64 {
    if rcr <= 0.0 {
        return (f.down + rho_cc * f.up) / (1.0 - rho_cc * rho_fc);
    }
    let dg = f.direct_ratio(rcr);
    let ff = 0.026 + 0.503 * (-0.270 * rcr).exp() + 0.470 * (-0.119 * rcr).exp();
    let c1 = (1.0 - rho_w) * (1.0 - ff * ff) * rcr
        / (2.5 * rho_w * (1.0 - ff * ff) + rcr * ff * (1.0 - rho_w));
    let c2 = (1.0 - rho_cc) * (1.0 + ff) / (1.0 + rho_cc * ff);
    let c3 = (1.0 - rho_fc) * (1.0 + ff) / (1.0 + rho_fc * ff);
    let c0 = c1 + c2 + c3;
    let walls =
        2.5 * rho_w * c1 * c3 * (1.0 - dg) * f.down / (rcr * (1.0 - rho_w) * (1.0 - rho_fc) * c0);
    let ceiling = rho_cc * c2 * c3 * f.up / ((1.0 - rho_cc) * (1.0 - rho_fc) * c0);
    let direct =
        (1.0 - rho_fc * c3 * (c1 + c2) / ((1.0 - rho_fc) * c0)) * dg * f.down / (1.0 - rho_fc);
    walls + ceiling + direct
}

/// The standard CU table: 11 rows (RCR 0..10) x the 18 [`COLUMNS`], as fractions.
#[derive(Debug, Clone, PartialEq)]
pub struct CuTable {
    /// Room cavity ratios of the rows.
    pub rcr: Vec<f64>,
    /// CU per row and column.
    pub cu: Vec<[f64; 18]>,
    /// EULUMDAT direct ratios for [`ROOM_INDICES`]; `None` without downward light.
    pub direct_ratios: Option<[f64; 10]>,
}

/// Compute the standard CU table (floor cavity 0.20) and the direct ratios.
pub fn cu_table(d: &Distribution) -> CuTable {
    let f = FluxFractions::of(d);
    let rcr: Vec<f64> = (0..=10).map(f64::from).collect();
    let cu = rcr
        .iter()
        .map(|&r| COLUMNS.map(|(cc, w)| cu(&f, r, cc, w, FLOOR_CAVITY)))
        .collect();
    CuTable {
        rcr,
        cu,
        direct_ratios: direct_ratios_of(&f),
    }
}

/// The EULUMDAT direct ratios, DR(k) = D_G(RCR = 5 / k).
pub fn direct_ratios(d: &Distribution) -> Option<[f64; 10]> {
    direct_ratios_of(&FluxFractions::of(d))
}

fn direct_ratios_of(f: &FluxFractions) -> Option<[f64; 10]> {
    (f.down > 0.0).then(|| ROOM_INDICES.map(|k| f.direct_ratio(5.0 / k)))
}
