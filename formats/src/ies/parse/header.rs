//! The text before the numbers: the version line, keyword lines, and where the TILT line
//! and the numeric data start.

use super::*;

pub(super) fn starts_with_tilt(line: &str) -> bool {
    let t = line.trim_start().as_bytes();
    t.len() >= 5 && t[..5].eq_ignore_ascii_case(b"TILT=")
}

/// Line-length limits of an edition, in characters without the line end.
pub(super) fn limits(v: IesVersion) -> (usize, usize) {
    match v {
        // LM-63-1986/1991/1995: 80 for the label and TILT= line, 132 after.
        IesVersion::Lm63_1986 | IesVersion::Lm63_1991 | IesVersion::Lm63_1995 => (80, 132),
        // LM-63-2002: 256 including CR LF.
        IesVersion::Lm63_2002 => (254, 254),
        // LM-63-2019 sets no limit.
        IesVersion::Lm63_2019 => (usize::MAX, usize::MAX),
    }
}

/// Recognise the version tag on line 1: trimmed, case-insensitive, inner spaces tolerated
/// with a warning. Returns the version and whether line 1 is a tag.
pub(super) fn detect_version(line: &str, warnings: &mut Vec<Warning>) -> (IesVersion, bool) {
    let t = line.trim();
    let compact: String = t
        .chars()
        .filter(|c| !c.is_whitespace())
        .collect::<String>()
        .to_ascii_uppercase();
    let found = match compact.as_str() {
        "IESNA91" | "IESNA:LM-63-1991" => Some(IesVersion::Lm63_1991),
        "IESNA:LM-63-1995" => Some(IesVersion::Lm63_1995),
        "IESNA:LM-63-2002" => Some(IesVersion::Lm63_2002),
        "IES:LM-63-2019" => Some(IesVersion::Lm63_2019),
        "IESNA:LM-63-2019" => {
            warnings.push(Warning::at(
                Pos::new(1, 1),
                "version-tag",
                format!("`{t}` is not the LM-63-2019 tag (`IES:LM-63-2019`); read as 2019"),
            ));
            Some(IesVersion::Lm63_2019)
        }
        "IESNA:LM-63-1986" | "IESNA86" => Some(IesVersion::Lm63_1986),
        _ => None,
    };
    match found {
        Some(v) => {
            if t.chars().any(char::is_whitespace) {
                warnings.push(Warning::at(
                    Pos::new(1, 1),
                    "version-tag",
                    format!(
                        "the version tag `{t}` has spaces inside; read as {}",
                        v.name()
                    ),
                ));
            }
            (v, true)
        }
        None => {
            if compact.starts_with("IES") && compact.contains("LM-63") {
                warnings.push(Warning::at(
                    Pos::new(1, 1),
                    "version-tag",
                    format!("unknown version tag `{t}`; read as an untagged LM-63-1986 file"),
                ));
            }
            (IesVersion::Lm63_1986, false)
        }
    }
}

/// `[NAME] value` at the start of a line (after leading blanks): name and trimmed value.
pub(super) fn keyword_line(line: &str) -> Option<(&str, &str)> {
    let rest = line.trim_start().strip_prefix('[')?;
    let close = rest.find(']')?;
    let name = &rest[..close];
    if name.is_empty() || name.contains('[') {
        return None;
    }
    Some((name, rest[close + 1..].trim()))
}

/// What the label gives and where the numbers start.
pub(super) struct Header {
    pub(super) version: IesVersion,
    pub(super) version_tag: String,
    pub(super) keywords: Vec<Keyword>,
    pub(super) label_lines: Vec<String>,
    pub(super) tilt: Tilt,
    /// Byte offset, line and line start where the number stream begins.
    pub(super) start: usize,
    pub(super) line: u32,
    pub(super) line_start: usize,
}

pub(super) fn read_header(t: &str, warnings: &mut Vec<Warning>) -> Result<Header, ParseError> {
    let mut it = LineIter::new(t);
    let Some((_, first)) = it.next() else {
        return Err(ParseError::new(Pos::new(1, 1), "the file is empty"));
    };
    let (version, tagged) = detect_version(first, warnings);
    let (label_limit, _) = limits(version);
    let mut long = crate::ies::lex::LongLines::new(label_limit);
    let mut keywords: Vec<Keyword> = Vec::new();
    let mut keyword_lines: Vec<u32> = Vec::new();
    let mut label_lines = Vec::new();
    let mut label_line_nos = Vec::new();
    let version_tag = if tagged {
        first.trim().to_string()
    } else {
        String::new()
    };
    let mut pending = if tagged { None } else { Some((0, first)) };
    if tagged {
        long.check(t, 1, 0, first.len());
    }
    let mut line_no: u32 = if tagged { 1 } else { 0 };
    let tilt_line;
    loop {
        let Some((off, line)) = pending.take().or_else(|| it.next()) else {
            let end = pos_at(t, t.len());
            return Err(ParseError::new(
                end,
                format!(
                    "no line starts with `TILT=`: read {line_no} label lines and found no \
                     TILT= line (is this an IES file?)"
                ),
            ));
        };
        line_no = line_no.saturating_add(1);
        long.check(t, line_no, off, off + line.len());
        if starts_with_tilt(line) {
            tilt_line = (off, line);
            break;
        }
        if let Some((name, value)) = keyword_line(line) {
            if name.eq_ignore_ascii_case("MORE") {
                if let Some(prev) = keywords.last_mut() {
                    prev.value.push('\n');
                    prev.value.push_str(value);
                    continue;
                }
                warnings.push(Warning::at(
                    Pos::new(line_no, 1),
                    "more-without-keyword",
                    "[MORE] with no keyword before it; kept as a keyword named MORE",
                ));
            }
            keywords.push(Keyword {
                name: name.to_string(),
                value: value.to_string(),
            });
            keyword_lines.push(line_no);
        } else {
            label_lines.push(line.trim_end().to_string());
            label_line_nos.push(line_no);
        }
    }
    if let Some((line, n)) = long.first {
        warnings.push(Warning::at(
            Pos::new(line, (label_limit + 1) as u32),
            "long-line",
            format!(
                "{} label line(s) are longer than the {label_limit} characters {} allows; \
                 the first is line {line} with {n}",
                long.count,
                version.name()
            ),
        ));
    }
    if tagged {
        keyword_warnings(version, &keywords, &keyword_lines, warnings);
        if let Some(&first_label) = label_line_nos.first() {
            warnings.push(Warning::at(
                Pos::new(first_label, 1),
                "label-not-keyword",
                format!(
                    "{} label line(s) are not [KEYWORD] lines (the first is line {first_label}); \
                     kept as free label text",
                    label_line_nos.len()
                ),
            ));
        }
    }

    // The TILT= line.
    let (off, line) = tilt_line;
    let lead = line.len() - line.trim_start().len();
    let value_off = off + lead + 5;
    let raw = &t[value_off..off + line.len()];
    let value = raw.trim();
    let word_end = value.find(char::is_whitespace).unwrap_or(value.len());
    let word = &value[..word_end];
    let rest = value[word_end..].trim_start();
    let after_line = it.offset();
    let mut start = (after_line, line_no.saturating_add(1), after_line);
    let tilt_pos = Pos::new(line_no, column_of(t, off, value_off));
    let tilt = if word.eq_ignore_ascii_case("NONE") || word.eq_ignore_ascii_case("INCLUDE") {
        if !rest.is_empty() {
            let lead_blank = raw.len() - raw.trim_start().len();
            let gap = value[word_end..].len() - rest.len();
            let rest_off = value_off + lead_blank + word_end + gap;
            warnings.push(Warning::at(
                Pos::new(line_no, column_of(t, off, rest_off)),
                "tilt-line-data",
                format!("text after TILT={word} on the same line is read as numbers"),
            ));
            start = (rest_off, line_no, off);
        }
        if word.eq_ignore_ascii_case("NONE") {
            Tilt::None
        } else {
            // The data follows in the number stream; filled in by the caller.
            Tilt::Include(TiltData {
                lamp_geometry: 0,
                angles_deg: Vec::new(),
                factors: Vec::new(),
            })
        }
    } else if value.is_empty() {
        warnings.push(Warning::at(
            tilt_pos,
            "tilt-empty",
            "TILT= has no value; read as TILT=NONE",
        ));
        Tilt::None
    } else {
        if version == IesVersion::Lm63_2019 {
            warnings.push(Warning::at(
                tilt_pos,
                "tilt-file-2019",
                format!(
                    "TILT={value}: LM-63-2019 no longer allows a tilt file name; \
                     the tilt data must be loaded from that file separately"
                ),
            ));
        }
        Tilt::File {
            name: value.to_string(),
            data: None,
        }
    };
    Ok(Header {
        version,
        version_tag,
        keywords,
        label_lines,
        tilt,
        start: start.0,
        line: start.1,
        line_start: start.2,
    })
}
