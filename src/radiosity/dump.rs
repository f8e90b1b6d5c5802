//! The per-patch dumps and the convergence log: one schema per file, whichever command
//! (`solve --dump` or `render --dump`) wrote it, one writer and one typed reader each.
//!
//! Every file starts with a line naming the artifact and its version, as the JSON
//! artifacts do (`"candela_artifact": "mesh", "version": 1`), then the column header:
//!
//! * `direct.csv`: `# candela_artifact: direct, version: 1`, then
//!   `patch,object,direct_lux` (the direct stage's illuminance).
//! * `radiosity.csv`: `# candela_artifact: radiosity, version: 1`, then
//!   `patch,object,area_m2,exitance_r_lm_m2,exitance_g_lm_m2,exitance_b_lm_m2,illuminance_lux`
//!   (illuminance by the one rule, [`super::result::illuminance_lux`]).
//! * `convergence.csv`: `# candela_artifact: convergence, version: 1`, then
//!   `iteration,elapsed_s,unshot_fraction,error_estimate` (the solver's log). The only one
//!   whose bytes change from run to run (the elapsed times).
//!
//! Numbers are written in Rust's shortest round-trip form, so reading back gives the same
//! bits; `-0` is written `0`, NaN `NaN` and infinities `inf`/`-inf` (a value the solver did
//! not have is never written as a number it did not compute). A file without the header
//! line (a dump of an older candela) or of another version is refused at its line 1.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use super::result::LogEntry;
use crate::mesh::Mesh;
use crate::util::shortest as num;

/// The header lines of one CSV artifact.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Artifact {
    /// The file name inside a dump folder.
    pub file: &'static str,
    /// The artifact name of the first line.
    pub name: &'static str,
    /// The schema version.
    pub version: u32,
    /// The column names of the second line.
    pub columns: &'static [&'static str],
}

/// `direct.csv`.
pub const DIRECT: Artifact = Artifact {
    file: "direct.csv",
    name: "direct",
    version: 1,
    columns: &["patch", "object", "direct_lux"],
};

/// `radiosity.csv`.
pub const RADIOSITY: Artifact = Artifact {
    file: "radiosity.csv",
    name: "radiosity",
    version: 1,
    columns: &[
        "patch",
        "object",
        "area_m2",
        "exitance_r_lm_m2",
        "exitance_g_lm_m2",
        "exitance_b_lm_m2",
        "illuminance_lux",
    ],
};

/// `convergence.csv`.
pub const CONVERGENCE: Artifact = Artifact {
    file: "convergence.csv",
    name: "convergence",
    version: 1,
    columns: &[
        "iteration",
        "elapsed_s",
        "unshot_fraction",
        "error_estimate",
    ],
};

impl Artifact {
    /// The first line, without its newline.
    pub fn version_line(&self) -> String {
        format!(
            "# candela_artifact: {}, version: {}",
            self.name, self.version
        )
    }

    fn header(&self) -> String {
        format!("{}\n{}\n", self.version_line(), self.columns.join(","))
    }
}

/// A dump file that does not read back: file, line and column (1-based) and what is wrong.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{}:{line}:{column}: {message}", file.display())]
pub struct DumpError {
    /// The file.
    pub file: PathBuf,
    /// 1-based line.
    pub line: usize,
    /// 1-based column.
    pub column: usize,
    /// What is wrong.
    pub message: String,
}

fn object(mesh: &Mesh, i: usize) -> &str {
    mesh.objects
        .get(mesh.patches[i].object as usize)
        .map(String::as_str)
        .unwrap_or("unknown")
}

/// `direct.csv` from the direct stage's illuminance per patch.
pub fn direct_csv(mesh: &Mesh, direct_lux: &[f64]) -> String {
    let mut s = DIRECT.header();
    for (i, e) in direct_lux.iter().enumerate() {
        let _ = writeln!(s, "{i},{},{}", object(mesh, i), num(*e));
    }
    s
}

/// `radiosity.csv` from the exitance and the illuminance per patch.
pub fn radiosity_csv(mesh: &Mesh, exitance: &[[f64; 3]], illuminance_lux: &[f64]) -> String {
    let mut s = RADIOSITY.header();
    for (i, (m, e)) in exitance.iter().zip(illuminance_lux).enumerate() {
        let _ = writeln!(
            s,
            "{i},{},{},{},{},{},{}",
            object(mesh, i),
            num(mesh.patches[i].area_m2),
            num(m[0]),
            num(m[1]),
            num(m[2]),
            num(*e)
        );
    }
    s
}

/// `convergence.csv` from the solver's log.
pub fn convergence_csv(log: &[LogEntry]) -> String {
    let mut s = CONVERGENCE.header();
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

/// One data line of a dump file: its line number and its fields with their columns.
struct Row<'a> {
    line: usize,
    fields: Vec<(usize, &'a str)>,
}

impl Row<'_> {
    fn error(&self, file: &Path, k: usize, message: String) -> DumpError {
        DumpError {
            file: file.to_path_buf(),
            line: self.line,
            column: self.fields[k].0,
            message,
        }
    }

    /// Field `k` as a number (`NaN` and `inf` read back as written).
    fn number(&self, file: &Path, k: usize) -> Result<f64, DumpError> {
        let f = self.fields[k].1;
        f.parse()
            .map_err(|_| self.error(file, k, format!("`{f}` is not a number")))
    }
}

/// The data lines of `text`, after checking its version line and column header against
/// `artifact`: the one CSV reader of the dumps.
fn rows<'a>(file: &Path, text: &'a str, artifact: &Artifact) -> Result<Vec<Row<'a>>, DumpError> {
    let at = |line: usize, message: String| DumpError {
        file: file.to_path_buf(),
        line,
        column: 1,
        message,
    };
    let mut lines = text.lines();
    let first = lines.next().unwrap_or("");
    let want = artifact.version_line();
    if first != want {
        let why = if first.starts_with("# candela_artifact:") {
            format!("expected `{want}`, found `{first}`")
        } else {
            format!(
                "expected the line `{want}`: this is not a {} dump of this candela \
                 (an older dump has no such line; dump it again)",
                artifact.file
            )
        };
        return Err(at(1, why));
    }
    let columns = artifact.columns.join(",");
    let second = lines.next().unwrap_or("");
    if second != columns {
        return Err(at(
            2,
            format!("expected the columns `{columns}`, found `{second}`"),
        ));
    }
    let mut out = Vec::new();
    for (k, l) in lines.enumerate() {
        let line = k + 3;
        if l.trim().is_empty() {
            continue;
        }
        let mut fields = Vec::with_capacity(artifact.columns.len());
        let mut column = 1;
        for f in l.split(',') {
            fields.push((column, f));
            column += f.len() + 1;
        }
        if fields.len() != artifact.columns.len() {
            return Err(at(
                line,
                format!(
                    "expected {} fields, found {}",
                    artifact.columns.len(),
                    fields.len()
                ),
            ));
        }
        out.push(Row { line, fields });
    }
    Ok(out)
}

/// The rows of a per-patch file: one per patch, in patch order, `patches` in all.
fn patch_rows<'a>(
    file: &Path,
    text: &'a str,
    artifact: &Artifact,
    patches: usize,
) -> Result<Vec<Row<'a>>, DumpError> {
    let rows = rows(file, text, artifact)?;
    for (i, r) in rows.iter().enumerate() {
        if r.fields[0].1.parse::<usize>().ok() != Some(i) {
            return Err(r.error(
                file,
                0,
                format!("expected patch {i}, found `{}`", r.fields[0].1),
            ));
        }
    }
    if rows.len() != patches {
        return Err(DumpError {
            file: file.to_path_buf(),
            line: rows.last().map_or(3, |r| r.line + 1),
            column: 1,
            message: format!("{} patches, but the mesh has {patches}", rows.len()),
        });
    }
    Ok(rows)
}

/// Read `direct.csv` (`text`, from `file`): the direct illuminance per patch, which must
/// be a number >= 0 (the direct stage gives nothing else, and a solve restarted from a NaN
/// would spread it to every patch).
pub fn read_direct(file: &Path, text: &str, patches: usize) -> Result<Vec<f64>, DumpError> {
    patch_rows(file, text, &DIRECT, patches)?
        .iter()
        .map(|r| {
            let v = r.number(file, 2)?;
            if v >= 0.0 {
                Ok(v)
            } else {
                Err(r.error(file, 2, format!("illuminance `{v}` must be a number >= 0")))
            }
        })
        .collect()
}

/// What `radiosity.csv` holds.
#[derive(Debug, Clone, PartialEq)]
pub struct RadiosityDump {
    /// Exitance per patch and channel, lm/m^2.
    pub exitance: Vec<[f64; 3]>,
    /// Illuminance per patch, lx.
    pub illuminance_lux: Vec<f64>,
}

/// Read `radiosity.csv` (`text`, from `file`).
pub fn read_radiosity(file: &Path, text: &str, patches: usize) -> Result<RadiosityDump, DumpError> {
    let rows = patch_rows(file, text, &RADIOSITY, patches)?;
    let mut out = RadiosityDump {
        exitance: Vec::with_capacity(patches),
        illuminance_lux: Vec::with_capacity(patches),
    };
    for r in &rows {
        out.exitance
            .push([r.number(file, 3)?, r.number(file, 4)?, r.number(file, 5)?]);
        out.illuminance_lux.push(r.number(file, 6)?);
    }
    Ok(out)
}

/// Read `convergence.csv` (`text`, from `file`): the solver's log.
pub fn read_convergence(file: &Path, text: &str) -> Result<Vec<LogEntry>, DumpError> {
    rows(file, text, &CONVERGENCE)?
        .iter()
        .map(|r| {
            let it = r.fields[0].1;
            Ok(LogEntry {
                iteration: it
                    .parse()
                    .map_err(|_| r.error(file, 0, format!("`{it}` is not an iteration count")))?,
                elapsed_s: r.number(file, 1)?,
                unshot_fraction: r.number(file, 2)?,
                error_estimate: r.number(file, 3)?,
            })
        })
        .collect()
}
