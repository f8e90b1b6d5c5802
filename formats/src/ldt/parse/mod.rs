//! EULUMDAT reader.
//!
//! The header (lines 1-26 and six lines per lamp set) is read line by line, because its text
//! fields may hold anything, spaces included, and an empty text line is a value. After the
//! lamp sets everything is numeric (10 direct ratios, Mc C-angles, Ng gamma angles, the
//! intensities), so that tail is read as one stream of whitespace-separated tokens: a file
//! that puts several values on one line, or spreads them, reads the same (with a warning).
//! Every error names the physical line and column and the field of the specification it
//! was reading. Counts are checked against what is left of the file before anything is
//! allocated, so a file that claims 10^9 C-planes fails at once.

use super::number::{Number, NumberError, parse_number, scan_simple};
use super::{LampSet, LdtFile};
use crate::diag::{ParseError, Parsed, Pos, Warning};
use crate::text;

mod checks;
mod counts;
mod reader;
mod tail;
#[cfg(test)]
mod tests;

use checks::*;
use counts::*;
use reader::*;
use tail::*;

/// Room indices of the 10 direct ratios, in file order.
const ROOM_INDICES: [&str; 10] = [
    "0.60", "0.80", "1.00", "1.25", "1.50", "2.00", "2.50", "3.00", "4.00", "5.00",
];

/// Text fields longer than this draw a warning (the original specification's limit).
const TEXT_LIMIT: usize = 80;

/// Read an EULUMDAT file from its bytes.
///
/// Accepts, with a warning each: a UTF-8 BOM, Latin-1 bytes, CRLF/LF/CR or mixed line ends,
/// no final newline, decimal commas, several values on one line in the numeric tail, Ityp
/// outside 1-3, Dc/Dg that disagree with the angle lists, stored planes that do not end on
/// the symmetry plane, no or more than 20 lamp sets, text fields over 80 characters,
/// negative intensities, values after the last intensity.
///
/// Fails, naming line, column and field, on: truncation, non-numbers, NaN and infinities,
/// Isym outside 0-4, Mc or Ng below 1 or more than the file can hold, Mc not divisible by
/// 2 (Isym 2, 3) or 4 (Isym 4), angles that do not increase or leave their range.
///
/// ```
/// let bytes = std::fs::read(concat!(env!("CARGO_MANIFEST_DIR"),
///     "/../fixtures/corpus/ldt/qlumedit__0-1-0_point_isym1_down.ldt")).unwrap();
/// let ldt = candela_formats::ldt::parse(&bytes).unwrap().value;
/// assert_eq!((ldt.isym, ldt.mc, ldt.ng), (1, 1, 19));
/// assert_eq!(ldt.intensities.len(), 1);
/// ```
pub fn parse(bytes: &[u8]) -> Result<Parsed<LdtFile>, ParseError> {
    let (decoded, decode_warnings) = text::decode_borrowed(bytes);
    let src: &str = &decoded;
    if src.trim().is_empty() {
        return Err(ParseError::new(
            Pos::new(1, 1),
            "the file is empty or blank: an EULUMDAT file has at least 42 lines",
        ));
    }
    let mut r = Reader {
        text: src,
        iter: text::LineIter::new(src),
        line_no: 0,
        last_line: "",
        warnings: decode_warnings,
        comma: None,
        commas: 0,
    };
    let (file, last_line) = read_file(&mut r)?;
    let mut warnings = r.warnings;
    if let Some((pos, what)) = r.comma {
        warnings.push(Warning::at(
            pos,
            "comma-decimal",
            format!(
                "numbers use a decimal comma ({} values, the first in {what}); read as decimal point",
                r.commas
            ),
        ));
    }
    if !src.ends_with(['\n', '\r']) {
        warnings.push(Warning::at(
            Pos::new(last_line, 1),
            "no-final-newline",
            "the last line has no line end",
        ));
    }
    Ok(Parsed {
        value: file,
        warnings,
    })
}

/// The record, and the number of the file's last line.
fn read_file(r: &mut Reader<'_>) -> Result<(LdtFile, u32), ParseError> {
    let mut company = r.text("company identification")?;
    // A file saved twice by a BOM-writing tool has a second BOM, which decoding leaves.
    if company.starts_with('\u{feff}') {
        company = company.trim_start_matches('\u{feff}').to_string();
        r.warnings.push(Warning::at(
            Pos::new(1, 1),
            "bom",
            "the text starts with another byte order mark; ignored",
        ));
    }
    let (ityp, ityp_pos) = r.int_line("Ityp, type indicator")?;
    let Ok(ityp) = i32::try_from(ityp) else {
        return Err(ParseError::new(
            ityp_pos,
            format!(
                "line {} (Ityp, type indicator): {ityp} is out of range",
                ityp_pos.line
            ),
        ));
    };
    if !(1..=3).contains(&ityp) {
        r.warnings.push(Warning::at(
            ityp_pos,
            "ityp",
            format!(
                "Ityp is {ityp}; the specification has 1 (point, rotationally symmetric), \
                 2 (linear) and 3 (point, other symmetry)"
            ),
        ));
    }
    let (isym, isym_pos) = r.int_line("Isym, symmetry indicator")?;
    if !(0..=4).contains(&isym) {
        return Err(ParseError::new(
            isym_pos,
            format!(
                "line {} (Isym, symmetry indicator): {isym} is not a symmetry indicator (0-4)",
                isym_pos.line
            ),
        ));
    }
    let isym = isym as i32;
    let (mc, mc_pos) = r.count_line("Mc, number of C-planes")?;
    let (dc_deg, dc_pos) = r.float_line("Dc, distance between C-planes")?;
    let (ng, ng_pos) = r.count_line("Ng, number of intensities per C-plane")?;
    let (dg_deg, dg_pos) = r.float_line("Dg, distance between gamma angles")?;
    let report_number = r.text("measurement report number")?;
    let luminaire_name = r.text("luminaire name")?;
    let luminaire_number = r.text("luminaire number")?;
    let file_name = r.text("file name")?;
    let date_user = r.text("date / user")?;
    let length_mm = r.float_line("length or diameter of luminaire")?.0;
    let width_mm = r.float_line("width of luminaire")?.0;
    let height_mm = r.float_line("height of luminaire")?.0;
    let luminous_length_mm = r.float_line("length or diameter of luminous area")?.0;
    let luminous_width_mm = r.float_line("width of luminous area")?.0;
    let mut luminous_height_mm = [0.0; 4];
    for (h, plane) in luminous_height_mm
        .iter_mut()
        .zip(["C0", "C90", "C180", "C270"])
    {
        *h = r
            .float_line_owned(|| format!("height of luminous area in {plane}"))?
            .0;
    }
    let dff_percent = r.float_line("DFF, downward flux fraction")?.0;
    let lor_percent = r.float_line("LORL, light output ratio")?.0;
    let cfli = r
        .float_line("conversion factor for luminous intensities")?
        .0;
    let tilt_deg = r.float_line("tilt of luminaire during measurement")?.0;
    let (n_sets, n_pos) = r.int_line("n, number of standard lamp sets")?;
    if n_sets < 0 {
        return Err(ParseError::new(
            n_pos,
            format!(
                "line {} (n, number of standard lamp sets): {n_sets} is negative \
                 (absolute photometry is a negative number of lamps inside a set)",
                n_pos.line
            ),
        ));
    }
    // Every line but the last ends with at least one byte.
    let remaining_lines = r.text.len() - r.iter.offset() + 1;
    // A count the rest of the file cannot hold even at one line per set is absurd; a count
    // that is merely too large is caught line by line, with a message saying where.
    if n_sets as u128 > remaining_lines as u128 {
        return Err(ParseError::new(
            n_pos,
            format!(
                "line {} (n, number of standard lamp sets): {n_sets} lamp sets need {} lines \
                 but the rest of the file has room for at most {remaining_lines}",
                n_pos.line,
                n_sets as u128 * 6
            ),
        ));
    }
    let n_sets = n_sets as usize;
    if n_sets == 0 {
        r.warnings.push(Warning::at(
            n_pos,
            "no-lamp-sets",
            "the file declares no lamp set (the specification asks for 1-20)",
        ));
    } else if n_sets > 20 {
        r.warnings.push(Warning::at(
            n_pos,
            "many-lamp-sets",
            format!("{n_sets} lamp sets; the specification allows at most 20"),
        ));
    }
    let mut lamp_sets = Vec::with_capacity(n_sets);
    for i in 1..=n_sets {
        let (count, _) = r.int_line_owned(|| format!("lamp set {i}: number of lamps"))?;
        let count = i32::try_from(count).map_err(|_| {
            let p = r.last_pos();
            ParseError::new(
                p,
                format!(
                    "line {} (lamp set {i}: number of lamps): {count} is out of range",
                    p.line
                ),
            )
        })?;
        let lamp_type = r.text_owned(|| format!("lamp set {i}: type of lamps"))?;
        let flux_lm = r
            .float_line_owned(|| format!("lamp set {i}: total luminous flux"))?
            .0;
        let color = r.text_owned(|| format!("lamp set {i}: colour appearance"))?;
        let cri = r.text_owned(|| format!("lamp set {i}: colour rendering group"))?;
        let watts = r
            .float_line_owned(|| format!("lamp set {i}: wattage including ballast"))?
            .0;
        lamp_sets.push(LampSet {
            count,
            lamp_type,
            flux_lm,
            color,
            cri,
            watts,
        });
    }

    check_mc_symmetry(isym, mc, mc_pos)?;
    let mut tail = Tail::new(r.text, r.iter.offset(), r.line_no + 1);
    check_tail_counts(isym, mc, mc_pos, ng, ng_pos, &tail)?;
    let stored = LdtFile::stored_planes(isym, mc);

    let mut direct_ratios = [0.0; 10];
    for (k, dr) in direct_ratios.iter_mut().enumerate() {
        *dr = r.tail_number(&mut tail, || {
            format!(
                "direct ratio {} of 10 (room index {})",
                k + 1,
                ROOM_INDICES[k]
            )
        })?;
    }
    let c_angles_deg = read_angles(r, &mut tail, mc, "C-angle", 360.0)?;
    let gamma_angles_deg = read_angles(r, &mut tail, ng, "gamma angle", 180.0)?;

    let mut intensities = Vec::with_capacity(stored);
    let mut negative: Option<Pos> = None;
    for p in 0..stored {
        let mut row = Vec::with_capacity(ng);
        for g in 0..ng {
            let v = r.tail_number(&mut tail, || {
                format!(
                    "the intensities of stored plane {} of {stored}, gamma index {} of {ng}",
                    p + 1,
                    g + 1
                )
            })?;
            if v < 0.0 && negative.is_none() {
                negative = Some(tail.last_pos());
            }
            row.push(v);
        }
        intensities.push(row);
    }
    if let Some(pos) = negative {
        r.warnings.push(Warning::at(
            pos,
            "negative-intensity",
            "negative luminous intensity (the first one here)",
        ));
    }

    if let Some(pos) = tail.multi {
        r.warnings.push(Warning::at(
            pos,
            "several-values-per-line",
            "several numeric values on one line (the first such line here); read as a stream",
        ));
    }
    if let Some(first) = tail.next_token() {
        let mut extra = 1usize;
        let mut numeric = first.number.is_some() || parse_number(first.text).is_ok();
        while let Some(t) = tail.next_token() {
            extra += 1;
            numeric &= t.number.is_some() || parse_number(t.text).is_ok();
        }
        let counts = Counts { isym, mc, ng };
        if numeric && let Some(e) = counts.mismatch(extra, mc_pos, ng_pos) {
            return Err(e);
        }
        r.warnings.push(Warning::at(
            tail.pos_of(&first),
            "trailing-data",
            format!(
                "{extra} value(s) after the last intensity, starting with '{}'; ignored \
                 (if they are numbers, check that Mc, Ng and Isym match the data)",
                shorten(first.text)
            ),
        ));
    }

    let file = LdtFile {
        company,
        ityp,
        isym,
        mc,
        dc_deg,
        ng,
        dg_deg,
        report_number,
        luminaire_name,
        luminaire_number,
        file_name,
        date_user,
        length_mm,
        width_mm,
        height_mm,
        luminous_length_mm,
        luminous_width_mm,
        luminous_height_mm,
        dff_percent,
        lor_percent,
        cfli,
        tilt_deg,
        lamp_sets,
        direct_ratios,
        c_angles_deg,
        gamma_angles_deg,
        intensities,
    };
    consistency_warnings(&file, dc_pos, dg_pos, mc_pos, &mut r.warnings);
    long_text_warnings(&file, &mut r.warnings);
    Ok((file, tail.last_line()))
}
