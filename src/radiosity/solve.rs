//! The interreflection solvers.
//!
//! * **Progressive refinement** (Southwell shooting): the patch with the most unshot flux
//!   shoots next, its form-factor row computed when first needed (and cached while memory
//!   allows). With overshooting (Feda–Purgathofer) the shooter also sends what it will
//!   receive from the patches still holding unshot light, `ρ_i Σ_j F_ij ΔB_j⁺`, keeping it
//!   as negative unshot flux; this roughly halves the shots in bright rooms. Needs O(n)
//!   memory; cost grows as 1/(1−ρ).
//! * **Conjugate gradient** on the symmetric positive definite form
//!   `(diag(A/ρ) − G) B = A E_direct` (G = A F, symmetric by reciprocity), Jacobi
//!   preconditioned, all three channels in lockstep, on the cached dense matrix. It
//!   converges in about ten iterations at any ρ up to 0.999.
//!
//! * **Hierarchical**: the same conjugate gradient on the operator of
//!   [`super::hierarchy`], whose link count grows about linearly with n instead of the
//!   dense matrix's n².
//!
//! `Solver::Auto` takes the dense conjugate gradient up to [`DENSE_MAX_PATCHES`] (where it
//! fits the memory budget; stiff rooms converge in a handful of iterations rather than
//! thousands of sweeps, and the matrix is exact to its kernels) and the hierarchical one
//! beyond, except for bright scenes (mean ρ ≥ [`STIFF_RHO`]) that are not a box room,
//! which keep the dense matrix while it fits. Progressive refinement is there to be asked for: it needs O(n) memory and its
//! shots make the gate's checkpoints fine-grained.
//!
//! Error estimate (the `error:` stop rule): for shooting, unshot flux U is already part of
//! the exitance and will still add `U ρ/(1−ρ)`; for CG the residual flux is not yet in the
//! exitance and will add `U/(1−ρ)`. ρ is the area-weighted mean reflectance. The estimate is
//! relative to the total exitance flux plus that remainder, worst channel.

// Per-patch, per-channel arrays are walked in step; index loops say that most plainly.
#![allow(clippy::needless_range_loop)]

use std::time::Instant;

use super::direct::Direct;
use super::geometry::Geometry;
use super::hierarchy::Hierarchy;
use super::result::{EnergyBalance, LogEntry, Radiosity, Work};
use super::stop::{Checkpoint, Progress, StopReason, StopRule};
use super::transport::{Coupling, DenseCoupling, PairWork, matrix, row};

/// Which solver to run.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Solver {
    /// Conjugate gradient on the dense matrix up to [`DENSE_MAX_PATCHES`] patches (when it
    /// fits the budget), on the hierarchy beyond.
    Auto,
    /// Progressive refinement (Southwell shooting).
    Progressive,
    /// Conjugate gradient on the cached dense matrix.
    ConjugateGradient,
    /// Conjugate gradient on the hierarchical operator (see [`super::hierarchy`]).
    Hierarchical,
}

impl Solver {
    /// The solver's name, as `--solver`, `[solve] solver` and the reports spell it: `auto`,
    /// `cg`, `hierarchical`, `progressive`.
    pub fn name(self) -> &'static str {
        match self {
            Solver::Auto => "auto",
            Solver::Progressive => "progressive",
            Solver::ConjugateGradient => "cg",
            Solver::Hierarchical => "hierarchical",
        }
    }
}

/// Above this many patches `Solver::Auto` solves on the hierarchy: below it the dense
/// matrix is affordable (under a second) and exact to the kernels' own accuracy.
pub const DENSE_MAX_PATCHES: usize = 2500;

/// From this mean reflectance on, `Solver::Auto` keeps the dense matrix (where it fits)
/// for scenes that are not a box room, whose hierarchical row sums are not held to closure.
pub const STIFF_RHO: f64 = 0.8;

/// Solver settings.
#[derive(Debug, Clone)]
pub struct SolveOptions {
    /// Which solver.
    pub solver: Solver,
    /// When to stop.
    pub stop: StopRule,
    /// Overshooting in progressive refinement.
    pub overshoot: bool,
    /// Memory for cached form factors (the dense CG matrix, or PR's row cache), bytes.
    pub matrix_budget_bytes: usize,
    /// τ of the hierarchical solver: accepted error per link relative to the room's mean
    /// irradiance ([`super::hierarchy::DEFAULT_TOLERANCE`]).
    pub hierarchy_tolerance: f64,
}

impl Default for SolveOptions {
    fn default() -> Self {
        SolveOptions {
            solver: Solver::Auto,
            stop: StopRule::default_rule(),
            overshoot: true,
            matrix_budget_bytes: 1 << 30,
            hierarchy_tolerance: super::hierarchy::DEFAULT_TOLERANCE,
        }
    }
}

/// Why a solve cannot run.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SolveError {
    /// A reflectance outside [0, 1): a closed room with ρ = 1 has no finite solution.
    #[error(
        "patch {patch} has reflectance {value}: reflectances must lie in [0, 1) (1 would never converge)"
    )]
    Reflectance {
        /// Patch index.
        patch: usize,
        /// The value.
        value: f64,
    },
    /// The mesh and the direct stage disagree.
    #[error("the direct stage has {direct} patches, the mesh {mesh}")]
    Mismatch {
        /// Patches in the direct result.
        direct: usize,
        /// Patches in the mesh.
        mesh: usize,
    },
}

/// Run the interreflection stage. `reflectance` per patch and channel; `gate` is the
/// render's histogram checkpoint, if any.
pub fn solve(
    geom: &Geometry,
    reflectance: &[[f64; 3]],
    direct: &Direct,
    opts: &SolveOptions,
    gate: Option<&mut dyn Checkpoint>,
) -> Result<Radiosity, SolveError> {
    let n = geom.len();
    if direct.lux.len() != n || reflectance.len() != n {
        return Err(SolveError::Mismatch {
            direct: direct.lux.len(),
            mesh: n,
        });
    }
    for (i, r) in reflectance.iter().enumerate() {
        if let Some(&v) = r.iter().find(|v| !(0.0..1.0).contains(*v)) {
            return Err(SolveError::Reflectance { patch: i, value: v });
        }
    }
    let direct_exitance: Vec<[f64; 3]> = direct
        .lux
        .iter()
        .zip(reflectance)
        .map(|(e, r)| std::array::from_fn(|c| r[c] * e))
        .collect();
    let lost_direct_lm = direct.emitted_lm - direct.incident_lm;
    let base = Work {
        direct_rays: direct.rays,
        direct_samples: direct.samples,
        ..Default::default()
    };
    let reflects = reflectance.iter().any(|r| r.iter().any(|&v| v > 0.0));
    if !reflects || direct.incident_lm <= 0.0 {
        // Nothing reflects (or nothing is lit): no form factor is needed.
        let absorbed = direct.incident_lm;
        let mut balance = EnergyBalance {
            emitted_lm: direct.emitted_lm,
            absorbed_lm: [0.0; 3],
            unshot_lm: [0.0; 3],
            lost_direct_lm,
            lost_reflected_lm: [0.0; 3],
            direct_roundoff_lm: direct.error_lm,
            reflected_roundoff_lm: [0.0; 3],
        };
        for c in 0..3 {
            let reflected: f64 = (0..n)
                .map(|i| direct_exitance[i][c] * geom.areas_m2[i])
                .sum();
            balance.absorbed_lm[c] = absorbed - reflected;
            balance.lost_reflected_lm[c] = reflected;
        }
        return Ok(Radiosity {
            exitance: direct_exitance.clone(),
            direct_exitance,
            direct_lux: direct.lux.clone(),
            ambient: [0.0; 3],
            log: Vec::new(),
            balance,
            work: base,
            solver: "none",
            stop_reason: StopReason::Exact,
        });
    }
    let solver = chosen_solver(geom, reflectance, opts);
    let ctx = Ctx {
        geom,
        rho: reflectance,
        direct_lux: &direct.lux,
        direct_exitance: &direct_exitance,
        emitted_lm: direct.emitted_lm,
        lost_direct_lm,
        direct_roundoff_lm: direct.error_lm,
        targets: geom
            .enclosure
            .as_ref()
            .map(|o| super::hierarchy::closure_targets(geom, o)),
        rho_avg: rho_avg(geom, reflectance),
    };
    let mut out = match solver {
        Solver::Progressive => progressive(&ctx, opts, gate),
        Solver::Hierarchical => {
            let start = Instant::now();
            let (h, pw) = Hierarchy::new(geom, reflectance, &direct.lux, opts.hierarchy_tolerance);
            let mut work = Work::default();
            pair_work_into(&pw, &mut work);
            work.links = h.links;
            let linked_s = start.elapsed().as_secs_f64();
            conjugate_gradient(
                &ctx,
                opts,
                gate,
                &h,
                work,
                Solver::Hierarchical.name(),
                linked_s,
            )
        }
        _ => {
            let start = Instant::now();
            let (m, pw) = matrix(geom);
            let mut work = Work::default();
            pair_work_into(&pw, &mut work);
            let dense = DenseCoupling { g_m2: m, n };
            let built_s = start.elapsed().as_secs_f64();
            conjugate_gradient(
                &ctx,
                opts,
                gate,
                &dense,
                work,
                Solver::ConjugateGradient.name(),
                built_s,
            )
        }
    };
    out.work.direct_rays = base.direct_rays;
    out.work.direct_samples = base.direct_samples;
    Ok(out)
}

/// The solver `opts.solver` stands for on this scene (`Auto` resolved; see the module
/// doc).
pub fn chosen_solver(geom: &Geometry, reflectance: &[[f64; 3]], opts: &SolveOptions) -> Solver {
    let n = geom.len();
    let fits = n.saturating_mul(n).saturating_mul(8) <= opts.matrix_budget_bytes;
    // Without a box room the hierarchy's row sums keep the node kernels' error (a few
    // 0.1 %), which a bright room multiplies by ρ/(1 − ρ): there the dense matrix is
    // worth its time while it fits.
    let stiff_unenclosed =
        geom.enclosure.is_none() && rho_avg(geom, reflectance).iter().any(|&r| r >= STIFF_RHO);
    match opts.solver {
        Solver::Auto if fits && (n <= DENSE_MAX_PATCHES || stiff_unenclosed) => {
            Solver::ConjugateGradient
        }
        Solver::Auto => Solver::Hierarchical,
        other => other,
    }
}

/// What both solvers share.
struct Ctx<'a> {
    geom: &'a Geometry,
    rho: &'a [[f64; 3]],
    direct_lux: &'a [f64],
    direct_exitance: &'a [[f64; 3]],
    emitted_lm: f64,
    lost_direct_lm: f64,
    direct_roundoff_lm: f64,
    /// Per patch, the row sum an enclosure demands (area times 1 − form factor to the
    /// openings), when the scene is one.
    targets: Option<Vec<f64>>,
    rho_avg: [f64; 3],
}

fn rho_avg(geom: &Geometry, rho: &[[f64; 3]]) -> [f64; 3] {
    let area: f64 = geom.areas_m2.iter().sum();
    std::array::from_fn(|c| {
        let s: f64 = rho.iter().zip(&geom.areas_m2).map(|(r, a)| r[c] * a).sum();
        if area > 0.0 {
            (s / area).min(0.999)
        } else {
            0.0
        }
    })
}

impl Ctx<'_> {
    /// (unshot fraction, error estimate) from the absolute unshot flux per channel and the
    /// current exitance; `already_in` is true for shooting (unshot light is already part of
    /// the exitance).
    fn progress(
        &self,
        unshot_abs: [f64; 3],
        exitance: &[[f64; 3]],
        already_in: bool,
    ) -> (f64, f64) {
        let mut uf: f64 = 0.0;
        let mut err: f64 = 0.0;
        for c in 0..3 {
            let total: f64 = exitance
                .iter()
                .zip(&self.geom.areas_m2)
                .map(|(b, a)| b[c] * a)
                .sum();
            let r = self.rho_avg[c];
            let k = if already_in {
                r / (1.0 - r)
            } else {
                1.0 / (1.0 - r)
            };
            let remaining = unshot_abs[c] * k;
            if self.emitted_lm > 0.0 {
                uf = uf.max(unshot_abs[c] / self.emitted_lm);
            }
            if total + remaining > 0.0 {
                err = err.max(remaining / (total + remaining));
            }
        }
        (uf, err)
    }

    fn ambient(&self, unshot: [f64; 3]) -> [f64; 3] {
        let area: f64 = self.geom.areas_m2.iter().sum();
        std::array::from_fn(|c| {
            if area > 0.0 {
                unshot[c] / area / (1.0 - self.rho_avg[c])
            } else {
                0.0
            }
        })
    }
}

/// A form-factor row kept for later shots.
type CachedRow = std::sync::Arc<Vec<(u32, f64)>>;

fn pair_work_into(w: &PairWork, work: &mut Work) {
    work.form_factor_rows += w.rows;
    work.form_factor_pairs += w.pairs;
    work.pairs_culled += w.culled;
    work.pairs_visibility_tested += w.visibility_tested;
    work.visibility_rays += w.rays;
}

fn progressive(ctx: &Ctx, opts: &SolveOptions, mut gate: Option<&mut dyn Checkpoint>) -> Radiosity {
    let start = Instant::now();
    let geom = ctx.geom;
    let n = geom.len();
    let area = &geom.areas_m2;
    let mut b = ctx.direct_exitance.to_vec();
    let mut unshot: Vec<[f64; 3]> = (0..n)
        .map(|i| std::array::from_fn(|c| b[i][c] * area[i]))
        .collect();
    let mut absorbed = [0.0; 3];
    let mut lost = [0.0; 3];
    let mut roundoff = [0.0; 3];
    for i in 0..n {
        for c in 0..3 {
            absorbed[c] += (1.0 - ctx.rho[i][c]) * ctx.direct_lux[i] * area[i];
        }
    }
    let mut cache: Vec<Option<CachedRow>> = vec![None; n];
    let mut cached_bytes = 0usize;
    let mut work = Work::default();
    let mut log = Vec::new();
    let check_every = (n as u64 / 32).clamp(1, 64);
    let sweep = n.max(1) as u64;
    let mut shots = 0u64;
    let mut hist_ok: Option<bool> = None;
    let reason = loop {
        if shots.is_multiple_of(check_every) {
            let ua: [f64; 3] = std::array::from_fn(|c| unshot.iter().map(|u| u[c].abs()).sum());
            let (uf, err) = ctx.progress(ua, &b, true);
            let p = Progress {
                iteration: shots,
                elapsed_s: start.elapsed().as_secs_f64(),
                unshot_fraction: uf,
                error_estimate: err,
            };
            if shots % sweep.max(check_every) < check_every || log.is_empty() {
                log.push(LogEntry {
                    iteration: p.iteration,
                    elapsed_s: p.elapsed_s,
                    unshot_fraction: uf,
                    error_estimate: err,
                });
            }
            // The gate sees the shot radiosities without the ambient term (see
            // render::gate), once per sweep: at the first check after each sweep boundary.
            if let Some(g) = gate.as_deref_mut()
                && shots % sweep.max(check_every) < check_every
            {
                hist_ok = Some(g.checkpoint(shots, &b));
            }
            if let Some(r) = opts.stop.check(&p, hist_ok) {
                if log.last().is_none_or(|l: &LogEntry| l.iteration != shots) {
                    log.push(LogEntry {
                        iteration: p.iteration,
                        elapsed_s: p.elapsed_s,
                        unshot_fraction: uf,
                        error_estimate: err,
                    });
                }
                break r;
            }
        }
        // The shooter: most unshot flux (absolute, all channels); ties to the lower index.
        let mut best = 0;
        let mut best_v = -1.0;
        for (i, u) in unshot.iter().enumerate() {
            let v = u[0].abs() + u[1].abs() + u[2].abs();
            if v > best_v {
                best_v = v;
                best = i;
            }
        }
        if best_v <= 0.0 {
            break StopReason::Exact;
        }
        let i = best;
        let r = match &cache[i] {
            Some(r) => r.clone(),
            None => {
                let (r, w) = row(geom, i);
                pair_work_into(&w, &mut work);
                let r = std::sync::Arc::new(r);
                let bytes = r.len() * 16 + 32;
                if cached_bytes + bytes <= opts.matrix_budget_bytes {
                    cached_bytes += bytes;
                    cache[i] = Some(r.clone());
                }
                r
            }
        };
        let ai = area[i];
        let mut shoot = unshot[i];
        if opts.overshoot {
            // What i would gather from the unshot light around it, sent ahead of time.
            let mut over = [0.0; 3];
            for &(j, g) in r.iter() {
                let j = j as usize;
                for c in 0..3 {
                    let db = unshot[j][c] / area[j];
                    if db > 0.0 {
                        over[c] += g / ai * db;
                    }
                }
            }
            // Southwell over-relaxation: B = x + r, so i's own exitance does not change;
            // the extra goes out now and comes back as negative unshot flux. Only a
            // channel with positive unshot flux overshoots, and by at most that flux:
            // a patch holding negative unshot flux that overshot again would send out
            // -U + o and keep -o, which with unchanged neighbours is the same -U, so the
            // same patch would be picked forever with nothing changing (the stall seen
            // at ρ = 0.95). Capped, a shot never leaves the shooter more |unshot| than
            // it had, and a negative shooter is emptied, so that cycle cannot form.
            for c in 0..3 {
                let u = unshot[i][c];
                let o = if u > 0.0 {
                    (ctx.rho[i][c] * over[c] * ai).min(u)
                } else {
                    0.0
                };
                shoot[c] += o;
                unshot[i][c] = -o;
            }
        } else {
            unshot[i] = [0.0; 3];
        }
        let mut sum_f = 0.0;
        for &(j, g) in r.iter() {
            let j = j as usize;
            let f = g / ai;
            sum_f += f;
            for c in 0..3 {
                let flux = shoot[c] * f;
                let rho = ctx.rho[j][c];
                absorbed[c] += (1.0 - rho) * flux;
                unshot[j][c] += rho * flux;
                b[j][c] += rho * flux / area[j];
            }
        }
        for c in 0..3 {
            lost[c] += shoot[c] * (1.0 - sum_f);
        }
        if let Some(t) = &ctx.targets {
            for c in 0..3 {
                roundoff[c] += (shoot[c] * (t[i] / ai - sum_f)).abs();
            }
        }
        shots += 1;
    };
    work.iterations = shots;
    let u: [f64; 3] = std::array::from_fn(|c| unshot.iter().map(|u| u[c]).sum());
    Radiosity {
        ambient: ctx.ambient(u),
        exitance: b,
        direct_exitance: ctx.direct_exitance.to_vec(),
        direct_lux: ctx.direct_lux.to_vec(),
        log,
        balance: EnergyBalance {
            emitted_lm: ctx.emitted_lm,
            absorbed_lm: absorbed,
            unshot_lm: u,
            lost_direct_lm: ctx.lost_direct_lm,
            lost_reflected_lm: lost,
            direct_roundoff_lm: ctx.direct_roundoff_lm,
            reflected_roundoff_lm: roundoff,
        },
        work,
        solver: Solver::Progressive.name(),
        stop_reason: reason,
    }
}

/// Conjugate gradient on any symmetric coupling operator; `work` counts what building it
/// took, `built_s` how long (the log's seconds include it).
fn conjugate_gradient(
    ctx: &Ctx,
    opts: &SolveOptions,
    mut gate: Option<&mut dyn Checkpoint>,
    coupling: &dyn Coupling,
    mut work: Work,
    name: &'static str,
    built_s: f64,
) -> Radiosity {
    let start = Instant::now() - std::time::Duration::from_secs_f64(built_s);
    let geom = ctx.geom;
    let n = geom.len();
    let area = &geom.areas_m2;
    let active = |i: usize, c: usize| ctx.rho[i][c] > 0.0;
    // diag(A/ρ) for active unknowns; inactive ones (ρ = 0) are pinned at B = 0.
    let diag: Vec<[f64; 3]> = (0..n)
        .map(|i| {
            std::array::from_fn(|c| {
                if active(i, c) {
                    area[i] / ctx.rho[i][c]
                } else {
                    1.0
                }
            })
        })
        .collect();
    let apply = |x: &[[f64; 3]]| -> Vec<[f64; 3]> {
        let g = coupling.gather(x);
        (0..n)
            .map(|i| {
                std::array::from_fn(|c| {
                    if active(i, c) {
                        diag[i][c] * x[i][c] - g[i][c]
                    } else {
                        x[i][c]
                    }
                })
            })
            .collect()
    };
    let rhs: Vec<[f64; 3]> = (0..n)
        .map(|i| {
            std::array::from_fn(|c| {
                if active(i, c) {
                    area[i] * ctx.direct_lux[i]
                } else {
                    0.0
                }
            })
        })
        .collect();
    let mut x = ctx.direct_exitance.to_vec();
    let ax = apply(&x);
    let mut r: Vec<[f64; 3]> = (0..n)
        .map(|i| std::array::from_fn(|c| rhs[i][c] - ax[i][c]))
        .collect();
    let mut z: Vec<[f64; 3]> = (0..n)
        .map(|i| std::array::from_fn(|c| r[i][c] / diag[i][c]))
        .collect();
    let mut p = z.clone();
    let dot = |a: &[[f64; 3]], b: &[[f64; 3]]| -> [f64; 3] {
        let mut s = [0.0; 3];
        for (u, v) in a.iter().zip(b) {
            for c in 0..3 {
                s[c] += u[c] * v[c];
            }
        }
        s
    };
    let mut rz = dot(&r, &z);
    let mut log = Vec::new();
    let mut hist_ok = None;
    let mut it = 0u64;
    let flux_residual = |r: &[[f64; 3]]| -> [f64; 3] {
        std::array::from_fn(|c| {
            (0..n)
                .map(|i| {
                    if active(i, c) {
                        (ctx.rho[i][c] * r[i][c]).abs()
                    } else {
                        0.0
                    }
                })
                .sum()
        })
    };
    let reason = loop {
        let (uf, err) = ctx.progress(flux_residual(&r), &x, false);
        let pr = Progress {
            iteration: it,
            elapsed_s: start.elapsed().as_secs_f64(),
            unshot_fraction: uf,
            error_estimate: err,
        };
        log.push(LogEntry {
            iteration: it,
            elapsed_s: pr.elapsed_s,
            unshot_fraction: uf,
            error_estimate: err,
        });
        if let Some(g) = gate.as_deref_mut() {
            hist_ok = Some(g.checkpoint(it, &x));
        }
        if let Some(s) = opts.stop.check(&pr, hist_ok) {
            break s;
        }
        if rz.iter().all(|v| *v <= 0.0) {
            break StopReason::Exact;
        }
        let ap = apply(&p);
        let pap = dot(&p, &ap);
        let alpha: [f64; 3] =
            std::array::from_fn(|c| if pap[c] > 0.0 { rz[c] / pap[c] } else { 0.0 });
        for i in 0..n {
            for c in 0..3 {
                x[i][c] += alpha[c] * p[i][c];
                r[i][c] -= alpha[c] * ap[i][c];
                z[i][c] = r[i][c] / diag[i][c];
            }
        }
        let rz_new = dot(&r, &z);
        let beta: [f64; 3] =
            std::array::from_fn(|c| if rz[c] > 0.0 { rz_new[c] / rz[c] } else { 0.0 });
        for i in 0..n {
            for c in 0..3 {
                p[i][c] = z[i][c] + beta[c] * p[i][c];
            }
        }
        rz = rz_new;
        it += 1;
    };
    work.iterations = it;
    // The balance from the final exitance: irradiance H A = A E + G B.
    let g = coupling.gather(&x);
    let mut balance = EnergyBalance {
        emitted_lm: ctx.emitted_lm,
        lost_direct_lm: ctx.lost_direct_lm,
        direct_roundoff_lm: ctx.direct_roundoff_lm,
        ..Default::default()
    };
    // Ĝ is symmetric, so its row sums (Ĝ applied to 1) are its column sums.
    let col: Vec<f64> = coupling
        .gather(&vec![[1.0; 3]; n])
        .iter()
        .map(|s| s[0])
        .collect();
    for i in 0..n {
        for c in 0..3 {
            let ha = area[i] * ctx.direct_lux[i] + g[i][c];
            let rho = ctx.rho[i][c];
            balance.absorbed_lm[c] += (1.0 - rho) * ha;
            balance.unshot_lm[c] += rho * ha - x[i][c] * area[i];
            balance.lost_reflected_lm[c] += x[i][c] * (area[i] - col[i]);
            if let Some(t) = &ctx.targets {
                balance.reflected_roundoff_lm[c] += (x[i][c] * (t[i] - col[i])).abs();
            }
        }
    }
    Radiosity {
        ambient: ctx.ambient(balance.unshot_lm),
        exitance: x,
        direct_exitance: ctx.direct_exitance.to_vec(),
        direct_lux: ctx.direct_lux.to_vec(),
        log,
        balance,
        work,
        solver: name,
        stop_reason: reason,
    }
}
