//! The direct stage's budget on a reduced office (issue 9, item 5): tighter
//! `--direct-tolerance` values never give a larger error against a converged reference,
//! on the patches' direct light, and on the work plane down to the floor it reaches.
//!
//! fixtures/scenes/office-2x2.toml is four cells of the office's array (a luminaire, a
//! table and a chair each) at 0.5 m patches, so that a debug build solves it in seconds.

use std::path::Path;

use candela::pipeline::stages;
use candela::radiosity::grid::GridValue;
use candela::radiosity::{Direct, Geometry, Luminaire, SolveOptions, StopRule, solve};
use candela::scene::Scene;

/// The reduced office, meshed.
struct Office {
    scene: Scene,
    luminaires: Vec<Luminaire>,
    geom: Geometry,
    rho: Vec<[f64; 3]>,
}

fn office() -> Office {
    let path = Path::new("fixtures/scenes/office-2x2.toml");
    let (mut files, mut warnings) = (Vec::new(), Vec::new());
    let scene = stages::load_scene(path, &mut files, &mut warnings).unwrap();
    let luminaires: Vec<Luminaire> = stages::load_luminaires(&scene, &mut files, &mut warnings)
        .unwrap()
        .into_iter()
        .map(|x| x.2)
        .collect();
    let points = stages::occlusion_points(&scene, true);
    let mesh = stages::mesh(&scene, path, &luminaires, &points).unwrap();
    let geom = stages::geometry(&mesh, &points, &scene);
    let rho = mesh.patches.iter().map(|p| p.reflectance).collect();
    Office {
        scene,
        luminaires,
        geom,
        rho,
    }
}

/// The solve's stages as `candela solve` runs them: the direct stage at `direct_tau`, the
/// interreflection and the work plane at `tau`, stopped by `stop`.
fn solve_at(o: &Office, direct_tau: f64, tau: f64, stop: &str) -> (Direct, Vec<GridValue>) {
    let d = stages::direct(&o.geom, &o.luminaires, direct_tau);
    let opts = SolveOptions {
        hierarchy_tolerance: tau,
        stop: StopRule::parse(stop).unwrap(),
        ..Default::default()
    };
    let r = solve(&o.geom, &o.rho, &d, &opts, None).unwrap();
    let (mut grids, _) = stages::grids(&o.scene, &o.geom, &o.luminaires, &r, tau);
    (d, grids.remove(0).values)
}

/// Work-plane RMS relative error over the points outside furniture.
fn work_plane_rms(got: &[GridValue], reference: &[GridValue]) -> f64 {
    let e: Vec<f64> = got
        .iter()
        .zip(reference)
        .filter(|(_, r)| !r.inside)
        .map(|(g, r)| g.lux / r.lux - 1.0)
        .collect();
    (e.iter().map(|x| x * x).sum::<f64>() / e.len() as f64).sqrt()
}

/// Area-weighted mean relative error of the patches' direct illuminance.
fn patch_direct_error(g: &Geometry, got: &Direct, reference: &Direct) -> f64 {
    let (mut num, mut den) = (0.0, 0.0);
    for i in 0..g.len() {
        num += (got.lux[i] - reference.lux[i]).abs() * g.areas_m2[i];
        den += reference.lux[i] * g.areas_m2[i];
    }
    num / den
}

/// The interreflection's stop rule, for the reference and the runs alike: well past the
/// CLI's `error:1%`, so that where the iterations stop is not part of the difference.
const STOP: &str = "error:0.01%";

/// The reference is the direct stage at τ = 3e-3 under the same interreflection and grids
/// (hierarchy at its default 1e-3, 2,950 patches so the hierarchical path): the only
/// difference between a run and the reference is the direct stage. The work plane's direct
/// part does not depend on the direct τ (grid points take the budgeted point rule at the
/// hierarchy's tolerance); its reflected part does, through the patches, but only down to
/// a floor: measured at τ = 0.3, 0.1 and 0.03 the work-plane RMS is 5.1e-4, 4.2e-4 and
/// 5.0e-4 (4.4e-4, 3.9e-4, 3.8e-4 before the penumbrae's doubling ladder), the worst points
/// a row by the wall at y = 0.6 m, +1.2e-3, at the two loose τ, and -0.9e-3 at y = 6 m at
/// 0.03; with the hierarchy at 2e-4 in every run it stays the same, so it is not the
/// hierarchy's. Below [`WORK_PLANE_FLOOR`] the work plane's order is not asserted; the
/// patches' direct error (1.2e-2, 8.6e-3, 2.5e-3) must fall at every step.
/// The work-plane RMS error that no direct τ here goes below (see above), with a margin.
const WORK_PLANE_FLOOR: f64 = 6e-4;

#[test]
fn tighter_direct_tolerances_never_err_more_on_a_reduced_office() {
    let o = office();
    let tau = candela::radiosity::hierarchy::DEFAULT_TOLERANCE;
    let (ref_direct, ref_values) = solve_at(&o, 3e-3, tau, STOP);
    let (mut last_wp, mut last_patch) = (f64::INFINITY, f64::INFINITY);
    let mut first = None;
    for direct_tau in [0.3, 0.1, 0.03] {
        let (d, values) = solve_at(&o, direct_tau, tau, STOP);
        let wp = work_plane_rms(&values, &ref_values);
        let patch = patch_direct_error(&o.geom, &d, &ref_direct);
        eprintln!(
            "direct τ = {direct_tau}: work plane RMS {wp:.3e}, patch direct {patch:.3e}, {} rays, {} patches",
            d.rays,
            o.geom.len()
        );
        assert!(
            wp <= last_wp.max(WORK_PLANE_FLOOR),
            "τ = {direct_tau}: work plane {wp:e} after {last_wp:e}"
        );
        assert!(
            patch <= last_patch,
            "τ = {direct_tau}: patches {patch:e} after {last_patch:e}"
        );
        // Each patch's light is held to about τ of itself, so the mean is well within τ.
        assert!(patch < direct_tau, "τ = {direct_tau}: patches {patch:e}");
        (last_wp, last_patch) = (wp, patch);
        first.get_or_insert((wp, patch));
    }
    // The loosest budget is measurably worse than the tightest on the patches: the
    // ordering is not a tie at the reference's own error.
    let (wp0, patch0) = first.unwrap();
    assert!(
        last_wp <= wp0.max(WORK_PLANE_FLOOR) && last_patch < 0.5 * patch0,
        "{wp0:e}, {patch0:e}"
    );
}
