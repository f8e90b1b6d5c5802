//! Deterministic number formatting, no `-0`: fixed decimals for what people read, the
//! shortest round-trip form for what programs read back.

/// `x` with `decimals` fixed decimals; `-0.000` becomes `0.000`, non-finite becomes `nan`/`inf`.
pub fn fixed(x: f64, decimals: usize) -> String {
    if !x.is_finite() {
        return if x.is_nan() {
            "nan".into()
        } else if x > 0.0 {
            "inf".into()
        } else {
            "-inf".into()
        };
    }
    let s = format!("{x:.decimals$}");
    if s.starts_with('-') && s[1..].bytes().all(|b| b == b'0' || b == b'.') {
        s[1..].to_string()
    } else {
        s
    }
}

/// `x` in the shortest form that reads back to the same bits (Rust's `Display`), `-0` as
/// `0`; NaN is `NaN` and the infinities `inf` and `-inf`, which `str::parse` reads back.
/// The one formatter of the dumps, OBJ and Radiance files: a value never turns into a
/// number that was not computed (a copy of it once wrote NaN as `0`).
pub fn shortest(x: f64) -> String {
    if x == 0.0 { "0".into() } else { format!("{x}") }
}

/// Round to `significant` significant digits for JSON reports (dumps that must read back
/// exactly keep full precision and do not use this).
pub fn json_f64(x: f64, significant: i32) -> f64 {
    if x == 0.0 || !x.is_finite() {
        return if x == 0.0 { 0.0 } else { x };
    }
    let mag = x.abs().log10().floor() as i32;
    let scale = 10f64.powi(significant - 1 - mag);
    let r = (x * scale).round() / scale;
    if r == 0.0 { 0.0 } else { r }
}

#[cfg(test)]
mod tests {
    use super::*;
    #[test]
    fn negative_zero_is_normalised() {
        assert_eq!(fixed(-0.0001, 3), "0.000");
        assert_eq!(fixed(-1.5, 1), "-1.5");
        assert_eq!(json_f64(1234.5678, 3), 1230.0);
    }

    #[test]
    fn shortest_round_trips_and_keeps_nan() {
        for x in [0.1 + 0.2, 1e-300, -2.5, f64::INFINITY, f64::NEG_INFINITY] {
            assert_eq!(shortest(x).parse::<f64>().unwrap().to_bits(), x.to_bits());
        }
        assert_eq!(shortest(-0.0), "0");
        assert_eq!(shortest(f64::NAN), "NaN");
        assert!(shortest(f64::NAN).parse::<f64>().unwrap().is_nan());
    }
}
