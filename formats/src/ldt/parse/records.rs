//! The blocks of the header and the tail that are more than one field: the type and
//! symmetry indicators, the lamp sets, the intensity table and what follows it.

use super::*;

/// Lines 2 and 3: Ityp (warned outside 1-3) and Isym (refused outside 0-4).
pub(super) fn type_and_symmetry(r: &mut Reader<'_>) -> Result<(i32, i32), ParseError> {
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
    Ok((ityp, isym))
}

/// Line 26 (n) and six lines per lamp set; n is checked against the lines left first.
pub(super) fn lamp_sets(r: &mut Reader<'_>) -> Result<Vec<LampSet>, ParseError> {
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

    Ok(lamp_sets)
}

/// The stored planes' intensities, `ng` per plane; negative values are kept, the first
/// warned about.
pub(super) fn intensity_table(
    r: &mut Reader<'_>,
    tail: &mut Tail<'_>,
    stored: usize,
    ng: usize,
) -> Result<Vec<Vec<f64>>, ParseError> {
    let mut intensities = Vec::with_capacity(stored);
    let mut negative: Option<Pos> = None;
    for p in 0..stored {
        let mut row = Vec::with_capacity(ng);
        for g in 0..ng {
            let v = r.tail_number(tail, || {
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

    Ok(intensities)
}

/// After the last intensity: several values per line are warned about; values left over
/// are an error when another Mc/Ng explains them exactly, else a warning.
pub(super) fn after_the_table(
    r: &mut Reader<'_>,
    tail: &mut Tail<'_>,
    counts: Counts,
    mc_pos: Pos,
    ng_pos: Pos,
) -> Result<(), ParseError> {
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

    Ok(())
}
