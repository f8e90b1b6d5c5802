//! [`Distribution`] -> EULUMDAT record.
//!
//! Intensities are written in cd/klm: value = cd x 1000 / (Phi x CFLI). Phi is the rated
//! lamp flux for relative photometry. For absolute photometry (IES lumens -1) LDT has no
//! "no lamp flux" value, so we follow eulumdat-rs: the lamp count is
//! written negative (the EULUMDAT mark of absolute photometry) and the set's flux is the
//! luminaire flux, integrated exactly from the intensities; cd/klm are per 1000 lm of that
//! flux, and reading the file back gives the same candelas. An LDT source keeps its own
//! flux, CFLI, lamp sets, direct ratios, heights and text fields.
//!
//! Symmetry becomes Isym (none 0, rotational 1, C0-C180 2, C90-C270 3, quadrant 4); Isym 3
//! rows are written from C270 through C0 to C90, as the format stores them.

use candela_formats::Warning;
use candela_formats::ldt::{LampSet, LdtFile};

use super::details::PhotometricKind;
use super::flux::luminous_flux_lm;
use super::metrics::metrics;
use super::shape::ldt_luminous_mm;
use super::{Distribution, IntensityModel, Symmetry};

/// The Isym of a symmetry.
pub fn isym_of(s: Symmetry) -> i32 {
    match s {
        Symmetry::None => 0,
        Symmetry::Rotational => 1,
        Symmetry::C0C180 => 2,
        Symmetry::C90C270 => 3,
        Symmetry::Quadrant => 4,
    }
}

/// The common step of a list, or 0 when it is not evenly spaced.
fn step_of(v: &[f64]) -> f64 {
    if v.len() < 2 {
        return 0.0;
    }
    let s = v[1] - v[0];
    if v.windows(2).all(|w| ((w[1] - w[0]) - s).abs() < 1e-9) {
        s
    } else {
        0.0
    }
}

/// The longest text line EULUMDAT allows.
pub const TEXT_LIMIT: usize = 80;

/// A text field from another format as one EULUMDAT line: line breaks (IES `[MORE]`
/// continuations) become `; `, and text past [`TEXT_LIMIT`] characters is cut, with a
/// warning naming the field, its line and what was cut.
fn ldt_line(line: u32, field: &str, value: &str, warnings: &mut Vec<Warning>) -> String {
    let flat = value
        .lines()
        .map(str::trim)
        .filter(|l| !l.is_empty())
        .collect::<Vec<_>>()
        .join("; ");
    if flat.chars().count() <= TEXT_LIMIT {
        return flat;
    }
    let kept: String = flat.chars().take(TEXT_LIMIT).collect();
    let cut: String = flat.chars().skip(TEXT_LIMIT).collect();
    warnings.push(Warning::file(
        "text-cut",
        format!(
            "line {line} ({field}) is {} characters, more than EULUMDAT's {TEXT_LIMIT}; \
             cut, losing \"{cut}\"",
            flat.chars().count()
        ),
    ));
    kept
}

/// `_TEMPCOLOR`-style keywords, the first that a file has.
const CCT_KEYWORDS: [&str; 3] = ["_TEMPCOLOR", "_CCT", "_COLORTEMP"];
/// Colour rendering keywords.
const CRI_KEYWORDS: [&str; 2] = ["_CRI", "_COLORRENDERING"];

/// The EULUMDAT record for a distribution, and what the record could not hold.
pub fn to_ldt(d: &Distribution) -> (LdtFile, Vec<Warning>) {
    let mut warnings = Vec::new();
    let info = d.luminaire();
    let det = d.details();
    let sym = d.symmetry();
    let isym = isym_of(sym);
    // All C angles of the full circle, without 360.
    let mut c_all: Vec<f64> = match (sym, &det.ldt) {
        (Symmetry::Rotational, Some(l)) if !l.c_angles_deg.is_empty() => l.c_angles_deg.clone(),
        (Symmetry::Rotational, _) => vec![0.0],
        (Symmetry::None, _) => d.c_deg().to_vec(),
        _ => d.expanded_planes().into_iter().map(|p| p.0).collect(),
    };
    if c_all.len() > 1 && c_all.last() == Some(&360.0) {
        if sym == Symmetry::None && d.plane_cd(d.c_deg().len() - 1) != d.plane_cd(0) {
            warnings.push(Warning::file(
                "360-dropped",
                "the C360 plane differs from C0; EULUMDAT stores C0 only",
            ));
        }
        c_all.pop();
    }
    let stored: Vec<f64> = match sym {
        Symmetry::Rotational => vec![0.0],
        Symmetry::None => c_all.clone(),
        Symmetry::C0C180 => c_all.iter().copied().filter(|&c| c <= 180.0).collect(),
        Symmetry::Quadrant => c_all.iter().copied().filter(|&c| c <= 90.0).collect(),
        Symmetry::C90C270 => {
            let mut v: Vec<f64> = c_all.iter().copied().filter(|&c| c >= 270.0).collect();
            v.extend(c_all.iter().copied().filter(|&c| c <= 90.0));
            v
        }
    };
    // Flux and CFLI that the cd/klm values refer to.
    let ldt_set1 = det.ldt.as_ref().and_then(|l| l.lamp_sets.first());
    let absolute = info.lamp_flux_lm.is_none();
    let (flux, cfli) = match (&det.ldt, info.lamp_flux_lm) {
        (Some(l), _) if ldt_set1.is_some_and(|s| s.flux_lm > 0.0) => (
            ldt_set1.map(|s| s.flux_lm).unwrap_or(1000.0),
            if l.cfli > 0.0 { l.cfli } else { 1.0 },
        ),
        (_, Some(f)) if f > 0.0 => (f, 1.0),
        _ => (luminous_flux_lm(d), 1.0),
    };
    let flux = if flux > 0.0 { flux } else { 1000.0 };
    let to_cdklm = 1000.0 / (flux * cfli);
    let gamma = d.gamma_deg().to_vec();
    let intensities: Vec<Vec<f64>> = stored
        .iter()
        .map(|&c| {
            gamma
                .iter()
                .map(|&g| d.intensity_cd(c, g) * to_cdklm)
                .collect()
        })
        .collect();
    let m = metrics(d);
    let kw = |n: &str| {
        info.keywords
            .iter()
            .find(|(k, _)| k.trim().eq_ignore_ascii_case(n))
            .map(|(_, v)| v.trim().to_string())
            .unwrap_or_default()
    };
    let first_kw = |names: &[&str]| {
        names
            .iter()
            .map(|n| kw(n))
            .find(|v| !v.is_empty())
            .unwrap_or_default()
    };
    // The lamp set's text: lamp type from [LAMP] (else [LAMPCAT]), colour appearance
    // and colour rendering from the user keywords IES files carry them in.
    let lamp_type = if info.lamp.trim().is_empty() {
        kw("LAMPCAT")
    } else {
        info.lamp.clone()
    };
    let (lum_l, lum_w, lum_h, exact) = ldt_luminous_mm(&info.luminous_shape);
    if !exact {
        warnings.push(Warning::file(
            "shape",
            "the luminous opening is not a rectangle or a circle; written as its bounding box",
        ));
    }
    let lamp_sets = match &det.ldt {
        Some(l) if !l.lamp_sets.is_empty() => l.lamp_sets.clone(),
        _ => {
            let n = (info.lamp_count.round() as i32).max(1);
            vec![LampSet {
                count: if absolute { -n } else { n },
                lamp_type: ldt_line(28, "type of lamps", &lamp_type, &mut warnings),
                flux_lm: flux,
                color: ldt_line(
                    30,
                    "colour appearance",
                    &first_kw(&CCT_KEYWORDS),
                    &mut warnings,
                ),
                cri: ldt_line(
                    31,
                    "colour rendering group",
                    &first_kw(&CRI_KEYWORDS),
                    &mut warnings,
                ),
                watts: info.input_watts.unwrap_or(0.0),
            }]
        }
    };
    if det.ldt.is_none() {
        let mut lost: Vec<String> = Vec::new();
        if det.tilt.is_some() {
            lost.push("the TILT data".into());
        }
        let mut mapped = vec![
            "TEST",
            "MANUFAC",
            "LUMINAIRE",
            "LUMCAT",
            "LAMP",
            "ISSUEDATE",
            super::transform::history::KEYWORD,
        ];
        // Only the first colour keyword found went into the lamp set.
        for names in [&CCT_KEYWORDS[..], &CRI_KEYWORDS[..]] {
            mapped.extend(names.iter().find(|n| !kw(n).is_empty()));
        }
        if info.lamp.trim().is_empty() {
            mapped.push("LAMPCAT");
        }
        let dropped: Vec<&str> = info
            .keywords
            .iter()
            .map(|(k, _)| k.trim())
            .filter(|k| !mapped.iter().any(|m| m.eq_ignore_ascii_case(k)))
            .collect();
        if !dropped.is_empty() {
            lost.push(format!("the keywords {}", dropped.join(", ")));
        }
        if let Some(i) = &det.ies {
            if i.ballast_factor != 1.0 {
                lost.push(format!(
                    "the ballast factor {} (applied to the intensities)",
                    i.ballast_factor
                ));
            }
            if !i.label_lines.is_empty() {
                lost.push("the label lines".into());
            }
        }
        if absolute {
            warnings.push(Warning::file(
                "absolute",
                format!(
                    "absolute photometry written as a negative lamp count with the \
                     luminaire flux {flux} lm (integrated) as the set's flux"
                ),
            ));
        }
        if !lost.is_empty() {
            warnings.push(Warning::file(
                "lost",
                format!("EULUMDAT has no place for {}", lost.join("; ")),
            ));
        }
        warnings.push(Warning::file(
            "direct-ratios",
            "direct ratios are not computed; written as 0",
        ));
    }
    if det.photometric_type != PhotometricKind::C {
        warnings.push(Warning::file(
            "resampled",
            format!(
                "type {} photometry written as the type C grid it was resampled to",
                det.photometric_type.letter()
            ),
        ));
    }
    let l = det.ldt.as_ref();
    // Text of an LDT source is written back as read (its reader warned about long lines);
    // text from other formats is made to fit.
    let mut text = |line: u32, field: &str, own: Option<&String>, other: &str| match own {
        Some(v) => v.clone(),
        None => ldt_line(line, field, other, &mut warnings),
    };
    let company = text(
        1,
        "company identification",
        l.map(|l| &l.company),
        &info.manufacturer,
    );
    let report_number = text(
        8,
        "measurement report number",
        l.map(|l| &l.report_number),
        &kw("TEST"),
    );
    let luminaire_name = text(9, "luminaire name", l.map(|_| &info.name), &info.name);
    let luminaire_number = text(
        10,
        "luminaire number",
        l.map(|_| &info.catalog_number),
        &info.catalog_number,
    );
    let date_user = text(12, "date / user", l.map(|l| &l.date_user), &kw("ISSUEDATE"));
    let file = LdtFile {
        company,
        ityp: l
            .map(|l| l.ityp)
            .unwrap_or(if sym == Symmetry::Rotational { 1 } else { 3 }),
        isym,
        mc: c_all.len(),
        dc_deg: step_of(&c_all),
        ng: gamma.len(),
        dg_deg: step_of(&gamma),
        report_number,
        luminaire_name,
        luminaire_number,
        file_name: l.map(|l| l.file_name.clone()).unwrap_or_default(),
        date_user: super::transform::history::ldt_note(
            &date_user,
            &super::transform::history::steps(d),
        ),
        length_mm: l.map(|l| l.luminaire_mm[0]).unwrap_or(lum_l),
        width_mm: l.map(|l| l.luminaire_mm[1]).unwrap_or(lum_w),
        height_mm: l.map(|l| l.luminaire_mm[2]).unwrap_or(lum_h),
        luminous_length_mm: l.map(|l| l.luminous_mm[0]).unwrap_or(lum_l),
        luminous_width_mm: l.map(|l| l.luminous_mm[1]).unwrap_or(lum_w),
        luminous_height_mm: l.map(|l| l.luminous_height_mm).unwrap_or([lum_h; 4]),
        dff_percent: l
            .map(|l| l.dff_percent)
            .unwrap_or(m.dff.unwrap_or(0.0) * 100.0),
        lor_percent: l
            .map(|l| l.lor_percent)
            .unwrap_or(m.lor.unwrap_or(1.0) * 100.0),
        cfli,
        tilt_deg: l.map(|l| l.tilt_deg).unwrap_or(0.0),
        lamp_sets,
        direct_ratios: l.map(|l| l.direct_ratios).unwrap_or([0.0; 10]),
        c_angles_deg: c_all,
        gamma_angles_deg: gamma,
        intensities,
    };
    (file, warnings)
}
