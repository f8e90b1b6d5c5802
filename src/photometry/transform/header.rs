//! Header fields: `--set KEY=VALUE`, and the EULUMDAT header ratios kept in step with the
//! intensities.
//!
//! A field lives in up to three places, and `set` changes all that exist: the
//! format-neutral [`crate::photometry::LuminaireInfo`], the IES keyword the writer puts
//! out (`[LUMINAIRE]`, `[MANUFAC]`, `[LUMCAT]`, `[LAMP]`, `[_CCT]`, `[_CRI]`), and the
//! EULUMDAT field (company, luminaire number, lamp set 1). Luminous dimensions are in
//! metres, along C0 (length) and C90 (width), as candela's frame has them.

use super::{Done, TransformError};
use crate::photometry::shape::{FOOT_M, ies_signed_2002, ldt_luminous_mm};
use crate::photometry::to_ies::base_keywords;
use crate::photometry::{Distribution, LuminousShape, SourceDetails, metrics};

/// A header field `--set` can change.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum HeaderKey {
    /// Luminaire name or description.
    Name,
    /// Manufacturer.
    Manufacturer,
    /// Catalogue number.
    Catalog,
    /// Lamp description.
    Lamp,
    /// Input power, W.
    Wattage,
    /// Correlated colour temperature (text, e.g. `3000K`).
    Cct,
    /// Colour rendering index (text).
    Cri,
    /// Luminous opening along C0, m.
    LuminousLength,
    /// Luminous opening along C90, m.
    LuminousWidth,
    /// Luminous opening height, m.
    LuminousHeight,
}

/// Every key with its command-line name.
pub const KEYS: [(&str, HeaderKey); 10] = [
    ("name", HeaderKey::Name),
    ("manufacturer", HeaderKey::Manufacturer),
    ("catalog", HeaderKey::Catalog),
    ("lamp", HeaderKey::Lamp),
    ("wattage", HeaderKey::Wattage),
    ("cct", HeaderKey::Cct),
    ("cri", HeaderKey::Cri),
    ("luminous-length", HeaderKey::LuminousLength),
    ("luminous-width", HeaderKey::LuminousWidth),
    ("luminous-height", HeaderKey::LuminousHeight),
];

impl HeaderKey {
    /// The key of a command-line name (`catalog-number` is accepted for `catalog`).
    pub fn parse(name: &str) -> Option<HeaderKey> {
        let n = name.trim().to_ascii_lowercase().replace('_', "-");
        let n = if n == "catalog-number" {
            "catalog".into()
        } else {
            n
        };
        KEYS.iter().find(|(k, _)| *k == n).map(|(_, v)| *v)
    }

    /// The command-line name.
    pub fn name(self) -> &'static str {
        KEYS.iter()
            .find(|(_, v)| *v == self)
            .map(|(k, _)| *k)
            .unwrap_or("?")
    }
}

/// Set one field.
pub(super) fn set(d: &Distribution, key: HeaderKey, value: &str) -> Result<Done, TransformError> {
    let op = format!("--set {}", key.name());
    let value = value.replace(['\r', '\n'], " ");
    let mut out = d.clone();
    let mut det = out.details().clone();
    let keyword: Option<(&[&str], &str)> = match key {
        HeaderKey::Name => {
            out.luminaire_mut().name = value.clone();
            Some((&["LUMINAIRE"], "LUMINAIRE"))
        }
        HeaderKey::Manufacturer => {
            out.luminaire_mut().manufacturer = value.clone();
            if let Some(l) = det.ldt.as_mut() {
                l.company = value.clone();
            }
            Some((&["MANUFAC"], "MANUFAC"))
        }
        HeaderKey::Catalog => {
            out.luminaire_mut().catalog_number = value.clone();
            if let Some(l) = det.ldt.as_mut() {
                l.luminaire_number = value.clone();
            }
            Some((&["LUMCAT"], "LUMCAT"))
        }
        HeaderKey::Lamp => {
            out.luminaire_mut().lamp = value.clone();
            lamp_set(&mut det, |s| s.lamp_type = value.clone());
            Some((&["LAMP"], "LAMP"))
        }
        HeaderKey::Wattage => {
            let w = number(&op, &value)?;
            out.luminaire_mut().input_watts = (w > 0.0).then_some(w);
            lamp_set(&mut det, |s| s.watts = w);
            None
        }
        HeaderKey::Cct => {
            lamp_set(&mut det, |s| s.color = value.clone());
            Some((
                &["_CCT", "_SEARCH_COLORTEMP", "_TEMPCOLOR", "COLORTEMP"],
                "_CCT",
            ))
        }
        HeaderKey::Cri => {
            lamp_set(&mut det, |s| s.cri = value.clone());
            Some((&["_CRI", "_SEARCH_CRI"], "_CRI"))
        }
        HeaderKey::LuminousLength | HeaderKey::LuminousWidth | HeaderKey::LuminousHeight => {
            let m = number(&op, &value)?;
            let shape = resized(&out.luminaire().luminous_shape, key, m);
            set_dimensions(&mut det, &shape, key == HeaderKey::LuminousHeight);
            out.luminaire_mut().luminous_shape = shape;
            None
        }
    };
    let mut out = out.with_details(det);
    if let Some((names, name)) = keyword {
        // Keywords are only ever edited in a list that already holds the file's own.
        if out.luminaire().keywords.is_empty() {
            let base = base_keywords(&out);
            out.luminaire_mut().keywords = base;
        }
        upsert(&mut out.luminaire_mut().keywords, names, name, &value);
    }
    Ok(Done::new(out, format!("set {} = {value}", key.name())))
}

fn number(op: &str, text: &str) -> Result<f64, TransformError> {
    match text.trim().parse::<f64>() {
        Ok(x) if x.is_finite() && x >= 0.0 => Ok(x),
        _ => Err(TransformError::bad(
            op,
            format!("'{text}' is not a number of 0 or more"),
        )),
    }
}

fn lamp_set(det: &mut SourceDetails, f: impl FnOnce(&mut crate::photometry::details::LampSet)) {
    if let Some(s) = det.ldt.as_mut().and_then(|l| l.lamp_sets.first_mut()) {
        f(s);
    }
}

/// Set the first keyword with one of `names`, or append `name`.
fn upsert(keywords: &mut Vec<(String, String)>, names: &[&str], name: &str, value: &str) {
    let hit = keywords
        .iter_mut()
        .find(|(k, _)| names.iter().any(|n| k.trim().eq_ignore_ascii_case(n)));
    match hit {
        Some((_, v)) => *v = value.to_string(),
        None => keywords.push((name.to_string(), value.to_string())),
    }
}

/// The opening with one extent changed, keeping its kind where it has that extent.
fn resized(shape: &LuminousShape, key: HeaderKey, m: f64) -> LuminousShape {
    use LuminousShape as S;
    let (mut l, mut w, mut h) = shape.extent_m();
    match key {
        HeaderKey::LuminousLength => l = m,
        HeaderKey::LuminousWidth => w = m,
        _ => h = m,
    }
    match shape.clone() {
        S::Point | S::Rectangle { .. } | S::Box { .. } if h > 0.0 => S::Box {
            length_m: l,
            width_m: w,
            height_m: h,
        },
        S::Point | S::Rectangle { .. } | S::Box { .. } => S::Rectangle {
            length_m: l,
            width_m: w,
        },
        S::Ellipse { .. } | S::VerticalCylinder { .. } if h > 0.0 => S::VerticalCylinder {
            length_m: l,
            width_m: w,
            height_m: h,
        },
        S::Ellipse { .. } | S::VerticalCylinder { .. } => S::Ellipse {
            length_m: l,
            width_m: w,
        },
        S::Ellipsoid { .. } => S::Ellipsoid {
            length_m: l,
            width_m: w,
            height_m: h,
        },
        S::Other { description, .. } => S::Other {
            length_m: l,
            width_m: w,
            height_m: h,
            description,
        },
    }
}

/// The dimensions as the writers take them from the source details.
fn set_dimensions(det: &mut SourceDetails, shape: &LuminousShape, height: bool) {
    if let Some(i) = det.ies.as_mut() {
        let unit = if i.units_feet { FOOT_M } else { 1.0 };
        let (w, l, h, _) = ies_signed_2002(shape);
        i.raw_dimensions = [w / unit, l / unit, h / unit];
    }
    if let Some(l) = det.ldt.as_mut() {
        let (len, wid, h, _) = ldt_luminous_mm(shape);
        l.luminous_mm = [len, wid];
        if height {
            l.luminous_height_mm = [h; 4];
        }
    }
}

/// An EULUMDAT source's header LOR and DFF, recomputed after the intensities changed (the
/// reader checks them against the intensities).
pub(super) fn refresh_ldt_ratios(d: &mut Distribution) {
    if d.details().ldt.is_none() {
        return;
    }
    let m = metrics(d);
    let mut det = d.details().clone();
    if let Some(l) = det.ldt.as_mut() {
        let round = |x: f64| (x * 1e4).round() / 100.0;
        if let Some(lor) = m.lor {
            l.lor_percent = round(lor);
        }
        if let Some(dff) = m.dff {
            l.dff_percent = round(dff);
        }
    }
    *d = d.clone().with_details(det);
}
