//! The warnings about a record that reads but does not agree with itself: Dc and Dg against
//! the angle lists, Mc against the symmetry, text fields over the specification's limit.

use super::*;

pub(super) fn consistency_warnings(
    f: &LdtFile,
    dc_pos: Pos,
    dg_pos: Pos,
    mc_pos: Pos,
    warnings: &mut Vec<Warning>,
) {
    let step_check =
        |list: &[f64], step: f64, name: &str, pos: Pos, warnings: &mut Vec<Warning>| {
            if step == 0.0 || list.len() < 2 {
                return;
            }
            let tol = 1e-3_f64.max(step.abs() * 1e-4);
            if let Some(w) = list.windows(2).find(|w| ((w[1] - w[0]) - step).abs() > tol) {
                warnings.push(Warning::at(
                    pos,
                    "step-mismatch",
                    format!(
                        "{name} is {step} but the angle list steps from {} to {}; the list is used",
                        w[0], w[1]
                    ),
                ));
            }
        };
    step_check(&f.c_angles_deg, f.dc_deg, "Dc", dc_pos, warnings);
    step_check(&f.gamma_angles_deg, f.dg_deg, "Dg", dg_pos, warnings);
    // The stored planes must end on the symmetry plane: C180 for Isym 2, C90 for Isym 3
    // (which starts at C270) and Isym 4.
    let (start, end) = match f.isym {
        2 => (0.0, 180.0),
        3 => (270.0, 90.0),
        4 => (0.0, 90.0),
        _ => return,
    };
    let stored = f.stored_c_angles_deg();
    let ok = stored
        .as_ref()
        .is_some_and(|s| s.first() == Some(&start) && s.last() == Some(&end));
    if !ok {
        let got = match &stored {
            Some(s) => format!(
                "C{} to C{}",
                s.first().copied().unwrap_or(f64::NAN),
                s.last().copied().unwrap_or(f64::NAN)
            ),
            None => "no C270 in the list".to_string(),
        };
        warnings.push(Warning::at(
            mc_pos,
            "symmetry-planes",
            format!(
                "Isym {} stores the planes C{start} to C{end}, but the C-angle list gives {got}",
                f.isym
            ),
        ));
    }
}

/// Isym 2 and 3 mirror the plane list about a plane, so Mc is even; Isym 4 mirrors it
/// twice, so Mc is a multiple of 4. Otherwise the stored planes cannot end on the symmetry
/// plane and the file is inconsistent.
pub(super) fn check_mc_symmetry(isym: i32, mc: usize, mc_pos: Pos) -> Result<(), ParseError> {
    let divisor = match isym {
        2 | 3 => 2,
        4 => 4,
        _ => return Ok(()),
    };
    if mc.is_multiple_of(divisor) {
        return Ok(());
    }
    Err(ParseError::new(
        mc_pos,
        format!(
            "line {} (Mc, number of C-planes): {mc} is not divisible by {divisor} as Isym {isym} \
             requires (the planes of a mirror symmetric list pair up)",
            mc_pos.line
        ),
    ))
}

pub(super) fn long_text_warnings(f: &LdtFile, warnings: &mut Vec<Warning>) {
    let mut fields: Vec<(u32, &str, &str)> = vec![
        (1, "company identification", &f.company),
        (8, "measurement report number", &f.report_number),
        (9, "luminaire name", &f.luminaire_name),
        (10, "luminaire number", &f.luminaire_number),
        (11, "file name", &f.file_name),
        (12, "date / user", &f.date_user),
    ];
    for (i, set) in f.lamp_sets.iter().enumerate() {
        let base = 26 + 6 * i as u32;
        fields.push((base + 2, "type of lamps", &set.lamp_type));
        fields.push((base + 4, "colour appearance", &set.color));
        fields.push((base + 5, "colour rendering group", &set.cri));
    }
    for (line, name, value) in fields {
        let n = value.chars().count();
        if n > TEXT_LIMIT {
            warnings.push(Warning::at(
                Pos::new(line, TEXT_LIMIT as u32 + 1),
                "long-text",
                format!(
                    "line {line} ({name}) has {n} characters; the specification allows {TEXT_LIMIT}"
                ),
            ));
        }
    }
}

pub(super) fn shorten(s: &str) -> String {
    if s.chars().count() > 20 {
        let mut t: String = s.chars().take(20).collect();
        t.push('…');
        t
    } else {
        s.to_string()
    }
}
