//! Opening an FMI 2.0 Co-Simulation FMU: an `.fmu` file or an unpacked folder.
//!
//! Unpacking and the schema are the `fmi` crate's. Before it unpacks, every archive entry is
//! checked: an absolute path, a `..` component or a symbolic link is refused, so nothing is
//! ever written outside the temporary folder.

use std::fs::File;
use std::io::Read;
use std::path::{Component, Path, PathBuf};
use std::str::FromStr;

use fmi::fmi2::import::Fmi2Import;
use fmi::traits::FmiImport;
use fmi_schema::fmi2::Fmi2ModelDescription;

use super::description::{fmi_version, ModelInfo};
use super::error::FmuError;

const MODEL_DESCRIPTION: &str = "modelDescription.xml";

/// An FMU ready to instantiate.
#[derive(Debug)]
pub struct Fmu {
    pub path: PathBuf,
    pub info: ModelInfo,
    pub(super) import: Fmi2Import,
}

/// Opens `path` (a `.fmu` file or an unpacked FMU folder) and checks that it can run here.
pub fn open(path: &Path) -> Result<Fmu, FmuError> {
    if !path.exists() {
        return Err(FmuError::NotFound {
            path: path.to_path_buf(),
        });
    }
    let io_error = |error: std::io::Error| FmuError::Io {
        path: path.to_path_buf(),
        reason: error.to_string(),
    };
    let (xml, import) = if path.is_dir() {
        let description_path = path.join(MODEL_DESCRIPTION);
        if !description_path.is_file() {
            return Err(FmuError::NoModelDescription {
                path: path.to_path_buf(),
            });
        }
        let xml = std::fs::read_to_string(&description_path).map_err(io_error)?;
        let schema = parse(path, &xml)?;
        drop(schema);
        let folder = tempfile::Builder::new()
            .prefix("harness-fmu")
            .tempdir()
            .map_err(io_error)?;
        copy_folder(path, folder.path()).map_err(io_error)?;
        let import =
            Fmi2Import::new(folder, &xml).map_err(|error| FmuError::BadModelDescription {
                path: path.to_path_buf(),
                reason: error.to_string(),
            })?;
        (xml, import)
    } else {
        let xml = read_checked_archive(path)?;
        parse(path, &xml)?;
        let file = File::open(path).map_err(io_error)?;
        let import: Fmi2Import = fmi::import::new(file).map_err(|error| FmuError::Io {
            path: path.to_path_buf(),
            reason: error.to_string(),
        })?;
        (xml, import)
    };
    let info = ModelInfo::new(import.model_description(), &xml).map_err(|reason| {
        FmuError::BadModelDescription {
            path: path.to_path_buf(),
            reason,
        }
    })?;
    let capabilities = info
        .co_simulation
        .as_ref()
        .ok_or_else(|| FmuError::NoCoSimulation {
            path: path.to_path_buf(),
        })?;
    let library = import
        .shared_lib_path(&capabilities.model_identifier)
        .map_err(|error| FmuError::NoBinary {
            path: path.to_path_buf(),
            expected: error.to_string(),
        })?;
    if !import.archive_path().join(&library).is_file() {
        return Err(FmuError::NoBinary {
            path: path.to_path_buf(),
            expected: library.display().to_string(),
        });
    }
    Ok(Fmu {
        path: path.to_path_buf(),
        info,
        import,
    })
}

/// Parses the description as FMI 2.0, classifying what is wrong.
fn parse(path: &Path, xml: &str) -> Result<Fmi2ModelDescription, FmuError> {
    let bad = |reason: String| FmuError::BadModelDescription {
        path: path.to_path_buf(),
        reason,
    };
    let version = fmi_version(xml).map_err(bad)?;
    if !version.starts_with("2.") {
        return Err(FmuError::NotFmi2 {
            path: path.to_path_buf(),
            version,
        });
    }
    Fmi2ModelDescription::from_str(xml).map_err(|error| bad(error.to_string()))
}

/// Checks every entry of the archive and returns its model description.
fn read_checked_archive(path: &Path) -> Result<String, FmuError> {
    let file = File::open(path).map_err(|error| FmuError::Io {
        path: path.to_path_buf(),
        reason: error.to_string(),
    })?;
    let mut archive = zip::ZipArchive::new(file).map_err(|error| FmuError::NotAZip {
        path: path.to_path_buf(),
        reason: error.to_string(),
    })?;
    for index in 0..archive.len() {
        let entry = archive
            .by_index_raw(index)
            .map_err(|error| FmuError::NotAZip {
                path: path.to_path_buf(),
                reason: error.to_string(),
            })?;
        let name = entry.name().to_string();
        let unsafe_entry = |reason| FmuError::UnsafeEntry {
            path: path.to_path_buf(),
            entry: name.clone(),
            reason,
        };
        let entry_path = Path::new(&name);
        if name.starts_with('/')
            || name.starts_with('\\')
            || entry_path.has_root()
            || name.contains(':')
        {
            return Err(unsafe_entry("an absolute path"));
        }
        if entry_path
            .components()
            .any(|component| component == Component::ParentDir)
            || name.split(['/', '\\']).any(|part| part == "..")
        {
            return Err(unsafe_entry("a \"..\" component"));
        }
        if entry.is_symlink() {
            return Err(unsafe_entry("a symbolic link"));
        }
    }
    let mut description =
        archive
            .by_name(MODEL_DESCRIPTION)
            .map_err(|_| FmuError::NoModelDescription {
                path: path.to_path_buf(),
            })?;
    let mut xml = String::new();
    description
        .read_to_string(&mut xml)
        .map_err(|error| FmuError::BadModelDescription {
            path: path.to_path_buf(),
            reason: format!("cannot read it as UTF-8 text: {error}"),
        })?;
    Ok(xml)
}

/// Copies an unpacked FMU into the temporary folder (symbolic links are not followed).
fn copy_folder(source: &Path, destination: &Path) -> std::io::Result<()> {
    for entry in std::fs::read_dir(source)? {
        let entry = entry?;
        let kind = entry.file_type()?;
        let target = destination.join(entry.file_name());
        if kind.is_dir() {
            std::fs::create_dir_all(&target)?;
            copy_folder(&entry.path(), &target)?;
        } else if kind.is_file() {
            std::fs::copy(entry.path(), &target)?;
        }
    }
    Ok(())
}
