//! Deterministic number formatting: fixed decimals, no `-0`.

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
}
