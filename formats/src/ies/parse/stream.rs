//! The numbers after the TILT line as one token stream, with the checks of angle lists, the
//! TILT records, and what may follow the last value.

use super::*;

/// The number stream with the text it came from.
pub(super) struct Stream<'a> {
    pub(super) text: &'a str,
    pub(super) lx: Lexer<'a>,
}

/// Show a token in a message: at most 40 characters, control characters escaped.
pub(super) fn show(tok: &str) -> String {
    let mut s: String = tok.chars().take(40).flat_map(char::escape_debug).collect();
    if tok.chars().nth(40).is_some() {
        s.push('…');
    }
    s
}

impl<'a> Stream<'a> {
    pub(super) fn eof(&self, message: String) -> ParseError {
        ParseError::new(pos_at(self.text, self.text.len()), message)
    }

    /// The next token as a finite number. `what` names it for messages ("vertical angle 3
    /// of 19"); `ended` gives the message when the file ends here.
    #[inline(always)]
    pub(super) fn number(
        &mut self,
        what: impl Fn() -> String,
        ended: impl Fn() -> String,
    ) -> Result<(f64, Token<'a>), ParseError> {
        if let Some(found) = self.lx.next_plain() {
            return Ok(found);
        }
        self.number_slow(what, ended)
    }

    /// [`Stream::number`] for tokens that are not plain decimals, and for the end of file.
    #[inline(never)]
    pub(super) fn number_slow(
        &mut self,
        what: impl Fn() -> String,
        ended: impl Fn() -> String,
    ) -> Result<(f64, Token<'a>), ParseError> {
        let Some((tok, value)) = self.lx.next_number() else {
            return Err(self.eof(ended()));
        };
        match value {
            Some(v) if v.is_finite() => Ok((v, tok)),
            Some(_) => Err(ParseError::new(
                tok.pos(self.text),
                format!(
                    "{} is `{}`, which is not a finite number",
                    what(),
                    show(tok.text)
                ),
            )),
            None => Err(ParseError::new(
                tok.pos(self.text),
                format!("expected {}, found `{}`", what(), show(tok.text)),
            )),
        }
    }

    /// A count: a whole number (written `3` or `3.0`) from `min` to [`MAX_COUNT`].
    pub(super) fn count(
        &self,
        v: f64,
        tok: &Token<'_>,
        name: &str,
        min: usize,
    ) -> Result<usize, ParseError> {
        let pos = tok.pos(self.text);
        if v.fract() != 0.0 {
            return Err(ParseError::new(
                pos,
                format!("{name} must be a whole number, found {}", show(tok.text)),
            ));
        }
        if v < min as f64 {
            return Err(ParseError::new(
                pos,
                format!("{name} must be at least {min}, found {}", show(tok.text)),
            ));
        }
        if v > MAX_COUNT as f64 {
            return Err(ParseError::new(
                pos,
                format!(
                    "{name} {} is absurd (limit {MAX_COUNT}); the file is corrupt",
                    show(tok.text)
                ),
            ));
        }
        Ok(v as usize)
    }

    /// Room to reserve for `n` values: never more than the bytes left could hold.
    pub(super) fn room(&self, n: usize) -> usize {
        n.min(self.lx.remaining_bytes() / 2 + 1)
    }

    /// `n` numbers of a list, each checked by `check` (given index, value, token).
    pub(super) fn list(
        &mut self,
        n: usize,
        noun: &str,
        mut check: impl FnMut(usize, f64, &Token<'a>, &str) -> Result<(), ParseError>,
    ) -> Result<Vec<f64>, ParseError> {
        let mut out = Vec::with_capacity(self.room(n));
        for i in 0..n {
            let (v, tok) = self.number(
                || format!("{noun} {} of {n}", i + 1),
                || format!("expected {n} {noun}s, file ended after {i}"),
            )?;
            check(i, v, &tok, self.text)?;
            out.push(v);
        }
        Ok(out)
    }
}

/// Angles must increase strictly and lie in `lo..=hi`.
pub(super) fn angle_check<'a>(
    noun: &'a str,
    n: usize,
    lo: f64,
    hi: f64,
    ptype: &'a str,
) -> impl FnMut(usize, f64, &Token<'_>, &str) -> Result<(), ParseError> + 'a {
    let mut prev: Option<f64> = None;
    move |i, v, tok, text| {
        if v < lo || v > hi {
            return Err(ParseError::new(
                tok.pos(text),
                format!(
                    "{noun} {} of {n} is {}, outside {lo}..{hi} for {ptype} photometry",
                    i + 1,
                    show(tok.text)
                ),
            ));
        }
        if let Some(p) = prev
            && v <= p
        {
            return Err(ParseError::new(
                tok.pos(text),
                format!(
                    "{noun} {} of {n} is {}, not greater than the one before it ({p}); \
                     angles must increase",
                    i + 1,
                    show(tok.text)
                ),
            ));
        }
        prev = Some(v);
        Ok(())
    }
}

/// The four TILT records: lamp geometry, pair count, angles, factors.
pub(super) fn tilt_records(s: &mut Stream<'_>) -> Result<TiltData, ParseError> {
    let (g, tok) = s.number(
        || "the tilt lamp-to-luminaire geometry (1, 2 or 3)".into(),
        || "expected the tilt lamp-to-luminaire geometry, file ended".into(),
    )?;
    if !(g == 1.0 || g == 2.0 || g == 3.0) {
        return Err(ParseError::new(
            tok.pos(s.text),
            format!(
                "the tilt lamp-to-luminaire geometry must be 1, 2 or 3, found {}",
                show(tok.text)
            ),
        ));
    }
    let (n, tok) = s.number(
        || "the number of tilt angle/factor pairs".into(),
        || "expected the number of tilt angle/factor pairs, file ended".into(),
    )?;
    let n = s.count(n, &tok, "the number of tilt angle/factor pairs", 1)?;
    let angles_deg = s.list(n, "tilt angle", |_, _, _, _| Ok(()))?;
    let factors = s.list(n, "tilt factor", |_, _, _, _| Ok(()))?;
    Ok(TiltData {
        lamp_geometry: g as u32,
        angles_deg,
        factors,
    })
}

/// After the last value: trailing text, final newline, long lines.
pub(super) fn finish(s: &mut Stream<'_>, last: &str, warnings: &mut Vec<Warning>) {
    if let Some(tok) = s.lx.next_token() {
        let rest = &s.text[tok.start..];
        let line_end = rest.find(['\r', '\n']).unwrap_or(rest.len());
        warnings.push(Warning::at(
            tok.pos(s.text),
            "trailing-data",
            format!(
                "text after {last} is ignored: `{}`",
                show(&rest[..line_end])
            ),
        ));
        while s.lx.next_token().is_some() {}
    }
    s.lx.finish();
    if let Some(c) = s.lx.first_comma {
        warnings.push(Warning::at(
            c,
            "comma-separator",
            "numbers are separated by commas (LM-63 allows it; many readers do not)",
        ));
    }
    if !s.text.ends_with(['\n', '\r']) {
        warnings.push(Warning::at(
            pos_at(s.text, s.text.len()),
            "no-final-newline",
            "the last line has no line end",
        ));
    }
}
