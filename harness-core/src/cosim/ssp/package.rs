//! Opening an SSP system: a `.ssp` archive (unpacked into a temporary folder within the
//! same limits and checks as an FMU archive), a folder holding `SystemStructure.ssd`, or an
//! `.ssd` file. Every file the system names (FMUs, parameter files) must lie inside the
//! archive; a folder's system may name files beside it by relative paths.

use std::path::{Component, Path, PathBuf};

use std::rc::Rc;

use super::document::{self, SspError, SystemStructure};
use super::tree::Element;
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
    /// The bytes the archive unpacked to (none for a folder or an `.ssd`), the first part
    /// of the system's unpacking budget.
    pub unpacked_bytes: u64,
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
    if relative_path
        .components()
        .any(|component| matches!(component, Component::ParentDir))
    {
        return Err(bad(if contained {
            "lies outside the archive"
        } else {
            "lies outside the system's folder"
        }));
    }
    let path = folder.join(relative_path);
    if !path.exists() {
        return Err(bad("does not exist"));
    }
    // A symbolic link may not lead out of the folder either.
    let inside = match (std::fs::canonicalize(folder), std::fs::canonicalize(&path)) {
        (Ok(folder), Ok(file)) => file.starts_with(folder),
        _ => false,
    };
    if !inside {
        return Err(bad(if contained {
            "lies outside the archive (through a symbolic link)"
        } else {
            "lies outside the system's folder (through a symbolic link)"
        }));
    }
    if !std::fs::metadata(&path).is_ok_and(|metadata| metadata.is_file()) {
        return Err(bad("is not a regular file"));
    }
    Ok(path)
}

/// Opens `path`: a `.ssp` archive, a folder with `SystemStructure.ssd`, or an `.ssd` file.
pub fn open(path: &Path, limits: &ArchiveLimits) -> Result<Package, SspError> {
    if !path.exists() {
        return Err(SspError::new(path, "no such file or folder"));
    }
    if !(path.is_dir() || path.is_file()) {
        return Err(SspError::new(
            path,
            "neither a folder nor a regular file (a device or a FIFO is not a system)",
        ));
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
        let unpacked = crate::scratch_folder::create("harness-ssp")
            .map_err(|error| SspError::new(path, error.to_string()))?;
        let unpacked_bytes = crate::fmu::unpack_archive(path, unpacked.path(), limits)
            .map_err(|error| SspError::new(path, error.to_string()))?;
        let ssd = unpacked.path().join(SYSTEM_STRUCTURE);
        if !ssd.is_file() {
            return Err(SspError::new(
                path,
                format!("the archive has no {SYSTEM_STRUCTURE} at its root"),
            ));
        }
        (
            ssd,
            unpacked.path().to_path_buf(),
            true,
            Some((unpacked, unpacked_bytes)),
        )
    };
    let text = read_text(&ssd, limits)?;
    let tree_limits = system_limits(limits).tree;
    // Each parameter file is read and parsed once, however many bindings name it.
    let parsed: std::cell::RefCell<std::collections::HashMap<PathBuf, Rc<Element>>> =
        Default::default();
    let read = |relative: &str| -> Result<(PathBuf, Rc<Element>), SspError> {
        let file = resolve(&folder, contained, relative, "a parameter binding", path)?;
        if let Some(tree) = parsed.borrow().get(&file) {
            return Ok((file, tree.clone()));
        }
        let text = read_text(&file, limits)?;
        let tree = Rc::new(
            super::tree::parse(&text, tree_limits)
                .map_err(|message| SspError::new(&file, message))?,
        );
        parsed.borrow_mut().insert(file.clone(), tree.clone());
        Ok((file, tree))
    };
    let shown = if unpacked.is_some() {
        path.join(SYSTEM_STRUCTURE)
    } else {
        ssd.clone()
    };
    let system_limits = system_limits(limits);
    let structure = document::parse(&shown, &text, &read, system_limits)?;
    let (unpacked, unpacked_bytes) = match unpacked {
        Some((folder, bytes)) => (Some(folder), bytes),
        None => (None, 0),
    };
    Ok(Package {
        path: path.to_path_buf(),
        structure,
        folder,
        contained,
        unpacked_bytes,
        _unpacked: unpacked,
    })
}

/// A text file of the system: a regular file (never a device or a FIFO, which could be
/// endless or block), within the limit of an SSP text file's size, read no further than it.
/// The bounds on an SSP system's text files and what they add up to, from `limits`.
pub(crate) fn system_limits(limits: &ArchiveLimits) -> document::SystemLimits {
    document::SystemLimits {
        tree: super::tree::TreeLimits {
            max_depth: limits.max_ssp_depth,
            max_elements: limits.max_ssp_elements,
        },
        max_components: limits.max_ssp_components,
        max_bindings: limits.max_ssp_bindings,
        max_parameters: limits.max_ssp_parameters,
    }
}

pub(crate) fn read_text(path: &Path, limits: &ArchiveLimits) -> Result<String, SspError> {
    use std::io::Read;
    let metadata =
        std::fs::metadata(path).map_err(|error| SspError::new(path, error.to_string()))?;
    if !metadata.is_file() {
        return Err(SspError::new(path, "not a regular file"));
    }
    let most = limits.max_ssp_text_bytes;
    let too_large = |size: u64| {
        SspError::new(
            path,
            format!(
                "{size} bytes, more than the {most} allowed for an SSP text file \
                 (raise --max-ssp-text-mib)"
            ),
        )
    };
    if metadata.len() > most {
        return Err(too_large(metadata.len()));
    }
    let mut bytes = Vec::new();
    std::fs::File::open(path)
        .and_then(|file| file.take(most + 1).read_to_end(&mut bytes))
        .map_err(|error| SspError::new(path, error.to_string()))?;
    if bytes.len() as u64 > most {
        return Err(too_large(bytes.len() as u64));
    }
    String::from_utf8(bytes).map_err(|_| SspError::new(path, "the file is not UTF-8 text"))
}
