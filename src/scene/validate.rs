//! Raw TOML structs -> a checked [`Scene`], with positions for every bad value: the
//! top level, names, the room, luminaires, `[mesh]`; objects in `objects.rs`, grids and
//! views in `planes.rs`.

use std::collections::BTreeSet;
use std::ops::Range;
use std::path::Path;

use glam::DVec3;
use toml::Spanned;

use super::error::{Ctx, SceneError, pos_of};
use super::raw::{self, RawScene};
use super::{Loaded, Luminaire, MeshSettings, Room, RoomReflectance, Scene, SolveSettings};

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
        objects.push(super::objects::object(
            &cx,
            o,
            base,
            &mut taken,
            &mut warnings,
            &mut files,
        )?);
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
        grids.push(super::planes::grid(&cx, g, room.as_ref())?);
    }

    let mut view_names = BTreeSet::new();
    let mut views = Vec::new();
    if let Some(c) = &raw.camera {
        views.push(super::planes::view(&cx, c, "camera", &mut view_names)?);
    }
    for (i, v) in raw.views.iter().enumerate() {
        views.push(super::planes::view(
            &cx,
            v,
            &format!("view-{}", i + 1),
            &mut view_names,
        )?);
    }

    let mesh = mesh_settings(&cx, raw.mesh.as_ref())?;
    let solve = match &raw.solve {
        Some(s) => SolveSettings {
            stop: s.stop.as_ref().map(|v| v.get_ref().clone()),
            solver: s.solver.as_ref().map(|v| v.get_ref().clone()),
            stop_pos: s.stop.as_ref().map(|v| pos_of(text, v.span().start)),
            solver_pos: s.solver.as_ref().map(|v| pos_of(text, v.span().start)),
            tolerance: s
                .tolerance
                .as_ref()
                .map(|v| (*v.get_ref(), pos_of(text, v.span().start))),
            direct_tolerance: s
                .direct_tolerance
                .as_ref()
                .map(|v| (*v.get_ref(), pos_of(text, v.span().start))),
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
            if let Some((lo, hi)) = super::objects::object_bounds(o)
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

/// An explicit name: not empty, not seen before.
pub(super) fn check_name(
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
pub(super) fn unique_name(base: &str, taken: &mut BTreeSet<String>) -> String {
    let mut name = base.to_string();
    let mut k = 2;
    while taken.contains(&name) {
        name = format!("{base}-{k}");
        k += 1;
    }
    taken.insert(name.clone());
    name
}

/// Three finite numbers.
pub(super) fn finite3(cx: &Ctx, v: &Spanned<[f64; 3]>, what: &str) -> Result<DVec3, SceneError> {
    let a = *v.get_ref();
    if a.iter().any(|x| !x.is_finite()) {
        return Err(cx.err(v.span(), format!("{what} must be finite numbers")));
    }
    Ok(DVec3::from_array(a))
}

/// A finite number > 0.
pub(super) fn positive(cx: &Ctx, v: &Spanned<f64>, what: &str) -> Result<f64, SceneError> {
    let x = *v.get_ref();
    if !(x.is_finite() && x > 0.0) {
        return Err(cx.err(v.span(), format!("{what} must be > 0, found {x}")));
    }
    Ok(x)
}

/// A finite number > 0, or the default when absent.
pub(super) fn opt_positive(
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

/// Each channel finite and in [0, 1).
pub(super) fn reflectance(
    cx: &Ctx,
    span: Range<usize>,
    v: [f64; 3],
) -> Result<[f64; 3], SceneError> {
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

/// `[room]`: size, reflectances, openings.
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

/// One `[[luminaire]]`: the file must exist; the name defaults to its stem.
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

/// `[mesh]`, defaults filled in.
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
