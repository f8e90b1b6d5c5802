//! Tilt the luminaire about its C0 axis, as a floodlight is aimed up.
//!
//! The tilted luminaire sends towards v what the untilted one sent towards R⁻¹ v, R the
//! rotation by the tilt about the C0 axis (x): a positive tilt turns nadir towards C90.
//! The new grid is the whole sphere (gamma 0..180: light that went sideways may now go
//! up), at the file's finest C and gamma steps, sampled from the interpolant (0 where the
//! file has no data). A tilt keeps only the mirror about C90-C270 (x -> -x commutes with a
//! rotation about x), so the result is C90-C270 when the file had that mirror and a full
//! circle otherwise. When the file carries TILT data (lamp output against luminaire
//! tilt), the factor at this tilt is applied and the table dropped: it described tilts
//! from the measured position, which is no longer the stored one.

use super::scale::num;
use super::{Done, TransformError, finite, rebuild, snap_deg};
use crate::photometry::{Distribution, IntensityModel, Symmetry, direction_to_c_gamma};

/// Finest and coarsest steps of the new grid, degrees.
const STEP_RANGE_DEG: (f64, f64) = (0.5, 5.0);

fn finest_step(angles: &[f64], fallback: f64) -> f64 {
    let s = angles
        .windows(2)
        .map(|w| w[1] - w[0])
        .filter(|s| *s > 1e-9)
        .fold(f64::INFINITY, f64::min);
    let s = if s.is_finite() { s } else { fallback };
    s.clamp(STEP_RANGE_DEG.0, STEP_RANGE_DEG.1)
}

fn steps(lo: f64, hi: f64, step: f64) -> Vec<f64> {
    let n = ((hi - lo) / step).ceil().max(1.0) as usize;
    (0..=n)
        .map(|k| snap_deg(lo + (hi - lo) * k as f64 / n as f64))
        .collect()
}

/// Tilt by `deg` about the C0 axis.
pub(super) fn tilt(d: &Distribution, deg: f64) -> Result<Done, TransformError> {
    let deg = finite("--tilt", deg)?;
    if deg.abs() > 180.0 {
        return Err(TransformError::bad(
            "--tilt",
            format!("{deg} degrees is outside -180..180"),
        ));
    }
    let mut notes = Vec::new();
    let keeps_mirror = matches!(
        d.symmetry(),
        Symmetry::C90C270 | Symmetry::Quadrant | Symmetry::Rotational
    );
    let sym = if keeps_mirror {
        Symmetry::C90C270
    } else {
        Symmetry::None
    };
    let expanded: Vec<f64> = d.expanded_planes().iter().map(|p| p.0).collect();
    let g_step = finest_step(d.gamma_deg(), 5.0);
    let c_step = if d.symmetry() == Symmetry::Rotational {
        g_step
    } else {
        finest_step(&expanded, g_step)
    };
    let (lo, hi) = sym.stored_range_deg();
    let cs = steps(lo, hi, c_step);
    let gs = steps(0.0, 180.0, g_step);
    let mut factor = 1.0;
    let mut details = d.details().clone();
    if let Some(t) = details.tilt.take() {
        factor = t.factor_at(deg.abs());
        notes.push(format!(
            "the TILT factor at {} deg ({}) is applied and the TILT table dropped",
            num(deg.abs()),
            num(factor)
        ));
    }
    let (s, c) = deg.to_radians().sin_cos();
    let mut values: Vec<f64> = Vec::with_capacity(cs.len() * gs.len());
    for &pc in &cs {
        let (sc, cc) = pc.to_radians().sin_cos();
        for &pg in &gs {
            let (sg, cg) = pg.to_radians().sin_cos();
            let (x, y, z) = (sg * cc, sg * sc, -cg);
            // R^-1 = rotation by -deg about x.
            let (x0, y0, z0) = (x, c * y + s * z, -s * y + c * z);
            let (c0, g0) = direction_to_c_gamma(x0, y0, z0);
            values.push(d.intensity_cd(c0, g0) * factor);
        }
    }
    if sym == Symmetry::None {
        // C360 is C0 again: copy it rather than sample it through sin(2 pi) != 0.
        let n = gs.len();
        let first: Vec<f64> = values[..n].to_vec();
        let last = values.len() - n;
        values[last..].copy_from_slice(&first);
    }
    let tilted = d.clone().with_details(details);
    let out = rebuild(&tilted, cs, gs, values, sym, &mut notes)?;
    notes.push(format!(
        "sampled on C {lo}..{hi} step {} and gamma 0..180 step {}; the luminous opening is \
         not tilted",
        num(c_step),
        num(g_step)
    ));
    if d.symmetry() != sym {
        notes.push(format!(
            "symmetry {} becomes {}",
            d.symmetry().name(),
            sym.name()
        ));
    }
    let mut done = Done::new(out, format!("tilt {} deg about C0", num(deg)));
    done.notes = notes;
    Ok(done)
}
