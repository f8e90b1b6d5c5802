//! Run reports: timings per stage, peak memory, final errors (`--json`), the HTML report of
//! `candela demo`, and `histogram.csv`.

use std::fmt::Write;
use std::time::Instant;

use serde::Serialize;

use crate::plot::escape as xml_escape;
use crate::render::gate::Gate;
use crate::render::histogram::Histogram;
use crate::util::{fixed, json_f64};

/// Wall time per stage, in the order the stages ran.
#[derive(Debug, Clone, Default)]
pub struct Timings {
    stages: Vec<(String, f64)>,
}

impl Timings {
    /// No stages yet.
    pub fn new() -> Self {
        Self::default()
    }
    /// Run `f` as stage `name` and record its wall time.
    pub fn time<T>(&mut self, name: &str, f: impl FnOnce() -> T) -> T {
        let t = Instant::now();
        let out = f();
        self.stages.push((name.into(), t.elapsed().as_secs_f64()));
        out
    }
    /// Record a stage timed elsewhere.
    pub fn record(&mut self, name: &str, seconds: f64) {
        self.stages.push((name.into(), seconds));
    }
    /// (stage, seconds) in run order.
    pub fn stages(&self) -> &[(String, f64)] {
        &self.stages
    }
}

/// Peak resident memory of this process, bytes (`VmHWM` of /proc/self/status; `None` where
/// there is no /proc).
pub fn peak_memory_bytes() -> Option<u64> {
    let s = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = s.lines().find(|l| l.starts_with("VmHWM:"))?;
    let kb: u64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kb * 1024)
}

/// One stage's time in the JSON report.
#[derive(Debug, Serialize)]
pub struct StageTime {
    /// Stage name.
    pub stage: String,
    /// Wall time, s (4 significant digits).
    pub seconds: f64,
}

/// The `--json` report of `render` and `demo`.
#[derive(Debug, Serialize)]
pub struct RunReport {
    /// Stages that ran, in order, with their wall times.
    pub stages: Vec<StageTime>,
    /// Peak resident memory, bytes.
    pub peak_memory_bytes: Option<u64>,
    /// Patches in the mesh.
    pub patches: usize,
    /// Iterations of the solver at the stop (None when the solve was read from a dump).
    pub iterations: Option<usize>,
    /// Checkpoints the gate took.
    pub checkpoints: usize,
    /// The stop rule.
    pub stop_rule: String,
    /// Unshot flux fraction at the stop.
    pub unshot_fraction: Option<f64>,
    /// Estimated remaining error at the stop.
    pub estimated_error: Option<f64>,
    /// Last change of the mean per region, as a fraction.
    pub histogram_change: Option<f64>,
    /// Mean luminance per region at the stop, cd/m^2 (region order).
    pub region_means_cd_m2: Vec<(String, f64)>,
    /// Files written.
    pub outputs: Vec<String>,
    /// Warnings.
    pub warnings: Vec<String>,
}

impl RunReport {
    /// Fill the timing and memory fields.
    pub fn timings(t: &Timings) -> (Vec<StageTime>, Option<u64>) {
        (
            t.stages()
                .iter()
                .map(|(s, x)| StageTime {
                    stage: s.clone(),
                    seconds: json_f64(*x, 4),
                })
                .collect(),
            peak_memory_bytes(),
        )
    }
}

/// `histogram.csv`: one row per bin with its luminance edges and the count per region.
pub fn histogram_csv(names: &[String], hists: &[Histogram]) -> String {
    let mut s = String::from("bin,lo_cd_m2,hi_cd_m2");
    for n in names {
        let _ = write!(s, ",count_{n}");
    }
    s.push('\n');
    let Some(h0) = hists.first() else {
        return s;
    };
    for b in 0..h0.counts.len() {
        let _ = write!(s, "{b},{},{}", sig(h0.edge(b)), sig(h0.edge(b + 1)));
        for h in hists {
            let _ = write!(s, ",{}", h.counts[b]);
        }
        s.push('\n');
    }
    s
}

/// A positive value with 6 significant digits, fixed notation.
fn sig(x: f64) -> String {
    if x <= 0.0 {
        return "0".into();
    }
    let d = (5 - x.log10().floor() as i64).clamp(0, 12) as usize;
    fixed(x, d)
}

/// A picture in the HTML report.
#[derive(Debug, Clone)]
pub struct Picture {
    /// File name relative to the report.
    pub file: String,
    /// Caption.
    pub caption: String,
}

/// The short HTML report of `candela demo`: the pictures, then the table of checkpoints
/// (for each checkpoint the mean on each region and its change), then the stop.
pub fn html_report(
    title: &str,
    intro: &str,
    pictures: &[Picture],
    gate: &Gate,
    notes: &[String],
) -> String {
    let mut s = String::new();
    let _ = write!(
        s,
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>{t}</title>\n<style>\
         body{{font-family:sans-serif;max-width:1100px;margin:2em auto;color:#222}}\
         figure{{display:inline-block;margin:0 1em 1em 0;vertical-align:top}}\
         img{{max-width:520px;border:1px solid #ccc}}\
         table{{border-collapse:collapse;font-size:13px}}td,th{{border:1px solid #ccc;padding:2px 6px;text-align:right}}\
         tr.stop{{background:#ffe9a8}}</style></head><body>\n<h1>{t}</h1>\n<p>{i}</p>\n",
        t = xml_escape(title),
        i = xml_escape(intro)
    );
    for p in pictures {
        let _ = writeln!(
            s,
            "<figure><img src=\"{}\" alt=\"{c}\"><figcaption>{c}</figcaption></figure>",
            xml_escape(&p.file),
            c = xml_escape(&p.caption)
        );
    }
    s.push_str("<h2>Checkpoints</h2>\n<p>Mean luminance of each region (cd/m&sup2;, linear, without the ambient term) at every checkpoint and its change against the previous checkpoint.</p>\n<table>\n<tr><th>iteration</th><th>seconds</th>");
    for r in &gate.regions {
        let _ = write!(s, "<th>{0} mean</th><th>{0} change %</th>", xml_escape(r));
    }
    s.push_str("<th>unshot</th><th>est. error</th><th>stop</th></tr>\n");
    for row in &gate.rows {
        let _ = write!(
            s,
            "<tr{}><td>{}</td><td>{}</td>",
            if row.stop { " class=\"stop\"" } else { "" },
            row.progress.iteration,
            fixed(row.progress.seconds, 3)
        );
        for (m, c) in row.mean_cd_m2.iter().zip(&row.change) {
            let c = c.map(|c| fixed(c * 100.0, 3)).unwrap_or_default();
            let _ = write!(s, "<td>{}</td><td>{c}</td>", fixed(*m, 4));
        }
        let _ = writeln!(
            s,
            "<td>{}</td><td>{}</td><td>{}</td></tr>",
            fixed(row.progress.unshot_fraction * 100.0, 3) + "%",
            fixed(row.progress.estimated_error * 100.0, 3) + "%",
            if row.stop { "stop" } else { "" }
        );
    }
    s.push_str("</table>\n");
    if !notes.is_empty() {
        s.push_str("<ul>\n");
        for n in notes {
            let _ = writeln!(s, "<li>{}</li>", xml_escape(n));
        }
        s.push_str("</ul>\n");
    }
    s.push_str("</body></html>\n");
    s
}
