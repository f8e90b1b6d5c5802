//! The solve's dumps (`--dump DIR`) and reading them back (`--from DIR`).
//!
//! * `direct.csv`: `patch,object,lux,direct_r,direct_g,direct_b` (direct illuminance and the
//!   exitance it causes, lm/m^2).
//! * `radiosity.csv`: `patch,object,area_m2,exitance_r,exitance_g,exitance_b,direct_r,
//!   direct_g,direct_b`.
//! * `convergence.csv`: `iteration,elapsed_s,unshot_fraction,error_estimate`. The only
//!   dump whose bytes change from run to run (the elapsed times).
//!
//! Numbers are written with Rust's shortest round-trip formatting (so reading back gives
//! the same bits), `-0` as `0`.

use std::fmt::Write as _;
use std::path::Path;

use super::result::{EnergyBalance, LogEntry, Radiosity, Work};
use super::stop::StopReason;
use crate::mesh::Mesh;

/// A dump that does not read back: file, line (1-based) and what is wrong.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{file}:{line}: error: {message}")]
pub struct DumpError {
    /// The file.
    pub file: String,
    /// 1-based line.
    pub line: usize,
    /// What is wrong.
    pub message: String,
}

fn num(x: f64) -> String {
    let x = x + 0.0;
    if x.is_finite() {
        format!("{x}")
    } else {
        "0".into()
    }
}

fn object(mesh: &Mesh, i: usize) -> &str {
    mesh.objects
        .get(mesh.patches[i].object as usize)
        .map(String::as_str)
        .unwrap_or("")
}

/// `direct.csv`.
pub fn direct_csv(rad: &Radiosity, mesh: &Mesh) -> String {
    let mut s = String::from("patch,object,lux,direct_r,direct_g,direct_b\n");
    for (i, (e, m)) in rad.direct_lux.iter().zip(&rad.direct_exitance).enumerate() {
        let _ = writeln!(
            s,
            "{i},{},{},{},{},{}",
            object(mesh, i),
            num(*e),
            num(m[0]),
            num(m[1]),
            num(m[2])
        );
    }
    s
}

/// `radiosity.csv`.
pub fn radiosity_csv(rad: &Radiosity, mesh: &Mesh) -> String {
    let mut s = String::from(
        "patch,object,area_m2,exitance_r,exitance_g,exitance_b,direct_r,direct_g,direct_b\n",
    );
    for (i, (b, d)) in rad.exitance.iter().zip(&rad.direct_exitance).enumerate() {
        let _ = writeln!(
            s,
            "{i},{},{},{},{},{},{},{},{}",
            object(mesh, i),
            num(mesh.patches[i].area_m2),
            num(b[0]),
            num(b[1]),
            num(b[2]),
            num(d[0]),
            num(d[1]),
            num(d[2])
        );
    }
    s
}

/// `convergence.csv`.
pub fn convergence_csv(log: &[LogEntry]) -> String {
    let mut s = String::from("iteration,elapsed_s,unshot_fraction,error_estimate\n");
    for e in log {
        let _ = writeln!(
            s,
            "{},{},{},{}",
            e.iteration,
            num(e.elapsed_s),
            num(e.unshot_fraction),
            num(e.error_estimate)
        );
    }
    s
}

fn rows(file: &str, text: &str, want: &[&str]) -> Result<Vec<Vec<String>>, DumpError> {
    let mut lines = text.lines();
    let header = lines.next().unwrap_or("");
    let cols: Vec<&str> = header.split(',').collect();
    if cols != want {
        return Err(DumpError {
            file: file.into(),
            line: 1,
            message: format!("expected the header `{}`", want.join(",")),
        });
    }
    let mut out = Vec::new();
    for (k, l) in lines.enumerate() {
        if l.trim().is_empty() {
            continue;
        }
        let f: Vec<String> = l.split(',').map(str::to_string).collect();
        if f.len() != want.len() {
            return Err(DumpError {
                file: file.into(),
                line: k + 2,
                message: format!("expected {} fields, found {}", want.len(), f.len()),
            });
        }
        out.push(f);
    }
    Ok(out)
}

fn parse_f(file: &str, line: usize, s: &str) -> Result<f64, DumpError> {
    s.parse::<f64>()
        .ok()
        .filter(|v| v.is_finite())
        .ok_or_else(|| DumpError {
            file: file.into(),
            line,
            message: format!("`{s}` is not a finite number"),
        })
}

/// Read `radiosity.csv` and `direct.csv` (and `convergence.csv` if present) back from a
/// dump folder. `patches` is the mesh's patch count, which the dump must match. The energy
/// balance and work counters are not dumped and come back empty.
pub fn from_dump(dir: &Path, patches: usize) -> Result<Radiosity, DumpError> {
    let read = |name: &str| {
        std::fs::read_to_string(dir.join(name)).map_err(|e| DumpError {
            file: dir.join(name).display().to_string(),
            line: 0,
            message: e.to_string(),
        })
    };
    let rname = dir.join("radiosity.csv").display().to_string();
    let dname = dir.join("direct.csv").display().to_string();
    let r = rows(
        &rname,
        &read("radiosity.csv")?,
        &[
            "patch",
            "object",
            "area_m2",
            "exitance_r",
            "exitance_g",
            "exitance_b",
            "direct_r",
            "direct_g",
            "direct_b",
        ],
    )?;
    let d = rows(
        &dname,
        &read("direct.csv")?,
        &["patch", "object", "lux", "direct_r", "direct_g", "direct_b"],
    )?;
    for (name, n) in [(&rname, r.len()), (&dname, d.len())] {
        if n != patches {
            return Err(DumpError {
                file: name.clone(),
                line: n + 1,
                message: format!("{n} patches, but the mesh has {patches}"),
            });
        }
    }
    let mut rad = Radiosity {
        exitance: Vec::with_capacity(patches),
        direct_exitance: Vec::with_capacity(patches),
        direct_lux: Vec::with_capacity(patches),
        ambient: [0.0; 3],
        log: Vec::new(),
        balance: EnergyBalance::default(),
        work: Work::default(),
        solver: "dump",
        stop_reason: StopReason::Exact,
    };
    for (k, (rr, dr)) in r.iter().zip(&d).enumerate() {
        let line = k + 2;
        let f = |row: &Vec<String>, c: usize, file: &str| parse_f(file, line, &row[c]);
        rad.exitance
            .push([f(rr, 3, &rname)?, f(rr, 4, &rname)?, f(rr, 5, &rname)?]);
        rad.direct_exitance
            .push([f(rr, 6, &rname)?, f(rr, 7, &rname)?, f(rr, 8, &rname)?]);
        rad.direct_lux.push(f(dr, 2, &dname)?);
    }
    if let Ok(text) = std::fs::read_to_string(dir.join("convergence.csv")) {
        let cname = dir.join("convergence.csv").display().to_string();
        for (k, row) in rows(
            &cname,
            &text,
            &[
                "iteration",
                "elapsed_s",
                "unshot_fraction",
                "error_estimate",
            ],
        )?
        .iter()
        .enumerate()
        {
            let line = k + 2;
            rad.log.push(LogEntry {
                iteration: row[0].parse().map_err(|_| DumpError {
                    file: cname.clone(),
                    line,
                    message: format!("`{}` is not an iteration count", row[0]),
                })?,
                elapsed_s: parse_f(&cname, line, &row[1])?,
                unshot_fraction: parse_f(&cname, line, &row[2])?,
                error_estimate: parse_f(&cname, line, &row[3])?,
            });
        }
    }
    Ok(rad)
}
