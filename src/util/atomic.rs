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

/// Write `bytes` to `path` atomically; `-` writes to stdout.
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
    let mut builder = tempfile::Builder::new();
    builder.prefix(".candela-");
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        builder.permissions(std::fs::Permissions::from_mode(0o666));
    }
    let mut tmp = builder.tempfile_in(dir)?;
    tmp.write_all(bytes)?;
    tmp.persist(path).map_err(|e| e.error)?;
    Ok(())
}

/// Several outputs of one run, committed together at the end so that a failure part-way
/// leaves none of them. Files whose bytes are already on disk are not rewritten, so make
/// and rsync see no change on a rerun.
#[derive(Debug, Default)]
pub struct AtomicOutputs {
    pending: Vec<(PathBuf, Vec<u8>)>,
}

impl AtomicOutputs {
    /// An empty set.
    pub fn new() -> Self {
        Self::default()
    }
    /// Queue a file.
    pub fn add(&mut self, path: impl Into<PathBuf>, bytes: impl Into<Vec<u8>>) {
        self.pending.push((path.into(), bytes.into()));
    }
    /// Paths queued so far.
    pub fn paths(&self) -> impl Iterator<Item = &Path> {
        self.pending.iter().map(|(p, _)| p.as_path())
    }
    /// Write every queued file (creating parent folders); returns how many were rewritten.
    pub fn commit(self) -> io::Result<usize> {
        let mut written = 0;
        for (path, bytes) in self.pending {
            if let Some(parent) = path.parent().filter(|p| !p.as_os_str().is_empty()) {
                std::fs::create_dir_all(parent)?;
            }
            if std::fs::read(&path)
                .map(|old| old == bytes)
                .unwrap_or(false)
            {
                continue;
            }
            write_atomic(&path, &bytes)?;
            written += 1;
        }
        Ok(written)
    }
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
