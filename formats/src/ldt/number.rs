//! Decimal numbers as EULUMDAT files (and goniophotometer logs) write them.
//!
//! The grammar is recognised with nom: an optional sign, digits with an optional fraction
//! after `.` or `,` (a decimal comma is seen in European exports), and an optional
//! exponent. `inf`, `NaN` and hexadecimal are not numbers here, whatever `str::parse`
//! would say. The value is then computed exactly: short decimals (up to 15 or so digits
//! and a small exponent) take the fast path, where one correctly rounded multiplication
//! or division by an exact power of ten gives the correctly rounded result; everything
//! else goes through `str::parse::<f64>`, which is also correctly rounded. Both paths give
//! the same bits, so `parse(format!("{}", x)) == x` for every finite `x`.

use nom::bytes::complete::{take_while, take_while_m_n, take_while1};
use nom::combinator::{all_consuming, opt};
use nom::{IResult, Parser};

/// A number read from a token.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Number {
    /// The value; always finite.
    pub value: f64,
    /// The fraction was separated by a comma (`12,5`).
    pub comma: bool,
    /// Written as an integer: no fraction and no exponent.
    pub integral: bool,
}

/// Why a token is not a number.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum NumberError {
    /// Not the grammar of a decimal number.
    NotANumber,
    /// `NaN`, `inf` or a value too large for f64.
    NotFinite,
}

impl NumberError {
    /// Short explanation for messages.
    pub fn describe(self) -> &'static str {
        match self {
            NumberError::NotANumber => "expected a number",
            NumberError::NotFinite => {
                "expected a finite number (NaN and infinities are not values)"
            }
        }
    }
}

/// sign, integer digits, (separator, fraction digits), (exponent sign, exponent digits)
type Parts<'a> = (
    &'a [u8],
    &'a [u8],
    Option<(&'a [u8], &'a [u8])>,
    Option<(&'a [u8], &'a [u8], &'a [u8])>,
);

fn sign(s: &[u8]) -> IResult<&[u8], &[u8]> {
    take_while_m_n(0, 1, |b| b == b'+' || b == b'-')(s)
}

fn digits(s: &[u8]) -> IResult<&[u8], &[u8]> {
    take_while(|b: u8| b.is_ascii_digit())(s)
}

/// The grammar, on bytes (every byte of a valid number is ASCII).
fn grammar(s: &[u8]) -> IResult<&[u8], Parts<'_>> {
    all_consuming((
        sign,
        digits,
        opt((take_while_m_n(1, 1, |b| b == b'.' || b == b','), digits)),
        opt((
            take_while_m_n(1, 1, |b| b == b'e' || b == b'E'),
            sign,
            take_while1(|b: u8| b.is_ascii_digit()),
        )),
    ))
    .parse(s)
}

/// Exact powers of ten that f64 holds (10^0 ..= 10^22).
const POW10: [f64; 23] = [
    1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15, 1e16,
    1e17, 1e18, 1e19, 1e20, 1e21, 1e22,
];

/// Read one token (no surrounding whitespace) as a number.
#[inline]
pub(crate) fn parse_number(tok: &str) -> Result<Number, NumberError> {
    simple(tok.as_bytes()).map_or_else(|| parse_general(tok), Ok)
}

/// The shape nearly every value in real files has, `[-+]digits[.digits]` with at most 15
/// digits, scanned in one pass; `None` sends anything else to the nom grammar.
/// (A test checks that both give the same answers.)
#[inline]
fn simple(b: &[u8]) -> Option<Number> {
    match scan_simple(b, 0) {
        (end, n) if end == b.len() => n,
        _ => None,
    }
}

/// Scan `[-+]digits[.digits]` from `b[i]` on: where the scan stopped, and the number if
/// what was scanned is one (at most 15 digits). The tokenizer calls this directly, so a
/// token that ends where the scan stopped is read in the same pass that finds its end.
#[inline(always)]
pub(crate) fn scan_simple(b: &[u8], mut i: usize) -> (usize, Option<Number>) {
    let n = b.len();
    let negative = i < n && b[i] == b'-';
    if i < n && (b[i] == b'-' || b[i] == b'+') {
        i += 1;
    }
    // Wrapping arithmetic: a mantissa too long to be exact is rejected below anyway.
    let mut mantissa: u64 = 0;
    let int_start = i;
    while i < n && b[i].is_ascii_digit() {
        mantissa = mantissa
            .wrapping_mul(10)
            .wrapping_add(u64::from(b[i] - b'0'));
        i += 1;
    }
    let int_len = i - int_start;
    let mut sep = None;
    let mut frac_len = 0;
    if i < n && (b[i] == b'.' || b[i] == b',') {
        sep = Some(b[i]);
        i += 1;
        let frac_start = i;
        while i < n && b[i].is_ascii_digit() {
            mantissa = mantissa
                .wrapping_mul(10)
                .wrapping_add(u64::from(b[i] - b'0'));
            i += 1;
        }
        frac_len = i - frac_start;
    }
    // Leading zeros count as digits here, which only sends more tokens to the grammar.
    if int_len + frac_len == 0 || int_len + frac_len > 15 {
        return (i, None);
    }
    // At most 15 digits, so the mantissa is below 2^53: exact as i64 and as f64 (and the
    // signed conversion is one instruction). Dividing by 10^0 is skipped, not just cheap.
    let m = mantissa as i64 as f64;
    let v = if frac_len == 0 {
        m
    } else {
        m / POW10[frac_len]
    };
    let number = Number {
        value: if negative { -v } else { v },
        comma: sep == Some(b','),
        integral: sep.is_none(),
    };
    (i, Some(number))
}

/// The full grammar (exponents, long mantissas) and the error cases.
#[inline(never)]
fn parse_general(tok: &str) -> Result<Number, NumberError> {
    let Ok((_, (sign, int, frac, exp))) = grammar(tok.as_bytes()) else {
        let unsigned = tok.trim_start_matches(['+', '-']);
        let words = ["nan", "inf", "infinity"];
        if words.iter().any(|w| unsigned.eq_ignore_ascii_case(w)) {
            return Err(NumberError::NotFinite);
        }
        return Err(NumberError::NotANumber);
    };
    let frac_digits = frac.map_or(&b""[..], |(_, d)| d);
    if int.is_empty() && frac_digits.is_empty() {
        return Err(NumberError::NotANumber);
    }
    let comma = matches!(frac, Some((sep, _)) if sep == b",");
    let integral = frac.is_none() && exp.is_none();
    let negative = sign == b"-";

    let value = match fast_path(int, frac_digits, exp) {
        Some(v) => v,
        None => slow_path(tok, comma)?,
    };
    let value = if negative { -value.abs() } else { value.abs() };
    if !value.is_finite() {
        return Err(NumberError::NotFinite);
    }
    Ok(Number {
        value,
        comma,
        integral,
    })
}

/// Clinger's fast path: mantissa below 2^53 and |exponent| <= 22 is exact in one operation.
fn fast_path(int: &[u8], frac: &[u8], exp: Option<(&[u8], &[u8], &[u8])>) -> Option<f64> {
    let mut mantissa: u64 = 0;
    let mut digits = 0u32;
    for &b in int.iter().chain(frac) {
        if mantissa == 0 && b == b'0' {
            continue;
        }
        digits += 1;
        if digits > 15 {
            return None;
        }
        mantissa = mantissa * 10 + u64::from(b - b'0');
    }
    let mut e10: i64 = 0;
    if let Some((_, esign, edigits)) = exp {
        if edigits.len() > 4 {
            return None;
        }
        let e = edigits
            .iter()
            .fold(0i64, |acc, &d| acc * 10 + i64::from(d - b'0'));
        e10 = if esign == b"-" { -e } else { e };
    }
    let e10 = e10 - frac.len() as i64;
    if mantissa == 0 {
        return Some(0.0);
    }
    let m = mantissa as f64;
    if (0..=22).contains(&e10) {
        Some(m * POW10[e10 as usize])
    } else if (-22..0).contains(&e10) {
        Some(m / POW10[(-e10) as usize])
    } else {
        None
    }
}

fn slow_path(tok: &str, comma: bool) -> Result<f64, NumberError> {
    let parsed = if comma {
        tok.replacen(',', ".", 1).parse::<f64>()
    } else {
        tok.parse::<f64>()
    };
    parsed.map_err(|_| NumberError::NotANumber)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn plain_and_comma_decimals() {
        let n = parse_number("12,5").unwrap();
        assert_eq!(n.value, 12.5);
        assert!(n.comma && !n.integral);
        let n = parse_number("-0.75").unwrap();
        assert_eq!(n.value, -0.75);
        assert!(!n.comma);
        assert_eq!(parse_number("24").unwrap().value, 24.0);
        assert!(parse_number("24").unwrap().integral);
        assert_eq!(parse_number(".5").unwrap().value, 0.5);
        assert_eq!(parse_number("5.").unwrap().value, 5.0);
        assert_eq!(parse_number("+1e3").unwrap().value, 1000.0);
        assert_eq!(parse_number("1.5E-2").unwrap().value, 0.015);
    }

    #[test]
    fn rejects_what_is_not_a_decimal() {
        for bad in [
            "", ".", "-", "abc", "1.2.3", "1,2,3", "0x10", "1e", "12a", "1 2",
        ] {
            assert_eq!(parse_number(bad), Err(NumberError::NotANumber), "{bad:?}");
        }
        for bad in [
            "NaN",
            "nan",
            "inf",
            "-inf",
            "Infinity",
            "1e400",
            "-1e999999999",
        ] {
            assert_eq!(parse_number(bad), Err(NumberError::NotFinite), "{bad:?}");
        }
    }

    #[test]
    fn one_pass_scanner_agrees_with_the_grammar() {
        let mut x = 0.377_f64;
        for i in 0..5000 {
            x = (x * 13.7 + 0.123).fract();
            let v = x * 10f64.powi(i % 9 - 3);
            for s in [
                format!("{v}"),
                format!("{v:.3}"),
                format!("-{v:.1}"),
                format!("{:.2}", v).replace('.', ","),
                format!("+{}", (v * 1000.0) as u64),
                format!("{v:.0}."),
            ] {
                let fast = simple(s.as_bytes());
                let general = parse_general(&s);
                if let Some(f) = fast {
                    assert_eq!(Ok(f), general, "{s}");
                }
            }
        }
        assert_eq!(
            simple(b"-0").map(|n| n.value.to_bits()),
            Some((-0.0f64).to_bits())
        );
        for s in ["", "-", ".", ",", "1.2.3", "1e5", "nan", "12a"] {
            assert_eq!(simple(s.as_bytes()), None, "{s}");
        }
    }

    #[test]
    fn fast_and_slow_paths_agree_with_std() {
        // Display gives the shortest string that reads back to the same bits.
        let mut x = 0.123_456_789_f64;
        for _ in 0..2000 {
            x = (x * 7.3 + 0.917).fract() * 10f64.powi(((x * 1000.0) as i32 % 30) - 10);
            for s in [format!("{x}"), format!("{x:e}"), format!("{x:.3}")] {
                assert_eq!(
                    parse_number(&s).unwrap().value,
                    s.parse::<f64>().unwrap(),
                    "{s}"
                );
            }
        }
        assert_eq!(
            parse_number("9007199254740993").unwrap().value,
            9007199254740992.0
        );
        assert_eq!(parse_number("0.1").unwrap().value, 0.1);
        assert_eq!(
            parse_number("123456789012345678901234567890")
                .unwrap()
                .value,
            1.2345678901234568e29
        );
    }
}
