//! The `candela info --json` report: the derived figures of one file, rounded for people.
//!
//! Top-level keys (stable): `file`, `format`, `version`, `name`, `manufacturer`,
//! `catalog_number`, `photometric_type`, `symmetry`, `units` (`{intensity, flux,
//! flux_per_input_power}`: the keys say cd and lm, a radiometric file's figures are in
//! the units named here), `flux_lm`, `lamp_flux_lm` (null for
//! absolute photometry), `lor` (null for absolute), `dff`, `upward_fraction`,
//! `cie_flux_code` ([N1..N5], N5 null for absolute), `max_intensity_cd`,
//! `max_intensity_direction_deg` ({c, gamma}), `beam_angle_deg` and `field_angle_deg`
//! (each {c0_c180, c90_c270}, null unless the pair has one lobe of at most 180 degrees),
//! `beam_shape` and `field_shape` (each {c0_c180, c90_c270}: `single`, `batwing`,
//! `over_180`, `open`, `dark`), `angle_definition`,
//! `luminous_opening` (metres, length along C0), `lamp_count`, `input_watts`, `grid`,
//! `tilt`, `warnings`. Figures are rounded to 6 significant digits (the dump keeps full
//! precision).

use serde::Serialize;

use super::{Distribution, IntensityModel, Metrics, PhotometricKind, Symmetry};
use crate::util::json_f64;

/// What the beam and field angles mean, printed with them.
pub const ANGLE_DEFINITION: &str = "IES: full angle between the directions where the \
    intensity falls to 50 % (beam) / 10 % (field) of the maximum of that plane pair";

/// (C, gamma) of a direction, degrees.
#[derive(Debug, Clone, Serialize)]
pub struct Direction {
    /// C, degrees.
    pub c: f64,
    /// Gamma, degrees.
    pub gamma: f64,
}

/// A figure in the two principal plane pairs.
#[derive(Debug, Clone, Serialize)]
pub struct Planes {
    /// C0-C180.
    pub c0_c180: Option<f64>,
    /// C90-C270.
    pub c90_c270: Option<f64>,
}

/// The luminous opening.
#[derive(Debug, Clone, Serialize)]
pub struct Opening {
    /// Shape name.
    pub shape: String,
    /// Along C0, m.
    pub length_m: f64,
    /// Along C90, m.
    pub width_m: f64,
    /// Vertical, m.
    pub height_m: f64,
}

/// The stored grid.
#[derive(Debug, Clone, Serialize)]
pub struct Grid {
    /// Stored C-planes.
    pub c_planes: usize,
    /// First and last stored C, degrees.
    pub c_range_deg: [f64; 2],
    /// Gamma angles.
    pub gamma_angles: usize,
    /// First and last gamma, degrees.
    pub gamma_range_deg: [f64; 2],
}

/// TILT data present.
#[derive(Debug, Clone, Serialize)]
pub struct TiltSummary {
    /// The TILT file, if the data came from one.
    pub file: Option<String>,
    /// Lamp-to-luminaire geometry.
    pub lamp_geometry: u32,
    /// Number of angle/factor pairs.
    pub pairs: usize,
}

/// One file's report.
#[derive(Debug, Clone, Serialize)]
pub struct InfoReport {
    /// The path as given.
    pub file: String,
    /// `ies`, `ldt`, `json`.
    pub format: String,
    /// Edition.
    pub version: String,
    /// Luminaire name.
    pub name: String,
    /// Manufacturer.
    pub manufacturer: String,
    /// Catalogue number.
    pub catalog_number: String,
    /// `c`, `b` or `a` (b and a were resampled to C).
    pub photometric_type: PhotometricKind,
    /// Symmetry.
    pub symmetry: Symmetry,
    /// The units of every figure: `{intensity, flux, flux_per_input_power}`, candela and
    /// lumen unless the file states radiometric units (`*_cd` is then in mW/sr, `*_lm` in
    /// mW).
    pub units: super::Units,
    /// Luminaire flux, lm.
    pub flux_lm: f64,
    /// Rated lamp flux, lm.
    pub lamp_flux_lm: Option<f64>,
    /// Light output ratio.
    pub lor: Option<f64>,
    /// Downward flux fraction.
    pub dff: Option<f64>,
    /// Upward flux fraction.
    pub upward_fraction: Option<f64>,
    /// CIE flux code N1..N5.
    pub cie_flux_code: [Option<i64>; 5],
    /// Maximum intensity, cd.
    pub max_intensity_cd: f64,
    /// Where.
    pub max_intensity_direction_deg: Direction,
    /// Beam angle (50 %).
    pub beam_angle_deg: Planes,
    /// Field angle (10 %).
    pub field_angle_deg: Planes,
    /// What the beam angle is per pair: `single` (the angle is its lobe's width),
    /// `batwing`, `over_180`, `open` or `dark` (then the angle is null).
    pub beam_shape: super::metrics::PlaneShapes,
    /// What the field angle is per pair.
    pub field_shape: super::metrics::PlaneShapes,
    /// What the angles mean.
    pub angle_definition: &'static str,
    /// The luminous opening, m.
    pub luminous_opening: Opening,
    /// Number of lamps.
    pub lamp_count: f64,
    /// Input power, W.
    pub input_watts: Option<f64>,
    /// The stored grid.
    pub grid: Grid,
    /// TILT data, if any.
    pub tilt: Option<TiltSummary>,
    /// Warnings, `line:column: message` or `message`.
    pub warnings: Vec<String>,
}

fn r(x: f64) -> f64 {
    json_f64(x, 6)
}

fn ro(x: Option<f64>) -> Option<f64> {
    x.map(r)
}

/// A warning as the reports give it: `line:column: message`, or `message` for one about
/// the whole file (the file itself is named by the report).
pub fn warning_text(w: &candela_formats::Warning) -> String {
    match w.pos {
        Some(p) => format!("{}:{}: {}", p.line, p.column, w.message),
        None => w.message.clone(),
    }
}

/// Build the report.
pub fn info_report(
    file: &str,
    d: &Distribution,
    m: &Metrics,
    warnings: &[candela_formats::Warning],
) -> InfoReport {
    let info = d.info();
    let (l, w, h) = info.luminous_shape.extent_m();
    let c = d.c_deg();
    let g = d.gamma_deg();
    InfoReport {
        file: file.to_string(),
        format: info.source.format.clone(),
        version: info.source.version.clone(),
        name: info.name.clone(),
        manufacturer: info.manufacturer.clone(),
        catalog_number: info.catalog_number.clone(),
        photometric_type: d.details().photometric_type,
        symmetry: d.symmetry(),
        units: super::Units::of(info),
        flux_lm: r(m.flux_lm),
        lamp_flux_lm: ro(m.lamp_flux_lm),
        lor: ro(m.lor),
        dff: ro(m.dff),
        upward_fraction: ro(m.upward_fraction),
        cie_flux_code: m.cie_flux_code,
        max_intensity_cd: r(m.max_intensity_cd),
        max_intensity_direction_deg: Direction {
            c: r(m.max_direction_deg.0),
            gamma: r(m.max_direction_deg.1),
        },
        beam_angle_deg: Planes {
            c0_c180: ro(m.beam_angle_deg.c0_c180),
            c90_c270: ro(m.beam_angle_deg.c90_c270),
        },
        field_angle_deg: Planes {
            c0_c180: ro(m.field_angle_deg.c0_c180),
            c90_c270: ro(m.field_angle_deg.c90_c270),
        },
        beam_shape: m.beam_shape,
        field_shape: m.field_shape,
        angle_definition: ANGLE_DEFINITION,
        luminous_opening: Opening {
            shape: info.luminous_shape.name().to_string(),
            length_m: r(l),
            width_m: r(w),
            height_m: r(h),
        },
        lamp_count: r(info.lamp_count),
        input_watts: ro(info.input_watts),
        grid: Grid {
            c_planes: c.len(),
            c_range_deg: [c[0], c[c.len() - 1]],
            gamma_angles: g.len(),
            gamma_range_deg: [g[0], g[g.len() - 1]],
        },
        tilt: d.details().tilt.as_ref().map(|t| TiltSummary {
            file: t.file.clone(),
            lamp_geometry: t.lamp_geometry,
            pairs: t.angles_deg.len(),
        }),
        warnings: warnings.iter().map(warning_text).collect(),
    }
}
