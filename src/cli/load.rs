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

/// `--symmetry` of `convert` and `plot`: the symmetry a goniophotometer log is given, or
/// `auto` to detect it ([`crate::photometry::from_gonio`], step 4). Forcing one averages
/// each set of mirror-image planes into the stored plane: `rotational` averages every
/// plane, `quadrant` averages C, 180 - C, 180 + C and 360 - C into C (0..90), and `none`
/// keeps every measured plane as it is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, clap::ValueEnum)]
pub enum SymmetryArg {
    /// Detect within the tolerance (the default).
    #[default]
    Auto,
    /// No symmetry: keep every plane.
    None,
    /// Rotational about the vertical axis.
    Rotational,
    /// Symmetric about the C0-C180 plane.
    #[value(name = "c0-c180")]
    C0C180,
    /// Symmetric about the C90-C270 plane.
    #[value(name = "c90-c270")]
    C90C270,
    /// Symmetric about both.
    Quadrant,
}

impl SymmetryArg {
    /// The forced symmetry, `None` for `auto`.
    pub fn forced(self) -> Option<photometry::Symmetry> {
        use photometry::Symmetry as S;
        match self {
            SymmetryArg::Auto => Option::None,
            SymmetryArg::None => Some(S::None),
            SymmetryArg::Rotational => Some(S::Rotational),
            SymmetryArg::C0C180 => Some(S::C0C180),
            SymmetryArg::C90C270 => Some(S::C90C270),
            SymmetryArg::Quadrant => Some(S::Quadrant),
        }
    }
}

/// How to load: options that only some formats use.
#[derive(Debug, Clone, Copy, Default)]
pub struct LoadOptions {
    /// For goniophotometer logs: force this symmetry (`auto` detects). A forced symmetry
    /// on any other input is a usage error (exit 2): an IES or LDT file states its own
    /// symmetry, and silently ignoring the flag would hide a mistake.
    pub symmetry: SymmetryArg,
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
    load_full(path, format, &LoadOptions::default())
}

/// Load a path (format by extension or content) with options.
pub fn load_with(path: &Path, options: &LoadOptions) -> Result<Loaded, CliError> {
    load_full(path, None, options)
}

fn load_full(
    path: &Path,
    format: Option<InputFormat>,
    options: &LoadOptions,
) -> Result<Loaded, CliError> {
    let (display, bytes) = read_input(path)?;
    let format = format
        .or_else(|| format_of_extension(path))
        .unwrap_or_else(|| sniff(&bytes));
    if options.symmetry != SymmetryArg::Auto && format != InputFormat::GonioCsv {
        return Err(CliError::usage(format!(
            "{}: error: --symmetry applies only to goniophotometer logs (.csv); this is read as {format:?}",
            display.display()
        )));
    }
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
            let gonio = GonioOptions {
                symmetry: options.symmetry.forced(),
                ..GonioOptions::default()
            };
            let conv = from_gonio(&(&parsed.value).into(), &gonio).map_err(|e| match e {
                GonioError::Reading { line, message } => {
                    CliError::parse(&display, &ParseError::new(Pos::new(line, 1), message))
                }
                e => CliError::in_file(&display, e),
            })?;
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
