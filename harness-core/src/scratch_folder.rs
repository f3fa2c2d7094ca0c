//! Temporary folders that only their owner can enter.
//!
//! What the harness unpacks (FMU binaries, SSP parameter files) and what its child
//! processes write lies in temporary folders, which `tempfile` creates with the default
//! permissions: on a shared machine with the usual umask, anyone could list and read them,
//! or swap a binary between unpacking and loading it in a folder they could write to.
//! [`create`] makes each one with mode 0700 (on Unix; Windows' temporary folder is already
//! the user's own).

use std::io;

/// A new temporary folder named `prefix` followed by random characters, in the temporary
/// folder of the process, that only its owner can read, write or enter; it is removed when
/// the returned guard is dropped.
pub fn create(prefix: &str) -> io::Result<tempfile::TempDir> {
    let mut builder = tempfile::Builder::new();
    builder.prefix(prefix);
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        builder.permissions(std::fs::Permissions::from_mode(0o700));
    }
    builder.tempdir()
}

#[cfg(test)]
mod tests {
    #[cfg(unix)]
    #[test]
    fn a_scratch_folder_is_its_owners_alone_whatever_the_umask() {
        use std::os::unix::fs::PermissionsExt;
        let folder = super::create("scratch-test").unwrap();
        let mode = std::fs::metadata(folder.path())
            .unwrap()
            .permissions()
            .mode();
        assert_eq!(mode & 0o777, 0o700, "{mode:o}");
        assert!(folder
            .path()
            .file_name()
            .unwrap()
            .to_string_lossy()
            .starts_with("scratch-test"));
    }
}
