//! What a dump was computed from, as a list of named hashes, so that `--from` can refuse a
//! dump of another scene and say what changed.
//!
//! The parts: the geometry of each object of the scene's unrefined mesh (the room's faces
//! are objects too), the reflectance of each, every luminaire's file contents and its
//! placement (position, rotation, flux scale), the TILT file an IES file names, and the
//! `[mesh]` settings, and the direct stage's tolerance (a dump's `direct.csv` holds the
//! direct light at that τ, and an interreflection restarted from it would silently carry
//! it). The solve's
//! settings (stop rule, solver) are not parts: a restart reuses the solve it is given, and
//! a `solve` dump must feed `render --from` although the two commands stop differently.
//!
//! `fingerprint.json` holds them:
//! `{"candela_artifact": "fingerprint", "version": 1, "parts": {"geometry:table": "…", …}}`.
//! The hashes are 64-bit FNV-1a of the values' shortest round-trip text, so they do not
//! depend on the platform, the thread count or the order of a hash map.

use std::collections::BTreeMap;
use std::path::Path;

use serde::{Deserialize, Serialize};

use super::PipelineError;
use crate::input::LoadError;
use crate::scene::Scene;

/// The file name inside a dump folder.
pub const FILE: &str = "fingerprint.json";
/// The artifact name in its header.
pub const ARTIFACT: &str = "fingerprint";
/// The schema version.
pub const VERSION: u32 = 1;
/// The part naming the direct stage's tolerance.
const DIRECT_TOLERANCE: &str = "direct-tolerance";

/// Named hashes of what a run computed from.
#[derive(Debug, Clone, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct Fingerprint {
    /// Part name -> 16 hex digits.
    pub parts: BTreeMap<String, String>,
}

#[derive(Serialize, Deserialize)]
struct FingerprintFile {
    candela_artifact: String,
    version: u32,
    parts: BTreeMap<String, String>,
}

/// 64-bit FNV-1a: small, stable across platforms and Rust versions (std's hasher is not
/// promised to be).
fn fnv1a(bytes: &[u8]) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in bytes {
        h ^= u64::from(*b);
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    h
}

fn hex(text: &str) -> String {
    format!("{:016x}", fnv1a(text.as_bytes()))
}

impl Fingerprint {
    /// The fingerprint of `scene` (read from `scene_file`): meshes it coarsely and reads
    /// every luminaire's files (the loader says which: a TILT file is one).
    pub fn of_scene(scene: &Scene, scene_file: &Path) -> Result<Fingerprint, PipelineError> {
        let mesh = crate::mesh::build(scene).map_err(|e| PipelineError::in_file(scene_file, e))?;
        let mut geometry: BTreeMap<String, String> = BTreeMap::new();
        let mut reflectance: BTreeMap<String, String> = BTreeMap::new();
        for p in &mesh.patches {
            let name = mesh
                .objects
                .get(p.object as usize)
                .cloned()
                .unwrap_or_default();
            let g = geometry.entry(name.clone()).or_default();
            for &c in &p.corners {
                let v = mesh.vertices[c as usize];
                g.push_str(&format!("{:?},{:?},{:?};", v.x + 0.0, v.y + 0.0, v.z + 0.0));
            }
            g.push('|');
            let r = reflectance.entry(name).or_default();
            r.push_str(&format!("{:?};", p.reflectance));
        }
        let mut parts = BTreeMap::new();
        for (name, text) in geometry {
            parts.insert(format!("geometry:{name}"), hex(&text));
        }
        for (name, text) in reflectance {
            parts.insert(format!("reflectance:{name}"), hex(&text));
        }
        for l in &scene.luminaires {
            // Every file the loader reads for it: the photometric file, then a TILT file.
            let loaded = crate::input::load(&l.file, &Default::default())?;
            for (k, file) in loaded.files_read.iter().enumerate() {
                let bytes = std::fs::read(file).map_err(|source| LoadError::Io {
                    file: file.clone(),
                    source,
                })?;
                let kind = if k == 0 { "file" } else { "tilt" };
                parts.insert(
                    format!("luminaire-{kind}:{}", l.name),
                    format!("{:016x}", fnv1a(&bytes)),
                );
            }
            let placement = format!(
                "{:?} {:?} {:?}",
                l.position_m.to_array(),
                l.rotation_deg.to_array(),
                l.flux_scale
            );
            parts.insert(format!("luminaire-placement:{}", l.name), hex(&placement));
        }
        parts.insert("mesh-settings".into(), hex(&format!("{:?}", scene.mesh)));
        Ok(Fingerprint { parts })
    }

    /// The fingerprint with the direct stage's tolerance τ (0 for the conserving stage) as
    /// a part: the direct light a dump holds depends on it.
    pub fn with_direct_tolerance(mut self, tolerance: f64) -> Fingerprint {
        self.parts.insert(
            DIRECT_TOLERANCE.into(),
            hex(&format!("{:?}", tolerance + 0.0)),
        );
        self
    }

    /// `fingerprint.json`.
    pub fn to_json(&self) -> String {
        let f = FingerprintFile {
            candela_artifact: ARTIFACT.into(),
            version: VERSION,
            parts: self.parts.clone(),
        };
        let mut s = serde_json::to_string_pretty(&f).expect("a map of strings serialises");
        s.push('\n');
        s
    }

    /// Read `fingerprint.json` from a dump folder; a folder without one is a dump of an
    /// older candela, which cannot be checked and is refused.
    pub fn read(dir: &Path) -> Result<Fingerprint, PipelineError> {
        let path = dir.join(FILE);
        let text = std::fs::read_to_string(&path).map_err(|e| {
            PipelineError::in_file(
                &path,
                format!(
                    "cannot read the dump's fingerprint ({e}): dump it again with this candela"
                ),
            )
        })?;
        let f: FingerprintFile = serde_json::from_str(&text).map_err(|e| {
            PipelineError::at(
                &path,
                candela_formats::Pos::new(e.line().max(1) as u32, e.column().max(1) as u32),
                e,
            )
        })?;
        if f.candela_artifact != ARTIFACT || f.version != VERSION {
            return Err(PipelineError::in_file(
                &path,
                format!(
                    "expected candela_artifact `{ARTIFACT}` version {VERSION}, found `{}` version {}",
                    f.candela_artifact, f.version
                ),
            ));
        }
        Ok(Fingerprint { parts: f.parts })
    }

    /// What differs between a dump's fingerprint (`self`) and this run's, in the scene
    /// file's words; empty when they match.
    pub fn changes(&self, now: &Fingerprint) -> Vec<String> {
        let mut keys: Vec<&String> = self.parts.keys().chain(now.parts.keys()).collect();
        keys.sort();
        keys.dedup();
        keys.into_iter()
            .filter(|k| self.parts.get(*k) != now.parts.get(*k))
            .map(|k| {
                let what = describe(k);
                match (self.parts.contains_key(k), now.parts.contains_key(k)) {
                    (true, false) => format!("{what} (no longer in the scene)"),
                    (false, true) => format!("{what} (not in the dump)"),
                    _ => what,
                }
            })
            .collect()
    }

    /// `Ok` when the dump in `dir` was computed from what `now` describes, else
    /// [`PipelineError::Stale`] naming every part that changed.
    pub fn check_dump(dir: &Path, now: &Fingerprint) -> Result<(), PipelineError> {
        let changed = Fingerprint::read(dir)?.changes(now);
        if changed.is_empty() {
            Ok(())
        } else {
            Err(PipelineError::Stale {
                file: dir.join(FILE),
                changed,
            })
        }
    }
}

/// A part name in words.
fn describe(key: &str) -> String {
    let (kind, name) = key.split_once(':').unwrap_or((key, ""));
    match kind {
        "geometry" => format!("the geometry of `{name}`"),
        "reflectance" => format!("the reflectance of `{name}`"),
        "luminaire-file" => format!("the photometric file of luminaire `{name}`"),
        "luminaire-tilt" => format!("the TILT file of luminaire `{name}`"),
        "luminaire-placement" => {
            format!("the position, rotation or flux scale of luminaire `{name}`")
        }
        "mesh-settings" => "the [mesh] settings (they decide the patches)".into(),
        DIRECT_TOLERANCE => "the direct stage's tolerance (`--direct-tolerance`, `[solve] \
                             direct_tolerance`; the dump's direct light was computed at \
                             another)"
            .into(),
        _ => key.to_string(),
    }
}
