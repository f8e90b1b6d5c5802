//! Least-squares polynomial fits of intensity curves, one per C-plane.
//!
//! Each plane's curve I(gamma) is fitted as sum_k c_k P_k(x), with P_k the Legendre
//! polynomials and x the gamma range scaled to [-1, 1] ([`basis`]), solved by thin QR
//! ([`lsq`]), with the degree fixed or chosen by generalised cross-validation
//! ([`select`]). The result is a [`FittedDistribution`] ([`fitted`]), which answers the
//! same queries as the measured [`Distribution`] and is written as fit.json ([`json`]).
//!
//! Two choices shape what a fit returns:
//! - **Clamped, not constrained.** A polynomial can dip below 0 cd next to a steep edge;
//!   evaluation clamps it to 0 (errors are measured after clamping). A non-negativity
//!   constrained solve would cost an iterative NNLS per plane for the same visible result.
//! - **Piecewise where one polynomial rings** ([`piecewise`]): zero pieces on dark tails,
//!   straight pieces across gaps in the angle grid, and (auto) a split at the worst sample
//!   when that halves the held-out error, as at the cut-off of a road optic. Smooth curves
//!   get one polynomial.

pub mod basis;
pub mod fitted;
pub mod flux;
pub mod json;
pub mod lsq;
pub mod piecewise;
pub mod select;

use std::time::Instant;

use crate::photometry::Distribution;
pub use basis::Domain;
pub use fitted::{FittedDistribution, PlaneFit};
pub use piecewise::Piece;

/// Intensities at or below this fraction of a curve's peak count as dark when trimming
/// dark tails (far below what any file stores: 1e-9 of 100 000 cd is 0.1 mcd).
pub const DARK: f64 = 1e-9;

/// The polynomial degree to fit.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DegreeChoice {
    /// This degree on every plane.
    Fixed(usize),
    /// Chosen per plane by held-out error ([`select`]).
    Auto,
}

/// How to fit.
#[derive(Debug, Clone, PartialEq)]
pub struct FitOptions {
    /// Fixed degree or auto.
    pub degree: DegreeChoice,
    /// Highest degree `auto` considers.
    pub max_auto_degree: usize,
    /// Fit only the lit range of a curve with dark tails (see the module docs).
    pub trim_dark_tails: bool,
}

impl Default for FitOptions {
    fn default() -> Self {
        FitOptions {
            degree: DegreeChoice::Auto,
            max_auto_degree: 60,
            trim_dark_tails: true,
        }
    }
}

/// Why a curve cannot be fitted.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum FitError {
    /// No samples at all.
    #[error("plane C{c_deg}: no samples to fit")]
    Empty {
        /// The plane.
        c_deg: f64,
    },
    /// Mismatched inputs.
    #[error("plane C{c_deg}: {angles} angles but {values} intensities")]
    Length {
        /// The plane.
        c_deg: f64,
        /// Angles given.
        angles: usize,
        /// Values given.
        values: usize,
    },
    /// NaN or infinite angle or intensity.
    #[error("plane C{c_deg}: sample {index} (gamma {gamma_deg}) is {value}, not a finite number")]
    NonFinite {
        /// The plane.
        c_deg: f64,
        /// Sample index.
        index: usize,
        /// Its angle.
        gamma_deg: f64,
        /// The offending value.
        value: f64,
    },
    /// Fewer distinct angles than coefficients.
    #[error(
        "plane C{c_deg}: {distinct} distinct gamma angle(s) cannot determine a degree-{degree} \
         polynomial (it needs {needed}); lower --degree or use auto"
    )]
    TooFewPoints {
        /// The plane.
        c_deg: f64,
        /// Distinct angles available.
        distinct: usize,
        /// Requested degree.
        degree: usize,
        /// degree + 1.
        needed: usize,
    },
    /// `--planes` named a plane the file does not store.
    #[error("no stored C-plane at {c_deg} degrees (stored: {stored})")]
    NoSuchPlane {
        /// Requested plane.
        c_deg: f64,
        /// The stored planes, listed.
        stored: String,
    },
}

/// Something about a fit worth telling the user; the fit is still usable.
#[derive(Debug, Clone, PartialEq)]
pub struct FitWarning {
    /// The plane, degrees.
    pub c_deg: f64,
    /// What happened.
    pub message: String,
}

/// A fitted curve and what fitting it said.
#[derive(Debug, Clone)]
pub struct CurveFit {
    /// The fit.
    pub fit: PlaneFit,
    /// Warnings.
    pub warnings: Vec<FitWarning>,
}

/// Number of distinct values in a sorted slice.
fn distinct_sorted(v: &[f64]) -> usize {
    if v.is_empty() {
        return 0;
    }
    1 + v.windows(2).filter(|w| w[1] != w[0]).count()
}

/// Fit one curve: `cd[i]` at `gamma_deg[i]` (any order; duplicates allowed and averaged by
/// the least squares itself). `c_deg` only labels messages and the result.
pub fn fit_curve(
    c_deg: f64,
    gamma_deg: &[f64],
    cd: &[f64],
    opt: &FitOptions,
) -> Result<CurveFit, FitError> {
    let start = Instant::now();
    if gamma_deg.len() != cd.len() {
        return Err(FitError::Length {
            c_deg,
            angles: gamma_deg.len(),
            values: cd.len(),
        });
    }
    if gamma_deg.is_empty() {
        return Err(FitError::Empty { c_deg });
    }
    for (index, (&g, &v)) in gamma_deg.iter().zip(cd).enumerate() {
        for value in [g, v] {
            if !value.is_finite() {
                return Err(FitError::NonFinite {
                    c_deg,
                    index,
                    gamma_deg: g,
                    value,
                });
            }
        }
    }
    let mut warnings = Vec::new();
    let mut pairs: Vec<(f64, f64)> = gamma_deg.iter().copied().zip(cd.iter().copied()).collect();
    pairs.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.total_cmp(&b.1)));
    let angles: Vec<f64> = pairs.iter().map(|p| p.0).collect();
    let distinct = distinct_sorted(&angles);
    if distinct < pairs.len() {
        warnings.push(FitWarning {
            c_deg,
            message: format!(
                "{} repeated gamma angle(s); their values are averaged by the least squares",
                pairs.len() - distinct
            ),
        });
    }
    if let DegreeChoice::Fixed(degree) = opt.degree
        && distinct < degree + 1
    {
        return Err(FitError::TooFewPoints {
            c_deg,
            distinct,
            degree,
            needed: degree + 1,
        });
    }
    let peak_cd = pairs.iter().map(|p| p.1).fold(0.0, f64::max);
    let values: Vec<f64> = pairs.iter().map(|p| p.1).collect();
    let mut notes = piecewise::Notes::default();
    let pieces = piecewise::fit_pieces(&angles, &values, opt, &mut notes);
    let range = |lo: f64, hi: f64| {
        format!(
            "gamma {}..{}",
            crate::util::fixed(lo, 2),
            crate::util::fixed(hi, 2)
        )
    };
    for (lo, hi, cond) in notes.rank_deficient {
        warnings.push(FitWarning {
            c_deg,
            message: format!(
                "{}: design matrix is rank deficient (condition {cond:.3e}); solved by SVD \
                 with small singular values dropped",
                range(lo, hi)
            ),
        });
    }
    for (lo, hi, cond) in notes.ill_conditioned {
        warnings.push(FitWarning {
            c_deg,
            message: format!(
                "{}: condition number {cond:.3e} (above {:.0e}); the fit may swing between \
                 samples: lower --degree or use auto",
                range(lo, hi),
                select::MAX_CONDITION
            ),
        });
    }
    for (lo, hi, swing) in notes.swinging {
        warnings.push(FitWarning {
            c_deg,
            message: format!(
                "{}: between samples the fit leaves the range of its neighbours by up to \
                 {}% of the peak",
                range(lo, hi),
                crate::util::fixed(100.0 * swing, 2)
            ),
        });
    }
    if distinct == 1 {
        warnings.push(FitWarning {
            c_deg,
            message: "a single gamma angle: fitted as a constant".into(),
        });
    }
    if peak_cd == 0.0 {
        warnings.push(FitWarning {
            c_deg,
            message: "the curve is 0 cd everywhere".into(),
        });
    }
    let mut fit = PlaneFit::new(c_deg, pieces, peak_cd);
    let (rms, max) = fit.errors_cd(&angles, &values);
    fit.rms_cd = rms;
    fit.max_cd = max;
    fit.seconds = start.elapsed().as_secs_f64();
    Ok(CurveFit { fit, warnings })
}

/// Fit every stored plane of `d` (or the planes at the C angles in `planes`).
pub fn fit_distribution(
    d: &Distribution,
    opt: &FitOptions,
    planes: Option<&[f64]>,
) -> Result<(FittedDistribution, Vec<FitWarning>), FitError> {
    let indices: Vec<usize> = match planes {
        None => (0..d.c_deg().len()).collect(),
        Some(list) => {
            let mut idx = Vec::new();
            for &c in list {
                match d.c_deg().iter().position(|&s| (s - c).abs() < 1e-9) {
                    Some(i) => idx.push(i),
                    None => {
                        return Err(FitError::NoSuchPlane {
                            c_deg: c,
                            stored: d
                                .c_deg()
                                .iter()
                                .map(|c| crate::util::fixed(*c, 1))
                                .collect::<Vec<_>>()
                                .join(", "),
                        });
                    }
                }
            }
            idx.sort_unstable();
            idx.dedup();
            idx
        }
    };
    let mut fits = Vec::with_capacity(indices.len());
    let mut warnings = Vec::new();
    for i in indices {
        let c = d.c_deg()[i];
        let mut f = fit_curve(c, d.gamma_deg(), d.plane_cd(i), opt)?;
        warnings.append(&mut f.warnings);
        fits.push(f.fit);
    }
    Ok((FittedDistribution::new(d, fits), warnings))
}

/// One row of the error-against-run-time table.
#[derive(Debug, Clone, PartialEq)]
pub struct SweepRow {
    /// Degree.
    pub degree: usize,
    /// RMS error over all fitted planes' samples, cd.
    pub rms_cd: f64,
    /// Largest error, cd.
    pub max_cd: f64,
    /// Largest condition number over the planes.
    pub condition: f64,
    /// Wall time of fitting all planes at this degree, seconds.
    pub seconds: f64,
}

/// Fit every plane at each degree 1..=max_degree and report error against run time.
/// Degrees a plane cannot support (too few angles) end the sweep.
pub fn degree_sweep(d: &Distribution, max_degree: usize, planes: Option<&[f64]>) -> Vec<SweepRow> {
    let mut rows = Vec::new();
    for degree in 1..=max_degree {
        let opt = FitOptions {
            degree: DegreeChoice::Fixed(degree),
            ..FitOptions::default()
        };
        let start = Instant::now();
        let Ok((fitted, _)) = fit_distribution(d, &opt, planes) else {
            break;
        };
        let seconds = start.elapsed().as_secs_f64();
        let mut sum_sq = 0.0;
        let mut count = 0usize;
        let mut max_cd: f64 = 0.0;
        let mut condition: f64 = 0.0;
        for p in fitted.planes() {
            let n = d.gamma_deg().len();
            sum_sq += p.rms_cd * p.rms_cd * n as f64;
            count += n;
            max_cd = max_cd.max(p.max_cd);
            condition = condition.max(p.condition);
        }
        rows.push(SweepRow {
            degree,
            rms_cd: if count > 0 {
                (sum_sq / count as f64).sqrt()
            } else {
                0.0
            },
            max_cd,
            condition,
            seconds,
        });
    }
    rows
}
