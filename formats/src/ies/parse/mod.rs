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
mod records;
mod stream;

use header::*;
use keywords::*;
use records::*;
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
    let ra = record_a(&mut s, warnings)?;
    let b = record_b(&mut s, h.version, warnings)?;
    let (vertical_angles_deg, horizontal_angles_deg) = angles(&mut s, &ra)?;
    let candela = candela_table(&mut s, &horizontal_angles_deg, ra.n_v, warnings)?;
    finish(&mut s, "the last candela value", warnings);
    long_data_lines(&s, data_limit, h.version, warnings);
    let a = ra.values;
    Ok(IesFile {
        version: h.version,
        version_tag: h.version_tag,
        keywords: h.keywords,
        label_lines: h.label_lines,
        tilt,
        lamp_count: a[0],
        lumens_per_lamp: a[1],
        multiplier: a[2],
        photometric_type: ra.photometric_type,
        units: ra.units,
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
