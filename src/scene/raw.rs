//! The scene file exactly as written: serde structs that reject unknown keys and keep the
//! span of every value, so that validation can point at the line and column.

use serde::Deserialize;
use serde::de::{self, Deserializer, SeqAccess, Visitor};
use std::fmt;
use toml::Spanned;

/// The whole file.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawScene {
    pub room: Option<Spanned<RawRoom>>,
    #[serde(default, rename = "object")]
    pub objects: Vec<Spanned<RawObject>>,
    #[serde(default, rename = "luminaire")]
    pub luminaires: Vec<Spanned<RawLuminaire>>,
    #[serde(default, rename = "grid")]
    pub grids: Vec<Spanned<RawGrid>>,
    pub camera: Option<Spanned<RawView>>,
    #[serde(default, rename = "view")]
    pub views: Vec<Spanned<RawView>>,
    pub mesh: Option<RawMesh>,
    pub solve: Option<RawSolve>,
}

/// `[room]`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawRoom {
    pub size: Spanned<[f64; 3]>,
    pub reflectance: Option<Spanned<RawRoomReflectance>>,
    pub open: Option<Spanned<Vec<super::RoomFace>>>,
}

/// `[room] reflectance = { floor, walls, ceiling }`, or one value for all six faces.
#[derive(Debug)]
pub enum RawRoomReflectance {
    All(Rgb),
    Faces(RawFaces),
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawFaces {
    pub floor: Option<Spanned<Rgb>>,
    pub walls: Option<Spanned<Rgb>>,
    pub ceiling: Option<Spanned<Rgb>>,
}

/// The built-in furniture kinds.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum BuiltinKind {
    Table,
    Chair,
}

/// `[[object]]`: every key of every kind; validation rejects keys of the other kind.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawObject {
    pub name: Option<Spanned<String>>,
    pub builtin: Option<Spanned<BuiltinKind>>,
    pub obj: Option<Spanned<String>>,
    pub position: Option<Spanned<[f64; 3]>>,
    pub rotation_deg: Option<Spanned<[f64; 3]>>,
    pub scale: Option<Spanned<Triple>>,
    pub reflectance: Option<Spanned<Rgb>>,
    pub two_sided: Option<Spanned<bool>>,
    // table
    pub top_size: Option<Spanned<Pair>>,
    pub top_thickness: Option<Spanned<f64>>,
    pub height: Option<Spanned<f64>>,
    pub leg_inset: Option<Spanned<f64>>,
    // table and chair
    pub leg_size: Option<Spanned<f64>>,
    // chair
    pub seat_size: Option<Spanned<Pair>>,
    pub seat_height: Option<Spanned<f64>>,
    pub seat_thickness: Option<Spanned<f64>>,
    pub back_height: Option<Spanned<f64>>,
    pub back_thickness: Option<Spanned<f64>>,
}

/// `[[luminaire]]`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawLuminaire {
    pub name: Option<Spanned<String>>,
    pub file: Spanned<String>,
    pub position: Spanned<[f64; 3]>,
    pub rotation_deg: Option<Spanned<[f64; 3]>>,
    pub flux_scale: Option<Spanned<f64>>,
}

/// `[[grid]]`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawGrid {
    pub name: Spanned<String>,
    pub height: Option<Spanned<f64>>,
    pub origin: Option<Spanned<[f64; 3]>>,
    pub normal: Option<Spanned<[f64; 3]>>,
    pub axis_u: Option<Spanned<[f64; 3]>>,
    pub axis_v: Option<Spanned<[f64; 3]>>,
    pub size: Option<Spanned<[f64; 2]>>,
    pub count: Option<Spanned<[i64; 2]>>,
    pub spacing: Option<Spanned<f64>>,
}

/// `[camera]` or `[[view]]`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawView {
    pub name: Option<Spanned<String>>,
    pub position: Spanned<[f64; 3]>,
    pub look_at: Spanned<[f64; 3]>,
    pub up: Option<Spanned<[f64; 3]>>,
    pub fov_deg: Option<Spanned<f64>>,
    pub size: Option<Spanned<[i64; 2]>>,
}

/// `[mesh]`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawMesh {
    pub patch_size: Option<Spanned<f64>>,
    pub max_aspect: Option<Spanned<f64>>,
    pub max_patches: Option<Spanned<i64>>,
    pub refine_threshold: Option<Spanned<f64>>,
    pub refine_min_size: Option<Spanned<f64>>,
    pub refine_depth: Option<Spanned<i64>>,
}

/// `[solve]`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawSolve {
    pub stop: Option<Spanned<String>>,
    pub solver: Option<Spanned<String>>,
    pub tolerance: Option<Spanned<f64>>,
    pub direct_tolerance: Option<Spanned<f64>>,
}

/// A reflectance: one grey number or `[r, g, b]`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Rgb(pub [f64; 3]);

/// A scale: one number for all axes or `[x, y, z]`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Triple(pub [f64; 3]);

/// A 2D size: one number for both sides or `[a, b]`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pair(pub [f64; 2]);

/// Accepts a number (repeated `N` times) or an array of exactly `N` numbers.
struct NumOrArray<const N: usize>(&'static str);

impl<'de, const N: usize> Visitor<'de> for NumOrArray<N> {
    type Value = [f64; N];
    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        write!(f, "{} (a number or an array of {N} numbers)", self.0)
    }
    fn visit_f64<E: de::Error>(self, v: f64) -> Result<Self::Value, E> {
        Ok([v; N])
    }
    fn visit_i64<E: de::Error>(self, v: i64) -> Result<Self::Value, E> {
        Ok([v as f64; N])
    }
    fn visit_u64<E: de::Error>(self, v: u64) -> Result<Self::Value, E> {
        Ok([v as f64; N])
    }
    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Self::Value, A::Error> {
        let mut out = [0.0; N];
        for (i, slot) in out.iter_mut().enumerate() {
            *slot = seq
                .next_element::<f64>()?
                .ok_or_else(|| de::Error::invalid_length(i, &self))?;
        }
        if seq.next_element::<de::IgnoredAny>()?.is_some() {
            return Err(de::Error::invalid_length(N + 1, &self));
        }
        Ok(out)
    }
}

impl<'de> Deserialize<'de> for Rgb {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        d.deserialize_any(NumOrArray::<3>("a reflectance")).map(Rgb)
    }
}

impl<'de> Deserialize<'de> for Triple {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        d.deserialize_any(NumOrArray::<3>("a scale")).map(Triple)
    }
}

impl<'de> Deserialize<'de> for Pair {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        d.deserialize_any(NumOrArray::<2>("a size")).map(Pair)
    }
}

/// A room reflectance is a value (all faces) or a table of faces.
struct RoomReflVisitor;

impl<'de> Visitor<'de> for RoomReflVisitor {
    type Value = RawRoomReflectance;
    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str("a reflectance (number or [r, g, b]) or a table { floor, walls, ceiling }")
    }
    fn visit_f64<E: de::Error>(self, v: f64) -> Result<Self::Value, E> {
        Ok(RawRoomReflectance::All(Rgb([v; 3])))
    }
    fn visit_i64<E: de::Error>(self, v: i64) -> Result<Self::Value, E> {
        Ok(RawRoomReflectance::All(Rgb([v as f64; 3])))
    }
    fn visit_u64<E: de::Error>(self, v: u64) -> Result<Self::Value, E> {
        Ok(RawRoomReflectance::All(Rgb([v as f64; 3])))
    }
    fn visit_seq<A: SeqAccess<'de>>(self, seq: A) -> Result<Self::Value, A::Error> {
        NumOrArray::<3>("a reflectance")
            .visit_seq(seq)
            .map(|v| RawRoomReflectance::All(Rgb(v)))
    }
    fn visit_map<A: de::MapAccess<'de>>(self, map: A) -> Result<Self::Value, A::Error> {
        RawFaces::deserialize(de::value::MapAccessDeserializer::new(map))
            .map(RawRoomReflectance::Faces)
    }
}

impl<'de> Deserialize<'de> for RawRoomReflectance {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        d.deserialize_any(RoomReflVisitor)
    }
}
