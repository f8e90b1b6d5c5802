//! The one loader every command uses: a path (or `-` for stdin) -> a [`Distribution`],
//! the warnings met on the way, and every file read (for `--depfile`; a `TILT=<file>`
//! counts).
//!
//! The format comes from the extension (`.ies`, `.ldt`, `.json`, any case) or, when the
//! extension says nothing (stdin, `.txt`), from the content: `{` starts a JSON dump, an
//! `IESNA`/`IES:` first line or a `TILT=` line means IES, anything else is read as
//! EULUMDAT.

use std::path::{Path, PathBuf};

use candela_formats::{ParseError, Pos, Warning, ies, ldt, text};

use super::CliError;
use crate::photometry::{self, Distribution, dump};

/// The formats the loader knows.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum InputFormat {
    /// IES LM-63.
    Ies,
    /// EULUMDAT.
    Ldt,
    /// A candela JSON dump (`candela_artifact: photometry`).
    Json,
    /// A raw goniophotometer log (`.csv`).
    GonioCsv,
}

/// What a path held.
#[derive(Debug, Clone)]
pub struct Loaded {
    /// The path as given (`<stdin>` for `-`), used as the prefix of every message.
    pub display: PathBuf,
    /// The format it was read as.
    pub format: InputFormat,
    /// The distribution.
    pub distribution: Distribution,
    /// Warnings from the reader and the conversion to a distribution.
    pub warnings: Vec<Warning>,
    /// Every file read, in order (the input itself unless stdin, then a TILT file).
    pub files_read: Vec<PathBuf>,
}

impl Loaded {
    /// One warning in GNU form: `file:line:column: warning: ...` or `file: warning: ...`.
    pub fn format_warning(&self, w: &Warning) -> String {
        format_warning(&self.display, w)
    }
}

/// One warning in GNU form.
pub fn format_warning(path: &Path, w: &Warning) -> String {
    match w.pos {
        Some(p) => format!(
            "{}:{}:{}: warning: {}",
            path.display(),
            p.line,
            p.column,
            w.message
        ),
        None => format!("{}: warning: {}", path.display(), w.message),
    }
}

/// The format from an extension, if it names one.
pub fn format_of_extension(path: &Path) -> Option<InputFormat> {
    let ext = path.extension()?.to_str()?.to_ascii_lowercase();
    match ext.as_str() {
        "ies" => Some(InputFormat::Ies),
        "ldt" => Some(InputFormat::Ldt),
        "json" => Some(InputFormat::Json),
        "csv" => Some(InputFormat::GonioCsv),
        _ => None,
    }
}

/// The format from the content.
pub fn sniff(bytes: &[u8]) -> InputFormat {
    let body = bytes.strip_prefix(&[0xEF, 0xBB, 0xBF]).unwrap_or(bytes);
    let start = body
        .iter()
        .position(|b| !b.is_ascii_whitespace())
        .unwrap_or(0);
    if body.get(start) == Some(&b'{') {
        return InputFormat::Json;
    }
    let head = String::from_utf8_lossy(&body[..body.len().min(64 * 1024)]);
    let first = head
        .lines()
        .next()
        .unwrap_or("")
        .trim()
        .to_ascii_uppercase();
    if first.starts_with("IESNA") || first.starts_with("IES:") {
        return InputFormat::Ies;
    }
    if head
        .lines()
        .any(|l| l.trim_start().to_ascii_uppercase().starts_with("TILT="))
    {
        return InputFormat::Ies;
    }
    InputFormat::Ldt
}

fn read_input(path: &Path) -> Result<(PathBuf, Vec<u8>), CliError> {
    if path.as_os_str() == "-" {
        use std::io::Read;
        let mut buf = Vec::new();
        std::io::stdin()
            .read_to_end(&mut buf)
            .map_err(|e| CliError::io(Path::new("<stdin>"), &e))?;
        Ok((PathBuf::from("<stdin>"), buf))
    } else {
        let bytes = std::fs::read(path).map_err(|e| CliError::io(path, &e))?;
        Ok((path.to_path_buf(), bytes))
    }
}

/// Load a path, choosing the format by extension or content.
pub fn load(path: &Path) -> Result<Loaded, CliError> {
    load_as(path, None)
}

/// Load a path as a given format (or by extension / content when `None`).
pub fn load_as(path: &Path, format: Option<InputFormat>) -> Result<Loaded, CliError> {
    let (display, bytes) = read_input(path)?;
    let format = format
        .or_else(|| format_of_extension(path))
        .unwrap_or_else(|| sniff(&bytes));
    let mut files_read = Vec::new();
    if path.as_os_str() != "-" {
        files_read.push(path.to_path_buf());
    }
    let parse_err = |e: &ParseError| CliError::parse(&display, e);
    let phot_err = |e: photometry::PhotometryError| CliError::in_file(&display, e);
    let (distribution, warnings) = match format {
        InputFormat::Ies => {
            let parsed = ies::parse(&bytes).map_err(|e| parse_err(&e))?;
            let mut warnings = parsed.warnings;
            let mut file = parsed.value;
            if let ies::Tilt::File { name, data: None } = &file.tilt {
                let (tilt_path, data) = load_tilt(path, &display, &bytes, name)?;
                warnings.extend(data.warnings.iter().map(|w| Warning {
                    message: format!("in TILT file {}: {}", tilt_path.display(), w.message),
                    ..w.clone()
                }));
                files_read.push(tilt_path);
                file.tilt = ies::Tilt::File {
                    name: name.clone(),
                    data: Some(data.value),
                };
            }
            let (d, w) = photometry::from_ies(&file).map_err(phot_err)?;
            warnings.extend(w);
            (d, warnings)
        }
        InputFormat::Ldt => {
            let parsed = ldt::parse(&bytes).map_err(|e| parse_err(&e))?;
            let mut warnings = parsed.warnings;
            let (d, w) = photometry::from_ldt(&parsed.value).map_err(phot_err)?;
            warnings.extend(w);
            (d, warnings)
        }
        InputFormat::Json => {
            let decoded = text::decode(&bytes);
            // A fit.json is a fitted model: it loads as the fit sampled on its original grid.
            if crate::fit::json::is_fit_json(&decoded.text) {
                let f = crate::fit::json::from_json(&decoded.text).map_err(|e| {
                    let pos = Pos::new(e.line.max(1) as u32, e.column.max(1) as u32);
                    CliError::parse(&display, &ParseError::new(pos, e.message))
                })?;
                let distribution = f.to_distribution();
                let warnings = decoded.warnings;
                return Ok(Loaded {
                    display,
                    format,
                    distribution,
                    warnings,
                    files_read,
                });
            }
            let d = dump::from_json(&decoded.text).map_err(|e| {
                CliError::parse(
                    &display,
                    &ParseError::new(
                        Pos::new(e.line.max(1) as u32, e.column.max(1) as u32),
                        e.message,
                    ),
                )
            })?;
            (d, decoded.warnings)
        }
        InputFormat::GonioCsv => {
            use crate::photometry::from_gonio::{GonioError, GonioOptions, from_gonio};
            let parsed = candela_formats::gonio::parse(&bytes).map_err(|e| parse_err(&e))?;
            let conv = from_gonio(&(&parsed.value).into(), &GonioOptions::default()).map_err(
                |e| match e {
                    GonioError::Reading { line, message } => {
                        CliError::parse(&display, &ParseError::new(Pos::new(line, 1), message))
                    }
                    e => CliError::in_file(&display, e),
                },
            )?;
            let mut warnings = parsed.warnings;
            warnings.extend(conv.warnings);
            (conv.distribution, warnings)
        }
    };
    Ok(Loaded {
        display,
        format,
        distribution,
        warnings,
        files_read,
    })
}

/// Read the TILT file an IES file names, relative to the IES file's folder.
fn load_tilt(
    path: &Path,
    display: &Path,
    ies_bytes: &[u8],
    name: &str,
) -> Result<(PathBuf, candela_formats::Parsed<ies::TiltData>), CliError> {
    let base = if path.as_os_str() == "-" {
        Path::new(".")
    } else {
        path.parent().unwrap_or(Path::new("."))
    };
    let tilt_path = base.join(name);
    let bytes = std::fs::read(&tilt_path).map_err(|e| {
        // Where the name stands: the TILT= line, and the column of the name after `=`.
        let decoded = text::decode(ies_bytes);
        let place = text::lines(&decoded.text)
            .iter()
            .enumerate()
            .find_map(|(i, (_, l))| {
                let rest = l.trim_start();
                let after = rest.get(5..)?;
                if !rest[..5].eq_ignore_ascii_case("TILT=") {
                    return None;
                }
                let before = l.len() - after.trim_start().len();
                Some((i + 1, l[..before].chars().count() + 1))
            });
        let what = if e.kind() == std::io::ErrorKind::NotFound {
            format!("TILT file '{name}' not found")
        } else {
            format!("TILT file '{name}': {e}")
        };
        match place {
            Some((line, column)) => CliError::failed(format!(
                "{}:{line}:{column}: error: {what}",
                display.display()
            )),
            None => CliError::in_file(display, what),
        }
    })?;
    let data = ies::parse_tilt_file(&bytes).map_err(|e| CliError::parse(&tilt_path, &e))?;
    Ok((tilt_path, data))
}
