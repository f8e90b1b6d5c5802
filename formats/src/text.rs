//! Decoding the bytes of a text file: BOM, UTF-8 or Latin-1, line ends.
//!
//! Real photometric files are mostly ASCII, but some carry a UTF-8 BOM (ERCO ilumetrix
//! exports), Latin-1 or Windows-1252 bytes in text fields (a degree sign as 0xB0), and CRLF,
//! LF or mixed line ends. Readers decode first, then parse the decoded text.
//!
//! Every byte that a reader treats as syntax (digits, signs, separators, line ends, `[`,
//! `]`, `=`) is ASCII, and ASCII bytes never occur inside a multi-byte UTF-8 sequence, so a
//! reader may cut the decoded text at any ASCII byte it finds without splitting a character.

use std::borrow::Cow;

use crate::diag::{Pos, Warning};

/// Decoded text of a file and what was unusual about its bytes.
#[derive(Debug, Clone, PartialEq)]
pub struct Decoded {
    /// The text, with a leading BOM removed. Line ends are left as they were.
    pub text: String,
    /// BOM, Latin-1 fallback, mixed line ends.
    pub warnings: Vec<Warning>,
}

/// Windows-1252 characters for the bytes 0x80-0x9F (where it differs from Latin-1). The five
/// bytes that Windows-1252 leaves undefined map to the Latin-1 C1 controls, as browsers do.
const CP1252_HIGH: [char; 32] = [
    '\u{20AC}', '\u{0081}', '\u{201A}', '\u{0192}', '\u{201E}', '\u{2026}', '\u{2020}', '\u{2021}',
    '\u{02C6}', '\u{2030}', '\u{0160}', '\u{2039}', '\u{0152}', '\u{008D}', '\u{017D}', '\u{008F}',
    '\u{0090}', '\u{2018}', '\u{2019}', '\u{201C}', '\u{201D}', '\u{2022}', '\u{2013}', '\u{2014}',
    '\u{02DC}', '\u{2122}', '\u{0161}', '\u{203A}', '\u{0153}', '\u{009D}', '\u{017E}', '\u{0178}',
];

fn cp1252(b: u8) -> char {
    match b {
        0x80..=0x9F => CP1252_HIGH[(b - 0x80) as usize],
        _ => b as char,
    }
}

/// Decode bytes as UTF-8, falling back to Windows-1252/Latin-1 when they are not valid UTF-8.
///
/// Warnings (codes): `bom` (a UTF-8 byte order mark was removed), `latin1` (not UTF-8; read
/// as Windows-1252, which is Latin-1 plus printable characters in 0x80-0x9F),
/// `mixed-line-ends` (more than one of CRLF, LF and lone CR).
pub fn decode(bytes: &[u8]) -> Decoded {
    let (text, warnings) = decode_borrowed(bytes);
    Decoded {
        text: text.into_owned(),
        warnings,
    }
}

/// [`decode`] without copying: valid UTF-8 (the usual case) is borrowed from `bytes`, so a
/// reader that only needs `&str` saves a copy of the whole file. Same text, same warnings.
pub fn decode_borrowed(bytes: &[u8]) -> (Cow<'_, str>, Vec<Warning>) {
    let mut warnings = Vec::new();
    let mut body = bytes;
    if let Some(rest) = body.strip_prefix(&[0xEF, 0xBB, 0xBF]) {
        body = rest;
        warnings.push(Warning::at(
            Pos::new(1, 1),
            "bom",
            "the file starts with a UTF-8 byte order mark; ignored",
        ));
    }
    let text = match std::str::from_utf8(body) {
        Ok(s) => Cow::Borrowed(s),
        Err(e) => {
            let at = e.valid_up_to();
            let pos = pos_at(&String::from_utf8_lossy(&body[..at]), at);
            warnings.push(Warning::at(
                pos,
                "latin1",
                format!(
                    "the file is not valid UTF-8 (byte 0x{:02X} at {pos}); read as Windows-1252/Latin-1",
                    body[at]
                ),
            ));
            Cow::Owned(body.iter().map(|&b| cp1252(b)).collect())
        }
    };
    let ends = count_line_ends(text.as_bytes());
    let kinds = [ends.crlf, ends.lf, ends.cr]
        .iter()
        .filter(|&&n| n > 0)
        .count();
    if kinds > 1 {
        warnings.push(Warning::file(
            "mixed-line-ends",
            format!(
                "the file mixes line ends: {} CRLF, {} LF, {} lone CR",
                ends.crlf, ends.lf, ends.cr
            ),
        ));
    }
    (text, warnings)
}

/// How many line ends of each kind a text holds.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct LineEnds {
    /// `\r\n` pairs.
    pub crlf: usize,
    /// `\n` not preceded by `\r`.
    pub lf: usize,
    /// `\r` not followed by `\n`.
    pub cr: usize,
}

/// Count CRLF, LF and lone CR line ends. This runs over every byte of every file, so the
/// three counts are taken in one pass, 128 bytes at a time into `u8` lanes, which the
/// compiler vectorises. A CR at the end of one chunk pairs with the LF that starts the next.
pub fn count_line_ends(bytes: &[u8]) -> LineEnds {
    const CHUNK: usize = 128;
    let (mut lf, mut cr, mut crlf) = (0usize, 0usize, 0usize);
    // Pairs (bytes[i], bytes[i + 1]) for i in 0..len-1; plus the last byte alone.
    let Some((&last, _)) = bytes.split_last() else {
        return LineEnds::default();
    };
    let (a, b) = (&bytes[..bytes.len() - 1], &bytes[1..]);
    let mut ca = a.chunks_exact(CHUNK);
    let mut cb = b.chunks_exact(CHUNK);
    for (x, y) in (&mut ca).zip(&mut cb) {
        let (mut l, mut c, mut p) = (0u8, 0u8, 0u8);
        for (&u, &v) in x.iter().zip(y) {
            l = l.wrapping_add(u8::from(u == b'\n'));
            c = c.wrapping_add(u8::from(u == b'\r'));
            p = p.wrapping_add(u8::from(u == b'\r') & u8::from(v == b'\n'));
        }
        lf += usize::from(l);
        cr += usize::from(c);
        crlf += usize::from(p);
    }
    for (&u, &v) in ca.remainder().iter().zip(cb.remainder()) {
        lf += usize::from(u == b'\n');
        cr += usize::from(u == b'\r');
        crlf += usize::from(u == b'\r' && v == b'\n');
    }
    lf += usize::from(last == b'\n');
    cr += usize::from(last == b'\r');
    LineEnds {
        crlf,
        lf: lf - crlf,
        cr: cr - crlf,
    }
}

/// Split text into lines on CRLF, LF or a lone CR, keeping the byte offset where each starts.
pub fn lines(text: &str) -> Vec<(usize, &str)> {
    LineIter::new(text).collect()
}

/// An iterator over the lines of a text (CRLF, LF or lone CR), yielding `(offset, line)`
/// without the line end; [`lines`] collects it. A final line without a line end is yielded;
/// an empty text yields nothing.
#[derive(Debug, Clone)]
pub struct LineIter<'a> {
    text: &'a str,
    pos: usize,
}

impl<'a> LineIter<'a> {
    /// Lines of `text` from its start.
    pub fn new(text: &'a str) -> Self {
        LineIter { text, pos: 0 }
    }
    /// Byte offset where the next line starts.
    pub fn offset(&self) -> usize {
        self.pos
    }
}

impl<'a> Iterator for LineIter<'a> {
    type Item = (usize, &'a str);
    fn next(&mut self) -> Option<Self::Item> {
        let bytes = self.text.as_bytes();
        let start = self.pos;
        if start >= bytes.len() {
            return None;
        }
        let mut i = start;
        while i < bytes.len() {
            match bytes[i] {
                b'\n' => {
                    self.pos = i + 1;
                    return Some((start, &self.text[start..i]));
                }
                b'\r' => {
                    self.pos = if bytes.get(i + 1) == Some(&b'\n') {
                        i + 2
                    } else {
                        i + 1
                    };
                    return Some((start, &self.text[start..i]));
                }
                _ => i += 1,
            }
        }
        self.pos = bytes.len();
        Some((start, &self.text[start..]))
    }
}

/// The 1-based line and column (in characters) of a byte offset in `text`. Offsets past the
/// end, or inside a character, are clamped to the nearest place before them.
pub fn pos_at(text: &str, offset: usize) -> Pos {
    let mut offset = offset.min(text.len());
    while !text.is_char_boundary(offset) {
        offset -= 1;
    }
    let bytes = &text.as_bytes()[..offset];
    let mut line = 1u32;
    let mut line_start = 0usize;
    let mut i = 0;
    while i < bytes.len() {
        match bytes[i] {
            b'\n' => {
                line = line.saturating_add(1);
                line_start = i + 1;
            }
            b'\r' if text.as_bytes().get(i + 1) != Some(&b'\n') => {
                line = line.saturating_add(1);
                line_start = i + 1;
            }
            _ => {}
        }
        i += 1;
    }
    Pos::new(line, column_of(text, line_start, offset))
}

/// The 1-based column (in characters) of byte `offset` on the line starting at `line_start`.
pub fn column_of(text: &str, line_start: usize, offset: usize) -> u32 {
    let seg = text.get(line_start..offset).unwrap_or("");
    let n = if seg.is_ascii() {
        seg.len()
    } else {
        seg.chars().count()
    };
    u32::try_from(n).unwrap_or(u32::MAX - 1) + 1
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lines_split_on_every_kind_of_end() {
        let v = lines("a\r\nb\nc\rd");
        assert_eq!(v, vec![(0, "a"), (3, "b"), (5, "c"), (7, "d")]);
        assert_eq!(lines(""), vec![]);
        assert_eq!(lines("x\n"), vec![(0, "x")]);
        assert_eq!(lines("\n\n"), vec![(0, ""), (1, "")]);
    }

    #[test]
    fn decode_reports_bom_latin1_and_mixed_ends() {
        let d = decode(b"\xEF\xBB\xBFab\r\ncd\n");
        assert_eq!(d.text, "ab\r\ncd\n");
        let codes: Vec<_> = d.warnings.iter().map(|w| w.code.as_str()).collect();
        assert_eq!(codes, ["bom", "mixed-line-ends"]);
        let d = decode(b"x\xB0\x93y\n");
        assert_eq!(d.text, "x\u{B0}\u{201C}y\n");
        assert_eq!(d.warnings[0].code, "latin1");
        assert_eq!(d.warnings[0].pos, Some(Pos::new(1, 2)));
    }

    #[test]
    fn line_end_counts() {
        let e = count_line_ends(b"a\r\nb\nc\rd\r");
        assert_eq!(
            e,
            LineEnds {
                crlf: 1,
                lf: 1,
                cr: 2
            }
        );
        let e = count_line_ends(b"\r\r\n");
        assert_eq!(
            e,
            LineEnds {
                crlf: 1,
                lf: 0,
                cr: 1
            }
        );
    }

    fn naive_line_ends(b: &[u8]) -> LineEnds {
        let mut e = LineEnds::default();
        let mut i = 0;
        while i < b.len() {
            match (b[i], b.get(i + 1)) {
                (b'\r', Some(b'\n')) => {
                    e.crlf += 1;
                    i += 1;
                }
                (b'\r', _) => e.cr += 1,
                (b'\n', _) => e.lf += 1,
                _ => {}
            }
            i += 1;
        }
        e
    }

    proptest::proptest! {
        #[test]
        fn chunked_counts_match_naive(b in proptest::collection::vec(
            proptest::sample::select(vec![b'\r', b'\n', b'a', b' ']), 0..600)) {
            proptest::prop_assert_eq!(count_line_ends(&b), naive_line_ends(&b));
        }
    }

    #[test]
    fn positions_count_characters() {
        let t = "ab\r\n\u{B0}x\ry";
        assert_eq!(pos_at(t, 0), Pos::new(1, 1));
        assert_eq!(pos_at(t, 4), Pos::new(2, 1));
        assert_eq!(pos_at(t, 6), Pos::new(2, 2));
        assert_eq!(pos_at(t, 5), Pos::new(2, 1));
        assert_eq!(pos_at(t, 8), Pos::new(3, 1));
        assert_eq!(pos_at(t, 99), Pos::new(3, 2));
    }
}
