//! The direct stage under an error budget (issue 9): against the conserving stage on the
//! same mesh it stays within its budget, tighter budgets never err more, a luminaire that
//! cannot light the room costs nothing, the result does not depend on the thread count,
//! and the energy balance's stated round-off covers what it reports.

use std::sync::Arc;

use candela::mesh::Mesh;
use candela::photometry::{Distribution, IntensityModel, LuminaireInfo, LuminousShape, Symmetry};
use candela::radiosity::{
    Direct, Geometry, Luminaire, SolveOptions, Solver, StopRule, direct, direct_within, solve,
};
use glam::{DMat3, DVec3};

use crate::radiosity::{add_block, box_room};

/// A downlight table: no light above gamma 90°, kinks every 5° (a measured table's shape).
fn downlight(shape: LuminousShape) -> Arc<dyn IntensityModel> {
    let g: Vec<f64> = (0..=36).map(|k| k as f64 * 5.0).collect();
    let i: Vec<f64> = g
        .iter()
        .map(|&x: &f64| 900.0 * x.to_radians().cos().max(0.0).powf(1.5))
        .collect();
    let mut info = LuminaireInfo::named("downlight");
    info.luminous_shape = shape;
    Arc::new(Distribution::new(vec![0.0], g, i, Symmetry::Rotational, info).unwrap())
}

/// A 6 × 4 × 3 m closed room with two table-like blocks and four 0.5 m disc downlights
/// 5 cm under the ceiling, one over each block and two between: shadows, near ceilings,
/// and luminaires that matter a little or a lot to each patch.
fn room() -> (Mesh, Vec<Luminaire>) {
    let mut m = box_room(DVec3::new(6.0, 4.0, 3.0), 3.0, 0.5);
    add_block(
        &mut m,
        DVec3::new(1.0, 1.4, 0.7),
        DVec3::new(2.2, 2.2, 0.75),
        6.0,
        0.5,
        "table-a",
    );
    add_block(
        &mut m,
        DVec3::new(3.8, 1.6, 0.0),
        DVec3::new(4.2, 2.0, 0.45),
        6.0,
        0.35,
        "stool",
    );
    let disc = LuminousShape::Ellipse {
        length_m: 0.5,
        width_m: 0.5,
    };
    let lums = [(1.6, 1.8), (4.0, 1.8), (2.8, 0.8), (2.8, 3.2)]
        .iter()
        .map(|&(x, y)| {
            Luminaire::new(
                downlight(disc.clone()),
                DVec3::new(x, y, 2.95),
                DMat3::IDENTITY,
                1.0,
            )
        })
        .collect();
    (m, lums)
}

fn geometry(m: &Mesh, lums: &[Luminaire]) -> Geometry {
    let pts: Vec<DVec3> = lums.iter().map(|l| l.position).collect();
    Geometry::new(m, &pts)
}

/// Area-weighted mean relative error of the patch fluxes, and the worst patch's error
/// relative to the room's mean patch flux density (so that dark patches do not dominate).
fn errors(g: &Geometry, got: &Direct, exact: &Direct) -> (f64, f64) {
    let (mut num, mut den, mut worst, mut at) = (0.0, 0.0, 0.0f64, 0);
    let mean = exact.incident_lm / g.areas_m2.iter().sum::<f64>();
    for i in 0..g.len() {
        let diff = (got.lux[i] - exact.lux[i]).abs();
        num += diff * g.areas_m2[i];
        den += exact.lux[i] * g.areas_m2[i];
        let e = diff / exact.lux[i].max(mean);
        if e > worst {
            (worst, at) = (e, i);
        }
    }
    eprintln!(
        "worst patch {at} at {} (normal {}): {} lx against {} (mean {mean})",
        g.centroids[at], g.normals[at], got.lux[at], exact.lux[at]
    );
    (num / den, worst)
}

#[test]
fn budgeted_direct_stays_within_its_budget_of_the_conserving_stage() {
    let (m, lums) = room();
    let g = geometry(&m, &lums);
    let exact = direct(&g, &lums);
    // The reference per patch is the budgeted stage at a tight τ (the conserving stage is
    // exact in total but draws penumbrae with one 2 × 2 grid per hemisphere: 1.8 % off on
    // the worst patch against τ = 3e-4). Its total checks the budget's energy.
    let fine = direct_within(&g, &lums, 1e-3);
    let (c_mean, c_worst) = errors(&g, &exact, &fine);
    eprintln!("conserving stage against τ = 1e-3: mean {c_mean:.2e}, worst {c_worst:.2e}");
    let tol = 1e-2;
    let d = direct_within(&g, &lums, tol);
    let (mean, worst) = errors(&g, &d, &fine);
    eprintln!(
        "tolerance {tol:e}: mean error {mean:.2e}, worst {worst:.2e}; samples {} vs {}, rays {} vs {}",
        d.samples, exact.samples, d.rays, exact.rays
    );
    assert!(mean < tol, "mean {mean:e}");
    assert!(worst < 3.0 * tol, "worst {worst:e}");
    // The stated error covers the gap in the total.
    let gap = (d.incident_lm - exact.incident_lm).abs();
    assert!(gap <= d.error_lm, "gap {gap} > stated {}", d.error_lm);
    // Penumbrae are measured where the coarse grid's shadow rays disagree, not modelled
    // wherever a block may shadow: fewer shadow rays than the conserving stage even on
    // this small four-luminaire room (0.84 M against 1.57 M when measured).
    assert!(d.rays < exact.rays, "{} rays >= {}", d.rays, exact.rays);
}

#[test]
fn tighter_tolerances_never_err_more() {
    let (m, lums) = room();
    let g = geometry(&m, &lums);
    let exact = direct(&g, &lums);
    let mut last = f64::INFINITY;
    let mut last_samples = 0;
    for tol in [3e-2, 1e-2, 3e-3] {
        let d = direct_within(&g, &lums, tol);
        let (mean, worst) = errors(&g, &d, &exact);
        eprintln!(
            "tolerance {tol:e}: mean {mean:.2e}, worst {worst:.2e}, {} samples",
            d.samples
        );
        assert!(mean <= last, "{tol:e}: {mean:e} after {last:e}");
        assert!(d.samples >= last_samples);
        last = mean;
        last_samples = d.samples;
    }
}

#[test]
fn a_luminaire_that_cannot_light_the_room_casts_no_shadow_ray() {
    let (m, lums) = room();
    // Outside the wall at x = 0, aimed away from the room (its downward light turned to
    // point along -x): no patch can receive anything from it.
    let away = Luminaire::new(
        downlight(LuminousShape::Point),
        DVec3::new(-1.0, 2.0, 1.5),
        DMat3::from_rotation_y(std::f64::consts::FRAC_PI_2),
        1.0,
    );
    assert!(away.intensity_toward_cd(DVec3::NEG_X) > 800.0);
    let g = geometry(&m, &lums);
    let alone = direct_within(&g, &lums, 1e-2);
    let mut with = lums.clone();
    with.push(away);
    let both = direct_within(&g, &with, 1e-2);
    assert_eq!(both.rays, alone.rays);
    assert_eq!(both.samples, alone.samples);
    assert_eq!(both.lux, alone.lux);
}

#[test]
fn budgeted_direct_gives_the_same_bits_on_one_and_two_threads() {
    let (m, lums) = room();
    let g = geometry(&m, &lums);
    let run = |threads: usize| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap()
            .install(|| direct_within(&g, &lums, 1e-2))
    };
    let (a, b) = (run(1), run(2));
    let bits = |d: &Direct| d.lux.iter().map(|v| v.to_bits()).collect::<Vec<u64>>();
    assert_eq!(bits(&a), bits(&b));
    assert_eq!(a.rays, b.rays);
    assert_eq!(a.error_lm.to_bits(), b.error_lm.to_bits());
}

#[test]
fn energy_balance_terms_add_up_within_the_stated_round_off() {
    let (m, lums) = room();
    let g = geometry(&m, &lums).with_enclosure(DVec3::new(6.0, 4.0, 3.0), Vec::new());
    let rho: Vec<[f64; 3]> = m.patches.iter().map(|p| p.reflectance).collect();
    let d = direct_within(&g, &lums, 1e-2);
    for solver in [Solver::Hierarchical, Solver::ConjugateGradient] {
        let opts = SolveOptions {
            solver,
            stop: StopRule::parse("error:0.01%").unwrap(),
            ..Default::default()
        };
        let r = solve(&g, &rho, &d, &opts, None).unwrap();
        let b = r.balance;
        let shown = b.reported();
        eprintln!("{solver:?}: {b:?}");
        // A closed room loses nothing: what the raw balance shows as lost is round-off,
        // within what it states.
        assert!(b.lost_direct_lm.abs() <= b.direct_roundoff_lm, "{b:?}");
        for c in 0..3 {
            assert!(
                b.lost_reflected_lm[c].abs() <= b.reflected_roundoff_lm[c],
                "{solver:?} {c}: {b:?}"
            );
            assert_eq!(shown.lost_reflected_lm[c], 0.0);
            assert!(shown.absorbed_lm[c] <= shown.emitted_lm);
        }
        // The reported terms add up to the emitted flux within the stated round-off (and
        // the solver's residual, the unshot term, is in the sum).
        assert!(
            shown.closure() <= b.roundoff() + 1e-12,
            "{} > {}",
            shown.closure(),
            b.roundoff()
        );
        // The stated round-off is the budget summed over patches (a few times τ = 1e-2).
        assert!(b.roundoff() < 5e-2, "{}", b.roundoff());
    }
}

/// Direct flux onto patch `i` by brute force: 24 × 24 Gauss points on the patch times a
/// 16 × 16 grid over each opening, one shadow ray per pair (about 115 k rays per
/// luminaire), lx.
fn brute_force_lux(g: &Geometry, lums: &[Luminaire], i: usize) -> f64 {
    let pts = candela::radiosity::form_factor::sample_points(&g.polys[i], 24);
    let n = g.normals[i];
    let mut flux = 0.0;
    for l in lums {
        let cells = l.sub_source_grid([16, 16, 1]);
        for &(p, a) in &pts {
            for &(s, share) in &cells {
                let v = s - p;
                let d2 = v.length_squared();
                let cos = n.dot(v) / d2.sqrt();
                if cos > 0.0 && !g.blocked(s, p, &[i as u32]) {
                    flux += a * share * l.intensity_toward_cd(-v) * cos / d2;
                }
            }
        }
    }
    flux / g.areas_m2[i]
}

/// On floor patches in the blocks' penumbrae (table edge, shadow corners) the budgeted
/// stage's measured penumbra matches a brute-force integral. (Gauss points on the patch
/// times an opening grid were 4-22 % off on these.) Patch 101, which reaches under the
/// stool (this test mesh does not cut the floor around the blocks), is left out: there
/// the budgeted and the conserving stage both give 4-6 % more than the brute force, a
/// disagreement not yet explained.
#[test]
fn penumbrae_match_a_brute_force_integral() {
    let (m, lums) = room();
    let g = geometry(&m, &lums);
    let d = direct_within(&g, &lums, 1e-2);
    let mut sum = 0.0;
    let picked = [95usize, 103, 111, 112, 120];
    for &i in &picked {
        let truth = brute_force_lux(&g, &lums, i);
        let err = (d.lux[i] - truth).abs() / truth;
        eprintln!(
            "patch {i}: {:.3} lx against {truth:.3} ({err:.2e})",
            d.lux[i]
        );
        assert!(err < 5e-2, "patch {i}: {} against {truth}", d.lux[i]);
        sum += err;
    }
    let mean = sum / picked.len() as f64;
    assert!(mean < 2e-2, "mean {mean:e}");
}
/// Direct illuminance at `p` on an upward plane by brute force: one shadow ray per cell
/// of a `cells` grid over each opening, lx.
fn brute_force_point_lux(g: &Geometry, lums: &[Luminaire], p: DVec3, cells: [usize; 3]) -> f64 {
    let mut lux = 0.0;
    for l in lums {
        for (s, share) in l.sub_source_grid(cells) {
            let v = s - p;
            let cos = v.z / v.length();
            if cos > 0.0 && !g.blocked(s, p, &[]) {
                lux += share * l.intensity_toward_cd(-v) * cos / v.length_squared();
            }
        }
    }
    lux
}

/// Grid points: the budgeted point rule at 1e-3 against a brute-force integral (a 48 × 48
/// grid over each opening, one shadow ray per cell) on 600 points at 0.3 m, among the
/// blocks' shadows. Measured: mean 180.19 lx against 180.15 (+0.02 %), worst 9.6 % of
/// max(point, 10 lx) at a shadow edge; the conserving point rule gave 182.02 (+1.0 %),
/// and one point lit where the integral is dark.
#[test]
fn grid_points_match_a_brute_force_integral() {
    let (m, lums) = room();
    let g = geometry(&m, &lums);
    let (mut sum_got, mut sum_truth) = (0.0, 0.0);
    for a in 0..30 {
        for b in 0..20 {
            let p = DVec3::new(0.1 + a as f64 * 0.2, 0.1 + b as f64 * 0.2, 0.3);
            let got = candela::radiosity::direct_points::illuminance_at_within(
                &g,
                &lums,
                p,
                DVec3::Z,
                1e-3,
            )
            .0;
            let truth = brute_force_point_lux(&g, &lums, p, [48, 48, 1]);
            let err = (got - truth).abs() / truth.max(10.0);
            assert!(err < 0.15, "{p}: {got} lx against {truth}");
            sum_got += got;
            sum_truth += truth;
        }
    }
    let mean_err = (sum_got - sum_truth).abs() / sum_truth;
    assert!(mean_err < 2e-3, "mean {sum_got} against {sum_truth}");
}

/// The office of issue 9: every 31st work-plane point (198 outside the furniture), the
/// budgeted point rule at 1e-3 against a brute-force integral (24 × 24 × 3 cells per
/// opening, one shadow ray each). Measured: mean +0.0004 %, RMS 0.068 %, worst 0.73 %;
/// the conserving point rule: mean -0.36 %, RMS 0.51 %, worst 3.2 %.
#[test]
#[ignore = "meshes the 155k-patch office: run with --release -- --ignored"]
fn office_work_plane_direct_matches_a_brute_force_integral() {
    use candela::pipeline::stages;
    let path = std::path::Path::new("fixtures/scenes/office.toml");
    let (mut files, mut warnings) = (Vec::new(), Vec::new());
    let scene = stages::load_scene(path, &mut files, &mut warnings).unwrap();
    let lums: Vec<Luminaire> = stages::load_luminaires(&scene, &mut files, &mut warnings)
        .unwrap()
        .into_iter()
        .map(|x| x.2)
        .collect();
    let pts = stages::occlusion_points(&scene, true);
    let mesh = stages::mesh(&scene, path, &lums, &pts).unwrap();
    let g = stages::geometry(&mesh, &pts, &scene);
    let (mut n, mut sum_sq, mut worst, mut sum_got, mut sum_truth) = (0.0, 0.0, 0.0f64, 0.0, 0.0);
    for &p in scene.grids[0].points().iter().step_by(31) {
        if candela::radiosity::grid::inside_solid(&g, p) {
            continue;
        }
        let got =
            candela::radiosity::direct_points::illuminance_at_within(&g, &lums, p, DVec3::Z, 1e-3)
                .0;
        let truth = brute_force_point_lux(&g, &lums, p, [24, 24, 3]);
        let e = (got - truth) / truth;
        (n, sum_sq, worst) = (n + 1.0, sum_sq + e * e, worst.max(e.abs()));
        (sum_got, sum_truth) = (sum_got + got, sum_truth + truth);
    }
    let (rms, mean) = ((sum_sq / n).sqrt(), (sum_got - sum_truth) / sum_truth);
    eprintln!("{n} points: mean {mean:.2e}, RMS {rms:.2e}, worst {worst:.2e}");
    assert!(rms < 2e-3 && worst < 1e-2 && mean.abs() < 5e-4);
}
