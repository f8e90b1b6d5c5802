//! EULUMDAT record -> [`Distribution`].
//!
//! cd = value (cd/klm) x CFLI x Phi / 1000, Phi being the flux of lamp set 1 (tools
//! scale by the first set; the others are alternative configurations).
//! A negative lamp count means absolute photometry: that flux field then holds the
//! luminaire's flux, and the distribution has no lamp flux.
//!
//! Stored planes by Isym: 0 all Mc planes; 1 one plane (C0); 2 C0..C180;
//! 4 C0..C90; 3 Mc/2+1 planes that start at C270 and run through C0 to C90. By the C90-C270
//! mirror, the file row at C270 + k Dc holds the values of C270 - k Dc, so the rows in
//! reverse order are the planes C90 .. C270 that [`Symmetry::C90C270`] stores.

use candela_formats::Warning;
use candela_formats::ldt::LdtFile;

use super::details::{LdtDetails, SourceDetails};
use super::shape::ldt_shape;
use super::{Distribution, LuminaireInfo, PhotometryError, SourceFormat, Symmetry};

/// The symmetry an Isym stands for.
pub fn symmetry_of_isym(isym: i32) -> Option<Symmetry> {
    match isym {
        0 => Some(Symmetry::None),
        1 => Some(Symmetry::Rotational),
        2 => Some(Symmetry::C0C180),
        3 => Some(Symmetry::C90C270),
        4 => Some(Symmetry::Quadrant),
        _ => None,
    }
}

/// The C angle of each stored row, in file order.
fn row_angles(f: &LdtFile, rows: usize, warnings: &mut Vec<Warning>) -> Vec<f64> {
    let c = &f.c_angles_deg;
    let even = |lo: f64, hi: f64| -> Vec<f64> {
        if rows <= 1 {
            return vec![lo];
        }
        (0..rows)
            .map(|k| lo + (hi - lo) * k as f64 / (rows - 1) as f64)
            .collect()
    };
    let from_list: Option<Vec<f64>> = match f.isym {
        1 => Some(vec![0.0]),
        0 => (c.len() == rows).then(|| c.clone()),
        2 | 4 => (c.len() >= rows).then(|| c[..rows].to_vec()),
        3 => {
            let mut v: Vec<f64> = c.iter().copied().filter(|&a| a >= 270.0).collect();
            v.extend(c.iter().copied().filter(|&a| a <= 90.0));
            (v.len() == rows).then_some(v)
        }
        _ => None,
    };
    let expected_end = match f.isym {
        2 => Some(180.0),
        4 => Some(90.0),
        3 => Some(90.0),
        _ => None,
    };
    match from_list {
        Some(v) if expected_end.is_none_or(|e| v.last() == Some(&e)) => v,
        _ => {
            let (lo, hi) = match f.isym {
                2 => (0.0, 180.0),
                4 => (0.0, 90.0),
                3 => (270.0, 450.0),
                _ => (0.0, 360.0 - 360.0 / rows.max(1) as f64),
            };
            warnings.push(Warning::file(
                "c-angles",
                format!(
                    "the C-angle list does not name the {rows} stored planes of Isym {}; \
                     taken as evenly spaced {lo}..{hi}",
                    f.isym
                ),
            ));
            even(lo, hi)
                .into_iter()
                .map(|a| a.rem_euclid(360.0))
                .collect()
        }
    }
}

/// Build the distribution an EULUMDAT record describes.
pub fn from_ldt(f: &LdtFile) -> Result<(Distribution, Vec<Warning>), PhotometryError> {
    let mut warnings = Vec::new();
    let symmetry = symmetry_of_isym(f.isym)
        .ok_or_else(|| PhotometryError::invalid(format!("Isym is {}: it must be 0..4", f.isym)))?;
    let rows = f.intensities.len();
    if rows == 0 {
        return Err(PhotometryError::invalid("the file stores no C-planes"));
    }
    let ng = f.gamma_angles_deg.len();
    if f.intensities.iter().any(|r| r.len() != ng) {
        return Err(PhotometryError::invalid(format!(
            "every stored C-plane must hold {ng} intensities"
        )));
    }
    let set1 = f.lamp_sets.first();
    let (flux, absolute) = match set1 {
        Some(s) => (s.flux_lm, s.count < 0),
        None => {
            warnings.push(Warning::file(
                "no-lamp-set",
                "no lamp set: intensities read as cd/klm of 1000 lm",
            ));
            (1000.0, false)
        }
    };
    if !(flux.is_finite() && flux > 0.0) {
        return Err(PhotometryError::invalid(format!(
            "lamp set 1 has flux {flux} lm: the cd/klm values need a positive flux"
        )));
    }
    let cfli = if f.cfli.is_finite() && f.cfli > 0.0 {
        f.cfli
    } else {
        warnings.push(Warning::file(
            "cfli",
            format!(
                "conversion factor for luminous intensities is {}; read as 1",
                f.cfli
            ),
        ));
        1.0
    };
    let factor = cfli * flux / 1000.0;
    let angles = row_angles(f, rows, &mut warnings);
    // Pair each row with its plane, then put them in ascending C order for the distribution.
    let mut planes: Vec<(f64, &Vec<f64>)> = match symmetry {
        Symmetry::C90C270 => angles
            .iter()
            .zip(&f.intensities)
            .map(|(&c, r)| {
                // Mirror about C90-C270: the row stored at C maps to 180 - C.
                ((180.0 - c).rem_euclid(360.0), r)
            })
            .collect(),
        _ => angles.iter().copied().zip(&f.intensities).collect(),
    };
    planes.sort_by(|a, b| a.0.total_cmp(&b.0));
    let c_deg: Vec<f64> = planes.iter().map(|p| p.0).collect();
    let values: Vec<f64> = planes
        .iter()
        .flat_map(|p| p.1.iter().map(|v| v * factor))
        .collect();
    let set_info = f.lamp_sets.clone();
    if f.lamp_sets.len() > 1 {
        warnings.push(Warning::file(
            "lamp-sets",
            format!(
                "{} lamp sets: intensities scaled by set 1 ({} lm); the others are kept",
                f.lamp_sets.len(),
                flux
            ),
        ));
    }
    let info = LuminaireInfo {
        name: f.luminaire_name.clone(),
        manufacturer: f.company.clone(),
        catalog_number: f.luminaire_number.clone(),
        source: SourceFormat {
            format: "ldt".into(),
            version: "EULUMDAT".into(),
        },
        lamp_flux_lm: (!absolute).then_some(flux),
        lamp_count: set1.map(|s| s.count.unsigned_abs() as f64).unwrap_or(1.0),
        lamp: set1.map(|s| s.lamp_type.clone()).unwrap_or_default(),
        input_watts: set1.map(|s| s.watts).filter(|w| *w > 0.0),
        luminous_shape: ldt_shape(
            f.luminous_length_mm,
            f.luminous_width_mm,
            &f.luminous_height_mm,
        ),
        keywords: Vec::new(),
    };
    let details = SourceDetails {
        ldt: Some(LdtDetails {
            company: f.company.clone(),
            ityp: f.ityp,
            mc: f.mc,
            c_angles_deg: f.c_angles_deg.clone(),
            report_number: f.report_number.clone(),
            luminaire_number: f.luminaire_number.clone(),
            file_name: f.file_name.clone(),
            date_user: f.date_user.clone(),
            luminaire_mm: [f.length_mm, f.width_mm, f.height_mm],
            luminous_mm: [f.luminous_length_mm, f.luminous_width_mm],
            luminous_height_mm: f.luminous_height_mm,
            dff_percent: f.dff_percent,
            lor_percent: f.lor_percent,
            cfli: f.cfli,
            tilt_deg: f.tilt_deg,
            lamp_sets: set_info,
            direct_ratios: f.direct_ratios,
        }),
        ..SourceDetails::default()
    };
    let d = Distribution::new(c_deg, f.gamma_angles_deg.clone(), values, symmetry, info)?;
    Ok((d.with_details(details), warnings))
}
