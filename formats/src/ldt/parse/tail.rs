//! The numeric tail after the lamp sets, read as one stream of whitespace-separated tokens
//! across line ends.

use super::*;

/// The error for a tail that ended while reading `field`.
#[cold]
#[inline(never)]
pub(super) fn tail_ended(tail: &Tail<'_>, field: &dyn Fn() -> String) -> ParseError {
    let (line, col) = tail.end();
    let (line, col) = (line.max(1), col);
    ParseError::new(
        Pos::new(line, col),
        format!("file ended at line {line} while reading {}", field()),
    )
}

/// One whitespace-separated token of the numeric tail.
#[derive(Clone, Copy)]
pub(super) struct Token<'a> {
    pub(super) text: &'a str,
    /// The value, when the one-pass scan could read it (else the grammar reads `text`).
    pub(super) number: Option<Number>,
    /// Byte offset of the token in the text.
    pub(super) start: usize,
    /// Its 1-based line, and the byte offset where that line starts.
    pub(super) line: u32,
    pub(super) line_start: usize,
}

/// The numeric tail as a stream of tokens, across line ends, scanned straight from the
/// text (line numbers are counted on the way; columns are computed only when asked for).
pub(super) struct Tail<'a> {
    pub(super) text: &'a str,
    pub(super) at: usize,
    pub(super) line: u32,
    pub(super) line_start: usize,
    /// A line end was crossed since the last token (or nothing was read yet).
    pub(super) fresh_line: bool,
    /// Where the last token started: byte offset, line, and that line's start.
    pub(super) last: (usize, u32, usize),
    /// The first line that held more than one value.
    pub(super) multi: Option<Pos>,
}

impl<'a> Tail<'a> {
    pub(super) fn new(text: &'a str, offset: usize, line: u32) -> Self {
        Tail {
            text,
            at: offset,
            line,
            line_start: offset,
            fresh_line: true,
            last: (offset, line, offset),
            multi: None,
        }
    }

    pub(super) fn remaining_bytes(&self) -> usize {
        self.text.len() - self.at
    }

    pub(super) fn pos_of(&self, tok: &Token<'_>) -> Pos {
        Pos::new(
            tok.line,
            text::column_of(self.text, tok.line_start, tok.start),
        )
    }

    /// The common case of [`Tail::next_token`] in one tight pass: a plain number
    /// (`[-+]digits[.digits]`, at most 15 digits) alone on its line, after LF or CRLF
    /// line ends, spaces and tabs. Anything else (a lone CR, a second value on a line, a
    /// comma, an exponent, a non-number, the end of the text) returns `None` and leaves the
    /// state untouched, so [`Tail::next_token`] reads it with full care.
    #[inline(always)]
    pub(super) fn next_plain(&mut self) -> Option<f64> {
        let b = self.text.as_bytes();
        let mut i = self.at;
        let mut line = self.line;
        let mut line_start = self.line_start;
        let mut fresh = self.fresh_line;
        loop {
            match *b.get(i)? {
                b'\n' => {
                    i += 1;
                    line += 1;
                    line_start = i;
                    fresh = true;
                }
                b'\r' if b.get(i + 1) == Some(&b'\n') => i += 1,
                b' ' | b'\t' => i += 1,
                _ => break,
            }
        }
        if !fresh {
            return None;
        }
        let start = i;
        let (stop, number) = scan_simple(b, start);
        let n = number?;
        if n.comma
            || b.get(stop)
                .is_some_and(|&c| c > b' ' || !c.is_ascii_whitespace())
        {
            return None;
        }
        self.at = stop;
        self.line = line;
        self.line_start = line_start;
        self.fresh_line = false;
        self.last = (start, line, line_start);
        Some(n.value)
    }

    #[inline(always)]
    pub(super) fn next_token(&mut self) -> Option<Token<'a>> {
        let b = self.text.as_bytes();
        let mut i = self.at;
        while i < b.len() {
            // Every ASCII whitespace byte is at most b' '.
            if b[i] > b' ' {
                break;
            }
            match b[i] {
                b'\n' => {
                    self.line += 1;
                    self.line_start = i + 1;
                    self.fresh_line = true;
                }
                b'\r' if b.get(i + 1) != Some(&b'\n') => {
                    self.line += 1;
                    self.line_start = i + 1;
                    self.fresh_line = true;
                }
                c if c.is_ascii_whitespace() => {}
                _ => break,
            }
            i += 1;
        }
        if i == b.len() {
            self.at = i;
            return None;
        }
        let start = i;
        let (stop, mut number) = scan_simple(b, start);
        i = stop;
        if i < b.len() && (b[i] > b' ' || !b[i].is_ascii_whitespace()) {
            number = None; // more follows: the grammar decides
            while i < b.len() && (b[i] > b' ' || !b[i].is_ascii_whitespace()) {
                i += 1;
            }
        }
        self.at = i;
        let tok = Token {
            // Cut at ASCII bytes only, so always on character boundaries.
            text: &self.text[start..i],
            number,
            start,
            line: self.line,
            line_start: self.line_start,
        };
        if !self.fresh_line && self.multi.is_none() {
            self.multi = Some(self.pos_of(&tok));
        }
        self.fresh_line = false;
        self.last = (start, tok.line, tok.line_start);
        Some(tok)
    }

    /// Position of the last token read.
    pub(super) fn last_pos(&self) -> Pos {
        let (start, line, line_start) = self.last;
        Pos::new(line, text::column_of(self.text, line_start, start))
    }

    /// Number of the last line, once the scan has reached the end of the text.
    pub(super) fn last_line(&self) -> u32 {
        if self.at == self.line_start && self.line > 1 && self.at == self.text.len() {
            self.line - 1
        } else {
            self.line
        }
    }

    /// Line and column just after the last character of the file (on its last line).
    pub(super) fn end(&self) -> (u32, u32) {
        let t = self.text;
        let mut end = t.len();
        if t.ends_with("\r\n") {
            end -= 2;
        } else if t.ends_with(['\n', '\r']) {
            end -= 1;
        }
        let p = text::pos_at(t, end);
        (p.line, p.column)
    }
}
