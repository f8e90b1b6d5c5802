//! The convergence chart (hand-written SVG): mean brightness per region and its change per
//! checkpoint, against iterations (left) and against seconds (right). Changes are on a log
//! axis with the histogram threshold drawn as a dashed line, so one sees where the rule fired
//! and how far the estimated error still was.

use std::fmt::Write;

use crate::plot::escape;
use crate::render::gate::Gate;
use crate::util::fixed;

const W: f64 = 960.0;
const H: f64 = 640.0;
const PANEL_W: f64 = 400.0;
const PANEL_H: f64 = 220.0;
const COLOURS: [&str; 6] = [
    "#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b",
];

/// One panel's axis mapping.
struct Panel {
    x0: f64,
    y0: f64,
    xmax: f64,
    ylo: f64,
    yhi: f64,
    log: bool,
}

impl Panel {
    fn px(&self, x: f64) -> f64 {
        self.x0 + PANEL_W * if self.xmax > 0.0 { x / self.xmax } else { 0.0 }
    }
    fn py(&self, y: f64) -> f64 {
        let t = if self.log {
            let y = y.max(self.ylo);
            (y / self.ylo).ln() / (self.yhi / self.ylo).ln()
        } else if self.yhi > self.ylo {
            (y - self.ylo) / (self.yhi - self.ylo)
        } else {
            0.0
        };
        self.y0 + PANEL_H * (1.0 - t.clamp(0.0, 1.0))
    }
}

fn frame(s: &mut String, p: &Panel, title: &str, xlabel: &str, ylabel: &str) {
    let _ = write!(
        s,
        r##"<rect x="{}" y="{}" width="{PANEL_W}" height="{PANEL_H}" fill="none" stroke="#444"/>
<text x="{}" y="{}" font-size="13" text-anchor="middle">{title}</text>
<text x="{}" y="{}" font-size="11" text-anchor="middle">{xlabel}</text>
<text x="{}" y="{}" font-size="11" text-anchor="middle" transform="rotate(-90 {} {})">{ylabel}</text>
"##,
        p.x0,
        p.y0,
        p.x0 + PANEL_W / 2.0,
        p.y0 - 8.0,
        p.x0 + PANEL_W / 2.0,
        p.y0 + PANEL_H + 30.0,
        p.x0 - 48.0,
        p.y0 + PANEL_H / 2.0,
        p.x0 - 48.0,
        p.y0 + PANEL_H / 2.0
    );
    // Ticks: x at 0, 1/2, 1; y at ends (and decades when log).
    for k in 0..=4 {
        let x = p.xmax * k as f64 / 4.0;
        let label = if p.xmax >= 10.0 {
            fixed(x, 0)
        } else {
            fixed(x, 2)
        };
        let _ = writeln!(
            s,
            r#"<text x="{}" y="{}" font-size="10" text-anchor="middle">{label}</text>"#,
            fixed(p.px(x), 1),
            p.y0 + PANEL_H + 14.0
        );
    }
    let ys: Vec<f64> = if p.log {
        let mut v = Vec::new();
        let mut d = 10f64.powf(p.ylo.log10().ceil());
        while d <= p.yhi * 1.0001 {
            v.push(d);
            d *= 10.0;
        }
        v
    } else {
        (0..=4)
            .map(|k| p.ylo + (p.yhi - p.ylo) * k as f64 / 4.0)
            .collect()
    };
    for y in ys {
        let label = if p.log {
            format!("{}%", trim(y))
        } else {
            trim(y)
        };
        let (tx, ty, ly) = (p.x0 - 4.0, fixed(p.py(y) + 3.0, 1), fixed(p.py(y), 1));
        let (lx0, lx1) = (p.x0, p.x0 + PANEL_W);
        let _ = writeln!(
            s,
            r##"<text x="{tx}" y="{ty}" font-size="10" text-anchor="end">{label}</text>
<line x1="{lx0}" x2="{lx1}" y1="{ly}" y2="{ly}" stroke="#ddd"/>"##
        );
    }
}

fn trim(y: f64) -> String {
    if y >= 100.0 {
        fixed(y, 0)
    } else if y >= 1.0 {
        fixed(y, 1)
    } else if y >= 0.01 {
        fixed(y, 3)
    } else {
        format!("{y:.0e}")
    }
}

fn polyline(s: &mut String, pts: &[(f64, f64)], colour: &str) {
    if pts.is_empty() {
        return;
    }
    let d: Vec<String> = pts
        .iter()
        .map(|(x, y)| format!("{},{}", fixed(*x, 1), fixed(*y, 1)))
        .collect();
    let _ = writeln!(
        s,
        r#"<polyline points="{}" fill="none" stroke="{colour}" stroke-width="1.5"/>"#,
        d.join(" ")
    );
    for (x, y) in pts {
        let _ = writeln!(
            s,
            r#"<circle cx="{}" cy="{}" r="2" fill="{colour}"/>"#,
            fixed(*x, 1),
            fixed(*y, 1)
        );
    }
}

/// The convergence chart of a finished gate, as SVG text.
pub fn convergence_svg(gate: &Gate) -> String {
    let rows = &gate.rows;
    let mut s = String::new();
    let _ = writeln!(
        s,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{W}" height="{H}" viewBox="0 0 {W} {H}" font-family="sans-serif">
<rect width="{W}" height="{H}" fill="white"/>"#
    );
    let it_max = rows
        .iter()
        .map(|r| r.progress.iteration as f64)
        .fold(0.0, f64::max);
    let t_max = rows.iter().map(|r| r.progress.seconds).fold(0.0, f64::max);
    let m_max = rows
        .iter()
        .flat_map(|r| r.mean_cd_m2.iter().copied())
        .fold(0.0, f64::max);
    let mut changes: Vec<f64> = rows
        .iter()
        .flat_map(|r| r.change.iter().flatten().map(|c| c * 100.0))
        .filter(|c| *c > 0.0)
        .collect();
    if let Some(t) = gate.rule.histogram {
        changes.push(t * 100.0);
    }
    let c_hi = changes.iter().copied().fold(1.0, f64::max);
    let c_lo = changes.iter().copied().fold(c_hi, f64::min);
    let c_hi = 10f64.powf(c_hi.log10().ceil());
    let c_lo = 10f64.powf(c_lo.log10().floor()).min(c_hi / 10.0);
    let panels = [
        (
            80.0,
            40.0,
            it_max,
            false,
            "mean luminance vs iterations",
            "iteration",
            "cd/m2",
        ),
        (
            540.0,
            40.0,
            t_max,
            false,
            "mean luminance vs time",
            "seconds",
            "cd/m2",
        ),
        (
            80.0,
            360.0,
            it_max,
            true,
            "change per checkpoint vs iterations",
            "iteration",
            "change",
        ),
        (
            540.0,
            360.0,
            t_max,
            true,
            "change per checkpoint vs time",
            "seconds",
            "change",
        ),
    ];
    for (x0, y0, xmax, log, title, xl, yl) in panels {
        let p = Panel {
            x0,
            y0,
            xmax,
            ylo: if log { c_lo } else { 0.0 },
            yhi: if log { c_hi } else { m_max.max(1e-9) * 1.05 },
            log,
        };
        frame(&mut s, &p, title, xl, yl);
        let xs: Vec<f64> = rows
            .iter()
            .map(|r| {
                if x0 < 500.0 {
                    r.progress.iteration as f64
                } else {
                    r.progress.seconds
                }
            })
            .collect();
        for (k, _) in gate.regions.iter().enumerate() {
            let colour = COLOURS[k % COLOURS.len()];
            let pts: Vec<(f64, f64)> = rows
                .iter()
                .zip(&xs)
                .filter_map(|(r, &x)| {
                    if log {
                        r.change[k].map(|c| (p.px(x), p.py(c * 100.0)))
                    } else {
                        Some((p.px(x), p.py(r.mean_cd_m2[k])))
                    }
                })
                .collect();
            polyline(&mut s, &pts, colour);
        }
        if log && let Some(t) = gate.rule.histogram {
            let y = fixed(p.py(t * 100.0), 1);
            let _ = writeln!(
                s,
                r##"<line x1="{x0}" x2="{}" y1="{y}" y2="{y}" stroke="#000" stroke-dasharray="4 3"/>"##,
                x0 + PANEL_W
            );
        }
        if let Some(stop) = rows.iter().position(|r| r.stop) {
            let x = fixed(p.px(xs[stop]), 1);
            let _ = writeln!(
                s,
                r##"<line x1="{x}" x2="{x}" y1="{y0}" y2="{}" stroke="#888" stroke-dasharray="2 2"/>"##,
                y0 + PANEL_H
            );
        }
    }
    // Legend.
    for (k, name) in gate.regions.iter().enumerate() {
        let x = 80.0 + 150.0 * k as f64;
        let _ = writeln!(
            s,
            r#"<rect x="{x}" y="{}" width="12" height="12" fill="{}"/><text x="{}" y="{}" font-size="12">{}</text>"#,
            H - 22.0,
            COLOURS[k % COLOURS.len()],
            x + 16.0,
            H - 12.0,
            escape(name)
        );
    }
    s.push_str("</svg>\n");
    s
}
