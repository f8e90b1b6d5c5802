//! EULUMDAT writer.
//!
//! One value per line with CRLF line ends, as the specification and the common tools write
//! it. Numbers are written with the shortest text that reads back to the same f64 (Rust's
//! `{}`), integers without a fraction, and exponents only for magnitudes that would otherwise
//! take more than 16 digits; so `parse(write(f)) == f` for every record the reader accepts.
//! Line ends inside text fields cannot be stored and are replaced by spaces.

use super::LdtFile;

/// Write a record as EULUMDAT text with CRLF line ends.
///
/// The record is written as it is: Mc, Ng and the lamp-set count come from their fields and
/// lists, so a record whose lists disagree with its counts gives a file the reader rejects.
pub fn write(file: &LdtFile) -> String {
    let mut w = Writer(String::with_capacity(
        64 * 40
            + 12 * (file.c_angles_deg.len() + file.gamma_angles_deg.len())
            + 12 * file.intensities.iter().map(Vec::len).sum::<usize>(),
    ));
    w.text(&file.company);
    w.int(file.ityp.into());
    w.int(file.isym.into());
    w.int(file.mc as i64);
    w.num(file.dc_deg);
    w.int(file.ng as i64);
    w.num(file.dg_deg);
    w.text(&file.report_number);
    w.text(&file.luminaire_name);
    w.text(&file.luminaire_number);
    w.text(&file.file_name);
    w.text(&file.date_user);
    for v in [
        file.length_mm,
        file.width_mm,
        file.height_mm,
        file.luminous_length_mm,
        file.luminous_width_mm,
    ] {
        w.num(v);
    }
    for &v in &file.luminous_height_mm {
        w.num(v);
    }
    for v in [file.dff_percent, file.lor_percent, file.cfli, file.tilt_deg] {
        w.num(v);
    }
    w.int(file.lamp_sets.len() as i64);
    for set in &file.lamp_sets {
        w.int(set.count.into());
        w.text(&set.lamp_type);
        w.num(set.flux_lm);
        w.text(&set.color);
        w.text(&set.cri);
        w.num(set.watts);
    }
    for &v in &file.direct_ratios {
        w.num(v);
    }
    for &v in file.c_angles_deg.iter().chain(&file.gamma_angles_deg) {
        w.num(v);
    }
    for row in &file.intensities {
        for &v in row {
            w.num(v);
        }
    }
    w.0
}

struct Writer(String);

impl Writer {
    fn text(&mut self, s: &str) {
        if s.contains(['\r', '\n']) {
            self.0.push_str(&s.replace(['\r', '\n'], " "));
        } else {
            self.0.push_str(s);
        }
        self.0.push_str("\r\n");
    }

    fn int(&mut self, v: i64) {
        use std::fmt::Write;
        let _ = write!(self.0, "{v}\r\n");
    }

    fn num(&mut self, v: f64) {
        use std::fmt::Write;
        let _ = write!(self.0, "{}\r\n", Num(v));
    }
}

/// Shortest round-trip text of a number; -0 written as 0; exponent for huge or tiny values.
pub(crate) struct Num(pub f64);

impl std::fmt::Display for Num {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let v = if self.0 == 0.0 { 0.0 } else { self.0 };
        let a = v.abs();
        if a != 0.0 && !(1e-5..1e16).contains(&a) {
            write!(f, "{v:e}")
        } else {
            write!(f, "{v}")
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_are_short_and_exact() {
        assert_eq!(Num(5.0).to_string(), "5");
        assert_eq!(Num(-0.0).to_string(), "0");
        assert_eq!(Num(0.1).to_string(), "0.1");
        assert_eq!(Num(2.5e-7).to_string(), "2.5e-7");
        assert_eq!(Num(1e300).to_string(), "1e300");
        assert_eq!(Num(123456.789).to_string(), "123456.789");
    }
}
