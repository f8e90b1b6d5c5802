//! A small SVG writer whose output depends only on what is drawn.
//!
//! Every coordinate goes through [`crate::util::fixed`] with [`DECIMALS`] decimals, so the
//! same drawing gives the same bytes on every machine, and `-0` never appears. Text names
//! an explicit font list ([`FONT_FAMILY`]): a bare `sans-serif` renders as nothing in
//! renderers that map it to a font that is not installed (resvg does, to Arial).

use std::fmt::Write;

use crate::util::fixed;

/// Decimals for coordinates and lengths: 0.01 px is far below what any viewer shows.
pub const DECIMALS: usize = 2;

/// Fonts found on Debian (DejaVu, Liberation), Windows and macOS (Arial, Helvetica), then
/// the generic family as a last resort.
pub const FONT_FAMILY: &str = "DejaVu Sans, Liberation Sans, Arial, Helvetica, sans-serif";

/// A number as it appears in the SVG.
pub fn num(x: f64) -> String {
    fixed(x, DECIMALS)
}

/// Escape text for element content and attribute values.
pub fn escape(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for ch in s.chars() {
        match ch {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&#39;"),
            // XML 1.0 forbids most control characters, even escaped.
            c if (c as u32) < 0x20 && c != '\n' && c != '\t' => out.push(' '),
            c => out.push(c),
        }
    }
    out
}

/// Horizontal anchor of a label.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Anchor {
    /// Text starts at the point.
    Start,
    /// Text is centred on the point.
    Middle,
    /// Text ends at the point.
    End,
}

impl Anchor {
    fn as_str(self) -> &'static str {
        match self {
            Anchor::Start => "start",
            Anchor::Middle => "middle",
            Anchor::End => "end",
        }
    }
}

/// Text with control characters (not allowed in XML, even escaped) replaced by spaces,
/// for backends that escape markup but not those.
pub fn clean_text(s: &str) -> String {
    s.chars()
        .map(|c| if c.is_control() { ' ' } else { c })
        .collect()
}

/// At most `max_chars` characters: longer text is cut at a word boundary where one is
/// near, and ends with an ellipsis (names in IES files run to several hundred characters).
pub fn ellipsize(s: &str, max_chars: usize) -> String {
    let s = s.trim();
    if s.chars().count() <= max_chars {
        return s.to_string();
    }
    let cut: String = s.chars().take(max_chars.saturating_sub(1)).collect();
    let keep = match cut.rfind(' ') {
        Some(i) if i * 4 >= cut.len() * 3 => &cut[..i],
        _ => &cut[..],
    };
    format!("{}\u{2026}", keep.trim_end())
}

/// How a line is stroked.
#[derive(Debug, Clone, PartialEq)]
pub struct Stroke {
    /// A CSS colour (`#rrggbb`).
    pub color: &'static str,
    /// Width in px.
    pub width: f64,
    /// Dash and gap lengths in px; empty for a solid line.
    pub dash: Vec<f64>,
}

impl Stroke {
    /// A solid line.
    pub fn solid(color: &'static str, width: f64) -> Self {
        Stroke {
            color,
            width,
            dash: Vec::new(),
        }
    }
    /// A dashed line.
    pub fn dashed(color: &'static str, width: f64, dash: &[f64]) -> Self {
        Stroke {
            color,
            width,
            dash: dash.to_vec(),
        }
    }
    fn attrs(&self) -> String {
        let mut s = format!(
            "fill=\"none\" stroke=\"{}\" stroke-width=\"{}\"",
            self.color,
            num(self.width)
        );
        if !self.dash.is_empty() {
            let d: Vec<String> = self.dash.iter().map(|&x| num(x)).collect();
            let _ = write!(s, " stroke-dasharray=\"{}\"", d.join(" "));
        }
        s
    }
}

/// An SVG document being written, `width` x `height` px with a matching viewBox, so one
/// user unit is one pixel when rendered at its natural size.
#[derive(Debug)]
pub struct Svg {
    out: String,
    depth: usize,
}

impl Svg {
    /// Start a document. `title` becomes the `<title>` element (shown as a tooltip and
    /// read by screen readers).
    pub fn new(width: f64, height: f64, title: &str) -> Self {
        let mut out = String::new();
        let _ = write!(
            out,
            "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{w}\" height=\"{h}\" \
             viewBox=\"0 0 {w} {h}\" font-family=\"{FONT_FAMILY}\">\n<title>{}</title>\n",
            escape(title),
            w = num(width),
            h = num(height),
        );
        Svg { out, depth: 0 }
    }

    fn line_start(&mut self) {
        for _ in 0..self.depth {
            self.out.push_str("  ");
        }
    }

    /// Open a `<g>` with raw attributes (written by this module's callers from fixed
    /// strings; never user text).
    pub fn group(&mut self, attrs: &str) {
        self.line_start();
        if attrs.is_empty() {
            self.out.push_str("<g>\n");
        } else {
            let _ = writeln!(self.out, "<g {attrs}>");
        }
        self.depth += 1;
    }

    /// Close the innermost `<g>`.
    pub fn end_group(&mut self) {
        self.depth = self.depth.saturating_sub(1);
        self.line_start();
        self.out.push_str("</g>\n");
    }

    /// A filled rectangle.
    pub fn rect(&mut self, x: f64, y: f64, w: f64, h: f64, fill: &str) {
        self.line_start();
        let _ = writeln!(
            self.out,
            "<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"{fill}\"/>",
            num(x),
            num(y),
            num(w),
            num(h)
        );
    }

    /// A stroked circle, not filled.
    pub fn circle(&mut self, cx: f64, cy: f64, r: f64, stroke: &Stroke) {
        self.line_start();
        let _ = writeln!(
            self.out,
            "<circle cx=\"{}\" cy=\"{}\" r=\"{}\" {}/>",
            num(cx),
            num(cy),
            num(r),
            stroke.attrs()
        );
    }

    /// A filled dot (a marker for a measured point).
    pub fn dot(&mut self, cx: f64, cy: f64, r: f64, fill: &str) {
        self.line_start();
        let _ = writeln!(
            self.out,
            "<circle cx=\"{}\" cy=\"{}\" r=\"{}\" fill=\"{fill}\"/>",
            num(cx),
            num(cy),
            num(r)
        );
    }

    /// The lower half of a circle (y below the centre), stroked.
    pub fn lower_half_circle(&mut self, cx: f64, cy: f64, r: f64, stroke: &Stroke) {
        self.line_start();
        // Sweep flag 0 runs counter-clockwise on screen: from the left point via the bottom.
        let _ = writeln!(
            self.out,
            "<path d=\"M{} {}A{} {} 0 0 0 {} {}\" {}/>",
            num(cx - r),
            num(cy),
            num(r),
            num(r),
            num(cx + r),
            num(cy),
            stroke.attrs()
        );
    }

    /// A straight line.
    pub fn line(&mut self, x1: f64, y1: f64, x2: f64, y2: f64, stroke: &Stroke) {
        self.line_start();
        let _ = writeln!(
            self.out,
            "<line x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" {}/>",
            num(x1),
            num(y1),
            num(x2),
            num(y2),
            stroke.attrs()
        );
    }

    /// A polyline through `points` (at least two, or nothing is drawn).
    pub fn polyline(&mut self, points: &[(f64, f64)], stroke: &Stroke) {
        if points.len() < 2 {
            return;
        }
        let mut d = String::with_capacity(points.len() * 14);
        for (k, &(x, y)) in points.iter().enumerate() {
            d.push(if k == 0 { 'M' } else { 'L' });
            d.push_str(&num(x));
            d.push(' ');
            d.push_str(&num(y));
        }
        self.line_start();
        let _ = writeln!(self.out, "<path d=\"{d}\" {}/>", stroke.attrs());
    }

    /// A text label of `size` px at (x, y), vertically centred on y.
    pub fn text(&mut self, x: f64, y: f64, size: f64, anchor: Anchor, content: &str) {
        self.text_styled(x, y, size, anchor, "#333333", "", content);
    }

    /// A text label with a fill colour and extra raw attributes (e.g. `font-weight="bold"`).
    #[allow(clippy::too_many_arguments)]
    pub fn text_styled(
        &mut self,
        x: f64,
        y: f64,
        size: f64,
        anchor: Anchor,
        fill: &str,
        extra: &str,
        content: &str,
    ) {
        self.line_start();
        // dy instead of dominant-baseline: older viewers ignore the latter.
        let _ = writeln!(
            self.out,
            "<text x=\"{}\" y=\"{}\" dy=\"0.35em\" font-size=\"{}\" text-anchor=\"{}\" fill=\"{fill}\"{}{}>{}</text>",
            num(x),
            num(y),
            num(size),
            anchor.as_str(),
            if extra.is_empty() { "" } else { " " },
            extra,
            escape(content)
        );
    }

    /// Close all groups and the document.
    pub fn finish(mut self) -> String {
        while self.depth > 0 {
            self.end_group();
        }
        self.out.push_str("</svg>\n");
        self.out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn escapes_markup_and_controls() {
        assert_eq!(escape("a<b>&\"c'\u{1}"), "a&lt;b&gt;&amp;&quot;c&#39; ");
    }

    #[test]
    fn long_text_is_cut_with_an_ellipsis() {
        assert_eq!(ellipsize("short", 10), "short");
        // A word boundary is used when it keeps three quarters of the room, else not.
        assert_eq!(ellipsize("one two three four", 16), "one two three\u{2026}");
        assert_eq!(ellipsize("one two three four", 12), "one two thr\u{2026}");
        assert_eq!(ellipsize("abcdefghijkl", 6), "abcde\u{2026}");
        assert_eq!(
            ellipsize("\u{e9}\u{e9}\u{e9}\u{e9}", 3),
            "\u{e9}\u{e9}\u{2026}"
        );
    }

    #[test]
    fn writes_fixed_decimals() {
        let mut s = Svg::new(10.0, 10.0, "t");
        s.line(-0.0001, 1.0 / 3.0, 2.0, 3.0, &Stroke::solid("#000000", 1.0));
        let out = s.finish();
        assert!(out.contains("x1=\"0.00\" y1=\"0.33\""), "{out}");
    }
}
