//! The luminous opening, decoded from IES signed dimensions or LDT millimetres.

use candela_formats::ies::{IesFile, IesShape};

use super::LuminousShape;

/// Metres per foot.
pub const FOOT_M: f64 = 0.3048;

/// The luminous opening of an IES record, in metres. The sign code (which differs between
/// LM-63-1995 and -2002) is decoded by the reader
/// ([`IesFile::luminous_shape`]); here the decoded shape is scaled to metres and put in
/// candela's frame (length along C0 = the 0-180 plane, width along C90).
pub fn ies_shape(f: &IesFile, metres_per_unit: f64) -> LuminousShape {
    use IesShape as S;
    let other =
        |length_m: f64, width_m: f64, height_m: f64, description: &str| LuminousShape::Other {
            length_m,
            width_m,
            height_m,
            description: description.to_string(),
        };
    match f.luminous_shape().scaled(metres_per_unit) {
        S::Point => LuminousShape::Point,
        S::Rectangle { width, length } => LuminousShape::Rectangle {
            length_m: length,
            width_m: width,
        },
        S::Box {
            width,
            length,
            height,
        } => LuminousShape::Box {
            length_m: length,
            width_m: width,
            height_m: height,
        },
        S::Disk { diameter } => LuminousShape::Ellipse {
            length_m: diameter,
            width_m: diameter,
        },
        S::Ellipse { width, length } => LuminousShape::Ellipse {
            length_m: length,
            width_m: width,
        },
        S::VerticalCylinder { diameter, height } => LuminousShape::VerticalCylinder {
            length_m: diameter,
            width_m: diameter,
            height_m: height,
        },
        S::VerticalEllipticCylinder {
            width,
            length,
            height,
        } => LuminousShape::VerticalCylinder {
            length_m: length,
            width_m: width,
            height_m: height,
        },
        S::Sphere { diameter } => LuminousShape::Ellipsoid {
            length_m: diameter,
            width_m: diameter,
            height_m: diameter,
        },
        S::Ellipsoid {
            width,
            length,
            height,
        } => LuminousShape::Ellipsoid {
            length_m: length,
            width_m: width,
            height_m: height,
        },
        S::HorizontalCylinderAlongLength { diameter, length } => {
            other(length, diameter, diameter, HCYL_C0)
        }
        S::HorizontalEllipticCylinderAlongLength {
            width,
            length,
            height,
        } => other(length, width, height, HCYL_C0),
        S::HorizontalCylinderAlongWidth { diameter, width } => {
            other(diameter, width, diameter, HCYL_C90)
        }
        S::HorizontalEllipticCylinderAlongWidth {
            width,
            length,
            height,
        } => other(length, width, height, HCYL_C90),
        S::VerticalDisk { diameter } => other(0.0, diameter, diameter, VDISK),
        S::VerticalEllipse { width, height } => other(0.0, width, height, VDISK),
        S::Unknown {
            width,
            length,
            height,
        } => other(
            length.abs(),
            width.abs(),
            height.abs(),
            "unrecognised sign combination of width, length and height",
        ),
    }
}

impl LuminousShape {
    /// The shape's one name, used by every report (info, datasheets, the catalog's JSON
    /// and CSV): snake_case, and a round opening named as such (`disk`,
    /// `vertical_cylinder`, `sphere`) rather than as an ellipse with equal axes.
    pub fn name(&self) -> &'static str {
        use LuminousShape as L;
        let round = |a: &f64, b: &f64, yes, no| if a == b { yes } else { no };
        match self {
            L::Point => "point",
            L::Rectangle { .. } => "rectangle",
            L::Box { .. } => "box",
            L::Ellipse { length_m, width_m } => round(length_m, width_m, "disk", "ellipse"),
            L::VerticalCylinder {
                length_m, width_m, ..
            } => round(
                length_m,
                width_m,
                "vertical_cylinder",
                "vertical_elliptic_cylinder",
            ),
            L::Ellipsoid {
                length_m,
                width_m,
                height_m,
            } if length_m == width_m && width_m == height_m => "sphere",
            L::Ellipsoid { .. } => "ellipsoid",
            L::Other { description, .. } => match description.as_str() {
                HCYL_C0 => "horizontal_cylinder_c0",
                HCYL_C90 => "horizontal_cylinder_c90",
                VDISK => "vertical_disk",
                _ => "unrecognised",
            },
        }
    }
}

/// The description of a horizontal cylinder along C0.
pub const HCYL_C0: &str =
    "horizontal cylinder along C0 (the 0-180 plane, the photometric horizontal)";
/// The description of a horizontal cylinder along C90.
pub const HCYL_C90: &str = "horizontal cylinder along C90 (the 90-270 plane)";
const VDISK: &str = "vertical disk facing the photometric horizontal";

/// The signed IES (width, length, height) in metres that LM-63-2002/2019 use for a shape.
/// The flag is false for shapes the sign code cannot express (written as a bounding box).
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
            if description == HCYL_C0 {
                (-width_m, *length_m, -height_m, true)
            } else if description == HCYL_C90 {
                (*width_m, -length_m, -height_m, true)
            } else if description == VDISK {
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

#[cfg(test)]
mod tests {
    use super::*;
    use LuminousShape as L;

    #[test]
    fn every_shape_has_one_snake_case_name_and_round_ones_are_named_round() {
        let e = |l, w| L::Ellipse {
            length_m: l,
            width_m: w,
        };
        let c = |l, w| L::VerticalCylinder {
            length_m: l,
            width_m: w,
            height_m: 0.1,
        };
        let s = |l, w, h| L::Ellipsoid {
            length_m: l,
            width_m: w,
            height_m: h,
        };
        let o = |d: &str| L::Other {
            length_m: 0.1,
            width_m: 0.1,
            height_m: 0.1,
            description: d.to_string(),
        };
        let names = [
            (L::Point, "point"),
            (e(0.2, 0.2), "disk"),
            (e(0.3, 0.2), "ellipse"),
            (c(0.2, 0.2), "vertical_cylinder"),
            (c(0.2, 0.3), "vertical_elliptic_cylinder"),
            (s(0.2, 0.2, 0.2), "sphere"),
            (s(0.2, 0.2, 0.3), "ellipsoid"),
            (o(HCYL_C0), "horizontal_cylinder_c0"),
            (o(HCYL_C90), "horizontal_cylinder_c90"),
            (o(VDISK), "vertical_disk"),
            (o("something else"), "unrecognised"),
        ];
        for (shape, name) in names {
            assert_eq!(shape.name(), name);
            assert!(
                name.chars()
                    .all(|ch| ch.is_ascii_lowercase() || ch.is_ascii_digit() || ch == '_')
            );
        }
    }
}
