//! EULUMDAT (.ldt): the record as the file holds it.
//!
//! One value per line, positional. Lines 1-26 are fixed; each lamp set adds six lines;
//! then 10 direct ratios, Mc C-angles, Ng gamma angles, and the intensities (cd/klm) of the
//! C-planes that the symmetry indicator says are stored.

pub(crate) mod number;
mod parse;
mod write;

pub use parse::parse;
pub(crate) use write::Num as write_num;
pub use write::write;

use serde::{Deserialize, Serialize};

/// One standard lamp set (lines 26a-26f).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LampSet {
    /// Number of lamps; negative means absolute photometry.
    pub count: i32,
    /// Type of lamps (free text).
    pub lamp_type: String,
    /// Total luminous flux of the set in lm.
    pub flux_lm: f64,
    /// Colour appearance / CCT (free text).
    pub color: String,
    /// Colour rendering group / CRI (free text).
    pub cri: String,
    /// Wattage including ballast in W.
    pub watts: f64,
}

/// An EULUMDAT file, field by field, values as written.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LdtFile {
    /// Line 1: company identification / databank / version.
    pub company: String,
    /// Line 2: Ityp, type indicator (1 point, 2 linear, 3 point with other symmetry; 0 seen).
    pub ityp: i32,
    /// Line 3: Isym, symmetry indicator 0-4.
    pub isym: i32,
    /// Line 4: Mc, number of C-planes between 0 and 360 degrees.
    pub mc: usize,
    /// Line 5: Dc, distance between C-planes in degrees (0 = not equidistant).
    pub dc_deg: f64,
    /// Line 6: Ng, number of intensities per C-plane.
    pub ng: usize,
    /// Line 7: Dg, distance between gamma angles in degrees (0 = not equidistant).
    pub dg_deg: f64,
    /// Line 8: measurement report number.
    pub report_number: String,
    /// Line 9: luminaire name.
    pub luminaire_name: String,
    /// Line 10: luminaire number.
    pub luminaire_number: String,
    /// Line 11: file name.
    pub file_name: String,
    /// Line 12: date / user.
    pub date_user: String,
    /// Line 13: length or diameter of the luminaire, mm.
    pub length_mm: f64,
    /// Line 14: width of the luminaire, mm (0 for circular).
    pub width_mm: f64,
    /// Line 15: height of the luminaire, mm.
    pub height_mm: f64,
    /// Line 16: length or diameter of the luminous area, mm.
    pub luminous_length_mm: f64,
    /// Line 17: width of the luminous area, mm (0 for circular).
    pub luminous_width_mm: f64,
    /// Lines 18-21: height of the luminous area in the C0, C90, C180, C270 planes, mm.
    pub luminous_height_mm: [f64; 4],
    /// Line 22: downward flux fraction, %.
    pub dff_percent: f64,
    /// Line 23: light output ratio of the luminaire, %.
    pub lor_percent: f64,
    /// Line 24: conversion factor for luminous intensities.
    pub cfli: f64,
    /// Line 25: tilt of the luminaire during measurement, degrees.
    pub tilt_deg: f64,
    /// Lines 26-26f: lamp sets (line 26 is their count).
    pub lamp_sets: Vec<LampSet>,
    /// Direct ratios for room indices 0.60, 0.80, 1.00, 1.25, 1.50, 2.00, 2.50, 3.00, 4.00, 5.00.
    pub direct_ratios: [f64; 10],
    /// All Mc C-angles, degrees, whatever Isym is.
    pub c_angles_deg: Vec<f64>,
    /// All Ng gamma angles, degrees.
    pub gamma_angles_deg: Vec<f64>,
    /// Intensities in cd/klm as written, one row per stored C-plane (in file order; for
    /// Isym 3 that starts at C270), each with Ng values.
    pub intensities: Vec<Vec<f64>>,
}

impl LdtFile {
    /// How many C-planes the file stores for its Isym: Mc, 1, Mc/2+1, Mc/2+1, Mc/4+1.
    pub fn stored_planes(isym: i32, mc: usize) -> usize {
        match isym {
            1 => 1,
            2 | 3 => mc / 2 + 1,
            4 => mc / 4 + 1,
            _ => mc,
        }
    }

    /// The C-angle of each stored plane, in file order, taken from the angle list: the
    /// first `stored_planes` angles for Isym 0, 2 and 4 (C0 upwards), the first angle for
    /// Isym 1, and for Isym 3 the angles from C270 upwards, wrapping through C0 to C90
    /// (EULUMDAT stores Isym 3 starting at C270). `None` for Isym 3 when the list has no
    /// 270, or when the list is shorter than the stored planes.
    pub fn stored_c_angles_deg(&self) -> Option<Vec<f64>> {
        let n = Self::stored_planes(self.isym, self.mc);
        let list = &self.c_angles_deg;
        if list.len() < n || list.is_empty() {
            return None;
        }
        if self.isym == 3 {
            let start = list.iter().position(|&c| c == 270.0)?;
            return Some((0..n).map(|k| list[(start + k) % list.len()]).collect());
        }
        Some(list[..n].to_vec())
    }
}
