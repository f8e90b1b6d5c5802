//! IES LM-63 record -> [`Distribution`].
//!
//! Intensity in cd = value x multiplier x ballast factor, and x the ballast-lamp
//! photometric factor only for LM-63-1986/1991. For 1995/2002 that field
//! is "future use" and for 2019 it is the file generation type: multiplying by it, as
//! three.js and Blender do, is a known bug, so it is kept in the details and never applied.
//!
//! Horizontal ranges map to symmetries (LM-63): one angle = rotational, 0-90 =
//! quadrant, 0-180 = C0-C180, 90-270 = C90-C270, 0-360 = none; a full circle that stops
//! short of 360 (0..345) is none, interpolated across the gap back to C0; a partial range
//! with the right ends (0, 90 only) is still the symmetry its ends name.

use candela_formats::Warning;
use candela_formats::ies::{IesFile, IesVersion, PhotometricType, Tilt as IesTilt, Units};

use super::details::{IesDetails, PhotometricKind, SourceDetails, Tilt};
use super::shape::{FOOT_M, ies_shape};
use super::{Distribution, LuminaireInfo, PhotometryError, SourceFormat, Symmetry, types_ab};

/// The factor that turns file values into cd.
pub fn candela_factor(f: &IesFile) -> f64 {
    let blpf = match f.version {
        IesVersion::Lm63_1986 | IesVersion::Lm63_1991 => f.ballast_lamp_factor,
        _ => 1.0,
    };
    f.multiplier * f.ballast_factor * blpf
}

/// The symmetry a type C horizontal-angle list implies.
pub fn symmetry_of_horizontal(h: &[f64], warnings: &mut Vec<Warning>) -> Result<Symmetry, String> {
    let (first, last) = match (h.first(), h.last()) {
        (Some(a), Some(b)) => (*a, *b),
        _ => return Err("no horizontal angles".into()),
    };
    if h.len() == 1 {
        if first != 0.0 {
            warnings.push(Warning::file(
                "single-angle",
                format!(
                    "the single horizontal angle is {first}, not 0; read as rotational symmetry"
                ),
            ));
        }
        return Ok(Symmetry::Rotational);
    }
    if first == 90.0 && last == 270.0 {
        return Ok(Symmetry::C90C270);
    }
    if first != 0.0 {
        return Err(format!(
            "horizontal angles run {first}..{last}: type C ranges start at 0 (or run 90..270)"
        ));
    }
    match last {
        90.0 => Ok(Symmetry::Quadrant),
        180.0 => Ok(Symmetry::C0C180),
        360.0 => Ok(Symmetry::None),
        l if l > 180.0 && l < 360.0 => {
            warnings.push(Warning::file(
                "no-360",
                format!(
                    "horizontal angles stop at {l} instead of 360; read as a full circle \
                     that closes back to C0"
                ),
            ));
            Ok(Symmetry::None)
        }
        l => Err(format!(
            "horizontal angles end at {l}: type C ranges end at 0, 90, 180 or 360"
        )),
    }
}

/// Header data from the keywords.
fn info_of(f: &IesFile) -> LuminaireInfo {
    let kw = |n: &str| f.keyword(n).unwrap_or("").to_string();
    let mut name = kw("LUMINAIRE");
    if name.is_empty() {
        name = kw("LUMCAT");
    }
    if name.is_empty() {
        name = f.label_lines.first().cloned().unwrap_or_default();
    }
    let scale = if f.units == Units::Feet { FOOT_M } else { 1.0 };
    LuminaireInfo {
        name,
        manufacturer: kw("MANUFAC"),
        catalog_number: kw("LUMCAT"),
        source: SourceFormat {
            format: "ies".into(),
            version: f.version.name().into(),
        },
        lamp_flux_lm: (f.lumens_per_lamp > 0.0).then_some(f.lumens_per_lamp * f.lamp_count),
        lamp_count: f.lamp_count,
        lamp: kw("LAMP"),
        input_watts: (f.input_watts > 0.0).then_some(f.input_watts),
        luminous_shape: ies_shape(f, scale),
        keywords: f
            .keywords
            .iter()
            .map(|k| (k.name.clone(), k.value.clone()))
            .collect(),
    }
}

/// Build the distribution an IES record describes. `TILT=<file>` data must already be
/// loaded into the record (the CLI loader does that); if it is not, a warning says so.
pub fn from_ies(f: &IesFile) -> Result<(Distribution, Vec<Warning>), PhotometryError> {
    let mut warnings = Vec::new();
    let factor = candela_factor(f);
    if !factor.is_finite() || factor < 0.0 {
        return Err(PhotometryError::invalid(format!(
            "candela multiplier x ballast factor is {factor}: it must be finite and not negative"
        )));
    }
    match f.version {
        IesVersion::Lm63_1995 | IesVersion::Lm63_2002 if f.ballast_lamp_factor != 1.0 => warnings
            .push(Warning::file(
                "future-use",
                format!(
                    "record B field 2 is {} but is 'future use' (1) in {}; not applied",
                    f.ballast_lamp_factor,
                    f.version.name()
                ),
            )),
        _ => {}
    }
    let nv = f.vertical_angles_deg.len();
    if f.candela.len() != f.horizontal_angles_deg.len() || f.candela.iter().any(|r| r.len() != nv) {
        return Err(PhotometryError::invalid(format!(
            "the candela table is not {} rows of {} values",
            f.horizontal_angles_deg.len(),
            nv
        )));
    }
    let kind = match f.photometric_type {
        PhotometricType::C => PhotometricKind::C,
        PhotometricType::B => PhotometricKind::B,
        PhotometricType::A => PhotometricKind::A,
    };
    let mut details = SourceDetails {
        photometric_type: kind,
        original_grid: None,
        tilt: tilt_of(&f.tilt, &mut warnings),
        ies: Some(IesDetails {
            version_tag: f.version_tag.clone(),
            label_lines: f.label_lines.clone(),
            multiplier: f.multiplier,
            ballast_factor: f.ballast_factor,
            ballast_lamp_factor: f.ballast_lamp_factor,
            lamp_count: f.lamp_count,
            lumens_per_lamp: f.lumens_per_lamp,
            units_feet: f.units == Units::Feet,
            raw_dimensions: [f.width, f.length, f.height],
        }),
        ldt: None,
    };
    let info = info_of(f);
    let dist = match kind {
        PhotometricKind::C => {
            let symmetry = symmetry_of_horizontal(&f.horizontal_angles_deg, &mut warnings)
                .map_err(PhotometryError::Invalid)?;
            let g = &f.vertical_angles_deg;
            if let (Some(&a), Some(&b)) = (g.first(), g.last())
                && (!(a == 0.0 || a == 90.0) || !(b == 90.0 || b == 180.0))
            {
                warnings.push(Warning::file(
                    "vertical-range",
                    format!(
                        "vertical angles run {a}..{b}; type C files run 0..90, 0..180 or \
                         90..180; outside the measured range the intensity is taken as 0"
                    ),
                ));
            }
            let c_deg = if symmetry == Symmetry::Rotational {
                vec![0.0]
            } else {
                f.horizontal_angles_deg.clone()
            };
            if symmetry == Symmetry::None
                && f.horizontal_angles_deg.last() == Some(&360.0)
                && f.candela.first() != f.candela.last()
            {
                warnings.push(Warning::file(
                    "360-differs",
                    "the candela row at horizontal 360 differs from the row at 0",
                ));
            }
            let values: Vec<f64> = f.candela.iter().flatten().map(|v| v * factor).collect();
            Distribution::new(c_deg, g.clone(), values, symmetry, info)?
        }
        PhotometricKind::A | PhotometricKind::B => {
            details.original_grid = Some(super::details::OriginalGrid {
                horizontal_deg: f.horizontal_angles_deg.clone(),
                vertical_deg: f.vertical_angles_deg.clone(),
                values: f.candela.clone(),
                cd_per_value: factor,
            });
            let grid = types_ab::AbGrid::new(
                kind,
                &f.horizontal_angles_deg,
                &f.vertical_angles_deg,
                &f.candela,
                factor,
            )
            .map_err(PhotometryError::Invalid)?;
            warnings.push(Warning::file(
                "resampled",
                format!(
                    "type {} photometry resampled onto a type C grid ({})",
                    kind.letter(),
                    grid.describe_output()
                ),
            ));
            grid.to_distribution(info)?
        }
    };
    Ok((dist.with_details(details), warnings))
}

fn tilt_of(t: &IesTilt, warnings: &mut Vec<Warning>) -> Option<Tilt> {
    match t {
        IesTilt::None => None,
        IesTilt::Include(d) => Some(Tilt {
            lamp_geometry: d.lamp_geometry,
            angles_deg: d.angles_deg.clone(),
            factors: d.factors.clone(),
            file: None,
        }),
        IesTilt::File {
            name,
            data: Some(d),
        } => Some(Tilt {
            lamp_geometry: d.lamp_geometry,
            angles_deg: d.angles_deg.clone(),
            factors: d.factors.clone(),
            file: Some(name.clone()),
        }),
        IesTilt::File { name, data: None } => {
            warnings.push(Warning::file(
                "tilt-not-loaded",
                format!("TILT={name}: the tilt file was not loaded; no tilt data kept"),
            ));
            None
        }
    }
}
