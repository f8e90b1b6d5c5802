//! Consistency checks of a distribution against its own header data.
//!
//! The readers report what is wrong with the syntax; these checks report what is wrong
//! with the physics: a header LOR or DFF that the intensities do not give, a rated lamp
//! flux below the luminaire flux, a stated absolute flux that the intensities do not sum
//! to, radiometric units in a photometric file, a file with no light at all.

use candela_formats::Warning;

use super::{Distribution, Metrics};

/// Relative difference above which a stated figure is reported.
pub const TOLERANCE: f64 = 0.02;

/// Warnings about figures that disagree with the intensities.
pub fn check(d: &Distribution, m: &Metrics) -> Vec<Warning> {
    let mut w = Vec::new();
    if m.max_intensity_cd <= 0.0 {
        w.push(Warning::file("no-light", "every intensity is 0"));
        return w;
    }
    if let Some(lor) = m.lor
        && lor > 1.0 + TOLERANCE
    {
        w.push(Warning::file(
            "lor-above-1",
            format!(
                "the intensities give {:.1} lm, more than the rated lamp flux (LOR {:.1} %)",
                m.flux_lm,
                lor * 100.0
            ),
        ));
    }
    if let Some(l) = &d.details().ldt {
        if let Some(dff) = m.dff
            && (l.dff_percent - dff * 100.0).abs() > TOLERANCE * 100.0
        {
            w.push(Warning::file(
                "dff-mismatch",
                format!(
                    "the header says DFF {} % but the intensities give {:.1} %",
                    l.dff_percent,
                    dff * 100.0
                ),
            ));
        }
        if let Some(lor) = m.lor
            && (l.lor_percent - lor * 100.0).abs() > TOLERANCE * 100.0
        {
            w.push(Warning::file(
                "lor-mismatch",
                format!(
                    "the header says LOR {} % but the intensities give {:.1} %",
                    l.lor_percent,
                    lor * 100.0
                ),
            ));
        }
    }
    let kw = |n: &str| {
        d.luminaire()
            .keywords
            .iter()
            .find(|(k, _)| k.trim().eq_ignore_ascii_case(n))
            .map(|(_, v)| v.trim().to_string())
    };
    if let Some(v) = kw("_ABSOLUTELUMENS")
        && let Ok(stated) = v.split_whitespace().next().unwrap_or("").parse::<f64>()
        && stated > 0.0
        && ((m.flux_lm - stated) / stated).abs() > TOLERANCE
    {
        w.push(Warning::file(
            "flux-mismatch",
            format!(
                "[_ABSOLUTELUMENS] says {stated} lm but the intensities give {:.1} lm",
                m.flux_lm
            ),
        ));
    }
    if let Some(u) = kw("_INTENSITYUNITS")
        && !u.eq_ignore_ascii_case("cd")
    {
        w.push(Warning::file(
            "radiometric",
            format!(
                "intensities are in {u}, not candela: lumens, LOR and other photometric \
                 figures are in the file's units instead"
            ),
        ));
    }
    w
}
