//! `candela catalog` over the 84-file corpus: files per second at 1 and 2 threads.
//!
//! Runs the command in-process (`candela::cli::run`), as a user would: into a fresh
//! folder each time (every output written, each with an fsync), and again into the last
//! folder (nothing changed: everything built and compared, nothing written). Prints the
//! median of 5 runs after a warm-up. Run with `cargo bench --bench catalog`.

use std::path::PathBuf;
use std::time::Instant;

use clap::Parser;

fn main() {
    let corpus = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("fixtures/corpus");
    let files = ["ies", "ldt"]
        .iter()
        .flat_map(|d| std::fs::read_dir(corpus.join(d)).into_iter().flatten())
        .filter(|e| e.as_ref().map(|e| e.path().is_file()).unwrap_or(false))
        .count();
    let scratch = tempfile::tempdir().expect("scratch folder");
    println!("catalog over {files} files in {}", corpus.display());
    for (threads, fresh) in [(1usize, true), (2, true), (1, false), (2, false)] {
        let mut secs = Vec::new();
        for run in 0..6 {
            let name = if fresh {
                format!("t{threads}-{run}")
            } else {
                format!("t{threads}-0")
            };
            let out = scratch.path().join(name);
            let args = [
                "candela",
                "--quiet",
                "catalog",
                corpus.to_str().unwrap(),
                "-o",
                out.to_str().unwrap(),
                "--threads",
                &threads.to_string(),
            ];
            let t = Instant::now();
            let code = candela::cli::run(candela::cli::Cli::parse_from(args));
            let dt = t.elapsed().as_secs_f64();
            if run == 0 {
                if fresh {
                    println!("  threads {threads}: exit status {code:?} (warm-up)");
                }
            } else {
                secs.push(dt);
            }
        }
        secs.sort_by(|a, b| a.total_cmp(b));
        let median = secs[secs.len() / 2];
        println!(
            "  threads {threads}, {}: {:.1} files/s (median {:.3} s of {} runs, best {:.3} s)",
            if fresh {
                "fresh folder"
            } else {
                "rerun, nothing changed"
            },
            files as f64 / median,
            median,
            secs.len(),
            secs[0]
        );
    }
}
