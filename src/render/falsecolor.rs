//! False colour: luminance or illuminance in ten stepped bands with a legend, the view
//! lighting engineers read values from.
//!
//! The scale is linear from 0 to a "nice" top (1, 2, 2.5 or 5 x 10^k) at or above the 99th
//! percentile of the quantity over the pixels that see a surface, so one hot spot does not
//! squash the rest; values above the top show white, pixels that see nothing show black.
//! The legend strip is drawn to the right of the picture: the unit at the top, the bands,
//! and the eleven band limits labelled on the boundaries between bands.

use super::font::draw_text;
use super::raster::{NO_PATCH, Visibility};
use super::shade::Frame;

/// What the false-colour view shows.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Quantity {
    /// Luminance of the visible surface, cd/m^2.
    Luminance,
    /// Illuminance on the visible surface, lux.
    Illuminance,
}

impl Quantity {
    /// The unit as printed in the legend.
    pub fn unit(self) -> &'static str {
        match self {
            Quantity::Luminance => "cd/m2",
            Quantity::Illuminance => "lx",
        }
    }
}

/// Ten band colours, low to high (dark blue, blue, cyan, green, yellow-green, yellow,
/// orange, red, magenta, pink).
const BANDS: [[u8; 3]; 10] = [
    [20, 20, 120],
    [30, 70, 220],
    [0, 170, 230],
    [0, 180, 90],
    [140, 210, 40],
    [250, 230, 30],
    [250, 150, 20],
    [230, 40, 30],
    [200, 30, 160],
    [250, 150, 220],
];

/// Width of the legend strip, pixels.
pub const LEGEND_PX: u32 = 72;

/// The smallest of 1, 2, 2.5, 5 x 10^k at or above `x` (x > 0).
pub fn nice_ceiling(x: f64) -> f64 {
    if !(x.is_finite() && x > 0.0) {
        return 1.0;
    }
    let e = x.log10().floor();
    let base = 10f64.powf(e);
    for m in [1.0, 2.0, 2.5, 5.0, 10.0] {
        if m * base >= x * (1.0 - 1e-12) {
            return m * base;
        }
    }
    10.0 * base
}

/// The value of `q` at pixel `i`.
fn value(frame: &Frame, q: Quantity, i: usize) -> f64 {
    match q {
        Quantity::Luminance => frame.luminance(i),
        Quantity::Illuminance => frame.illuminance_lux[i],
    }
}

/// The top of the scale for `frame`: nice ceiling of the 99th percentile over seen pixels.
pub fn auto_top(frame: &Frame, vis: &Visibility, q: Quantity) -> f64 {
    let mut v: Vec<f64> = (0..vis.len())
        .filter(|&i| vis.patch[i] != NO_PATCH)
        .map(|i| value(frame, q, i))
        .collect();
    if v.is_empty() {
        return 1.0;
    }
    v.sort_by(f64::total_cmp);
    let k = ((v.len() - 1) as f64 * 0.99).round() as usize;
    nice_ceiling(v[k])
}

/// A label for a band bound: at most 4 characters where possible.
fn label(x: f64) -> String {
    if x >= 10_000.0 {
        format!("{}k", crate::util::fixed(x / 1000.0, 0))
    } else if x >= 10.0 || x == 0.0 {
        crate::util::fixed(x, 0)
    } else if x >= 1.0 {
        crate::util::fixed(x, 1)
    } else {
        crate::util::fixed(x, 2)
    }
}

/// Where the legend puts things, for a picture `height` pixels high.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct LegendLayout {
    /// Font scale (each 3x5 glyph pixel is `scale` x `scale`).
    pub scale: u32,
    /// Top row of the unit.
    pub unit_y: u32,
    /// Row of the boundary at the top of the scale; boundary k (value top x (10 - k) / 10)
    /// is at `first_limit_y + k * band_h`.
    pub first_limit_y: u32,
    /// Rows per band.
    pub band_h: u32,
}

impl LegendLayout {
    /// The layout: the font as large as the strip allows for the height (legible beside
    /// a big picture), a margin above the unit, and half a glyph's room beyond the top and
    /// bottom limits, so that their labels, centred on the limits, are never cut off.
    pub fn for_height(height: u32) -> LegendLayout {
        let scale = match height {
            0..120 => 1,
            120..480 => 2,
            _ => 3,
        };
        let glyph_h = 5 * scale;
        let unit_y = 2 * scale;
        let first_limit_y = unit_y + glyph_h + 2 * scale + glyph_h / 2 + 1;
        let last = height.saturating_sub(2 * scale + glyph_h / 2 + 2);
        let band_h = (last.saturating_sub(first_limit_y) / 10).max(1);
        LegendLayout {
            scale,
            unit_y,
            first_limit_y,
            band_h,
        }
    }
}

type Rect = (std::ops::Range<u32>, std::ops::Range<u32>);

/// Paint the pixels of `(xs, ys)` (clipped to the buffer) in `c`.
fn fill(buf: &mut [u8], (ow, h): (u32, u32), (xs, ys): Rect, c: [u8; 3]) {
    for y in ys.start..ys.end.min(h) {
        for x in xs.start..xs.end.min(ow) {
            let o = (y as usize * ow as usize + x as usize) * 3;
            buf[o..o + 3].copy_from_slice(&c);
        }
    }
}

/// Draw the legend strip into columns `x0..` of `buf` (packed RGB8, `(width, height)`):
/// white, the unit on top, the ten bands from high (top) to low, and each of the eleven
/// band limits labelled on its boundary with a tick, so a label is a limit, not a band's
/// centre.
pub fn draw_legend(buf: &mut [u8], (ow, h): (u32, u32), x0: u32, q: Quantity, top: f64) {
    for y in 0..h as usize {
        for x in x0 as usize..ow as usize {
            let o = (y * ow as usize + x) * 3;
            buf[o..o + 3].copy_from_slice(&[255, 255, 255]);
        }
    }
    let l = LegendLayout::for_height(h);
    let glyph_h = 5 * l.scale;
    draw_text(
        buf,
        (ow, h),
        (x0 + 4, l.unit_y),
        l.scale,
        q.unit(),
        [0, 0, 0],
    );
    for b in 0..10u32 {
        let y0 = l.first_limit_y + b * l.band_h;
        fill(
            buf,
            (ow, h),
            (x0 + 4..x0 + 18, y0..y0 + l.band_h),
            BANDS[9 - b as usize],
        );
    }
    for k in 0..=10u32 {
        let y = l.first_limit_y + k * l.band_h;
        fill(buf, (ow, h), (x0 + 18..x0 + 21, y..y + 1), [0, 0, 0]);
        let value = top * f64::from(10 - k) / 10.0;
        let ty = y.saturating_sub(glyph_h / 2);
        draw_text(
            buf,
            (ow, h),
            (x0 + 22, ty),
            l.scale,
            &label(value),
            [0, 0, 0],
        );
    }
}

/// Render the false-colour picture with its legend: packed RGB8 of size
/// `(width + LEGEND_PX) x height`, and the scale top used.
pub fn falsecolor(
    frame: &Frame,
    vis: &Visibility,
    q: Quantity,
    top: Option<f64>,
) -> (Vec<u8>, u32, f64) {
    let top = top
        .filter(|t| t.is_finite() && *t > 0.0)
        .unwrap_or_else(|| auto_top(frame, vis, q));
    let w = frame.width;
    let h = frame.height;
    let ow = w + LEGEND_PX;
    let mut buf = vec![0u8; ow as usize * h as usize * 3];
    for y in 0..h as usize {
        for x in 0..w as usize {
            let i = y * w as usize + x;
            let c = if vis.patch[i] == NO_PATCH {
                [0, 0, 0]
            } else {
                let t = value(frame, q, i) / top;
                if t > 1.0 {
                    [255, 255, 255]
                } else {
                    BANDS[((t * 10.0).floor() as usize).min(9)]
                }
            };
            let o = (y * ow as usize + x) * 3;
            buf[o..o + 3].copy_from_slice(&c);
        }
    }
    draw_legend(&mut buf, (ow, h), w, q, top);
    (buf, ow, top)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nice_ceilings() {
        assert_eq!(nice_ceiling(0.9), 1.0);
        assert_eq!(nice_ceiling(1.0), 1.0);
        assert_eq!(nice_ceiling(1.01), 2.0);
        assert_eq!(nice_ceiling(230.0), 250.0);
        assert_eq!(nice_ceiling(251.0), 500.0);
        assert_eq!(nice_ceiling(501.0), 1000.0);
    }
}
