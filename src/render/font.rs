//! A 3x5 bitmap font for legend labels: digits, `.`, `-`, `>`, `/` and the letters of the
//! units (`cd/m2`, `lx`, `k`). Anything else draws as a blank.

/// Rows of a glyph, top first; bit 2 is the left column.
fn glyph(c: char) -> [u8; 5] {
    match c {
        '0' => [7, 5, 5, 5, 7],
        '1' => [2, 6, 2, 2, 7],
        '2' => [7, 1, 7, 4, 7],
        '3' => [7, 1, 7, 1, 7],
        '4' => [5, 5, 7, 1, 1],
        '5' => [7, 4, 7, 1, 7],
        '6' => [7, 4, 7, 5, 7],
        '7' => [7, 1, 1, 1, 1],
        '8' => [7, 5, 7, 5, 7],
        '9' => [7, 5, 7, 1, 7],
        '.' => [0, 0, 0, 0, 2],
        '-' => [0, 0, 7, 0, 0],
        '>' => [4, 2, 1, 2, 4],
        '/' => [1, 1, 2, 4, 4],
        'c' => [0, 7, 4, 4, 7],
        'd' => [1, 1, 7, 5, 7],
        'm' => [0, 7, 7, 5, 5],
        // Not '1' (which has a flag and a foot): a stem with a tail.
        'l' => [2, 2, 2, 2, 1],
        'x' => [0, 5, 2, 5, 5],
        'k' => [4, 5, 6, 5, 5],
        _ => [0; 5],
    }
}

/// Draw `text` into packed RGB8 `buf` (row stride `width`) at (x, y), each font pixel a
/// `scale` x `scale` block of `color`; clipped to the buffer.
pub fn draw_text(
    buf: &mut [u8],
    (width, height): (u32, u32),
    (x, y): (u32, u32),
    scale: u32,
    text: &str,
    color: [u8; 3],
) {
    for (ci, ch) in text.chars().enumerate() {
        let rows = glyph(ch);
        let gx = x + ci as u32 * 4 * scale;
        for (ry, bits) in rows.iter().enumerate() {
            for col in 0..3u32 {
                if bits & (4 >> col) == 0 {
                    continue;
                }
                for dy in 0..scale {
                    for dx in 0..scale {
                        let px = gx + col * scale + dx;
                        let py = y + ry as u32 * scale + dy;
                        if px < width && py < height {
                            let i = (py as usize * width as usize + px as usize) * 3;
                            buf[i..i + 3].copy_from_slice(&color);
                        }
                    }
                }
            }
        }
    }
}
