//! The projected luminous area A_p(C, gamma): how large the luminous opening looks from a
//! direction. Luminance tables and the UGR sum both divide an intensity by it.
//!
//! The direction (C, gamma) is the one the light leaves in, in the luminaire's frame (x
//! along C0, y along C90, z up): D = (sin g cos C, sin g sin C, -cos g). A face of area A
//! with unit normal n looks |n.D| A large from there.
//!
//! - EULUMDAT: the bottom face La x Ba plus the side faces, each with its own height
//!   (lines 18-21, h_C0 .. h_C270): A_p = La Ba |cos g| + (La h_x |cos C| + Ba h_y |sin C|)
//!   sin g, with h_x = h_C0 where cos C >= 0 (else h_C180) and h_y = h_C90 where
//!   sin C >= 0 (else h_C270). La (line 16) runs along C90, Ba (line 17) along C0, so the
//!   face seen from C0 is La wide. A circle (Ba = 0, La the diameter):
//!   A_p = pi D^2/4 |cos g| + D h_C0 sin g. This is what Relux prints.
//! - IES (LM-63 shapes, as Radiance's source.cal projects them): box
//!   |Dx| w h + |Dy| l h + |Dz| l w; vertical cylinder d h sin g + pi/4 d^2 |cos g| (for an
//!   elliptic one the side is taken as the mean of the two axes); flat shapes their area
//!   times |cos g|; an ellipsoid pi/4 sqrt((w h Dx)^2 + (l h Dy)^2 + (l w Dz)^2), exact.
//!   Shapes LM-63 describes only by a bounding box (horizontal cylinders, vertical disks)
//!   are projected as that box.

use crate::photometry::{Distribution, LuminousShape};

/// The luminaire has no luminous opening (a point source): luminance is undefined.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("the file gives no luminous area (a point source): luminance, and so UGR, is undefined")]
pub struct NoLuminousArea;

/// The luminous opening, reduced to what its projection needs (metres).
#[derive(Debug, Clone, PartialEq)]
pub enum LuminousArea {
    /// A rectangle with its own height on each side (LDT), or a box (IES: four equal).
    Rectangular {
        /// Extent along C0, m.
        along_c0_m: f64,
        /// Extent along C90, m.
        along_c90_m: f64,
        /// Luminous height of the side faces facing C0, C90, C180, C270, m.
        heights_m: [f64; 4],
    },
    /// A disk or ellipse, with a luminous side `height_m` tall (0 for flat).
    Elliptic {
        /// Axis along C0, m.
        along_c0_m: f64,
        /// Axis along C90, m.
        along_c90_m: f64,
        /// Side height, m.
        height_m: f64,
    },
    /// A sphere or ellipsoid with these axes.
    Ellipsoid {
        /// Axis along C0, m.
        along_c0_m: f64,
        /// Axis along C90, m.
        along_c90_m: f64,
        /// Vertical axis, m.
        height_m: f64,
    },
}

impl LuminousArea {
    /// The opening of a distribution: from the EULUMDAT fields when the file was an LDT
    /// (which keep each side's height), else from its [`LuminousShape`].
    pub fn of(d: &Distribution) -> Result<Self, NoLuminousArea> {
        let area = match &d.details().ldt {
            Some(ldt) => Self::from_ldt_mm(ldt.luminous_mm, ldt.luminous_height_mm),
            None => Self::from_shape(&d.luminaire().luminous_shape),
        };
        area.ok_or(NoLuminousArea)
    }

    /// From LDT lines 16-17 (length along C90, width along C0) and 18-21, in mm.
    pub fn from_ldt_mm(luminous_mm: [f64; 2], heights_mm: [f64; 4]) -> Option<Self> {
        let m = |x: f64| x.abs() / 1000.0;
        let (along_c90, along_c0) = (m(luminous_mm[0]), m(luminous_mm[1]));
        let h = heights_mm.map(m);
        let area = if along_c0 == 0.0 {
            LuminousArea::Elliptic {
                along_c0_m: along_c90,
                along_c90_m: along_c90,
                height_m: h[0],
            }
        } else {
            LuminousArea::Rectangular {
                along_c0_m: along_c0,
                along_c90_m: along_c90,
                heights_m: h,
            }
        };
        area.has_area().then_some(area)
    }

    /// From a decoded shape (IES, JSON dumps).
    pub fn from_shape(shape: &LuminousShape) -> Option<Self> {
        let (l, w, h) = shape.extent_m();
        let area = match shape {
            LuminousShape::Point => return None,
            LuminousShape::Rectangle { .. } | LuminousShape::Box { .. } => {
                LuminousArea::Rectangular {
                    along_c0_m: l,
                    along_c90_m: w,
                    heights_m: [h; 4],
                }
            }
            LuminousShape::Ellipse { .. } | LuminousShape::VerticalCylinder { .. } => {
                LuminousArea::Elliptic {
                    along_c0_m: l,
                    along_c90_m: w,
                    height_m: h,
                }
            }
            LuminousShape::Ellipsoid { .. } => LuminousArea::Ellipsoid {
                along_c0_m: l,
                along_c90_m: w,
                height_m: h,
            },
            LuminousShape::Other { .. } => LuminousArea::Rectangular {
                along_c0_m: l,
                along_c90_m: w,
                heights_m: [h; 4],
            },
        };
        area.has_area().then_some(area)
    }

    /// Whether any face has a positive area.
    fn has_area(&self) -> bool {
        let p = |g: f64| self.projected_m2(0.0, g) + self.projected_m2(90.0, g);
        p(0.0) > 0.0 || p(90.0) > 0.0
    }

    /// The area seen from direction (C, gamma), degrees, in m^2.
    pub fn projected_m2(&self, c_deg: f64, gamma_deg: f64) -> f64 {
        let (sc, cc) = c_deg.to_radians().sin_cos();
        let (sg, cg) = gamma_deg.to_radians().sin_cos();
        let (sg, cg) = (sg.abs(), cg.abs());
        match *self {
            LuminousArea::Rectangular {
                along_c0_m: l0,
                along_c90_m: l90,
                heights_m: h,
            } => {
                let hx = if cc >= 0.0 { h[0] } else { h[2] };
                let hy = if sc >= 0.0 { h[1] } else { h[3] };
                l0 * l90 * cg + (l90 * hx * cc.abs() + l0 * hy * sc.abs()) * sg
            }
            LuminousArea::Elliptic {
                along_c0_m: a,
                along_c90_m: b,
                height_m: h,
            } => std::f64::consts::FRAC_PI_4 * a * b * cg + 0.5 * (a + b) * h * sg,
            LuminousArea::Ellipsoid {
                along_c0_m: l,
                along_c90_m: w,
                height_m: h,
            } => {
                let (dx, dy, dz) = (sg * cc, sg * sc, cg);
                let s = (w * h * dx).powi(2) + (l * h * dy).powi(2) + (l * w * dz).powi(2);
                std::f64::consts::FRAC_PI_4 * s.sqrt()
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_flat_rectangle_foreshortens_with_cos_gamma() {
        let a = LuminousArea::from_ldt_mm([1000.0, 500.0], [0.0; 4]).expect("area");
        assert!((a.projected_m2(0.0, 0.0) - 0.5).abs() < 1e-15);
        assert!((a.projected_m2(37.0, 60.0) - 0.25).abs() < 1e-12);
    }

    #[test]
    fn ldt_side_faces_follow_the_length_along_c90() {
        // La 1 m along C90, Ba 0.5 m along C0, side heights 0.1 / 0.2 / 0.3 / 0.4 m.
        let a =
            LuminousArea::from_ldt_mm([1000.0, 500.0], [100.0, 200.0, 300.0, 400.0]).expect("area");
        // From C0 at gamma 90: the face facing C0 is La wide and h_C0 tall.
        assert!((a.projected_m2(0.0, 90.0) - 1.0 * 0.1).abs() < 1e-12);
        assert!((a.projected_m2(180.0, 90.0) - 1.0 * 0.3).abs() < 1e-12);
        assert!((a.projected_m2(90.0, 90.0) - 0.5 * 0.2).abs() < 1e-12);
        assert!((a.projected_m2(270.0, 90.0) - 0.5 * 0.4).abs() < 1e-12);
    }

    #[test]
    fn a_sphere_looks_the_same_from_everywhere() {
        let a = LuminousArea::from_shape(&LuminousShape::Ellipsoid {
            length_m: 0.2,
            width_m: 0.2,
            height_m: 0.2,
        })
        .expect("area");
        let disk = std::f64::consts::FRAC_PI_4 * 0.04;
        for (c, g) in [(0.0, 0.0), (33.0, 47.0), (200.0, 120.0)] {
            assert!((a.projected_m2(c, g) - disk).abs() < 1e-14);
        }
    }

    #[test]
    fn a_point_has_no_area() {
        assert_eq!(LuminousArea::from_shape(&LuminousShape::Point), None);
        assert_eq!(LuminousArea::from_ldt_mm([0.0, 0.0], [0.0; 4]), None);
    }
}
