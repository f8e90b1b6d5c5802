//! "Nice" axis values: steps of 1, 2, 2.5 or 5 times a power of ten.

/// An axis from 0 to `top` in `count` equal steps of `step`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Ticks {
    /// Distance between ticks.
    pub step: f64,
    /// Number of steps: the ticks are `step, 2 step, ..., count step`.
    pub count: usize,
    /// Decimals that print every tick exactly.
    pub decimals: usize,
}

impl Ticks {
    /// The last tick: the axis' end.
    pub fn top(&self) -> f64 {
        self.step * self.count as f64
    }
    /// Tick values from `step` to `top`, computed by multiplication (no accumulated error).
    pub fn values(&self) -> Vec<f64> {
        (1..=self.count).map(|k| self.step * k as f64).collect()
    }
}

/// The smallest nice step giving at most `max_count` ticks up to a top at or above `max`.
/// A zero, negative or non-finite `max` gives the axis 0..1.
pub fn nice_ticks(max: f64, max_count: usize) -> Ticks {
    let max_count = max_count.max(1);
    if !(max.is_finite() && max > 0.0) {
        return Ticks {
            step: 0.25,
            count: 4,
            decimals: 2,
        };
    }
    let raw = max / max_count as f64;
    let mut exp = raw.log10().floor() as i32;
    loop {
        for m in [1.0, 2.0, 2.5, 5.0] {
            let step = m * 10f64.powi(exp);
            // The 1e-9 keeps a max that is already a multiple from getting an extra step.
            let count = ((max / step) * (1.0 - 1e-9)).ceil().max(1.0) as usize;
            if count <= max_count {
                return Ticks {
                    step,
                    count,
                    decimals: decimals_for(m, exp),
                };
            }
        }
        exp += 1;
    }
}

fn decimals_for(mantissa: f64, exp: i32) -> usize {
    let extra = if mantissa == 2.5 { 1 } else { 0 };
    (extra - exp).max(0) as usize
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn picks_round_steps() {
        let t = nice_ticks(730.0, 5);
        assert_eq!((t.step, t.count, t.decimals), (200.0, 4, 0));
        assert_eq!(t.top(), 800.0);
        let t = nice_ticks(1000.0, 5);
        assert_eq!((t.step, t.count), (200.0, 5));
        let t = nice_ticks(0.9, 4);
        assert_eq!((t.step, t.count, t.decimals), (0.25, 4, 2));
        let t = nice_ticks(12.0, 4);
        assert_eq!((t.step, t.count), (5.0, 3));
        assert_eq!(nice_ticks(0.0, 4).top(), 1.0);
    }

    #[test]
    fn top_always_covers_max() {
        for k in 1..2000 {
            let max = k as f64 * 0.731;
            let t = nice_ticks(max, 5);
            assert!(
                t.top() >= max * (1.0 - 1e-9) && t.count <= 5,
                "{max}: {t:?}"
            );
        }
    }
}
