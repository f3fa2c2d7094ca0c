//! The archives `pack` writes: an FMU's entries, the platforms they hold, and a zip written
//! atomically with a fixed timestamp.

use std::io::Write;
use std::path::Path;

use anyhow::{Context, Result};
use zip::write::SimpleFileOptions;

/// An archive entry: its name, its bytes, and its Unix mode when it is not the default.
pub type ZipEntry = (String, Vec<u8>, Option<u32>);

/// A built library and the FMI 2.0 platform folder it goes into.
pub struct Binary {
    pub platform: &'static str,
    pub file_name: String,
    pub bytes: Vec<u8>,
}

/// The entries of an FMU: the model description at the root, then each binary under
/// `binaries/<platform>/`, executable.
pub fn fmu_entries(description: Vec<u8>, binaries: Vec<Binary>) -> Vec<ZipEntry> {
    let mut entries = vec![("modelDescription.xml".to_string(), description, None)];
    entries.extend(binaries.into_iter().map(|binary| {
        (
            format!("binaries/{}/{}", binary.platform, binary.file_name),
            binary.bytes,
            Some(0o755),
        )
    }));
    entries
}

/// The platform folders that `entries` hold a file in, in their order.
pub fn platforms(entries: &[ZipEntry]) -> Vec<String> {
    let mut found: Vec<String> = Vec::new();
    for (name, _, _) in entries {
        let mut parts = name.split('/');
        if let (Some("binaries"), Some(platform), Some(file)) =
            (parts.next(), parts.next(), parts.next())
        {
            if !file.is_empty() && !found.iter().any(|known| known == platform) {
                found.push(platform.to_string());
            }
        }
    }
    found
}

/// Writes a zip archive of `entries` to `target`, beside it first and then moved over it:
/// an interrupted pack leaves the previous archive whole. A fixed timestamp keeps the
/// archive the same for the same inputs.
pub fn write_zip(target: &Path, entries: &[ZipEntry]) -> Result<()> {
    let folder = target.parent().context("the archive has no folder")?;
    let mut file = tempfile::NamedTempFile::new_in(folder)
        .with_context(|| format!("creating a temporary file in {}", folder.display()))?;
    let mut archive = zip::ZipWriter::new(file.as_file_mut());
    let options = SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated)
        .last_modified_time(zip::DateTime::default());
    for (entry, bytes, mode) in entries {
        let entry_options = match mode {
            Some(mode) => options.unix_permissions(*mode),
            None => options,
        };
        archive.start_file(entry.as_str(), entry_options)?;
        archive.write_all(bytes)?;
    }
    archive.finish()?;
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        file.as_file()
            .set_permissions(std::fs::Permissions::from_mode(0o644))?;
    }
    file.as_file().sync_all()?;
    file.persist(target)
        .with_context(|| format!("writing {}", target.display()))?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn binary(platform: &'static str, file_name: &str, bytes: &[u8]) -> Binary {
        Binary {
            platform,
            file_name: file_name.to_string(),
            bytes: bytes.to_vec(),
        }
    }

    /// The entries read back from an archive: (name, bytes, Unix mode).
    fn read_back(path: &Path) -> Vec<(String, Vec<u8>, Option<u32>)> {
        let mut archive = zip::ZipArchive::new(std::fs::File::open(path).unwrap()).unwrap();
        (0..archive.len())
            .map(|index| {
                let mut entry = archive.by_index(index).unwrap();
                let mut bytes = Vec::new();
                std::io::Read::read_to_end(&mut entry, &mut bytes).unwrap();
                let mode = entry.unix_mode().map(|mode| mode & 0o777);
                assert!(entry.last_modified().is_some());
                (entry.name().to_string(), bytes, mode)
            })
            .collect()
    }

    #[test]
    fn an_fmu_holds_exactly_its_description_and_binaries() {
        let entries = fmu_entries(
            b"<fmiModelDescription/>".to_vec(),
            vec![
                binary("linux64", "Model.so", b"elf"),
                binary("win64", "Model.dll", b"pe"),
            ],
        );
        let names: Vec<&str> = entries.iter().map(|(name, _, _)| name.as_str()).collect();
        assert_eq!(
            names,
            [
                "modelDescription.xml",
                "binaries/linux64/Model.so",
                "binaries/win64/Model.dll"
            ]
        );
        assert_eq!(entries[0].2, None);
        assert!(entries[1..].iter().all(|(_, _, mode)| *mode == Some(0o755)));
        assert_eq!(platforms(&entries), ["linux64", "win64"]);
    }

    #[test]
    fn the_platforms_reported_are_the_folders_with_a_binary_in_them() {
        let linux_only = fmu_entries(Vec::new(), vec![binary("linux64", "M.so", b"")]);
        assert_eq!(platforms(&linux_only), ["linux64"]);
        assert!(platforms(&fmu_entries(Vec::new(), Vec::new())).is_empty());
        let odd: Vec<ZipEntry> = vec![
            ("binaries/".into(), Vec::new(), None),
            ("binaries/win64/".into(), Vec::new(), None),
            ("documentation/binaries/linux32/x".into(), Vec::new(), None),
            ("binaries/darwin64/M.dylib".into(), Vec::new(), None),
            ("binaries/darwin64/other.dylib".into(), Vec::new(), None),
        ];
        assert_eq!(platforms(&odd), ["darwin64"]);
    }

    #[test]
    fn the_archive_holds_the_entries_as_given_and_is_the_same_each_time() {
        let folder = tempfile::tempdir().unwrap();
        let target = folder.path().join("Model.fmu");
        let entries = fmu_entries(
            b"<fmiModelDescription/>".to_vec(),
            vec![binary("linux64", "Model.so", &[7u8; 5000])],
        );
        write_zip(&target, &entries).unwrap();
        let first = std::fs::read(&target).unwrap();
        let read = read_back(&target);
        let shape = |entries: &[ZipEntry]| -> Vec<(String, Option<u32>)> {
            entries
                .iter()
                .map(|(name, _, mode)| (name.clone(), Some(mode.unwrap_or(0o644))))
                .collect()
        };
        // Names and modes (the default is rw-r--r--), then the bytes of each.
        assert_eq!(shape(&read), shape(&entries));
        for ((name, bytes, _), (_, expected, _)) in read.iter().zip(&entries) {
            assert!(bytes == expected, "{name}: other bytes read back");
        }
        write_zip(&target, &entries).unwrap();
        assert_eq!(std::fs::read(&target).unwrap(), first, "not reproducible");
        // Nothing else is left in the folder (the temporary file was moved over the target).
        let names: Vec<_> = std::fs::read_dir(folder.path())
            .unwrap()
            .map(|entry| entry.unwrap().file_name())
            .collect();
        assert_eq!(names, ["Model.fmu"]);
    }
}
