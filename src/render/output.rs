//! Image files: PNG (8-bit sRGB, through the image crate) and the float image of linear
//! luminance as Radiance RGBE (`.hdr`).
//!
//! Radiance tools (pvalue, evalglare, falsecolor) read a pixel as radiance in W/sr/m^2 and
//! turn it into luminance by multiplying by the white luminous efficacy, 179 lm/W. So a
//! `.hdr` for them ([`HdrUnits::Radiance`], the default of `render`) holds cd/m^2 / 179
//! per channel, with a header that says so, `PRIMARIES` (the Rec. 709 / sRGB primaries
//! and D65 white that candela's linear RGB and its luminance weights use) and
//! `EXPOSURE=1` (the values are not exposed: `pvalue -o` returns them unchanged).
//! [`HdrUnits::CandelaPerM2`] keeps candela's own format: cd/m^2 per channel, no
//! `EXPOSURE` or `PRIMARIES`, which Radiance tools read 179 times too bright.
//!
//! We write RGBE ourselves, flat scanlines (valid for every reader, the image crate's included).
//! Readers disagree on the mantissa: Radiance decodes m as (m + 0.5) 2^(e-136), the image
//! crate as m 2^(e-136). So the Radiance file truncates the mantissa, as Radiance's writer
//! does, and candela's own format rounds it (the image crate's encoder truncates, which
//! its decoder reads low by up to 0.8%); either way a value reads back within +-0.4% of
//! the largest channel in the reader it is written for.

use std::io::Cursor;

use image::ImageEncoder;
use image::codecs::png::PngEncoder;

/// Encode packed RGB8 as PNG bytes.
pub fn png_bytes(rgb: &[u8], width: u32, height: u32) -> Result<Vec<u8>, image::ImageError> {
    let mut out = Cursor::new(Vec::new());
    PngEncoder::new(&mut out).write_image(rgb, width, height, image::ExtendedColorType::Rgb8)?;
    Ok(out.into_inner())
}

/// One linear triple as RGBE with a rounded mantissa (for readers that decode a mantissa m
/// as m 2^(e-136), the image crate's).
fn rgbe(c: [f64; 3]) -> [u8; 4] {
    rgbe_with(c, f64::round)
}

/// One linear triple as RGBE for Radiance's readers, which decode m as (m + 0.5) 2^(e-136)
/// (`colr_color`): the mantissa is truncated, as Radiance's own writer does, so that the
/// value read back is centred on the value written (within +-0.39 % of the largest
/// channel).
fn rgbe_radiance(c: [f64; 3]) -> [u8; 4] {
    rgbe_with(c, f64::floor)
}

fn rgbe_with(c: [f64; 3], quantize: fn(f64) -> f64) -> [u8; 4] {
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
    let m = c.map(|v| quantize(v * scale).min(255.0) as u8);
    [m[0], m[1], m[2], (e + 128) as u8]
}

/// Radiance's white luminous efficacy, lm/W: luminance = 179 x radiance for equal RGB.
pub const WHITE_EFFICACY_LM_PER_W: f64 = 179.0;

/// What the pixel values of a `.hdr` mean.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum HdrUnits {
    /// Radiance radiance, W/sr/m^2: cd/m^2 / 179, as Radiance tools expect.
    #[default]
    Radiance,
    /// candela's own: luminance in cd/m^2 per channel.
    CandelaPerM2,
}

/// The Rec. 709 / sRGB chromaticities (red, green, blue, D65 white) as a Radiance
/// `PRIMARIES` line: the primaries of candela's linear RGB.
const PRIMARIES_709: &str = "PRIMARIES= 0.6400 0.3300 0.3000 0.6000 0.1500 0.0600 0.3127 0.3290";

/// Radiance `.hdr` bytes of linear per-channel luminance in cd/m^2 (row-major, top row
/// first), written as candela's own format ([`HdrUnits::CandelaPerM2`]).
pub fn hdr_bytes(pixels: &[[f64; 3]], width: u32, height: u32) -> Vec<u8> {
    hdr_bytes_in(pixels, width, height, HdrUnits::CandelaPerM2, None)
}

/// Radiance `.hdr` bytes of linear per-channel luminance in cd/m^2, in the given units,
/// with the camera's `VIEW=` line when there is one ([`super::View::radiance_view`]).
pub fn hdr_bytes_in(
    pixels: &[[f64; 3]],
    width: u32,
    height: u32,
    units: HdrUnits,
    view: Option<&super::View>,
) -> Vec<u8> {
    let mut out = Vec::with_capacity(pixels.len() * 4 + 256);
    out.extend_from_slice(b"#?RADIANCE\n");
    let per_cd = match units {
        HdrUnits::CandelaPerM2 => {
            out.extend_from_slice(b"# candela: pixel values are luminance in cd/m^2 per channel\n");
            1.0
        }
        HdrUnits::Radiance => {
            out.extend_from_slice(
                b"# candela: pixel values are radiance in W/sr/m^2, luminance in cd/m^2 / 179 \
                  per channel (Rec. 709 primaries)\n",
            );
            out.extend_from_slice(
                format!("SOFTWARE=candela {}\n", env!("CARGO_PKG_VERSION")).as_bytes(),
            );
            out.extend_from_slice(PRIMARIES_709.as_bytes());
            out.extend_from_slice(b"\nEXPOSURE=1\n");
            1.0 / WHITE_EFFICACY_LM_PER_W
        }
    };
    if let Some(v) = view {
        out.extend_from_slice(format!("VIEW= {}\n", v.radiance_view()).as_bytes());
    }
    out.extend_from_slice(b"FORMAT=32-bit_rle_rgbe\n\n");
    out.extend_from_slice(format!("-Y {height} +X {width}\n").as_bytes());
    let encode = match units {
        HdrUnits::CandelaPerM2 => rgbe,
        HdrUnits::Radiance => rgbe_radiance,
    };
    for p in pixels {
        out.extend_from_slice(&encode(p.map(|v| v * per_cd)));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn radiance_mantissa_reads_back_centred_with_the_half_step() {
        for &v in &[1.0, 3.7, 123.456, 0.01234, 255.9 / 256.0, 1e5] {
            let b = rgbe_radiance([v, v, v]);
            let back = (f64::from(b[0]) + 0.5) * 2f64.powi(i32::from(b[3]) - 136);
            assert!(
                ((back - v) / v).abs() <= 0.5 / 128.0 + 1e-12,
                "{v} -> {back}"
            );
        }
    }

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
