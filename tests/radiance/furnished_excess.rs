//! Issue 15's furnished-room excess, against the Monte Carlo reference instead of a noisy
//! Radiance run: candela's interreflected light in a furnished room with several kinds of
//! luminaire must agree with an unbiased estimate of the same scene to within a bound
//! set by that estimate's stated standard error, well under the 3 % once reported.
//!
//! No Radiance is needed: the reference is `radiosity::monte_carlo` on candela's own
//! polygons, reflectances and point luminaires (it shares no form factor, hierarchy or
//! solver with candela's answer). The bound is 4 standard errors of the Monte Carlo mean
//! plus 0.5 % for candela's discretisation (piecewise-constant exitance on its default
//! mesh; `cargo bench --bench radiance` measures it at -0.2 to +0.4 % on these scenes).

use candela::radiosity::monte_carlo::{PathOptions, mean_reflected};

use super::common::{CandelaRun, Case, candela_grids, mean, monte_carlo_grids, work_dir};

/// Paths per point: 32 points give a standard error of about 0.3 % of the mean.
const PATHS: u32 = 16384;

#[test]
fn furnished_room_excess_against_monte_carlo() {
    let dir = work_dir("furnished_excess_mc");
    let scene = Case::SmallFurnished.scene(&dir, 4);
    let (grids, _) = candela_grids(&scene, &CandelaRun::default());
    let opts = PathOptions {
        paths_per_point: PATHS,
        seed: 1,
        ..Default::default()
    };
    let mc = monte_carlo_grids(&scene, &opts);
    let (mut ours, mut theirs) = (Vec::new(), Vec::new());
    for (values, est) in grids.iter().zip(&mc) {
        for (v, e) in values.iter().zip(est) {
            if v.inside {
                continue;
            }
            // The direct part is the same law in both: only the reflected part is tested.
            let d = (v.direct_lux - e.direct_lux).abs();
            assert!(d <= 1e-9 * e.direct_lux + 1e-12, "{v:?} against {e:?}");
            ours.push(v.lux - v.direct_lux);
            theirs.push(*e);
        }
    }
    let (mc_mean, mc_se) = mean_reflected(&theirs);
    let candela = mean(&ours);
    let bound = 4.0 * mc_se + 0.005 * mc_mean;
    eprintln!(
        "SmallFurnished, {} points: candela {candela:.3} lx, Monte Carlo {mc_mean:.3} lx \
         +- {mc_se:.3} ({:+.2} %), bound {:.2} %",
        ours.len(),
        100.0 * (candela - mc_mean) / mc_mean,
        100.0 * bound / mc_mean
    );
    // The test could catch the excess: its bound is well under 3 %.
    assert!(bound < 0.02 * mc_mean, "bound {bound} of {mc_mean}");
    assert!(
        (candela - mc_mean).abs() <= bound,
        "interreflected light {candela:.3} lx against the Monte Carlo {mc_mean:.3} lx \
         ({:+.2} %), more than the bound {:.2} %",
        100.0 * (candela - mc_mean) / mc_mean,
        100.0 * bound / mc_mean
    );
}
