//! [`Settings::resolve`]: the one place where a run's settings are chosen, flag > scene
//! file > default, and where a bad value is blamed on where it came from: a flag is a
//! usage error (exit 2), a scene value an input error at its file:line:column (exit 1).
//!
//! `solve` and `render` both resolve here, so the same mistake reads the same in both.

use std::fmt;
use std::path::{Path, PathBuf};

use candela_formats::Pos;
use glam::DVec3;

use crate::radiosity::stop::{DEFAULT_RULE, StopRule};
use crate::radiosity::{Solver, hierarchy};
use crate::render::Camera;
use crate::scene::{Scene, View};

/// The default stop rule of `render`: the method's histogram rule and the energy rule,
/// both. `solve` has no image (its `histogram:` would hold vacuously), so its default is
/// the energy rule with a safety budget, [`DEFAULT_RULE`].
pub const DEFAULT_RENDER_STOP: &str = "histogram:1%,error:1%";

/// The direct stage's default relative error per patch (`--direct-tolerance`), the
/// budget of [`crate::radiosity::direct_budget`]'s error model; 0 is the conserving stage.
/// Measured at 0.1 (benches/radiosity_office.rs), the patches err by 1-2 % area-weighted
/// and the work plane, whose points take their own budgeted rule at `--tolerance`, by
/// about 0.1 % RMS.
pub const DEFAULT_DIRECT_TOLERANCE: f64 = 0.1;

/// The solver names, as `--help`, the README, the scene file and every message spell them.
pub const SOLVER_NAMES: &str = "auto, cg, hierarchical, progressive";

/// Which command is resolving: the defaults differ where the commands' outputs do.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Command {
    /// `candela solve`: grids, no image.
    Solve,
    /// `candela render`: one view, histogram-gated.
    Render,
}

/// The settings as given on the command line (`None`: not given).
#[derive(Debug, Clone, Default)]
pub struct Flags {
    /// `--stop RULE`.
    pub stop: Option<String>,
    /// `--solver NAME`.
    pub solver: Option<String>,
    /// `--tolerance X`.
    pub tolerance: Option<f64>,
    /// `--direct-tolerance X` (0: the conserving direct stage).
    pub direct_tolerance: Option<f64>,
    /// `--every K` (render).
    pub every: Option<usize>,
    /// `--threads N`; 0 means all cores, as no flag does.
    pub threads: Option<usize>,
    /// `--view NAME` (render).
    pub view: Option<String>,
    /// `--grid NAME` (solve).
    pub grid: Option<String>,
}

/// A run's settings, resolved and checked.
#[derive(Debug, Clone)]
pub struct Settings {
    /// The stop rule.
    pub stop: StopRule,
    /// The stop rule as written (reports).
    pub stop_text: String,
    /// The solver.
    pub solver: Solver,
    /// The hierarchical solver's link tolerance.
    pub tolerance: f64,
    /// The direct stage's relative error per patch; 0 asks for the conserving stage
    /// (every luminaire's flux on the patches to about 1e-6).
    pub direct_tolerance: f64,
    /// Histogram checkpoint period, iterations (>= 1).
    pub every: usize,
    /// Worker threads; 0 = all cores.
    pub threads: usize,
    /// The camera (render only).
    pub camera: Option<Camera>,
    /// The grid named by `--grid` (solve only).
    pub grid: Option<String>,
}

/// Where a bad value came from.
#[derive(Debug, Clone, PartialEq)]
pub enum Origin {
    /// A command-line flag: a usage error (exit 2).
    Flag(&'static str),
    /// A value in the scene file: an input error (exit 1) at its place.
    Scene {
        /// The scene file.
        file: PathBuf,
        /// Where the value stands.
        pos: Option<Pos>,
        /// The key, as `[solve] stop`.
        key: &'static str,
    },
}

/// A setting that cannot be used, and where it came from.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub struct SettingsError {
    /// Where the value came from.
    pub origin: Origin,
    /// What is wrong.
    pub message: String,
}

impl SettingsError {
    /// A bad flag.
    pub fn flag(name: &'static str, message: impl Into<String>) -> Self {
        SettingsError {
            origin: Origin::Flag(name),
            message: message.into(),
        }
    }
    /// Whether the command line is to blame (exit 2) rather than the scene file (exit 1).
    pub fn is_usage(&self) -> bool {
        matches!(self.origin, Origin::Flag(_))
    }
}

impl fmt::Display for SettingsError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match &self.origin {
            Origin::Flag(name) => write!(f, "{name}: {}", self.message),
            Origin::Scene { file, pos, key } => {
                write!(f, "{}", file.display())?;
                if let Some(p) = pos {
                    write!(f, ":{}:{}", p.line, p.column)?;
                }
                write!(f, ": {key}: {}", self.message)
            }
        }
    }
}

impl Settings {
    /// Flag > scene > default for every setting of `command`.
    pub fn resolve(
        flags: &Flags,
        scene: &Scene,
        scene_file: &Path,
        command: Command,
    ) -> Result<Settings, SettingsError> {
        let from_scene = |key, pos| Origin::Scene {
            file: scene_file.to_path_buf(),
            pos,
            key,
        };
        let (stop_text, stop_origin) = match (&flags.stop, &scene.solve.stop) {
            (Some(s), _) => (s.clone(), Some(Origin::Flag("--stop"))),
            (None, Some(s)) => (
                s.clone(),
                Some(from_scene("[solve] stop", scene.solve.stop_pos)),
            ),
            (None, None) => (default_stop(command).to_string(), None),
        };
        let stop = StopRule::parse(&stop_text).map_err(|e| match stop_origin.clone() {
            // Point at the condition inside the string: one past the opening quote.
            Some(Origin::Scene { file, pos, key }) => SettingsError {
                origin: Origin::Scene {
                    file,
                    pos: pos.map(|p| Pos::new(p.line, p.column + e.column as u32)),
                    key,
                },
                message: format!("`{stop_text}`: {}", e.message),
            },
            _ => SettingsError::flag("--stop", format!("`{stop_text}`: {e}")),
        })?;
        let solver = match (&flags.solver, &scene.solve.solver) {
            (Some(s), _) => solver_of(s).map_err(|m| SettingsError::flag("--solver", m))?,
            (None, Some(s)) => solver_of(s).map_err(|message| SettingsError {
                origin: from_scene("[solve] solver", scene.solve.solver_pos),
                message,
            })?,
            (None, None) => Solver::Auto,
        };
        let pick = |flag: Option<f64>, name, scene_value: Option<(f64, Pos)>, key| match flag {
            Some(x) => (Some(x), Origin::Flag(name)),
            None => match scene_value {
                Some((x, pos)) => (Some(x), from_scene(key, Some(pos))),
                None => (None, Origin::Flag(name)),
            },
        };
        let bad = |origin: Origin, message: String| SettingsError { origin, message };
        let tolerance = match pick(
            flags.tolerance,
            "--tolerance",
            scene.solve.tolerance,
            "[solve] tolerance",
        ) {
            (None, _) => hierarchy::DEFAULT_TOLERANCE,
            (Some(x), _) if x.is_finite() && x >= 0.0 => x,
            (Some(x), origin) => {
                return Err(bad(
                    origin,
                    format!("{x}: expected a finite number >= 0, e.g. 1e-3"),
                ));
            }
        };
        let direct_tolerance = match pick(
            flags.direct_tolerance,
            "--direct-tolerance",
            scene.solve.direct_tolerance,
            "[solve] direct_tolerance",
        ) {
            (None, _) => DEFAULT_DIRECT_TOLERANCE,
            (Some(x), _) if x.is_finite() && (0.0..1.0).contains(&x) => x,
            (Some(x), origin) => {
                return Err(bad(
                    origin,
                    format!("{x}: expected a number from 0 (conserving) to below 1, e.g. 0.1"),
                ));
            }
        };
        let every = match flags.every {
            Some(0) => return Err(SettingsError::flag("--every", "must be at least 1")),
            Some(k) => k,
            None => 1,
        };
        let camera = match command {
            Command::Render => Some(pick_view(scene, flags.view.as_deref())?),
            Command::Solve => None,
        };
        let grid = match &flags.grid {
            Some(n) if scene.grid(n).is_none() => {
                let names: Vec<&str> = scene.grids.iter().map(|g| g.name.as_str()).collect();
                return Err(SettingsError::flag(
                    "--grid",
                    format!("the scene has no grid `{n}` (grids: {})", list(&names)),
                ));
            }
            g => g.clone(),
        };
        Ok(Settings {
            stop,
            stop_text,
            solver,
            tolerance,
            direct_tolerance,
            every,
            threads: flags.threads.unwrap_or(0),
            camera,
            grid,
        })
    }
}

/// The default stop rule of a command.
pub fn default_stop(command: Command) -> &'static str {
    match command {
        Command::Solve => DEFAULT_RULE,
        Command::Render => DEFAULT_RENDER_STOP,
    }
}

fn list(names: &[&str]) -> String {
    if names.is_empty() {
        "none".into()
    } else {
        names.join(", ")
    }
}

/// A solver by name. The names of [`SOLVER_NAMES`]; the long forms `conjugate-gradient`
/// and the short `hr`, `pr` of earlier versions are still read.
pub fn solver_of(name: &str) -> Result<Solver, String> {
    match name {
        "auto" => Ok(Solver::Auto),
        "progressive" | "pr" => Ok(Solver::Progressive),
        "cg" | "conjugate-gradient" => Ok(Solver::ConjugateGradient),
        "hierarchical" | "hr" => Ok(Solver::Hierarchical),
        other => Err(format!(
            "unknown solver `{other}` (expected {SOLVER_NAMES})"
        )),
    }
}

/// The camera of a scene view.
pub fn camera_of(v: &View) -> Camera {
    Camera {
        position: v.position_m,
        look_at: v.look_at_m,
        up: v.up,
        fov_deg: v.fov_deg,
        width: v.size_px[0],
        height: v.size_px[1],
    }
}

/// The view to render: `--view NAME`, else the scene's first; a scene without views gets
/// [`default_camera`].
pub fn pick_view(scene: &Scene, name: Option<&str>) -> Result<Camera, SettingsError> {
    if let Some(n) = name {
        return scene.view(n).map(camera_of).ok_or_else(|| {
            let names: Vec<&str> = scene.views.iter().map(|v| v.name.as_str()).collect();
            SettingsError::flag(
                "--view",
                format!("no view named `{n}` (views: {})", list(&names)),
            )
        });
    }
    Ok(scene
        .views
        .first()
        .map(camera_of)
        .unwrap_or_else(|| default_camera(scene)))
}

/// The camera of a scene without `[camera]` or `[[view]]`: an eye in a corner of the room
/// (8% in from the origin corner) at 1.6 m (at most 60% of the height), looking at the
/// middle of the room a quarter of the way up, 60 degrees, 800 x 600.
pub fn default_camera(scene: &Scene) -> Camera {
    let size = scene
        .room
        .as_ref()
        .map(|r| r.size_m)
        .unwrap_or(DVec3::new(4.0, 4.0, 3.0));
    Camera {
        position: DVec3::new(size.x * 0.08, size.y * 0.08, 1.6_f64.min(size.z * 0.6)),
        look_at: DVec3::new(size.x * 0.5, size.y * 0.5, size.z * 0.25),
        up: DVec3::Z,
        fov_deg: 60.0,
        width: 800,
        height: 600,
    }
}
