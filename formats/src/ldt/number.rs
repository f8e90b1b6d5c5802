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

use nom::character::complete::{digit0, digit1, one_of};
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

type Parts<'a> = (
    Option<char>,
    &'a str,
    Option<(char, &'a str)>,
    Option<(char, Option<char>, &'a str)>,
);

fn grammar(s: &str) -> IResult<&str, Parts<'_>> {
    all_consuming((
        opt(one_of("+-")),
        digit0,
        opt((one_of(".,"), digit0)),
        opt((one_of("eE"), opt(one_of("+-")), digit1)),
    ))
    .parse(s)
}

/// Exact powers of ten that f64 holds (10^0 ..= 10^22).
const POW10: [f64; 23] = [
    1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15, 1e16,
    1e17, 1e18, 1e19, 1e20, 1e21, 1e22,
];

/// Read one token (no surrounding whitespace) as a number.
pub(crate) fn parse_number(tok: &str) -> Result<Number, NumberError> {
    let lower = tok.trim_start_matches(['+', '-']).to_ascii_lowercase();
    if matches!(lower.as_str(), "nan" | "inf" | "infinity") {
        return Err(NumberError::NotFinite);
    }
    let (_, (sign, int, frac, exp)) = grammar(tok).map_err(|_| NumberError::NotANumber)?;
    let frac_digits = frac.map(|(_, d)| d).unwrap_or("");
    if int.is_empty() && frac_digits.is_empty() {
        return Err(NumberError::NotANumber);
    }
    let comma = matches!(frac, Some((',', _)));
    let integral = frac.is_none() && exp.is_none();
    let negative = sign == Some('-');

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
fn fast_path(int: &str, frac: &str, exp: Option<(char, Option<char>, &str)>) -> Option<f64> {
    let mut mantissa: u64 = 0;
    let mut digits = 0u32;
    for b in int.bytes().chain(frac.bytes()) {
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
        let e: i64 = edigits.parse().ok()?;
        e10 = if esign == Some('-') { -e } else { e };
    }
    let e10 = e10 - frac.len() as i64;
    let m = mantissa as f64;
    if mantissa == 0 {
        return Some(0.0);
    }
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
