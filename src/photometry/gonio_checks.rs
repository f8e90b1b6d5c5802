//! Checks of a goniophotometer log that the grid alone does not make: one direction read
//! differently on several planes, a symmetry forced on planes that disagree, and a log
//! too small to be a distribution.

use candela_formats::{Pos, Warning};

use super::Symmetry;
use super::from_gonio::GonioError;
use crate::util::fixed;

/// A log needs two gamma angles: with one, the intensities have no extent in gamma and
/// the flux integral would describe a luminaire nobody measured.
pub fn enough_gamma_angles(gammas_deg: &[f64], first_line: u32) -> Result<(), GonioError> {
    if gammas_deg.len() >= 2 {
        return Ok(());
    }
    Err(GonioError::Reading {
        line: first_line,
        message: format!(
            "the log reads only gamma {} deg: a distribution needs at least two gamma angles",
            gammas_deg.first().map(|g| fixed(*g, 2)).unwrap_or_default()
        ),
    })
}

/// The readings at one pole: its gamma, and per plane that measured it (C, cd, line).
pub type PoleReadings = (f64, Vec<(f64, f64, u32)>);

/// The nadir (gamma 0) and the zenith (gamma 180) are one direction each, whatever the
/// C-plane: readings there that differ between planes by more than `tolerance` of the
/// peak point at a moved luminaire or a drifting meter. `pole_readings` are, per pole
/// measured on two or more planes, (gamma, [(C, cd, line)]).
pub fn pole_agreement(
    pole_readings: &[PoleReadings],
    peak_cd: f64,
    tolerance: f64,
) -> Vec<Warning> {
    let mut out = Vec::new();
    for (gamma, readings) in pole_readings {
        if readings.len() < 2 {
            continue;
        }
        // The first plane of the lowest and of the highest reading (in C order).
        let lo = readings.iter().reduce(|a, b| if b.1 < a.1 { b } else { a });
        let hi = readings.iter().reduce(|a, b| if b.1 > a.1 { b } else { a });
        let (Some(lo), Some(hi)) = (lo, hi) else {
            continue;
        };
        let spread = hi.1 - lo.1;
        if spread <= tolerance * peak_cd {
            continue;
        }
        let pole = if *gamma < 90.0 { "nadir" } else { "zenith" };
        out.push(Warning::at(
            Pos::new(hi.2, 1),
            "pole-mismatch",
            format!(
                "the {pole} (gamma {}) is one direction, but its readings differ between \
                 C-planes by {} cd ({} % of the larger): C{} reads {} cd, C{} reads {} cd",
                fixed(*gamma, 0),
                fixed(spread, 3),
                fixed(100.0 * spread / hi.1, 1),
                fixed(hi.0, 2),
                fixed(hi.1, 3),
                fixed(lo.0, 2),
                fixed(lo.1, 3)
            ),
        ));
    }
    out
}

/// A forced symmetry averages mirror-image planes whatever they read; say how far apart
/// they were when that is more than `tolerance` of the peak (detection would have
/// refused the symmetry).
pub fn forced_symmetry(
    symmetry: Symmetry,
    deviation_cd: f64,
    peak_cd: f64,
    tolerance: f64,
) -> Option<Warning> {
    (peak_cd > 0.0 && deviation_cd > tolerance * peak_cd).then(|| {
        Warning::file(
            "symmetry-forced",
            format!(
                "symmetry {} was forced, but mirror-image planes differ by up to {} cd ({} % \
                 of the peak; detection allows {} %): they were averaged",
                symmetry.name(),
                fixed(deviation_cd, 3),
                fixed(100.0 * deviation_cd / peak_cd, 1),
                fixed(100.0 * tolerance, 1)
            ),
        )
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_pole_read_alike_on_every_plane_passes_and_a_30_percent_spread_warns() {
        let alike = [(0.0, vec![(0.0, 1000.0, 2), (90.0, 1010.0, 9)])];
        assert!(pole_agreement(&alike, 1000.0, 0.02).is_empty());
        let apart = [(0.0, vec![(0.0, 1000.0, 2), (90.0, 700.0, 9)])];
        let w = pole_agreement(&apart, 1000.0, 0.02);
        assert_eq!(w.len(), 1);
        assert_eq!(w[0].pos, Some(Pos::new(2, 1)));
        assert!(
            w[0].message
                .contains("by 300.000 cd (30.0 % of the larger)")
        );
    }

    #[test]
    fn forced_symmetry_warns_only_beyond_the_detection_tolerance() {
        assert!(forced_symmetry(Symmetry::Quadrant, 10.0, 1000.0, 0.02).is_none());
        let w = forced_symmetry(Symmetry::Quadrant, 500.0, 1000.0, 0.02).unwrap();
        assert!(w.message.contains("up to 500.000 cd (50.0 % of the peak"));
    }
}
