//! The header's line-by-line reader: text fields (which may hold anything) and the numbers
//! of lines 2-26, with the warnings met on the way.

use super::*;

/// 1-based character column of a byte offset in a line.
pub(super) fn column(line: &str, byte: usize) -> u32 {
    line.get(..byte).map_or(byte, |s| s.chars().count()) as u32 + 1
}

/// Line-by-line reader for the header, collecting warnings.
pub(super) struct Reader<'a> {
    pub(super) text: &'a str,
    pub(super) iter: text::LineIter<'a>,
    /// Number of the line last read (0 before the first).
    pub(super) line_no: u32,
    pub(super) last_line: &'a str,
    pub(super) warnings: Vec<Warning>,
    /// Where the first decimal comma was, and in which field.
    pub(super) comma: Option<(Pos, String)>,
    pub(super) commas: usize,
}

impl<'a> Reader<'a> {
    /// Position of the line last read.
    pub(super) fn last_pos(&self) -> Pos {
        Pos::new(self.line_no, 1)
    }

    pub(super) fn line(
        &mut self,
        field: &dyn Fn() -> String,
    ) -> Result<(u32, &'a str), ParseError> {
        match self.iter.next() {
            Some((_, text)) => {
                self.line_no += 1;
                self.last_line = text;
                Ok((self.line_no, text))
            }
            None => {
                let last = self.line_no;
                let col = self.last_line.chars().count() as u32 + 1;
                Err(ParseError::new(
                    Pos::new(last.max(1), col),
                    format!(
                        "file ended at line {last} while reading line {} ({})",
                        last + 1,
                        field()
                    ),
                ))
            }
        }
    }

    pub(super) fn text(&mut self, field: &str) -> Result<String, ParseError> {
        self.text_owned(|| field.to_string())
    }

    pub(super) fn text_owned(&mut self, field: impl Fn() -> String) -> Result<String, ParseError> {
        Ok(self.line(&field)?.1.to_string())
    }

    /// A header line holding one number: its value and the position of the value.
    pub(super) fn number_line(
        &mut self,
        field: &dyn Fn() -> String,
    ) -> Result<(Number, Pos), ParseError> {
        let (line_no, text) = self.line(field)?;
        let start = text.len() - text.trim_start().len();
        let pos = Pos::new(line_no, column(text, start));
        let tok = text.trim();
        if tok.is_empty() {
            self.warnings.push(Warning::at(
                pos,
                "empty-number",
                format!("line {line_no} ({}) is empty; read as 0", field()),
            ));
            return Ok((
                Number {
                    value: 0.0,
                    comma: false,
                    integral: true,
                },
                pos,
            ));
        }
        if tok.contains(|c: char| c.is_ascii_whitespace()) {
            return Err(ParseError::new(
                pos,
                format!(
                    "line {line_no} ({}): expected one value, found '{}'",
                    field(),
                    shorten(tok)
                ),
            ));
        }
        let n = parse_number(tok).map_err(|e| {
            ParseError::new(
                pos,
                format!(
                    "line {line_no} ({}): {}, found '{}'",
                    field(),
                    e.describe(),
                    shorten(tok)
                ),
            )
        })?;
        if n.comma {
            self.note_comma(pos, field);
        }
        Ok((n, pos))
    }

    pub(super) fn note_comma(&mut self, pos: Pos, field: &dyn Fn() -> String) {
        self.commas += 1;
        if self.comma.is_none() {
            self.comma = Some((pos, field()));
        }
    }

    pub(super) fn float_line(&mut self, field: &str) -> Result<(f64, Pos), ParseError> {
        self.float_line_owned(|| field.to_string())
    }

    pub(super) fn float_line_owned(
        &mut self,
        field: impl Fn() -> String,
    ) -> Result<(f64, Pos), ParseError> {
        let (n, pos) = self.number_line(&field)?;
        Ok((n.value, pos))
    }

    pub(super) fn int_line(&mut self, field: &str) -> Result<(i64, Pos), ParseError> {
        self.int_line_owned(|| field.to_string())
    }

    pub(super) fn int_line_owned(
        &mut self,
        field: impl Fn() -> String,
    ) -> Result<(i64, Pos), ParseError> {
        let (n, pos) = self.number_line(&field)?;
        if n.value.fract() != 0.0 || n.value.abs() > 9.0e15 {
            return Err(ParseError::new(
                pos,
                format!(
                    "line {} ({}): expected an integer, found '{}'",
                    pos.line,
                    field(),
                    n.value
                ),
            ));
        }
        if !n.integral {
            self.warnings.push(Warning::at(
                pos,
                "integer-as-decimal",
                format!(
                    "line {} ({}) is an integer written with a fraction or exponent",
                    pos.line,
                    field()
                ),
            ));
        }
        Ok((n.value as i64, pos))
    }

    /// A count that must be at least 1.
    pub(super) fn count_line(&mut self, field: &str) -> Result<(usize, Pos), ParseError> {
        let (v, pos) = self.int_line(field)?;
        if v < 1 {
            return Err(ParseError::new(
                pos,
                format!(
                    "line {} ({field}): {v} is not a count (at least 1)",
                    pos.line
                ),
            ));
        }
        Ok((v as usize, pos))
    }

    /// The next number of the numeric tail. Inlined into the loops that read the tail;
    /// everything but the common case is in out-of-line functions.
    #[inline(always)]
    pub(super) fn tail_number<'t>(
        &mut self,
        tail: &mut Tail<'t>,
        field: impl Fn() -> String,
    ) -> Result<f64, ParseError> {
        if let Some(v) = tail.next_plain() {
            return Ok(v);
        }
        let Some(tok) = tail.next_token() else {
            return Err(tail_ended(tail, &field));
        };
        match tok.number {
            Some(n) if !n.comma => Ok(n.value),
            _ => self.tail_number_slow(tail, &tok, &field),
        }
    }

    /// A tail token that the one-pass scan did not read plainly: decimal comma, exponent,
    /// long mantissa, or not a number.
    #[cold]
    #[inline(never)]
    pub(super) fn tail_number_slow(
        &mut self,
        tail: &Tail<'_>,
        tok: &Token<'_>,
        field: &dyn Fn() -> String,
    ) -> Result<f64, ParseError> {
        match tok.number.map_or_else(|| parse_number(tok.text), Ok) {
            Ok(n) => {
                if n.comma {
                    self.note_comma(tail.pos_of(tok), field);
                }
                Ok(n.value)
            }
            Err(e) => Err(ParseError::new(
                tail.pos_of(tok),
                format!(
                    "{}: {}, found '{}'",
                    field(),
                    match e {
                        NumberError::NotANumber => "expected a number",
                        NumberError::NotFinite => e.describe(),
                    },
                    shorten(tok.text)
                ),
            )),
        }
    }
}
