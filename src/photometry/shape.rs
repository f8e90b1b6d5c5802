//! The luminous opening, decoded from IES signed dimensions or LDT millimetres.

use candela_formats::ies::IesVersion;

use super::LuminousShape;

/// Metres per foot.
pub const FOOT_M: f64 = 0.3048;

/// Decode IES record A 8-10 (width along C90, length along C0, height; signed, already in
/// metres). The sign code differs by edition (formats.md 1.8): LM-63-2002/2019 mark round
/// shapes with negative width *and* length; 1986/1991/1995 mark a round opening with a
/// negative width and a zero length, the diameter being |width|.
pub fn ies_shape(version: IesVersion, width: f64, length: f64, height: f64) -> LuminousShape {
    let old = matches!(
        version,
        IesVersion::Lm63_1986 | IesVersion::Lm63_1991 | IesVersion::Lm63_1995
    );
    let (w, l, h) = (width.abs(), length.abs(), height.abs());
    let sign = |x: f64| {
        if x > 0.0 {
            1
        } else if x < 0.0 {
            -1
        } else {
            0
        }
    };
    if old && width < 0.0 && length == 0.0 {
        // 1995 round encoding: diameter = |width|.
        return match sign(height) {
            0 => LuminousShape::Ellipse {
                length_m: w,
                width_m: w,
            },
            1 => LuminousShape::VerticalCylinder {
                length_m: w,
                width_m: w,
                height_m: h,
            },
            _ => LuminousShape::Ellipsoid {
                length_m: w,
                width_m: w,
                height_m: h,
            },
        };
    }
    let other = |description: &str| LuminousShape::Other {
        length_m: l,
        width_m: w,
        height_m: h,
        description: description.to_string(),
    };
    match (sign(width), sign(length), sign(height)) {
        (0, 0, 0) => LuminousShape::Point,
        (1, 1, 0) => LuminousShape::Rectangle {
            length_m: l,
            width_m: w,
        },
        (1, 1, 1) => LuminousShape::Box {
            length_m: l,
            width_m: w,
            height_m: h,
        },
        (-1, -1, 0) => LuminousShape::Ellipse {
            length_m: l,
            width_m: w,
        },
        (-1, -1, 1) => LuminousShape::VerticalCylinder {
            length_m: l,
            width_m: w,
            height_m: h,
        },
        (-1, -1, -1) => LuminousShape::Ellipsoid {
            length_m: l,
            width_m: w,
            height_m: h,
        },
        (-1, 1, -1) => other("horizontal cylinder along the photometric horizontal (C90)"),
        (1, -1, -1) => {
            other("horizontal cylinder along C0 (perpendicular to the photometric horizontal)")
        }
        (-1, 0, -1) => other("vertical disk facing the photometric horizontal"),
        _ => other("unrecognised sign combination of width, length and height"),
    }
}

/// The signed IES (width, length, height) in metres that LM-63-2002/2019 use for a shape.
/// Returns `None` for shapes the sign code cannot express exactly.
pub fn ies_signed_2002(shape: &LuminousShape) -> (f64, f64, f64, bool) {
    match shape {
        LuminousShape::Point => (0.0, 0.0, 0.0, true),
        LuminousShape::Rectangle { length_m, width_m } => (*width_m, *length_m, 0.0, true),
        LuminousShape::Box {
            length_m,
            width_m,
            height_m,
        } => (*width_m, *length_m, *height_m, true),
        LuminousShape::Ellipse { length_m, width_m } => (-width_m, -length_m, 0.0, true),
        LuminousShape::VerticalCylinder {
            length_m,
            width_m,
            height_m,
        } => (-width_m, -length_m, *height_m, true),
        LuminousShape::Ellipsoid {
            length_m,
            width_m,
            height_m,
        } => (-width_m, -length_m, -height_m, true),
        LuminousShape::Other {
            length_m,
            width_m,
            height_m,
            description,
        } => {
            if description.starts_with("horizontal cylinder along the photometric") {
                (-width_m, *length_m, -height_m, true)
            } else if description.starts_with("horizontal cylinder along C0") {
                (*width_m, -length_m, -height_m, true)
            } else if description.starts_with("vertical disk") {
                (-width_m, 0.0, -height_m, true)
            } else {
                (*width_m, *length_m, *height_m, false)
            }
        }
    }
}

/// Decode LDT luminous-area fields (mm). The EULUMDAT length (line 16) lies along C90 and
/// the width (line 17) along C0: the corpus pairs (luxpy) and QLumEdit's converter write the
/// LDT length into the IES width, which LM-63 puts along the 90-270 plane, with the C angles
/// unchanged (see the orientation notes in [`super`]). Width 0 means circular, the length
/// being the diameter. The height is the largest of the four luminous heights.
pub fn ldt_shape(length_mm: f64, width_mm: f64, heights_mm: &[f64; 4]) -> LuminousShape {
    let along_c90 = length_mm.abs() / 1000.0;
    let along_c0 = width_mm.abs() / 1000.0;
    let h = heights_mm.iter().fold(0.0f64, |a, b| a.max(b.abs())) / 1000.0;
    if along_c90 == 0.0 && along_c0 == 0.0 {
        return if h > 0.0 {
            LuminousShape::Box {
                length_m: 0.0,
                width_m: 0.0,
                height_m: h,
            }
        } else {
            LuminousShape::Point
        };
    }
    if along_c0 == 0.0 {
        let d = along_c90;
        return if h > 0.0 {
            LuminousShape::VerticalCylinder {
                length_m: d,
                width_m: d,
                height_m: h,
            }
        } else {
            LuminousShape::Ellipse {
                length_m: d,
                width_m: d,
            }
        };
    }
    if h > 0.0 {
        LuminousShape::Box {
            length_m: along_c0,
            width_m: along_c90,
            height_m: h,
        }
    } else {
        LuminousShape::Rectangle {
            length_m: along_c0,
            width_m: along_c90,
        }
    }
}

/// LDT luminous (length, width, height) in mm for a shape, the inverse of [`ldt_shape`]:
/// length = extent along C90, width = extent along C0, width 0 for a circle. The flag is
/// false when the shape is not a rectangle, box or circle (written as its bounding box).
pub fn ldt_luminous_mm(shape: &LuminousShape) -> (f64, f64, f64, bool) {
    let (along_c0, along_c90, h) = shape.extent_m();
    let round = matches!(
        shape,
        LuminousShape::Ellipse { .. } | LuminousShape::VerticalCylinder { .. }
    ) && along_c0 == along_c90;
    let exact = match shape {
        LuminousShape::Point | LuminousShape::Rectangle { .. } | LuminousShape::Box { .. } => true,
        LuminousShape::Ellipse { .. } | LuminousShape::VerticalCylinder { .. } => round,
        _ => false,
    };
    let mm = |x: f64| x * 1000.0;
    if round {
        (mm(along_c0), 0.0, mm(h), exact)
    } else {
        (mm(along_c90), mm(along_c0), mm(h), exact)
    }
}
