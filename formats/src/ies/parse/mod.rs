//! IES reader: version tag, label (keywords), `TILT=`, then one stream of numbers.
//!
//! The label is read line by line: LM-63 says only that keyword lines start with
//! `[KEYWORD]`, and only a line that starts with `TILT=` ends the label (a keyword value
//! may contain the text `TILT=INCLUDE`). Everything after the `TILT=` line is tokenised as
//! one stream ([`super::lex`]), because records run over lines freely in real files.
//!
//! Counts from the file are never trusted for allocation: each is checked against
//! [`MAX_COUNT`], and vectors reserve at most what the bytes left in the file could hold.

use super::lex::{Lexer, Token};
use super::{IesFile, IesVersion, Keyword, PhotometricType, Tilt, TiltData, Units};
use crate::diag::{ParseError, Parsed, Pos, Warning};
use crate::text::{self, LineIter, column_of, pos_at};

mod header;
mod keywords;
mod stream;

use header::*;
use keywords::*;
use stream::*;

/// The largest count of vertical, horizontal or tilt angles accepted. Real files have at
/// most a few thousand (0.1° steps over 180° are 1801); anything above this is corrupt.
pub const MAX_COUNT: usize = 100_000;

/// Keywords defined by LM-63-1991 to -2019 (and `[DATE]`, common in old files).
const KNOWN_KEYWORDS: &[&str] = &[
    "TEST",
    "TESTLAB",
    "TESTDATE",
    "ISSUEDATE",
    "DATE",
    "MANUFAC",
    "LUMCAT",
    "LUMINAIRE",
    "LAMPCAT",
    "LAMP",
    "BALLASTCAT",
    "BALLAST",
    "MAINTCAT",
    "DISTRIBUTION",
    "FLASHAREA",
    "COLORCONSTANT",
    "LAMPPOSITION",
    "NEARFIELD",
    "LUMINOUSGEOMETRY",
    "FILEGENINFO",
    "SEARCH",
    "OTHER",
    "MORE",
    "BLOCK",
    "ENDBLOCK",
];

/// Whether `name` is a keyword LM-63 defines (any case); user keywords start with `_`.
pub fn is_known_keyword(name: &str) -> bool {
    KNOWN_KEYWORDS.iter().any(|n| n.eq_ignore_ascii_case(name))
}

/// Keywords that LM-63-2002 introduced (a 1991/1995 tag with these is inconsistent).
const KEYWORDS_SINCE_2002: &[&str] = &[
    "TESTLAB",
    "TESTDATE",
    "ISSUEDATE",
    "NEARFIELD",
    "LUMINOUSGEOMETRY",
    "FILEGENINFO",
];

/// Keywords LM-63-2002 and -2019 require.
const REQUIRED_2002: &[&str] = &["TEST", "TESTLAB", "ISSUEDATE", "MANUFAC"];

/// LM-63-2019 file generation types (record B field 2).
pub const FILE_GENERATION_TYPES: &[f64] = &[
    1.00001, 1.00010, 1.00000, 1.00100, 1.01000, 1.01100, 1.10000, 1.10100, 1.11000, 1.11100,
];

/// Read an IES file from its bytes.
///
/// ```
/// let src = b"IESNA:LM-63-2002\n[TEST] 1\nTILT=NONE\n1 -1 1 2 1 1 2 0 0 0\n1 1 10\n0 90\n0\n100 50\n";
/// let f = candela_formats::ies::parse(src).unwrap().value;
/// assert_eq!(f.candela, vec![vec![100.0, 50.0]]);
/// ```
pub fn parse(bytes: &[u8]) -> Result<Parsed<IesFile>, ParseError> {
    check_bytes(bytes)?;
    let decoded = text::decode(bytes);
    check_nul(&decoded.text)?;
    let mut warnings = decoded.warnings;
    let value = read_file(&decoded.text, &mut warnings)?;
    Ok(Parsed { value, warnings })
}

/// Read a separate TILT file (the four TILT records, as after `TILT=INCLUDE`).
///
/// A first line that starts with `TILT=` is skipped, since some tools write one.
pub fn parse_tilt_file(bytes: &[u8]) -> Result<Parsed<TiltData>, ParseError> {
    check_bytes(bytes)?;
    let decoded = text::decode(bytes);
    check_nul(&decoded.text)?;
    let mut warnings = decoded.warnings;
    let t = decoded.text.as_str();
    let mut start = 0;
    let mut line = 1;
    if let Some((_, first)) = LineIter::new(t).next()
        && starts_with_tilt(first)
    {
        let mut it = LineIter::new(t);
        it.next();
        start = it.offset();
        line = 2;
    }
    let mut s = Stream {
        text: t,
        lx: Lexer::new(t, start, line, start, usize::MAX),
    };
    let data = tilt_records(&mut s)?;
    finish(&mut s, "the last tilt factor", &mut warnings);
    Ok(Parsed {
        value: data,
        warnings,
    })
}

/// A NUL byte means binary data (after decoding, so the place is right for either encoding).
fn check_nul(t: &str) -> Result<(), ParseError> {
    if t.as_bytes().contains(&0)
        && let Some(i) = t.bytes().position(|b| b == 0)
    {
        return Err(ParseError::new(
            pos_at(t, i),
            "NUL byte: this is binary data, not an IES text file",
        ));
    }
    Ok(())
}

/// Reject what cannot be text before decoding it.
fn check_bytes(bytes: &[u8]) -> Result<(), ParseError> {
    if bytes.is_empty() {
        return Err(ParseError::new(Pos::new(1, 1), "the file is empty"));
    }
    if bytes.starts_with(&[0xFF, 0xFE]) || bytes.starts_with(&[0xFE, 0xFF]) {
        return Err(ParseError::new(
            Pos::new(1, 1),
            "the file is UTF-16 text (byte order mark FF FE or FE FF); save it as ASCII or UTF-8",
        ));
    }
    Ok(())
}

fn read_file(t: &str, warnings: &mut Vec<Warning>) -> Result<IesFile, ParseError> {
    if t.trim().is_empty() {
        return Err(ParseError::new(
            Pos::new(1, 1),
            "the file holds only blank space",
        ));
    }
    let h = read_header(t, warnings)?;
    let (_, data_limit) = limits(h.version);
    let mut s = Stream {
        text: t,
        lx: Lexer::new(t, h.start, h.line, h.line_start, data_limit),
    };
    let tilt = match h.tilt {
        Tilt::Include(_) => Tilt::Include(tilt_records(&mut s)?),
        other => other,
    };

    const RECORD_A: [&str; 10] = [
        "the number of lamps",
        "the lumens per lamp",
        "the candela multiplier",
        "the number of vertical angles",
        "the number of horizontal angles",
        "the photometric type",
        "the units type",
        "the luminous opening width",
        "the luminous opening length",
        "the luminous opening height",
    ];
    let mut a = [0.0; 10];
    let mut a_tok = Vec::with_capacity(10);
    for (i, name) in RECORD_A.iter().enumerate() {
        let (v, tok) = s.number(
            || format!("{name} (record A value {} of 10)", i + 1),
            || format!("record A: expected 10 values, file ended after {i} (next: {name})"),
        )?;
        a[i] = v;
        a_tok.push(tok);
    }
    let n_v = s.count(a[3], &a_tok[3], "the number of vertical angles", 1)?;
    let n_h = s.count(a[4], &a_tok[4], "the number of horizontal angles", 1)?;
    let photometric_type = match a[5] {
        1.0 => PhotometricType::C,
        2.0 => PhotometricType::B,
        3.0 => PhotometricType::A,
        _ => {
            return Err(ParseError::new(
                a_tok[5].pos(t),
                format!(
                    "the photometric type must be 1 (C), 2 (B) or 3 (A), found {}",
                    show(a_tok[5].text)
                ),
            ));
        }
    };
    let units = match a[6] {
        1.0 => Units::Feet,
        2.0 => Units::Metres,
        _ => {
            return Err(ParseError::new(
                a_tok[6].pos(t),
                format!(
                    "the units type must be 1 (feet) or 2 (metres), found {}",
                    show(a_tok[6].text)
                ),
            ));
        }
    };
    if a[0].fract() != 0.0 || a[0] < 1.0 {
        warnings.push(Warning::at(
            a_tok[0].pos(t),
            "lamp-count",
            format!(
                "the number of lamps is {}, not a whole number of at least 1",
                show(a_tok[0].text)
            ),
        ));
    }

    const RECORD_B: [&str; 3] = [
        "the ballast factor",
        "the ballast-lamp photometric factor / file generation type",
        "the input watts",
    ];
    let mut b = [0.0; 3];
    let mut b_tok = Vec::with_capacity(3);
    for (i, name) in RECORD_B.iter().enumerate() {
        let (v, tok) = s.number(
            || format!("{name} (record B value {} of 3)", i + 1),
            || format!("record B: expected 3 values, file ended after {i} (next: {name})"),
        )?;
        b[i] = v;
        b_tok.push(tok);
    }
    match h.version {
        IesVersion::Lm63_1995 | IesVersion::Lm63_2002 if b[1] != 1.0 => {
            warnings.push(Warning::at(
                b_tok[1].pos(t),
                "future-use-field",
                format!(
                    "record B value 2 is \"future use\" in {} and should be 1, found {}; \
                     kept as written",
                    h.version.name(),
                    show(b_tok[1].text)
                ),
            ));
        }
        IesVersion::Lm63_2019
            if !FILE_GENERATION_TYPES
                .iter()
                .any(|g| (g - b[1]).abs() < 1e-9) =>
        {
            warnings.push(Warning::at(
                b_tok[1].pos(t),
                "file-generation-type",
                format!(
                    "record B value 2 ({}) is not an LM-63-2019 file generation type \
                     (1.00000 ... 1.11100)",
                    show(b_tok[1].text)
                ),
            ));
        }
        _ => {}
    }

    let (ptype, v_lo, v_hi, h_lo, h_hi) = match photometric_type {
        PhotometricType::C => ("type C", 0.0, 180.0, 0.0, 360.0),
        PhotometricType::B => ("type B", -90.0, 90.0, -180.0, 180.0),
        PhotometricType::A => ("type A", -90.0, 90.0, -180.0, 180.0),
    };
    let vertical_angles_deg = s.list(
        n_v,
        "vertical angle",
        angle_check("vertical angle", n_v, v_lo, v_hi, ptype),
    )?;
    let horizontal_angles_deg = s.list(
        n_h,
        "horizontal angle",
        angle_check("horizontal angle", n_h, h_lo, h_hi, ptype),
    )?;

    let mut candela = Vec::with_capacity(s.room(n_h));
    let mut negative = 0usize;
    let mut first_negative: Option<(Pos, f64)> = None;
    for (row, &h_deg) in horizontal_angles_deg.iter().enumerate() {
        let mut values = Vec::with_capacity(s.room(n_v));
        for i in 0..n_v {
            let (v, tok) = s.number(
                || {
                    format!(
                        "candela value {} of {n_v} for horizontal angle {h_deg} (row {} of {n_h})",
                        i + 1,
                        row + 1
                    )
                },
                || {
                    format!(
                        "expected {n_v} candela values for horizontal angle {h_deg} \
                         (row {} of {n_h}), file ended after {i}",
                        row + 1
                    )
                },
            )?;
            if v < 0.0 {
                negative += 1;
                if first_negative.is_none() {
                    first_negative = Some((tok.pos(t), v));
                }
            }
            values.push(v);
        }
        candela.push(values);
    }
    if let Some((pos, v)) = first_negative {
        warnings.push(Warning::at(
            pos,
            "negative-candela",
            format!("{negative} candela value(s) are negative; the first is {v}"),
        ));
    }
    finish(&mut s, "the last candela value", warnings);
    if let Some((line, n)) = s.lx.long.first {
        warnings.push(Warning::at(
            Pos::new(line, (data_limit + 1) as u32),
            "long-line",
            format!(
                "{} data line(s) are longer than the {data_limit} characters {} allows; \
                 the first is line {line} with {n}",
                s.lx.long.count,
                h.version.name()
            ),
        ));
    }

    Ok(IesFile {
        version: h.version,
        version_tag: h.version_tag,
        keywords: h.keywords,
        label_lines: h.label_lines,
        tilt,
        lamp_count: a[0],
        lumens_per_lamp: a[1],
        multiplier: a[2],
        photometric_type,
        units,
        width: a[7],
        length: a[8],
        height: a[9],
        ballast_factor: b[0],
        ballast_lamp_factor: b[1],
        input_watts: b[2],
        vertical_angles_deg,
        horizontal_angles_deg,
        candela,
    })
}
