//! Raw TOML structs -> a checked [`Scene`], with positions for every bad value.

use std::collections::BTreeSet;
use std::ops::Range;
use std::path::{Path, PathBuf};

use glam::DVec3;
use toml::Spanned;

use super::error::{Ctx, SceneError, pos_of};
use super::raw::{self, BuiltinKind, RawScene};
use super::{
    Chair, Grid, Loaded, Luminaire, MeshSettings, Object, Placement, Room, RoomReflectance, Scene,
    Shape, SolveSettings, Table, View,
};

/// Parse `text` (the contents of `file`), resolving paths against `base`.
pub fn parse(text: &str, base: &Path, file: &Path) -> Result<Loaded, SceneError> {
    let cx = Ctx { text, file };
    let raw: RawScene = toml::from_str(text).map_err(|e| {
        let pos = e.span().map(|s| pos_of(text, s.start));
        SceneError {
            file: file.to_path_buf(),
            pos,
            message: e.message().trim_end().to_string(),
        }
    })?;
    let mut warnings = Vec::new();
    let mut files = Vec::new();

    let room = match &raw.room {
        Some(r) => Some(room(&cx, r)?),
        None => None,
    };

    // Names: explicit names must be unique; default names are made unique in file order.
    let mut taken = BTreeSet::new();
    if room.is_some() {
        for n in ["floor", "walls", "ceiling"] {
            taken.insert(n.to_string());
        }
    }
    let mut explicit = BTreeSet::new();
    for o in &raw.objects {
        if let Some(n) = &o.get_ref().name {
            check_name(&cx, n, &mut explicit)?;
            if taken.contains(n.get_ref()) {
                return Err(cx.err(
                    n.span(),
                    format!(
                        "object name '{}' is the name of a room surface",
                        n.get_ref()
                    ),
                ));
            }
        }
    }
    taken.extend(explicit.iter().cloned());

    let mut objects = Vec::new();
    for o in &raw.objects {
        objects.push(object(&cx, o, base, &mut taken, &mut warnings, &mut files)?);
    }

    let mut lum_names = BTreeSet::new();
    for l in &raw.luminaires {
        if let Some(n) = &l.get_ref().name {
            check_name(&cx, n, &mut lum_names)?;
        }
    }
    let mut luminaires = Vec::new();
    for l in &raw.luminaires {
        luminaires.push(luminaire(&cx, l, base, &mut lum_names)?);
    }

    let mut grid_names = BTreeSet::new();
    let mut grids = Vec::new();
    for g in &raw.grids {
        check_name(&cx, &g.get_ref().name, &mut grid_names)?;
        grids.push(grid(&cx, g, room.as_ref())?);
    }

    let mut view_names = BTreeSet::new();
    let mut views = Vec::new();
    if let Some(c) = &raw.camera {
        views.push(view(&cx, c, "camera", &mut view_names)?);
    }
    for (i, v) in raw.views.iter().enumerate() {
        views.push(view(&cx, v, &format!("view-{}", i + 1), &mut view_names)?);
    }

    let mesh = mesh_settings(&cx, raw.mesh.as_ref())?;
    let solve = match &raw.solve {
        Some(s) => SolveSettings {
            stop: s.stop.as_ref().map(|v| v.get_ref().clone()),
            solver: s.solver.as_ref().map(|v| v.get_ref().clone()),
        },
        None => SolveSettings::default(),
    };

    if room.is_none() && objects.is_empty() {
        return Err(SceneError::file(
            file,
            "the scene has no surfaces: give a [room] or at least one [[object]]",
        ));
    }

    if let Some(r) = &room {
        let inside = |p: DVec3| {
            let tol = 1e-9 * r.size_m.max_element();
            p.cmpge(DVec3::splat(-tol)).all() && p.cmple(r.size_m + tol).all()
        };
        for (l, raw_l) in luminaires.iter().zip(&raw.luminaires) {
            if !inside(l.position_m) {
                warnings.push(cx.warn(
                    raw_l.get_ref().position.span(),
                    format!("luminaire '{}' is outside the room", l.name),
                ));
            }
        }
        for (v, raw_v) in views.iter().zip(raw.camera.iter().chain(&raw.views)) {
            if !inside(v.position_m) {
                warnings.push(cx.warn(
                    raw_v.get_ref().position.span(),
                    format!("view '{}' is outside the room", v.name),
                ));
            }
        }
        for (o, raw_o) in objects.iter().zip(&raw.objects) {
            if let Some((lo, hi)) = object_bounds(o)
                && (!inside(lo) || !inside(hi))
            {
                warnings.push(cx.warn(
                    raw_o.span(),
                    format!(
                        "object '{}' reaches outside the room (bounds [{:.3}, {:.3}, {:.3}] to [{:.3}, {:.3}, {:.3}])",
                        o.name, lo.x, lo.y, lo.z, hi.x, hi.y, hi.z
                    ),
                ));
            }
        }
    }

    Ok((
        Scene {
            base_dir: base.to_path_buf(),
            room,
            objects,
            luminaires,
            grids,
            views,
            mesh,
            solve,
        },
        warnings,
        files,
    ))
}

/// World-space bounding box of an object's geometry (furniture from its boxes).
fn object_bounds(o: &Object) -> Option<(DVec3, DVec3)> {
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

fn check_name(
    cx: &Ctx,
    n: &Spanned<String>,
    seen: &mut BTreeSet<String>,
) -> Result<(), SceneError> {
    let s = n.get_ref();
    if s.trim().is_empty() {
        return Err(cx.err(n.span(), "a name must not be empty"));
    }
    if !seen.insert(s.clone()) {
        return Err(cx.err(n.span(), format!("the name '{s}' is used twice")));
    }
    Ok(())
}

/// `base`, or `base-2`, `base-3`, ... whichever is free first.
fn unique_name(base: &str, taken: &mut BTreeSet<String>) -> String {
    let mut name = base.to_string();
    let mut k = 2;
    while taken.contains(&name) {
        name = format!("{base}-{k}");
        k += 1;
    }
    taken.insert(name.clone());
    name
}

fn finite3(cx: &Ctx, v: &Spanned<[f64; 3]>, what: &str) -> Result<DVec3, SceneError> {
    let a = *v.get_ref();
    if a.iter().any(|x| !x.is_finite()) {
        return Err(cx.err(v.span(), format!("{what} must be finite numbers")));
    }
    Ok(DVec3::from_array(a))
}

fn positive(cx: &Ctx, v: &Spanned<f64>, what: &str) -> Result<f64, SceneError> {
    let x = *v.get_ref();
    if !(x.is_finite() && x > 0.0) {
        return Err(cx.err(v.span(), format!("{what} must be > 0, found {x}")));
    }
    Ok(x)
}

fn opt_positive(
    cx: &Ctx,
    v: &Option<Spanned<f64>>,
    what: &str,
    default: f64,
) -> Result<f64, SceneError> {
    match v {
        Some(v) => positive(cx, v, what),
        None => Ok(default),
    }
}

fn reflectance(cx: &Ctx, span: Range<usize>, v: [f64; 3]) -> Result<[f64; 3], SceneError> {
    for x in v {
        if !(x.is_finite() && (0.0..1.0).contains(&x)) {
            return Err(cx.err(
                span,
                format!(
                    "reflectance {x} is outside [0, 1): the solve needs every reflectance below 1"
                ),
            ));
        }
    }
    Ok(v)
}

fn room(cx: &Ctx, r: &Spanned<raw::RawRoom>) -> Result<Room, SceneError> {
    let r = r.get_ref();
    let size = finite3(cx, &r.size, "room size")?;
    if size.min_element() <= 0.0 {
        return Err(cx.err(
            r.size.span(),
            format!(
                "room size must be > 0 on every axis, found [{}, {}, {}]",
                size.x, size.y, size.z
            ),
        ));
    }
    let mut refl = RoomReflectance::default();
    if let Some(s) = &r.reflectance {
        match s.get_ref() {
            raw::RawRoomReflectance::All(v) => {
                let v = reflectance(cx, s.span(), v.0)?;
                refl = RoomReflectance {
                    floor: v,
                    walls: v,
                    ceiling: v,
                };
            }
            raw::RawRoomReflectance::Faces(f) => {
                for (slot, val) in [
                    (&mut refl.floor, &f.floor),
                    (&mut refl.walls, &f.walls),
                    (&mut refl.ceiling, &f.ceiling),
                ] {
                    if let Some(v) = val {
                        *slot = reflectance(cx, v.span(), v.get_ref().0)?;
                    }
                }
            }
        }
    }
    let mut open = r
        .open
        .as_ref()
        .map(|o| o.get_ref().clone())
        .unwrap_or_default();
    open.sort();
    open.dedup();
    if open.len() == 6 {
        let s = r.open.as_ref().map(|o| o.span()).unwrap_or(r.size.span());
        return Err(cx.err(
            s,
            "a room with all six faces open has no surfaces; leave out [room]",
        ));
    }
    Ok(Room {
        size_m: size,
        reflectance: refl,
        open,
    })
}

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

fn object(
    cx: &Ctx,
    o: &Spanned<raw::RawObject>,
    base: &Path,
    taken: &mut BTreeSet<String>,
    warnings: &mut Vec<String>,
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

fn luminaire(
    cx: &Ctx,
    l: &Spanned<raw::RawLuminaire>,
    base: &Path,
    taken: &mut BTreeSet<String>,
) -> Result<Luminaire, SceneError> {
    let l = l.get_ref();
    let file = base.join(l.file.get_ref());
    if !file.is_file() {
        return Err(cx.err(
            l.file.span(),
            format!("luminaire file '{}' does not exist", file.display()),
        ));
    }
    let position_m = finite3(cx, &l.position, "position")?;
    let rotation_deg = match &l.rotation_deg {
        Some(r) => finite3(cx, r, "rotation_deg")?,
        None => DVec3::ZERO,
    };
    let flux_scale = match &l.flux_scale {
        Some(f) => {
            let x = *f.get_ref();
            if !(x.is_finite() && x >= 0.0) {
                return Err(cx.err(f.span(), format!("flux_scale must be >= 0, found {x}")));
            }
            x
        }
        None => 1.0,
    };
    let name = match &l.name {
        Some(n) => n.get_ref().clone(),
        None => {
            let stem = file
                .file_stem()
                .map(|s| s.to_string_lossy().into_owned())
                .unwrap_or_else(|| "luminaire".into());
            unique_name(&stem, taken)
        }
    };
    Ok(Luminaire {
        name,
        file,
        position_m,
        rotation_deg,
        flux_scale,
    })
}

fn unit(cx: &Ctx, v: &Spanned<[f64; 3]>, what: &str) -> Result<DVec3, SceneError> {
    let d = finite3(cx, v, what)?;
    let len = d.length();
    if !(len > 0.0 && len.is_finite()) {
        return Err(cx.err(v.span(), format!("{what} must not be the zero vector")));
    }
    Ok(d / len)
}

fn grid(cx: &Ctx, g: &Spanned<raw::RawGrid>, room: Option<&Room>) -> Result<Grid, SceneError> {
    let gspan = g.span();
    let g = g.get_ref();
    let name = g.name.get_ref().clone();
    let (origin_m, axis_u, axis_v, normal, default_size) = if let Some(h) = &g.height {
        for (k, v) in [
            ("origin", &g.origin),
            ("normal", &g.normal),
            ("axis_u", &g.axis_u),
            ("axis_v", &g.axis_v),
        ] {
            if let Some(v) = v {
                return Err(cx.err(
                    v.span(),
                    format!("grid '{name}': `{k}` cannot be combined with `height` (a height grid is horizontal over the room)"),
                ));
            }
        }
        let z = *h.get_ref();
        if !z.is_finite() {
            return Err(cx.err(h.span(), "height must be a finite number"));
        }
        if let Some(r) = room
            && !(0.0..=r.size_m.z).contains(&z)
        {
            return Err(cx.err(
                h.span(),
                format!(
                    "grid '{name}': height {z} is outside the room (0 to {})",
                    r.size_m.z
                ),
            ));
        }
        let size = room.map(|r| [r.size_m.x, r.size_m.y]);
        (DVec3::new(0.0, 0.0, z), DVec3::X, DVec3::Y, DVec3::Z, size)
    } else {
        let Some(o) = &g.origin else {
            return Err(cx.err(
                gspan,
                format!(
                    "grid '{name}' needs `height`, or `origin`, `axis_u` and `normal` or `axis_v`"
                ),
            ));
        };
        let origin = finite3(cx, o, "origin")?;
        let Some(u) = &g.axis_u else {
            return Err(cx.err(o.span(), format!("grid '{name}': `origin` needs `axis_u`")));
        };
        let u_dir = unit(cx, u, "axis_u")?;
        let (v_dir, n_dir) = match (&g.axis_v, &g.normal) {
            (None, None) => {
                return Err(cx.err(
                    u.span(),
                    format!("grid '{name}': give `normal` or `axis_v` too"),
                ));
            }
            (Some(v), n) => {
                let vd = unit(cx, v, "axis_v")?;
                if u_dir.dot(vd).abs() > 1e-9 {
                    return Err(cx.err(v.span(), "axis_v must be perpendicular to axis_u"));
                }
                let nd = u_dir.cross(vd).normalize();
                if let Some(n) = n {
                    let given = unit(cx, n, "normal")?;
                    if given.dot(nd) < 1.0 - 1e-9 {
                        return Err(cx.err(n.span(), "normal must equal axis_u x axis_v"));
                    }
                }
                (vd, nd)
            }
            (None, Some(n)) => {
                let nd = unit(cx, n, "normal")?;
                if u_dir.dot(nd).abs() > 1e-9 {
                    return Err(cx.err(n.span(), "normal must be perpendicular to axis_u"));
                }
                (nd.cross(u_dir).normalize(), nd)
            }
        };
        (origin, u_dir, v_dir, n_dir, None)
    };
    let size_m = match (&g.size, default_size) {
        (Some(s), _) => {
            let v = *s.get_ref();
            if !v.iter().all(|x| x.is_finite() && *x > 0.0) {
                return Err(cx.err(
                    s.span(),
                    format!("grid size must be > 0, found [{}, {}]", v[0], v[1]),
                ));
            }
            v
        }
        (None, Some(d)) => d,
        (None, None) => {
            return Err(cx.err(
                gspan,
                format!("grid '{name}' needs `size = [u, v]` (metres)"),
            ));
        }
    };
    let count = match (&g.count, &g.spacing) {
        (Some(c), Some(_)) => {
            return Err(cx.err(c.span(), "give `count` or `spacing`, not both"));
        }
        (Some(c), None) => {
            let v = *c.get_ref();
            if v.iter().any(|&n| !(1..=100_000).contains(&n)) {
                return Err(cx.err(
                    c.span(),
                    format!(
                        "count must be between 1 and 100000 per side, found [{}, {}]",
                        v[0], v[1]
                    ),
                ));
            }
            [v[0] as u32, v[1] as u32]
        }
        (None, Some(s)) => {
            let d = positive(cx, s, "spacing")?;
            let n = |len: f64| (len / d - 1e-9).ceil().clamp(1.0, 1e9) as u64;
            let (a, b) = (n(size_m[0]), n(size_m[1]));
            if a > 100_000 || b > 100_000 {
                return Err(cx.err(s.span(), "spacing gives more than 100000 points per side"));
            }
            [a as u32, b as u32]
        }
        (None, None) => {
            return Err(cx.err(
                gspan,
                format!("grid '{name}' needs `count = [nu, nv]` or `spacing`"),
            ));
        }
    };
    Ok(Grid {
        name,
        origin_m,
        axis_u,
        axis_v,
        normal,
        size_m,
        count,
    })
}

fn view(
    cx: &Ctx,
    v: &Spanned<raw::RawView>,
    default_name: &str,
    taken: &mut BTreeSet<String>,
) -> Result<View, SceneError> {
    let v = v.get_ref();
    let name = match &v.name {
        Some(n) => {
            check_name(cx, n, taken)?;
            n.get_ref().clone()
        }
        None => unique_name(default_name, taken),
    };
    let position_m = finite3(cx, &v.position, "position")?;
    let look_at_m = finite3(cx, &v.look_at, "look_at")?;
    let dir = look_at_m - position_m;
    if dir.length() == 0.0 {
        return Err(cx.err(v.look_at.span(), "look_at must differ from position"));
    }
    let up = match &v.up {
        Some(u) => unit(cx, u, "up")?,
        None => DVec3::Z,
    };
    if dir.normalize().cross(up).length() < 1e-9 {
        let s = v.up.as_ref().map(|u| u.span()).unwrap_or(v.look_at.span());
        return Err(cx.err(
            s,
            "up must not be parallel to the view direction (look_at - position)",
        ));
    }
    let fov_deg = match &v.fov_deg {
        Some(f) => {
            let x = *f.get_ref();
            if !(x.is_finite() && x > 0.0 && x < 180.0) {
                return Err(cx.err(f.span(), format!("fov_deg must be in (0, 180), found {x}")));
            }
            x
        }
        None => 60.0,
    };
    let size_px = match &v.size {
        Some(s) => {
            let a = *s.get_ref();
            if a.iter().any(|&n| !(1..=65_536).contains(&n)) {
                return Err(cx.err(
                    s.span(),
                    format!(
                        "image size must be 1 to 65536 pixels per side, found [{}, {}]",
                        a[0], a[1]
                    ),
                ));
            }
            [a[0] as u32, a[1] as u32]
        }
        None => [800, 600],
    };
    Ok(View {
        name,
        position_m,
        look_at_m,
        up,
        fov_deg,
        size_px,
    })
}

fn mesh_settings(cx: &Ctx, m: Option<&raw::RawMesh>) -> Result<MeshSettings, SceneError> {
    let Some(m) = m else {
        return Ok(MeshSettings::default());
    };
    let patch = opt_positive(cx, &m.patch_size, "patch_size", 0.25)?;
    let mut s = MeshSettings::with_patch_size(patch);
    if let Some(a) = &m.max_aspect {
        let x = *a.get_ref();
        if !(x.is_finite() && x >= 1.0) {
            return Err(cx.err(a.span(), format!("max_aspect must be >= 1, found {x}")));
        }
        s.max_aspect = x;
    }
    if let Some(n) = &m.max_patches {
        if *n.get_ref() < 1 {
            return Err(cx.err(n.span(), "max_patches must be at least 1"));
        }
        s.max_patches = *n.get_ref() as usize;
    }
    if let Some(t) = &m.refine_threshold {
        s.refine_threshold = positive(cx, t, "refine_threshold")?;
    }
    if let Some(t) = &m.refine_min_size {
        s.refine_min_size_m = positive(cx, t, "refine_min_size")?;
    }
    if let Some(d) = &m.refine_depth {
        let x = *d.get_ref();
        if !(0..=10).contains(&x) {
            return Err(cx.err(d.span(), format!("refine_depth must be 0 to 10, found {x}")));
        }
        s.refine_depth = x as u32;
    }
    Ok(s)
}
