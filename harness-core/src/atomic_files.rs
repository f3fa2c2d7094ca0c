//! Writing result files so that a reader never sees half a file: the bytes go to a temporary
//! file in the same folder, which then replaces the target in one rename; a [`FileSet`]
//! replaces several files only once all of them are written.

use std::io::Write;
use std::path::{Path, PathBuf};

/// Writes `bytes` to `path` atomically (a crash leaves the old file or none, never a part).
pub fn write_atomically(path: &Path, bytes: &[u8]) -> std::io::Result<()> {
    write_atomically_with(path, |writer| writer.write_all(bytes))
}

/// Streams what `write` produces to `path` atomically, through a buffer, without holding
/// the whole file in memory.
pub fn write_atomically_with(
    path: &Path,
    write: impl FnOnce(&mut dyn Write) -> std::io::Result<()>,
) -> std::io::Result<()> {
    let file = stage(path, write)?;
    file.persist(path).map_err(|error| error.error)?;
    Ok(())
}

/// The process's umask, read from `/proc/self/status` (setting and restoring it would race
/// with other threads creating files); the common 022 where it cannot be read.
#[cfg(unix)]
fn umask() -> u32 {
    std::fs::read_to_string("/proc/self/status")
        .ok()
        .and_then(|status| {
            let line = status.lines().find(|line| line.starts_with("Umask:"))?;
            u32::from_str_radix(line.trim_start_matches("Umask:").trim(), 8).ok()
        })
        .unwrap_or(0o022)
}

/// Writes what `write` produces into a temporary file beside `path` (its folder made if
/// missing), with the permissions
/// `path` has (or those of a new file under the umask), flushed to disk; the file is
/// removed if anything fails.
fn stage(
    path: &Path,
    write: impl FnOnce(&mut dyn Write) -> std::io::Result<()>,
) -> std::io::Result<tempfile::NamedTempFile> {
    let folder = match path.parent() {
        Some(parent) if !parent.as_os_str().is_empty() => parent,
        _ => Path::new("."),
    };
    // A result's folder is made when it is missing, as the figures' folders are.
    std::fs::create_dir_all(folder)?;
    let mut file = tempfile::NamedTempFile::new_in(folder)?;
    {
        let mut buffered = std::io::BufWriter::new(file.as_file_mut());
        write(&mut buffered)?;
        buffered.flush()?;
    }
    // A temporary file is private to its owner; a result file is not. A file replaced keeps
    // its permission bits (read from the file itself, never through a symbolic link, and
    // without set-user-ID, set-group-ID or sticky bits); a new one gets rw-rw-rw- less the
    // umask, as any program's new file does.
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        let mode = match std::fs::symlink_metadata(path) {
            Ok(metadata) if metadata.file_type().is_file() => metadata.permissions().mode() & 0o777,
            _ => 0o666 & !umask(),
        };
        file.as_file()
            .set_permissions(std::fs::Permissions::from_mode(mode))?;
    }
    file.as_file().sync_all()?;
    Ok(file)
}

/// Several result files replaced together: each is written in full to a temporary file
/// beside its target first, and only when all are written do they replace their targets.
/// A write that fails (a full disk, a size limit) leaves every previous file as it was.
#[derive(Default)]
pub struct FileSet {
    staged: Vec<(PathBuf, tempfile::NamedTempFile)>,
}

/// Which file of a [`FileSet`] failed, and why.
#[derive(Debug, thiserror::Error)]
#[error("writing {}: {source}", path.display())]
pub struct FileSetError {
    pub path: PathBuf,
    pub source: std::io::Error,
}

impl FileSet {
    pub fn new() -> FileSet {
        FileSet::default()
    }

    /// Writes `bytes` for `path` into its temporary file.
    pub fn add(&mut self, path: &Path, bytes: &[u8]) -> Result<(), FileSetError> {
        self.add_with(path, |writer| writer.write_all(bytes))
    }

    /// Writes what `write` produces for `path` into its temporary file.
    pub fn add_with(
        &mut self,
        path: &Path,
        write: impl FnOnce(&mut dyn Write) -> std::io::Result<()>,
    ) -> Result<(), FileSetError> {
        let file = stage(path, write).map_err(|source| FileSetError {
            path: path.to_path_buf(),
            source,
        })?;
        self.staged.push((path.to_path_buf(), file));
        Ok(())
    }

    /// Replaces the targets, in the order they were added. A target that is a folder is
    /// refused before any is replaced.
    pub fn commit(self) -> Result<Vec<PathBuf>, FileSetError> {
        for (path, _) in &self.staged {
            if path.is_dir() {
                return Err(FileSetError {
                    path: path.clone(),
                    source: std::io::Error::other("it is a folder"),
                });
            }
        }
        let mut written = Vec::with_capacity(self.staged.len());
        for (path, file) in self.staged {
            file.persist(&path).map_err(|error| FileSetError {
                path: path.clone(),
                source: error.error,
            })?;
            written.push(path);
        }
        Ok(written)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn replaces_the_file_and_leaves_no_temporary_behind() {
        let folder = tempfile::tempdir().unwrap();
        let path = folder.path().join("result.json");
        std::fs::write(&path, "old").unwrap();
        write_atomically(&path, b"new").unwrap();
        assert_eq!(std::fs::read_to_string(&path).unwrap(), "new");
        assert_eq!(std::fs::read_dir(folder.path()).unwrap().count(), 1);
        #[cfg(unix)]
        {
            use std::os::unix::fs::PermissionsExt;
            let mode = |path: &Path| std::fs::metadata(path).unwrap().permissions().mode();
            // A new file: rw-rw-rw- less the umask, as a file this process creates itself.
            let fresh = folder.path().join("fresh.csv");
            write_atomically(&fresh, b"x").unwrap();
            let plain = folder.path().join("plain.csv");
            std::fs::write(&plain, b"x").unwrap();
            assert_eq!(mode(&fresh) & 0o7777, mode(&plain) & 0o7777);
            assert_eq!(mode(&fresh) & 0o777, 0o666 & !umask());
            // A replaced file keeps its bits, without set-user-ID, set-group-ID or sticky.
            std::fs::set_permissions(&path, std::fs::Permissions::from_mode(0o4751)).unwrap();
            write_atomically(&path, b"again").unwrap();
            assert_eq!(mode(&path) & 0o7777, 0o751);
            // Through a symbolic link: the link is replaced by a file with the new-file
            // bits, and the file it pointed at keeps its own.
            let secret = folder.path().join("secret");
            std::fs::write(&secret, b"s").unwrap();
            std::fs::set_permissions(&secret, std::fs::Permissions::from_mode(0o600)).unwrap();
            let link = folder.path().join("link.csv");
            std::os::unix::fs::symlink(&secret, &link).unwrap();
            write_atomically(&link, b"out").unwrap();
            assert!(std::fs::symlink_metadata(&link)
                .unwrap()
                .file_type()
                .is_file());
            assert_eq!(mode(&link) & 0o777, 0o666 & !umask());
            assert_eq!(std::fs::read(&secret).unwrap(), b"s");
            assert_eq!(mode(&secret) & 0o777, 0o600);
        }
    }

    #[test]
    fn a_file_set_replaces_nothing_when_one_target_fails() {
        let folder = tempfile::tempdir().unwrap();
        let first = folder.path().join("result.json");
        let second = folder.path().join("figure.png");
        std::fs::write(&first, "old").unwrap();
        std::fs::create_dir(&second).unwrap();
        let mut set = FileSet::new();
        set.add(&first, b"new").unwrap();
        set.add(&second, b"png").unwrap();
        let error = set.commit().unwrap_err();
        assert_eq!(error.path, second);
        assert_eq!(std::fs::read_to_string(&first).unwrap(), "old");
        assert_eq!(std::fs::read_dir(folder.path()).unwrap().count(), 2);
    }
}
