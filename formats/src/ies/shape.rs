//! The luminous opening's shape, from the signs of record A's width, length and height.
//!
//! LM-63 encodes the shape in the signs, and the encoding changed in LM-63-2002:
//!
//! * 1986/1991/1995: a round opening is a *negative width with zero length*; its diameter
//!   is |width|. Every BEGA 1995 file in the corpus writes `-0.080 0.000 0.000`, and the
//!   photometric-viewer fixtures write a sphere as `-0.12 0 -0.12`. A horizontal cylinder
//!   is `0 l -h` (along the length) or `w 0 -h` (along the width). Mixed signs on width and
//!   length are elliptic shapes. (Radiance ies2rad `makeiesshape`, cases 86xxx/95xxx;
//!   photometric-viewer `ies95/converter.py`.)
//! * 2002/2019: negative width *and* length mark round shapes, and equal magnitudes make
//!   them circular (LM-63-2002 table; ies2rad cases 2xxx). `-w -l 0` is a disk or ellipse,
//!   `-w -l h` a vertical cylinder, `-w -l -h` a sphere or ellipsoid, `-w l -h` a
//!   horizontal cylinder along the length (0-180 plane), `w -l -h` one along the width,
//!   `-w 0 -h` a vertical disk facing the photometric horizontal.
//!
//! Dimensions here are magnitudes in the file's units ([`super::Units`]); the caller turns
//! them into metres. Width lies along the 90-270 plane, length along the 0-180 plane.

use super::{IesFile, IesVersion};
use serde::{Deserialize, Serialize};

/// Shape and size of the luminous opening, in the file's units (feet or metres).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub enum IesShape {
    /// `0 0 0`: a point source.
    Point,
    /// A flat rectangle (`w l 0`, both positive).
    Rectangle {
        /// Along the 90-270 plane.
        width: f64,
        /// Along the 0-180 plane.
        length: f64,
    },
    /// A box with luminous sides (all positive; also `0 l h` / `w 0 h`, a vertical
    /// rectangle).
    Box {
        /// Along the 90-270 plane.
        width: f64,
        /// Along the 0-180 plane.
        length: f64,
        /// Vertical.
        height: f64,
    },
    /// A flat circular opening.
    Disk {
        /// Diameter.
        diameter: f64,
    },
    /// A flat elliptic opening.
    Ellipse {
        /// Axis along the 90-270 plane.
        width: f64,
        /// Axis along the 0-180 plane.
        length: f64,
    },
    /// A vertical circular cylinder.
    VerticalCylinder {
        /// Diameter.
        diameter: f64,
        /// Height.
        height: f64,
    },
    /// A vertical elliptic cylinder.
    VerticalEllipticCylinder {
        /// Axis along the 90-270 plane.
        width: f64,
        /// Axis along the 0-180 plane.
        length: f64,
        /// Height.
        height: f64,
    },
    /// A sphere.
    Sphere {
        /// Diameter.
        diameter: f64,
    },
    /// An ellipsoid.
    Ellipsoid {
        /// Axis along the 90-270 plane.
        width: f64,
        /// Axis along the 0-180 plane.
        length: f64,
        /// Vertical axis.
        height: f64,
    },
    /// A horizontal circular cylinder whose axis lies along the length (the 0-180 plane,
    /// the photometric horizontal).
    HorizontalCylinderAlongLength {
        /// Diameter.
        diameter: f64,
        /// Length of the axis.
        length: f64,
    },
    /// A horizontal elliptic cylinder whose axis lies along the length.
    HorizontalEllipticCylinderAlongLength {
        /// Cross-section axis along the 90-270 plane.
        width: f64,
        /// Length of the axis.
        length: f64,
        /// Vertical cross-section axis.
        height: f64,
    },
    /// A horizontal circular cylinder whose axis lies along the width (the 90-270 plane).
    HorizontalCylinderAlongWidth {
        /// Diameter.
        diameter: f64,
        /// Length of the axis.
        width: f64,
    },
    /// A horizontal elliptic cylinder whose axis lies along the width.
    HorizontalEllipticCylinderAlongWidth {
        /// Length of the axis.
        width: f64,
        /// Cross-section axis along the 0-180 plane.
        length: f64,
        /// Vertical cross-section axis.
        height: f64,
    },
    /// A vertical circle facing the photometric horizontal (2002: `-w 0 -h`, w = h).
    VerticalDisk {
        /// Diameter.
        diameter: f64,
    },
    /// A vertical ellipse facing the photometric horizontal (2002: `-w 0 -h`).
    VerticalEllipse {
        /// Axis along the 90-270 plane.
        width: f64,
        /// Vertical axis.
        height: f64,
    },
    /// A sign combination the edition gives no meaning; values as written (signed).
    Unknown {
        /// Record A width as written.
        width: f64,
        /// Record A length as written.
        length: f64,
        /// Record A height as written.
        height: f64,
    },
}

/// Sign of a dimension: -1, 0 or 1.
fn sign(x: f64) -> i8 {
    if x > 0.0 {
        1
    } else if x < 0.0 {
        -1
    } else {
        0
    }
}

/// Equal magnitudes, within ies2rad's tolerance (1e-6 in file units).
fn same(a: f64, b: f64) -> bool {
    (a.abs() - b.abs()).abs() <= 1e-6
}

impl IesShape {
    /// Decode record A's width, length and height under the rules of `version`.
    pub fn decode(version: IesVersion, width: f64, length: f64, height: f64) -> IesShape {
        let (w, l, h) = (width.abs(), length.abs(), height.abs());
        let signs = (sign(width), sign(length), sign(height));
        use IesShape::*;
        match (signs, version) {
            ((0, 0, 0), _) => Point,
            ((1, 1, 0), _) => Rectangle {
                width: w,
                length: l,
            },
            ((1, 1, 1), _) | ((0, 1, 1), _) | ((1, 0, 1), _) => Box {
                width: w,
                length: l,
                height: h,
            },
            (_, IesVersion::Lm63_2002 | IesVersion::Lm63_2019) => match signs {
                (-1, -1, 0) if same(w, l) => Disk { diameter: w },
                (-1, -1, 0) => Ellipse {
                    width: w,
                    length: l,
                },
                (-1, -1, 1) if same(w, l) => VerticalCylinder {
                    diameter: w,
                    height: h,
                },
                (-1, -1, 1) => VerticalEllipticCylinder {
                    width: w,
                    length: l,
                    height: h,
                },
                (-1, -1, -1) if same(w, l) && same(l, h) => Sphere { diameter: w },
                (-1, -1, -1) => Ellipsoid {
                    width: w,
                    length: l,
                    height: h,
                },
                (-1, 1, -1) if same(w, h) => HorizontalCylinderAlongLength {
                    diameter: w,
                    length: l,
                },
                (-1, 1, -1) => HorizontalEllipticCylinderAlongLength {
                    width: w,
                    length: l,
                    height: h,
                },
                (1, -1, -1) if same(l, h) => HorizontalCylinderAlongWidth {
                    diameter: l,
                    width: w,
                },
                (1, -1, -1) => HorizontalEllipticCylinderAlongWidth {
                    width: w,
                    length: l,
                    height: h,
                },
                (-1, 0, -1) if same(w, h) => VerticalDisk { diameter: w },
                (-1, 0, -1) => VerticalEllipse {
                    width: w,
                    height: h,
                },
                _ => Unknown {
                    width,
                    length,
                    height,
                },
            },
            // 1986, 1991, 1995.
            _ => match signs {
                (-1, 0, 0) => Disk { diameter: w },
                (-1, 0, 1) => VerticalCylinder {
                    diameter: w,
                    height: h,
                },
                (-1, 0, -1) if same(w, h) => Sphere { diameter: w },
                // A round opening (|w| across) stretched vertically: a spheroid.
                (-1, 0, -1) => Ellipsoid {
                    width: w,
                    length: w,
                    height: h,
                },
                (-1, 1, 0) | (1, -1, 0) => Ellipse {
                    width: w,
                    length: l,
                },
                (-1, 1, 1) | (1, -1, 1) => VerticalEllipticCylinder {
                    width: w,
                    length: l,
                    height: h,
                },
                (-1, 1, -1) | (1, -1, -1) => Ellipsoid {
                    width: w,
                    length: l,
                    height: h,
                },
                (0, 1, -1) => HorizontalCylinderAlongLength {
                    diameter: h,
                    length: l,
                },
                (1, 0, -1) => HorizontalCylinderAlongWidth {
                    diameter: h,
                    width: w,
                },
                _ => Unknown {
                    width,
                    length,
                    height,
                },
            },
        }
    }

    /// The same shape with every dimension multiplied by `factor` (0.3048 turns feet into
    /// metres).
    pub fn scaled(self, factor: f64) -> IesShape {
        use IesShape::*;
        let f = factor;
        match self {
            Point => Point,
            Rectangle { width, length } => Rectangle {
                width: width * f,
                length: length * f,
            },
            Box {
                width,
                length,
                height,
            } => Box {
                width: width * f,
                length: length * f,
                height: height * f,
            },
            Disk { diameter } => Disk {
                diameter: diameter * f,
            },
            Ellipse { width, length } => Ellipse {
                width: width * f,
                length: length * f,
            },
            VerticalCylinder { diameter, height } => VerticalCylinder {
                diameter: diameter * f,
                height: height * f,
            },
            VerticalEllipticCylinder {
                width,
                length,
                height,
            } => VerticalEllipticCylinder {
                width: width * f,
                length: length * f,
                height: height * f,
            },
            Sphere { diameter } => Sphere {
                diameter: diameter * f,
            },
            Ellipsoid {
                width,
                length,
                height,
            } => Ellipsoid {
                width: width * f,
                length: length * f,
                height: height * f,
            },
            HorizontalCylinderAlongLength { diameter, length } => HorizontalCylinderAlongLength {
                diameter: diameter * f,
                length: length * f,
            },
            HorizontalEllipticCylinderAlongLength {
                width,
                length,
                height,
            } => HorizontalEllipticCylinderAlongLength {
                width: width * f,
                length: length * f,
                height: height * f,
            },
            HorizontalCylinderAlongWidth { diameter, width } => HorizontalCylinderAlongWidth {
                diameter: diameter * f,
                width: width * f,
            },
            HorizontalEllipticCylinderAlongWidth {
                width,
                length,
                height,
            } => HorizontalEllipticCylinderAlongWidth {
                width: width * f,
                length: length * f,
                height: height * f,
            },
            VerticalDisk { diameter } => VerticalDisk {
                diameter: diameter * f,
            },
            VerticalEllipse { width, height } => VerticalEllipse {
                width: width * f,
                height: height * f,
            },
            Unknown {
                width,
                length,
                height,
            } => Unknown {
                width: width * f,
                length: length * f,
                height: height * f,
            },
        }
    }
}

impl IesFile {
    /// The luminous opening's shape, decoded by this file's edition (1995 and 2002 use
    /// different sign rules; see the module docs). Dimensions are in [`IesFile::units`].
    pub fn luminous_shape(&self) -> IesShape {
        IesShape::decode(self.version, self.width, self.length, self.height)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use IesVersion::*;

    #[test]
    fn round_openings_differ_by_version() {
        // BEGA 1995: `-0.080 0.000 0.000` is a disk of 80 mm.
        assert_eq!(
            IesShape::decode(Lm63_1995, -0.08, 0.0, 0.0),
            IesShape::Disk { diameter: 0.08 }
        );
        // The same signs mean nothing in 2002, where a disk is `-d -d 0`.
        assert!(matches!(
            IesShape::decode(Lm63_2002, -0.08, 0.0, 0.0),
            IesShape::Unknown { .. }
        ));
        assert_eq!(
            IesShape::decode(Lm63_2002, -0.3, -0.3, 0.0),
            IesShape::Disk { diameter: 0.3 }
        );
        assert_eq!(
            IesShape::decode(Lm63_2019, -0.3, -0.2, 0.0),
            IesShape::Ellipse {
                width: 0.3,
                length: 0.2
            }
        );
        // photometric-viewer fixtures (1995).
        assert_eq!(
            IesShape::decode(Lm63_1995, -0.12, 0.0, -0.12),
            IesShape::Sphere { diameter: 0.12 }
        );
        assert_eq!(
            IesShape::decode(Lm63_1995, 0.0, 0.12, -0.34),
            IesShape::HorizontalCylinderAlongLength {
                diameter: 0.34,
                length: 0.12
            }
        );
        assert_eq!(
            IesShape::decode(Lm63_1995, -0.12, 0.0, 0.34),
            IesShape::VerticalCylinder {
                diameter: 0.12,
                height: 0.34
            }
        );
        assert_eq!(
            IesShape::decode(Lm63_2002, -0.1, 0.4, -0.1),
            IesShape::HorizontalCylinderAlongLength {
                diameter: 0.1,
                length: 0.4
            }
        );
        assert_eq!(
            IesShape::decode(Lm63_2002, 0.4, -0.1, -0.1),
            IesShape::HorizontalCylinderAlongWidth {
                diameter: 0.1,
                width: 0.4
            }
        );
        assert_eq!(
            IesShape::decode(Lm63_2002, -0.1, 0.0, -0.1),
            IesShape::VerticalDisk { diameter: 0.1 }
        );
        assert_eq!(
            IesShape::decode(Lm63_2002, 0.2, 0.1, 0.0),
            IesShape::Rectangle {
                width: 0.2,
                length: 0.1
            }
        );
        assert_eq!(IesShape::decode(Lm63_1986, 0.0, 0.0, 0.0), IesShape::Point);
    }

    #[test]
    fn scaling_feet_to_metres() {
        let s = IesShape::Disk { diameter: 1.0 }.scaled(0.3048);
        assert_eq!(s, IesShape::Disk { diameter: 0.3048 });
    }
}
