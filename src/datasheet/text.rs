//! The tables as a datasheet prints them (fixed-width text) and as CSV.
//!
//! Rounding follows the printed tables: UGR to one decimal with "<10" below 10 (the UGR
//! scale starts at 10; Relux prints "<10.0"), luminance in whole cd/m^2, CU in whole
//! percent, zonal lumens to one decimal. Every number goes through `fixed`, so the
//! bytes do not depend on the platform.

use std::fmt::Write;

use super::cu::{COLUMNS, CuTable, FLOOR_CAVITY};
use super::luminance::{LuminanceTable, SCREEN_LIMIT_HIGH_CD_M2, SCREEN_LIMIT_MEDIUM_CD_M2};
use super::ugr::{DATASHEET_ROOM, REFLECTANCES, ROOMS_H, UgrTable};
use super::zonal::{ZonalSummary, Zone};
use crate::util::fixed;

/// One UGR cell: one decimal, `<10.0` below 10 (after rounding), `missing` when undefined.
pub fn ugr_cell(v: Option<f64>, missing: &str) -> String {
    match v {
        Some(x) if fixed(x, 1).parse::<f64>().unwrap_or(x) < 10.0 => "<10.0".into(),
        Some(x) => fixed(x, 1),
        None => missing.into(),
    }
}

/// Room size as a datasheet writes it: `4H`.
fn h_units(x: f64) -> String {
    format!("{}H", fixed(x, 0))
}

/// The UGR table laid out as catalogues print it.
pub fn ugr_text(t: &UgrTable) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "UGR table (CIE 190 tabular method), spacing {} H, flux basis {} lm",
        fixed(t.spacing_h, 2),
        fixed(t.flux_basis_lm, 0)
    );
    let labels = ["ceiling", "walls", "working plane"];
    for (i, label) in labels.iter().enumerate() {
        let _ = write!(
            s,
            "{:<14}{:<14}",
            if i == 0 { "Reflectances" } else { "" },
            label
        );
        for view in 0..2 {
            for r in REFLECTANCES {
                let _ = write!(s, "{:>6}", fixed(r[i], 2));
            }
            if view == 0 {
                s.push_str("  ");
            }
        }
        s.push('\n');
    }
    let _ = writeln!(
        s,
        "{:<28}{:<32}Viewed endwise",
        "Room size X x Y", "Viewed crosswise"
    );
    let mut last_x = f64::NAN;
    for (k, &(x, y)) in ROOMS_H.iter().enumerate() {
        let xs = if x == last_x {
            String::new()
        } else {
            h_units(x)
        };
        last_x = x;
        let _ = write!(s, "{:<6}{:<22}", xs, h_units(y));
        for (view, rows) in [&t.crosswise, &t.endwise].iter().enumerate() {
            for v in rows[k] {
                let _ = write!(s, "{:>6}", ugr_cell(v, "-"));
            }
            if view == 0 {
                s.push_str("  ");
            }
        }
        s.push('\n');
    }
    let (cw, ew) = t.datasheet();
    let (rx, ry) = ROOMS_H[DATASHEET_ROOM];
    let _ = writeln!(
        s,
        "Datasheet value ({} x {}, 0.70/0.50/0.20): crosswise {}, endwise {}",
        h_units(rx),
        h_units(ry),
        ugr_cell(cw, "-"),
        ugr_cell(ew, "-")
    );
    for w in &t.warnings {
        let _ = writeln!(s, "warning: {w}");
    }
    s
}

/// The UGR table as CSV: 19 rows x 10 columns (crosswise 0-4, endwise 5-9), no header,
/// as the reference files are.
pub fn ugr_csv(t: &UgrTable) -> String {
    let mut s = String::new();
    for k in 0..ROOMS_H.len() {
        let cells: Vec<String> = t.crosswise[k]
            .iter()
            .chain(&t.endwise[k])
            .map(|&v| ugr_cell(v, ""))
            .collect();
        let _ = writeln!(s, "{}", cells.join(","));
    }
    s
}

/// The luminance table: one row per C-plane, one column per gamma, whole cd/m^2.
pub fn luminance_text(t: &LuminanceTable) -> String {
    let mut s = String::new();
    s.push_str("Luminance table, cd/m2 (average over the projected luminous area)\n");
    let _ = write!(s, "{:<10}", "C \\ gamma");
    for g in &t.gamma_deg {
        let _ = write!(s, "{:>8}", format!("{}\u{b0}", fixed(*g, 0)));
    }
    s.push('\n');
    for (c, row) in t.c_deg.iter().zip(&t.cd_m2) {
        let _ = write!(s, "{:<10}", format!("C{}", fixed(*c, 0)));
        for v in row {
            let _ = write!(s, "{:>8}", fixed(*v, 0));
        }
        s.push('\n');
    }
    let _ = writeln!(
        s,
        "Maximum {} cd/m2 at C{} gamma {}; from gamma 65: {} cd/m2 at C{} gamma {}",
        fixed(t.max_cd_m2, 0),
        fixed(t.max_at.c, 0),
        fixed(t.max_at.gamma, 0),
        fixed(t.max_from_65_cd_m2, 0),
        fixed(t.max_from_65_at.c, 0),
        fixed(t.max_from_65_at.gamma, 0)
    );
    let verdict = |limit: f64| {
        if t.within_screen_limit(limit) {
            "within"
        } else {
            "above"
        }
    };
    let _ = writeln!(
        s,
        "Screen work (EN 12464-1, gamma >= 65, all around): {} {} cd/m2 (high state \
         screens), {} {} cd/m2 (medium)",
        verdict(SCREEN_LIMIT_HIGH_CD_M2),
        fixed(SCREEN_LIMIT_HIGH_CD_M2, 0),
        verdict(SCREEN_LIMIT_MEDIUM_CD_M2),
        fixed(SCREEN_LIMIT_MEDIUM_CD_M2, 0)
    );
    s
}

/// The luminance table as CSV: a header `c_deg,45,...,85`, then one row per C-plane.
pub fn luminance_csv(t: &LuminanceTable) -> String {
    let mut s = String::from("c_deg");
    for g in &t.gamma_deg {
        let _ = write!(s, ",{}", fixed(*g, 0));
    }
    s.push('\n');
    for (c, row) in t.c_deg.iter().zip(&t.cd_m2) {
        s.push_str(&fixed(*c, 0));
        for v in row {
            let _ = write!(s, ",{}", fixed(*v, 0));
        }
        s.push('\n');
    }
    s
}

fn pct(v: Option<f64>) -> String {
    v.map(|x| fixed(x, 1)).unwrap_or_else(|| "n/a".into())
}

fn zone_line(s: &mut String, z: &Zone) {
    let label = format!("{}-{}", fixed(z.from_deg, 0), fixed(z.to_deg, 0));
    let _ = writeln!(
        s,
        "{:<10}{:>12}{:>10}{:>13}",
        label,
        fixed(z.lm, 1),
        pct(z.pct_lamp),
        pct(z.pct_luminaire)
    );
}

/// The zonal lumen summary: the 10 degree zones, then the sums.
pub fn zonal_text(z: &ZonalSummary) -> String {
    let mut s = String::from("Zonal lumen summary (exact zone integrals)\n");
    let header = format!(
        "{:<10}{:>12}{:>10}{:>13}\n",
        "Zone", "Lumens", "% lamp", "% luminaire"
    );
    s.push_str(&header);
    for q in &z.zones {
        zone_line(&mut s, q);
    }
    s.push('\n');
    s.push_str(&header);
    for q in &z.sums {
        zone_line(&mut s, q);
    }
    s
}

/// The CU table as the IES standard table prints it: whole percent.
pub fn cu_text(t: &CuTable) -> String {
    let mut s = format!(
        "Coefficients of utilisation, % (IES zonal cavity method), floor cavity {} %\n",
        fixed(FLOOR_CAVITY * 100.0, 0)
    );
    let _ = write!(s, "{:<10}", "ceiling");
    for (cc, _) in COLUMNS {
        let _ = write!(s, "{:>4}", fixed(cc * 100.0, 0));
    }
    let _ = write!(s, "\n{:<10}", "walls");
    for (_, w) in COLUMNS {
        let _ = write!(s, "{:>4}", fixed(w * 100.0, 0));
    }
    s.push_str("\nRCR\n");
    for (r, row) in t.rcr.iter().zip(&t.cu) {
        let _ = write!(s, "{:<10}", fixed(*r, 0));
        for v in row {
            let _ = write!(s, "{:>4}", fixed(v * 100.0, 0));
        }
        s.push('\n');
    }
    if let Some(dr) = &t.direct_ratios {
        let v: Vec<String> = dr.iter().map(|x| fixed(*x, 3)).collect();
        let _ = writeln!(
            s,
            "EULUMDAT direct ratios, k = 0.60 0.80 1.00 1.25 1.50 2.00 2.50 3.00 4.00 5.00:\n  {}",
            v.join(" ")
        );
    }
    s
}

/// The CU table as CSV: 11 rows x 18 columns of whole percent, no header (as the
/// reference file).
pub fn cu_csv(t: &CuTable) -> String {
    let mut s = String::new();
    for row in &t.cu {
        let cells: Vec<String> = row.iter().map(|v| fixed(v * 100.0, 0)).collect();
        let _ = writeln!(s, "{}", cells.join(","));
    }
    s
}
