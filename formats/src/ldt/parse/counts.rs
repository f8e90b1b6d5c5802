//! The counts that shape the numeric tail (Isym, Mc, Ng), checked against what the file can
//! hold before anything is allocated, and the angle lists they size.

use super::*;

/// The counts that shape the numeric tail.
#[derive(Clone, Copy)]
pub(super) struct Counts {
    pub(super) isym: i32,
    pub(super) mc: usize,
    pub(super) ng: usize,
}

impl Counts {
    /// Numeric values after the lamp sets: direct ratios, angles, intensities.
    pub(super) fn values(&self) -> u128 {
        let stored = LdtFile::stored_planes(self.isym, self.mc) as u128;
        10 + self.mc as u128 + self.ng as u128 * (stored + 1)
    }

    /// The error for numbers left over after the last intensity that another Ng (or Mc)
    /// would have used up exactly: a wrong count, which read the leftover angles as
    /// intensities. `None` when no other count explains them (extra data, kept a warning).
    pub(super) fn mismatch(&self, extra: usize, mc_pos: Pos, ng_pos: Pos) -> Option<ParseError> {
        let total = self.values() + extra as u128;
        let stored = LdtFile::stored_planes(self.isym, self.mc) as u128;
        let rest = total - 10 - self.mc as u128;
        let ng_fits = rest.is_multiple_of(stored + 1) && rest / (stored + 1) != self.ng as u128;
        let (pos, field, count, other) = if ng_fits {
            (
                ng_pos,
                "Ng",
                self.ng,
                format!("Ng = {}", rest / (stored + 1)),
            )
        } else {
            // Mc grows the angle list, and the intensities by Ng per stored plane; try the
            // counts up to what the leftover values can hold. Isym 1 stores one plane
            // whatever Mc says, so one stray value would pass for a longer angle list.
            if self.isym == 1 {
                return None;
            }
            let mc = (self.mc + 1..=self.mc + extra).find(|&mc| {
                Counts { mc, ..*self }.values() == total
                    && mc.is_multiple_of(match self.isym {
                        2 | 3 => 2,
                        4 => 4,
                        _ => 1,
                    })
            })?;
            (mc_pos, "Mc", self.mc, format!("Mc = {mc}"))
        };
        Some(ParseError::new(
            pos,
            format!(
                "{field} = {count} does not match the data ({extra} values left over after \
                 the last intensity; the values fit {other})"
            ),
        ))
    }
}

/// Reject counts that the rest of the file cannot hold, before allocating for them.
///
/// Every value needs at least one character and one separator, so the tail can hold at most
/// (bytes + 1) / 2 values.
pub(super) fn check_tail_counts(
    isym: i32,
    mc: usize,
    mc_pos: Pos,
    ng: usize,
    ng_pos: Pos,
    tail: &Tail<'_>,
) -> Result<(), ParseError> {
    let capacity = (tail.remaining_bytes() as u128).div_ceil(2);
    let stored = LdtFile::stored_planes(isym, mc) as u128;
    let needed = 10 + mc as u128 + ng as u128 + stored * ng as u128;
    if needed <= capacity {
        return Ok(());
    }
    // Blame the count that alone overflows the file, else the product.
    let (pos, field, count) = if mc as u128 > capacity || (ng as u128) <= capacity && mc >= ng {
        (mc_pos, "Mc, number of C-planes", mc)
    } else {
        (ng_pos, "Ng, number of intensities per C-plane", ng)
    };
    Err(ParseError::new(
        pos,
        format!(
            "line {} ({field}): {count} is more than the file can hold: Mc {mc} and Ng {ng} \
             with Isym {isym} need {needed} numeric values after the lamp sets, but the rest \
             of the file has room for at most {capacity}",
            pos.line
        ),
    ))
}

pub(super) fn read_angles(
    r: &mut Reader<'_>,
    tail: &mut Tail<'_>,
    n: usize,
    what: &str,
    max: f64,
) -> Result<Vec<f64>, ParseError> {
    let mut out: Vec<f64> = Vec::with_capacity(n);
    for i in 0..n {
        let v = r.tail_number(tail, || format!("{what} {} of {n}", i + 1))?;
        if !(0.0..=max).contains(&v) {
            return Err(ParseError::new(
                tail.last_pos(),
                format!("{what} {} of {n}: {v} degrees is outside 0-{max}", i + 1),
            ));
        }
        if let Some(&prev) = out.last()
            && v <= prev
        {
            return Err(ParseError::new(
                tail.last_pos(),
                format!(
                    "{what} {} of {n}: {v} degrees does not increase from {prev} \
                     (angles must be strictly increasing; is the count right?)",
                    i + 1
                ),
            ));
        }
        out.push(v);
    }
    Ok(out)
}
