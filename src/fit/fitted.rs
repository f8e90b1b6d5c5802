//! `FittedDistribution`: per C-plane polynomials that answer the same queries as a
//! [`Distribution`].

use super::basis::Domain;
use super::flux;
use super::piecewise::Piece;
use crate::photometry::{Distribution, IntensityModel, LuminaireInfo, SourceDetails, Symmetry};

/// The fit of one plane's curve: contiguous polynomial pieces from the first to the last
/// measured angle ([`super::piecewise`]).
#[derive(Debug, Clone, PartialEq)]
pub struct PlaneFit {
    /// The plane, degrees.
    pub c_deg: f64,
    /// The pieces, gamma increasing, each starting where the previous ends.
    pub pieces: Vec<Piece>,
    /// Highest degree of the pieces.
    pub degree: usize,
    /// RMS error over the plane's samples, cd.
    pub rms_cd: f64,
    /// Largest absolute error over the plane's samples, cd.
    pub max_cd: f64,
    /// The plane's largest measured intensity, cd.
    pub peak_cd: f64,
    /// Largest condition number of the pieces' design matrices.
    pub condition: f64,
    /// Wall time of the fit, seconds (never written unless asked: it breaks determinism).
    pub seconds: f64,
}

impl PlaneFit {
    /// A plane fit from its pieces (errors and time still 0).
    pub fn new(c_deg: f64, pieces: Vec<Piece>, peak_cd: f64) -> Self {
        let degree = pieces.iter().map(|p| p.degree).max().unwrap_or(0);
        let condition = pieces.iter().map(|p| p.condition).fold(1.0, f64::max);
        PlaneFit {
            c_deg,
            pieces,
            degree,
            rms_cd: 0.0,
            max_cd: 0.0,
            peak_cd,
            condition,
            seconds: 0.0,
        }
    }

    /// The gamma range the pieces cover.
    pub fn domain(&self) -> Domain {
        match (self.pieces.first(), self.pieces.last()) {
            (Some(a), Some(b)) => Domain {
                lo_deg: a.domain.lo_deg,
                hi_deg: b.domain.hi_deg,
            },
            _ => Domain {
                lo_deg: 0.0,
                hi_deg: 0.0,
            },
        }
    }

    /// The fitted intensity at `gamma_deg`: the piece's polynomial clamped at 0, and 0
    /// outside the measured range.
    pub fn intensity_cd(&self, gamma_deg: f64) -> f64 {
        let d = self.domain();
        if self.pieces.is_empty() || !d.contains(gamma_deg) {
            return 0.0;
        }
        let i = self
            .pieces
            .partition_point(|p| p.domain.lo_deg <= gamma_deg)
            .max(1)
            - 1;
        let v = self.pieces[i].raw_cd(gamma_deg);
        if v > 0.0 && v.is_finite() { v } else { 0.0 }
    }

    /// (RMS, max) absolute error in cd of the fit against samples.
    pub fn errors_cd(&self, gamma_deg: &[f64], cd: &[f64]) -> (f64, f64) {
        let mut sum = 0.0;
        let mut max: f64 = 0.0;
        for (&g, &v) in gamma_deg.iter().zip(cd) {
            let e = (self.intensity_cd(g) - v).abs();
            sum += e * e;
            max = max.max(e);
        }
        let n = gamma_deg.len().max(1) as f64;
        ((sum / n).sqrt(), max)
    }
}

/// A distribution given by fitted polynomials, one per stored C-plane, with the same
/// symmetry folding and the same linear interpolation in C as [`Distribution`].
#[derive(Debug, Clone, PartialEq)]
pub struct FittedDistribution {
    planes: Vec<PlaneFit>,
    symmetry: Symmetry,
    info: LuminaireInfo,
    /// What the source file said beyond the intensities (for writing it back).
    details: SourceDetails,
    /// The original angle grid, for writing the fit back as a table.
    grid_c_deg: Vec<f64>,
    grid_gamma_deg: Vec<f64>,
    /// The full circle of planes the grid implies, 0..=360 (for flux).
    full_c_deg: Vec<f64>,
    /// The data's largest intensity, cd.
    max_cd: f64,
    /// Flux of the data, lm (same quadrature as the fit's).
    flux_data_lm: f64,
}

impl FittedDistribution {
    /// Wrap plane fits of `source`'s planes (a subset is allowed; C increasing).
    pub fn new(source: &Distribution, planes: Vec<PlaneFit>) -> Self {
        let full_c_deg: Vec<f64> = source.expanded_planes().iter().map(|p| p.0).collect();
        let flux_data_lm = flux::flux_lm(source, &full_c_deg, source.gamma_deg());
        FittedDistribution {
            planes,
            symmetry: source.symmetry(),
            info: source.luminaire().clone(),
            details: source.details().clone(),
            grid_c_deg: source.c_deg().to_vec(),
            grid_gamma_deg: source.gamma_deg().to_vec(),
            full_c_deg,
            max_cd: source.max_stored_cd(),
            flux_data_lm,
        }
    }

    /// Rebuild from stored parts (fit.json). The caller has validated them.
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn from_parts(
        planes: Vec<PlaneFit>,
        symmetry: Symmetry,
        info: LuminaireInfo,
        details: SourceDetails,
        grid_c_deg: Vec<f64>,
        grid_gamma_deg: Vec<f64>,
        full_c_deg: Vec<f64>,
        max_cd: f64,
        flux_data_lm: f64,
    ) -> Self {
        FittedDistribution {
            planes,
            symmetry,
            info,
            details,
            grid_c_deg,
            grid_gamma_deg,
            full_c_deg,
            max_cd,
            flux_data_lm,
        }
    }

    /// The plane fits, C increasing.
    pub fn planes(&self) -> &[PlaneFit] {
        &self.planes
    }
    /// The symmetry completing the planes.
    pub fn symmetry(&self) -> Symmetry {
        self.symmetry
    }
    /// What the source file said beyond the intensities.
    pub fn details(&self) -> &SourceDetails {
        &self.details
    }
    /// The original C-planes, degrees.
    pub fn grid_c_deg(&self) -> &[f64] {
        &self.grid_c_deg
    }
    /// The original gamma angles, degrees.
    pub fn grid_gamma_deg(&self) -> &[f64] {
        &self.grid_gamma_deg
    }
    /// The full circle of planes, 0..=360, degrees.
    pub fn full_c_deg(&self) -> &[f64] {
        &self.full_c_deg
    }
    /// The data's largest intensity, cd.
    pub fn max_cd(&self) -> f64 {
        self.max_cd
    }
    /// The data's flux, lm.
    pub fn flux_data_lm(&self) -> f64 {
        self.flux_data_lm
    }
    /// The fit's flux, lm, by the same rule as [`Self::flux_data_lm`].
    pub fn flux_fit_lm(&self) -> f64 {
        flux::flux_lm(self, &self.full_c_deg, &self.grid_gamma_deg)
    }

    /// The fit sampled on the original grid at the planes that were fitted, as a
    /// [`Distribution`] (what `convert` writes). With a subset of planes the symmetry may no
    /// longer fit; then the original planes are all sampled by interpolation.
    pub fn to_distribution(&self) -> Distribution {
        let gammas = &self.grid_gamma_deg;
        let mut values = Vec::with_capacity(self.grid_c_deg.len() * gammas.len());
        for &c in &self.grid_c_deg {
            for &g in gammas {
                values.push(self.intensity_cd(c, g));
            }
        }
        let mut info = self.info.clone();
        info.source = crate::photometry::SourceFormat {
            format: "fit".into(),
            version: "1".into(),
        };
        // The grid and symmetry came from a valid Distribution and the values are finite
        // and clamped at 0, so this cannot fail; fall back to a single dark plane if it did.
        Distribution::new(
            self.grid_c_deg.clone(),
            gammas.clone(),
            values,
            self.symmetry,
            info.clone(),
        )
        .map(|d| d.with_details(self.details.clone()))
        .unwrap_or_else(|_| {
            Distribution::new(vec![0.0], vec![0.0], vec![0.0], Symmetry::Rotational, info)
                .expect("one dark plane is valid")
        })
    }

    /// Bracketing planes and weight for a folded C, as [`Distribution`] does it.
    fn bracket(&self, c: f64) -> (usize, usize, f64) {
        let n = self.planes.len();
        let cs = |i: usize| self.planes[i].c_deg;
        if n == 1 {
            return (0, 0, 0.0);
        }
        if c <= cs(0) || c >= cs(n - 1) {
            if self.symmetry == Symmetry::None {
                let span = cs(0) + 360.0 - cs(n - 1);
                if c == cs(0) {
                    return (0, 0, 0.0);
                }
                if c == cs(n - 1) {
                    return (n - 1, n - 1, 0.0);
                }
                let d = if c > cs(n - 1) {
                    c - cs(n - 1)
                } else {
                    c + 360.0 - cs(n - 1)
                };
                return (n - 1, 0, if span > 0.0 { d / span } else { 0.0 });
            }
            let i = if c <= cs(0) { 0 } else { n - 1 };
            return (i, i, 0.0);
        }
        let i = self.planes.partition_point(|p| p.c_deg <= c);
        // cs(i-1) <= c < cs(i)
        let t = (c - cs(i - 1)) / (cs(i) - cs(i - 1));
        (i - 1, i, t)
    }
}

impl IntensityModel for FittedDistribution {
    fn intensity_cd(&self, c_deg: f64, gamma_deg: f64) -> f64 {
        if self.planes.is_empty() {
            return 0.0;
        }
        let c = self.symmetry.fold_c_deg(c_deg);
        let (i0, i1, t) = self.bracket(c);
        let a = self.planes[i0].intensity_cd(gamma_deg);
        if i0 == i1 || t == 0.0 {
            return a;
        }
        let b = self.planes[i1].intensity_cd(gamma_deg);
        a + t * (b - a)
    }
    fn info(&self) -> &LuminaireInfo {
        &self.info
    }
}
