//! `candela catalog`: datasheets, index.html, catalog.csv and JSON summaries for many
//! luminaires, built in parallel.
//!
//! Inputs are files or folders (searched recursively for `.ies` and `.ldt`, any case),
//! sorted by the name shown for them, so page names and row order never depend on the
//! file system or the thread count. Results are collected in input order; each output is
//! compared with what is on disk and only changed files are rewritten.

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use rayon::prelude::*;

use super::{CliError, Ctx};
use crate::catalog::manifest::{
    MANIFEST_NAME, Manifest, fnv1a_64, parse_manifest, render_manifest, stale,
};
use crate::catalog::{
    Failure, Sheet, catalog_csv, datasheet_html, index_html, page_names, summary_json,
};
use crate::util::AtomicOutputs;

/// Arguments of `candela catalog`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Files and folders (folders are searched recursively for .ies and .ldt files).
    #[arg(required = true)]
    pub inputs: Vec<PathBuf>,
    /// Output folder (created if missing).
    #[arg(short, long)]
    pub output: PathBuf,
    /// Worker threads (default: one per core).
    #[arg(long)]
    pub threads: Option<usize>,
    /// Write a make depfile (target: index.html) naming every file read.
    #[arg(long)]
    pub depfile: Option<PathBuf>,
}

/// One input: where to read it and the name to show for it (never absolute).
#[derive(Debug, Clone, PartialEq, Eq, PartialOrd, Ord)]
struct Input {
    shown: String,
    path: PathBuf,
}

fn is_photometry(p: &Path) -> bool {
    p.extension()
        .and_then(|e| e.to_str())
        .map(|e| e.eq_ignore_ascii_case("ies") || e.eq_ignore_ascii_case("ldt"))
        .unwrap_or(false)
}

/// A path as shown: with `/` separators, and without anything before the last component
/// when it is absolute.
fn shown(p: &Path) -> String {
    if p.is_absolute() {
        p.file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_default()
    } else {
        let parts: Vec<String> = p
            .components()
            .filter(|c| !matches!(c, std::path::Component::CurDir))
            .map(|c| c.as_os_str().to_string_lossy().into_owned())
            .collect();
        parts.join("/")
    }
}

/// A path as the user gave it, for failures: `shown` when relative (already as given,
/// minus `./`), the whole path when it was given absolute (never made absolute here).
fn given(p: &Path, shown: &str) -> String {
    if p.is_absolute() {
        p.to_string_lossy().into_owned()
    } else {
        shown.to_string()
    }
}

fn walk(dir: &Path, shown_dir: &str, out: &mut Vec<Input>) -> std::io::Result<()> {
    let mut entries: Vec<_> = std::fs::read_dir(dir)?.collect::<Result<_, _>>()?;
    entries.sort_by_key(|e| e.file_name());
    for e in entries {
        let path = e.path();
        let name = e.file_name().to_string_lossy().into_owned();
        let shown_path = if shown_dir.is_empty() {
            name
        } else {
            format!("{shown_dir}/{name}")
        };
        // file_type does not follow symlinks: a linked folder is not entered (no loops).
        if e.file_type()?.is_dir() {
            walk(&path, &shown_path, out)?;
        } else if path.is_file() && is_photometry(&path) {
            out.push(Input {
                shown: shown_path,
                path,
            });
        }
    }
    Ok(())
}

/// Expand the arguments into inputs; arguments that cannot be read become failures.
fn collect(args: &[PathBuf]) -> (Vec<Input>, Vec<Failure>) {
    let mut inputs = Vec::new();
    let mut failures = Vec::new();
    for a in args {
        let shown_a = shown(a);
        // A failure names the argument as given, so two inputs of one name stay apart.
        let given_a = given(a, &shown_a);
        if a.is_dir() {
            let base = if a.is_absolute() {
                String::new()
            } else {
                shown_a.clone()
            };
            if let Err(e) = walk(a, &base, &mut inputs) {
                failures.push(Failure {
                    source: given_a.clone(),
                    message: format!("{given_a}: error: {e}"),
                });
            }
        } else if a.is_file() {
            inputs.push(Input {
                shown: shown_a,
                path: a.clone(),
            });
        } else {
            failures.push(Failure {
                source: given_a.clone(),
                message: format!("{given_a}: error: no such file or folder"),
            });
        }
    }
    // A file named twice (as itself and inside a folder) is built once, under the name
    // that sorts first.
    inputs.sort();
    let mut seen = std::collections::BTreeSet::new();
    inputs.retain(|i| seen.insert(std::fs::canonicalize(&i.path).unwrap_or(i.path.clone())));
    (inputs, failures)
}

/// A built sheet, the files read for it, and its warnings (already formatted).
type Built = (Sheet, Vec<PathBuf>, Vec<String>);

fn build_one(input: &Input, page: &str) -> Result<Built, Failure> {
    let given_path = given(&input.path, &input.shown);
    let fail = |message: String| Failure {
        source: given_path.clone(),
        // The loader names the path it was given; show it as the user gave it.
        message: message.replace(&*input.path.to_string_lossy(), &given_path),
    };
    let loaded = super::load::load(&input.path).map_err(|e| fail(e.to_string()))?;
    let warnings = loaded
        .warnings
        .iter()
        .map(|w| super::load::format_warning(Path::new(&input.shown), w))
        .collect();
    let sheet = Sheet::build(
        input.shown.clone(),
        page.to_string(),
        &loaded.distribution,
        &loaded.warnings,
    )
    .map_err(|e| fail(format!("{given_path}: error: {e}")))?;
    Ok((sheet, loaded.files_read, warnings))
}

fn progress(len: usize, quiet: bool) -> ProgressBar {
    let target = if quiet {
        ProgressDrawTarget::hidden()
    } else {
        // Hidden by indicatif itself when stderr is not a terminal.
        ProgressDrawTarget::stderr()
    };
    let bar = ProgressBar::with_draw_target(Some(len as u64), target);
    if let Ok(style) = ProgressStyle::with_template("{bar:40} {pos}/{len} files ({per_sec})") {
        bar.set_style(style);
    }
    bar
}

/// The manifest an earlier build left in `dir` (empty when there is none).
fn read_manifest(dir: &Path) -> Manifest {
    std::fs::read_to_string(dir.join(MANIFEST_NAME))
        .map(|t| parse_manifest(&t))
        .unwrap_or_default()
}

/// Remove the files an earlier build wrote that this one did not, when they still hold
/// the bytes candela wrote; then record what the folder now holds of candela's. Returns
/// how many were removed. A stale file that was changed since is kept, with a warning;
/// one that cannot be removed stays in the manifest, so a later build tries again.
fn remove_stale(
    dir: &Path,
    previous: &Manifest,
    mut now: Manifest,
    ctx: &Ctx,
) -> Result<usize, CliError> {
    let current: BTreeSet<String> = now.keys().cloned().collect();
    let mut removed = 0;
    for (name, hash) in stale(previous, &current) {
        let path = dir.join(&name);
        match std::fs::read(&path) {
            Err(_) => {} // gone already
            Ok(bytes) if fnv1a_64(&bytes) != hash => ctx.warn(&format!(
                "{}: warning: no longer in the catalog, but changed since candela wrote it; kept",
                path.display()
            )),
            Ok(_) => match std::fs::remove_file(&path) {
                Ok(()) => removed += 1,
                Err(e) => {
                    ctx.warn(&format!(
                        "{}: warning: no longer in the catalog, but cannot be removed: {e}",
                        path.display()
                    ));
                    now.insert(name, hash);
                }
            },
        }
    }
    let mut manifest = AtomicOutputs::new();
    manifest.add(dir.join(MANIFEST_NAME), render_manifest(&now));
    manifest.commit().map_err(|e| CliError::io(dir, &e))?;
    Ok(removed)
}

/// Run `candela catalog`.
pub fn run(args: &Args, ctx: &Ctx) -> Result<ExitCode, CliError> {
    if args.inputs.iter().any(|p| p.as_os_str() == "-") {
        // A catalog names each page after its file, and stdin has no name to give it.
        return Err(CliError::usage(
            "catalog reads files and folders, not stdin (`-`): give their paths",
        ));
    }
    let (inputs, mut failures) = collect(&args.inputs);
    if inputs.is_empty() && failures.is_empty() {
        return Err(CliError::failed(
            "error: no .ies or .ldt files found in the inputs",
        ));
    }
    let shown: Vec<String> = inputs.iter().map(|i| i.shown.clone()).collect();
    let pages = page_names(&shown);
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(args.threads.unwrap_or(0))
        .build()
        .map_err(|e| CliError::failed(format!("error: cannot start worker threads: {e}")))?;
    let bar = progress(inputs.len(), ctx.quiet);
    // par_iter().map().collect() keeps input order, whatever thread did the work.
    let results: Vec<Result<Built, Failure>> = pool.install(|| {
        inputs
            .par_iter()
            .zip(pages.par_iter())
            .map(|(input, page)| {
                let r = build_one(input, page);
                bar.inc(1);
                r
            })
            .collect()
    });
    bar.finish_and_clear();

    let mut sheets = Vec::new();
    let mut read = Vec::new();
    for r in results {
        match r {
            Ok((s, files, warnings)) => {
                for w in &warnings {
                    ctx.warn(w);
                }
                sheets.push(s);
                read.extend(files);
            }
            Err(f) => failures.push(f),
        }
    }
    let dir = &args.output;
    let mut pages: Vec<(String, String)> = Vec::new();
    for s in &sheets {
        pages.push((format!("{}.html", s.page), datasheet_html(s)));
        pages.push((format!("{}.json", s.page), summary_json(s)));
    }
    pages.push(("catalog.csv".into(), catalog_csv(&sheets, &failures)));
    let index_bytes = index_html(&sheets, &failures);
    let mut written_now: Manifest = pages
        .iter()
        .map(|(n, b)| (n.clone(), fnv1a_64(b.as_bytes())))
        .collect();
    written_now.insert("index.html".into(), fnv1a_64(index_bytes.as_bytes()));
    let mut outputs = AtomicOutputs::new();
    for (name, bytes) in pages {
        outputs.add(dir.join(name), bytes);
    }
    let index = dir.join("index.html");
    outputs.add_main(&index, index_bytes);
    if let Some(dep) = &args.depfile {
        outputs.add(
            dep,
            super::depfile::render(std::slice::from_ref(&index), &read),
        );
    }
    let previous = read_manifest(dir);
    let written = outputs.commit().map_err(|e| CliError::io(dir, &e))?;
    let removed = remove_stale(dir, &previous, written_now, ctx)?;
    ctx.warn(&format!(
        "catalog: {} luminaires, {} failed, {written} files rewritten, {removed} stale removed in {}",
        sheets.len(),
        failures.len(),
        dir.display()
    ));
    if failures.is_empty() {
        return Ok(ExitCode::SUCCESS);
    }
    for f in &failures {
        eprintln!("{}", f.message);
    }
    Err(CliError::failed(format!(
        "error: {} of {} inputs failed; the others are in the catalog",
        failures.len(),
        failures.len() + sheets.len()
    )))
}
