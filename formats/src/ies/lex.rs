//! The number stream after `TILT=`: tokens, their places, and a fast float reader.
//!
//! LM-63-2002 §3 lets values be separated by "a comma, a space, multiple spaces, or a
//! carriage-return and line-feed", and records run over lines freely, so everything after
//! the `TILT=` line is one stream of tokens. The lexer keeps the line number and the offset
//! where the current line starts, so that any token can be turned into a line and column
//! without a second pass; columns are only counted when a message needs one.
//!
//! Speed matters here (the whole file is numbers): [`parse_number`] reads plain decimals
//! exactly with Clinger's fast path and hands anything else to the standard library, so the
//! result is always the correctly rounded value that `str::parse::<f64>` gives.

use crate::diag::Pos;
use crate::text::column_of;

/// One token of the number stream: the text between separators.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Token<'a> {
    /// The token text (never empty, never holds a separator).
    pub text: &'a str,
    /// Byte offset of its first byte in the decoded text.
    pub start: usize,
    /// 1-based line.
    pub line: u32,
    /// Byte offset where its line starts.
    pub line_start: usize,
}

/// Lines longer than a limit, counted as the lexer passes their ends.
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct LongLines {
    /// Maximum characters per line (without the line end); `usize::MAX` for none.
    pub limit: usize,
    /// How many lines were longer.
    pub count: usize,
    /// The first such line: line number and length in characters.
    pub first: Option<(u32, usize)>,
}

impl LongLines {
    pub fn new(limit: usize) -> Self {
        LongLines {
            limit,
            count: 0,
            first: None,
        }
    }
    /// Note a line of `text[start..end]` (without its line end).
    #[inline]
    pub fn check(&mut self, text: &str, line: u32, start: usize, end: usize) {
        if end - start > self.limit {
            let seg = &text[start..end];
            let n = if seg.is_ascii() {
                seg.len()
            } else {
                seg.chars().count()
            };
            if n > self.limit {
                self.count += 1;
                if self.first.is_none() {
                    self.first = Some((line, n));
                }
            }
        }
    }
}

/// Is this byte a separator of the number stream?
#[inline]
fn is_sep(b: u8) -> bool {
    matches!(b, b' ' | b'\t' | b',' | b'\r' | b'\n' | 0x0B | 0x0C)
}

/// Streams tokens from a start offset to the end of the text.
#[derive(Debug)]
pub(crate) struct Lexer<'a> {
    text: &'a str,
    pos: usize,
    line: u32,
    line_start: usize,
    /// Place of the first comma used as a separator.
    pub first_comma: Option<Pos>,
    /// Over-long lines seen so far.
    pub long: LongLines,
}

impl<'a> Lexer<'a> {
    /// A lexer starting at byte `start`, which is on line `line` beginning at `line_start`.
    pub fn new(text: &'a str, start: usize, line: u32, line_start: usize, limit: usize) -> Self {
        Lexer {
            text,
            pos: start,
            line,
            line_start,
            first_comma: None,
            long: LongLines::new(limit),
        }
    }

    /// Skip separators, counting lines.
    #[inline(always)]
    fn skip(&mut self) {
        let bytes = self.text.as_bytes();
        let mut i = self.pos;
        while i < bytes.len() {
            match bytes[i] {
                b' ' | b'\t' | 0x0B | 0x0C => i += 1,
                b'\n' => {
                    self.end_line(i);
                    i += 1;
                    self.line_start = i;
                }
                b'\r' => {
                    if bytes.get(i + 1) == Some(&b'\n') {
                        self.end_line(i);
                        i += 2;
                    } else {
                        self.end_line(i);
                        i += 1;
                    }
                    self.line_start = i;
                }
                b',' => {
                    if self.first_comma.is_none() {
                        self.first_comma = Some(Pos::new(
                            self.line,
                            column_of(self.text, self.line_start, i),
                        ));
                    }
                    i += 1;
                }
                _ => break,
            }
        }
        self.pos = i;
    }

    #[inline]
    fn end_line(&mut self, at: usize) {
        self.long.check(self.text, self.line, self.line_start, at);
        self.line = self.line.saturating_add(1);
    }

    /// The next token, or `None` at the end of the text.
    #[inline]
    pub fn next_token(&mut self) -> Option<Token<'a>> {
        self.skip();
        let bytes = self.text.as_bytes();
        let start = self.pos;
        if start >= bytes.len() {
            return None;
        }
        let mut i = start;
        while i < bytes.len() && !is_sep(bytes[i]) {
            i += 1;
        }
        self.pos = i;
        Some(Token {
            text: &self.text[start..i],
            start,
            line: self.line,
            line_start: self.line_start,
        })
    }

    /// Fast path for the common case: skip separators and read a plain decimal that ends
    /// at a separator or the end of the text, returning it with its token. `None` leaves
    /// the lexer at the token's start (separators skipped), for [`Lexer::next_number`].
    #[inline(always)]
    pub fn next_plain(&mut self) -> Option<(f64, Token<'a>)> {
        self.skip();
        let bytes = self.text.as_bytes();
        let start = self.pos;
        if start >= bytes.len() {
            return None;
        }
        let (v, end) = scan_decimal(bytes, start);
        let v = v?;
        if end < bytes.len() && !is_sep(bytes[end]) {
            return None;
        }
        self.pos = end;
        Some((
            v,
            Token {
                text: &self.text[start..end],
                start,
                line: self.line,
                line_start: self.line_start,
            },
        ))
    }

    /// The next token and its value (`None` when it is not a number; the value may be
    /// infinite or NaN for `inf`, `nan`, `1e999`). Plain decimals are read in the same
    /// pass that finds the token's end; anything else goes to [`parse_number`].
    #[inline]
    pub fn next_number(&mut self) -> Option<(Token<'a>, Option<f64>)> {
        self.skip();
        let bytes = self.text.as_bytes();
        let start = self.pos;
        if start >= bytes.len() {
            return None;
        }
        let (fast, end) = scan_decimal(bytes, start);
        let mut i = end;
        let value = if i >= bytes.len() || is_sep(bytes[i]) {
            fast
        } else {
            None
        };
        let slow = value.is_none();
        if slow {
            while i < bytes.len() && !is_sep(bytes[i]) {
                i += 1;
            }
        }
        self.pos = i;
        let tok = Token {
            text: &self.text[start..i],
            start,
            line: self.line,
            line_start: self.line_start,
        };
        let value = if slow { parse_number(tok.text) } else { value };
        Some((tok, value))
    }

    /// Finish: count the last line's length (call after the last token was taken and the
    /// rest has been looked at with [`Lexer::next_token`]).
    pub fn finish(&mut self) {
        self.skip();
        if self.line_start < self.text.len() {
            let end = self.text.len();
            self.long.check(self.text, self.line, self.line_start, end);
        }
    }

    /// Bytes not yet read (an upper bound for the tokens left is half of this, plus one).
    pub fn remaining_bytes(&self) -> usize {
        self.text.len() - self.pos
    }
}

impl Token<'_> {
    /// Line and column of the token's first character.
    pub fn pos(&self, text: &str) -> Pos {
        Pos::new(self.line, column_of(text, self.line_start, self.start))
    }
}

/// Powers of ten that f64 holds exactly.
const POW10: [f64; 23] = [
    1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15, 1e16,
    1e17, 1e18, 1e19, 1e20, 1e21, 1e22,
];

/// Read a number token. Returns the value `str::parse::<f64>` gives (which may be infinite
/// or NaN for `inf`, `nan`, `1e999`), or `None` when the token is not a number.
#[inline]
pub(crate) fn parse_number(s: &str) -> Option<f64> {
    fast_decimal(s.as_bytes()).or_else(|| s.parse::<f64>().ok())
}

/// Read a token of plain decimal text exactly, if it is one.
#[inline]
fn fast_decimal(b: &[u8]) -> Option<f64> {
    match scan_decimal(b, 0) {
        (Some(v), end) if end == b.len() => Some(v),
        _ => None,
    }
}

/// Scan `[+-]digits[.digits][(e|E)[+-]digits]` from `start`; returns the value when it can
/// be had exactly and the offset where the scan stopped. Exact means at most 19 digits
/// (leading zeros included), a mantissa within 2^53 and a power of ten within 22: then one
/// multiplication or division of two exact operands is correctly rounded (Clinger's fast
/// path), which is what `str::parse::<f64>` gives. `None` hands over to the std parser.
#[inline(always)]
fn scan_decimal(b: &[u8], start: usize) -> (Option<f64>, usize) {
    let mut i = start;
    let neg = match b.get(i) {
        Some(b'-') => {
            i += 1;
            true
        }
        Some(b'+') => {
            i += 1;
            false
        }
        _ => false,
    };
    let mut mant: u64 = 0;
    let int_start = i;
    while i < b.len() && b[i].is_ascii_digit() {
        mant = mant.wrapping_mul(10).wrapping_add(u64::from(b[i] - b'0'));
        i += 1;
    }
    let mut digits = i - int_start;
    let mut exp: i64 = 0;
    if i < b.len() && b[i] == b'.' {
        i += 1;
        let frac_start = i;
        while i < b.len() && b[i].is_ascii_digit() {
            mant = mant.wrapping_mul(10).wrapping_add(u64::from(b[i] - b'0'));
            i += 1;
        }
        digits += i - frac_start;
        exp = -((i - frac_start) as i64);
    }
    if digits == 0 {
        return (None, i);
    }
    if i < b.len() && (b[i] == b'e' || b[i] == b'E') {
        i += 1;
        let eneg = match b.get(i) {
            Some(b'-') => {
                i += 1;
                true
            }
            Some(b'+') => {
                i += 1;
                false
            }
            _ => false,
        };
        let e_start = i;
        let mut e: i64 = 0;
        while i < b.len() && b[i].is_ascii_digit() {
            if e < 100_000 {
                e = e * 10 + i64::from(b[i] - b'0');
            }
            i += 1;
        }
        if i == e_start {
            return (None, i);
        }
        exp += if eneg { -e } else { e };
    }
    if digits > 19 {
        return (None, i);
    }
    if mant == 0 {
        return (Some(if neg { -0.0 } else { 0.0 }), i);
    }
    if mant > (1u64 << 53) || !(-22..=22).contains(&exp) {
        return (None, i);
    }
    let m = mant as f64;
    let v = if exp >= 0 {
        m * POW10[exp as usize]
    } else {
        m / POW10[(-exp) as usize]
    };
    (Some(if neg { -v } else { v }), i)
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    #[test]
    fn numbers_like_std() {
        for s in [
            "0",
            "-0",
            "1",
            "3.0",
            "0.5",
            ".5",
            "5.",
            "-1.25",
            "+7",
            "1e3",
            "1.5E-2",
            "2e+2",
            "0.000",
            "123456789.123456789",
            "1e22",
            "1e23",
            "9007199254740993",
            "0.1",
            "1e-7",
        ] {
            let want: f64 = s.parse().unwrap();
            let got = parse_number(s).unwrap();
            assert_eq!(got.to_bits(), want.to_bits(), "{s}");
        }
        for s in [
            "", ".", "-", "e5", "1e", "1.0.0", "abc", "1,5", "0x10", "--1",
        ] {
            assert_eq!(parse_number(s), None, "{s}");
        }
        assert!(parse_number("NaN").unwrap().is_nan());
        assert!(parse_number("inf").unwrap().is_infinite());
        assert!(parse_number("1e999").unwrap().is_infinite());
    }

    #[test]
    fn tokens_and_places() {
        let t = "1 2,3\r\n  4\n\t5\r6";
        let mut lx = Lexer::new(t, 0, 1, 0, 80);
        let mut got = vec![];
        while let Some(tok) = lx.next_token() {
            got.push((tok.text, tok.pos(t)));
        }
        assert_eq!(
            got,
            vec![
                ("1", Pos::new(1, 1)),
                ("2", Pos::new(1, 3)),
                ("3", Pos::new(1, 5)),
                ("4", Pos::new(2, 3)),
                ("5", Pos::new(3, 2)),
                ("6", Pos::new(4, 1)),
            ]
        );
        assert_eq!(lx.first_comma, Some(Pos::new(1, 4)));
    }

    #[test]
    fn stream_values_match_tokens() {
        let t = "1.5 -0 2e3,abc 1e999\n.5 5. 12345678901234567890123";
        let mut lx = Lexer::new(t, 0, 1, 0, 80);
        let mut got = vec![];
        while let Some((tok, v)) = lx.next_number() {
            assert_eq!(
                v.map(f64::to_bits),
                parse_number(tok.text).map(f64::to_bits)
            );
            got.push(tok.text);
        }
        assert_eq!(
            got,
            [
                "1.5",
                "-0",
                "2e3",
                "abc",
                "1e999",
                ".5",
                "5.",
                "12345678901234567890123"
            ]
        );
    }

    proptest! {
        #[test]
        fn fast_path_agrees_with_std(s in "[-+]?[0-9]{0,22}(\\.[0-9]{0,22})?([eE][-+]?[0-9]{1,3})?") {
            let want = s.parse::<f64>().ok();
            let got = parse_number(&s);
            match (want, got) {
                (Some(w), Some(g)) => prop_assert_eq!(w.to_bits(), g.to_bits()),
                (None, None) => {}
                (w, g) => prop_assert!(false, "{s}: std {w:?}, ours {g:?}"),
            }
        }

        #[test]
        fn display_round_trips(x in any::<f64>().prop_filter("finite", |x| x.is_finite())) {
            let s = format!("{x}");
            prop_assert_eq!(parse_number(&s).unwrap().to_bits(), x.to_bits());
            let s = format!("{x:e}");
            prop_assert_eq!(parse_number(&s).unwrap().to_bits(), x.to_bits());
        }
    }
}
