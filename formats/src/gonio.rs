//! Raw goniophotometer logs (CSV): what a type C goniophotometer's lux meter read.
//!
//! No standard format exists for these logs (no open tool we know of
//! imports them), so candela defines one, documented with an example in formats/README.md:
//!
//! ```text
//! # name: Test downlight
//! # distance_m: 10
//! # lamp_flux_lm: 1000
//! c_deg,gamma_deg,lux
//! 0,0,10
//! 0,10,9.85
//! ```
//!
//! Leading `# key: value` lines carry metadata; the known keys are typed fields, the others
//! are kept in file order. Then a header row names the columns (`c_deg`, `gamma_deg` and
//! `lux` required; `distance_m`, `incidence_deg` and `timestamp` optional, in any order),
//! then one row per reading. Repeated readings at one angle and irregular or incomplete
//! grids are kept as they are: averaging and gridding are the `candela` side's job, and so
//! are the physics warnings (outliers, the photometric distance rule). This module knows
//! only syntax and value domains: numbers must be finite, angles in range, distances and
//! the meter factor positive.

use crate::diag::{ParseError, Parsed, Pos, Warning};
use crate::ldt::number::{NumberError, parse_number};
use crate::text;
use serde::{Deserialize, Serialize};

/// One reading of the lux meter.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Reading {
    /// C-plane angle of the goniophotometer, degrees (0-360).
    pub c_deg: f64,
    /// Gamma angle, degrees (0 = nadir, 180 = zenith).
    pub gamma_deg: f64,
    /// Illuminance read by the meter, lux.
    pub lux: f64,
    /// Distance from the photometric centre to the meter for this reading, metres; `None`
    /// means the header's `distance_m`.
    pub distance_m: Option<f64>,
    /// Angle between the beam and the meter's normal, degrees; `None` means 0 (normal).
    pub incidence_deg: Option<f64>,
    /// Time of the reading, as written (not interpreted).
    pub timestamp: Option<String>,
    /// 1-based line of the reading in the file, for messages about it.
    pub line: u32,
}

/// A goniophotometer log: metadata and readings in file order.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct GonioLog {
    /// `# name:` the luminaire's name.
    pub name: Option<String>,
    /// `# manufacturer:`.
    pub manufacturer: Option<String>,
    /// `# distance_m:` measuring distance in metres, for rows without their own.
    pub distance_m: Option<f64>,
    /// `# lamp_flux_lm:` rated flux of the lamps, lm (for LOR and relative photometry).
    pub lamp_flux_lm: Option<f64>,
    /// `# luminous_width_m:` width of the luminous opening, metres.
    pub luminous_width_m: Option<f64>,
    /// `# luminous_length_m:` length of the luminous opening, metres.
    pub luminous_length_m: Option<f64>,
    /// `# luminous_height_m:` height of the luminous opening, metres.
    pub luminous_height_m: Option<f64>,
    /// `# meter_factor:` calibration multiplier of the meter; `None` means 1.
    pub meter_factor: Option<f64>,
    /// Every other `# key: value` line, in file order.
    pub other_metadata: Vec<(String, String)>,
    /// The readings, in file order.
    pub readings: Vec<Reading>,
}

/// The columns a log may have, in the order the writer puts them.
const COLUMNS: [&str; 6] = [
    "c_deg",
    "gamma_deg",
    "lux",
    "distance_m",
    "incidence_deg",
    "timestamp",
];

/// Known metadata keys, in the order the writer puts them.
const KEYS: [&str; 8] = [
    "name",
    "manufacturer",
    "distance_m",
    "lamp_flux_lm",
    "luminous_width_m",
    "luminous_length_m",
    "luminous_height_m",
    "meter_factor",
];

/// Read a goniophotometer log from its bytes.
///
/// Errors name the line and column: a missing or unknown column, a row with the wrong
/// number of fields, a value that is not a finite number, an angle out of range, a
/// non-positive distance or meter factor, a reading with no distance at all. Warnings:
/// those of the text decoding (BOM, Latin-1), negative lux, and comment lines after the
/// metadata that do not hold a `key: value`.
pub fn parse(bytes: &[u8]) -> Result<Parsed<GonioLog>, ParseError> {
    let decoded = text::decode(bytes);
    let src = decoded.text.as_str();
    let mut warnings = decoded.warnings;
    let lines = text::lines(src);
    let mut log = GonioLog::default();

    let body = metadata(&lines, &mut log, &mut warnings)?;
    if body == lines.len() {
        let last = lines.len().max(1) as u32;
        return Err(ParseError::new(
            Pos::new(last, 1),
            "no header row: expected a line like 'c_deg,gamma_deg,lux' after the metadata",
        ));
    }
    let base = lines[body].0;
    let line_base = body as u32;
    // The line of a CSV record from its byte offset. (csv's own line count lags by one
    // after a CRLF, so it is not used.) The offset may point at the end of the previous
    // line; skip line-end bytes first.
    let line_at = |pos: Option<&csv::Position>| -> (u32, &str) {
        let mut at = base + pos.map_or(0, |p| p.byte() as usize);
        let b = src.as_bytes();
        while at < b.len() && (b[at] == b'\r' || b[at] == b'\n') {
            at += 1;
        }
        let idx = lines
            .partition_point(|&(off, _)| off <= at)
            .saturating_sub(1);
        (idx as u32 + 1, lines.get(idx).map_or("", |&(_, l)| l))
    };

    let mut rdr = csv::ReaderBuilder::new()
        .has_headers(false)
        .flexible(true)
        .trim(csv::Trim::All)
        .from_reader(&src.as_bytes()[base..]);
    let mut records = rdr.records();

    // Header row.
    let header = match records.next() {
        Some(Ok(r)) => r,
        Some(Err(e)) => return Err(csv_error(&e, line_base)),
        None => unreachable_header(line_base)?,
    };
    let (header_line, header_raw) = line_at(header.position());
    let slots = column_slots(&header, header_line, header_raw)?;
    let cols = Columns {
        slots,
        width: header.len(),
        header_line,
        default_distance: log.distance_m.is_some(),
    };
    let mut negative_lux: Option<(Pos, usize)> = None;
    for rec in records {
        let rec = rec.map_err(|e| csv_error(&e, line_base))?;
        let (line_no, raw) = line_at(rec.position());
        if let Some(r) = reading(&rec, line_no, raw, &cols, &mut negative_lux)? {
            log.readings.push(r);
        }
    }
    if log.readings.is_empty() {
        return Err(ParseError::new(
            Pos::new(header_line + 1, 1),
            "the log has a header row but no readings",
        ));
    }
    if let Some((pos, n)) = negative_lux {
        warnings.push(Warning::at(
            pos,
            "negative-lux",
            format!(
                "{n} negative illuminance reading(s), the first here (meter zero offset?): kept \
                 in the log as read; as intensities they are used as 0"
            ),
        ));
    }
    Ok(Parsed {
        value: log,
        warnings,
    })
}

/// The leading blank and `#` lines: known keys into `log`, others kept as they are.
/// Returns the index of the first line after them (the header row's), `lines.len()` if none.
fn metadata(
    lines: &[(usize, &str)],
    log: &mut GonioLog,
    warnings: &mut Vec<Warning>,
) -> Result<usize, ParseError> {
    let mut seen: Vec<(&str, u32)> = Vec::new();
    let mut body = lines.len();
    for (i, &(_, line)) in lines.iter().enumerate() {
        let t = line.trim();
        if t.is_empty() {
            continue;
        }
        let Some(rest) = t.strip_prefix('#') else {
            body = i;
            break;
        };
        let line_no = i as u32 + 1;
        let Some((key, value)) = rest.split_once(':') else {
            warnings.push(Warning::at(
                Pos::new(line_no, 1),
                "comment",
                "a '#' line without 'key: value'; ignored as a comment",
            ));
            continue;
        };
        let key = key.trim();
        let value = value.trim();
        let value_col = column_of(line, value);
        // A known key twice is ambiguous; other keys (notes, say) may repeat.
        if let Some(&(_, first)) = seen.iter().find(|(k, _)| *k == key) {
            return Err(ParseError::new(
                Pos::new(line_no, column_of(line, key)),
                format!("metadata key '{key}' is given twice (first on line {first})"),
            ));
        }
        if KEYS.contains(&key) {
            seen.push((key, line_no));
        }
        let pos = Pos::new(line_no, value_col);
        match key {
            "name" => log.name = Some(value.to_string()),
            "manufacturer" => log.manufacturer = Some(value.to_string()),
            "distance_m" => log.distance_m = Some(positive(value, pos, key)?),
            "meter_factor" => log.meter_factor = Some(positive(value, pos, key)?),
            "lamp_flux_lm" => log.lamp_flux_lm = Some(finite(value, pos, key)?),
            "luminous_width_m" => log.luminous_width_m = Some(finite(value, pos, key)?),
            "luminous_length_m" => log.luminous_length_m = Some(finite(value, pos, key)?),
            "luminous_height_m" => log.luminous_height_m = Some(finite(value, pos, key)?),
            _ => log
                .other_metadata
                .push((key.to_string(), value.to_string())),
        }
    }
    Ok(body)
}

/// Which field holds each of [`COLUMNS`]; unknown, doubled and missing required columns
/// are refused at the header row.
fn column_slots(
    header: &csv::StringRecord,
    header_line: u32,
    header_raw: &str,
) -> Result<[Option<usize>; 6], ParseError> {
    let mut slots: [Option<usize>; 6] = [None; 6];
    for (i, name) in header.iter().enumerate() {
        let pos = Pos::new(header_line, field_column(header_raw, i));
        let Some(k) = COLUMNS.iter().position(|c| c.eq_ignore_ascii_case(name)) else {
            let hint = if name.contains([';', '\t']) {
                "; the separator is a comma"
            } else {
                ""
            };
            return Err(ParseError::new(
                pos,
                format!(
                    "unknown column '{name}' (the columns are {}{hint})",
                    COLUMNS.join(", ")
                ),
            ));
        };
        if slots[k].is_some() {
            return Err(ParseError::new(
                pos,
                format!("column '{name}' appears twice"),
            ));
        }
        slots[k] = Some(i);
    }
    let missing: Vec<&str> = (0..3)
        .filter(|&k| slots[k].is_none())
        .map(|k| COLUMNS[k])
        .collect();
    if !missing.is_empty() {
        return Err(ParseError::new(
            Pos::new(header_line, 1),
            format!(
                "the header row lacks the required column(s) {}; it needs c_deg, gamma_deg and lux",
                missing.join(", ")
            ),
        ));
    }
    Ok(slots)
}

/// What every reading is read against: the header row's columns.
struct Columns {
    slots: [Option<usize>; 6],
    width: usize,
    header_line: u32,
    /// A `# distance_m:` line was given, so a reading may leave its distance out.
    default_distance: bool,
}

/// One CSV record after the header: `None` for a blank or comment line, else its reading,
/// each field checked at its column; negative lux are counted (kept, warned about once).
fn reading(
    rec: &csv::StringRecord,
    line_no: u32,
    raw: &str,
    cols: &Columns,
    negative_lux: &mut Option<(Pos, usize)>,
) -> Result<Option<Reading>, ParseError> {
    let Columns {
        slots,
        width,
        header_line,
        default_distance,
    } = *cols;
    if let Some(i) = rec.iter().position(|f| f.contains(['\r', '\n'])) {
        return Err(ParseError::new(
            Pos::new(line_no, field_column(raw, i)),
            "a quoted field runs over a line end; a reading is one line",
        ));
    }
    if rec.len() == 1 && rec[0].is_empty() {
        return Ok(None); // a blank line
    }
    if rec[0].starts_with('#') {
        // A comment; but a known key here would be silently ignored, so refuse it.
        let body = raw.trim_start().trim_start_matches('#');
        if let Some((key, _)) = body.split_once(':')
            && KEYS.contains(&key.trim())
        {
            return Err(ParseError::new(
                Pos::new(line_no, column_of(raw, key.trim())),
                format!(
                    "metadata '{}' after the header row (line {header_line}); \
                     metadata lines come before it",
                    key.trim()
                ),
            ));
        }
        return Ok(None);
    }
    if rec.len() != width {
        let col = if rec.len() > width {
            field_column(raw, width)
        } else {
            raw.chars().count() as u32 + 1
        };
        return Err(ParseError::new(
            Pos::new(line_no, col),
            format!(
                "{} fields, but the header row (line {header_line}) has {width}",
                rec.len()
            ),
        ));
    }
    let cell = |k: usize| slots[k].map(|i| (&rec[i], Pos::new(line_no, field_column(raw, i))));
    let required = |k: usize| -> Result<(f64, Pos), ParseError> {
        let (s, pos) = cell(k).expect("required column present");
        if s.is_empty() {
            return Err(ParseError::new(pos, format!("{} is empty", COLUMNS[k])));
        }
        Ok((finite(s, pos, COLUMNS[k])?, pos))
    };
    let optional = |k: usize| -> Result<Option<(f64, Pos)>, ParseError> {
        match cell(k) {
            Some((s, pos)) if !s.is_empty() => Ok(Some((finite(s, pos, COLUMNS[k])?, pos))),
            _ => Ok(None),
        }
    };
    let (c_deg, c_pos) = required(0)?;
    in_range(c_deg, 0.0, 360.0, c_pos, "c_deg")?;
    let (gamma_deg, g_pos) = required(1)?;
    in_range(gamma_deg, 0.0, 180.0, g_pos, "gamma_deg")?;
    let (lux, lux_pos) = required(2)?;
    if lux < 0.0 {
        let n = negative_lux.map_or(0, |(_, n)| n);
        *negative_lux = Some((negative_lux.map_or(lux_pos, |(p, _)| p), n + 1));
    }
    let distance_m = match optional(3)? {
        Some((d, pos)) if d <= 0.0 => {
            return Err(ParseError::new(
                pos,
                format!("distance_m must be positive, found {d}"),
            ));
        }
        Some((d, _)) => Some(d),
        None => None,
    };
    if distance_m.is_none() && !default_distance {
        let pos = cell(3).map_or(Pos::new(line_no, 1), |(_, p)| p);
        return Err(ParseError::new(
            pos,
            "no distance for this reading: give a '# distance_m:' line or a distance_m value",
        ));
    }
    let incidence_deg = match optional(4)? {
        Some((a, pos)) if a.abs() >= 90.0 => {
            return Err(ParseError::new(
                pos,
                format!("incidence_deg must be between -90 and 90 (exclusive), found {a}"),
            ));
        }
        Some((a, _)) => Some(a),
        None => None,
    };
    let timestamp = cell(5)
        .map(|(s, _)| s)
        .filter(|s| !s.is_empty())
        .map(str::to_string);
    Ok(Some(Reading {
        c_deg,
        gamma_deg,
        lux,
        distance_m,
        incidence_deg,
        timestamp,
        line: line_no,
    }))
}

fn unreachable_header(line_base: u32) -> Result<csv::StringRecord, ParseError> {
    Err(ParseError::new(
        Pos::new(line_base + 1, 1),
        "no header row: expected a line like 'c_deg,gamma_deg,lux'",
    ))
}

fn csv_error(e: &csv::Error, line_base: u32) -> ParseError {
    let line = e
        .position()
        .map_or(line_base + 1, |p| line_base + p.line() as u32);
    ParseError::new(Pos::new(line, 1), format!("CSV: {e}"))
}

fn finite(s: &str, pos: Pos, what: &str) -> Result<f64, ParseError> {
    parse_number(s)
        .and_then(|n| {
            if n.comma {
                Err(NumberError::NotANumber)
            } else {
                Ok(n.value)
            }
        })
        .map_err(|e| ParseError::new(pos, format!("{what}: {}, found '{s}'", e.describe())))
}

fn positive(s: &str, pos: Pos, what: &str) -> Result<f64, ParseError> {
    let v = finite(s, pos, what)?;
    if v <= 0.0 {
        return Err(ParseError::new(
            pos,
            format!("{what} must be positive, found {v}"),
        ));
    }
    Ok(v)
}

fn in_range(v: f64, lo: f64, hi: f64, pos: Pos, what: &str) -> Result<(), ParseError> {
    if (lo..=hi).contains(&v) {
        Ok(())
    } else {
        Err(ParseError::new(
            pos,
            format!("{what} {v} is outside {lo}-{hi} degrees"),
        ))
    }
}

/// 1-based column where `part` (a sub-slice of `line`) starts.
fn column_of(line: &str, part: &str) -> u32 {
    let start = (part.as_ptr() as usize).saturating_sub(line.as_ptr() as usize);
    let start = start.min(line.len());
    line.get(..start).map_or(start, |s| s.chars().count()) as u32 + 1
}

/// 1-based column of the first non-blank character of field `index` in a raw CSV line,
/// counting commas outside double quotes.
fn field_column(raw: &str, index: usize) -> u32 {
    let mut field = 0;
    let mut quoted = false;
    let mut at_start = index == 0;
    for (col, ch) in raw.chars().enumerate() {
        if at_start && field == index && ch != ' ' && ch != '\t' {
            return col as u32 + 1;
        }
        match ch {
            '"' => quoted = !quoted,
            ',' if !quoted => {
                field += 1;
                at_start = field == index;
            }
            _ => {}
        }
    }
    raw.chars().count() as u32 + 1
}

/// Write a log as CSV text with LF line ends: the known metadata keys that are set (in a
/// fixed order), the other metadata, a header row with the columns some reading uses, and
/// the readings. Numbers are written with the shortest text that reads back to the same
/// f64. `parse(write(log))` gives `log` back except for `Reading::line`, which then counts
/// lines of the written text.
pub fn write(log: &GonioLog) -> String {
    use crate::ldt::write_num as num;
    let mut out = String::new();
    let clean = |s: &str| s.replace(['\r', '\n'], " ");
    let numbers = [
        log.distance_m,
        log.lamp_flux_lm,
        log.luminous_width_m,
        log.luminous_length_m,
        log.luminous_height_m,
        log.meter_factor,
    ];
    let texts = [&log.name, &log.manufacturer];
    for (key, value) in KEYS[..2].iter().zip(texts) {
        if let Some(v) = value {
            out.push_str(&format!("# {key}: {}\n", clean(v)));
        }
    }
    for (key, value) in KEYS[2..].iter().zip(numbers) {
        if let Some(v) = value {
            out.push_str(&format!("# {key}: {}\n", num(v)));
        }
    }
    for (k, v) in &log.other_metadata {
        out.push_str(&format!("# {}: {}\n", clean(k).replace(':', "_"), clean(v)));
    }
    let r = &log.readings;
    let used = [
        true,
        true,
        true,
        r.iter().any(|x| x.distance_m.is_some()),
        r.iter().any(|x| x.incidence_deg.is_some()),
        r.iter().any(|x| x.timestamp.is_some()),
    ];
    let mut w = csv::WriterBuilder::new()
        .terminator(csv::Terminator::Any(b'\n'))
        .from_writer(Vec::new());
    let header: Vec<&str> = (0..6).filter(|&k| used[k]).map(|k| COLUMNS[k]).collect();
    let _ = w.write_record(&header);
    for x in r {
        let opt = |v: Option<f64>| v.map(|v| num(v).to_string()).unwrap_or_default();
        let cells = [
            num(x.c_deg).to_string(),
            num(x.gamma_deg).to_string(),
            num(x.lux).to_string(),
            opt(x.distance_m),
            opt(x.incidence_deg),
            x.timestamp.as_deref().map(clean).unwrap_or_default(),
        ];
        let row: Vec<&str> = (0..6)
            .filter(|&k| used[k])
            .map(|k| cells[k].as_str())
            .collect();
        let _ = w.write_record(&row);
    }
    let body = w.into_inner().unwrap_or_default();
    out.push_str(&String::from_utf8_lossy(&body));
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    const SAMPLE: &str = "# name: Test downlight\n# manufacturer: ACME\n# distance_m: 10\n\
        # lamp_flux_lm: 1000\n# operator: J. Smith\n# meter_factor: 1.02\n\
        c_deg,gamma_deg,lux,incidence_deg,timestamp\n\
        0,0,10,0,2026-12-14T10:00:00\n0,10,9.85,,\n90, 0 ,10.1,5,\n";

    #[test]
    fn reads_metadata_and_rows() {
        let p = parse(SAMPLE.as_bytes()).unwrap();
        assert!(p.warnings.is_empty(), "{:?}", p.warnings);
        let log = p.value;
        assert_eq!(log.name.as_deref(), Some("Test downlight"));
        assert_eq!(log.distance_m, Some(10.0));
        assert_eq!(log.meter_factor, Some(1.02));
        assert_eq!(
            log.other_metadata,
            vec![("operator".into(), "J. Smith".into())]
        );
        assert_eq!(log.readings.len(), 3);
        let r = &log.readings[1];
        assert_eq!((r.c_deg, r.gamma_deg, r.lux), (0.0, 10.0, 9.85));
        assert_eq!(
            (r.incidence_deg, r.timestamp.as_deref(), r.line),
            (None, None, 9)
        );
        assert_eq!(
            log.readings[0].timestamp.as_deref(),
            Some("2026-12-14T10:00:00")
        );
        assert_eq!(log.readings[2].incidence_deg, Some(5.0));
        assert_eq!(log.readings[2].line, 10);
    }

    #[test]
    fn errors_point_at_the_cell() {
        let bad = SAMPLE.replace("0,10,9.85", "0,10,abc");
        let e = parse(bad.as_bytes()).unwrap_err();
        assert_eq!(e.pos, Pos::new(9, 6));
        assert_eq!(e.message, "lux: expected a number, found 'abc'");
        let bad = SAMPLE.replace("90, 0 ,10.1", "90, NaN ,10.1");
        let e = parse(bad.as_bytes()).unwrap_err();
        assert_eq!(e.pos, Pos::new(10, 5));
        assert!(e.message.contains("finite"), "{e}");
        let bad = SAMPLE.replace("incidence_deg", "incidnce_deg");
        let e = parse(bad.as_bytes()).unwrap_err();
        assert_eq!(e.pos, Pos::new(7, 21));
        assert!(
            e.message.starts_with("unknown column 'incidnce_deg'"),
            "{e}"
        );
        let bad = SAMPLE.replace(
            "c_deg,gamma_deg,lux,incidence_deg,timestamp",
            "c_deg;gamma_deg;lux",
        );
        let e = parse(bad.as_bytes()).unwrap_err();
        assert!(e.message.ends_with("; the separator is a comma)"), "{e}");
        let bad = SAMPLE.replace("c_deg,gamma_deg,lux,", "c_deg,gamma_deg,");
        let e = parse(bad.as_bytes()).unwrap_err();
        assert!(
            e.message.contains("lacks the required column(s) lux"),
            "{e}"
        );
        let bad = SAMPLE.replace("# distance_m: 10\n", "");
        let e = parse(bad.as_bytes()).unwrap_err();
        assert_eq!(e.pos.line, 7);
        assert!(e.message.contains("no distance"), "{e}");
        let bad = SAMPLE.replace("0,0,10,0,", "0,0,10,0,x,y");
        let e = parse(bad.as_bytes()).unwrap_err();
        assert_eq!(e.pos, Pos::new(8, 12));
        assert_eq!(e.message, "6 fields, but the header row (line 7) has 5");
        let bad = SAMPLE.replace(
            "0,0,10,0,2026-12-14T10:00:00",
            "0,0,10,0,\"2026-12-14\n10:00\"",
        );
        let e = parse(bad.as_bytes()).unwrap_err();
        assert_eq!(e.pos, Pos::new(8, 10));
        assert!(e.message.contains("runs over a line end"), "{e}");
        let late = SAMPLE.replace(
            "0,10,9.85,,\n",
            "0,10,9.85,,\n# note, mid-run\n# meter_factor: 2\n",
        );
        let e = parse(late.as_bytes()).unwrap_err();
        assert_eq!(e.pos, Pos::new(11, 3));
        assert!(e.message.contains("after the header row (line 7)"), "{e}");
        let ok = SAMPLE.replace("0,10,9.85,,\n", "0,10,9.85,,\n# note, mid-run\n");
        assert_eq!(parse(ok.as_bytes()).unwrap().value.readings[2].line, 11);
        let bad = SAMPLE.replace("0,10,9.85", "0,190,9.85");
        assert!(
            parse(bad.as_bytes())
                .unwrap_err()
                .message
                .contains("outside 0-180")
        );
        let bad = SAMPLE.replace("# distance_m: 10", "# distance_m: -3");
        assert_eq!(parse(bad.as_bytes()).unwrap_err().pos, Pos::new(3, 15));
    }

    #[test]
    fn negative_lux_is_a_warning() {
        let s = SAMPLE.replace("0,10,9.85", "0,10,-0.02");
        let p = parse(s.as_bytes()).unwrap();
        assert_eq!(p.warnings.len(), 1);
        assert_eq!(p.warnings[0].code, "negative-lux");
        assert_eq!(p.warnings[0].pos, Some(Pos::new(9, 6)));
    }

    #[test]
    fn write_reads_back() {
        let log = parse(SAMPLE.as_bytes()).unwrap().value;
        let text = write(&log);
        let back = parse(text.as_bytes()).unwrap().value;
        assert_eq!(back, log);
        assert_eq!(write(&back), text);
    }
}
