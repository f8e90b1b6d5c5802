//! The scene file (TOML): a box room, furniture (built-in or OBJ), luminaires, calculation
//! grids, views, and mesh and solve settings. README.md ("Scene file") documents every key.
//!
//! [`load`] reads a file, [`Scene::from_str`] a text. Both check everything a later stage
//! would trip over (unknown keys, negative sizes, reflectances outside [0, 1), zero counts,
//! missing files) and report the first problem as `file:line:column: error: ...`; things that
//! are odd but usable (an object outside the room) come back as warnings in the same form.
//! OBJ files are read here, so a loaded [`Scene`] is complete and meshing does no I/O.
//!
//! Coordinates: metres, z up; the room has one corner at the origin and spans
//! `[0, size]` on each axis.
//!
//! Rotations (`rotation_deg = [rx, ry, rz]`, for objects and luminaires) are extrinsic:
//! first about the world x axis by `rx`, then about y by `ry`, then about z by `rz`, i.e.
//! `R = Rz(rz) * Ry(ry) * Rx(rx)`, positive angles counter-clockwise looking down the axis
//! toward the origin (right-handed). A point of an object is placed at
//! `position + R * (scale * p)`.

mod error;
mod obj;
mod objects;
mod planes;
mod raw;
mod validate;

use std::path::{Path, PathBuf};

use glam::{DMat3, DVec3};

pub use error::{Pos, SceneError, SceneWarning, pos_of};

/// The largest picture side, in pixels, a view may ask for (the renderer's limit too): a
/// 16384 x 16384 frame already takes 3 GB of buffers.
pub const MAX_IMAGE_SIDE_PX: u32 = 16_384;

/// A loaded, checked scene.
#[derive(Debug, Clone, PartialEq)]
pub struct Scene {
    /// The folder relative paths in the file were resolved against.
    pub base_dir: PathBuf,
    /// The box room, if the scene has one (an OBJ-only scene need not).
    pub room: Option<Room>,
    /// Furniture and imported geometry, in file order, with unique names.
    pub objects: Vec<Object>,
    /// Light sources, in file order, with unique names.
    pub luminaires: Vec<Luminaire>,
    /// Calculation grids, in file order, with unique names.
    pub grids: Vec<Grid>,
    /// Views: `[camera]` (named `camera` unless named) first, then each `[[view]]`.
    pub views: Vec<View>,
    /// `[mesh]` settings.
    pub mesh: MeshSettings,
    /// `[solve]` settings.
    pub solve: SolveSettings,
}

/// A closed box room, one corner at the origin, inward-facing surfaces.
#[derive(Debug, Clone, PartialEq)]
pub struct Room {
    /// Extent along x, y, z, m (all > 0).
    pub size_m: DVec3,
    /// Reflectance of the floor, the four walls and the ceiling.
    pub reflectance: RoomReflectance,
    /// Faces left out (openings): light reaching them leaves the room. Sorted, no repeats;
    /// empty for a closed room.
    pub open: Vec<RoomFace>,
}

/// One face of the box room.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum RoomFace {
    /// z = 0.
    Floor,
    /// z = size z.
    Ceiling,
    /// x = 0.
    WallX0,
    /// x = size x.
    WallX1,
    /// y = 0.
    WallY0,
    /// y = size y.
    WallY1,
}

impl RoomFace {
    /// The face at coordinate `axis` (0, 1, 2 for x, y, z) = 0 (`high` false) or = size.
    pub fn at(axis: usize, high: bool) -> RoomFace {
        match (axis, high) {
            (0, false) => RoomFace::WallX0,
            (0, true) => RoomFace::WallX1,
            (1, false) => RoomFace::WallY0,
            (1, true) => RoomFace::WallY1,
            (_, false) => RoomFace::Floor,
            (_, true) => RoomFace::Ceiling,
        }
    }
}

impl Room {
    /// Whether the room has no openings.
    pub fn is_closed(&self) -> bool {
        self.open.is_empty()
    }

    /// The openings as rectangles (corners in order), for the solver's closure target:
    /// light from inside leaves only through these.
    pub fn opening_polygons(&self) -> Vec<Vec<glam::DVec3>> {
        let s = self.size_m;
        self.open
            .iter()
            .map(|face| {
                let (axis, high) = match face {
                    RoomFace::WallX0 => (0, false),
                    RoomFace::WallX1 => (0, true),
                    RoomFace::WallY0 => (1, false),
                    RoomFace::WallY1 => (1, true),
                    RoomFace::Floor => (2, false),
                    RoomFace::Ceiling => (2, true),
                };
                let (u, v) = ((axis + 1) % 3, (axis + 2) % 3);
                let corner = |a: f64, b: f64| {
                    let mut p = glam::DVec3::ZERO;
                    p[axis] = if high { s[axis] } else { 0.0 };
                    p[u] = a * s[u];
                    p[v] = b * s[v];
                    p
                };
                vec![
                    corner(0.0, 0.0),
                    corner(1.0, 0.0),
                    corner(1.0, 1.0),
                    corner(0.0, 1.0),
                ]
            })
            .collect()
    }
}

/// Diffuse reflectances (r, g, b), each in [0, 1).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RoomReflectance {
    /// Floor (z = 0).
    pub floor: [f64; 3],
    /// The four walls.
    pub walls: [f64; 3],
    /// Ceiling (z = size z).
    pub ceiling: [f64; 3],
}

impl Default for RoomReflectance {
    /// The usual design values for offices (EN 12464-1 ranges): floor 0.2, walls 0.5,
    /// ceiling 0.7.
    fn default() -> Self {
        RoomReflectance {
            floor: [0.2; 3],
            walls: [0.5; 3],
            ceiling: [0.7; 3],
        }
    }
}

/// Where an object or luminaire sits: `world = position + R * (scale * local)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Placement {
    /// Where the local origin goes, m.
    pub position_m: DVec3,
    /// Rotation angles about x, y, z, degrees, applied in that order (see the module doc).
    pub rotation_deg: DVec3,
    /// Scale per local axis (all > 0), applied before the rotation.
    pub scale: DVec3,
}

impl Placement {
    /// The rotation matrix `Rz * Ry * Rx`.
    pub fn rotation(&self) -> DMat3 {
        rotation_from_deg(self.rotation_deg)
    }
    /// A local point in world coordinates.
    pub fn apply(&self, p: DVec3) -> DVec3 {
        self.position_m + self.rotation() * (self.scale * p)
    }
}

/// `Rz(rz) * Ry(ry) * Rx(rx)` for angles in degrees: about x first, then y, then z (fixed
/// world axes). Multiples of 90 degrees give exact 0 and ±1 entries, so a table rotated by
/// 90 degrees still has its legs exactly on the floor.
pub fn rotation_from_deg(deg: DVec3) -> DMat3 {
    let (sx, cx) = sin_cos_deg(deg.x);
    let (sy, cy) = sin_cos_deg(deg.y);
    let (sz, cz) = sin_cos_deg(deg.z);
    let rx = DMat3::from_cols(
        DVec3::new(1.0, 0.0, 0.0),
        DVec3::new(0.0, cx, sx),
        DVec3::new(0.0, -sx, cx),
    );
    let ry = DMat3::from_cols(
        DVec3::new(cy, 0.0, -sy),
        DVec3::new(0.0, 1.0, 0.0),
        DVec3::new(sy, 0.0, cy),
    );
    let rz = DMat3::from_cols(
        DVec3::new(cz, sz, 0.0),
        DVec3::new(-sz, cz, 0.0),
        DVec3::new(0.0, 0.0, 1.0),
    );
    rz * ry * rx
}

/// Sine and cosine of an angle in degrees, exact at multiples of 90.
fn sin_cos_deg(d: f64) -> (f64, f64) {
    let r = d.rem_euclid(360.0);
    if r == 0.0 {
        (0.0, 1.0)
    } else if r == 90.0 {
        (1.0, 0.0)
    } else if r == 180.0 {
        (0.0, -1.0)
    } else if r == 270.0 {
        (-1.0, 0.0)
    } else {
        d.to_radians().sin_cos()
    }
}

/// One `[[object]]`.
#[derive(Debug, Clone, PartialEq)]
pub struct Object {
    /// Unique name (default: the built-in kind or the OBJ file's stem, made unique with
    /// `-2`, `-3`, ... in file order).
    pub name: String,
    /// What it is.
    pub shape: Shape,
    /// Where it is.
    pub placement: Placement,
    /// Reflectance override (r, g, b); `None` means the built-in default 0.5 or, for OBJ,
    /// the material's Kd (0.5 where a face has no material).
    pub reflectance: Option<[f64; 3]>,
    /// OBJ only: mesh every face from both sides (for thin, open geometry such as a single
    /// quad standing for a panel). Off: only the front (counter-clockwise) side is a surface.
    pub two_sided: bool,
}

/// The reflectance of built-in furniture and of OBJ faces without a material.
pub const DEFAULT_OBJECT_REFLECTANCE: [f64; 3] = [0.5; 3];

/// The geometry of an object.
#[derive(Debug, Clone, PartialEq)]
pub enum Shape {
    /// A table: a top slab on four legs.
    Table(Table),
    /// A chair: a seat on four legs and a backrest.
    Chair(Chair),
    /// Faces read from an OBJ file.
    Obj(ObjModel),
}

/// A built-in table. Local frame: the floor footprint is centred on the origin, the top spans
/// x (`top_size_m[0]`) and y (`top_size_m[1]`), z up from the floor.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Table {
    /// Top length along x and width along y, m (default 1.2 x 0.8).
    pub top_size_m: [f64; 2],
    /// Top slab thickness, m (default 0.03).
    pub top_thickness_m: f64,
    /// Height of the top's upper surface above the floor, m (default 0.75).
    pub height_m: f64,
    /// Side of the square legs, m (default 0.05).
    pub leg_size_m: f64,
    /// Distance from the top's edge to the legs' outer faces, m (default 0.05).
    pub leg_inset_m: f64,
}

impl Default for Table {
    fn default() -> Self {
        Table {
            top_size_m: [1.2, 0.8],
            top_thickness_m: 0.03,
            height_m: 0.75,
            leg_size_m: 0.05,
            leg_inset_m: 0.05,
        }
    }
}

/// A built-in chair. Local frame: the seat is centred on the origin, the backrest stands on
/// the seat's +y edge (a sitter faces -y), z up from the floor. Legs sit flush at the seat's
/// corners.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Chair {
    /// Seat width along x and depth along y, m (default 0.45 x 0.45).
    pub seat_size_m: [f64; 2],
    /// Height of the seat's upper surface, m (default 0.45).
    pub seat_height_m: f64,
    /// Seat thickness, m (default 0.04).
    pub seat_thickness_m: f64,
    /// Side of the square legs, m (default 0.04).
    pub leg_size_m: f64,
    /// Height of the backrest's top above the floor, m (default 0.85).
    pub back_height_m: f64,
    /// Backrest thickness along y, m (default 0.04).
    pub back_thickness_m: f64,
}

impl Default for Chair {
    fn default() -> Self {
        Chair {
            seat_size_m: [0.45, 0.45],
            seat_height_m: 0.45,
            seat_thickness_m: 0.04,
            leg_size_m: 0.04,
            back_height_m: 0.85,
            back_thickness_m: 0.04,
        }
    }
}

/// Geometry read from an OBJ file (positions in the file's own coordinates; the object's
/// [`Placement`] maps them to the room).
#[derive(Debug, Clone, PartialEq)]
pub struct ObjModel {
    /// The OBJ file, as resolved against the scene's folder.
    pub path: PathBuf,
    /// Positions.
    pub vertices: Vec<DVec3>,
    /// Polygons (3 or more corners, as written; not yet triangulated).
    pub faces: Vec<ObjFace>,
    /// Materials from the MTL files, in file order.
    pub materials: Vec<ObjMaterial>,
    /// Names of the file's objects/groups (`o`/`g`), indexed by [`ObjFace::group`].
    pub groups: Vec<String>,
}

/// One OBJ polygon.
#[derive(Debug, Clone, PartialEq)]
pub struct ObjFace {
    /// Indices into [`ObjModel::vertices`], in the file's order (counter-clockwise = front).
    pub corners: Vec<u32>,
    /// Index into [`ObjModel::materials`].
    pub material: Option<u32>,
    /// Index into [`ObjModel::groups`].
    pub group: u32,
    /// 0-based index of the face within its group (for messages).
    pub index_in_group: u32,
}

/// One MTL material.
#[derive(Debug, Clone, PartialEq)]
pub struct ObjMaterial {
    /// `newmtl` name.
    pub name: String,
    /// `Kd`, when given (checked to lie in [0, 1) when the object uses it).
    pub kd: Option<[f64; 3]>,
}

/// One `[[luminaire]]`.
///
/// Local frame of the photometry (CIE C-gamma): gamma 0 points along local -z (down), C0
/// along local +x, C90 along local +y. With `rotation_deg = [0, 0, 0]` the luminaire points
/// straight down with C0 along the room's +x. `[0, 0, 90]` turns C0 to +y; `[90, 0, 0]`
/// tilts gamma 0 from -z to +y (C0 stays along +x).
#[derive(Debug, Clone, PartialEq)]
pub struct Luminaire {
    /// Unique name (default: the file's stem, made unique in file order).
    pub name: String,
    /// The photometric file (IES, LDT) or fit JSON, resolved against the scene's folder.
    pub file: PathBuf,
    /// Photometric centre, m.
    pub position_m: DVec3,
    /// Rotation about x, then y, then z, degrees.
    pub rotation_deg: DVec3,
    /// Multiplier on every intensity (dimming), >= 0.
    pub flux_scale: f64,
}

impl Luminaire {
    /// Local-to-world rotation `Rz * Ry * Rx`.
    pub fn rotation(&self) -> DMat3 {
        rotation_from_deg(self.rotation_deg)
    }
    /// World direction of gamma = 0 (the nadir of the photometry).
    pub fn nadir(&self) -> DVec3 {
        self.rotation() * DVec3::NEG_Z
    }
    /// How far the rotation tilts the nadir from straight down, degrees (0..180): the
    /// angle a file's TILT table is read at.
    pub fn tilt_deg(&self) -> f64 {
        (-self.nadir().z).clamp(-1.0, 1.0).acos().to_degrees()
    }
    /// World direction of C = 0, gamma = 90.
    pub fn c0(&self) -> DVec3 {
        self.rotation() * DVec3::X
    }
    /// World direction of C = 90, gamma = 90.
    pub fn c90(&self) -> DVec3 {
        self.rotation() * DVec3::Y
    }
    /// A world direction in the luminaire's local frame (inverse rotation).
    pub fn to_local(&self, dir: DVec3) -> DVec3 {
        self.rotation().transpose() * dir
    }
    /// The photometric angles (C, gamma) in degrees of a world direction leaving the
    /// luminaire: C in [0, 360), gamma in [0, 180]. A direction along the gamma axis has C = 0.
    pub fn c_gamma_deg(&self, dir: DVec3) -> (f64, f64) {
        let l = self.to_local(dir).normalize();
        let gamma = (-l.z).clamp(-1.0, 1.0).acos().to_degrees();
        let c = if l.x == 0.0 && l.y == 0.0 {
            0.0
        } else {
            l.y.atan2(l.x).to_degrees().rem_euclid(360.0)
        };
        (if c >= 360.0 { 0.0 } else { c }, gamma)
    }
}

/// One `[[grid]]`: a rectangle cut into `count[0] x count[1]` cells, one point at each
/// cell's centre.
#[derive(Debug, Clone, PartialEq)]
pub struct Grid {
    /// Unique name.
    pub name: String,
    /// One corner of the rectangle, m.
    pub origin_m: DVec3,
    /// Unit vector along the first side.
    pub axis_u: DVec3,
    /// Unit vector along the second side (perpendicular to `axis_u`).
    pub axis_v: DVec3,
    /// Unit normal (`axis_u x axis_v`): the side whose illuminance is computed.
    pub normal: DVec3,
    /// Lengths along `axis_u` and `axis_v`, m.
    pub size_m: [f64; 2],
    /// Cells along `axis_u` and `axis_v` (each >= 1).
    pub count: [u32; 2],
}

impl Grid {
    /// Cell-centre points, u fastest: index `j * count[0] + i` for cell (i, j).
    pub fn points(&self) -> Vec<DVec3> {
        let [nu, nv] = self.count;
        let du = self.size_m[0] / nu as f64;
        let dv = self.size_m[1] / nv as f64;
        let mut out = Vec::with_capacity(nu as usize * nv as usize);
        for j in 0..nv {
            for i in 0..nu {
                out.push(
                    self.origin_m
                        + self.axis_u * ((i as f64 + 0.5) * du)
                        + self.axis_v * ((j as f64 + 0.5) * dv),
                );
            }
        }
        out
    }
    /// The unit normal of the grid plane.
    pub fn normal(&self) -> DVec3 {
        self.normal
    }
}

/// A camera: `[camera]` or one `[[view]]`.
#[derive(Debug, Clone, PartialEq)]
pub struct View {
    /// Unique name (`camera` for `[camera]`, `view-N` for an unnamed N-th view).
    pub name: String,
    /// Eye point, m.
    pub position_m: DVec3,
    /// Point the view centre looks at, m (differs from the eye).
    pub look_at_m: DVec3,
    /// Up hint (unit; not parallel to the view direction). Default +z.
    pub up: DVec3,
    /// Vertical field of view, degrees, in (0, 180). Default 60.
    pub fov_deg: f64,
    /// Image width and height, pixels (default 800 x 600).
    pub size_px: [u32; 2],
}

/// `[mesh]`: how surfaces are cut into patches.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MeshSettings {
    /// Target patch edge length, m (default 0.25): no patch edge is longer.
    pub patch_size_m: f64,
    /// Longest-to-shortest side ratio a rectangle's cells may have (default 4): thin strips
    /// (a table's edge) get shorter cells.
    pub max_aspect: f64,
    /// Refuse to mesh beyond this many patches (default 2,000,000).
    pub max_patches: usize,
    /// Refinement: split a patch when its illuminance spread exceeds this fraction of its
    /// mean (default 0.5). See `mesh::refine`.
    pub refine_threshold: f64,
    /// Refinement: do not split patches whose longest edge is below twice this, m
    /// (default patch_size / 8).
    pub refine_min_size_m: f64,
    /// Refinement: at most this many levels of splitting (default 3; 0 = off).
    pub refine_depth: u32,
}

impl MeshSettings {
    /// Defaults for a given patch size.
    pub fn with_patch_size(patch_size_m: f64) -> Self {
        MeshSettings {
            patch_size_m,
            max_aspect: 4.0,
            max_patches: 2_000_000,
            refine_threshold: 0.5,
            refine_min_size_m: patch_size_m / 8.0,
            refine_depth: 3,
        }
    }
}

impl Default for MeshSettings {
    fn default() -> Self {
        MeshSettings::with_patch_size(0.25)
    }
}

/// `[solve]`: kept as written; the solve stage parses them.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct SolveSettings {
    /// Stop rule, e.g. `"histogram:1%,error:1%"`.
    pub stop: Option<String>,
    /// Solver name, passed to the solve stage.
    pub solver: Option<String>,
    /// Where the stop rule's value stands in the scene file (its opening quote), so a
    /// rule that does not parse is reported at file:line:column.
    pub stop_pos: Option<Pos>,
    /// Where the solver's value stands.
    pub solver_pos: Option<Pos>,
    /// The hierarchy's link tolerance (as `--tolerance`), with where it stands.
    pub tolerance: Option<(f64, Pos)>,
    /// The direct stage's relative error per patch (as `--direct-tolerance`), with where
    /// it stands.
    pub direct_tolerance: Option<(f64, Pos)>,
}

/// What [`load`] returns: the scene, its warnings (typed; `Display` is the GNU form) and every
/// file read (the scene, OBJ and MTL files), for `--depfile`.
pub type Loaded = (Scene, Vec<SceneWarning>, Vec<PathBuf>);

/// Read and check a scene file. Relative paths inside it are resolved against its folder.
pub fn load(path: &Path) -> Result<Loaded, SceneError> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| SceneError::file(path, format!("cannot read the scene file: {e}")))?;
    let base = path.parent().map(Path::to_path_buf).unwrap_or_default();
    let (scene, warnings, mut files) = validate::parse(&text, &base, path)?;
    files.insert(0, path.to_path_buf());
    Ok((scene, warnings, files))
}

impl Scene {
    /// Parse and check a scene text; relative paths resolve against `base_dir`. Errors name
    /// the file `scene.toml` (use [`Scene::parse_named`] for a real name). Warnings are
    /// dropped; use [`load`] or [`Scene::parse_named`] to see them.
    pub fn from_str(text: &str, base_dir: &Path) -> Result<Scene, SceneError> {
        Scene::parse_named(text, base_dir, Path::new("scene.toml")).map(|(s, _, _)| s)
    }

    /// Like [`Scene::from_str`], naming `file` in messages, and returning the warnings and
    /// the OBJ/MTL files read.
    pub fn parse_named(text: &str, base_dir: &Path, file: &Path) -> Result<Loaded, SceneError> {
        validate::parse(text, base_dir, file)
    }

    /// The view with this name.
    pub fn view(&self, name: &str) -> Option<&View> {
        self.views.iter().find(|v| v.name == name)
    }

    /// The grid with this name.
    pub fn grid(&self, name: &str) -> Option<&Grid> {
        self.grids.iter().find(|g| g.name == name)
    }
}
