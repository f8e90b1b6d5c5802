//! The numeric records after the header: record A (counts, type, units, opening), record B
//! (ballast, generation type, watts), the two angle lists and the candela table. Each
//! reader names what it expected and where, so a short or bad file fails at its place.

use super::*;

/// Record A as read, with the counts and codes it decides.
pub(super) struct RecordA {
    /// The ten values as written.
    pub(super) values: [f64; 10],
    /// Number of vertical angles.
    pub(super) n_v: usize,
    /// Number of horizontal angles.
    pub(super) n_h: usize,
    pub(super) photometric_type: PhotometricType,
    pub(super) units: Units,
}

/// Record A: the ten values, the counts checked, the type and units codes decoded.
pub(super) fn record_a(
    s: &mut Stream<'_>,
    warnings: &mut Vec<Warning>,
) -> Result<RecordA, ParseError> {
    let t = s.text;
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

    Ok(RecordA {
        values: a,
        n_v,
        n_h,
        photometric_type,
        units,
    })
}

/// Record B: ballast factor, the edition's second field (checked), input watts.
pub(super) fn record_b(
    s: &mut Stream<'_>,
    version: IesVersion,
    warnings: &mut Vec<Warning>,
) -> Result<[f64; 3], ParseError> {
    let t = s.text;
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
    match version {
        IesVersion::Lm63_1995 | IesVersion::Lm63_2002 if b[1] != 1.0 => {
            warnings.push(Warning::at(
                b_tok[1].pos(t),
                "future-use-field",
                format!(
                    "record B value 2 is \"future use\" in {} and should be 1, found {}; \
                     kept as written",
                    version.name(),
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

    Ok(b)
}

/// The vertical and horizontal angle lists, each checked against its type's range.
pub(super) fn angles(s: &mut Stream<'_>, ra: &RecordA) -> Result<(Vec<f64>, Vec<f64>), ParseError> {
    let (n_v, n_h) = (ra.n_v, ra.n_h);
    let (ptype, v_lo, v_hi, h_lo, h_hi) = match ra.photometric_type {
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

    Ok((vertical_angles_deg, horizontal_angles_deg))
}

/// The candela table, one row of `n_v` values per horizontal angle; negative values are
/// kept and counted in one warning at the first.
pub(super) fn candela_table(
    s: &mut Stream<'_>,
    horizontal_angles_deg: &[f64],
    n_v: usize,
    warnings: &mut Vec<Warning>,
) -> Result<Vec<Vec<f64>>, ParseError> {
    let t = s.text;
    let n_h = horizontal_angles_deg.len();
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
    Ok(candela)
}

/// One warning for the data lines longer than the edition allows, at the first.
pub(super) fn long_data_lines(
    s: &Stream<'_>,
    data_limit: usize,
    version: IesVersion,
    warnings: &mut Vec<Warning>,
) {
    if let Some((line, n)) = s.lx.long.first {
        warnings.push(Warning::at(
            Pos::new(line, (data_limit + 1) as u32),
            "long-line",
            format!(
                "{} data line(s) are longer than the {data_limit} characters {} allows; \
                 the first is line {line} with {n}",
                s.lx.long.count,
                version.name()
            ),
        ));
    }
}
