//! Stop rules: `--stop error:1%,iterations:500`.
//!
//! A rule is a comma-separated list of conditions:
//!
//! | condition | holds when |
//! |---|---|
//! | `error:X` | the estimated remaining error (unshot flux × ρ/(1−ρ), relative to the total) ≤ X |
//! | `unshot:X` | the unshot flux is at most X of the emitted flux |
//! | `histogram:X` | the checkpoint (the render's histogram gate) says the image changed by < X |
//! | `iterations:N` | budget: N shots (progressive) or N iterations (conjugate gradient) |
//! | `seconds:S` | budget: S seconds of solving |
//!
//! X is a percentage (`1%`) or a fraction (`0.01`). The criteria (`error`, `unshot`,
//! `histogram`) must **all** hold for the solve to stop; a budget (`iterations`, `seconds`)
//! stops it on its own, whether or not the criteria hold, and the report says which
//! stopped it. `histogram` is only evaluated where a checkpoint is given (rendering);
//! `candela solve` has no image, so there it holds vacuously. A rule with no criterion
//! runs until a budget ends it or the solution is exact.

use std::fmt;

/// The default rule: 1% estimated error, which the default solver reaches at any
/// reflectance up to 0.99 (tested), with a safety budget of a million iterations.
pub const DEFAULT_RULE: &str = "error:1%,iterations:1000000";

/// One condition of a rule.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum StopCondition {
    /// Estimated remaining error at most this fraction.
    Error(f64),
    /// Unshot flux at most this fraction of the emitted flux.
    Unshot(f64),
    /// The histogram gate: relative change below this fraction.
    Histogram(f64),
    /// At most this many iterations.
    Iterations(u64),
    /// At most this many seconds.
    Seconds(f64),
}

/// A parsed stop rule.
#[derive(Debug, Clone, PartialEq)]
pub struct StopRule {
    /// The conditions, in the order written.
    pub conditions: Vec<StopCondition>,
}

/// A rule that does not parse: the 1-based column in the rule text and what is wrong.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("column {column}: {message}")]
pub struct StopRuleError {
    /// 1-based column (in characters) of the offending condition or value.
    pub column: usize,
    /// What is wrong.
    pub message: String,
}

/// What a solver reports at a check.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Progress {
    /// Shots or iterations done.
    pub iteration: u64,
    /// Seconds since the solve started.
    pub elapsed_s: f64,
    /// Unshot flux over emitted flux.
    pub unshot_fraction: f64,
    /// Estimated remaining error.
    pub error_estimate: f64,
}

/// Why a solve stopped.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StopReason {
    /// Every criterion held.
    Converged,
    /// The iteration budget ran out.
    Iterations,
    /// The time budget ran out.
    Seconds,
    /// Nothing left to shoot (exact).
    Exact,
}

impl fmt::Display for StopReason {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            StopReason::Converged => "converged",
            StopReason::Iterations => "iteration budget",
            StopReason::Seconds => "time budget",
            StopReason::Exact => "exact",
        })
    }
}

/// The render's histogram gate, as seen by the solver: called at checkpoints with the
/// exitance per patch and channel *without* the ambient term (with it, the mean of a closed
/// uniform room never changes, so the gate would fire at once; see `render::gate`); returns
/// whether the histogram criterion holds now.
pub trait Checkpoint {
    /// `true` when the image has settled (its histogram changed by less than the rule's
    /// threshold since the previous checkpoint).
    fn checkpoint(&mut self, iteration: u64, displayed_exitance: &[[f64; 3]]) -> bool;
}

impl StopRule {
    /// Parse `error:1%,iterations:500`.
    pub fn parse(text: &str) -> Result<Self, StopRuleError> {
        let mut conditions = Vec::new();
        let mut col = 1;
        for part in text.split(',') {
            let len = part.chars().count();
            let lead = part.chars().take_while(|c| c.is_whitespace()).count();
            let item = part.trim();
            let at = col + lead;
            if item.is_empty() {
                return Err(StopRuleError {
                    column: at,
                    message: "empty condition (expected e.g. `error:1%`)".into(),
                });
            }
            let Some((key, value)) = item.split_once(':') else {
                return Err(StopRuleError {
                    column: at,
                    message: format!("`{item}` has no `:` (expected e.g. `error:1%`)"),
                });
            };
            let vcol = at + key.chars().count() + 1;
            let key = key.trim();
            let value = value.trim();
            let c = match key {
                "error" => StopCondition::Error(fraction(value, vcol)?),
                "unshot" => StopCondition::Unshot(fraction(value, vcol)?),
                "histogram" => StopCondition::Histogram(fraction(value, vcol)?),
                "iterations" => {
                    StopCondition::Iterations(value.parse().map_err(|_| StopRuleError {
                        column: vcol,
                        message: format!("`{value}` is not a whole number of iterations"),
                    })?)
                }
                "seconds" => {
                    let s: f64 = value.parse().map_err(|_| StopRuleError {
                        column: vcol,
                        message: format!("`{value}` is not a number of seconds"),
                    })?;
                    if !s.is_finite() || s < 0.0 {
                        return Err(StopRuleError {
                            column: vcol,
                            message: format!("seconds must be finite and >= 0, not {value}"),
                        });
                    }
                    StopCondition::Seconds(s)
                }
                other => {
                    return Err(StopRuleError {
                        column: at,
                        message: format!(
                            "unknown condition `{other}` (expected error, unshot, histogram, iterations or seconds)"
                        ),
                    });
                }
            };
            conditions.push(c);
            col += len + 1;
        }
        Ok(StopRule { conditions })
    }

    /// The default rule.
    pub fn default_rule() -> Self {
        StopRule::parse(DEFAULT_RULE).expect("the default rule parses")
    }

    /// Whether the rule has a histogram condition.
    pub fn has_histogram(&self) -> bool {
        self.conditions
            .iter()
            .any(|c| matches!(c, StopCondition::Histogram(_)))
    }

    /// Decide at a check. `histogram` is the gate's answer, `None` where there is no gate
    /// (then a histogram condition holds vacuously).
    pub fn check(&self, p: &Progress, histogram: Option<bool>) -> Option<StopReason> {
        let mut criteria = 0;
        let mut all = true;
        for c in &self.conditions {
            match *c {
                StopCondition::Iterations(n) if p.iteration >= n => {
                    return Some(StopReason::Iterations);
                }
                StopCondition::Seconds(s) if p.elapsed_s >= s => {
                    return Some(StopReason::Seconds);
                }
                StopCondition::Error(x) => {
                    criteria += 1;
                    all &= p.error_estimate <= x;
                }
                StopCondition::Unshot(x) => {
                    criteria += 1;
                    all &= p.unshot_fraction <= x;
                }
                StopCondition::Histogram(_) => {
                    criteria += 1;
                    all &= histogram.unwrap_or(true);
                }
                _ => {}
            }
        }
        (criteria > 0 && all).then_some(StopReason::Converged)
    }
}

fn fraction(value: &str, column: usize) -> Result<f64, StopRuleError> {
    let (num, scale) = match value.strip_suffix('%') {
        Some(n) => (n.trim(), 0.01),
        None => (value, 1.0),
    };
    let x: f64 = num.parse().map_err(|_| StopRuleError {
        column,
        message: format!("`{value}` is not a fraction or a percentage"),
    })?;
    let x = x * scale;
    if !x.is_finite() || !(0.0..=1.0).contains(&x) {
        return Err(StopRuleError {
            column,
            message: format!("`{value}` must lie between 0 and 100%"),
        });
    }
    Ok(x)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_and_reports_columns() {
        let r = StopRule::parse("error:1%, iterations:50,seconds:2.5").unwrap();
        assert_eq!(
            r.conditions,
            vec![
                StopCondition::Error(0.01),
                StopCondition::Iterations(50),
                StopCondition::Seconds(2.5)
            ]
        );
        let e = StopRule::parse("error:1%,bogus:3").unwrap_err();
        assert_eq!(e.column, 10);
        let e = StopRule::parse("unshot:x%").unwrap_err();
        assert_eq!(e.column, 8);
        let e = StopRule::parse("error:1%,,").unwrap_err();
        assert_eq!(e.column, 10);
        assert!(StopRule::parse("error:150%").is_err());
    }

    #[test]
    fn criteria_all_budgets_any() {
        let r = StopRule::parse("error:1%,unshot:10%,iterations:100").unwrap();
        let mut p = Progress {
            iteration: 5,
            elapsed_s: 0.0,
            unshot_fraction: 0.05,
            error_estimate: 0.02,
        };
        assert_eq!(r.check(&p, None), None);
        p.error_estimate = 0.005;
        assert_eq!(r.check(&p, None), Some(StopReason::Converged));
        p.error_estimate = 0.5;
        p.iteration = 100;
        assert_eq!(r.check(&p, None), Some(StopReason::Iterations));
        let h = StopRule::parse("histogram:1%,error:1%").unwrap();
        p.error_estimate = 0.0;
        assert_eq!(h.check(&p, Some(false)), None);
        assert_eq!(h.check(&p, Some(true)), Some(StopReason::Converged));
    }
}
