//! Type A and B photometry -> type C, by resampling.
//!
//! Frames (luminaire frame: x along C0, y along C90, z up; gamma 0 = nadir = -z). Both A
//! and B files are measured with the luminaire aimed along its photometric zero
//! (H = 0, V = 0); like Radiance's ies2rad ("aimed in the negative z direction") we put that
//! aim at nadir, so that a floodlight read from a type B file and from a type C file of the
//! same product point the same way. With the aim at nadir, V = +90 (up, in the measured
//! position) lies along C0 and H = +90 (to the right: LM-63 measures A/B horizontal angles
//! clockwise seen from above) lies along C270:
//!
//! - type B (planes share the horizontal lateral axis, H within a plane, V tilts the plane):
//!   d = cos H (aim cos V + up sin V) + sin H right = (cos H sin V, -sin H, -cos H cos V);
//! - type A (planes share the vertical axis, H turns the plane, V within it):
//!   d = cos V (aim cos H + right sin H) + up sin V = (sin V, -cos V sin H, -cos V cos H).
//!
//! The C grid: every (C, gamma) node's direction is computed exactly and mapped back to
//! (H, V), where the file's table is interpolated bilinearly in (H, V). A file with H from
//! 0 only is laterally symmetric (mirror H -> |H|), which is the C0-C180 symmetry; V from 0
//! only mirrors V, which is C90-C270; both give the quadrant symmetry. The step is the
//! largest of 5, 2.5, 2, 1, 0.5 degrees not above the file's finest angle step. Directions
//! outside the table (behind a floodlight) are dark.

use super::details::PhotometricKind;
use super::{Distribution, DistributionError, LuminaireInfo, Symmetry, direction_to_c_gamma};

/// A type A or B table, ready to be sampled.
#[derive(Debug, Clone)]
pub struct AbGrid {
    kind: PhotometricKind,
    h: Vec<f64>,
    v: Vec<f64>,
    /// `values[ih][iv]`, cd.
    values: Vec<Vec<f64>>,
    h_mirror: bool,
    v_mirror: bool,
    step_deg: f64,
    gamma_max_deg: f64,
}

fn increasing(v: &[f64]) -> bool {
    v.windows(2).all(|w| w[1] > w[0])
}

/// The direction of (H, V) of a type A or B file in the luminaire frame.
pub fn ab_direction(kind: PhotometricKind, h_deg: f64, v_deg: f64) -> (f64, f64, f64) {
    let (sh, ch) = h_deg.to_radians().sin_cos();
    let (sv, cv) = v_deg.to_radians().sin_cos();
    match kind {
        PhotometricKind::A => (sv, -cv * sh, -cv * ch),
        _ => (ch * sv, -sh, -ch * cv),
    }
}

/// (H, V) in degrees of a direction in the luminaire frame, for type A or B.
pub fn ab_of_direction(kind: PhotometricKind, x: f64, y: f64, z: f64) -> (f64, f64) {
    let r = (x * x + y * y + z * z).sqrt();
    let (x, y, z) = (x / r, y / r, z / r);
    match kind {
        PhotometricKind::A => {
            let v = x.clamp(-1.0, 1.0).asin().to_degrees();
            let h = (-y).atan2(-z).to_degrees();
            (h, v)
        }
        _ => {
            let h = (-y).clamp(-1.0, 1.0).asin().to_degrees();
            let v = x.atan2(-z).to_degrees();
            (h, v)
        }
    }
}

/// Where `x` falls in `axis`: (i0, i1, t), or `None` outside.
fn bracket(axis: &[f64], x: f64) -> Option<(usize, usize, f64)> {
    let n = axis.len();
    let tol = 1e-9;
    if x < axis[0] - tol || x > axis[n - 1] + tol {
        return None;
    }
    if n == 1 {
        return Some((0, 0, 0.0));
    }
    let x = x.clamp(axis[0], axis[n - 1]);
    let i = axis.partition_point(|a| *a <= x);
    if i == 0 {
        return Some((0, 0, 0.0));
    }
    if i >= n {
        return Some((n - 1, n - 1, 0.0));
    }
    let t = (x - axis[i - 1]) / (axis[i] - axis[i - 1]);
    Some((i - 1, i, t))
}

impl AbGrid {
    /// A table from file rows (`candela[ih][iv]`) times `factor` (cd per file unit).
    pub fn new(
        kind: PhotometricKind,
        h: &[f64],
        v: &[f64],
        candela: &[Vec<f64>],
        factor: f64,
    ) -> Result<Self, String> {
        if h.is_empty() || v.is_empty() {
            return Err("no angles".into());
        }
        if !increasing(h) || !increasing(v) {
            return Err("type A/B angles must increase strictly".into());
        }
        if h[0] < -180.0 || h[h.len() - 1] > 180.0 || v[0] < -180.0 || v[v.len() - 1] > 180.0 {
            return Err(format!(
                "type A/B angles must lie in -180..180 (horizontal {}..{}, vertical {}..{})",
                h[0],
                h[h.len() - 1],
                v[0],
                v[v.len() - 1]
            ));
        }
        let min_step = h
            .windows(2)
            .chain(v.windows(2))
            .map(|w| w[1] - w[0])
            .fold(f64::INFINITY, f64::min);
        let step_deg = [5.0, 2.5, 2.0, 1.0, 0.5]
            .into_iter()
            .find(|s| *s <= min_step + 1e-9)
            .unwrap_or(0.5);
        let hmax = h[0].abs().max(h[h.len() - 1].abs());
        let vmax = v[0].abs().max(v[v.len() - 1].abs());
        let gamma_max_deg = if hmax <= 90.0 && vmax <= 90.0 {
            90.0
        } else {
            180.0
        };
        Ok(AbGrid {
            kind,
            h: h.to_vec(),
            v: v.to_vec(),
            values: candela
                .iter()
                .map(|r| r.iter().map(|x| x * factor).collect())
                .collect(),
            h_mirror: h[0] == 0.0 && h.len() > 1,
            v_mirror: v[0] == 0.0 && v.len() > 1,
            step_deg,
            gamma_max_deg,
        })
    }

    /// The symmetry of the C grid this table becomes.
    pub fn symmetry(&self) -> Symmetry {
        match (self.h_mirror, self.v_mirror) {
            (true, true) => Symmetry::Quadrant,
            (true, false) => Symmetry::C0C180,
            (false, true) => Symmetry::C90C270,
            (false, false) => Symmetry::None,
        }
    }

    /// Bilinear interpolation in (H, V); 0 outside the table.
    pub fn intensity_hv(&self, h_deg: f64, v_deg: f64) -> f64 {
        let h = if self.h_mirror { h_deg.abs() } else { h_deg };
        let v = if self.v_mirror { v_deg.abs() } else { v_deg };
        let (Some((i0, i1, s)), Some((j0, j1, t))) = (bracket(&self.h, h), bracket(&self.v, v))
        else {
            return 0.0;
        };
        let a = self.values[i0][j0] + t * (self.values[i0][j1] - self.values[i0][j0]);
        let b = self.values[i1][j0] + t * (self.values[i1][j1] - self.values[i1][j0]);
        a + s * (b - a)
    }

    fn axis(lo: f64, hi: f64, step: f64) -> Vec<f64> {
        let n = ((hi - lo) / step).round() as usize;
        (0..=n).map(|k| lo + k as f64 * step).collect()
    }

    /// The C and gamma grids of the output.
    pub fn output_grid(&self) -> (Vec<f64>, Vec<f64>) {
        let (lo, hi) = self.symmetry().stored_range_deg();
        (
            Self::axis(lo, hi, self.step_deg),
            Self::axis(0.0, self.gamma_max_deg, self.step_deg),
        )
    }

    /// A one-line description of the output grid, for the warning.
    pub fn describe_output(&self) -> String {
        let (lo, hi) = self.symmetry().stored_range_deg();
        format!(
            "C {lo}..{hi}, gamma 0..{}, step {} degrees; aim (H 0, V 0) at nadir",
            self.gamma_max_deg, self.step_deg
        )
    }

    /// Sample the table at every node of the C grid.
    pub fn to_distribution(&self, info: LuminaireInfo) -> Result<Distribution, DistributionError> {
        let (cs, gs) = self.output_grid();
        let values = self.sample_c(&cs, &gs);
        Distribution::new(cs, gs, values, self.symmetry(), info)
    }

    /// The table at every (C, gamma) node, C-major, cd.
    fn sample_c(&self, cs: &[f64], gs: &[f64]) -> Vec<f64> {
        let mut values = Vec::with_capacity(cs.len() * gs.len());
        for &c in cs {
            let (sc, cc) = c.to_radians().sin_cos();
            for &g in gs {
                let (sg, cg) = g.to_radians().sin_cos();
                let (h, v) = ab_of_direction(self.kind, sg * cc, sg * sc, -cg);
                values.push(self.intensity_hv(h, v));
            }
        }
        values
    }
}

/// The type A/B table a distribution was resampled from, as the file wrote it
/// (`rows[ih][iv]` in file units, and cd per unit), but only while the distribution is
/// still exactly that resampling: resampling the kept table again must give the stored C
/// grid, symmetry and intensities bit for bit. Anything that changed the intensities while
/// keeping the source details (a fit sampled back, a scaled copy) gets `None`, and a writer
/// samples the distribution instead.
pub fn original_table(d: &Distribution) -> Option<(&[Vec<f64>], f64)> {
    let det = d.details();
    let kind = det.photometric_type;
    let g = det.original_grid.as_ref()?;
    if kind == PhotometricKind::C || g.values.is_empty() {
        return None;
    }
    let grid = AbGrid::new(
        kind,
        &g.horizontal_deg,
        &g.vertical_deg,
        &g.values,
        g.cd_per_value,
    )
    .ok()?;
    let (cs, gs) = grid.output_grid();
    let same = grid.symmetry() == d.symmetry()
        && cs == d.c_deg()
        && gs == d.gamma_deg()
        && grid.sample_c(&cs, &gs) == d.intensities_cd();
    same.then_some((g.values.as_slice(), g.cd_per_value))
}

/// Sample a distribution on a type A or B grid (for writing back in the original type):
/// `rows[ih][iv]`, cd.
pub fn sample_ab(d: &Distribution, kind: PhotometricKind, h: &[f64], v: &[f64]) -> Vec<Vec<f64>> {
    use super::IntensityModel;
    h.iter()
        .map(|&hh| {
            v.iter()
                .map(|&vv| {
                    let (x, y, z) = ab_direction(kind, hh, vv);
                    let (c, g) = direction_to_c_gamma(x, y, z);
                    d.intensity_cd(c, g)
                })
                .collect()
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn directions_invert() {
        for kind in [PhotometricKind::A, PhotometricKind::B] {
            for (h, v) in [(0.0, 0.0), (30.0, -20.0), (-75.0, 60.0), (10.0, 89.0)] {
                let (x, y, z) = ab_direction(kind, h, v);
                let (h2, v2) = ab_of_direction(kind, x, y, z);
                assert!(
                    (h - h2).abs() < 1e-9 && (v - v2).abs() < 1e-9,
                    "{kind:?} {h} {v}"
                );
            }
        }
        // aim at nadir, V up along C0, H right along C270
        let (x, y, z) = ab_direction(PhotometricKind::B, 0.0, 0.0);
        assert!((z + 1.0).abs() < 1e-12 && x.abs() < 1e-12 && y.abs() < 1e-12);
        let (c, g) = {
            let (x, y, z) = ab_direction(PhotometricKind::B, 0.0, 30.0);
            direction_to_c_gamma(x, y, z)
        };
        assert!((c - 0.0).abs() < 1e-9 && (g - 30.0).abs() < 1e-9);
        let (x, y, z) = ab_direction(PhotometricKind::B, 30.0, 0.0);
        let (c, g) = direction_to_c_gamma(x, y, z);
        assert!((c - 270.0).abs() < 1e-9 && (g - 30.0).abs() < 1e-9);
    }
}
