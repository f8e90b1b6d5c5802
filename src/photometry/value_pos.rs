//! Where a value stands in its file, for errors found after parsing (a NaN or negative
//! intensity is a number to the reader and an error to the distribution). Rather than
//! carry a position with every value through the conversion, the file is scanned again
//! when such an error happens: the intensity table is the last `table_len` numbers of an
//! IES or LDT file, and the first of them that is bad in the same way (NaN, +inf, -inf or
//! negative: the file's numbers are scaled by a positive factor on the way, so the value
//! itself may not appear) is the place.

use candela_formats::Pos;

/// How a number is bad: the same for a file number and its positively scaled value.
#[derive(PartialEq)]
enum Bad {
    NaN,
    Infinite(bool),
    Negative,
    No,
}

fn bad(v: f64) -> Bad {
    if v.is_nan() {
        Bad::NaN
    } else if v.is_infinite() {
        Bad::Infinite(v > 0.0)
    } else if v < 0.0 {
        Bad::Negative
    } else {
        Bad::No
    }
}

/// The first of the last `table_len` numbers in `bytes` that is bad as `value` is; `None`
/// when `value` is not bad or no such number is found. `comma_decimal`: a comma is a
/// decimal point (EULUMDAT), else it separates numbers (IES).
pub fn locate_in_table(
    bytes: &[u8],
    table_len: usize,
    value: f64,
    comma_decimal: bool,
) -> Option<Pos> {
    let text = String::from_utf8_lossy(bytes);
    let mut numbers: Vec<(f64, Pos)> = Vec::new();
    for (i, line) in text.split('\n').enumerate() {
        let mut start = None;
        let chars: Vec<char> = line.chars().collect();
        for k in 0..=chars.len() {
            let c = chars.get(k).copied();
            let sep = match c {
                None => true,
                Some(ch) => ch.is_whitespace() || (ch == ',' && !comma_decimal),
            };
            match (sep, start) {
                (false, None) => start = Some(k),
                (true, Some(s)) => {
                    let token: String = chars[s..k].iter().collect();
                    let token = if comma_decimal {
                        token.replace(',', ".")
                    } else {
                        token
                    };
                    if let Ok(v) = token.parse::<f64>() {
                        numbers.push((v, Pos::new(i as u32 + 1, s as u32 + 1)));
                    }
                    start = None;
                }
                _ => {}
            }
        }
    }
    let kind = bad(value);
    if kind == Bad::No {
        return None;
    }
    let table = &numbers[numbers.len().saturating_sub(table_len)..];
    let found = table.iter().find(|(v, _)| bad(*v) == kind);
    // A huge finite number becomes infinite when scaled: then the largest of its sign.
    let overflowed = || match kind {
        Bad::Infinite(up) => table
            .iter()
            .filter(|(v, _)| (*v > 0.0) == up)
            .max_by(|a, b| {
                a.0.abs()
                    .total_cmp(&b.0.abs())
                    .then(b.1.line.cmp(&a.1.line))
            }),
        _ => None,
    };
    found.or_else(overflowed).map(|(_, p)| *p)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_offending_value_is_found_in_the_table_not_in_the_header() {
        // "-1" in the header (a lamp count) and twice in a 4-value table.
        let file = b"-1 1000\n0 90\n5.5 -1\n  -inf 2\n";
        assert_eq!(locate_in_table(file, 4, -1.0, false), Some(Pos::new(3, 5)));
        assert_eq!(
            locate_in_table(file, 4, f64::NEG_INFINITY, false),
            Some(Pos::new(4, 3))
        );
        assert_eq!(
            locate_in_table(b"1,2\nNaN,3\n", 4, f64::NAN, false),
            Some(Pos::new(2, 1))
        );
        assert_eq!(
            locate_in_table(b"1,5\n-2,5\n", 2, -2.5, true),
            Some(Pos::new(2, 1))
        );
        assert_eq!(locate_in_table(b"1 2 3\n", 3, 7.0, false), None);
        // A scaled value (x 1.03) is found by how it is bad.
        assert_eq!(locate_in_table(file, 2, -1.03, false), None);
        assert_eq!(locate_in_table(file, 3, -1.03, false), Some(Pos::new(3, 5)));
        // 1e308 x 10 is +inf: the largest positive number is the place.
        assert_eq!(
            locate_in_table(b"1 2\n1e308 3\n", 4, f64::INFINITY, false),
            Some(Pos::new(2, 1))
        );
    }
}
