//! A [`Distribution`] as a Radiance luminaire: `NAME.rad` (the emitting geometry with a
//! `brightdata` modifier) and `NAME.dat` (the intensities), in the formats ies2rad writes
//! (Radiance 5.x: `NAME.rad`, `NAME.dat`, `NAME%.dat` for TILT), with three changes
//! that make Radiance see what candela sees:
//!
//! * **A full-circle `.dat` read through `src_phi`.** ies2rad reads 90-270 files through
//!   `src_phi2+90 ... -rz -90`, which renders them mirrored front to back. Here the
//!   symmetry is always expanded to C 0..360 ([`Distribution::expanded_planes`]), so one
//!   angle function serves every file and none is mirrored.
//! * **Thin openings are flat.** For a cylinder or box whose height is below
//!   [`THIN_RATIO`] of its width, rtrace warns "source aspect too small" and drops the
//!   sides from the direct calculation (9-20 % too little light under a thin cylinder);
//!   such openings are written as flat polygons with `flatcorr`, which divides by the
//!   cosine and so gives the full intensity in every direction but the horizontal.
//! * **The lamp colour is explicit** (`3 1 1 1` unless asked otherwise): no lamp table.
//!
//! TILT data go to a third file, `NAME%.dat` (the name ies2rad's code uses; its man page
//! says `+.dat`), read through `tilt.cal` by a `brightdata` pattern that modifies the
//! distribution, as ies2rad writes it: Radiance then scales the lamp output by the factor
//! at the tilt the luminaire is placed with (`xform -rx/-ry`).
//!
//! Frame: candela's luminaire frame is Radiance's (C0 along +x, C90 along +y, gamma 0
//! along -z). `source.cal` measures `src_theta` from -z and `src_phi` from +x toward +y
//! for the emitted direction, which are gamma and C, so `xform -rx -ry -rz -t` places the
//! luminaire as a scene's `rotation_deg` and `position` do.
//!
//! Values are W/sr: cd / [`WHITE_EFFICACY`], as ies2rad writes them; `rtrace -I` then gives
//! W/m^2 and lux = 179 x (0.265 R + 0.670 G + 0.065 B).

use std::f64::consts::PI;
use std::fmt::Write as _;

use crate::photometry::{Distribution, LuminousShape, Tilt};
use crate::util::shortest as num;

/// Radiance's luminous efficacy of "white" light, lm/W (`WHTEFFICACY`).
pub const WHITE_EFFICACY: f64 = 179.0;

/// A box or cylinder lower than this fraction of its width is written flat. rtrace drops
/// the sides of a cylinder as low as 0.11 of its diameter (cu-calc__4, 0.035 / 0.3175 m,
/// 3-17 % low; the demo room's 0.059 / 0.53 m, 20 % low), so "thin" reaches well past the
/// 10 % first proposed.
pub const THIN_RATIO: f64 = 0.5;

/// Radius of the sphere standing for a point source, m (ies2rad's 1 mm minimum size).
pub const POINT_RADIUS_M: f64 = 0.0005;

/// Corners of the polygon standing for an elliptic opening.
const ELLIPSE_CORNERS: usize = 32;

/// How to write a luminaire.
#[derive(Debug, Clone, PartialEq)]
pub struct LuminaireOptions {
    /// Write a 1 mm sphere whatever the file's opening (Radiance's openings are black to
    /// interreflected light; a point keeps comparisons free of that).
    pub point_source: bool,
    /// Multiplier on every intensity (a scene's `flux_scale`).
    pub multiplier: f64,
    /// Lamp colour (r, g, b) of the `light` material; (1, 1, 1) is white.
    pub colour: [f64; 3],
    /// How the `.rad` names the data file (default: `NAME.dat`, found through RAYPATH).
    pub dat_path: Option<String>,
    /// How the `.rad` names the tilt data file (default: `NAME%.dat`).
    pub tilt_path: Option<String>,
    /// Write the file's TILT data; `false` when the caller has put the factor at the
    /// placed tilt into `multiplier` (a scene export).
    pub tilt: bool,
}

impl Default for LuminaireOptions {
    fn default() -> Self {
        LuminaireOptions {
            point_source: false,
            multiplier: 1.0,
            colour: [1.0; 3],
            dat_path: None,
            tilt_path: None,
            tilt: true,
        }
    }
}

/// The two files of a Radiance luminaire.
#[derive(Debug, Clone, PartialEq)]
pub struct RadLuminaire {
    /// The identifier prefix used inside the files.
    pub name: String,
    /// `NAME.rad`: modifier, light material and geometry.
    pub rad: String,
    /// `NAME.dat`: the full-circle intensity table, W/sr.
    pub dat: String,
    /// `NAME%.dat`: the tilt factors against the tilt angle, when the file has TILT data.
    pub tilt_dat: Option<String>,
    /// What does not carry over (TILT data left out, an ellipsoid written as a sphere).
    pub notes: Vec<String>,
}

/// A Radiance identifier made of `name`: whitespace and quotes become `_`.
pub fn identifier(name: &str) -> String {
    let s: String = name
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || matches!(c, '_' | '-' | '.') {
                c
            } else {
                '_'
            }
        })
        .collect();
    if s.is_empty() { "lum".into() } else { s }
}

/// Write `d` as a Radiance luminaire named `name` (see the module doc).
pub fn to_rad(d: &Distribution, name: &str, opts: &LuminaireOptions) -> RadLuminaire {
    let name = identifier(name);
    let (gammas, planes) = full_table(d);
    let dat = dat_text(&gammas, &planes, opts.multiplier / WHITE_EFFICACY);
    let (down, up) = hemispheres(&gammas, &planes);
    let shape = if opts.point_source {
        LuminousShape::Point
    } else {
        d.luminaire().luminous_shape.clone()
    };
    let mut notes = Vec::new();
    let tilt = match &d.details().tilt {
        Some(t) if opts.tilt => Some(t),
        Some(_) => {
            notes
                .push("TILT data is not written: the luminaire emits as measured, untilted".into());
            None
        }
        None => None,
    };
    let geometry = geometry(&shape, &name, down, up, &mut notes);
    let dat_path = opts
        .dat_path
        .clone()
        .unwrap_or_else(|| format!("{name}.dat"));
    let mut rad = String::new();
    let title: Vec<&str> = d.luminaire().name.split_whitespace().collect();
    let _ = writeln!(rad, "# candela: Radiance luminaire for {}", title.join(" "));
    let _ = writeln!(
        rad,
        "# frame: C0 along +x, C90 along +y, gamma 0 along -z (place it with xform)"
    );
    let _ = writeln!(rad, "# opening written as: {}", geometry.describe);
    for n in &notes {
        let _ = writeln!(rad, "# note: {n}");
    }
    let mut modifier = "void".to_string();
    let tilt_dat = tilt.map(|t| {
        let path = opts
            .tilt_path
            .clone()
            .unwrap_or_else(|| format!("{name}%.dat"));
        let _ = writeln!(rad, "void brightdata {name}_tilt");
        let _ = writeln!(rad, "{}\n0\n0\n", tilt_function(t, &path));
        modifier = format!("{name}_tilt");
        tilt_text(t)
    });
    let _ = writeln!(rad, "{modifier} brightdata {name}_dist");
    let _ = writeln!(
        rad,
        "5 {} {dat_path} source.cal src_phi src_theta",
        geometry.function
    );
    let _ = writeln!(rad, "0");
    let args: Vec<String> = geometry.real_args.iter().map(|x| num(*x)).collect();
    let _ = writeln!(rad, "{} {}", args.len(), args.join(" "));
    let _ = writeln!(rad, "\n{name}_dist light {name}_light\n0\n0");
    let [r, g, b] = opts.colour;
    let _ = writeln!(rad, "3 {} {} {}", num(r), num(g), num(b));
    for surface in &geometry.surfaces {
        let _ = writeln!(rad, "\n{name}_light {surface}");
    }
    RadLuminaire {
        name,
        rad,
        dat,
        tilt_dat,
        notes,
    }
}

/// The string arguments of the tilt pattern, as ies2rad writes them: geometry 1 (lamp
/// vertical) reads the angle of the luminaire's axis from the vertical (`tilt_ang`),
/// 2 and 3 (lamp horizontal) the angle about the lamp's axis (`tilt_xang`), turned a
/// quarter for 2, whose lamp stays horizontal. Tables that stop at 90 degrees are read
/// through the `2` variants, which fold larger angles back.
fn tilt_function(t: &Tilt, path: &str) -> String {
    let folded = t.angles_deg.iter().all(|a| *a <= 90.0 + 1e-9);
    let suffix = if folded { "2" } else { "" };
    match t.lamp_geometry {
        1 => format!("4 noop {path} tilt.cal tilt_ang{suffix}"),
        2 => format!("6 noop {path} tilt.cal tilt_xang{suffix} -rz 90"),
        _ => format!("4 noop {path} tilt.cal tilt_xang{suffix}"),
    }
}

/// The tilt `.dat`: one dimension (the angles), then the factors.
fn tilt_text(t: &Tilt) -> String {
    let mut s = String::from("1\n");
    s.push_str(&axis(&t.angles_deg));
    let vals: Vec<String> = t.factors.iter().map(|v| num(*v)).collect();
    for chunk in vals.chunks(6) {
        s.push_str(&chunk.join(" "));
        s.push('\n');
    }
    s
}

/// The gamma angles (padded with dark angles so that Radiance, which holds the end values
/// outside a table, sees candela's "dark outside the measured range") and the full circle
/// of planes, one row per plane over those angles.
fn full_table(d: &Distribution) -> (Vec<f64>, Vec<(f64, Vec<f64>)>) {
    let g = d.gamma_deg();
    let step = 1e-3;
    let mut gammas = Vec::with_capacity(g.len() + 4);
    let (first, last) = (g[0], g[g.len() - 1]);
    if first > 0.0 {
        gammas.push(0.0);
        if first - step > 0.0 {
            gammas.push(first - step);
        }
    }
    gammas.extend_from_slice(g);
    if last < 180.0 {
        if last + step < 180.0 {
            gammas.push(last + step);
        }
        gammas.push(180.0);
    }
    let planes = d
        .expanded_planes()
        .into_iter()
        .map(|(c, row)| {
            let full = gammas
                .iter()
                .map(|&x| match g.iter().position(|&y| y == x) {
                    Some(j) => row[j],
                    None => 0.0,
                })
                .collect();
            (c, full)
        })
        .collect();
    (gammas, planes)
}

/// Whether any light goes below / above the horizontal.
fn hemispheres(gammas: &[f64], planes: &[(f64, Vec<f64>)]) -> (bool, bool) {
    let lit = |pred: &dyn Fn(f64) -> bool| {
        planes.iter().any(|(_, row)| {
            row.iter()
                .zip(gammas)
                .any(|(v, &gamma)| *v > 0.0 && pred(gamma))
        })
    };
    (lit(&|g| g < 90.0), lit(&|g| g > 90.0))
}

/// One axis of a `.dat` header: `first last count` when evenly spaced, else `0 0 count`
/// and the list.
fn axis(values: &[f64]) -> String {
    let n = values.len();
    let even = n >= 2 && {
        let step = (values[n - 1] - values[0]) / (n - 1) as f64;
        values
            .iter()
            .enumerate()
            .all(|(i, v)| (v - (values[0] + step * i as f64)).abs() <= 1e-9)
    };
    if even {
        format!("{} {} {n}\n", num(values[0]), num(values[n - 1]))
    } else {
        let list: Vec<String> = values.iter().map(|v| num(*v)).collect();
        format!("0 0 {n}\n{}\n", list.join(" "))
    }
}

/// The `.dat` text: 2 dimensions, C then gamma, values with gamma fastest.
fn dat_text(gammas: &[f64], planes: &[(f64, Vec<f64>)], scale: f64) -> String {
    let cs: Vec<f64> = planes.iter().map(|p| p.0).collect();
    let mut s = String::from("2\n");
    s.push_str(&axis(&cs));
    s.push_str(&axis(gammas));
    for (_, row) in planes {
        for chunk in row.chunks(6) {
            let vals: Vec<String> = chunk.iter().map(|v| format!("{:.9e}", v * scale)).collect();
            s.push_str(&vals.join(" "));
            s.push('\n');
        }
    }
    s
}

/// The emitting geometry and the `brightdata` function that fits it.
struct Geometry {
    function: &'static str,
    real_args: Vec<f64>,
    /// `type id\n0\n0\nN args...` bodies, the modifier prepended by the caller.
    surfaces: Vec<String>,
    describe: String,
}

fn polygon(id: &str, pts: &[[f64; 3]]) -> String {
    let coords: Vec<String> = pts
        .iter()
        .map(|p| format!("{} {} {}", num(p[0]), num(p[1]), num(p[2])))
        .collect();
    format!(
        "polygon {id}\n0\n0\n{}\n  {}",
        3 * pts.len(),
        coords.join("\n  ")
    )
}

/// An elliptic outline in the plane z = `z`, counter-clockwise seen from +z when `up`.
fn ellipse(l: f64, w: f64, z: f64, up: bool) -> Vec<[f64; 3]> {
    let mut pts: Vec<[f64; 3]> = (0..ELLIPSE_CORNERS)
        .map(|k| {
            let t = 2.0 * PI * k as f64 / ELLIPSE_CORNERS as f64;
            [0.5 * l * t.cos(), 0.5 * w * t.sin(), z]
        })
        .collect();
    if !up {
        pts.reverse();
    }
    pts
}

/// A rectangle in the plane z = `z`, facing +z when `up`.
fn rectangle(l: f64, w: f64, z: f64, up: bool) -> Vec<[f64; 3]> {
    let (x, y) = (0.5 * l, 0.5 * w);
    let mut pts = vec![[-x, -y, z], [-x, y, z], [x, y, z], [x, -y, z]];
    if up {
        pts.reverse();
    }
    pts
}

/// Area of a planar polygon in a z plane.
fn area_xy(pts: &[[f64; 3]]) -> f64 {
    let k = pts.len();
    0.5 * (0..k)
        .map(|i| {
            let (a, b) = (pts[i], pts[(i + 1) % k]);
            a[0] * b[1] - b[0] * a[1]
        })
        .sum::<f64>()
        .abs()
}

fn flat(name: &str, outline: &dyn Fn(bool) -> Vec<[f64; 3]>, down: bool, up: bool) -> Geometry {
    let area = area_xy(&outline(true));
    let mut surfaces = Vec::new();
    if down || !up {
        surfaces.push(polygon(&format!("{name}.d"), &outline(false)));
    }
    if up {
        surfaces.push(polygon(&format!("{name}.u"), &outline(true)));
    }
    Geometry {
        function: "flatcorr",
        real_args: vec![1.0 / area],
        surfaces,
        describe: String::new(),
    }
}

fn geometry(
    shape: &LuminousShape,
    name: &str,
    down: bool,
    up: bool,
    notes: &mut Vec<String>,
) -> Geometry {
    let min = 1e-3;
    let (l, w, h) = shape.extent_m();
    let (l, w, h) = (l.max(0.0), w.max(0.0), h.max(0.0));
    let thin = h < THIN_RATIO * l.max(w) || h < min;
    let point = l.max(w).max(h) < min;
    let mut g = match shape {
        _ if point => sphere(name, POINT_RADIUS_M),
        LuminousShape::Ellipsoid { .. } => {
            let r = 0.5 * (l.max(min) * w.max(min) * h.max(min)).cbrt();
            if (l - w).abs() > 1e-9 || (l - h).abs() > 1e-9 {
                notes.push(format!(
                    "the {l} x {w} x {h} m ellipsoid is written as a sphere of the same volume"
                ));
            }
            sphere(name, r)
        }
        LuminousShape::Ellipse { .. } | LuminousShape::VerticalCylinder { .. }
            if thin && (l - w).abs() <= 1e-9 * l.max(w) =>
        {
            flat_disk(name, 0.5 * l.max(min), down, up)
        }
        LuminousShape::Ellipse { .. } | LuminousShape::VerticalCylinder { .. } if thin => {
            let (l, w) = (l.max(min), w.max(min));
            flat(name, &|u| ellipse(l, w, 0.0, u), down, up)
        }
        LuminousShape::VerticalCylinder { .. } => cylinder(name, 0.5 * (l + w), h),
        _ if thin => {
            let (l, w) = (l.max(min), w.max(min));
            flat(name, &|u| rectangle(l, w, 0.0, u), down, up)
        }
        _ => cuboid(name, l.max(min), w.max(min), h),
    };
    g.describe = match (g.function, shape) {
        ("corr", _) => "a sphere (corr)".into(),
        ("flatcorr", _) => format!("flat {l} x {w} m (flatcorr)"),
        ("cylcorr", _) => format!("cylinder {l} x {h} m (cylcorr)"),
        _ => format!("box {l} x {w} x {h} m (boxcorr)"),
    };
    g
}

/// A flat circular opening as `ring`s: rtrace aims its samples at a ring exactly, where a
/// many-cornered polygon standing for the circle loses about 5 % of the direct light
/// ("aiming failure", measured on the demo room's 0.53 m disk).
fn flat_disk(name: &str, r: f64, down: bool, up: bool) -> Geometry {
    let mut surfaces = Vec::new();
    if down || !up {
        surfaces.push(format!("ring {name}.d\n0\n0\n8 0 0 0 0 0 -1 0 {}", num(r)));
    }
    if up {
        surfaces.push(format!("ring {name}.u\n0\n0\n8 0 0 0 0 0 1 0 {}", num(r)));
    }
    Geometry {
        function: "flatcorr",
        real_args: vec![1.0 / (PI * r * r)],
        surfaces,
        describe: String::new(),
    }
}

fn sphere(name: &str, r: f64) -> Geometry {
    Geometry {
        function: "corr",
        real_args: vec![1.0 / (PI * r * r)],
        surfaces: vec![format!("sphere {name}.s\n0\n0\n4 0 0 0 {}", num(r))],
        describe: String::new(),
    }
}

fn cylinder(name: &str, d: f64, h: f64) -> Geometry {
    let (r, z) = (0.5 * d, 0.5 * h);
    let surfaces = vec![
        format!(
            "cylinder {name}.c\n0\n0\n7 0 0 {} 0 0 {} {}",
            num(-z),
            num(z),
            num(r)
        ),
        format!("ring {name}.d\n0\n0\n8 0 0 {} 0 0 -1 0 {}", num(-z), num(r)),
        format!("ring {name}.u\n0\n0\n8 0 0 {} 0 0 1 0 {}", num(z), num(r)),
    ];
    Geometry {
        function: "cylcorr",
        real_args: vec![1.0, d, h],
        surfaces,
        describe: String::new(),
    }
}

fn cuboid(name: &str, l: f64, w: f64, h: f64) -> Geometry {
    let (x, y, z) = (0.5 * l, 0.5 * w, 0.5 * h);
    let faces: [(&str, [[f64; 3]; 4]); 6] = [
        ("d", [[-x, -y, -z], [-x, y, -z], [x, y, -z], [x, -y, -z]]),
        ("u", [[-x, -y, z], [x, -y, z], [x, y, z], [-x, y, z]]),
        ("1", [[x, -y, -z], [x, y, -z], [x, y, z], [x, -y, z]]),
        ("2", [[-x, y, -z], [-x, -y, -z], [-x, -y, z], [-x, y, z]]),
        ("3", [[x, y, -z], [-x, y, -z], [-x, y, z], [x, y, z]]),
        ("4", [[-x, -y, -z], [x, -y, -z], [x, -y, z], [-x, -y, z]]),
    ];
    Geometry {
        function: "boxcorr",
        real_args: vec![1.0, l, w, h],
        surfaces: faces
            .iter()
            .map(|(k, p)| polygon(&format!("{name}.{k}"), p))
            .collect(),
        describe: String::new(),
    }
}
