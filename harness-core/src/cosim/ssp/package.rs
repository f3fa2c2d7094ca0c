//! Opening an SSP system: a `.ssp` archive (unpacked into a temporary folder within the
//! same limits and checks as an FMU archive), a folder holding `SystemStructure.ssd`, or an
//! `.ssd` file. Every file the system names (FMUs, parameter files) must lie inside the
//! archive; a folder's system may name files beside it by relative paths.

use std::path::{Component, Path, PathBuf};

use super::document::{self, SspError, SystemStructure};
use crate::fmu::ArchiveLimits;

/// The name of the system structure inside an SSP.
pub const SYSTEM_STRUCTURE: &str = "SystemStructure.ssd";

/// An opened system: its structure and the folder its relative paths start from.
#[derive(Debug)]
pub struct Package {
    pub path: PathBuf,
    pub structure: SystemStructure,
    /// The folder of the SSD.
    pub folder: PathBuf,
    /// Whether the files must lie inside `folder` (an archive's).
    contained: bool,
    /// The unpacked archive, removed when the package is dropped.
    _unpacked: Option<tempfile::TempDir>,
}

impl Package {
    /// The file a relative path of the system names, checked to stay inside an archive.
    pub fn resolve(&self, relative: &str, origin: &str) -> Result<PathBuf, SspError> {
        resolve(&self.folder, self.contained, relative, origin, &self.path)
    }
}

fn resolve(
    folder: &Path,
    contained: bool,
    relative: &str,
    origin: &str,
    ssp: &Path,
) -> Result<PathBuf, SspError> {
    let relative_path = Path::new(relative);
    let bad =
        |reason: &str| SspError::new(ssp, format!("{origin}: the file \"{relative}\" {reason}"));
    if relative.contains("://") || relative.starts_with("file:") {
        return Err(bad("is a URI; a path relative to the SSD is needed"));
    }
    if relative_path.is_absolute() {
        return Err(bad(
            "is an absolute path; a path relative to the SSD is needed",
        ));
    }
    if contained
        && relative_path
            .components()
            .any(|component| matches!(component, Component::ParentDir))
    {
        return Err(bad("lies outside the archive"));
    }
    let path = folder.join(relative_path);
    if !path.exists() {
        return Err(bad("does not exist"));
    }
    Ok(path)
}

/// Opens `path`: a `.ssp` archive, a folder with `SystemStructure.ssd`, or an `.ssd` file.
pub fn open(path: &Path, limits: &ArchiveLimits) -> Result<Package, SspError> {
    if !path.exists() {
        return Err(SspError::new(path, "no such file or folder"));
    }
    let (ssd, folder, contained, unpacked) = if path.is_dir() {
        let ssd = path.join(SYSTEM_STRUCTURE);
        if !ssd.is_file() {
            return Err(SspError::new(
                path,
                format!("the folder has no {SYSTEM_STRUCTURE}"),
            ));
        }
        (ssd, path.to_path_buf(), false, None)
    } else if path
        .extension()
        .is_some_and(|extension| extension.eq_ignore_ascii_case("ssd"))
    {
        let folder = path
            .parent()
            .map_or_else(|| PathBuf::from("."), Path::to_path_buf);
        (path.to_path_buf(), folder, false, None)
    } else {
        let unpacked = tempfile::Builder::new()
            .prefix("harness-ssp")
            .tempdir()
            .map_err(|error| SspError::new(path, error.to_string()))?;
        crate::fmu::unpack_archive(path, unpacked.path(), limits)
            .map_err(|error| SspError::new(path, error.to_string()))?;
        let ssd = unpacked.path().join(SYSTEM_STRUCTURE);
        if !ssd.is_file() {
            return Err(SspError::new(
                path,
                format!("the archive has no {SYSTEM_STRUCTURE} at its root"),
            ));
        }
        (ssd, unpacked.path().to_path_buf(), true, Some(unpacked))
    };
    let text = read_text(&ssd, limits)?;
    let read = |relative: &str| -> Result<(PathBuf, String), SspError> {
        let file = resolve(&folder, contained, relative, "a parameter binding", path)?;
        let text = read_text(&file, limits)?;
        Ok((file, text))
    };
    let shown = if unpacked.is_some() {
        path.join(SYSTEM_STRUCTURE)
    } else {
        ssd.clone()
    };
    let structure = document::parse(&shown, &text, &read)?;
    Ok(Package {
        path: path.to_path_buf(),
        structure,
        folder,
        contained,
        _unpacked: unpacked,
    })
}

/// A text file of the system, within the limit of a model description's size.
fn read_text(path: &Path, limits: &ArchiveLimits) -> Result<String, SspError> {
    let size = std::fs::metadata(path)
        .map_err(|error| SspError::new(path, error.to_string()))?
        .len();
    if size > limits.max_description_bytes {
        return Err(SspError::new(
            path,
            format!(
                "{size} bytes, more than the {} allowed for a description",
                limits.max_description_bytes
            ),
        ));
    }
    let bytes = std::fs::read(path).map_err(|error| SspError::new(path, error.to_string()))?;
    String::from_utf8(bytes).map_err(|_| SspError::new(path, "the file is not UTF-8 text"))
}
