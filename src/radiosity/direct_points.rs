//! Direct illuminance at single points (calculation grids, mesh refinement) under the
//! same error budget as the patches ([`super::direct_budget`]): per luminaire a bound and
//! a point-source estimate first; the smallest bounds taken unsampled while they fit in
//! their share; the rest with a sub-source grid as fine as their share of the budget
//! asks (the five-times rule at 1 %), and shadow rays only where an occluder comes near
//! the segment to the opening.

use glam::DVec3;

use super::direct_budget::{
    Contribution, LAW, PENUMBRA_SHARE_REST, Share, Source, allocate, penumbra_budgets,
};
use super::geometry::Geometry;
use super::luminaire::FIVE_TIMES;
use super::near_field::{self, NearReceiver};
use super::penumbra::{self, Receiver};

/// Direct illuminance, lx, at `p` (unit normal `n`) from `luminaires` to relative error
/// `tol`, and the shadow rays cast: the budgeted counterpart of
/// [`super::direct::illuminance_at`], for callers that want points to a stated accuracy.
pub fn illuminance_at_within(
    geom: &Geometry,
    luminaires: &[super::Luminaire],
    p: DVec3,
    n: DVec3,
    tol: f64,
) -> (f64, u64) {
    illuminance_within(
        geom,
        &super::direct_budget::sources(luminaires),
        p,
        n,
        &[],
        tol,
    )
}

/// Illuminance, lx, at `p` with unit normal `n` to relative error `tol`, and the shadow
/// rays cast. `skip` names the patch the point lies on.
pub(super) fn illuminance_within(
    geom: &Geometry,
    sources: &[Source],
    p: DVec3,
    n: DVec3,
    skip: &[u32],
    tol: f64,
) -> (f64, u64) {
    let mut near = Vec::with_capacity(sources.len());
    let mut items = Vec::with_capacity(sources.len());
    for (l, src) in sources.iter().enumerate() {
        let v = src.lum.position - p;
        if n.dot(v) <= -src.radius_m || n.dot(v) <= 0.0 && src.radius_m == 0.0 {
            continue;
        }
        let d = v.length();
        let gap = d - src.radius_m;
        // Projected: the cosine toward any sub-source is at most (n·v + radius) / gap.
        let (half, inv2) = if gap > 0.0 {
            let cos_max = ((n.dot(v) + src.radius_m) / gap).clamp(0.0, 1.0);
            ((src.radius_m / d).asin(), cos_max / (gap * gap))
        } else {
            (std::f64::consts::PI, f64::INFINITY)
        };
        let i_max = src.bound.max_in_cone(src.lum, -v, half);
        if i_max <= 0.0 {
            continue;
        }
        let cos = if d > 0.0 {
            (n.dot(v) / d).max(0.0)
        } else {
            0.0
        };
        let est = if d > 0.0 {
            src.lum.intensity_toward_cd(-v) * cos / (d * d)
        } else {
            0.0
        };
        let bound = i_max * inv2;
        let shadows = geom
            .bvh
            .as_ref()
            .is_some_and(|b| b.near_segment(src.lum.position, p, src.radius_m, skip));
        // The five-times rule measures from the opening, not its centre.
        let d = src.distance_to_opening_m(p).max(1e-9);
        let ratio = src.size_m / d;
        let law = LAW * ratio * ratio;
        items.push(Contribution {
            est,
            bound,
            cheap_err: est.max(0.05 * bound) * law,
            shadows,
        });
        near.push((l, d, shadows));
    }
    let (shares, _) = allocate(&items, tol);
    let pen = penumbra_budgets(&items, &shares);
    let mut e = 0.0;
    let mut rays = 0;
    for (((&(l, d, shadows), it), share), pen) in near.iter().zip(&items).zip(shares).zip(pen) {
        let eps = match share {
            Share::Unsampled => {
                let at = sources[l].lum.position;
                if !shadows || !geom.blocked(at, p, skip) {
                    e += it.est;
                }
                rays += u64::from(shadows);
                continue;
            }
            Share::Within(eps) => eps,
        };
        let src = &sources[l];
        let r = eps / it.weight().max(1e-300);
        let r_law = if shadows { PENUMBRA_SHARE_REST * r } else { r };
        let cell = d * (r_law / LAW).sqrt();
        let counts = src.lum.grid_counts(FIVE_TIMES * cell);
        let subs = if near_field::needed(src, counts, cell, d) {
            let at = NearReceiver {
                at: p,
                radius_m: 0.0,
                normal: n,
            };
            near_field::sub_sources(src, counts, at, r_law)
        } else {
            src.lum.sub_source_grid(counts)
        };
        let open: f64 = subs
            .into_iter()
            .map(|(s, share)| src.lum.illuminance_from_lx(s, share, p, n))
            .sum();
        if !shadows || open <= 0.0 {
            e += open;
            continue;
        }
        // Where an occluder can lie between, the part of the opening the point sees is
        // measured on shadow rays, refined while they disagree ([`penumbra::visible`]).
        let eps_pen = pen / open;
        let at = Receiver::Point {
            at: p,
            normal: n,
            skip,
        };
        let got = open * penumbra::visible(geom, src, at, eps_pen, &mut rays).fraction;
        e += got;
    }
    (e, rays)
}
