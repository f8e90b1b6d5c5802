//! Image files: PNG (8-bit sRGB, through the image crate) and the float image of linear
//! luminance as Radiance RGBE (`.hdr`).
//!
//! The `.hdr` pixel values are **luminance in cd/m^2 per channel**, not Radiance's
//! watts/sr/m^2 (Radiance tools multiply by 179 lm/W; divide by 179 or pass `-e` accordingly).
//! We write RGBE ourselves, flat scanlines (valid for every reader, the image crate's included),
//! with the mantissa *rounded*: the image crate's encoder truncates, which biases every
//! value low by up to 0.8%; rounding keeps the error within +-0.4% of the largest channel.

use std::io::Cursor;

use image::ImageEncoder;
use image::codecs::png::PngEncoder;

/// Encode packed RGB8 as PNG bytes.
pub fn png_bytes(rgb: &[u8], width: u32, height: u32) -> Result<Vec<u8>, image::ImageError> {
    let mut out = Cursor::new(Vec::new());
    PngEncoder::new(&mut out).write_image(rgb, width, height, image::ExtendedColorType::Rgb8)?;
    Ok(out.into_inner())
}

/// One linear triple as RGBE with a rounded mantissa.
fn rgbe(c: [f64; 3]) -> [u8; 4] {
    let c = c.map(|v| if v.is_finite() && v > 0.0 { v } else { 0.0 });
    let mx = c[0].max(c[1]).max(c[2]);
    if mx < 1e-38 {
        return [0, 0, 0, 0];
    }
    // mx = f * 2^e with f in [0.5, 1).
    let mut e = mx.log2().floor() as i32 + 1;
    let mut scale = 256.0 / 2f64.powi(e);
    if (mx * scale).round() >= 256.0 {
        e += 1;
        scale /= 2.0;
    }
    if e > 127 {
        return [255, 255, 255, 255];
    }
    let m = c.map(|v| (v * scale).round().min(255.0) as u8);
    [m[0], m[1], m[2], (e + 128) as u8]
}

/// Radiance `.hdr` bytes of linear per-channel values (row-major, top row first).
pub fn hdr_bytes(pixels: &[[f64; 3]], width: u32, height: u32) -> Vec<u8> {
    let mut out = Vec::with_capacity(pixels.len() * 4 + 128);
    out.extend_from_slice(b"#?RADIANCE\n");
    out.extend_from_slice(b"# candela: pixel values are luminance in cd/m^2 per channel\n");
    out.extend_from_slice(b"FORMAT=32-bit_rle_rgbe\n\n");
    out.extend_from_slice(format!("-Y {height} +X {width}\n").as_bytes());
    for p in pixels {
        out.extend_from_slice(&rgbe(*p));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rgbe_round_trips_within_half_a_step() {
        for &v in &[1.0, 3.7, 123.456, 0.01234, 255.9 / 256.0, 1e5] {
            let b = rgbe([v, v, v]);
            let back = f64::from(b[0]) * 2f64.powi(i32::from(b[3]) - 136);
            assert!(
                ((back - v) / v).abs() <= 0.5 / 128.0 + 1e-12,
                "{v} -> {back}"
            );
        }
    }
}
