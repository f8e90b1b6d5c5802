//! Issue 13.23: the false-colour legend. Its unit reads "lx" (an `l` unlike a `1`), it
//! sits inside a margin, and its labels are the band limits, each centred on the
//! boundary between two bands, with nothing cut off at the top or the bottom.

use candela::render::falsecolor::{LegendLayout, Quantity, draw_legend};

const STRIP: u32 = 72;

fn ink_rows(buf: &[u8], (w, h): (u32, u32), xs: std::ops::Range<u32>) -> Vec<u32> {
    (0..h)
        .filter(|&y| {
            xs.clone().any(|x| {
                let o = (y as usize * w as usize + x as usize) * 3;
                buf[o..o + 3] == [0, 0, 0]
            })
        })
        .collect()
}

#[test]
fn the_legend_labels_band_limits_on_their_boundaries_inside_a_margin() {
    for h in [100u32, 180, 300, 600] {
        let mut buf = vec![0u8; (STRIP * h * 3) as usize];
        draw_legend(&mut buf, (STRIP, h), 0, Quantity::Illuminance, 500.0);
        let l = LegendLayout::for_height(h);
        let glyph_h = 5 * l.scale;
        // Label column (right of the ticks): its ink is the unit, then 11 labels.
        let rows = ink_rows(&buf, (STRIP, h), 22..STRIP);
        assert!(rows[0] >= 2, "h {h}: no margin above the unit");
        assert!(
            *rows.last().unwrap() <= h - 2,
            "h {h}: bottom label cut off"
        );
        let unit_rows = l.unit_y..l.unit_y + glyph_h;
        for k in 0..=10u32 {
            let y = l.first_limit_y + k * l.band_h;
            // The boundary: the band colour changes there (or the strip ends).
            let at = |yy: u32| {
                let o = (yy as usize * STRIP as usize + 10) * 3;
                [buf[o], buf[o + 1], buf[o + 2]]
            };
            if k > 0 && k < 10 {
                assert_ne!(at(y - 1), at(y), "h {h}: limit {k} is not a band boundary");
            }
            // A label centred on it: ink both above and below the boundary row.
            let window = y.saturating_sub(glyph_h / 2)..y + glyph_h / 2 + 1;
            let ink: Vec<u32> = rows
                .iter()
                .copied()
                .filter(|r| window.contains(r))
                .collect();
            assert!(
                ink.first().is_some_and(|&r| r < y) && ink.last().is_some_and(|&r| r > y),
                "h {h}: label of limit {k} is not centred on row {y}: {ink:?}"
            );
        }
        // All ink is the unit or a label on a limit.
        for r in &rows {
            let on_limit = (0..=10u32).any(|k| {
                let y = l.first_limit_y + k * l.band_h;
                r + glyph_h / 2 >= y && *r <= y + glyph_h / 2
            });
            assert!(
                unit_rows.contains(r) || on_limit,
                "h {h}: stray ink at row {r}"
            );
        }
        if h >= 120 {
            assert!(l.scale >= 2, "h {h}: a legible font beside a big picture");
        }
    }
}

#[test]
fn the_unit_lx_does_not_read_1x() {
    // Draw "l" and "1" and compare their pixels.
    let draw = |s: &str| {
        let mut buf = vec![255u8; 8 * 8 * 3];
        candela::render::font::draw_text(&mut buf, (8, 8), (0, 0), 1, s, [0, 0, 0]);
        buf
    };
    assert_ne!(draw("l"), draw("1"));
}
