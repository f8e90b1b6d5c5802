//! Tone mapping: linear luminance to 8-bit sRGB for a viewable PNG.
//!
//! The exposure is the luminance shown as white. `Exposure::Auto` fixes it with one stated
//! rule: the log-average (geometric mean, with a 1e-4 cd/m^2 floor) luminance of the pixels
//! that see a lit surface is mapped to 18% linear grey (the photographic mid-grey), so
//! white = L_logavg / 0.18; brighter pixels clip. `Exposure::White(x)` sets white = x cd/m^2
//! by hand. The PNG is for looking at; measure on the float image (`.hdr`).

use super::shade::Frame;

/// How white is chosen.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Exposure {
    /// The log-average luminance maps to 18% grey.
    Auto,
    /// This luminance (cd/m^2) maps to white.
    White(f64),
}

/// The log-average luminance floor, cd/m^2 (keeps black pixels from dragging it to 0).
const LOG_FLOOR_CD_M2: f64 = 1e-4;

/// Mid-grey: the linear display value of the log-average luminance under `Auto`.
pub const MID_GREY: f64 = 0.18;

/// The luminance shown as white for `frame` under `exposure`, cd/m^2 (always > 0).
pub fn white_cd_m2(frame: &Frame, exposure: Exposure) -> f64 {
    match exposure {
        Exposure::White(w) if w.is_finite() && w > 0.0 => w,
        Exposure::White(_) => 1.0,
        Exposure::Auto => {
            let mut sum = 0.0;
            let mut n = 0usize;
            for i in 0..frame.luminance_cd_m2.len() {
                let l = frame.luminance(i);
                if l > 0.0 {
                    sum += l.max(LOG_FLOOR_CD_M2).ln();
                    n += 1;
                }
            }
            if n == 0 {
                1.0
            } else {
                (sum / n as f64).exp() / MID_GREY
            }
        }
    }
}

/// The sRGB transfer function of a linear value in [0, 1].
pub fn srgb_encode(v: f64) -> f64 {
    let v = v.clamp(0.0, 1.0);
    if v <= 0.003_130_8 {
        12.92 * v
    } else {
        1.055 * v.powf(1.0 / 2.4) - 0.055
    }
}

/// A linear [0, 1] value as an 8-bit sRGB code.
pub fn srgb8(v: f64) -> u8 {
    (srgb_encode(v) * 255.0).round() as u8
}

/// Tone-map `frame` to packed RGB8, returning the bytes and the white level used.
pub fn tonemap(frame: &Frame, exposure: Exposure) -> (Vec<u8>, f64) {
    let white = white_cd_m2(frame, exposure);
    let mut out = Vec::with_capacity(frame.luminance_cd_m2.len() * 3);
    for c in &frame.luminance_cd_m2 {
        for &ch in c {
            out.push(srgb8(ch / white));
        }
    }
    (out, white)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn srgb_endpoints_and_midpoint() {
        assert_eq!(srgb8(0.0), 0);
        assert_eq!(srgb8(1.0), 255);
        assert_eq!(srgb8(2.0), 255);
        // 18% grey is sRGB 118 (0.4614 * 255).
        assert_eq!(srgb8(0.18), 118);
    }

    #[test]
    fn auto_exposure_maps_log_average_to_mid_grey() {
        let f = Frame {
            width: 2,
            height: 1,
            luminance_cd_m2: vec![[10.0; 3], [1000.0; 3]],
            illuminance_lux: vec![0.0; 2],
        };
        let w = white_cd_m2(&f, Exposure::Auto);
        assert!((w - 100.0 / 0.18).abs() < 1e-9);
    }
}
