//! Atomic file writes: a temporary file in the target's folder, then a rename.
//!
//! make must never see a half-written output, and a failed run must leave none behind.
//! The rename gives that to every reader on the machine. We do not fsync: a catalog writes
//! hundreds of files and an fsync each cost most of its run time, while what make and
//! rsync need is the atomic rename, not durability across a power cut.
//! `tempfile` creates files 0600; outputs get ordinary 0666-minus-umask permissions.
//! A target that exists and is not a regular file (`/dev/null`, a FIFO, a terminal) is
//! written in place: renaming over it would replace a device with a file, which as root
//! breaks the whole machine.

use std::io::{self, Write};
use std::path::{Path, PathBuf};

/// Write `bytes` to `path` atomically, creating missing folders; `-` writes to stdout.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> io::Result<()> {
    if path.as_os_str() == "-" {
        let mut out = io::stdout().lock();
        return match out.write_all(bytes).and_then(|_| out.flush()) {
            Err(e) if e.kind() == io::ErrorKind::BrokenPipe => Ok(()),
            r => r,
        };
    }
    if let Ok(meta) = std::fs::metadata(path)
        && !meta.is_file()
        && !meta.is_dir()
    {
        let mut out = std::fs::OpenOptions::new().write(true).open(path)?;
        return out.write_all(bytes).and_then(|_| out.flush());
    }
    let dir = path
        .parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    std::fs::create_dir_all(dir).map_err(without_path)?;
    let mut builder = tempfile::Builder::new();
    builder.prefix(".candela-");
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        builder.permissions(std::fs::Permissions::from_mode(0o666));
    }
    let mut tmp = builder.tempfile_in(dir).map_err(without_path)?;
    tmp.write_all(bytes).map_err(without_path)?;
    // The clock's own time, not the file system's coarse one (a few ms behind it): an input
    // stamped with the precise time just before (as `touch -d`, or a test, does) must not
    // look newer than the output written from it, or make never settles.
    tmp.as_file()
        .set_modified(std::time::SystemTime::now())
        .map_err(without_path)?;
    tmp.persist(path).map_err(|e| without_path(e.error))?;
    Ok(())
}

/// The error without the path `tempfile` adds to it: the caller names the output, and the
/// temporary file's name means nothing to the user.
fn without_path(e: io::Error) -> io::Error {
    if let Some(code) = e.raw_os_error() {
        return io::Error::from_raw_os_error(code);
    }
    // tempfile wraps the OS error as "{error} at path {path:?}".
    let text = e.to_string();
    let cause = text.split(" at path ").next().unwrap_or(&text);
    io::Error::new(e.kind(), cause.to_string())
}

/// Several outputs of one run, committed together at the end so that a failure part-way
/// leaves none of them. Files whose bytes are already on disk are not rewritten, so make
/// and rsync see no change on a rerun. A command's main output (the target make names)
/// is the exception: when unchanged its modification time is refreshed, or make, seeing
/// it older than the input that triggered the run, would rerun the rule for ever.
#[derive(Debug, Default)]
pub struct AtomicOutputs {
    pending: Vec<Pending>,
}

#[derive(Debug)]
struct Pending {
    path: PathBuf,
    bytes: Vec<u8>,
    main: bool,
}

impl AtomicOutputs {
    /// An empty set.
    pub fn new() -> Self {
        Self::default()
    }
    /// Queue a secondary file: left untouched when its bytes did not change.
    pub fn add(&mut self, path: impl Into<PathBuf>, bytes: impl Into<Vec<u8>>) {
        self.push(path.into(), bytes.into(), false);
    }
    /// Queue a main output, a make target: it ends up newer than the inputs of this run,
    /// rewritten if changed, else touched.
    pub fn add_main(&mut self, path: impl Into<PathBuf>, bytes: impl Into<Vec<u8>>) {
        self.push(path.into(), bytes.into(), true);
    }
    fn push(&mut self, path: PathBuf, bytes: Vec<u8>, main: bool) {
        self.pending.push(Pending { path, bytes, main });
    }
    /// Paths queued so far.
    pub fn paths(&self) -> impl Iterator<Item = &Path> {
        self.pending.iter().map(|p| p.path.as_path())
    }
    /// Write every queued file (creating parent folders); returns how many were rewritten.
    pub fn commit(self) -> io::Result<usize> {
        let mut written = 0;
        for Pending { path, bytes, main } in self.pending {
            if std::fs::read(&path)
                .map(|old| old == bytes)
                .unwrap_or(false)
            {
                if main {
                    touch(&path)?;
                }
                continue;
            }
            write_atomic(&path, &bytes)?;
            written += 1;
        }
        Ok(written)
    }
}

/// Set a regular file's modification time to now, without changing its bytes.
fn touch(path: &Path) -> io::Result<()> {
    let file = std::fs::OpenOptions::new().append(true).open(path)?;
    if file.metadata()?.is_file() {
        file.set_modified(std::time::SystemTime::now())?;
    }
    Ok(())
}

#[cfg(all(test, unix))]
mod tests {
    use super::*;
    use std::os::unix::fs::FileTypeExt;

    #[test]
    fn a_fifo_target_is_written_through_not_replaced() {
        let dir = tempfile::tempdir().unwrap();
        let fifo = dir.path().join("pipe");
        let made = std::process::Command::new("mkfifo").arg(&fifo).status();
        if !made.map(|s| s.success()).unwrap_or(false) {
            eprintln!("mkfifo unavailable; skipped");
            return;
        }
        let reader = {
            let fifo = fifo.clone();
            std::thread::spawn(move || std::fs::read(fifo).unwrap())
        };
        write_atomic(&fifo, b"C0 gamma 0").unwrap();
        // Checked before joining: a replaced FIFO would leave the reader blocked for ever.
        let kind = std::fs::symlink_metadata(&fifo).unwrap().file_type();
        assert!(kind.is_fifo(), "the FIFO was replaced by a {kind:?}");
        assert_eq!(reader.join().unwrap(), b"C0 gamma 0");
    }

    #[test]
    fn an_unchanged_main_output_is_touched_and_a_secondary_one_is_not() {
        let dir = tempfile::tempdir().unwrap();
        let (main, page) = (dir.path().join("index.html"), dir.path().join("a.html"));
        let old = std::time::SystemTime::UNIX_EPOCH + std::time::Duration::from_secs(1_000_000);
        for p in [&main, &page] {
            std::fs::write(p, b"same").unwrap();
            std::fs::File::options()
                .append(true)
                .open(p)
                .unwrap()
                .set_modified(old)
                .unwrap();
        }
        let mut out = AtomicOutputs::new();
        out.add_main(&main, b"same".to_vec());
        out.add(&page, b"same".to_vec());
        assert_eq!(out.commit().unwrap(), 0);
        let mtime = |p: &Path| std::fs::metadata(p).unwrap().modified().unwrap();
        assert!(mtime(&main) > old, "the main output kept its old time");
        assert_eq!(mtime(&page), old, "an unchanged page was touched");
        assert_eq!(std::fs::read(&main).unwrap(), b"same");
    }

    #[test]
    fn a_regular_target_is_replaced_whole() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("out.ies");
        std::fs::write(&path, b"a much longer old content").unwrap();
        write_atomic(&path, b"new").unwrap();
        assert_eq!(std::fs::read(&path).unwrap(), b"new");
        let leftovers = std::fs::read_dir(dir.path()).unwrap().count();
        assert_eq!(leftovers, 1, "a temporary file was left behind");
    }
}
