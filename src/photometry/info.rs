//! Header data of a luminaire, independent of the file format it came from.

use serde::{Deserialize, Serialize};

/// Which format a distribution was read from, with its edition.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SourceFormat {
    /// `ies`, `ldt`, `gonio`, `json`, `fit`.
    pub format: String,
    /// Edition as a short string (`LM-63-2002`, `EULUMDAT`, ...).
    pub version: String,
}

/// Shape of the luminous opening, in metres.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "shape", rename_all = "snake_case")]
pub enum LuminousShape {
    /// No dimensions.
    Point,
    /// A flat rectangle: length along C0, width along C90.
    Rectangle {
        /// Along C0, m.
        length_m: f64,
        /// Along C90, m.
        width_m: f64,
    },
    /// A box: a rectangle with luminous sides.
    Box {
        /// Along C0, m.
        length_m: f64,
        /// Along C90, m.
        width_m: f64,
        /// Vertical, m.
        height_m: f64,
    },
    /// A disk or ellipse (equal axes for a disk).
    Ellipse {
        /// Along C0, m.
        length_m: f64,
        /// Along C90, m.
        width_m: f64,
    },
    /// A vertical (elliptic) cylinder.
    VerticalCylinder {
        /// Along C0, m.
        length_m: f64,
        /// Along C90, m.
        width_m: f64,
        /// Vertical, m.
        height_m: f64,
    },
    /// A sphere or ellipsoid.
    Ellipsoid {
        /// Along C0, m.
        length_m: f64,
        /// Along C90, m.
        width_m: f64,
        /// Vertical, m.
        height_m: f64,
    },
    /// A horizontal cylinder, or a vertical disk, described by its bounding box.
    Other {
        /// Along C0, m.
        length_m: f64,
        /// Along C90, m.
        width_m: f64,
        /// Vertical, m.
        height_m: f64,
        /// What the file said, for people.
        description: String,
    },
}

impl LuminousShape {
    /// (length along C0, width along C90, height) in metres.
    pub fn extent_m(&self) -> (f64, f64, f64) {
        match self {
            LuminousShape::Point => (0.0, 0.0, 0.0),
            LuminousShape::Rectangle { length_m, width_m }
            | LuminousShape::Ellipse { length_m, width_m } => (*length_m, *width_m, 0.0),
            LuminousShape::Box {
                length_m,
                width_m,
                height_m,
            }
            | LuminousShape::VerticalCylinder {
                length_m,
                width_m,
                height_m,
            }
            | LuminousShape::Ellipsoid {
                length_m,
                width_m,
                height_m,
            }
            | LuminousShape::Other {
                length_m,
                width_m,
                height_m,
                ..
            } => (*length_m, *width_m, *height_m),
        }
    }
}

/// What a luminaire's file says about it besides the intensities.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LuminaireInfo {
    /// Luminaire name or description.
    pub name: String,
    /// Manufacturer.
    pub manufacturer: String,
    /// Catalogue number.
    pub catalog_number: String,
    /// Where it came from.
    pub source: SourceFormat,
    /// Total rated lamp flux in lm; `None` for absolute photometry.
    pub lamp_flux_lm: Option<f64>,
    /// Number of lamps.
    pub lamp_count: f64,
    /// Lamp description.
    pub lamp: String,
    /// Input power in W, where known.
    pub input_watts: Option<f64>,
    /// The luminous opening.
    pub luminous_shape: LuminousShape,
    /// Keywords and other text fields, in file order (`TEST`, `MANUFAC`, LDT report number...).
    pub keywords: Vec<(String, String)>,
}

impl LuminaireInfo {
    /// Header data with nothing known but a name.
    pub fn named(name: &str) -> Self {
        LuminaireInfo {
            name: name.to_string(),
            manufacturer: String::new(),
            catalog_number: String::new(),
            source: SourceFormat {
                format: "json".into(),
                version: "1".into(),
            },
            lamp_flux_lm: None,
            lamp_count: 1.0,
            lamp: String::new(),
            input_watts: None,
            luminous_shape: LuminousShape::Point,
            keywords: Vec::new(),
        }
    }
}
