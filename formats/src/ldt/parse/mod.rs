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
mod records;
mod tail;
#[cfg(test)]
mod tests;

use checks::*;
use counts::*;
use reader::*;
use records::*;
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
    let (ityp, isym) = type_and_symmetry(r)?;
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
    let lamp_sets = lamp_sets(r)?;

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

    let intensities = intensity_table(r, &mut tail, stored, ng)?;
    after_the_table(r, &mut tail, Counts { isym, mc, ng }, mc_pos, ng_pos)?;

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
