//! The histogram gate on rooms with a known converged solution: the ambient trap, the stiff
//! room, reruns. The solver here is a small progressive-refinement (Southwell) loop over
//! exact point-to-polygon form factors in an empty box room (convex: nothing occludes), rows
//! normalised to sum to 1 so that the enclosure conserves energy exactly. It stands in for the
//! radiosity stage so these tests pin the *gate*, not the solver.

use std::f64::consts::PI;

use candela::mesh::Mesh;
use candela::render::gate::{Gate, GateRule, Progress, with_ambient};
use candela::render::histogram::{self, Region, RegionMask};
use candela::render::{Camera, Renderer};
use glam::DVec3;

use super::{box_room, direct_isotropic};

/// Exact unoccluded form factor from a differential area at p (normal n) to a polygon
/// (Lambert's contour formula).
fn point_to_polygon(p: DVec3, n: DVec3, poly: &[DVec3]) -> f64 {
    let mut s = 0.0;
    for k in 0..poly.len() {
        let a = poly[k] - p;
        let b = poly[(k + 1) % poly.len()] - p;
        let c = a.cross(b);
        let len = c.length();
        if len < 1e-300 {
            continue;
        }
        let gamma = len.atan2(a.dot(b));
        s += gamma * n.dot(c) / len;
    }
    (s / (2.0 * PI)).abs()
}

/// Progressive refinement on a grey mesh.
pub struct Southwell {
    ff: Vec<Vec<f64>>,
    area: Vec<f64>,
    rho: Vec<f64>,
    /// Radiosity so far, lm/m^2.
    pub b: Vec<f64>,
    /// Unshot radiosity, lm/m^2.
    pub db: Vec<f64>,
    emitted_lm: f64,
    /// Shots so far.
    pub shots: usize,
}

impl Southwell {
    pub fn new(mesh: &Mesh, initial: &[[f64; 3]]) -> Self {
        let n = mesh.patches.len();
        let polys: Vec<Vec<DVec3>> = mesh
            .patches
            .iter()
            .map(|p| {
                p.corners
                    .iter()
                    .map(|&c| mesh.vertices[c as usize])
                    .collect()
            })
            .collect();
        let ff: Vec<Vec<f64>> = (0..n)
            .map(|i| {
                let pi = &mesh.patches[i];
                let mut row: Vec<f64> = (0..n)
                    .map(|j| {
                        let pj = &mesh.patches[j];
                        if i == j || pj.normal.dot(pi.centroid - pj.centroid) <= 1e-12 {
                            0.0
                        } else {
                            point_to_polygon(pi.centroid, pi.normal, &polys[j])
                        }
                    })
                    .collect();
                let s: f64 = row.iter().sum();
                row.iter_mut().for_each(|f| *f /= s);
                row
            })
            .collect();
        let area: Vec<f64> = mesh.patches.iter().map(|p| p.area_m2).collect();
        let b: Vec<f64> = initial.iter().map(|m| m[0]).collect();
        let emitted_lm = b.iter().zip(&area).map(|(b, a)| b * a).sum();
        Southwell {
            ff,
            area,
            rho: mesh.patches.iter().map(|p| p.reflectance[0]).collect(),
            db: b.clone(),
            b,
            emitted_lm,
            shots: 0,
        }
    }

    /// Shoot the patch with the most unshot flux.
    pub fn shoot(&mut self) {
        let i = (0..self.b.len())
            .max_by(|&x, &y| (self.db[x] * self.area[x]).total_cmp(&(self.db[y] * self.area[y])))
            .unwrap();
        let flux = self.db[i] * self.area[i];
        self.db[i] = 0.0;
        for j in 0..self.b.len() {
            let f = self.ff[i][j];
            if f > 0.0 {
                let add = self.rho[j] * f * flux / self.area[j];
                self.b[j] += add;
                self.db[j] += add;
            }
        }
        self.shots += 1;
    }

    pub fn unshot_fraction(&self) -> f64 {
        self.db
            .iter()
            .zip(&self.area)
            .map(|(d, a)| d * a)
            .sum::<f64>()
            / self.emitted_lm
    }

    /// Remaining flux estimate unshot * rho/(1 - rho) over the flux so far.
    pub fn estimated_error(&self) -> f64 {
        let a: f64 = self.area.iter().sum();
        let rho: f64 = self
            .rho
            .iter()
            .zip(&self.area)
            .map(|(r, a)| r * a)
            .sum::<f64>()
            / a;
        let unshot: f64 = self.db.iter().zip(&self.area).map(|(d, a)| d * a).sum();
        let total: f64 = self.b.iter().zip(&self.area).map(|(b, a)| b * a).sum();
        unshot * rho / (1.0 - rho) / total
    }

    pub fn grey(v: &[f64]) -> Vec<[f64; 3]> {
        v.iter().map(|&x| [x; 3]).collect()
    }
}

/// A 4 x 5 x 3 m room of uniform reflectance, 0.5 m patches, lit by 1000 cd isotropic just
/// under the ceiling; the camera in a corner.
fn room(rho: f64) -> (Mesh, Vec<[f64; 3]>, Camera) {
    let mesh = box_room(DVec3::new(4.0, 5.0, 3.0), 2.0, [rho; 3]);
    let direct = direct_isotropic(&mesh, DVec3::new(2.0, 2.5, 2.8), 1000.0);
    let cam = Camera {
        position: DVec3::new(0.3, 0.3, 1.6),
        look_at: DVec3::new(2.5, 3.5, 0.8),
        up: DVec3::Z,
        fov_deg: 70.0,
        width: 160,
        height: 120,
    };
    (mesh, direct, cam)
}

struct Outcome {
    gate: Gate,
    /// Region means of the converged solution.
    converged: Vec<f64>,
    /// Region means at the stop.
    at_stop: Vec<f64>,
    /// Max relative patch error at the stop.
    max_patch_error: f64,
}

impl Outcome {
    fn mean_error(&self) -> f64 {
        self.at_stop
            .iter()
            .zip(&self.converged)
            .map(|(a, c)| (a - c).abs() / c)
            .fold(0.0, f64::max)
    }
}

/// Run the gate on `room(rho)` with checkpoints every `every` shots (0 = one sweep, the patch
/// count), shading with or without the ambient term.
fn run(rho: f64, rule: GateRule, ambient: bool) -> Outcome {
    let (mesh, direct, cam) = room(rho);
    let r = Renderer::new(&mesh, &cam).unwrap();
    let masks: Vec<RegionMask> = histogram::masks(
        &mesh,
        &r.visibility,
        &[Region::image(), Region::object("floor")],
        &[],
    )
    .unwrap();
    let mut reference = Southwell::new(&mesh, &direct);
    while reference.unshot_fraction() > 1e-10 {
        reference.shoot();
    }
    let conv_frame = r.shade(&Southwell::grey(&reference.b), None);
    let converged: Vec<f64> = masks
        .iter()
        .map(|m| histogram::mean_luminance(&conv_frame, m))
        .collect();

    let mut s = Southwell::new(&mesh, &direct);
    let mut gate = Gate::new(rule, masks.clone());
    let every = rule.every;
    let display = |s: &Southwell| {
        let b = Southwell::grey(&s.b);
        if ambient {
            with_ambient(&mesh, &b, &Southwell::grey(&s.db))
        } else {
            b
        }
    };
    loop {
        let p = Progress {
            iteration: s.shots,
            seconds: 0.0,
            unshot_fraction: s.unshot_fraction(),
            estimated_error: s.estimated_error(),
        };
        if gate.observe_exitance(&r, &display(&s), p) || s.shots > 200_000 {
            break;
        }
        for _ in 0..every {
            s.shoot();
        }
    }
    let frame = r.shade(&display(&s), None);
    let at_stop = masks
        .iter()
        .map(|m| histogram::mean_luminance(&frame, m))
        .collect();
    let shown = display(&s);
    let max_patch_error = shown
        .iter()
        .zip(&reference.b)
        .map(|(a, b)| (a[0] - b).abs() / b)
        .fold(0.0, f64::max);
    Outcome {
        gate,
        converged,
        at_stop,
        max_patch_error,
    }
}

const N_PATCHES: usize = 376;

#[test]
fn ambient_term_keeps_the_area_mean_exactly_still() {
    // AC-13: with Cohen's ambient term the area-mean exitance of a closed uniform room is the
    // converged one at every shot.
    let (mesh, direct, _) = room(0.5);
    let mut s = Southwell::new(&mesh, &direct);
    let area: f64 = mesh.patches.iter().map(|p| p.area_m2).sum();
    let mean = |s: &Southwell| {
        let shown = with_ambient(&mesh, &Southwell::grey(&s.b), &Southwell::grey(&s.db));
        shown
            .iter()
            .zip(&mesh.patches)
            .map(|(b, p)| b[0] * p.area_m2)
            .sum::<f64>()
            / area
    };
    let m0 = mean(&s);
    for _ in 0..50 {
        s.shoot();
        assert!((mean(&s) - m0).abs() / m0 < 1e-12);
    }
    assert_eq!(N_PATCHES, mesh.patches.len());
}

#[test]
fn histogram_rule_on_the_ambient_image_stops_at_once_with_a_large_error() {
    let rule = GateRule {
        histogram: Some(0.01),
        error: None,
        every: N_PATCHES / 4,
    };
    let with = run(0.5, rule, true);
    let without = run(0.5, rule, false);
    let stop_with = with.gate.stopped_at().unwrap().progress.iteration;
    let stop_without = without.gate.stopped_at().unwrap().progress.iteration;
    eprintln!(
        "ambient: stop at shot {stop_with}, mean error {:.4}, max patch error {:.4}; \
         no ambient: stop at shot {stop_without}, mean error {:.4}, max patch error {:.4}",
        with.mean_error(),
        with.max_patch_error,
        without.mean_error(),
        without.max_patch_error
    );
    // With ambient the rule fires within the first two comparisons (the image mean is a
    // pixel mean, not the area mean, so it is not exactly still)...
    assert!(stop_with <= 2 * rule.every, "{}", with.gate.csv());
    // ...with half the light unshot and patches still several percent off.
    let at = with.gate.stopped_at().unwrap().progress;
    assert!(
        at.unshot_fraction > 0.4 && at.estimated_error > 0.25,
        "{at:?}"
    );
    assert!(with.max_patch_error > 0.05, "{}", with.max_patch_error);
    // Without ambient the same checkpoints show large changes: the rule is meaningful and
    // waits much longer, ending closer to the converged picture.
    assert!(without.gate.rows[1].max_change().unwrap() > 0.1);
    assert!(stop_without >= 4 * stop_with);
    assert!(without.gate.stopped_at().unwrap().progress.estimated_error < 0.05);
    assert!(without.max_patch_error < with.max_patch_error);
}

#[test]
fn stiff_room_histogram_alone_stops_early_and_the_default_stops_only_when_safe() {
    let every = N_PATCHES;
    let alone = run(
        0.95,
        GateRule {
            histogram: Some(0.01),
            error: None,
            every,
        },
        false,
    );
    let both = run(0.95, GateRule::default_render(every), false);
    let energy = run(
        0.95,
        GateRule {
            histogram: None,
            error: Some(0.01),
            every,
        },
        false,
    );
    let a = alone.gate.stopped_at().unwrap();
    let b = both.gate.stopped_at().unwrap();
    let e = energy.gate.stopped_at().unwrap();
    eprintln!(
        "rho 0.95: histogram alone stops at shot {} (est. error {:.4}, true mean error {:.4}, max patch {:.4}); \
         energy rule at {}; default at {} (true mean error {:.4}, max patch {:.4})",
        a.progress.iteration,
        a.progress.estimated_error,
        alone.mean_error(),
        alone.max_patch_error,
        e.progress.iteration,
        b.progress.iteration,
        both.mean_error(),
        both.max_patch_error
    );
    // The histogram rule alone stops with its estimated error above 1%, and says so.
    assert!(a.progress.estimated_error > 0.01);
    assert!(
        alone.mean_error() > 0.01,
        "true error {}",
        alone.mean_error()
    );
    assert!(alone.gate.warning().unwrap().contains("estimated error"));
    // The default stops no earlier than the energy rule says is safe, and then is within 1%.
    assert!(b.progress.iteration >= e.progress.iteration);
    assert!(b.progress.estimated_error <= 0.01);
    assert!(both.mean_error() <= 0.01, "{}", both.mean_error());
    assert!(both.gate.warning().is_none());
}

#[test]
fn checkpoints_and_stop_reproduce_exactly_on_a_rerun() {
    let rule = GateRule::default_render(N_PATCHES / 2);
    let a = run(0.7, rule, false);
    let b = run(0.7, rule, false);
    assert_eq!(a.gate.csv(), b.gate.csv());
    assert_eq!(a.gate.rows, b.gate.rows);
    assert!(a.gate.rows.len() > 2);
}
