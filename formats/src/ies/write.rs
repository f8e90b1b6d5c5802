//! IES writer: LM-63-2002 or LM-63-2019 text with CRLF line ends.
//!
//! The writer writes what the record holds, in file order: the target's tag, the keywords
//! (a multi-line value becomes `[KEY] first` plus `[MORE] next` lines), the label lines as
//! free text, the TILT section (with INCLUDE data), records A and B, the angles and one
//! candela row per horizontal angle. It adds nothing (no missing required keyword is made
//! up); [`write_checked`] reports what a strict reader would object to.
//!
//! Numbers are written in the shortest form that reads back to the same `f64` (Rust's
//! `{}`, or `{:e}` for very large or small magnitudes), so `parse(write(f)) == f` holds
//! exactly. Number lines are wrapped at 132 characters, inside the 256 of LM-63-2002 and
//! short enough for readers of the older editions.
//!
//! # Record B field 2 (ballast-lamp factor / future use / file generation type)
//!
//! The writer reads `ballast_lamp_factor` by the record's own `version` and never changes
//! what the intensities mean:
//!
//! * 1986/1991 records hold a real multiplier there. The writer folds it into the candela
//!   multiplier (`multiplier × factor`) and writes the field as 1 (2002, "future use") or
//!   1.00001 (2019, "undefined" generation type). A caller that folded it already (factor
//!   1) gets the multiplier unchanged, bit for bit.
//! * 1995/2002 records: the field is "future use". Written as held for 2002; for 2019 it
//!   becomes 1.00001 ("undefined"), because nothing is known of how the file was made.
//! * 2019 records: the field is the file generation type. Written as held for 2019; for
//!   2002 it becomes 1, since 2002 readers that multiply by the field (three.js, Blender)
//!   would otherwise scale the intensities by 1.1 for an accredited-lab file.
//!
//! To write a particular generation type, set `version` to 2019 and the field to it.

use std::fmt::Write as _;

use super::{IesFile, IesVersion, Keyword, PhotometricType, Tilt, TiltData, Units};
use crate::diag::{Parsed, Warning};

/// Which edition to write.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum WriteVersion {
    /// `IESNA:LM-63-2002`.
    Lm63_2002,
    /// `IES:LM-63-2019`.
    Lm63_2019,
}

impl WriteVersion {
    /// The version tag written on line 1.
    pub fn tag(self) -> &'static str {
        match self {
            WriteVersion::Lm63_2002 => "IESNA:LM-63-2002",
            WriteVersion::Lm63_2019 => "IES:LM-63-2019",
        }
    }
    /// The record version a file written this way reads back as.
    pub fn version(self) -> IesVersion {
        match self {
            WriteVersion::Lm63_2002 => IesVersion::Lm63_2002,
            WriteVersion::Lm63_2019 => IesVersion::Lm63_2019,
        }
    }
}

/// The 2019 file generation type "undefined".
pub const GENERATION_UNDEFINED: f64 = 1.00001;

/// Maximum characters of a number line.
const WIDTH: usize = 132;

/// Write a record as IES text with CRLF line ends. See the module docs for record B.
pub fn write(file: &IesFile, version: WriteVersion) -> String {
    write_checked(file, version).value
}

/// [`write`], with warnings for what a strict reader of the target edition would object to
/// and for what was changed on the way (record B field 2, tilt files under 2019).
///
/// Codes: `missing-keyword`, `label-not-keyword`, `long-line`, `ballast-lamp-factor`,
/// `tilt-file-2019`, `tilt-mismatch`, `candela-shape`, `keyword-name`, `non-finite`.
pub fn write_checked(file: &IesFile, version: WriteVersion) -> Parsed<String> {
    let mut w = Writer {
        out: String::with_capacity(64 + 8 * file.candela.iter().map(Vec::len).sum::<usize>()),
        warnings: Vec::new(),
        line: String::new(),
    };
    w.out.push_str(version.tag());
    w.out.push_str("\r\n");
    w.keywords(&file.keywords, version);
    if !file.label_lines.is_empty() {
        w.warnings.push(Warning::file(
            "label-not-keyword",
            format!(
                "{} label line(s) written as free text; {} readers expect only [KEYWORD] lines",
                file.label_lines.len(),
                version.version().name()
            ),
        ));
        for l in &file.label_lines {
            let l = l.replace(['\r', '\n'], " ");
            w.out.push_str(&l);
            w.out.push_str("\r\n");
        }
    }
    w.tilt(&file.tilt, version);
    let (multiplier, field) = w.record_b_field(file, version);

    let n_v = file.vertical_angles_deg.len();
    let n_h = file.horizontal_angles_deg.len();
    let ptype = match file.photometric_type {
        PhotometricType::C => 1.0,
        PhotometricType::B => 2.0,
        PhotometricType::A => 3.0,
    };
    let units = match file.units {
        Units::Feet => 1.0,
        Units::Metres => 2.0,
    };
    w.numbers(&[
        file.lamp_count,
        file.lumens_per_lamp,
        multiplier,
        n_v as f64,
        n_h as f64,
        ptype,
        units,
        file.width,
        file.length,
        file.height,
    ]);
    w.numbers(&[file.ballast_factor, field, file.input_watts]);
    w.numbers(&file.vertical_angles_deg);
    w.numbers(&file.horizontal_angles_deg);
    for row in &file.candela {
        w.numbers(row);
    }
    if n_v == 0 || n_h == 0 {
        w.warnings.push(Warning::file(
            "candela-shape",
            "the record has no vertical or no horizontal angles; the file will not read back",
        ));
    }
    if file.candela.len() != n_h || file.candela.iter().any(|r| r.len() != n_v) {
        w.warnings.push(Warning::file(
            "candela-shape",
            format!(
                "the candela table is not {n_h} rows of {n_v} values; the file will not read back"
            ),
        ));
    }
    Parsed {
        value: w.out,
        warnings: w.warnings,
    }
}

struct Writer {
    out: String,
    warnings: Vec<Warning>,
    /// The number line being filled.
    line: String,
}

/// Append a number in its shortest round-trip form; -0 is written as 0.
fn push_number(s: &mut String, x: f64) {
    let a = x.abs();
    if x == 0.0 {
        s.push('0');
    } else if (1e-5..1e16).contains(&a) {
        let _ = write!(s, "{x}");
    } else {
        let _ = write!(s, "{x:e}");
    }
}

impl Writer {
    fn keywords(&mut self, keywords: &[Keyword], version: WriteVersion) {
        for k in keywords {
            let mut name = k.name.clone();
            if name.is_empty() || name.contains([']', '[', '\r', '\n']) {
                name = name.replace([']', '[', '\r', '\n'], "_");
                if name.is_empty() {
                    name.push('_');
                }
                self.warnings.push(Warning::file(
                    "keyword-name",
                    format!(
                        "keyword name {:?} cannot be written; written as [{name}]",
                        k.name
                    ),
                ));
            }
            for (i, part) in k.value.split('\n').enumerate() {
                let start = self.out.len();
                if i == 0 {
                    self.out.push('[');
                    self.out.push_str(&name);
                    self.out.push(']');
                } else {
                    self.out.push_str("[MORE]");
                }
                let part = part.trim_end_matches('\r');
                if !part.is_empty() {
                    self.out.push(' ');
                    self.out.push_str(&part.replace('\r', " "));
                }
                let len = self.out[start..].chars().count();
                if version == WriteVersion::Lm63_2002 && len > 254 {
                    self.warnings.push(Warning::file(
                        "long-line",
                        format!(
                            "a [{name}] line is {len} characters, over LM-63-2002's 256 with CR LF"
                        ),
                    ));
                }
                self.out.push_str("\r\n");
            }
        }
        let has = |n: &str| keywords.iter().any(|k| k.name.eq_ignore_ascii_case(n));
        let missing: Vec<&str> = ["TEST", "TESTLAB", "ISSUEDATE", "MANUFAC"]
            .into_iter()
            .filter(|n| !has(n))
            .collect();
        if !missing.is_empty() {
            self.warnings.push(Warning::file(
                "missing-keyword",
                format!(
                    "{} requires [TEST] [TESTLAB] [ISSUEDATE] [MANUFAC]; the record lacks {}",
                    version.version().name(),
                    missing
                        .iter()
                        .map(|n| format!("[{n}]"))
                        .collect::<Vec<_>>()
                        .join(" ")
                ),
            ));
        }
    }

    fn tilt(&mut self, tilt: &Tilt, version: WriteVersion) {
        match tilt {
            Tilt::None => self.out.push_str("TILT=NONE\r\n"),
            Tilt::Include(d) => self.tilt_include(d),
            Tilt::File { name, data } => match (version, data) {
                (WriteVersion::Lm63_2019, Some(d)) => {
                    self.warnings.push(Warning::file(
                        "tilt-file-2019",
                        format!(
                            "LM-63-2019 does not allow TILT=<file>; the data of {name} is \
                             written as TILT=INCLUDE"
                        ),
                    ));
                    self.tilt_include(d);
                }
                _ => {
                    if version == WriteVersion::Lm63_2019 {
                        self.warnings.push(Warning::file(
                            "tilt-file-2019",
                            format!(
                                "LM-63-2019 does not allow TILT=<file> and the data of {name} \
                                 was not loaded; written as TILT={name} anyway"
                            ),
                        ));
                    }
                    self.out.push_str("TILT=");
                    self.out.push_str(&name.replace(['\r', '\n'], " "));
                    self.out.push_str("\r\n");
                }
            },
        }
    }

    fn tilt_include(&mut self, d: &TiltData) {
        self.out.push_str("TILT=INCLUDE\r\n");
        self.numbers(&[f64::from(d.lamp_geometry)]);
        self.numbers(&[d.angles_deg.len() as f64]);
        self.numbers(&d.angles_deg);
        self.numbers(&d.factors);
        if d.factors.len() != d.angles_deg.len() || d.angles_deg.is_empty() {
            self.warnings.push(Warning::file(
                "tilt-mismatch",
                format!(
                    "the tilt data has {} angles and {} factors; the file will not read back",
                    d.angles_deg.len(),
                    d.factors.len()
                ),
            ));
        }
    }

    /// Record B field 2 and the multiplier to write (see the module docs).
    fn record_b_field(&mut self, file: &IesFile, version: WriteVersion) -> (f64, f64) {
        let f = file.ballast_lamp_factor;
        let m = file.multiplier;
        let target_default = match version {
            WriteVersion::Lm63_2002 => 1.0,
            WriteVersion::Lm63_2019 => GENERATION_UNDEFINED,
        };
        match (file.version, version) {
            (IesVersion::Lm63_1986 | IesVersion::Lm63_1991, _) => {
                if f != 1.0 {
                    self.warnings.push(Warning::file(
                        "ballast-lamp-factor",
                        format!(
                            "the ballast-lamp photometric factor {f} was folded into the \
                             multiplier ({m} -> {})",
                            m * f
                        ),
                    ));
                }
                (m * f, target_default)
            }
            (IesVersion::Lm63_2019, WriteVersion::Lm63_2019)
            | (IesVersion::Lm63_1995 | IesVersion::Lm63_2002, WriteVersion::Lm63_2002) => (m, f),
            (IesVersion::Lm63_2019, WriteVersion::Lm63_2002) => {
                if f != 1.0 {
                    self.warnings.push(Warning::file(
                        "ballast-lamp-factor",
                        format!(
                            "the LM-63-2019 file generation type {f} has no place in \
                             LM-63-2002; written as 1"
                        ),
                    ));
                }
                (m, 1.0)
            }
            (IesVersion::Lm63_1995 | IesVersion::Lm63_2002, WriteVersion::Lm63_2019) => {
                if f != 1.0 {
                    self.warnings.push(Warning::file(
                        "ballast-lamp-factor",
                        format!(
                            "record B value 2 was {f} (\"future use\"); written as the \
                             LM-63-2019 generation type 1.00001 (undefined)"
                        ),
                    ));
                }
                (m, GENERATION_UNDEFINED)
            }
        }
    }

    /// Write a record of numbers, starting on a new line, wrapped at [`WIDTH`].
    fn numbers(&mut self, values: &[f64]) {
        self.line.clear();
        let mut bad = false;
        for &v in values {
            let v = if v.is_finite() {
                v
            } else {
                bad = true;
                0.0
            };
            let mark = self.line.len();
            if !self.line.is_empty() {
                self.line.push(' ');
            }
            push_number(&mut self.line, v);
            if self.line.len() > WIDTH && mark > 0 {
                // Move the last number to a new line.
                let tail = self.line[mark + 1..].to_string();
                self.line.truncate(mark);
                self.out.push_str(&self.line);
                self.out.push_str("\r\n");
                self.line.clear();
                self.line.push_str(&tail);
            }
        }
        self.out.push_str(&self.line);
        self.out.push_str("\r\n");
        if bad {
            self.warnings.push(Warning::file(
                "non-finite",
                "a value was NaN or infinite; written as 0",
            ));
        }
    }
}
