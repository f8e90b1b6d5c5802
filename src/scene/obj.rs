//! OBJ and MTL import through tobj, with positions in errors.
//!
//! tobj's errors carry no line number, so this module (1) checks every `f` line's indices
//! itself before handing the text to tobj, which gives out-of-range indices a line and
//! column, and (2) feeds tobj from an in-memory reader whose position shows which line it
//! stopped on. Polygons are kept as written (`triangulate: false`): the mesher keeps planar
//! convex quads as quads, splits non-planar ones and triangulates larger polygons by ear
//! clipping, where tobj's own triangulation would be a fan (wrong for concave polygons).
//! Material errors, which tobj returns as a separate nested result, are errors here too.

use std::cell::RefCell;
use std::io::{self, BufRead, Read};
use std::path::{Path, PathBuf};

use glam::DVec3;

use super::error::{Pos, SceneError, SceneWarning};
use super::{ObjFace, ObjMaterial, ObjModel};

/// An in-memory reader that remembers how far the consumer got.
struct Tracked<'a> {
    data: &'a [u8],
    pos: usize,
}

impl Read for Tracked<'_> {
    fn read(&mut self, buf: &mut [u8]) -> io::Result<usize> {
        let n = buf.len().min(self.data.len() - self.pos);
        buf[..n].copy_from_slice(&self.data[self.pos..self.pos + n]);
        self.pos += n;
        Ok(n)
    }
}

impl BufRead for Tracked<'_> {
    fn fill_buf(&mut self) -> io::Result<&[u8]> {
        Ok(&self.data[self.pos..])
    }
    fn consume(&mut self, amt: usize) {
        self.pos = (self.pos + amt).min(self.data.len());
    }
}

impl Tracked<'_> {
    /// The 1-based line of the last line consumed (the one a line-by-line parser failed on).
    fn line(&self) -> u32 {
        let done = &self.data[..self.pos];
        let nl = done.iter().filter(|&&b| b == b'\n').count() as u32;
        if done.last() == Some(&b'\n') {
            nl.max(1)
        } else {
            nl + 1
        }
    }
}

/// Read an OBJ file and its MTL libraries. `uses_kd`: the object has no reflectance
/// override, so the Kd of every material a face uses must be a valid reflectance.
pub fn load(
    path: &Path,
    uses_kd: bool,
    warnings: &mut Vec<SceneWarning>,
    files: &mut Vec<PathBuf>,
) -> Result<ObjModel, SceneError> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| SceneError::file(path, format!("cannot read the OBJ file: {e}")))?;
    files.push(path.to_path_buf());
    prescan(path, &text)?;

    let dir = path.parent().map(Path::to_path_buf).unwrap_or_default();
    // (path, text or read error) of every MTL file tobj asked for, in order.
    let mtls: RefCell<Vec<(PathBuf, Result<String, String>)>> = RefCell::new(Vec::new());
    let mtl_errors: RefCell<Vec<SceneError>> = RefCell::new(Vec::new());
    let opts = tobj::LoadOptions {
        triangulate: false,
        single_index: false,
        ignore_points: true,
        ignore_lines: true,
    };
    let mut reader = Tracked {
        data: text.as_bytes(),
        pos: 0,
    };
    let result = tobj::load_obj_buf(&mut reader, &opts, |p| {
        let mp = dir.join(p);
        match std::fs::read_to_string(&mp) {
            Ok(t) => {
                let mut r = Tracked {
                    data: t.as_bytes(),
                    pos: 0,
                };
                let res = tobj::load_mtl_buf(&mut r);
                if let Err(e) = &res {
                    mtl_errors.borrow_mut().push(SceneError::at(
                        &mp,
                        Pos::new(r.line(), 1),
                        format!("cannot read material library: {e}"),
                    ));
                }
                mtls.borrow_mut().push((mp, Ok(t)));
                res
            }
            Err(e) => {
                mtls.borrow_mut().push((mp, Err(e.to_string())));
                Err(tobj::LoadError::OpenFileFailed)
            }
        }
    });
    let (models, materials) = result.map_err(|e| {
        SceneError::at(
            path,
            Pos::new(reader.line(), 1),
            format!("cannot read the OBJ file: {e}"),
        )
    })?;
    if let Some(e) = mtl_errors.into_inner().into_iter().next() {
        return Err(e);
    }
    let mtls = mtls.into_inner();
    for (p, t) in &mtls {
        match t {
            Ok(_) => files.push(p.clone()),
            Err(e) => warnings.push(SceneWarning {
                file: path.to_path_buf(),
                pos: None,
                message: format!(
                    "material library {} cannot be read ({e}); its faces use the object's reflectance",
                    p.display()
                ),
            }),
        }
    }
    let materials: Vec<ObjMaterial> = match materials {
        Ok(ms) => ms
            .into_iter()
            .map(|m| ObjMaterial {
                name: m.name,
                kd: m.diffuse,
            })
            .collect(),
        Err(_) => Vec::new(),
    };

    let mut vertices = Vec::new();
    let mut faces = Vec::new();
    let mut groups = Vec::new();
    let mut used = vec![false; materials.len()];
    for (gi, model) in models.iter().enumerate() {
        let m = &model.mesh;
        let base = vertices.len() as u32;
        for p in m.positions.chunks_exact(3) {
            vertices.push(DVec3::new(p[0], p[1], p[2]));
        }
        groups.push(model.name.clone());
        let material = m
            .material_id
            .filter(|&id| id < materials.len())
            .map(|id| id as u32);
        if let Some(id) = material {
            used[id as usize] = true;
        }
        let mut start = 0usize;
        let arities: Vec<u32> = if m.face_arities.is_empty() {
            vec![3; m.indices.len() / 3]
        } else {
            m.face_arities.clone()
        };
        for (fi, &n) in arities.iter().enumerate() {
            let idx = &m.indices[start..start + n as usize];
            start += n as usize;
            faces.push(ObjFace {
                corners: idx.iter().map(|&i| base + i).collect(),
                material,
                group: gi as u32,
                index_in_group: fi as u32,
            });
        }
    }
    if faces.is_empty() {
        warnings.push(SceneWarning {
            file: path.to_path_buf(),
            pos: None,
            message: "the OBJ file has no faces".into(),
        });
    }
    if uses_kd {
        for (i, m) in materials.iter().enumerate() {
            let Some(kd) = m.kd else { continue };
            if used[i] && !kd.iter().all(|x| x.is_finite() && (0.0..1.0).contains(x)) {
                let (file, pos) = kd_place(&mtls, &m.name).unwrap_or((path.to_path_buf(), None));
                return Err(SceneError {
                    file,
                    pos,
                    message: format!(
                        "material '{}' has Kd [{}, {}, {}]: a reflectance must lie in [0, 1) for the solve; give the object a `reflectance` to override",
                        m.name, kd[0], kd[1], kd[2]
                    ),
                });
            }
        }
    }
    Ok(ObjModel {
        path: path.to_path_buf(),
        vertices,
        faces,
        materials,
        groups,
    })
}

/// The MTL file and line of material `name`'s `Kd` statement.
fn kd_place(
    mtls: &[(PathBuf, Result<String, String>)],
    name: &str,
) -> Option<(PathBuf, Option<Pos>)> {
    for (p, t) in mtls {
        let Ok(t) = t else { continue };
        let mut inside = false;
        for (i, line) in t.lines().enumerate() {
            let mut w = line.split_whitespace();
            match w.next() {
                Some("newmtl") => inside = w.next() == Some(name),
                Some("Kd") if inside => {
                    let col = line.find("Kd").unwrap_or(0) as u32 + 1;
                    return Some((p.clone(), Some(Pos::new(i as u32 + 1, col))));
                }
                _ => {}
            }
        }
    }
    None
}

/// Check every face's vertex, texture and normal indices against what precedes it, so an
/// out-of-range index is reported with its line and column.
fn prescan(path: &Path, text: &str) -> Result<(), SceneError> {
    let (mut nv, mut nt, mut nn) = (0i64, 0i64, 0i64);
    for (li, raw_line) in text.lines().enumerate() {
        let line = raw_line.split('#').next().unwrap_or("");
        let mut toks = tokens(line);
        let Some((_, kw)) = toks.next() else { continue };
        match kw {
            "v" | "vt" | "vn" => {
                check_coordinates(path, li as u32 + 1, raw_line, kw, toks)?;
                match kw {
                    "v" => nv += 1,
                    "vt" => nt += 1,
                    _ => nn += 1,
                }
            }
            "f" => {
                let mut count = 0;
                for (off, tok) in toks {
                    count += 1;
                    let col = raw_line[..off].chars().count() as u32 + 1;
                    let at = |msg: String| SceneError::at(path, Pos::new(li as u32 + 1, col), msg);
                    for (k, part) in tok.split('/').enumerate() {
                        if part.is_empty() && k > 0 {
                            continue;
                        }
                        let (what, whats, n) = match k {
                            0 => ("vertex", "vertices", nv),
                            1 => ("texture coordinate", "texture coordinates", nt),
                            2 => ("normal", "normals", nn),
                            _ => return Err(at(format!("bad face corner '{tok}'"))),
                        };
                        let i: i64 = part.parse().map_err(|_| {
                            at(format!("bad face corner '{tok}': '{part}' is not an index"))
                        })?;
                        let ok = if i > 0 { i <= n } else { i < 0 && -i <= n };
                        if !ok {
                            return Err(at(format!(
                                "face {what} index {i} is out of range (the file has {n} {whats} before this line)"
                            )));
                        }
                    }
                }
                if count < 3 {
                    return Err(SceneError::at(
                        path,
                        Pos::new(li as u32 + 1, 1),
                        format!("a face needs at least 3 corners, this one has {count}"),
                    ));
                }
            }
            _ => {}
        }
    }
    Ok(())
}

/// The numbers of a `v`, `vt` or `vn` line must be finite: a NaN vertex makes its faces
/// vanish from every ray test, and light leaks out of a closed room through them.
fn check_coordinates<'a>(
    path: &Path,
    line_no: u32,
    raw_line: &str,
    kw: &str,
    toks: impl Iterator<Item = (usize, &'a str)>,
) -> Result<(), SceneError> {
    let what = match kw {
        "v" => "vertex coordinate",
        "vt" => "texture coordinate",
        _ => "normal coordinate",
    };
    for (off, tok) in toks {
        let finite = tok.parse::<f64>().is_ok_and(f64::is_finite);
        if !finite {
            let col = raw_line[..off].chars().count() as u32 + 1;
            return Err(SceneError::at(
                path,
                Pos::new(line_no, col),
                format!("{what} '{tok}' is not a finite number"),
            ));
        }
    }
    Ok(())
}

/// Whitespace-separated tokens with their byte offsets.
fn tokens(line: &str) -> impl Iterator<Item = (usize, &str)> {
    line.split_whitespace()
        .map(move |t| (t.as_ptr() as usize - line.as_ptr() as usize, t))
}
