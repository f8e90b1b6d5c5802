//! The direct stage under an error budget: each patch's direct illuminance to a relative
//! error τ (the `--tolerance` of the hierarchy), with the work spent where the error is.
//!
//! [`super::direct::direct`] conserves every luminaire's flux on every patch to about
//! 1e-6, whatever that luminaire's share of the patch's light; on the 40-luminaire office
//! of issue 9 that is 5,400 samples per patch. Here each (patch, luminaire) pair is first
//! looked at as a whole, at the cost of one intensity and one bound:
//!
//! * **A bound.** The luminaire's largest intensity over the cone the patch subtends
//!   ([`IntensityBound`]) times an upper bound of the patch's solid angle. A pair bounded
//!   at 0 (the dark half of a downlight, a patch behind the luminaire) costs nothing more;
//!   the smallest bounds, while they add up to [`SKIP_SHARE`] of the patch's budget, are
//!   taken as their point-source estimate, with no sample and no shadow ray.
//! * **An error model.** At its cheapest (one sub-source, the patch as one piece) a pair
//!   errs by about `est · (LAW (S/d)² + PIECE (w/W)²)`: the point-source law (1 % at five
//!   times the opening size S, the five-times rule) and the intensity's variation across
//!   the piece (1 % at w = [`PIECE_W`] rad wide as seen from the source). Pairs whose cheap
//!   error is within their share of the budget take the cheap setting; the others share
//!   what is left in proportion to the square root of their contribution (the split that
//!   minimises samples when samples grow as 1 / error), and get a sub-source grid and
//!   piece splits fine enough for it (half of it each).
//! * **Shadow rays only where an occluder can lie** between the opening and the patch
//!   (the occluder BVH tested against the capsule around the segment between them), and
//!   **penumbrae measured, not modelled.** Such a pair always takes its share of the
//!   budget: half for the unshadowed flux (the law and the pieces, no ray), half for the
//!   part of it that gets past the occluders, measured on shadow rays between the patch's
//!   Gauss points and a grid over the opening and refined only where those rays disagree
//!   ([`super::penumbra`]). (Two earlier designs cost more than the conserving stage on
//!   the office: a model, `0.6 c/d` of the pair wherever an occluder may shadow, and
//!   halving the whole pair's sub-source grid, pieces and edge cuts included, where its
//!   rays disagreed, about a thousand rays per penumbral pair.)
//!
//! The patch fluxes then add up to the emitted flux only to within the budget. What the
//! energy balance states as the direct stage's round-off ([`super::Direct::error_lm`]) is
//! the budget's contract, τ of each patch's flux, summed (or the budget a patch spent,
//! where smaller). It is a stated figure, not a proven bound: the allocation weighs a
//! grazing pair by a twentieth of its bound, so a patch near a luminaire may be handed
//! more; the sum of the budgets handed out counted those bounds and stated six times the
//! emitted flux on the office at τ = 0.1.

use glam::DVec3;
use rayon::prelude::*;

use super::bound::IntensityBound;
use super::direct::{
    Direct, Gathered, MAX_DEPTH, PieceSamples, quarters, sample_piece, solid_angle,
};
use super::form_factor::diameter;
use super::geometry::Geometry;
use super::luminaire::{FIVE_TIMES, Luminaire};
use super::near_field::{self, NearReceiver};
use super::penumbra::{self, Receiver};

/// Of a patch's budget, the part that pairs bounded below it may take unsampled.
pub const SKIP_SHARE: f64 = 0.25;
/// Point-source law: relative error `LAW (S / d)²` for an opening of size S at d (1 % at
/// five times, as the five-times rule says; exact on the axis of a uniform disc).
pub const LAW: f64 = 0.25;
/// Intensity variation: a piece `PIECE_W` rad wide errs by about [`PIECE`]...
pub const PIECE_W: f64 = 0.5;
/// ...relative to its flux, and by the square of its width below that.
pub const PIECE: f64 = 1e-2;
/// Pieces are never wider than this as seen from a sub-source, rad, whatever the budget
/// (the model's quadratic is not trusted beyond it). It was 0.5, the conserving stage's
/// near rule, which overrode the model's 0.79 rad at τ = 0.1: on the office the patches
/// over the openings then took 5,500 samples each instead of 2,900, for the same error
/// (tests/direct_near.rs 2.0e-2 mean either way; the reduced office's patches 8.1e-3).
const MAX_PIECE_W: f64 = 1.0;

/// A luminaire with what the budget needs of it.
pub(super) struct Source<'a> {
    pub lum: &'a Luminaire,
    pub bound: IntensityBound,
    /// Radius of a sphere around the photometric centre holding every sub-source, m.
    pub radius_m: f64,
    /// The opening's largest side, m.
    pub size_m: f64,
}

impl Source<'_> {
    /// Distance from `p` to the opening's bounding box, m (0 inside it): what the
    /// five-times rule measures from. From the photometric centre instead, a ceiling 5 cm
    /// over the rim of a 0.53 m disc was 31 cm away and got a grid of 15 cm cells.
    pub fn distance_to_opening_m(&self, p: DVec3) -> f64 {
        let lum = self.lum;
        let local = lum.rotation.transpose() * (p - lum.position);
        let half = DVec3::from_array(lum.opening_sizes_m()) * 0.5;
        (local.abs() - half).max(DVec3::ZERO).length()
    }
}

/// The luminaires with their bounds (in parallel, in order).
pub(super) fn sources(luminaires: &[Luminaire]) -> Vec<Source<'_>> {
    luminaires
        .par_iter()
        .map(|lum| {
            let (l, w) = lum.opening_m;
            let h = lum.opening_height_m;
            Source {
                lum,
                bound: IntensityBound::new(lum),
                radius_m: 0.5 * (l * l + w * w + h * h).sqrt(),
                size_m: lum.opening_size_m(),
            }
        })
        .collect()
}

/// One (patch, luminaire) pair before sampling.
#[derive(Debug, Clone, Copy)]
struct Pair {
    lum: usize,
    /// Point-source estimate, lm (unshadowed).
    est_lm: f64,
    /// Upper bound, lm.
    bound_lm: f64,
    /// Error at the cheapest setting, lm (model).
    cheap_err_lm: f64,
    /// Its two parts, relative: the point-source law's and the single piece's.
    law: f64,
    piece: f64,
    /// Distance from the opening's box to the patch's nearest part (about), m.
    near_m: f64,
    /// An occluder can lie between the opening and the patch.
    shadows: bool,
}

/// Run the direct stage to relative error `tolerance` per patch (in parallel; results in
/// patch order, the same on any number of threads).
pub fn direct_within(geom: &Geometry, luminaires: &[Luminaire], tolerance: f64) -> Direct {
    let tol = if tolerance.is_finite() {
        tolerance.max(1e-9)
    } else {
        1e-3
    };
    let sources = sources(luminaires);
    let per_patch: Vec<(Gathered, f64)> = (0..geom.len())
        .into_par_iter()
        .map(|i| gather(geom, i, &sources, tol))
        .collect();
    let lux: Vec<f64> = per_patch
        .iter()
        .zip(&geom.areas_m2)
        .map(|((g, _), &a)| if a > 0.0 { g.flux_lm / a } else { 0.0 })
        .collect();
    let incident_lm = lux.iter().zip(&geom.areas_m2).map(|(e, a)| e * a).sum();
    Direct {
        lux,
        emitted_lm: luminaires.iter().map(|l| l.flux_lm()).sum(),
        incident_lm,
        rays: per_patch.iter().map(|x| x.0.rays).sum(),
        samples: per_patch.iter().map(|x| x.0.samples).sum(),
        error_lm: per_patch.iter().map(|x| x.1).sum(),
    }
}

/// The pairs of patch `i` that can receive anything, with their estimates.
fn pairs_of(geom: &Geometry, i: usize, sources: &[Source]) -> Vec<Pair> {
    let (c, n, a) = (geom.centroids[i], geom.normals[i], geom.areas_m2[i]);
    let rp = 0.5 * geom.diameters_m[i];
    let mut out = Vec::new();
    for (l, src) in sources.iter().enumerate() {
        let v = src.lum.position - c;
        // Every sub-source behind the patch's plane (or in it): nothing arrives.
        if n.dot(v) <= -src.radius_m || n.dot(v) <= 0.0 && src.radius_m == 0.0 {
            continue;
        }
        let d = v.length();
        let reach = rp + src.radius_m;
        let gap = d - reach;
        let half = if gap > 0.0 {
            (reach / d).asin()
        } else {
            std::f64::consts::PI
        };
        let i_max = src.bound.max_in_cone(src.lum, -v, half);
        if i_max <= 0.0 {
            continue;
        }
        // The patch's solid angle, projected: every patch point lies in its plane, so the
        // cosine toward any sub-source is at most (n·v + radius) / gap. (Without the
        // cosine, the grazing ceiling far from a luminaire 5 cm below it was bounded at
        // ten times what it can receive, and the budget with it.)
        let omega = if gap > 0.0 {
            let cos_max = ((n.dot(v) + src.radius_m) / gap).clamp(0.0, 1.0);
            (a / (gap * gap)).min(std::f64::consts::TAU) * cos_max
        } else {
            std::f64::consts::TAU
        };
        let cos = (n.dot(v) / d).max(0.0);
        let est = if d > 0.0 {
            src.lum.intensity_toward_cd(-v) * a * cos / (d * d)
        } else {
            0.0
        };
        let near = (src.distance_to_opening_m(c) - rp).max(1e-9);
        // The pieces' width as seen from the source (its sub-sources split them further).
        let w = geom.diameters_m[i] / (d - rp).max(1e-9);
        let shadows = geom
            .bvh
            .as_ref()
            .is_some_and(|b| b.near_segment(src.lum.position, c, reach, &[i as u32]));
        let law = LAW * (src.size_m / near).powi(2);
        let piece = PIECE * (w / PIECE_W).powi(2);
        let bound_lm = i_max * omega;
        out.push(Pair {
            lum: l,
            est_lm: est,
            bound_lm,
            cheap_err_lm: est.max(0.05 * bound_lm) * (law + piece),
            law,
            piece,
            near_m: near,
            shadows,
        });
    }
    out
}

/// One luminaire's contribution to a receiver before anything is sampled, in the
/// receiver's unit (lm for a patch, lx for a point).
#[derive(Debug, Clone, Copy)]
pub(super) struct Contribution {
    /// Point-source estimate, unshadowed.
    pub est: f64,
    /// Upper bound.
    pub bound: f64,
    /// The error model's figure at the cheapest setting.
    pub cheap_err: f64,
    /// An occluder can lie between: the penumbra's error is known only once its shadow
    /// rays are cast, so the contribution always takes its share of the budget.
    pub shadows: bool,
}

impl Contribution {
    /// What the budget is relative to: a grazing pair whose centre direction is dark
    /// counts with a twentieth of its bound.
    pub fn weight(&self) -> f64 {
        // A point inside the sphere around the opening has no finite bound.
        if self.bound.is_finite() {
            self.est.max(0.05 * self.bound)
        } else {
            self.est
        }
    }
}

/// How a contribution is to be computed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) enum Share {
    /// Taken as its estimate: its bound fits in [`SKIP_SHARE`] of the budget.
    Unsampled,
    /// Sampled to within this error.
    Within(f64),
}

/// Split a receiver's budget, `tol` times its total, among its contributions (see the
/// module documentation); per contribution in input order, and the budget spent.
pub(super) fn allocate(items: &[Contribution], tol: f64) -> (Vec<Share>, f64) {
    let mut shares = vec![Share::Unsampled; items.len()];
    let total: f64 = items.iter().map(Contribution::weight).sum();
    if total <= 0.0 {
        return (shares, 0.0);
    }
    // The smallest bounds first, unsampled while they fit in their share of the budget.
    let mut order: Vec<usize> = (0..items.len()).collect();
    order.sort_by(|&a, &b| items[a].bound.total_cmp(&items[b].bound).then(a.cmp(&b)));
    let mut skipped = 0.0;
    let mut first = 0;
    for &k in &order {
        // An unbounded contribution (a point inside the opening's sphere) is never skipped.
        let bound = items[k].bound;
        if !bound.is_finite() || skipped + bound > SKIP_SHARE * tol * total {
            break;
        }
        skipped += items[k].bound;
        first += 1;
    }
    let mut spent = skipped;
    let mut rest = order[first..].to_vec();
    // Cheap error per unit of √weight, ascending: the budget is handed out in that order.
    // Contributions that may be shadowed come last: they always take their share.
    let key = |k: usize| {
        if items[k].shadows {
            f64::INFINITY
        } else {
            items[k].cheap_err / items[k].weight().sqrt()
        }
    };
    rest.sort_by(|&a, &b| key(a).total_cmp(&key(b)).then(a.cmp(&b)));
    let mut left = (tol * total - skipped).max(0.0);
    let mut roots: f64 = rest.iter().map(|&k| items[k].weight().sqrt()).sum();
    let mut shared = false;
    for k in rest {
        let it = &items[k];
        let fair = if roots > 0.0 {
            left * it.weight().sqrt() / roots
        } else {
            0.0
        };
        if !shared && !it.shadows && it.cheap_err <= fair {
            // The cheap setting is good enough: it spends only its own error.
            left -= it.cheap_err;
            roots -= it.weight().sqrt();
            spent += it.cheap_err;
        } else {
            // From here on every contribution needs more than its cheap setting: they
            // share what is left (fixed before any of them takes its part).
            shared = true;
            spent += fair;
        }
        shares[k] = Share::Within(fair);
    }
    (shares, spent)
}

/// The penumbra's part of each sampled contribution's budget that may be shadowed, in the
/// receiver's unit (0 for the others).
///
/// The visibility estimates of different luminaires err independently of each other (a
/// different shadow, measured on its own rays), so their errors add in quadrature, not
/// in sum: the part of the budget handed to them in sum, `E = (1 − REST) Σ eps_k`, is
/// split as `eps_k = E √(w_k / W)` (`W` the sum of their weights), whose root sum of
/// squares is `E` again. Of `N` equal luminaires each may then err `√N` times what the
/// linear split allowed; that is where the office's penumbral rays went. (The law's and
/// the pieces' errors have a sign the geometry fixes, so they keep the linear split.)
pub(super) fn penumbra_budgets(items: &[Contribution], shares: &[Share]) -> Vec<f64> {
    let sampled = |k: usize| match shares[k] {
        Share::Within(eps) if items[k].shadows => Some(eps),
        _ => None,
    };
    let (mut total, mut w) = (0.0, 0.0);
    for (k, it) in items.iter().enumerate() {
        if let Some(eps) = sampled(k) {
            total += eps;
            w += it.weight();
        }
    }
    let e = (1.0 - PENUMBRA_SHARE_REST) * total;
    (0..items.len())
        .map(|k| match sampled(k) {
            Some(_) if w > 0.0 => e * (items[k].weight() / w).sqrt(),
            _ => 0.0,
        })
        .collect()
}

/// What patch `i` receives, and its stated error, lm (see the module documentation).
fn gather(geom: &Geometry, i: usize, sources: &[Source], tol: f64) -> (Gathered, f64) {
    let mut out = Gathered::default();
    if geom.polys[i].len() < 3 {
        return (out, 0.0);
    }
    let pairs = pairs_of(geom, i, sources);
    let items: Vec<Contribution> = pairs
        .iter()
        .map(|p| Contribution {
            est: p.est_lm,
            bound: p.bound_lm,
            cheap_err: p.cheap_err_lm,
            shadows: p.shadows,
        })
        .collect();
    let (shares, spent) = allocate(&items, tol);
    let pen = penumbra_budgets(&items, &shares);
    for ((p, share), eps_pen) in pairs.iter().zip(shares).zip(pen) {
        match share {
            Share::Unsampled => {
                // Unsampled, but not unshadowed: a faint luminaire behind a table still
                // leaves the floor under it dark (one ray, centre to centre, where an
                // occluder can lie between).
                let (a, b) = (sources[p.lum].lum.position, geom.centroids[i]);
                let skip = [i as u32];
                if p.shadows {
                    out.rays += 1;
                    if geom.blocked(a, b, &skip) {
                        continue;
                    }
                }
                out.flux_lm += p.est_lm;
            }
            Share::Within(eps) => {
                let budget = Budget {
                    eps_lm: eps,
                    penumbra_lm: eps_pen,
                };
                pair_flux(geom, i, &sources[p.lum], p, budget, &mut out);
            }
        }
    }
    let stated = spent.min(tol * out.flux_lm.abs());
    (out, stated)
}

/// A sampled pair's budget, lm.
#[derive(Debug, Clone, Copy)]
struct Budget {
    /// Its share of the patch's budget ([`allocate`]); where it may be shadowed, the law
    /// and the pieces take [`PENUMBRA_SHARE_REST`] of it.
    eps_lm: f64,
    /// What its penumbra may err ([`penumbra_budgets`]).
    penumbra_lm: f64,
}

/// How far a pair's pieces may be split.
#[derive(Debug, Clone, Copy)]
struct Ctl {
    level: u32,
    /// A piece wider than this as seen from its sub-source (rad) is split.
    max_w: f64,
}

/// Flux onto patch `i` from one luminaire to within `eps_lm` (model).
///
/// The point-source law and the pieces take the budget where no occluder can lie; where
/// one can, they take half of it for the unshadowed flux and the penumbra the other half,
/// measured rather than modelled: the part of the opening the patch sees is found on
/// shadow rays ([`penumbra::visible`]), refined only while they disagree.
fn pair_flux(
    geom: &Geometry,
    i: usize,
    src: &Source,
    p: &Pair,
    budget: Budget,
    out: &mut Gathered,
) {
    let eps_lm = budget.eps_lm;
    let weight = p.est_lm.max(0.05 * p.bound_lm);
    let r = if weight > 0.0 { eps_lm / weight } else { 1.0 };
    let r_model = if p.shadows {
        PENUMBRA_SHARE_REST * r
    } else {
        r
    };
    // The relative budget split between the point-source law and the pieces as their
    // cheap errors are (a pair whose cheap error fits gets one sub-source and one piece),
    // but never below a quarter each: a ceiling over the opening, whose law error is
    // thousands of times its pieces', otherwise split each piece 4^8 times.
    let sum = p.law + p.piece;
    let to_law = if sum > 0.0 {
        (p.law / sum).clamp(0.25, 0.75)
    } else {
        0.5
    };
    let (r_law, r_piece) = (r_model * to_law, r_model * (1.0 - to_law));
    let cell = p.near_m * (r_law / LAW).sqrt();
    let max_w = (PIECE_W * (r_piece / PIECE).sqrt()).clamp(1e-3, MAX_PIECE_W);
    let poly = &geom.polys[i];
    let pieces: Vec<Vec<DVec3>> = if poly.len() <= 4 {
        vec![poly.clone()]
    } else {
        (1..poly.len() - 1)
            .map(|k| vec![poly[0], poly[k], poly[k + 1]])
            .collect()
    };
    let counts = src.lum.grid_counts(FIVE_TIMES * cell);
    // Nearer than the capped grid can serve (a ceiling over the luminaire), the opening is
    // taken whole ([`near_field`]).
    let subs = if near_field::needed(src, counts, cell, p.near_m) {
        let rp = 0.5 * geom.diameters_m[i];
        let at = NearReceiver {
            at: geom.centroids[i],
            radius_m: rp,
            normal: geom.normals[i],
        };
        near_field::sub_sources(src, counts, at, r_law)
    } else {
        src.lum.sub_source_grid(counts)
    };
    let open = grid_flux(geom, i, src, &subs, max_w, &pieces, out);
    if !p.shadows || open <= 0.0 {
        out.flux_lm += open;
        return;
    }
    let eps_pen = budget.penumbra_lm / open;
    let seen = penumbra::visible(geom, src, Receiver::Patch(i), eps_pen, &mut out.rays);
    out.flux_lm += open * seen.fraction;
}

/// Of a shadowed pair's budget, the share the point-source law and the pieces take; the
/// penumbra's visibility refinement has the rest.
pub const PENUMBRA_SHARE_REST: f64 = 0.5;

/// The pair's unshadowed flux from the sub-sources `subs` (position, share), lm (samples
/// counted in `out`).
fn grid_flux(
    geom: &Geometry,
    i: usize,
    src: &Source,
    subs: &[(DVec3, f64)],
    max_w: f64,
    pieces: &[Vec<DVec3>],
    out: &mut Gathered,
) -> f64 {
    let mut g = Gathered::default();
    let flux = subs
        .iter()
        .map(|&(s, share)| sub_source_flux(geom, i, src, s, share, max_w, pieces, &mut g))
        .sum();
    out.samples += g.samples;
    flux
}

/// Unshadowed flux onto patch `i` from `share` of the luminaire's intensity emitted at
/// `s`, lm (samples counted in `out`).
#[allow(clippy::too_many_arguments)]
fn sub_source_flux(
    geom: &Geometry,
    i: usize,
    src: &Source,
    s: DVec3,
    share: f64,
    max_w: f64,
    pieces: &[Vec<DVec3>],
    out: &mut Gathered,
) -> f64 {
    if geom.normals[i].dot(s - geom.polys[i][0]) <= 0.0 {
        return 0.0;
    }
    let mut g = Gathered::default();
    let ctl = Ctl { level: 0, max_w };
    for piece in pieces {
        piece_flux(geom, i, src, s, share, piece, ctl, &mut g);
    }
    out.samples += g.samples;
    g.flux_lm
}

/// Unshadowed flux from the sub-source at `s` onto `piece` of patch `i`: exact solid
/// angle times the weighted mean intensity at its sample points, split while wider than
/// `ctl.max_w` as seen from the sub-source.
#[allow(clippy::too_many_arguments)]
fn piece_flux(
    geom: &Geometry,
    i: usize,
    src: &Source,
    s: DVec3,
    share: f64,
    piece: &[DVec3],
    ctl: Ctl,
    out: &mut Gathered,
) {
    let lum = src.lum;
    let size = diameter(piece);
    let centre = piece.iter().copied().sum::<DVec3>() / piece.len() as f64;
    let to_centre = centre - s;
    let dist = (to_centre.length() - 0.5 * size).max(0.0);
    // A piece the luminaire sends nothing toward (the ceiling beside a downlight) costs a
    // bound, not splits and samples.
    let half = if dist > 0.0 {
        (0.5 * size / (dist + 0.5 * size)).asin()
    } else {
        std::f64::consts::PI
    };
    if src.bound.max_in_cone(lum, to_centre, half) <= 0.0 {
        return;
    }
    if ctl.level < MAX_DEPTH && size > ctl.max_w * dist {
        let next = Ctl {
            level: ctl.level + 1,
            ..ctl
        };
        for sub in quarters(piece) {
            piece_flux(geom, i, src, s, share, &sub, next, out);
        }
        return;
    }
    let PieceSamples { num, wsum, .. } = sample_piece(geom, i, lum, s, piece, false, out);
    if wsum > 0.0 && num > 0.0 {
        out.flux_lm += share * solid_angle(s, piece).abs() * (num / wsum);
    }
}
