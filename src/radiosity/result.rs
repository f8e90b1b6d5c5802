//! The solve's artifact: exitance per patch, the convergence log, the energy balance and
//! the work counters.

use serde::Serialize;

use super::stop::StopReason;
use crate::mesh::Mesh;

/// Luminous weights of the three channels (Rec. 709 Y): a white source's light, reflected
/// by an RGB reflectance, carries `Σ w_c ρ_c` of its lumens. They sum to 1, so a grey scene
/// gives the same lux whatever the weights.
pub const LUMINOUS_WEIGHTS: [f64; 3] = [0.2126, 0.7152, 0.0722];

/// The luminous value of a per-channel quantity.
pub fn luminous(x: &[f64; 3]) -> f64 {
    x[0] * LUMINOUS_WEIGHTS[0] + x[1] * LUMINOUS_WEIGHTS[1] + x[2] * LUMINOUS_WEIGHTS[2]
}

/// One line of the convergence log.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct LogEntry {
    /// Shots (progressive) or iterations (conjugate gradient) done.
    pub iteration: u64,
    /// Seconds since the interreflection stage started.
    pub elapsed_s: f64,
    /// Unshot (or residual) flux over emitted flux, worst channel.
    pub unshot_fraction: f64,
    /// Estimated remaining error of the total exitance, worst channel.
    pub error_estimate: f64,
}

/// Where the emitted flux went, lm per channel (r, g, b); `emitted = absorbed + unshot +
/// lost` in every channel.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize)]
pub struct EnergyBalance {
    /// Flux the luminaires emit (the same white flux in every channel).
    pub emitted_lm: f64,
    /// Absorbed by patches (direct and interreflected).
    pub absorbed_lm: [f64; 3],
    /// Reflected but not yet propagated (unshot flux, or the solver's residual).
    pub unshot_lm: [f64; 3],
    /// Direct light that reached no patch: through openings, or lost to sampling.
    pub lost_direct_lm: f64,
    /// Reflected light that left through openings or was lost to the form factors' row
    /// sums (negative when the row sums exceed 1 by rounding).
    pub lost_reflected_lm: [f64; 3],
    /// The direct stage's stated round-off, lm: how far its patch fluxes may miss the
    /// exact integral ([`super::Direct::error_lm`]). In a closed room `lost_direct` is
    /// that error alone.
    pub direct_roundoff_lm: f64,
    /// The interreflection's stated round-off, lm per channel: exitance times how far
    /// each patch's row sum misses the enclosure's exact closure (`Σ B_i |t_i − Σ_j G_ij|`,
    /// t_i = A_i (1 − F_i,openings)); 0 when the scene is not a known enclosure. In a
    /// closed room `lost_reflected` is that error alone.
    pub reflected_roundoff_lm: [f64; 3],
}

impl EnergyBalance {
    /// `lost_direct + lost_reflected` per channel.
    pub fn lost_lm(&self) -> [f64; 3] {
        std::array::from_fn(|c| self.lost_direct_lm + self.lost_reflected_lm[c])
    }

    /// The balance as reported: a loss within its stated round-off is shown as 0 (it is
    /// the rounding of the stage, not light leaving), the round-off itself stated beside
    /// it. Nothing else changes.
    pub fn reported(&self) -> EnergyBalance {
        let mut b = *self;
        if b.lost_direct_lm.abs() <= b.direct_roundoff_lm {
            b.lost_direct_lm = 0.0;
        }
        for c in 0..3 {
            if b.lost_reflected_lm[c].abs() <= b.reflected_roundoff_lm[c] {
                b.lost_reflected_lm[c] = 0.0;
            }
        }
        b
    }

    /// The largest relative round-off stated, over channels: what [`Self::closure`] of the
    /// reported balance may be.
    pub fn roundoff(&self) -> f64 {
        if self.emitted_lm == 0.0 {
            return 0.0;
        }
        (0..3)
            .map(|c| (self.direct_roundoff_lm + self.reflected_roundoff_lm[c]) / self.emitted_lm)
            .fold(0.0, f64::max)
    }

    /// The largest relative gap `|emitted − (absorbed + unshot + lost)| / emitted`.
    pub fn closure(&self) -> f64 {
        if self.emitted_lm == 0.0 {
            return 0.0;
        }
        let lost = self.lost_lm();
        (0..3)
            .map(|c| {
                (self.emitted_lm - (self.absorbed_lm[c] + self.unshot_lm[c] + lost[c])).abs()
                    / self.emitted_lm
            })
            .fold(0.0, f64::max)
    }
}

/// Work counters, so tests can show that no needless work was done.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize)]
pub struct Work {
    /// Shadow rays of the direct stage.
    pub direct_rays: u64,
    /// Sample points of the direct stage.
    pub direct_samples: u64,
    /// Form-factor rows computed.
    pub form_factor_rows: u64,
    /// Patch pairs whose kernel was evaluated.
    pub form_factor_pairs: u64,
    /// Pairs culled without a kernel (back-facing, coplanar).
    pub pairs_culled: u64,
    /// Pairs that needed a visibility test.
    pub pairs_visibility_tested: u64,
    /// Visibility rays of the interreflection stage.
    pub visibility_rays: u64,
    /// Shots or iterations of the solver.
    pub iterations: u64,
    /// Links of the hierarchical solver (0 for the others).
    pub links: u64,
}

impl Work {
    /// All rays cast.
    pub fn rays(&self) -> u64 {
        self.direct_rays + self.visibility_rays
    }
}

/// The radiosity of every patch.
#[derive(Debug, Clone, PartialEq)]
pub struct Radiosity {
    /// Exitance per patch and channel, lm/m^2 (direct and interreflected).
    pub exitance: Vec<[f64; 3]>,
    /// The direct part of it: reflectance × direct illuminance.
    pub direct_exitance: Vec<[f64; 3]>,
    /// Direct illuminance per patch, lx.
    pub direct_lux: Vec<f64>,
    /// Cohen's ambient term for display: show `exitance + reflectance × ambient`.
    pub ambient: [f64; 3],
    /// Convergence log.
    pub log: Vec<LogEntry>,
    /// Energy balance.
    pub balance: EnergyBalance,
    /// Work counters.
    pub work: Work,
    /// `none` (nothing reflects), or the [`super::Solver::name`] of the solver that ran:
    /// `progressive`, `cg` or `hierarchical`.
    pub solver: &'static str,
    /// Why the solver stopped.
    pub stop_reason: StopReason,
}

impl Radiosity {
    /// Exitance with the ambient term added, for display (`reflectance` per patch).
    pub fn displayed_exitance(&self, reflectance: &[[f64; 3]]) -> Vec<[f64; 3]> {
        self.exitance
            .iter()
            .zip(reflectance)
            .map(|(b, r)| std::array::from_fn(|c| b[c] + r[c] * self.ambient[c]))
            .collect()
    }

    /// Illuminance per patch, lx ([`illuminance_lux`] with this solve's direct stage).
    pub fn illuminance_lux(&self, mesh: &Mesh) -> Vec<f64> {
        illuminance_lux(mesh, &self.exitance, Some(&self.direct_lux))
    }
}

/// Illuminance per patch, lx, from its exitance: the one rule that the dumps, `--from` and
/// the false-colour pictures share.
///
/// A diffuse patch reflects `M = ρ E`, so `E = luminous(M) / luminous(ρ)`. A black patch
/// (luminous ρ = 0) reflects nothing, so its exitance says nothing about what falls on it;
/// it gets its direct illuminance `direct_lux[i]`, the part known without the light other
/// patches send it (so it is a lower bound there), or 0 when the caller has no direct stage
/// (a gate checkpoint, which looks at luminance only).
pub fn illuminance_lux(mesh: &Mesh, exitance: &[[f64; 3]], direct_lux: Option<&[f64]>) -> Vec<f64> {
    mesh.patches
        .iter()
        .zip(exitance)
        .enumerate()
        .map(|(i, (p, m))| {
            let rho = luminous(&p.reflectance);
            if rho > 0.0 {
                luminous(m) / rho
            } else {
                direct_lux.and_then(|d| d.get(i)).copied().unwrap_or(0.0)
            }
        })
        .collect()
}
