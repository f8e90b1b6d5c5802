//! Built-in furniture as axis-aligned boxes in the object's local frame, and the faces of
//! those boxes that nobody can see.

use glam::DVec3;

use crate::scene::{Chair, Table};

/// An axis-aligned box, local frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Block {
    pub min: DVec3,
    pub max: DVec3,
}

/// One face of a block: corners counter-clockwise seen from outside.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Face {
    pub corners: [DVec3; 4],
    /// Outward axis: 0, 1, 2 for x, y, z.
    pub axis: usize,
    /// +1 for the face at `max`, -1 for the face at `min`.
    pub side: i8,
}

/// The six faces of a box, outward, in the order -x, +x, -y, +y, -z, +z.
pub fn box_faces(min: DVec3, max: DVec3) -> [Face; 6] {
    let mut out = [Face {
        corners: [DVec3::ZERO; 4],
        axis: 0,
        side: 1,
    }; 6];
    for k in 0..3 {
        let (a, b) = ((k + 1) % 3, (k + 2) % 3);
        for (s, side) in [(0usize, -1i8), (1, 1)] {
            let at = |ua: f64, ub: f64| {
                let mut p = DVec3::ZERO;
                p[k] = if side > 0 { max[k] } else { min[k] };
                p[a] = ua;
                p[b] = ub;
                p
            };
            let (a0, a1, b0, b1) = (min[a], max[a], min[b], max[b]);
            let corners = if side > 0 {
                [at(a0, b0), at(a1, b0), at(a1, b1), at(a0, b1)]
            } else {
                [at(a0, b0), at(a0, b1), at(a1, b1), at(a1, b0)]
            };
            out[2 * k + s] = Face {
                corners,
                axis: k,
                side,
            };
        }
    }
    out
}

/// The blocks of a table: the top, then the legs (-x-y, +x-y, +x+y, -x+y).
pub fn table_blocks(t: &Table) -> Vec<Block> {
    let (w, d) = (t.top_size_m[0] / 2.0, t.top_size_m[1] / 2.0);
    let under = t.height_m - t.top_thickness_m;
    let mut out = vec![Block {
        min: DVec3::new(-w, -d, under),
        max: DVec3::new(w, d, t.height_m),
    }];
    legs(
        &mut out,
        w - t.leg_inset_m,
        d - t.leg_inset_m,
        t.leg_size_m,
        under,
    );
    out
}

/// The blocks of a chair: the seat, the legs, the backrest (on the seat's +y edge).
pub fn chair_blocks(c: &Chair) -> Vec<Block> {
    let (w, d) = (c.seat_size_m[0] / 2.0, c.seat_size_m[1] / 2.0);
    let under = c.seat_height_m - c.seat_thickness_m;
    let mut out = vec![Block {
        min: DVec3::new(-w, -d, under),
        max: DVec3::new(w, d, c.seat_height_m),
    }];
    legs(&mut out, w, d, c.leg_size_m, under);
    out.push(Block {
        min: DVec3::new(-w, d - c.back_thickness_m, c.seat_height_m),
        max: DVec3::new(w, d, c.back_height_m),
    });
    out
}

/// Four square legs of side `s` from the floor to `top`, outer faces at x = ±ox, y = ±oy.
fn legs(out: &mut Vec<Block>, ox: f64, oy: f64, s: f64, top: f64) {
    for (sx, sy) in [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)] {
        let x = if sx < 0.0 {
            (-ox, -ox + s)
        } else {
            (ox - s, ox)
        };
        let y = if sy < 0.0 {
            (-oy, -oy + s)
        } else {
            (oy - s, oy)
        };
        out.push(Block {
            min: DVec3::new(x.0, y.0, 0.0),
            max: DVec3::new(x.1, y.1, top),
        });
    }
}

/// Whether face `f` of block `i` lies on or inside another block and within that block's
/// extent on the face's two other axes: then it is covered (a leg's top under the table top,
/// the backrest's bottom on the seat) and nothing can see it.
pub fn covered(blocks: &[Block], i: usize, f: &Face) -> bool {
    let me = blocks[i];
    let scale = blocks
        .iter()
        .map(|b| b.min.abs().max(b.max.abs()).max_element())
        .fold(0.0, f64::max);
    let eps = 1e-9 * scale.max(1e-300);
    let k = f.axis;
    let (a, b) = ((k + 1) % 3, (k + 2) % 3);
    let c = if f.side > 0 { me.max[k] } else { me.min[k] };
    blocks.iter().enumerate().any(|(j, o)| {
        j != i
            && o.min[k] - eps <= c
            && c <= o.max[k] + eps
            && o.min[a] - eps <= me.min[a]
            && me.max[a] <= o.max[a] + eps
            && o.min[b] - eps <= me.min[b]
            && me.max[b] <= o.max[b] + eps
    })
}
