//! `[[object]]` tables: placement, built-in furniture sizes, OBJ import.

use std::collections::BTreeSet;
use std::ops::Range;
use std::path::{Path, PathBuf};

use glam::DVec3;
use toml::Spanned;

use super::error::{Ctx, SceneError};
use super::raw::{self, BuiltinKind};
use super::validate::{finite3, opt_positive, reflectance, unique_name};
use super::{Chair, Object, Placement, Shape, Table};

/// World-space bounding box of an object's geometry (furniture from its boxes).
pub(super) fn object_bounds(o: &Object) -> Option<(DVec3, DVec3)> {
    let local: Vec<DVec3> = match &o.shape {
        Shape::Obj(m) => m.vertices.clone(),
        Shape::Table(t) => {
            let (w, d) = (t.top_size_m[0] / 2.0, t.top_size_m[1] / 2.0);
            corners(DVec3::new(-w, -d, 0.0), DVec3::new(w, d, t.height_m))
        }
        Shape::Chair(c) => {
            let (w, d) = (c.seat_size_m[0] / 2.0, c.seat_size_m[1] / 2.0);
            corners(
                DVec3::new(-w, -d, 0.0),
                DVec3::new(w, d, c.back_height_m.max(c.seat_height_m)),
            )
        }
    };
    let mut it = local.into_iter().map(|p| o.placement.apply(p));
    let first = it.next()?;
    Some(it.fold((first, first), |(lo, hi), p| (lo.min(p), hi.max(p))))
}

/// The eight corners of an axis-aligned box.
fn corners(lo: DVec3, hi: DVec3) -> Vec<DVec3> {
    (0..8)
        .map(|i| {
            DVec3::new(
                if i & 1 == 0 { lo.x } else { hi.x },
                if i & 2 == 0 { lo.y } else { hi.y },
                if i & 4 == 0 { lo.z } else { hi.z },
            )
        })
        .collect()
}

/// `position`, `rotation_deg` and `scale`, checked (finite; scale > 0 on every axis).
fn placement(
    cx: &Ctx,
    position: Option<&Spanned<[f64; 3]>>,
    rotation: Option<&Spanned<[f64; 3]>>,
    scale: Option<&Spanned<raw::Triple>>,
) -> Result<Placement, SceneError> {
    let position_m = match position {
        Some(p) => finite3(cx, p, "position")?,
        None => DVec3::ZERO,
    };
    let rotation_deg = match rotation {
        Some(r) => finite3(cx, r, "rotation_deg")?,
        None => DVec3::ZERO,
    };
    let scale = match scale {
        Some(s) => {
            let v = DVec3::from_array(s.get_ref().0);
            if !(v.is_finite() && v.min_element() > 0.0) {
                return Err(cx.err(
                    s.span(),
                    format!(
                        "scale must be > 0 on every axis, found [{}, {}, {}]",
                        v.x, v.y, v.z
                    ),
                ));
            }
            v
        }
        None => DVec3::ONE,
    };
    Ok(Placement {
        position_m,
        rotation_deg,
        scale,
    })
}

/// One `[[object]]`: its kind, the keys that kind allows, placement, reflectance, name;
/// OBJ files are read here.
pub(super) fn object(
    cx: &Ctx,
    o: &Spanned<raw::RawObject>,
    base: &Path,
    taken: &mut BTreeSet<String>,
    warnings: &mut Vec<super::SceneWarning>,
    files: &mut Vec<PathBuf>,
) -> Result<Object, SceneError> {
    let span = o.span();
    let o = o.get_ref();
    let placement = placement(
        cx,
        o.position.as_ref(),
        o.rotation_deg.as_ref(),
        o.scale.as_ref(),
    )?;
    let refl = match &o.reflectance {
        Some(r) => Some(reflectance(cx, r.span(), r.get_ref().0)?),
        None => None,
    };
    let table_keys: [(&str, Option<Range<usize>>); 4] = [
        ("top_size", o.top_size.as_ref().map(|v| v.span())),
        ("top_thickness", o.top_thickness.as_ref().map(|v| v.span())),
        ("height", o.height.as_ref().map(|v| v.span())),
        ("leg_inset", o.leg_inset.as_ref().map(|v| v.span())),
    ];
    let chair_keys: [(&str, Option<Range<usize>>); 5] = [
        ("seat_size", o.seat_size.as_ref().map(|v| v.span())),
        ("seat_height", o.seat_height.as_ref().map(|v| v.span())),
        (
            "seat_thickness",
            o.seat_thickness.as_ref().map(|v| v.span()),
        ),
        ("back_height", o.back_height.as_ref().map(|v| v.span())),
        (
            "back_thickness",
            o.back_thickness.as_ref().map(|v| v.span()),
        ),
    ];
    let reject = |keys: &[(&str, Option<Range<usize>>)], kind: &str| -> Result<(), SceneError> {
        for (k, s) in keys {
            if let Some(s) = s {
                return Err(cx.err(s.clone(), format!("key '{k}' does not apply to {kind}")));
            }
        }
        Ok(())
    };

    let (shape, default_name) = match (&o.builtin, &o.obj) {
        (Some(_), Some(p)) => {
            return Err(cx.err(
                p.span(),
                "an object has either `builtin` or `obj`, not both",
            ));
        }
        (None, None) => {
            return Err(cx.err(
                span,
                "an [[object]] needs `builtin = \"table\"`, `builtin = \"chair\"` or `obj = \"file.obj\"`",
            ));
        }
        (Some(b), None) => match b.get_ref() {
            BuiltinKind::Table => {
                reject(&chair_keys, "builtin = \"table\"")?;
                (
                    Shape::Table(table(cx, o, span.clone())?),
                    "table".to_string(),
                )
            }
            BuiltinKind::Chair => {
                reject(&table_keys, "builtin = \"chair\"")?;
                (
                    Shape::Chair(chair(cx, o, span.clone())?),
                    "chair".to_string(),
                )
            }
        },
        (None, Some(p)) => {
            reject(&table_keys, "an OBJ object")?;
            reject(&chair_keys, "an OBJ object")?;
            if let Some(l) = &o.leg_size {
                return Err(cx.err(l.span(), "key 'leg_size' does not apply to an OBJ object"));
            }
            let path = base.join(p.get_ref());
            let model = super::obj::load(&path, refl.is_none(), warnings, files)?;
            let stem = path
                .file_stem()
                .map(|s| s.to_string_lossy().into_owned())
                .filter(|s| !s.is_empty())
                .unwrap_or_else(|| "obj".into());
            (Shape::Obj(model), stem)
        }
    };
    let two_sided = match &o.two_sided {
        Some(t) if !matches!(shape, Shape::Obj(_)) => {
            return Err(cx.err(
                t.span(),
                "key 'two_sided' applies to OBJ objects only (built-ins are closed boxes)",
            ));
        }
        Some(t) => *t.get_ref(),
        None => false,
    };
    let name = match &o.name {
        Some(n) => n.get_ref().clone(),
        None => unique_name(&default_name, taken),
    };
    Ok(Object {
        name,
        shape,
        placement,
        reflectance: refl,
        two_sided,
    })
}

/// A size given as one number or `[a, b]`, both > 0.
fn pair(
    cx: &Ctx,
    v: &Option<Spanned<raw::Pair>>,
    what: &str,
    default: [f64; 2],
) -> Result<[f64; 2], SceneError> {
    match v {
        Some(s) => {
            let p = s.get_ref().0;
            if !p.iter().all(|x| x.is_finite() && *x > 0.0) {
                return Err(cx.err(
                    s.span(),
                    format!("{what} must be > 0, found [{}, {}]", p[0], p[1]),
                ));
            }
            Ok(p)
        }
        None => Ok(default),
    }
}

/// A built-in table's sizes, defaults filled in, checked to make a table (legs fit).
fn table(cx: &Ctx, o: &raw::RawObject, whole: Range<usize>) -> Result<Table, SceneError> {
    let d = Table::default();
    let t = Table {
        top_size_m: pair(cx, &o.top_size, "top_size", d.top_size_m)?,
        top_thickness_m: opt_positive(cx, &o.top_thickness, "top_thickness", d.top_thickness_m)?,
        height_m: opt_positive(cx, &o.height, "height", d.height_m)?,
        leg_size_m: opt_positive(cx, &o.leg_size, "leg_size", d.leg_size_m)?,
        leg_inset_m: match &o.leg_inset {
            Some(v) if !(v.get_ref().is_finite() && *v.get_ref() >= 0.0) => {
                return Err(cx.err(
                    v.span(),
                    format!("leg_inset must be >= 0, found {}", v.get_ref()),
                ));
            }
            Some(v) => *v.get_ref(),
            None => d.leg_inset_m,
        },
    };
    let here = |k: &Option<Spanned<f64>>| k.as_ref().map(|v| v.span()).unwrap_or(whole.clone());
    if t.top_thickness_m >= t.height_m {
        return Err(cx.err(
            here(&o.top_thickness),
            format!(
                "top_thickness {} must be below the height {}",
                t.top_thickness_m, t.height_m
            ),
        ));
    }
    let room_x = t.top_size_m[0] - 2.0 * t.leg_inset_m;
    let room_y = t.top_size_m[1] - 2.0 * t.leg_inset_m;
    if 2.0 * t.leg_size_m > room_x || 2.0 * t.leg_size_m > room_y {
        let s = o
            .leg_size
            .as_ref()
            .map(|v| v.span())
            .or(o.leg_inset.as_ref().map(|v| v.span()))
            .or(o.top_size.as_ref().map(|v| v.span()))
            .unwrap_or(whole.clone());
        return Err(cx.err(
            s,
            "the legs (leg_size, leg_inset) do not fit under the top (top_size)",
        ));
    }
    Ok(t)
}

/// A built-in chair's sizes, defaults filled in, checked to make a chair.
fn chair(cx: &Ctx, o: &raw::RawObject, whole: Range<usize>) -> Result<Chair, SceneError> {
    let d = Chair::default();
    let c = Chair {
        seat_size_m: pair(cx, &o.seat_size, "seat_size", d.seat_size_m)?,
        seat_height_m: opt_positive(cx, &o.seat_height, "seat_height", d.seat_height_m)?,
        seat_thickness_m: opt_positive(
            cx,
            &o.seat_thickness,
            "seat_thickness",
            d.seat_thickness_m,
        )?,
        leg_size_m: opt_positive(cx, &o.leg_size, "leg_size", d.leg_size_m)?,
        back_height_m: opt_positive(cx, &o.back_height, "back_height", d.back_height_m)?,
        back_thickness_m: opt_positive(
            cx,
            &o.back_thickness,
            "back_thickness",
            d.back_thickness_m,
        )?,
    };
    let sp = |k: &Option<Spanned<f64>>| k.as_ref().map(|v| v.span()).unwrap_or(whole.clone());
    if c.seat_thickness_m >= c.seat_height_m {
        return Err(cx.err(
            sp(&o.seat_thickness),
            format!(
                "seat_thickness {} must be below seat_height {}",
                c.seat_thickness_m, c.seat_height_m
            ),
        ));
    }
    if c.back_height_m <= c.seat_height_m {
        return Err(cx.err(
            o.back_height
                .as_ref()
                .or(o.seat_height.as_ref())
                .map(|v| v.span())
                .unwrap_or(whole.clone()),
            format!(
                "back_height {} must be above seat_height {}",
                c.back_height_m, c.seat_height_m
            ),
        ));
    }
    if 2.0 * c.leg_size_m > c.seat_size_m[0].min(c.seat_size_m[1]) {
        return Err(cx.err(
            sp(&o.leg_size),
            "the legs (leg_size) do not fit under the seat",
        ));
    }
    if c.back_thickness_m > c.seat_size_m[1] {
        return Err(cx.err(
            sp(&o.back_thickness),
            "back_thickness is deeper than the seat",
        ));
    }
    Ok(c)
}
