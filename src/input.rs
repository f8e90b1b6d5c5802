//! Reading a photometric file by path: a path (or `-` for stdin) -> a [`Distribution`],
//! the warnings met on the way, and every file read (for make depfiles; a `TILT=<file>`
//! counts).
//!
//! It sits above both [`crate::photometry`] (the readers of IES, EULUMDAT, the JSON dump
//! and goniophotometer logs) and [`crate::fit`] (a fit JSON loads as the fit sampled on its
//! grid), so the dependency runs one way: `input` -> `fit` -> `photometry`, and
//! `photometry` imports neither.
//!
//! The format comes from [`LoadOptions::format`], else the extension (`.ies`, `.ldt`,
//! `.json`, `.csv`, any case), else the content: `{` starts a JSON dump (a photometry dump
//! or a fit JSON), an `IESNA`/`IES:` first line or a `TILT=` line means IES, anything else
//! is read as EULUMDAT.

use std::path::{Path, PathBuf};

use candela_formats::{ParseError, Pos, Warning, ies, ldt, text};

use crate::photometry::from_gonio::{GonioError, GonioOptions, from_gonio};
use crate::photometry::{Distribution, PhotometryError, Symmetry, dump};

/// The formats [`load`] knows.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum InputFormat {
    /// IES LM-63.
    Ies,
    /// EULUMDAT.
    Ldt,
    /// A candela JSON dump (`candela_artifact: photometry`) or a fit JSON.
    Json,
    /// A raw goniophotometer log (`.csv`).
    GonioCsv,
}

/// How to load: options that only some inputs use.
#[derive(Debug, Clone, Copy, Default)]
pub struct LoadOptions {
    /// Read as this format (`None`: by extension, then by content).
    pub format: Option<InputFormat>,
    /// For goniophotometer logs: force this symmetry (`None` detects it). A forced symmetry
    /// on any other input is [`LoadError::SymmetryNotApplicable`]: an IES or LDT file states
    /// its own symmetry, and silently ignoring the request would hide a mistake.
    pub symmetry: Option<Symmetry>,
}

/// What a path held.
#[derive(Debug, Clone)]
pub struct Loaded {
    /// The path as given (`<stdin>` for `-`), the prefix of every message about it.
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
    /// One of its warnings in GNU form: `file:line:column: warning: ...`.
    pub fn format_warning(&self, w: &Warning) -> String {
        crate::util::gnu_line(&self.display, w.pos, "warning", &w.message)
    }
}

/// A file that could not be loaded. Each variant names the file; [`LoadError::pos`] gives
/// the place in it where there is one.
#[derive(Debug, thiserror::Error)]
pub enum LoadError {
    /// The file could not be read.
    #[error("{}: {source}", file.display())]
    Io {
        /// The file.
        file: PathBuf,
        /// Why.
        source: std::io::Error,
    },
    /// A reader stopped at a place in the file.
    #[error("{}:{}:{}: {message}", file.display(), pos.line, pos.column)]
    Parse {
        /// The file.
        file: PathBuf,
        /// Where.
        pos: Pos,
        /// What it expected and what it found.
        message: String,
    },
    /// The file parsed but its values do not make a distribution.
    #[error("{}: {source}", file.display())]
    Photometry {
        /// The file.
        file: PathBuf,
        /// Where the offending value stands, when it could be found again.
        pos: Option<Pos>,
        /// Why.
        source: PhotometryError,
    },
    /// A goniophotometer log that does not convert (no place in the file).
    #[error("{}: {source}", file.display())]
    Gonio {
        /// The file.
        file: PathBuf,
        /// Why.
        source: GonioError,
    },
    /// The TILT file an IES file names could not be read.
    #[error("{}{}: {message}", file.display(), pos.map(|p| format!(":{}:{}", p.line, p.column)).unwrap_or_default())]
    Tilt {
        /// The IES file.
        file: PathBuf,
        /// Where the name stands in it (the `TILT=` line).
        pos: Option<Pos>,
        /// What went wrong.
        message: String,
    },
    /// A forced symmetry was asked for an input that is not a goniophotometer log.
    #[error("{}: a forced symmetry applies only to goniophotometer logs (.csv); this is read as {format:?}", file.display())]
    SymmetryNotApplicable {
        /// The file.
        file: PathBuf,
        /// The format it is read as.
        format: InputFormat,
    },
}

impl LoadError {
    /// The file the problem is in.
    pub fn file(&self) -> &Path {
        match self {
            LoadError::Io { file, .. }
            | LoadError::Parse { file, .. }
            | LoadError::Photometry { file, .. }
            | LoadError::Gonio { file, .. }
            | LoadError::Tilt { file, .. }
            | LoadError::SymmetryNotApplicable { file, .. } => file,
        }
    }
    /// Where in the file, when known.
    pub fn pos(&self) -> Option<Pos> {
        match self {
            LoadError::Parse { pos, .. } => Some(*pos),
            LoadError::Tilt { pos, .. } | LoadError::Photometry { pos, .. } => *pos,
            _ => None,
        }
    }
    /// What is wrong, without the file and place.
    pub fn message(&self) -> String {
        match self {
            LoadError::Io { source, .. } => source.to_string(),
            LoadError::Parse { message, .. } | LoadError::Tilt { message, .. } => message.clone(),
            LoadError::Photometry { source, .. } => source.to_string(),
            LoadError::Gonio { source, .. } => source.to_string(),
            LoadError::SymmetryNotApplicable { format, .. } => format!(
                "--symmetry applies only to goniophotometer logs (.csv); this is read as {format:?}"
            ),
        }
    }
    fn parse(file: &Path, e: ParseError) -> Self {
        LoadError::Parse {
            file: file.to_path_buf(),
            pos: e.pos,
            message: e.message,
        }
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

fn read_input(path: &Path) -> Result<(PathBuf, Vec<u8>), LoadError> {
    if path.as_os_str() == "-" {
        use std::io::Read;
        let mut buf = Vec::new();
        let display = PathBuf::from("<stdin>");
        match std::io::stdin().read_to_end(&mut buf) {
            Ok(_) => Ok((display, buf)),
            Err(source) => Err(LoadError::Io {
                file: display,
                source,
            }),
        }
    } else {
        let bytes = std::fs::read(path).map_err(|source| LoadError::Io {
            file: path.to_path_buf(),
            source,
        })?;
        Ok((path.to_path_buf(), bytes))
    }
}

/// Read a photometric file (IES with its TILT file, LDT, photometry JSON dump, fit JSON,
/// goniophotometer log) into a distribution.
pub fn load(path: &Path, options: &LoadOptions) -> Result<Loaded, LoadError> {
    let (display, bytes) = read_input(path)?;
    let format = options
        .format
        .or_else(|| format_of_extension(path))
        .unwrap_or_else(|| sniff(&bytes));
    if options.symmetry.is_some() && format != InputFormat::GonioCsv {
        return Err(LoadError::SymmetryNotApplicable {
            file: display,
            format,
        });
    }
    let mut files_read = Vec::new();
    if path.as_os_str() != "-" {
        files_read.push(path.to_path_buf());
    }
    let (distribution, warnings) = match format {
        InputFormat::Ies => read_ies(path, &display, &bytes, &mut files_read)?,
        InputFormat::Ldt => read_ldt(&display, &bytes)?,
        InputFormat::Json => read_json(&display, &bytes)?,
        InputFormat::GonioCsv => read_gonio(&display, &bytes, options.symmetry)?,
    };
    Ok(Loaded {
        display,
        format,
        distribution,
        warnings,
        files_read,
    })
}

type Read = (Distribution, Vec<Warning>);

/// A conversion error with the place of the value it names, found by scanning the file
/// again ([`crate::photometry::value_pos`]): the intensity table is the file's last `table_len`
/// numbers.
fn photometry_err_in<'a>(
    display: &'a Path,
    bytes: &'a [u8],
    table_len: usize,
    comma_decimal: bool,
) -> impl Fn(PhotometryError) -> LoadError + 'a {
    move |source| {
        let pos = match &source {
            PhotometryError::Distribution(crate::photometry::DistributionError::BadIntensity {
                value,
                ..
            }) => crate::photometry::value_pos::locate_in_table(
                bytes,
                table_len,
                *value,
                comma_decimal,
            ),
            _ => None,
        };
        LoadError::Photometry {
            file: display.to_path_buf(),
            pos,
            source,
        }
    }
}

fn read_ies(
    path: &Path,
    display: &Path,
    bytes: &[u8],
    files_read: &mut Vec<PathBuf>,
) -> Result<Read, LoadError> {
    let parsed = ies::parse(bytes).map_err(|e| LoadError::parse(display, e))?;
    let mut warnings = parsed.warnings;
    let mut file = parsed.value;
    if let ies::Tilt::File { name, data: None } = &file.tilt {
        let (tilt_path, data) = load_tilt(path, display, bytes, name)?;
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
    let table_len = file.candela.iter().map(Vec::len).sum();
    let (d, w) = crate::photometry::from_ies(&file)
        .map_err(photometry_err_in(display, bytes, table_len, false))?;
    warnings.extend(w);
    Ok((d, warnings))
}

fn read_ldt(display: &Path, bytes: &[u8]) -> Result<Read, LoadError> {
    let parsed = ldt::parse(bytes).map_err(|e| LoadError::parse(display, e))?;
    let mut warnings = parsed.warnings;
    let table_len = parsed.value.intensities.iter().map(Vec::len).sum();
    let (d, w) = crate::photometry::from_ldt(&parsed.value)
        .map_err(photometry_err_in(display, bytes, table_len, true))?;
    warnings.extend(w);
    Ok((d, warnings))
}

fn read_json(display: &Path, bytes: &[u8]) -> Result<Read, LoadError> {
    let decoded = text::decode(bytes);
    let at = |line: usize, column: usize, message: String| LoadError::Parse {
        file: display.to_path_buf(),
        pos: Pos::new(line.max(1) as u32, column.max(1) as u32),
        message,
    };
    // A fit.json is a fitted model: it loads as the fit sampled on its original grid.
    if crate::fit::json::is_fit_json(&decoded.text) {
        let f = crate::fit::json::from_json(&decoded.text)
            .map_err(|e| at(e.line, e.column, e.message))?;
        return Ok((f.to_distribution(), decoded.warnings));
    }
    let d = dump::from_json(&decoded.text).map_err(|e| at(e.line, e.column, e.message))?;
    Ok((d, decoded.warnings))
}

fn read_gonio(display: &Path, bytes: &[u8], symmetry: Option<Symmetry>) -> Result<Read, LoadError> {
    let parsed = candela_formats::gonio::parse(bytes).map_err(|e| LoadError::parse(display, e))?;
    let gonio = GonioOptions {
        symmetry,
        ..GonioOptions::default()
    };
    let conv = from_gonio(&(&parsed.value).into(), &gonio).map_err(|e| match e {
        GonioError::Reading { line, message } => LoadError::Parse {
            file: display.to_path_buf(),
            pos: Pos::new(line, 1),
            message,
        },
        source => LoadError::Gonio {
            file: display.to_path_buf(),
            source,
        },
    })?;
    let mut warnings = parsed.warnings;
    warnings.extend(conv.warnings);
    Ok((conv.distribution, warnings))
}

/// Read the TILT file an IES file names, relative to the IES file's folder.
fn load_tilt(
    path: &Path,
    display: &Path,
    ies_bytes: &[u8],
    name: &str,
) -> Result<(PathBuf, candela_formats::Parsed<ies::TiltData>), LoadError> {
    let base = if path.as_os_str() == "-" {
        Path::new(".")
    } else {
        path.parent().unwrap_or(Path::new("."))
    };
    let tilt_path = base.join(name);
    let bytes = std::fs::read(&tilt_path).map_err(|e| {
        let message = if e.kind() == std::io::ErrorKind::NotFound {
            format!("TILT file '{name}' not found")
        } else {
            format!("TILT file '{name}': {e}")
        };
        LoadError::Tilt {
            file: display.to_path_buf(),
            pos: tilt_name_pos(ies_bytes),
            message,
        }
    })?;
    let data = ies::parse_tilt_file(&bytes).map_err(|e| LoadError::parse(&tilt_path, e))?;
    Ok((tilt_path, data))
}

/// Where a TILT file's name stands: the `TILT=` line, and the column after `=`.
fn tilt_name_pos(ies_bytes: &[u8]) -> Option<Pos> {
    let decoded = text::decode(ies_bytes);
    text::lines(&decoded.text)
        .iter()
        .enumerate()
        .find_map(|(i, (_, l))| {
            let rest = l.trim_start();
            let after = rest.get(5..)?;
            if !rest[..5].eq_ignore_ascii_case("TILT=") {
                return None;
            }
            let before = l.len() - after.trim_start().len();
            Some(Pos::new(
                (i + 1) as u32,
                (l[..before].chars().count() + 1) as u32,
            ))
        })
}
