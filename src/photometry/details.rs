//! What a source file said beyond the intensities, kept so that a writer can put it back.
//!
//! A [`super::Distribution`] holds type C intensities in cd. The fields here are the
//! rest: the photometric type the file was measured in (types A and B are resampled to C
//! on read), the TILT data a scene applies later, and the format-specific header values
//! (IES multipliers and ballast factors, LDT lamp sets, direct ratios, luminous heights)
//! that have no meaning for the intensities but that a round trip should not lose.

use serde::{Deserialize, Serialize};

/// One LDT lamp set (lines 26a-26f): the reader's type itself, so reading and writing an
/// LDT carry the sets over without a field-by-field copy.
pub use candela_formats::ldt::LampSet;

/// The photometric system of the source file.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum PhotometricKind {
    /// Type C (vertical polar axis): stored as is.
    #[default]
    C,
    /// Type B (horizontal polar axis, floodlights): resampled onto a C grid on read.
    B,
    /// Type A (vertical polar axis through a horizontal aim, automotive): resampled to C.
    A,
}

impl PhotometricKind {
    /// "A", "B" or "C", as LM-63 names the types in user-facing text.
    pub fn letter(self) -> &'static str {
        match self {
            PhotometricKind::C => "C",
            PhotometricKind::B => "B",
            PhotometricKind::A => "A",
        }
    }
}

/// The table of a type A or B file, kept so that a writer can put it back unchanged.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct OriginalGrid {
    /// Horizontal (lateral) angles as written, degrees.
    pub horizontal_deg: Vec<f64>,
    /// Vertical angles as written, degrees.
    pub vertical_deg: Vec<f64>,
    /// The candela values as written (`values[ih][iv]`, file units), so that an A/B file
    /// written back as A/B keeps its numbers exactly instead of sampling the C grid they
    /// were resampled to (interpolating twice). Empty in dumps made before it was kept.
    #[serde(default)]
    pub values: Vec<Vec<f64>>,
    /// cd per file unit (multiplier x ballast factor, x ballast-lamp factor for 1986/1991).
    #[serde(default)]
    pub cd_per_value: f64,
}

/// TILT data (LM-63 `TILT=INCLUDE` or `TILT=<file>`): the factor by which every intensity is
/// multiplied when the lamp is tilted by an angle from its measured position. The
/// distribution itself is stored untilted; a scene applies the factor at the angle its
/// `rotation_deg` tilts the luminaire's nadir from straight down.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Tilt {
    /// Lamp-to-luminaire geometry: 1 vertical base-up/down, 2 horizontal and stays
    /// horizontal when the luminaire tilts, 3 horizontal and tilts with the luminaire.
    pub lamp_geometry: u32,
    /// Tilt angles, degrees.
    pub angles_deg: Vec<f64>,
    /// Multiplying factors, one per angle.
    pub factors: Vec<f64>,
    /// The TILT file this came from (`TILT=<file>`), `None` for TILT=INCLUDE.
    pub file: Option<String>,
}

impl Tilt {
    /// The factor at a luminaire tilt, linear between the table's angles and held at its
    /// ends (as Radiance's `tilt.cal` reads it). The angle is the luminaire's tilt from
    /// its measured position whatever the lamp geometry: LM-63 tabulates against it.
    pub fn factor_at(&self, tilt_deg: f64) -> f64 {
        let (angles, factors) = (&self.angles_deg, &self.factors);
        let n = angles.len().min(factors.len());
        if n == 0 {
            return 1.0;
        }
        if tilt_deg <= angles[0] {
            return factors[0];
        }
        for k in 1..n {
            if tilt_deg <= angles[k] {
                let t = (tilt_deg - angles[k - 1]) / (angles[k] - angles[k - 1]);
                return factors[k - 1] + t * (factors[k] - factors[k - 1]);
            }
        }
        factors[n - 1]
    }
}

/// IES header values that do not change the intensities once applied.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct IesDetails {
    /// The first line as written (`IESNA:LM-63-2002`, empty for 1986).
    pub version_tag: String,
    /// Label lines that were not keywords (1986 free text).
    pub label_lines: Vec<String>,
    /// Record A 3: candela multiplier.
    pub multiplier: f64,
    /// Record B 1: ballast factor.
    pub ballast_factor: f64,
    /// Record B 2 as written: ballast-lamp factor (1986/1991), future use (1995/2002),
    /// file generation type (2019).
    pub ballast_lamp_factor: f64,
    /// Record A 1: number of lamps as written.
    pub lamp_count: f64,
    /// Record A 2: lumens per lamp as written (-1 for absolute photometry).
    pub lumens_per_lamp: f64,
    /// Whether the file gave dimensions in feet.
    pub units_feet: bool,
    /// Record A 8-10 as written (signed, file units): width, length, height.
    pub raw_dimensions: [f64; 3],
}

/// EULUMDAT header values that do not change the intensities once applied.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LdtDetails {
    /// Line 1: company identification.
    pub company: String,
    /// Line 2: Ityp.
    pub ityp: i32,
    /// Line 4: Mc, as written.
    pub mc: usize,
    /// All Mc C-angles as written, degrees.
    pub c_angles_deg: Vec<f64>,
    /// Line 8: measurement report number.
    pub report_number: String,
    /// Line 10: luminaire number.
    pub luminaire_number: String,
    /// Line 11: file name.
    pub file_name: String,
    /// Line 12: date / user.
    pub date_user: String,
    /// Lines 13-15: luminaire length, width, height, mm.
    pub luminaire_mm: [f64; 3],
    /// Lines 16-17: luminous area length and width, mm.
    pub luminous_mm: [f64; 2],
    /// Lines 18-21: luminous area height in C0, C90, C180, C270, mm.
    pub luminous_height_mm: [f64; 4],
    /// Line 22: DFF as written, %.
    pub dff_percent: f64,
    /// Line 23: LORL as written, %.
    pub lor_percent: f64,
    /// Line 24: conversion factor for luminous intensities.
    pub cfli: f64,
    /// Line 25: tilt during measurement, degrees.
    pub tilt_deg: f64,
    /// The lamp sets; set 1 scales the intensities.
    pub lamp_sets: Vec<LampSet>,
    /// Direct ratios for room indices 0.60 ... 5.00.
    pub direct_ratios: [f64; 10],
}

/// Everything a source file said beyond the intensities and [`super::LuminaireInfo`].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
pub struct SourceDetails {
    /// The photometric type of the source (A and B are resampled to C on read).
    #[serde(default)]
    pub photometric_type: PhotometricKind,
    /// The A/B grid, for writing back in the original type.
    #[serde(default)]
    pub original_grid: Option<OriginalGrid>,
    /// TILT data, applied by a scene when it tilts the luminaire.
    #[serde(default)]
    pub tilt: Option<Tilt>,
    /// IES header values, when the source was IES.
    #[serde(default)]
    pub ies: Option<IesDetails>,
    /// EULUMDAT header values, when the source was LDT.
    #[serde(default)]
    pub ldt: Option<LdtDetails>,
}
