//! fit.json: a [`FittedDistribution`] written out and read back.
//!
//! Layout (`version` 1), keys in this order:
//! `candela_artifact` ("fit"), `version`, `basis` ("legendre"), `variable` (how gamma maps
//! to x), `evaluation` (clamping and the dark tails), `symmetry`, `max_cd`,
//! `flux_data_lm`, `flux_fit_lm`, `flux_difference_pct`, `grid` (`c_deg`, `gamma_deg`: the
//! original angle grid), `luminaire` (header data, as the photometry JSON dump writes it),
//! `details` (what the source file said beyond the intensities: type, TILT, header values),
//! and `planes`: per fitted plane `c_deg`, `degree` (the highest of its pieces), `peak_cd`
//! (its largest measured intensity), `pieces` (contiguous, gamma increasing: each with
//! `domain_deg` [lo, hi], `degree`, `coefficients` (Legendre c_0..c_degree on that domain)
//! and `condition`), `rms_cd`, `max_cd`, `rms_pct`, `max_pct` (% of `max_cd`),
//! `condition` (the largest of its pieces; null when infinite) and, only when asked for,
//! `seconds`.
//!
//! Coefficients are written with full precision (shortest representation that reads back
//! to the same f64), so a read fit evaluates bit for bit like the written one. `-0` is
//! written as `0`. Wall times are left out by default: with them the bytes differ per run.

use serde::{Deserialize, Serialize};

use super::basis::Domain;
use super::fitted::{FittedDistribution, PlaneFit};
use super::piecewise::Piece;
use crate::photometry::{Distribution, IntensityModel, LuminaireInfo, SourceDetails, Symmetry};

const ARTIFACT: &str = "fit";
const BASIS: &str = "legendre";
const VARIABLE: &str = "per piece: x = 2 (gamma_deg - domain_deg[0]) / (domain_deg[1] - domain_deg[0]) - 1; I = sum_k coefficients[k] P_k(x)";
const EVALUATION: &str = "the piece whose domain holds gamma (the later one at a shared end); I clamped at 0 cd; I = 0 outside the pieces; planes interpolated linearly in C after symmetry folding";

#[derive(Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct Grid {
    c_deg: Vec<f64>,
    gamma_deg: Vec<f64>,
}

#[derive(Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct PieceJson {
    domain_deg: [f64; 2],
    degree: usize,
    coefficients: Vec<f64>,
    condition: Option<f64>,
}

#[derive(Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct PlaneJson {
    c_deg: f64,
    degree: usize,
    peak_cd: f64,
    pieces: Vec<PieceJson>,
    rms_cd: f64,
    max_cd: f64,
    rms_pct: f64,
    max_pct: f64,
    condition: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    seconds: Option<f64>,
}

#[derive(Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct FitJson {
    candela_artifact: String,
    version: u32,
    basis: String,
    variable: String,
    evaluation: String,
    symmetry: Symmetry,
    max_cd: f64,
    flux_data_lm: f64,
    flux_fit_lm: f64,
    flux_difference_pct: f64,
    grid: Grid,
    luminaire: LuminaireInfo,
    #[serde(default)]
    details: SourceDetails,
    planes: Vec<PlaneJson>,
}

/// Why a fit.json cannot be used.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{line}:{column}: {message}")]
pub struct FitJsonError {
    /// 1-based line (0 when the problem is not at one place).
    pub line: usize,
    /// 1-based column.
    pub column: usize,
    /// What is wrong.
    pub message: String,
}

fn whole(message: impl Into<String>) -> FitJsonError {
    FitJsonError {
        line: 0,
        column: 0,
        message: message.into(),
    }
}

/// `-0` as `0`; everything else as is.
fn clean(x: f64) -> f64 {
    if x == 0.0 { 0.0 } else { x }
}

fn pct(x: f64, of: f64) -> f64 {
    if of > 0.0 { clean(100.0 * x / of) } else { 0.0 }
}

/// The text of fit.json; `with_seconds` adds each plane's wall time.
pub fn to_json(fit: &FittedDistribution, with_seconds: bool) -> String {
    let max_cd = fit.max_cd();
    let flux_fit = fit.flux_fit_lm();
    let flux_data = fit.flux_data_lm();
    let doc = FitJson {
        candela_artifact: ARTIFACT.into(),
        version: 1,
        basis: BASIS.into(),
        variable: VARIABLE.into(),
        evaluation: EVALUATION.into(),
        symmetry: fit.symmetry(),
        max_cd: clean(max_cd),
        flux_data_lm: clean(flux_data),
        flux_fit_lm: clean(flux_fit),
        flux_difference_pct: pct(flux_fit - flux_data, flux_data),
        grid: Grid {
            c_deg: fit.grid_c_deg().iter().map(|v| clean(*v)).collect(),
            gamma_deg: fit.grid_gamma_deg().iter().map(|v| clean(*v)).collect(),
        },
        luminaire: IntensityModel::info(fit).clone(),
        details: fit.details().clone(),
        planes: fit
            .planes()
            .iter()
            .map(|p| PlaneJson {
                c_deg: clean(p.c_deg),
                degree: p.degree,
                peak_cd: clean(p.peak_cd),
                pieces: p
                    .pieces
                    .iter()
                    .map(|q| PieceJson {
                        domain_deg: [clean(q.domain.lo_deg), clean(q.domain.hi_deg)],
                        degree: q.degree,
                        coefficients: q.coefficients.iter().map(|c| clean(*c)).collect(),
                        condition: q.condition.is_finite().then_some(q.condition),
                    })
                    .collect(),
                rms_cd: clean(p.rms_cd),
                max_cd: clean(p.max_cd),
                rms_pct: pct(p.rms_cd, max_cd),
                max_pct: pct(p.max_cd, max_cd),
                condition: p.condition.is_finite().then_some(p.condition),
                seconds: with_seconds.then_some(p.seconds),
            })
            .collect(),
    };
    let mut s = serde_json::to_string_pretty(&doc).expect("fit JSON serialises");
    s.push('\n');
    s
}

/// Whether `text` looks like a fit.json (for loaders that dispatch on content).
pub fn is_fit_json(text: &str) -> bool {
    #[derive(Deserialize)]
    struct Probe {
        candela_artifact: Option<String>,
    }
    serde_json::from_str::<Probe>(text)
        .ok()
        .and_then(|p| p.candela_artifact)
        .is_some_and(|a| a == ARTIFACT)
}

/// Read a fit.json back.
pub fn from_json(text: &str) -> Result<FittedDistribution, FitJsonError> {
    let doc: FitJson = serde_json::from_str(text).map_err(|e| FitJsonError {
        line: e.line(),
        column: e.column(),
        message: e.to_string(),
    })?;
    if doc.candela_artifact != ARTIFACT {
        return Err(whole(format!(
            "candela_artifact is {:?}, expected \"fit\"",
            doc.candela_artifact
        )));
    }
    if doc.version != 1 {
        return Err(whole(format!(
            "version {} is not supported (1 is)",
            doc.version
        )));
    }
    if doc.basis != BASIS {
        return Err(whole(format!(
            "basis {:?} is not supported (\"legendre\" is)",
            doc.basis
        )));
    }
    // The grid must make a valid distribution: build one with dark values to check it and
    // to get the full circle of planes.
    let g = &doc.grid;
    let probe = Distribution::new(
        g.c_deg.clone(),
        g.gamma_deg.clone(),
        vec![0.0; g.c_deg.len() * g.gamma_deg.len()],
        doc.symmetry,
        doc.luminaire.clone(),
    )
    .map_err(|e| whole(format!("grid: {e}")))?;
    let full_c_deg: Vec<f64> = probe.expanded_planes().iter().map(|p| p.0).collect();
    let mut planes = Vec::with_capacity(doc.planes.len());
    for (i, p) in doc.planes.iter().enumerate() {
        let bad = |what: String| whole(format!("planes[{i}] (C{}): {what}", p.c_deg));
        if !g.c_deg.contains(&p.c_deg) {
            return Err(bad("not a plane of the grid".into()));
        }
        if i > 0 && p.c_deg <= doc.planes[i - 1].c_deg {
            return Err(bad("planes must be in increasing C".into()));
        }
        if p.pieces.is_empty() {
            return Err(bad("no pieces".into()));
        }
        let mut pieces = Vec::with_capacity(p.pieces.len());
        for (k, q) in p.pieces.iter().enumerate() {
            if q.coefficients.len() != q.degree + 1 {
                return Err(bad(format!(
                    "piece {k}: degree {} needs {} coefficients, found {}",
                    q.degree,
                    q.degree + 1,
                    q.coefficients.len()
                )));
            }
            if q.coefficients.iter().any(|c| !c.is_finite()) {
                return Err(bad(format!("piece {k}: a coefficient is not finite")));
            }
            let [lo, hi] = q.domain_deg;
            if !(0.0..=180.0).contains(&lo) || !(lo..=180.0).contains(&hi) {
                return Err(bad(format!(
                    "piece {k}: domain_deg [{lo}, {hi}] is not inside [0, 180]"
                )));
            }
            if k > 0 && lo != p.pieces[k - 1].domain_deg[1] {
                return Err(bad(format!(
                    "piece {k} starts at {lo}, not where piece {} ends",
                    k - 1
                )));
            }
            pieces.push(Piece {
                domain: Domain {
                    lo_deg: lo,
                    hi_deg: hi,
                },
                degree: q.degree,
                coefficients: q.coefficients.clone(),
                condition: q.condition.unwrap_or(f64::INFINITY),
            });
        }
        let mut plane = PlaneFit::new(p.c_deg, pieces, p.peak_cd);
        plane.rms_cd = p.rms_cd;
        plane.max_cd = p.max_cd;
        plane.seconds = p.seconds.unwrap_or(0.0);
        planes.push(plane);
    }
    if planes.is_empty() {
        return Err(whole("no planes"));
    }
    Ok(FittedDistribution::from_parts(
        planes,
        doc.symmetry,
        doc.luminaire,
        doc.details,
        g.c_deg.clone(),
        g.gamma_deg.clone(),
        full_c_deg,
        doc.max_cd,
        doc.flux_data_lm,
    ))
}
