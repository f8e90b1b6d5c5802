//! `Distribution`: intensities on a (C, gamma) grid plus the symmetry that completes them.

use serde::{Deserialize, Serialize};

use super::model::{direction_to_c_gamma, direction_to_gamma};
use super::{IntensityModel, LuminaireInfo, SourceDetails};

/// The symmetry that completes the stored C-planes to the full circle.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Symmetry {
    /// No symmetry: planes cover 0 up to (at most) 360.
    None,
    /// Rotational about the vertical axis: one plane (LDT Isym 1, IES single angle).
    Rotational,
    /// Symmetric about the C0-C180 plane: planes 0..180 (Isym 2).
    C0C180,
    /// Symmetric about the C90-C270 plane: planes 90..270 (Isym 3).
    C90C270,
    /// Symmetric about both planes: planes 0..90 (Isym 4).
    Quadrant,
}

impl Symmetry {
    /// The name used in user-facing text and on the command line: `none`, `rotational`,
    /// `c0-c180`, `c90-c270`, `quadrant` (not the Rust variant name).
    pub fn name(self) -> &'static str {
        match self {
            Symmetry::None => "none",
            Symmetry::Rotational => "rotational",
            Symmetry::C0C180 => "c0-c180",
            Symmetry::C90C270 => "c90-c270",
            Symmetry::Quadrant => "quadrant",
        }
    }

    /// The C range, in degrees, that the stored planes must cover.
    pub fn stored_range_deg(self) -> (f64, f64) {
        match self {
            Symmetry::None => (0.0, 360.0),
            Symmetry::Rotational => (0.0, 0.0),
            Symmetry::C0C180 => (0.0, 180.0),
            Symmetry::C90C270 => (90.0, 270.0),
            Symmetry::Quadrant => (0.0, 90.0),
        }
    }

    /// Map any C (degrees) to the equivalent C inside the stored range.
    pub fn fold_c_deg(self, c_deg: f64) -> f64 {
        // `+ 0.0` turns -0 into +0 (binary searches use total order); rem_euclid of a tiny
        // negative number rounds to 360 itself.
        let c = c_deg.rem_euclid(360.0) + 0.0;
        let c = if c >= 360.0 { 0.0 } else { c };
        match self {
            Symmetry::None => c,
            Symmetry::Rotational => 0.0,
            Symmetry::C0C180 => {
                if c > 180.0 {
                    360.0 - c
                } else {
                    c
                }
            }
            Symmetry::C90C270 => {
                if c < 90.0 {
                    180.0 - c
                } else if c > 270.0 {
                    540.0 - c
                } else {
                    c
                }
            }
            Symmetry::Quadrant => {
                let c = if c > 180.0 { 360.0 - c } else { c };
                if c > 90.0 { 180.0 - c } else { c }
            }
        }
    }
}

/// Why a grid cannot be a distribution.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum DistributionError {
    /// No planes or no gamma angles.
    #[error("a distribution needs at least one C-plane and one gamma angle")]
    Empty,
    /// Angles not strictly increasing, or out of range.
    #[error("{axis} angles must increase strictly and lie in {range}: {detail}")]
    BadAngles {
        /// `C` or `gamma`.
        axis: &'static str,
        /// The allowed range.
        range: &'static str,
        /// The offending value(s).
        detail: String,
    },
    /// Table shape does not match the angle counts.
    #[error(
        "expected {expected} intensities ({planes} planes x {gammas} gamma angles), found {found}"
    )]
    Shape {
        /// planes x gammas.
        expected: usize,
        /// Number of planes.
        planes: usize,
        /// Number of gamma angles.
        gammas: usize,
        /// What was given.
        found: usize,
    },
    /// NaN, infinite or negative intensity.
    #[error(
        "intensity at C {c_deg} gamma {gamma_deg} is {value}: intensities must be finite and not negative"
    )]
    BadIntensity {
        /// Plane.
        c_deg: f64,
        /// Gamma.
        gamma_deg: f64,
        /// The value.
        value: f64,
    },
    /// The planes do not fit the symmetry.
    #[error("C-planes {first}..{last} do not fit symmetry {} (which stores {lo}..{hi})", symmetry.name())]
    SymmetryRange {
        /// First plane.
        first: f64,
        /// Last plane.
        last: f64,
        /// Claimed symmetry.
        symmetry: Symmetry,
        /// Range start.
        lo: f64,
        /// Range end.
        hi: f64,
    },
}

/// A luminaire's intensity over the sphere in cd, as type C planes.
///
/// Valid by construction: angles strictly increasing, C inside the symmetry's stored range,
/// gamma in [0, 180], intensities finite and non-negative. Interpolation is bilinear in
/// (C, gamma): linear in gamma along the two neighbouring planes, then linear in C between
/// them (cyclic for a full circle). Outside the measured gamma range the intensity is 0.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Distribution {
    c_deg: Vec<f64>,
    gamma_deg: Vec<f64>,
    /// Row-major: `intensity_cd[plane * gamma_count + j]`.
    intensity_cd: Vec<f64>,
    symmetry: Symmetry,
    info: LuminaireInfo,
    /// What the source file said beyond the intensities (type, tilt, header values).
    #[serde(default)]
    details: SourceDetails,
}

fn strictly_increasing(v: &[f64]) -> Option<usize> {
    v.windows(2)
        .position(|w| w[1].partial_cmp(&w[0]) != Some(std::cmp::Ordering::Greater))
}

impl Distribution {
    /// Build from stored planes. `intensity_cd` is row-major, one row of `gamma_deg.len()`
    /// values per plane.
    pub fn new(
        c_deg: Vec<f64>,
        gamma_deg: Vec<f64>,
        intensity_cd: Vec<f64>,
        symmetry: Symmetry,
        info: LuminaireInfo,
    ) -> Result<Self, DistributionError> {
        if c_deg.is_empty() || gamma_deg.is_empty() {
            return Err(DistributionError::Empty);
        }
        if let Some(i) = strictly_increasing(&gamma_deg)
            .or_else(|| gamma_deg.iter().position(|g| !(0.0..=180.0).contains(g)))
        {
            return Err(DistributionError::BadAngles {
                axis: "gamma",
                range: "[0, 180]",
                detail: format!("{} at index {i}", gamma_deg[i]),
            });
        }
        if let Some(i) = strictly_increasing(&c_deg) {
            return Err(DistributionError::BadAngles {
                axis: "C",
                range: "the symmetry's range",
                detail: format!("{} then {}", c_deg[i], c_deg[i + 1]),
            });
        }
        let (lo, hi) = symmetry.stored_range_deg();
        let first = c_deg[0];
        let last = *c_deg.last().unwrap_or(&first);
        let fits = match symmetry {
            Symmetry::Rotational => c_deg.len() == 1,
            Symmetry::None => first >= 0.0 && last <= 360.0,
            _ => first == lo && last == hi,
        };
        if !fits {
            return Err(DistributionError::SymmetryRange {
                first,
                last,
                symmetry,
                lo,
                hi,
            });
        }
        let expected = c_deg.len() * gamma_deg.len();
        if intensity_cd.len() != expected {
            return Err(DistributionError::Shape {
                expected,
                planes: c_deg.len(),
                gammas: gamma_deg.len(),
                found: intensity_cd.len(),
            });
        }
        if let Some(k) = intensity_cd.iter().position(|v| !v.is_finite() || *v < 0.0) {
            return Err(DistributionError::BadIntensity {
                c_deg: c_deg[k / gamma_deg.len()],
                gamma_deg: gamma_deg[k % gamma_deg.len()],
                value: intensity_cd[k],
            });
        }
        Ok(Distribution {
            c_deg,
            gamma_deg,
            intensity_cd,
            symmetry,
            info,
            details: SourceDetails::default(),
        })
    }

    /// The TILT factor at a luminaire tilt (1 without TILT data; [`super::Tilt::factor_at`]).
    pub fn tilt_factor_at(&self, tilt_deg: f64) -> f64 {
        self.details()
            .tilt
            .as_ref()
            .map_or(1.0, |t| t.factor_at(tilt_deg))
    }

    /// The same distribution with source details attached.
    pub fn with_details(mut self, details: SourceDetails) -> Self {
        self.details = details;
        self
    }

    /// What the source file said beyond the intensities.
    pub fn details(&self) -> &SourceDetails {
        &self.details
    }

    /// Check the invariants again, for a value that did not come through [`Distribution::new`]
    /// (one deserialised from a JSON dump).
    pub fn revalidate(self) -> Result<Self, DistributionError> {
        let details = self.details;
        Distribution::new(
            self.c_deg,
            self.gamma_deg,
            self.intensity_cd,
            self.symmetry,
            self.info,
        )
        .map(|d| d.with_details(details))
    }

    /// Stored C-planes, degrees.
    pub fn c_deg(&self) -> &[f64] {
        &self.c_deg
    }
    /// Gamma angles, degrees.
    pub fn gamma_deg(&self) -> &[f64] {
        &self.gamma_deg
    }
    /// The symmetry completing the stored planes.
    pub fn symmetry(&self) -> Symmetry {
        self.symmetry
    }
    /// Intensities of stored plane `i`, one per gamma angle, cd.
    pub fn plane_cd(&self, i: usize) -> &[f64] {
        let n = self.gamma_deg.len();
        &self.intensity_cd[i * n..(i + 1) * n]
    }
    /// All stored intensities, row-major by plane, cd.
    pub fn intensities_cd(&self) -> &[f64] {
        &self.intensity_cd
    }
    /// Header data.
    pub fn luminaire(&self) -> &LuminaireInfo {
        &self.info
    }
    /// Header data, for changes that do not touch the intensities.
    pub fn luminaire_mut(&mut self) -> &mut LuminaireInfo {
        &mut self.info
    }
    /// The largest stored intensity, cd.
    pub fn max_stored_cd(&self) -> f64 {
        self.intensity_cd.iter().cloned().fold(0.0, f64::max)
    }

    /// Intensity along stored plane `i` at `gamma_deg`, linear in gamma, 0 outside.
    pub fn plane_intensity_cd(&self, i: usize, gamma_deg: f64) -> f64 {
        let gamma_deg = gamma_deg + 0.0;
        if !gamma_deg.is_finite() {
            return 0.0;
        }
        let g = &self.gamma_deg;
        let row = self.plane_cd(i);
        let n = g.len();
        if n == 1 {
            return if (gamma_deg - g[0]).abs() < 1e-9 {
                row[0]
            } else {
                0.0
            };
        }
        if gamma_deg < g[0] || gamma_deg > g[n - 1] {
            return 0.0;
        }
        let j = match locate(g, gamma_deg) {
            Ok(j) => return row[j],
            Err(j) => j, // g[j-1] < gamma < g[j]
        };
        let t = (gamma_deg - g[j - 1]) / (g[j] - g[j - 1]);
        row[j - 1] + t * (row[j] - row[j - 1])
    }

    /// The full circle of planes this distribution implies, as (C in degrees, intensities)
    /// pairs covering [0, 360] (both ends present), expanded from the symmetry.
    pub fn expanded_planes(&self) -> Vec<(f64, Vec<f64>)> {
        let mut cs: Vec<f64> = Vec::new();
        match self.symmetry {
            Symmetry::Rotational => cs.extend([0.0, 360.0]),
            Symmetry::None => {
                cs.extend(self.c_deg.iter().copied());
                if cs[0] > 0.0 {
                    cs.insert(0, 0.0);
                }
                if *cs.last().unwrap_or(&0.0) < 360.0 {
                    cs.push(360.0);
                }
            }
            _ => {
                for k in 0..4 {
                    for &c in &self.c_deg {
                        for cand in [
                            c + 90.0 * k as f64,
                            360.0 - c,
                            180.0 - c,
                            180.0 + c,
                            540.0 - c,
                        ] {
                            let x = cand.rem_euclid(360.0);
                            if (self.symmetry.fold_c_deg(x) - c).abs() < 1e-9 {
                                cs.push(x);
                            }
                        }
                    }
                }
                cs.push(360.0);
                cs.sort_by(|a, b| a.total_cmp(b));
                cs.dedup_by(|a, b| (*a - *b).abs() < 1e-9);
            }
        }
        cs.into_iter()
            .map(|c| {
                let row = self
                    .gamma_deg
                    .iter()
                    .map(|&g| self.intensity_cd(c, g))
                    .collect();
                (c, row)
            })
            .collect()
    }
}

impl IntensityModel for Distribution {
    fn intensity_cd(&self, c_deg: f64, gamma_deg: f64) -> f64 {
        if !c_deg.is_finite() || !gamma_deg.is_finite() {
            return 0.0;
        }
        let c = self.symmetry.fold_c_deg(c_deg);
        let cs = &self.c_deg;
        let n = cs.len();
        if n == 1 {
            return self.plane_intensity_cd(0, gamma_deg);
        }
        // Find the bracketing planes; for a full circle, wrap from the last plane to the first.
        let (i0, i1, t) = match locate(cs, c) {
            Ok(i) => (i, i, 0.0),
            Err(_) if c < cs[0] || c > cs[n - 1] => {
                if self.symmetry == Symmetry::None {
                    let span = cs[0] + 360.0 - cs[n - 1];
                    let d = if c > cs[n - 1] {
                        c - cs[n - 1]
                    } else {
                        c + 360.0 - cs[n - 1]
                    };
                    (n - 1, 0, if span > 0.0 { d / span } else { 0.0 })
                } else {
                    let i = if c < cs[0] { 0 } else { n - 1 };
                    (i, i, 0.0)
                }
            }
            Err(i) => (i - 1, i, (c - cs[i - 1]) / (cs[i] - cs[i - 1])),
        };
        let a = self.plane_intensity_cd(i0, gamma_deg);
        if i0 == i1 || t == 0.0 {
            return a;
        }
        let b = self.plane_intensity_cd(i1, gamma_deg);
        a + t * (b - a)
    }
    fn info(&self) -> &LuminaireInfo {
        &self.info
    }
    fn intensity_toward_cd(&self, x: f64, y: f64, z: f64) -> f64 {
        // One plane (rotational symmetry): C plays no part, as in `intensity_cd`.
        if self.c_deg.len() == 1 {
            return self.plane_intensity_cd(0, direction_to_gamma(x, y, z));
        }
        let (c, g) = direction_to_c_gamma(x, y, z);
        self.intensity_cd(c, g)
    }
}

/// Where `x` falls in the strictly increasing `v`, as `v.binary_search_by(total_cmp)`
/// answers, found first near where an even spacing puts it: most files step their
/// angles evenly, and the guess or a neighbour of it is then the answer.
fn locate(v: &[f64], x: f64) -> Result<usize, usize> {
    use std::cmp::Ordering::{Equal, Less};
    let n = v.len();
    if n >= 2 {
        let guess = (x - v[0]) / (v[n - 1] - v[0]) * (n - 1) as f64;
        if guess >= 0.0 && guess.is_finite() {
            let j = (guess as usize).min(n - 2);
            for k in [j, j.saturating_sub(1), (j + 1).min(n - 2)] {
                match (v[k].total_cmp(&x), x.total_cmp(&v[k + 1])) {
                    (Equal, _) => return Ok(k),
                    (Less, Equal) => return Ok(k + 1),
                    (Less, Less) => return Err(k + 1),
                    _ => {}
                }
            }
        }
    }
    v.binary_search_by(|y| y.total_cmp(&x))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn dist(c: Vec<f64>, g: Vec<f64>, v: Vec<f64>, s: Symmetry) -> Distribution {
        Distribution::new(c, g, v, s, LuminaireInfo::named("t")).unwrap()
    }

    #[test]
    fn quadrant_folds_into_0_90() {
        let d = dist(
            vec![0.0, 90.0],
            vec![0.0, 90.0],
            vec![100.0, 50.0, 200.0, 10.0],
            Symmetry::Quadrant,
        );
        assert_eq!(d.intensity_cd(0.0, 0.0), 100.0);
        assert_eq!(d.intensity_cd(180.0, 90.0), 50.0);
        assert_eq!(d.intensity_cd(270.0, 90.0), 10.0);
        assert_eq!(d.intensity_cd(45.0, 0.0), 150.0);
        assert_eq!(d.intensity_cd(135.0, 0.0), 150.0);
    }

    #[test]
    fn c90_c270_mirror() {
        let d = dist(
            vec![90.0, 180.0, 270.0],
            vec![0.0],
            vec![1.0, 2.0, 3.0],
            Symmetry::C90C270,
        );
        assert_eq!(d.intensity_cd(0.0, 0.0), 2.0);
        assert_eq!(d.intensity_cd(300.0, 0.0), d.intensity_cd(240.0, 0.0));
    }

    #[test]
    fn full_circle_wraps_when_360_is_missing() {
        let d = dist(
            vec![0.0, 90.0, 180.0, 270.0],
            vec![0.0],
            vec![4.0, 1.0, 2.0, 3.0],
            Symmetry::None,
        );
        assert!((d.intensity_cd(315.0, 0.0) - 3.5).abs() < 1e-12);
        assert!((d.intensity_cd(-45.0, 0.0) - 3.5).abs() < 1e-12);
    }

    #[test]
    fn gamma_outside_range_is_dark() {
        let d = dist(
            vec![0.0],
            vec![0.0, 90.0],
            vec![10.0, 0.0],
            Symmetry::Rotational,
        );
        assert_eq!(d.intensity_cd(0.0, 120.0), 0.0);
        assert_eq!(d.intensity_cd(33.0, 45.0), 5.0);
    }

    #[test]
    fn expansion_covers_the_circle() {
        let d = dist(
            vec![0.0, 45.0, 90.0],
            vec![0.0],
            vec![1.0, 2.0, 3.0],
            Symmetry::Quadrant,
        );
        let cs: Vec<f64> = d.expanded_planes().iter().map(|p| p.0).collect();
        assert_eq!(
            cs,
            vec![0.0, 45.0, 90.0, 135.0, 180.0, 225.0, 270.0, 315.0, 360.0]
        );
    }

    #[test]
    fn negative_zero_and_nan_do_not_panic() {
        let d = dist(
            vec![0.0, 90.0, 180.0],
            vec![0.0, 90.0],
            vec![1.0, 2.0, 3.0, 4.0, 5.0, 6.0],
            Symmetry::C0C180,
        );
        assert_eq!(d.intensity_cd(-0.0, -0.0), 1.0);
        assert_eq!(d.intensity_cd(-1e-18, 0.0), 1.0);
        assert_eq!(d.intensity_cd(f64::NAN, 0.0), 0.0);
        assert_eq!(d.intensity_cd(0.0, f64::NAN), 0.0);
    }

    /// `locate` answers as the binary search does, on even and uneven angle lists, at the
    /// angles themselves, between them, outside them and at -0.0.
    #[test]
    fn locate_agrees_with_binary_search() {
        let lists: Vec<Vec<f64>> = vec![
            (0..37).map(|k| 5.0 * k as f64).collect(),
            vec![0.0, 0.5, 1.0, 2.5, 5.0, 10.0, 30.0, 60.0, 90.0],
            vec![-0.0, 90.0],
            vec![0.0, 1e-9, 180.0],
            (0..73)
                .map(|k| 2.5 * k as f64)
                .chain([181.0, 200.0])
                .collect(),
        ];
        for v in &lists {
            let mut xs: Vec<f64> = v.clone();
            xs.extend(v.windows(2).map(|w| 0.5 * (w[0] + w[1])));
            xs.extend([-1.0, -0.0, 0.0, 1e-300, 179.999999, 180.0, 361.0]);
            xs.extend(v.iter().map(|g| g.next_up()));
            for &x in &xs {
                let want = v.binary_search_by(|y| y.total_cmp(&x));
                assert_eq!(locate(v, x), want, "{x} in {v:?}");
            }
        }
    }

    /// The C-free lookup of a one-plane distribution gives the bits of the (C, gamma) one.
    #[test]
    fn rotational_lookup_skips_c_and_keeps_the_bits() {
        let g: Vec<f64> = (0..37).map(|k| 5.0 * k as f64).collect();
        let v: Vec<f64> = g
            .iter()
            .map(|x| 1000.0 * (x.to_radians().cos()).max(0.0) + x)
            .collect();
        let d = dist(vec![0.0], g, v, Symmetry::Rotational);
        let mut z = 0x1234_5678_9abc_def0u64;
        let mut next = || {
            z ^= z << 13;
            z ^= z >> 7;
            z ^= z << 17;
            (z >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
        };
        for _ in 0..10_000 {
            let (x, y, w) = (next(), next(), next());
            let (c, gamma) = direction_to_c_gamma(x, y, w);
            let want = d.intensity_cd(c, gamma);
            assert_eq!(d.intensity_toward_cd(x, y, w).to_bits(), want.to_bits());
        }
        for (x, y, w) in [
            (0.0, 0.0, -1.0),
            (0.0, 0.0, 1.0),
            (0.0, 0.0, 0.0),
            (1.0, 0.0, 0.0),
        ] {
            let (c, gamma) = direction_to_c_gamma(x, y, w);
            assert_eq!(d.intensity_toward_cd(x, y, w), d.intensity_cd(c, gamma));
        }
    }
}
