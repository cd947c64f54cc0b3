//! Output files that appear under their final names only once every one of them has been
//! written in full.
//!
//! A study that fails half-way (a full disk, a plotting error, an interrupt) must not leave
//! a `comfort.csv` that looks complete next to figures from an older run. Each file is
//! therefore written to a hidden temporary in the same directory (so that the final
//! rename stays on one file system and is atomic per file), and the temporaries are
//! renamed only after all of them were written; dropping an uncommitted [`StagedOutput`]
//! removes its temporaries.

use std::fs;
use std::io::Write;
use std::path::{Path, PathBuf};

use super::ReportError;

/// A set of files being written into one directory.
#[derive(Debug)]
pub struct StagedOutput {
    dir: PathBuf,
    /// (temporary, final) for every staged file not yet renamed.
    pending: Vec<(PathBuf, PathBuf)>,
}

/// The temporary name of `name`: hidden, and with a suffix no output file has.
pub fn temporary_name(name: &str) -> String {
    format!(".{name}.tmp")
}

impl StagedOutput {
    /// Creates `dir` (and its parents) if needed. Called before long work starts, so that an
    /// unwritable output directory is reported before minutes are spent computing.
    pub fn new(dir: &Path) -> Result<Self, ReportError> {
        fs::create_dir_all(dir).map_err(|e| ReportError::io(dir, e))?;
        if !dir.is_dir() {
            return Err(ReportError::io(
                dir,
                std::io::Error::other("exists and is not a directory"),
            ));
        }
        Ok(Self {
            dir: dir.to_path_buf(),
            pending: Vec::new(),
        })
    }

    /// The output directory.
    pub fn dir(&self) -> &Path {
        &self.dir
    }

    /// Writes `contents` to the temporary of `name` and flushes it to disk.
    pub fn stage(&mut self, name: &str, contents: &[u8]) -> Result<(), ReportError> {
        let temporary = self.dir.join(temporary_name(name));
        let target = self.dir.join(name);
        // Registered before writing, so that a failed write is cleaned up too.
        self.pending.push((temporary.clone(), target));
        let mut file = fs::File::create(&temporary).map_err(|e| ReportError::io(&temporary, e))?;
        file.write_all(contents)
            .and_then(|()| file.sync_all())
            .map_err(|e| ReportError::io(&temporary, e))
    }

    /// Renames every temporary to its final name; returns the final paths in staging order.
    /// A directory in the way of a final name is found before anything is renamed, so
    /// that the set is not left half old, half new for that reason.
    pub fn commit(mut self) -> Result<Vec<PathBuf>, ReportError> {
        if let Some((_, target)) = self.pending.iter().find(|(_, t)| t.is_dir()) {
            return Err(ReportError::io(
                target,
                std::io::Error::other("is a directory; the output file cannot replace it"),
            ));
        }
        let mut done = Vec::with_capacity(self.pending.len());
        while !self.pending.is_empty() {
            let (temporary, target) = self.pending.remove(0);
            if let Err(e) = fs::rename(&temporary, &target) {
                let _ = fs::remove_file(&temporary);
                return Err(ReportError::io(&target, e));
            }
            done.push(target);
        }
        Ok(done)
    }
}

impl Drop for StagedOutput {
    fn drop(&mut self) {
        for (temporary, _) in self.pending.drain(..) {
            let _ = fs::remove_file(temporary);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scratch(tag: &str) -> PathBuf {
        let dir =
            std::env::temp_dir().join(format!("railride-staging-{tag}-{}", std::process::id()));
        let _ = fs::remove_dir_all(&dir);
        dir
    }

    #[test]
    fn files_appear_only_on_commit() {
        let dir = scratch("commit");
        let mut out = StagedOutput::new(&dir).unwrap();
        out.stage("a.csv", b"x\n").unwrap();
        assert!(!dir.join("a.csv").exists());
        assert!(dir.join(".a.csv.tmp").exists());
        let paths = out.commit().unwrap();
        assert_eq!(paths, vec![dir.join("a.csv")]);
        assert_eq!(fs::read(dir.join("a.csv")).unwrap(), b"x\n");
        assert!(!dir.join(".a.csv.tmp").exists());
        fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn dropping_removes_temporaries() {
        let dir = scratch("drop");
        {
            let mut out = StagedOutput::new(&dir).unwrap();
            out.stage("a.csv", b"x\n").unwrap();
        }
        assert_eq!(fs::read_dir(&dir).unwrap().count(), 0);
        fs::remove_dir_all(&dir).unwrap();
    }
}
