//! Reader throughput on the whole corpus: `cargo bench --bench throughput`.
//!
//! Reads every file in fixtures/corpus/ies and fixtures/corpus/ldt into memory, then parses
//! them over and over for about two seconds per format and prints MB/s (10^6 bytes of
//! input per second, decode + parse, warnings and positions included). Files a reader
//! rejects are counted and reported, not timed.
//!
//! Two figures are printed: per second of wall time, and per second of this thread's CPU
//! time (Linux `/proc/thread-self/schedstat`). On a shared machine the wall figure mostly
//! measures the other processes; the CPU figure is the reader's own speed.

use std::hint::black_box;
use std::path::Path;
use std::time::{Duration, Instant};

fn load(dir: &Path) -> Vec<(String, Vec<u8>)> {
    let mut v: Vec<(String, Vec<u8>)> = std::fs::read_dir(dir)
        .map(|rd| {
            rd.filter_map(|e| e.ok())
                .filter(|e| e.path().is_file())
                .map(|e| {
                    let p = e.path();
                    (
                        p.file_name().unwrap().to_string_lossy().into_owned(),
                        std::fs::read(&p).unwrap(),
                    )
                })
                .collect()
        })
        .unwrap_or_default();
    v.sort();
    v
}

/// Nanoseconds this thread has run on a CPU, where the kernel says.
fn cpu_ns() -> Option<u64> {
    std::fs::read_to_string("/proc/thread-self/schedstat")
        .ok()?
        .split_whitespace()
        .next()?
        .parse()
        .ok()
}

/// Parse `files` with `parse` until `budget` has passed; returns (wall MB/s, CPU MB/s,
/// rounds).
fn measure<E>(
    files: &[&[u8]],
    budget: Duration,
    parse: impl Fn(&[u8]) -> Result<usize, E>,
) -> (f64, Option<f64>, u32) {
    let bytes: usize = files.iter().map(|f| f.len()).sum();
    // Warm up.
    for f in files {
        let _ = black_box(parse(black_box(f)));
    }
    let start = Instant::now();
    let cpu0 = cpu_ns();
    let mut rounds = 0u32;
    while start.elapsed() < budget {
        for f in files {
            let _ = black_box(parse(black_box(f)));
        }
        rounds += 1;
    }
    let secs = start.elapsed().as_secs_f64();
    let cpu_secs = cpu0.zip(cpu_ns()).map(|(a, b)| (b - a) as f64 / 1e9);
    let total = bytes as f64 * f64::from(rounds) / 1e6;
    (total / secs, cpu_secs.map(|c| total / c), rounds)
}

fn report<E: std::fmt::Display>(
    label: &str,
    files: &[(String, Vec<u8>)],
    parse: impl Fn(&[u8]) -> Result<usize, E>,
) {
    let mut ok: Vec<&[u8]> = Vec::new();
    let mut failed = Vec::new();
    for (name, b) in files {
        match parse(b) {
            Ok(_) => ok.push(b),
            Err(e) => failed.push(format!("{name}: {e}")),
        }
    }
    let total: usize = files.iter().map(|f| f.1.len()).sum();
    if ok.is_empty() {
        println!(
            "{label}: no file read ({} of {} failed; first: {})",
            failed.len(),
            files.len(),
            failed.first().map_or("no files", String::as_str)
        );
        return;
    }
    let bytes: usize = ok.iter().map(|f| f.len()).sum();
    let (wall, cpu, rounds) = measure(&ok, Duration::from_secs(2), &parse);
    let cpu = cpu.map_or("n/a".to_string(), |c| format!("{c:.0}"));
    println!(
        "{label}: {cpu} MB/s per CPU second, {wall:.0} MB/s wall ({} files, {:.2} MB, {rounds} rounds){}",
        ok.len(),
        bytes as f64 / 1e6,
        if failed.is_empty() {
            String::new()
        } else {
            format!(
                "; {} of {} files ({:.2} MB) failed and were not timed, first: {}",
                failed.len(),
                files.len(),
                (total - bytes) as f64 / 1e6,
                failed[0]
            )
        }
    );
}

fn main() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("fixtures/corpus");
    let ies = load(&root.join("ies"));
    let ldt = load(&root.join("ldt"));
    report("IES", &ies, |b| {
        candela_formats::ies::parse(b).map(|p| p.value.candela.len() + p.warnings.len())
    });
    report("LDT", &ldt, |b| {
        candela_formats::ldt::parse(b).map(|p| {
            black_box(&p.value);
            p.warnings.len()
        })
    });
}
