//! Output files that appear under their final names only once every one of them has been
//! written in full.
//!
//! A study that fails half-way (a full disk, a plotting error, an interrupt) must not leave
//! a `comfort.csv` that looks complete next to figures from an older run. Each file is
//! therefore written to a hidden temporary in the same directory (so that the final
//! rename stays on one file system and is atomic per file), and the temporaries are
//! renamed only after all of them were written and flushed to disk; dropping an
//! uncommitted [`StagedOutput`] removes its temporaries.

use std::fs::{self, File};
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};

use super::ReportError;

/// A set of files being written into one directory.
#[derive(Debug)]
pub struct StagedOutput {
    dir: PathBuf,
    /// Every staged file not yet renamed.
    pending: Vec<Pending>,
}

#[derive(Debug)]
struct Pending {
    temporary: PathBuf,
    target: PathBuf,
    /// The written temporary, kept open until [`StagedOutput::commit`] flushes it to
    /// disk; `None` while a [`StagedWriter`] still writes it.
    file: Option<File>,
}

/// A staged file written as it is produced ([`StagedOutput::stream`]), through a buffer.
#[derive(Debug)]
pub struct StagedWriter {
    temporary: PathBuf,
    writer: BufWriter<File>,
}

impl StagedWriter {
    /// Appends `bytes`.
    pub fn write(&mut self, bytes: &[u8]) -> Result<(), ReportError> {
        self.writer
            .write_all(bytes)
            .map_err(|e| ReportError::io(&self.temporary, e))
    }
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

    /// Creates the temporary of `name`, registered before anything is written to it, so
    /// that a failed write is cleaned up too.
    fn create(&mut self, name: &str) -> Result<(PathBuf, File), ReportError> {
        let temporary = self.dir.join(temporary_name(name));
        self.pending.push(Pending {
            temporary: temporary.clone(),
            target: self.dir.join(name),
            file: None,
        });
        let file = File::create(&temporary).map_err(|e| ReportError::io(&temporary, e))?;
        Ok((temporary, file))
    }

    /// Writes `contents` to the temporary of `name` (flushed to disk by
    /// [`commit`](Self::commit)).
    pub fn stage(&mut self, name: &str, contents: &[u8]) -> Result<(), ReportError> {
        let (temporary, mut file) = self.create(name)?;
        file.write_all(contents)
            .map_err(|e| ReportError::io(&temporary, e))?;
        self.pending.last_mut().expect("just registered").file = Some(file);
        Ok(())
    }

    /// Opens the temporary of `name` for writing piece by piece (a long ride's
    /// `ride.csv`); hand the writer back to [`finish`](Self::finish) before committing.
    pub fn stream(&mut self, name: &str) -> Result<StagedWriter, ReportError> {
        let (temporary, file) = self.create(name)?;
        Ok(StagedWriter {
            temporary,
            writer: BufWriter::with_capacity(1 << 16, file),
        })
    }

    /// Writes out what `writer` still buffers; the file is then staged like the others.
    pub fn finish(&mut self, writer: StagedWriter) -> Result<(), ReportError> {
        let StagedWriter { temporary, writer } = writer;
        let file = writer
            .into_inner()
            .map_err(|e| ReportError::io(&temporary, e.into_error()))?;
        let pending = self
            .pending
            .iter_mut()
            .find(|p| p.temporary == temporary)
            .expect("a writer of this output");
        pending.file = Some(file);
        Ok(())
    }

    /// Flushes every temporary to disk, then renames each to its final name; returns the
    /// final paths in staging order. The flushes run in parallel (one journal commit can
    /// then serve several files; one after another they cost a commit each, about 7 ms
    /// apiece on a loaded machine), and all of them complete before the first rename. A
    /// directory in the way of a final name is found before anything is renamed, so
    /// that the set is not left half old, half new for that reason; a rename that fails
    /// anyway is reported (the first in staging order) and its temporary removed.
    pub fn commit(mut self) -> Result<Vec<PathBuf>, ReportError> {
        if let Some(p) = self.pending.iter().find(|p| p.target.is_dir()) {
            return Err(ReportError::io(
                &p.target,
                std::io::Error::other("is a directory; the output file cannot replace it"),
            ));
        }
        if let Some(p) = self.pending.iter().find(|p| p.file.is_none()) {
            return Err(ReportError::io(
                &p.temporary,
                std::io::Error::other("was not finished before the outputs were committed"),
            ));
        }
        std::thread::scope(|scope| {
            let syncs: Vec<_> = self
                .pending
                .iter()
                .map(|p| {
                    let file = p.file.as_ref().expect("checked above");
                    (&p.temporary, scope.spawn(|| file.sync_all()))
                })
                .collect();
            for (temporary, sync) in syncs {
                sync.join()
                    .expect("fsync does not panic")
                    .map_err(|e| ReportError::io(temporary, e))?;
            }
            Ok::<(), ReportError>(())
        })?;
        // The renames run in parallel too: replacing a file frees the old one's blocks,
        // which waits for the journal, and those waits overlap.
        let pending = std::mem::take(&mut self.pending);
        let renamed: Vec<std::io::Result<()>> = std::thread::scope(|scope| {
            let renames: Vec<_> = pending
                .iter()
                .map(|p| scope.spawn(|| fs::rename(&p.temporary, &p.target)))
                .collect();
            renames
                .into_iter()
                .map(|r| r.join().expect("rename does not panic"))
                .collect()
        });
        let mut first_error = None;
        for (p, result) in pending.iter().zip(renamed) {
            if let Err(e) = result {
                let _ = fs::remove_file(&p.temporary);
                first_error.get_or_insert(ReportError::io(&p.target, e));
            }
        }
        match first_error {
            Some(e) => Err(e),
            None => Ok(pending.into_iter().map(|p| p.target).collect()),
        }
    }
}

impl Drop for StagedOutput {
    fn drop(&mut self) {
        for pending in self.pending.drain(..) {
            drop(pending.file);
            let _ = fs::remove_file(pending.temporary);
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

    #[test]
    fn streamed_files_are_staged_like_the_others() {
        let dir = scratch("stream");
        let mut out = StagedOutput::new(&dir).unwrap();
        out.stage("a.csv", b"x\n").unwrap();
        let mut w = out.stream("b.csv").unwrap();
        for k in 0..100_000 {
            w.write(format!("{k}\n").as_bytes()).unwrap();
        }
        assert!(!dir.join("b.csv").exists());
        out.finish(w).unwrap();
        let paths = out.commit().unwrap();
        assert_eq!(paths, vec![dir.join("a.csv"), dir.join("b.csv")]);
        let text = fs::read_to_string(dir.join("b.csv")).unwrap();
        assert_eq!(text.lines().count(), 100_000);
        assert!(text.ends_with("99999\n"));
        assert_eq!(fs::read_dir(&dir).unwrap().count(), 2);
        fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn an_unfinished_stream_is_refused_and_cleaned_up() {
        let dir = scratch("unfinished");
        let mut out = StagedOutput::new(&dir).unwrap();
        out.stage("a.csv", b"x\n").unwrap();
        let w = out.stream("b.csv").unwrap();
        let e = out.commit().unwrap_err().to_string();
        assert!(
            e.contains(".b.csv.tmp") && e.contains("not finished"),
            "{e}"
        );
        drop(w);
        assert_eq!(fs::read_dir(&dir).unwrap().count(), 0);
        fs::remove_dir_all(&dir).unwrap();
    }
}
