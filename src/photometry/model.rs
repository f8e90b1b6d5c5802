//! One query interface for measured and fitted distributions.

use super::LuminaireInfo;

/// Anything that gives a luminaire's intensity in a direction: a measured
/// [`super::Distribution`] or a fitted one. Every later stage (plots, scenes, the
/// radiosity solve) takes `&dyn IntensityModel`, so it can use either.
pub trait IntensityModel: Send + Sync {
    /// Intensity in cd towards (C, gamma), both in degrees, any C (folded as needed).
    fn intensity_cd(&self, c_deg: f64, gamma_deg: f64) -> f64;
    /// The luminaire's header data.
    fn info(&self) -> &LuminaireInfo;
    /// Intensity in cd toward a direction `(x, y, z)` in the luminaire's frame (any
    /// length). A model whose intensity does not depend on C may answer without it: the
    /// direct stage asks this tens of millions of times, and C costs an `atan2`.
    fn intensity_toward_cd(&self, x: f64, y: f64, z: f64) -> f64 {
        let (c, g) = direction_to_c_gamma(x, y, z);
        self.intensity_cd(c, g)
    }
}

/// Gamma in degrees of a direction in the luminaire's frame, in [0, 180] (0 for the zero
/// vector), as [`direction_to_c_gamma`] gives it.
pub fn direction_to_gamma(x: f64, y: f64, z: f64) -> f64 {
    let r = (x * x + y * y + z * z).sqrt();
    if r == 0.0 {
        return 0.0;
    }
    let horizontal = (x * x + y * y).sqrt();
    // atan2 keeps full precision near nadir and zenith, where acos(-z/r) would not.
    horizontal.atan2(-z).to_degrees() + 0.0
}

/// (C, gamma) in degrees of a direction given in the luminaire's frame (x along C0,
/// y along C90, z up). C is in [0, 360), gamma in [0, 180].
pub fn direction_to_c_gamma(x: f64, y: f64, z: f64) -> (f64, f64) {
    let r = (x * x + y * y + z * z).sqrt();
    if r == 0.0 {
        return (0.0, 0.0);
    }
    let gamma = direction_to_gamma(x, y, z);
    let mut c = y.atan2(x).to_degrees();
    if c < 0.0 {
        c += 360.0;
    }
    if c >= 360.0 {
        c -= 360.0;
    }
    (c + 0.0, gamma)
}
