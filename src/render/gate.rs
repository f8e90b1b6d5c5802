//! The histogram gate: stop the solve when the mean brightness of the image (and of named
//! regions) stops changing, combined with the energy rule.
//!
//! At every checkpoint (every K iterations of the solver) the current radiosities are shaded
//! through the fixed view, the mean linear luminance of each region is taken, and the change
//! against the previous checkpoint is `|m_k - m_{k-1}| / m_{k-1}`, or the absolute change in
//! cd/m^2 where `m_{k-1}` = 0 (an empty or black region). The histogram condition holds when
//! the largest change over the regions is at or below the threshold.
//!
//! **Why the gate's image has no ambient term.** Progressive refinement usually displays
//! `B_i + rho_i * R * sum(dB_j A_j) / sum(A_j)` (Cohen's ambient, R = 1 / (1 - rho_avg)), which
//! spreads the unshot light evenly. In a closed room of uniform reflectance that display has
//! exactly the converged area-mean at *every* shot (tests/render shows it): the mean does not
//! change, so a mean-brightness rule on it fires at the first comparison whatever the error.
//! The gate therefore shades the shot radiosities alone, which only grow, so their mean
//! tracks how much light is still unshot. [`with_ambient`] exists to show the failure in tests.
//!
//! **When the rule is safe and when not.** A small change per checkpoint bounds the remaining
//! error only if the change keeps shrinking fast: the remaining error is about
//! `change * q / (1 - q)` with q the per-checkpoint contraction, about rho_avg per sweep-sized
//! checkpoint. For rho ~ 0.5 and checkpoints of about one sweep (K ~ number of patches) 1% of
//! change leaves ~1% error; for stiff rooms (rho -> 1) or checkpoints of a few shots (one shot
//! moves little light, so the mean barely changes while most light is unshot) it stops far too
//! early (AC-13: 33% error at rho = 0.99). Hence `histogram:1%` alone stops where the method
//! says and warns when the estimated error there exceeds the threshold, and the default for
//! `render` is `histogram:1%,error:1%`: both must hold.

use super::histogram::{RegionMask, mean_luminance};
use super::shade::Frame;
use crate::mesh::Mesh;

/// What must hold to stop. Thresholds are fractions (0.01 = 1%).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GateRule {
    /// Largest relative change of a region mean between checkpoints.
    pub histogram: Option<f64>,
    /// Largest estimated remaining error (the solver's energy estimate).
    pub error: Option<f64>,
    /// Checkpoint every this many iterations (>= 1).
    pub every: usize,
}

impl GateRule {
    /// The default of `candela render`: `histogram:1%,error:1%`.
    pub fn default_render(every: usize) -> Self {
        GateRule {
            histogram: Some(0.01),
            error: Some(0.01),
            every: every.max(1),
        }
    }
}

/// What the solver reports at a checkpoint besides the radiosities.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Progress {
    /// Iterations (shots or sweeps, as the solver counts) so far.
    pub iteration: usize,
    /// Seconds since the solve started.
    pub seconds: f64,
    /// Unshot flux / emitted flux.
    pub unshot_fraction: f64,
    /// Estimated remaining relative error (e.g. unshot * rho / (1 - rho)).
    pub estimated_error: f64,
}

/// One row of the convergence log.
#[derive(Debug, Clone, PartialEq)]
pub struct Row {
    /// The solver's figures.
    pub progress: Progress,
    /// Mean luminance per region, cd/m^2 (same order as the regions).
    pub mean_cd_m2: Vec<f64>,
    /// Change per region against the previous checkpoint (relative, or absolute where the
    /// previous mean was 0); `None` at the first checkpoint.
    pub change: Vec<Option<f64>>,
    /// Whether the histogram condition held here.
    pub histogram_ok: bool,
    /// Whether the error condition held here.
    pub error_ok: bool,
    /// Whether the gate stopped here.
    pub stop: bool,
}

impl Row {
    /// The largest change over the regions (`None` at the first checkpoint).
    pub fn max_change(&self) -> Option<f64> {
        self.change.iter().flatten().copied().reduce(f64::max)
    }
}

/// The gate's state across checkpoints.
#[derive(Debug, Clone)]
pub struct Gate {
    /// The rule.
    pub rule: GateRule,
    /// Region names, in column order.
    pub regions: Vec<String>,
    masks: Vec<RegionMask>,
    /// The log so far.
    pub rows: Vec<Row>,
}

impl Gate {
    /// A gate over fixed region masks of one view.
    pub fn new(rule: GateRule, masks: Vec<RegionMask>) -> Self {
        Gate {
            rule,
            regions: masks.iter().map(|m| m.name.clone()).collect(),
            masks,
            rows: Vec::new(),
        }
    }

    /// Take a checkpoint of `frame` (shaded without the ambient term) and say whether to stop.
    pub fn observe(&mut self, frame: &Frame, progress: Progress) -> bool {
        let means: Vec<f64> = self
            .masks
            .iter()
            .map(|m| mean_luminance(frame, m))
            .collect();
        self.observe_means(means, progress)
    }

    /// Shade `exitance` (per patch, lm/m^2, no ambient term) through `renderer` and observe.
    pub fn observe_exitance(
        &mut self,
        renderer: &super::Renderer<'_>,
        exitance: &[[f64; 3]],
        progress: Progress,
    ) -> bool {
        let frame = renderer.shade(exitance, None);
        self.observe(&frame, progress)
    }

    /// Fill in what the solver only reports after the fact (its log, joined by iteration):
    /// `progress_at(iteration)` gives (unshot fraction, estimated error); `error` is the
    /// energy threshold of the rule; `stop_iteration` is where the solver stopped because
    /// every criterion held (`None` when a budget or exactness stopped it).
    pub fn settle(
        &mut self,
        progress_at: impl Fn(usize) -> Option<(f64, f64)>,
        error: Option<f64>,
        stop_iteration: Option<usize>,
    ) {
        self.rule.error = error;
        for row in &mut self.rows {
            if let Some((u, e)) = progress_at(row.progress.iteration) {
                row.progress.unshot_fraction = u;
                row.progress.estimated_error = e;
            }
            row.error_ok = error.is_none_or(|t| row.progress.estimated_error <= t);
            row.stop = Some(row.progress.iteration) == stop_iteration;
        }
    }

    /// The row where the gate stopped, if it did.
    pub fn stopped_at(&self) -> Option<&Row> {
        self.rows.iter().find(|r| r.stop)
    }

    /// As [`Gate::observe`] with the region means already computed.
    pub fn observe_means(&mut self, means: Vec<f64>, progress: Progress) -> bool {
        let change: Vec<Option<f64>> = match self.rows.last() {
            None => vec![None; means.len()],
            Some(prev) => prev
                .mean_cd_m2
                .iter()
                .zip(&means)
                .map(|(&a, &b)| {
                    Some(if a > 0.0 {
                        (b - a).abs() / a
                    } else {
                        (b - a).abs()
                    })
                })
                .collect(),
        };
        let max_change = change.iter().flatten().copied().reduce(f64::max);
        let histogram_ok = match (self.rule.histogram, max_change) {
            (Some(t), Some(c)) => c <= t,
            (Some(_), None) => false,
            (None, _) => true,
        };
        let error_ok = match self.rule.error {
            Some(t) => progress.estimated_error <= t,
            None => true,
        };
        let stop = histogram_ok
            && error_ok
            && (self.rule.histogram.is_some() || self.rule.error.is_some());
        self.rows.push(Row {
            progress,
            mean_cd_m2: means,
            change,
            histogram_ok,
            error_ok,
            stop,
        });
        stop
    }

    /// The warning owed when the histogram rule alone stopped with a larger estimated error
    /// than its own threshold (`None` when there is nothing to say).
    pub fn warning(&self) -> Option<String> {
        let last = self.rows.last()?;
        let t = self.rule.histogram?;
        if !last.stop || self.rule.error.is_some() || last.progress.estimated_error <= t {
            return None;
        }
        Some(format!(
            "warning: the histogram rule stopped at iteration {} with an estimated error of {}%, \
             above its {}% threshold; add `,error:{}%` to --stop for a safe stop",
            last.progress.iteration,
            crate::util::fixed(last.progress.estimated_error * 100.0, 2),
            crate::util::fixed(t * 100.0, 2),
            crate::util::fixed(t * 100.0, 2),
        ))
    }

    /// The convergence log as CSV: iteration, seconds, mean per region, change % per region,
    /// max change %, unshot fraction, estimated error, and the conditions.
    pub fn csv(&self) -> String {
        use crate::util::fixed;
        let mut s = String::from("iteration,seconds");
        for r in &self.regions {
            s.push_str(&format!(",mean_{r}_cd_m2"));
        }
        for r in &self.regions {
            s.push_str(&format!(",change_{r}_pct"));
        }
        s.push_str(",max_change_pct,unshot_fraction,estimated_error,histogram_ok,error_ok,stop\n");
        for row in &self.rows {
            let p = &row.progress;
            s.push_str(&format!("{},{}", p.iteration, fixed(p.seconds, 3)));
            for m in &row.mean_cd_m2 {
                s.push_str(&format!(",{}", fixed(*m, 6)));
            }
            for c in &row.change {
                s.push(',');
                if let Some(c) = c {
                    s.push_str(&fixed(c * 100.0, 4));
                }
            }
            s.push(',');
            if let Some(c) = row.max_change() {
                s.push_str(&fixed(c * 100.0, 4));
            }
            s.push_str(&format!(
                ",{},{},{},{},{}\n",
                fixed(p.unshot_fraction, 6),
                fixed(p.estimated_error, 6),
                row.histogram_ok,
                row.error_ok,
                row.stop
            ));
        }
        s
    }
}

/// Cohen's ambient-corrected display exitance: `B_i + rho_i R sum(dB_j A_j) / sum(A_j)` with
/// `R = 1 / (1 - rho_avg)` (area-weighted rho), per channel. `unshot` is the unshot exitance
/// dB per patch. Not used by the gate (see the module doc); kept to show why.
pub fn with_ambient(mesh: &Mesh, exitance: &[[f64; 3]], unshot: &[[f64; 3]]) -> Vec<[f64; 3]> {
    let area: f64 = mesh.patches.iter().map(|p| p.area_m2).sum();
    let mut ambient = [0.0; 3];
    for ch in 0..3 {
        let rho_avg: f64 = mesh
            .patches
            .iter()
            .map(|p| p.area_m2 * p.reflectance[ch])
            .sum::<f64>()
            / area;
        let du: f64 = mesh
            .patches
            .iter()
            .zip(unshot)
            .map(|(p, u)| p.area_m2 * u[ch])
            .sum();
        ambient[ch] = du / area / (1.0 - rho_avg);
    }
    mesh.patches
        .iter()
        .zip(exitance)
        .map(|(p, b)| [0, 1, 2].map(|ch| b[ch] + p.reflectance[ch] * ambient[ch]))
        .collect()
}
