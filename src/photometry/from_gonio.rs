//! Goniophotometer readings (illuminance at a distance) to a [`Distribution`].
//!
//! Intensity: I = E r^2 / cos(incidence) x meter factor, with r the reading's own distance
//! or the log's, and incidence 0 unless the reading gives one (a meter not facing the
//! luminaire reads E cos(incidence) of the normal illuminance).
//!
//! Grid, step by step:
//! 1. Angles within [`GonioOptions::angle_tolerance_deg`] of each other are one angle (an
//!    encoder that reads 44.998 and 45.003 measured the same plane); C is taken modulo 360,
//!    so C360 is C0. The angle of a cluster is the mean of its members.
//! 2. Readings at one (C, gamma) are averaged; their spread (max - min) is reported.
//! 3. The grid is every distinct C times every distinct gamma. A grid point that was not
//!    measured is filled by linear interpolation along gamma within its plane, or, where
//!    the plane has no reading on one side, along C between the nearest planes that do
//!    (cyclic: C wraps at 360). Every filled point is counted in a warning.
//! 4. Symmetry, unless forced: the first of rotational, quadrant, C0-C180, C90-C270 under
//!    which every pair of mirror-image planes agrees within
//!    [`GonioOptions::symmetry_tolerance`] of the peak; otherwise none. Mirror images are
//!    averaged into the stored plane (a forced symmetry does the same). Planes that cover
//!    only part of the circle fit only some symmetries; when no mirror pair backs the
//!    choice, a warning says the symmetry was assumed.
//!
//! Warnings: negative lux (used as 0), outliers (see [`find_outliers`]), unmeasured grid
//! points, and a distance shorter than five times the largest luminous dimension (the
//! photometric distance rule: closer, the luminaire is not a point and inverse-square
//! fails), nadir or zenith readings that differ between C-planes, and a forced symmetry
//! whose mirror planes disagree beyond the detection tolerance
//! (`gonio_checks`). A log with fewer than two gamma angles is an error.

use std::collections::BTreeMap;

use candela_formats::{Pos, Warning};

use super::{
    Distribution, DistributionError, LuminaireInfo, LuminousShape, SourceFormat, Symmetry,
};

/// The log's header, as the reader gives it.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct LogHeader {
    /// Luminaire name.
    pub name: String,
    /// Manufacturer.
    pub manufacturer: String,
    /// Measuring distance, m (readings may override it).
    pub distance_m: Option<f64>,
    /// Declared lamp flux, lm.
    pub lamp_flux_lm: Option<f64>,
    /// Luminous width (along C90), m.
    pub luminous_width_m: f64,
    /// Luminous length (along C0), m.
    pub luminous_length_m: f64,
    /// Luminous height, m.
    pub luminous_height_m: f64,
    /// Calibration factor of the meter (1 if absent).
    pub meter_factor: Option<f64>,
    /// Other header lines (key, value), in file order; kept as keywords.
    pub keywords: Vec<(String, String)>,
}

/// One reading.
#[derive(Debug, Clone, PartialEq)]
pub struct LogReading {
    /// C-plane, degrees.
    pub c_deg: f64,
    /// Gamma, degrees (0 nadir, 180 zenith).
    pub gamma_deg: f64,
    /// Illuminance on the meter, lx.
    pub lux: f64,
    /// Distance for this reading, m (else the header's).
    pub distance_m: Option<f64>,
    /// Angle between the meter's normal and the beam, degrees (else 0).
    pub incidence_deg: Option<f64>,
    /// 1-based line in the log, for messages.
    pub line: u32,
}

/// A log: header and readings.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct GonioInput {
    /// Header.
    pub header: LogHeader,
    /// Readings in file order.
    pub readings: Vec<LogReading>,
}

impl From<&candela_formats::gonio::GonioLog> for GonioInput {
    /// The reader's record as conversion input (absent dimensions are 0).
    fn from(log: &candela_formats::gonio::GonioLog) -> Self {
        GonioInput {
            header: LogHeader {
                name: log.name.clone().unwrap_or_default(),
                manufacturer: log.manufacturer.clone().unwrap_or_default(),
                distance_m: log.distance_m,
                lamp_flux_lm: log.lamp_flux_lm,
                luminous_width_m: log.luminous_width_m.unwrap_or(0.0),
                luminous_length_m: log.luminous_length_m.unwrap_or(0.0),
                luminous_height_m: log.luminous_height_m.unwrap_or(0.0),
                meter_factor: log.meter_factor,
                keywords: log.other_metadata.clone(),
            },
            readings: log
                .readings
                .iter()
                .map(|r| LogReading {
                    c_deg: r.c_deg,
                    gamma_deg: r.gamma_deg,
                    lux: r.lux,
                    distance_m: r.distance_m,
                    incidence_deg: r.incidence_deg,
                    line: r.line,
                })
                .collect(),
        }
    }
}

/// How to convert.
#[derive(Debug, Clone, PartialEq)]
pub struct GonioOptions {
    /// Force this symmetry instead of detecting one.
    pub symmetry: Option<Symmetry>,
    /// Mirror planes agreeing within this fraction of the peak count as symmetric.
    pub symmetry_tolerance: f64,
    /// Angles closer than this are one angle, degrees.
    pub angle_tolerance_deg: f64,
}

impl Default for GonioOptions {
    fn default() -> Self {
        GonioOptions {
            symmetry: None,
            symmetry_tolerance: 0.02,
            angle_tolerance_deg: 0.01,
        }
    }
}

/// An angle measured more than once.
#[derive(Debug, Clone, PartialEq)]
pub struct RepeatedReading {
    /// C, degrees.
    pub c_deg: f64,
    /// Gamma, degrees.
    pub gamma_deg: f64,
    /// Number of readings.
    pub count: usize,
    /// Their mean intensity, cd.
    pub mean_cd: f64,
    /// Largest minus smallest, cd.
    pub spread_cd: f64,
    /// Lines of the readings.
    pub lines: Vec<u32>,
}

/// The result of a conversion.
#[derive(Debug, Clone, PartialEq)]
pub struct GonioConversion {
    /// The distribution.
    pub distribution: Distribution,
    /// Whether the symmetry was detected (false: forced).
    pub symmetry_detected: bool,
    /// Largest disagreement between mirror-image planes, cd (0 when none were compared).
    pub symmetry_deviation_cd: f64,
    /// Angles measured more than once.
    pub repeats: Vec<RepeatedReading>,
    /// Grid points filled by interpolation.
    pub filled_points: usize,
    /// Luminaire flux, lm (exact integral of the grid's bilinear interpolation).
    pub flux_lm: f64,
    /// Light output ratio: flux over the declared lamp flux.
    pub lor: Option<f64>,
    /// What was wrong but usable.
    pub warnings: Vec<Warning>,
}

/// Why a log cannot be converted.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum GonioError {
    /// No readings.
    #[error("the log has no readings")]
    Empty,
    /// A reading with a value that cannot be used.
    #[error("line {line}: {message}")]
    Reading {
        /// 1-based line.
        line: u32,
        /// What is wrong.
        message: String,
    },
    /// A header value that cannot be used.
    #[error("header: {0}")]
    Header(String),
    /// The forced symmetry needs planes the log does not have.
    #[error(
        "symmetry {} needs planes C{lo} and C{hi} (or their mirror images); measured: {measured}",
        symmetry.name()
    )]
    Symmetry {
        /// Forced symmetry.
        symmetry: Symmetry,
        /// Range start.
        lo: f64,
        /// Range end.
        hi: f64,
        /// The measured planes.
        measured: String,
    },
    /// The grid did not make a distribution.
    #[error("{0}")]
    Distribution(#[from] DistributionError),
}

/// Cluster sorted values: consecutive values within `tol` of the cluster's first are one.
/// Returns the cluster means.
fn clusters(mut values: Vec<f64>, tol: f64) -> Vec<f64> {
    values.sort_by(f64::total_cmp);
    let mut out: Vec<(f64, f64, usize)> = Vec::new(); // (first, sum, count)
    for v in values {
        match out.last_mut() {
            Some((first, sum, n)) if v - *first <= tol => {
                *sum += v;
                *n += 1;
            }
            _ => out.push((v, v, 1)),
        }
    }
    out.into_iter().map(|(_, s, n)| s / n as f64).collect()
}

fn nearest(grid: &[f64], v: f64) -> usize {
    let mut best = 0;
    for (i, g) in grid.iter().enumerate() {
        if (g - v).abs() < (grid[best] - v).abs() {
            best = i;
        }
    }
    best
}

fn list(v: &[f64]) -> String {
    v.iter()
        .map(|x| crate::util::fixed(*x, 2))
        .collect::<Vec<_>>()
        .join(", ")
}

/// Intensity of each reading, with the warnings it raises.
fn intensities(input: &GonioInput, warnings: &mut Vec<Warning>) -> Result<Vec<f64>, GonioError> {
    let h = &input.header;
    let factor = h.meter_factor.unwrap_or(1.0);
    if !(factor.is_finite() && factor > 0.0) {
        return Err(GonioError::Header(format!(
            "meter_factor {factor} must be a positive number"
        )));
    }
    let largest_m = h
        .luminous_width_m
        .max(h.luminous_length_m)
        .max(h.luminous_height_m);
    let mut short_distances: BTreeMap<u64, u32> = BTreeMap::new();
    let mut negative = Vec::new();
    let mut out = Vec::with_capacity(input.readings.len());
    for r in &input.readings {
        let bad = |message: String| GonioError::Reading {
            line: r.line,
            message,
        };
        for (what, v) in [
            ("c_deg", r.c_deg),
            ("gamma_deg", r.gamma_deg),
            ("lux", r.lux),
        ] {
            if !v.is_finite() {
                return Err(bad(format!("{what} is {v}, not a finite number")));
            }
        }
        if !(-1e-9..=180.0 + 1e-9).contains(&r.gamma_deg) {
            return Err(bad(format!(
                "gamma_deg {} is outside [0, 180] (0 is nadir, 180 zenith)",
                r.gamma_deg
            )));
        }
        let distance = r.distance_m.or(h.distance_m).ok_or_else(|| {
            bad("no distance: give distance_m in the header or in this row".into())
        })?;
        if !(distance.is_finite() && distance > 0.0) {
            return Err(bad(format!(
                "distance_m {distance} must be a positive number"
            )));
        }
        let incidence = r.incidence_deg.unwrap_or(0.0);
        if !(incidence.is_finite() && incidence.abs() < 89.0) {
            return Err(bad(format!(
                "incidence_deg {incidence} must be a number of magnitude below 89 \
                 (I = E r^2 / cos(incidence) would blow up)"
            )));
        }
        if largest_m > 0.0 && distance < 5.0 * largest_m {
            short_distances.entry(distance.to_bits()).or_insert(r.line);
        }
        let lux = if r.lux < 0.0 {
            negative.push(r.line);
            0.0
        } else {
            r.lux
        };
        out.push(lux * distance * distance / incidence.to_radians().cos() * factor);
    }
    if !negative.is_empty() {
        warnings.push(Warning::at(
            Pos::new(negative[0], 1),
            "negative-lux",
            format!(
                "{} reading(s) with negative lux (meter zero offset?) used as 0; lines {}",
                negative.len(),
                lines_list(&negative)
            ),
        ));
    }
    for (bits, line) in short_distances {
        let d = f64::from_bits(bits);
        warnings.push(Warning::at(
            Pos::new(line, 1),
            "short-distance",
            format!(
                "distance {d} m is less than 5 x the largest luminous dimension ({largest_m} m): \
                 the photometric distance rule asks for at least {} m",
                5.0 * largest_m
            ),
        ));
    }
    Ok(out)
}

fn lines_list(lines: &[u32]) -> String {
    let shown: Vec<String> = lines.iter().take(8).map(|l| l.to_string()).collect();
    let more = if lines.len() > 8 { ", ..." } else { "" };
    format!("{}{more}", shown.join(", "))
}

/// Linear interpolation of `v` (None where unmeasured) at index `j`, from the nearest
/// measured entries on either side; `cyclic` wraps with period `period` in `x`.
fn fill_1d(x: &[f64], v: &[Option<f64>], j: usize, cyclic: Option<f64>) -> Option<f64> {
    let n = x.len();
    let before = (0..j).rev().find(|&k| v[k].is_some());
    let after = (j + 1..n).find(|&k| v[k].is_some());
    let (lo, hi, xlo, xhi) = match (before, after, cyclic) {
        (Some(a), Some(b), _) => (a, b, x[a], x[b]),
        (Some(a), None, Some(p)) => {
            let b = (0..n).find(|&k| v[k].is_some())?;
            (a, b, x[a], x[b] + p)
        }
        (None, Some(b), Some(p)) => {
            let a = (0..n).rev().find(|&k| v[k].is_some())?;
            (a, b, x[a] - p, x[b])
        }
        _ => return None,
    };
    let (a, b) = (v[lo]?, v[hi]?);
    if lo == hi || xhi == xlo {
        return Some(a);
    }
    let t = (x[j] - xlo) / (xhi - xlo);
    Some(a + t * (b - a))
}

/// Readings that stand out from their neighbours.
///
/// For each measured grid point, the "excess" is how far its value lies outside the range
/// [min, max] of its measured neighbours (two on each side along gamma; and, when there
/// are other planes, the same gamma on the two neighbouring planes, taking the smaller of
/// the two excesses). A reading is an outlier when its excess is more than 25% of the
/// largest neighbour and more than 0.5% of the peak. A value between its neighbours is
/// never an outlier, so steep flanks are not flagged; a narrow peak at a 1-degree step
/// exceeds its neighbours by about 8% and is not flagged either; a digit slip or a blocked
/// meter is. Returns (plane index, gamma index, excess).
pub fn find_outliers(grid: &[Vec<Option<f64>>], peak: f64) -> Vec<(usize, usize, f64)> {
    let planes = grid.len();
    let mut out = Vec::new();
    let excess = |v: f64, nb: &[f64]| -> Option<(f64, f64)> {
        if nb.is_empty() {
            return None;
        }
        let lo = nb.iter().cloned().fold(f64::INFINITY, f64::min);
        let hi = nb.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
        Some(((v - hi).max(lo - v).max(0.0), hi))
    };
    for i in 0..planes {
        let n = grid[i].len();
        for j in 0..n {
            let Some(v) = grid[i][j] else { continue };
            let along: Vec<f64> = [j.wrapping_sub(2), j.wrapping_sub(1), j + 1, j + 2]
                .iter()
                .filter(|&&k| k < n)
                .filter_map(|&k| grid[i][k])
                .collect();
            let mut best = excess(v, &along);
            if planes >= 3 {
                let across: Vec<f64> = [(i + planes - 1) % planes, (i + 1) % planes]
                    .iter()
                    .filter_map(|&k| grid[k][j])
                    .collect();
                if let Some(e) = excess(v, &across)
                    && best.is_none_or(|b| e.0 < b.0)
                {
                    best = Some(e);
                }
            }
            if let Some((e, hi)) = best
                && e > 0.25 * hi.max(0.0)
                && e > 0.005 * peak
            {
                out.push((i, j, e));
            }
        }
    }
    out
}

/// Planes after folding: stored C, rows, largest disagreement, whether any were paired.
type Folded = (Vec<f64>, Vec<Vec<f64>>, f64, bool);

/// Fold planes by `symmetry`, averaging the planes that fold onto one stored plane.
/// Returns (stored C, rows, largest disagreement between planes folded together, whether
/// any two planes were folded together).
fn fold(symmetry: Symmetry, cs: &[f64], rows: &[Vec<f64>]) -> Option<Folded> {
    let mut groups: Vec<(f64, Vec<usize>)> = Vec::new();
    for (i, &c) in cs.iter().enumerate() {
        let f = symmetry.fold_c_deg(c);
        let f = if symmetry == Symmetry::None { c } else { f };
        match groups.iter_mut().find(|g| (g.0 - f).abs() < 1e-9) {
            Some(g) => g.1.push(i),
            None => groups.push((f, vec![i])),
        }
    }
    groups.sort_by(|a, b| a.0.total_cmp(&b.0));
    let (lo, hi) = symmetry.stored_range_deg();
    let first = groups.first()?.0;
    let last = groups.last()?.0;
    let ok = match symmetry {
        Symmetry::None => true,
        Symmetry::Rotational => groups.len() == 1,
        _ => (first - lo).abs() < 1e-9 && (last - hi).abs() < 1e-9,
    };
    if !ok {
        return None;
    }
    let n = rows[0].len();
    let mut deviation: f64 = 0.0;
    let mut paired = false;
    let mut out_c = Vec::new();
    let mut out_rows = Vec::new();
    for (c, members) in groups {
        paired |= members.len() > 1;
        let mut row = vec![0.0; n];
        for j in 0..n {
            let vals: Vec<f64> = members.iter().map(|&i| rows[i][j]).collect();
            let lo = vals.iter().cloned().fold(f64::INFINITY, f64::min);
            let hi = vals.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
            deviation = deviation.max(hi - lo);
            row[j] = vals.iter().sum::<f64>() / vals.len() as f64;
        }
        out_c.push(c);
        out_rows.push(row);
    }
    Some((out_c, out_rows, deviation, paired))
}

/// The measured readings at gamma 0 and 180 (each pole with its (C, cd, first line) per
/// plane), for [`super::gonio_checks::pole_agreement`].
fn pole_readings(
    cs: &[f64],
    gs: &[f64],
    grid: &[Vec<Option<f64>>],
    cells: &BTreeMap<(usize, usize), Vec<(f64, u32)>>,
) -> Vec<super::gonio_checks::PoleReadings> {
    let poles = gs
        .iter()
        .enumerate()
        .filter(|(_, g)| **g == 0.0 || **g == 180.0);
    poles
        .map(|(j, g)| {
            let at: Vec<(f64, f64, u32)> = (0..cs.len())
                .filter_map(|i| Some((cs[i], grid[i][j]?, cells.get(&(i, j))?[0].1)))
                .collect();
            (*g, at)
        })
        .collect()
}

/// Convert a log to a distribution.
pub fn from_gonio(input: &GonioInput, opt: &GonioOptions) -> Result<GonioConversion, GonioError> {
    if input.readings.is_empty() {
        return Err(GonioError::Empty);
    }
    let mut warnings = Vec::new();
    let cd = intensities(input, &mut warnings)?;
    let tol = opt.angle_tolerance_deg.max(0.0);
    let cs = clusters(
        input.readings.iter().map(|r| c_mod(r.c_deg, tol)).collect(),
        tol,
    );
    let gs: Vec<f64> = clusters(
        input
            .readings
            .iter()
            .map(|r| r.gamma_deg.clamp(0.0, 180.0))
            .collect(),
        tol,
    )
    .into_iter()
    .map(|g| g.clamp(0.0, 180.0))
    .collect();
    super::gonio_checks::enough_gamma_angles(&gs, input.readings[0].line)?;
    let (cells, mut grid, repeats) = average_repeats(input, &cd, &cs, &gs, tol);
    warnings.extend(repeats_warning(&repeats));
    let peak = grid.iter().flatten().flatten().cloned().fold(0.0, f64::max);
    warnings.extend(super::gonio_checks::pole_agreement(
        &pole_readings(&cs, &gs, &grid, &cells),
        peak,
        opt.symmetry_tolerance,
    ));
    warnings.extend(outlier_warnings(&grid, peak, &cells, &cs, &gs));
    let filled = fill_gaps(&mut grid, &cs, &gs);
    warnings.extend(gap_warning(&filled, cs.len() * gs.len()));
    let rows: Vec<Vec<f64>> = grid
        .into_iter()
        .map(|row| row.into_iter().map(|v| v.unwrap_or(0.0)).collect())
        .collect();
    let (symmetry, (c_out, rows_out, deviation, paired)) = symmetry_of(opt, &cs, &rows, peak)?;
    if opt.symmetry.is_some() {
        warnings.extend(super::gonio_checks::forced_symmetry(
            symmetry,
            deviation,
            peak,
            opt.symmetry_tolerance,
        ));
    }
    if opt.symmetry.is_none() && !paired && cs.len() > 1 && symmetry != Symmetry::None {
        warnings.push(Warning::file(
            "symmetry-assumed",
            format!(
                "the planes measured (C{}) cover only part of the circle; symmetry {} is \
                 assumed, not checked",
                list(&cs),
                symmetry.name()
            ),
        ));
    }
    let info = luminaire_info(&input.header);
    let distribution = Distribution::new(c_out, gs, rows_out.concat(), symmetry, info)?;
    let flux_lm = super::flux::luminous_flux_lm(&distribution);
    let lor = input
        .header
        .lamp_flux_lm
        .filter(|f| *f > 0.0 && f.is_finite())
        .map(|f| flux_lm / f);
    Ok(GonioConversion {
        distribution,
        symmetry_detected: opt.symmetry.is_none(),
        symmetry_deviation_cd: deviation,
        repeats,
        filled_points: filled.len(),
        flux_lm,
        lor,
        warnings,
    })
}

/// C modulo 360, with values just below 360 counted as 0.
fn c_mod(c: f64, tol: f64) -> f64 {
    let c = c.rem_euclid(360.0);
    if 360.0 - c <= tol { 0.0 } else { c }
}

/// Readings (with their lines) per (C, gamma) cell.
type Cells = BTreeMap<(usize, usize), Vec<(f64, u32)>>;

/// Each reading into its nearest (C, gamma) cell; repeated cells are averaged and recorded.
fn average_repeats(
    input: &GonioInput,
    cd: &[f64],
    cs: &[f64],
    gs: &[f64],
    tol: f64,
) -> (Cells, Vec<Vec<Option<f64>>>, Vec<RepeatedReading>) {
    let mut cells: Cells = BTreeMap::new();
    for (r, &v) in input.readings.iter().zip(cd) {
        let key = (nearest(cs, c_mod(r.c_deg, tol)), nearest(gs, r.gamma_deg));
        cells.entry(key).or_default().push((v, r.line));
    }
    let mut grid: Vec<Vec<Option<f64>>> = vec![vec![None; gs.len()]; cs.len()];
    let mut repeats = Vec::new();
    for (&(i, j), vals) in &cells {
        let mean = vals.iter().map(|v| v.0).sum::<f64>() / vals.len() as f64;
        grid[i][j] = Some(mean);
        if vals.len() > 1 {
            let lo = vals.iter().map(|v| v.0).fold(f64::INFINITY, f64::min);
            let hi = vals.iter().map(|v| v.0).fold(f64::NEG_INFINITY, f64::max);
            repeats.push(RepeatedReading {
                c_deg: cs[i],
                gamma_deg: gs[j],
                count: vals.len(),
                mean_cd: mean,
                spread_cd: hi - lo,
                lines: vals.iter().map(|v| v.1).collect(),
            });
        }
    }
    (cells, grid, repeats)
}

/// One warning for the repeated angles, at the one whose readings spread most.
fn repeats_warning(repeats: &[RepeatedReading]) -> Option<Warning> {
    if let Some(worst) = repeats
        .iter()
        .max_by(|a, b| a.spread_cd.total_cmp(&b.spread_cd))
    {
        let pct = if worst.mean_cd > 0.0 {
            100.0 * worst.spread_cd / worst.mean_cd
        } else {
            0.0
        };
        return Some(Warning::at(
            Pos::new(worst.lines[0], 1),
            "repeated",
            format!(
                "{} angle(s) measured more than once, averaged; largest spread {} cd ({}% of \
                 their mean) at C{} gamma {} (lines {})",
                repeats.len(),
                crate::util::fixed(worst.spread_cd, 3),
                crate::util::fixed(pct, 2),
                crate::util::fixed(worst.c_deg, 2),
                crate::util::fixed(worst.gamma_deg, 2),
                lines_list(&worst.lines)
            ),
        ));
    }
    None
}

/// A warning per reading that lies outside the range of its neighbours.
fn outlier_warnings(
    grid: &[Vec<Option<f64>>],
    peak: f64,
    cells: &Cells,
    cs: &[f64],
    gs: &[f64],
) -> Vec<Warning> {
    let mut warnings = Vec::new();
    for (i, j, e) in find_outliers(grid, peak) {
        let line = cells[&(i, j)][0].1;
        warnings.push(Warning::at(
            Pos::new(line, 1),
            "outlier",
            format!(
                "reading at C{} gamma {} ({} cd) lies {} cd outside the range of its \
                 neighbours",
                crate::util::fixed(cs[i], 2),
                crate::util::fixed(gs[j], 2),
                crate::util::fixed(grid[i][j].unwrap_or(0.0), 3),
                crate::util::fixed(e, 3)
            ),
        ));
    }
    warnings
}

/// Fill unmeasured points: along gamma, else along C (cyclic). Returns the points filled.
fn fill_gaps(grid: &mut [Vec<Option<f64>>], cs: &[f64], gs: &[f64]) -> Vec<(f64, f64)> {
    let measured = grid.to_vec();
    let mut filled = Vec::new();
    for i in 0..cs.len() {
        for j in 0..gs.len() {
            if measured[i][j].is_some() {
                continue;
            }
            let value = fill_1d(gs, &measured[i], j, None).or_else(|| {
                let column: Vec<Option<f64>> = measured.iter().map(|row| row[j]).collect();
                fill_1d(cs, &column, i, Some(360.0))
            });
            grid[i][j] = value;
            filled.push((cs[i], gs[j]));
        }
    }
    filled
}

/// One warning naming how many grid points were filled, and the first.
fn gap_warning(filled: &[(f64, f64)], points: usize) -> Option<Warning> {
    if !filled.is_empty() {
        return Some(Warning::file(
            "gap",
            format!(
                "{} of {} grid points were not measured and were filled by linear \
                 interpolation (along gamma, else along C); first at C{} gamma {}",
                filled.len(),
                points,
                crate::util::fixed(filled[0].0, 2),
                crate::util::fixed(filled[0].1, 2)
            ),
        ));
    }
    None
}

/// The forced symmetry (refused when the planes measured do not cover its range), else the
/// first that folds the planes within the tolerance, else none.
fn symmetry_of(
    opt: &GonioOptions,
    cs: &[f64],
    rows: &[Vec<f64>],
    peak: f64,
) -> Result<(Symmetry, Folded), GonioError> {
    Ok(match opt.symmetry {
        Some(s) => {
            let folded = fold(s, cs, rows).ok_or_else(|| {
                let (lo, hi) = s.stored_range_deg();
                GonioError::Symmetry {
                    symmetry: s,
                    lo,
                    hi,
                    measured: list(cs),
                }
            })?;
            (s, folded)
        }
        None => {
            let limit = opt.symmetry_tolerance * peak;
            let candidates = [
                Symmetry::Rotational,
                Symmetry::Quadrant,
                Symmetry::C0C180,
                Symmetry::C90C270,
            ];
            let found = candidates
                .iter()
                .find_map(|&s| fold(s, cs, rows).filter(|f| f.2 <= limit).map(|f| (s, f)));
            match found {
                Some(x) => x,
                None => (
                    Symmetry::None,
                    fold(Symmetry::None, cs, rows).expect("no symmetry always folds"),
                ),
            }
        }
    })
}

/// What the log's header says about the luminaire: name, maker, lamp flux, opening.
fn luminaire_info(h: &LogHeader) -> LuminaireInfo {
    let (l, w, ht) = (h.luminous_length_m, h.luminous_width_m, h.luminous_height_m);
    let luminous_shape = if ht > 0.0 {
        LuminousShape::Box {
            length_m: l,
            width_m: w,
            height_m: ht,
        }
    } else if l > 0.0 || w > 0.0 {
        LuminousShape::Rectangle {
            length_m: l,
            width_m: w,
        }
    } else {
        LuminousShape::Point
    };
    let mut info = LuminaireInfo::named(&h.name);
    info.manufacturer = h.manufacturer.clone();
    info.lamp_flux_lm = h.lamp_flux_lm;
    info.luminous_shape = luminous_shape;
    info.keywords = h.keywords.clone();
    info.source = SourceFormat {
        format: "gonio".into(),
        version: "1".into(),
    };
    info
}
