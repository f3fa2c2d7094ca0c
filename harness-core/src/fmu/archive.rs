//! Opening an FMI 2.0 or FMI 3.0 Co-Simulation FMU: an `.fmu` file or an unpacked folder.
//!
//! An archive is unpacked here, within [`ArchiveLimits`] and after every entry name is checked
//! (see [`super::unpack`]); the FMI 2.0 schema and the loading of its library are the `fmi`
//! crate's, FMI 3.0's description is read by [`super::description_fmi3`].
//! [`describe`] reads only the model description and unpacks nothing. The model identifier
//! must be a plain C identifier, so the library loaded is always
//! `binaries/<platform>/<modelIdentifier>.<suffix>` inside the unpacked folder.

use std::path::{Path, PathBuf};
use std::str::FromStr;

use fmi::fmi2::import::Fmi2Import;
use fmi::traits::FmiImport;
use fmi_schema::fmi2::Fmi2ModelDescription;

use super::description::{fmi_version, ModelInfo};
use super::error::FmuError;
use super::library::Library;
use super::unpack::{self, ArchiveLimits};

/// An FMU ready to instantiate: unpacked, its library checked and loaded.
#[derive(Debug)]
pub struct Fmu {
    pub path: PathBuf,
    pub info: ModelInfo,
    /// The limits it was opened within (a child process opening it again uses the same).
    pub limits: ArchiveLimits,
    /// The bytes it unpacked (or copied) to.
    pub unpacked_bytes: u64,
    /// For `fmi2Instantiate`, the `file:` URI of the unpacked `resources/` folder; for
    /// `fmi3InstantiateCoSimulation`, its absolute path with a trailing separator.
    pub(super) resource_location: String,
    /// Declared before the unpacked folder, so the library is unloaded before the folder is
    /// removed.
    pub(super) library: Library,
    /// Owns the unpacked folder (a temporary folder, removed when the `Fmu` is dropped).
    _unpacked: Unpacked,
}

/// The unpacked folder, held by the FMI 2.0 import or, for FMI 3.0, alone.
#[derive(Debug)]
enum Unpacked {
    Fmi2(#[allow(dead_code)] Box<Fmi2Import>),
    Fmi3(#[allow(dead_code)] tempfile::TempDir),
}

/// Opens `path` (a `.fmu` file or an unpacked FMU folder) within the default limits and
/// checks that it can run here.
pub fn open(path: &Path) -> Result<Fmu, FmuError> {
    open_with(path, &ArchiveLimits::default())
}

/// Opens `path` within `limits` and checks that it can run here.
pub fn open_with(path: &Path, limits: &ArchiveLimits) -> Result<Fmu, FmuError> {
    open_in_budget(path, limits, 0)
}

/// Opens `path` as [`open_with`] does, after `already_unpacked` bytes of the same unpacking
/// budget went to other archives (a system's), so that together they stay within
/// `limits.max_total_bytes`.
pub fn open_in_budget(
    path: &Path,
    limits: &ArchiveLimits,
    already_unpacked: u64,
) -> Result<Fmu, FmuError> {
    let (xml, info) = read_description(path, limits)?;
    let model_identifier = co_simulation_identifier(path, &info)?;
    let io_error = |error: std::io::Error| FmuError::Io {
        path: path.to_path_buf(),
        reason: error.to_string(),
    };
    let folder = crate::scratch_folder::create("harness-fmu").map_err(io_error)?;
    let unpacked_bytes = if path.is_dir() {
        copy_folder(path, folder.path()).map_err(io_error)?
    } else {
        let mut archive = unpack::open_checked(path, limits)?;
        unpack::unpack(path, &mut archive, folder.path(), limits, already_unpacked)?
    };
    let (library, resource_location, unpacked) = if info.is_fmi3() {
        let library = PathBuf::from("binaries")
            .join(fmi3_platform())
            .join(format!(
                "{model_identifier}{}",
                std::env::consts::DLL_SUFFIX
            ));
        let resources = std::path::absolute(folder.path().join("resources")).map_err(io_error)?;
        let mut location = resources.display().to_string();
        location.push(std::path::MAIN_SEPARATOR);
        (library, location, Unpacked::Fmi3(folder))
    } else {
        let import =
            Fmi2Import::new(folder, &xml).map_err(|error| FmuError::BadModelDescription {
                path: path.to_path_buf(),
                version: "2.0".into(),
                reason: error.to_string(),
            })?;
        let library =
            import
                .shared_lib_path(&model_identifier)
                .map_err(|error| FmuError::NoBinary {
                    path: path.to_path_buf(),
                    expected: error.to_string(),
                })?;
        let location = import.canonical_resource_path_string();
        (library, location, Unpacked::Fmi2(Box::new(import)))
    };
    let root = match &unpacked {
        Unpacked::Fmi2(import) => import.archive_path().to_path_buf(),
        Unpacked::Fmi3(folder) => folder.path().to_path_buf(),
    };
    let unpacked_library = root.join(&library);
    let is_regular_file = std::fs::symlink_metadata(&unpacked_library)
        .map(|metadata| metadata.file_type().is_file())
        .unwrap_or(false);
    if !is_regular_file {
        return Err(FmuError::NoBinary {
            path: path.to_path_buf(),
            expected: library.display().to_string(),
        });
    }
    let loaded = super::library::load(
        path,
        &unpacked_library,
        &library.display().to_string(),
        info.is_fmi3(),
    )?;
    Ok(Fmu {
        path: path.to_path_buf(),
        info,
        limits: *limits,
        unpacked_bytes,
        resource_location,
        library: loaded,
        _unpacked: unpacked,
    })
}

/// FMI 3.0's platform tuple of this machine: the folder of `binaries/` its library is in
/// (`x86_64-linux`, `x86_64-windows`, `aarch64-darwin`, ...).
pub fn fmi3_platform() -> String {
    let system = match std::env::consts::OS {
        "macos" => "darwin",
        other => other,
    };
    format!("{}-{system}", std::env::consts::ARCH)
}

/// The model description of `path` (a `.fmu` file or an unpacked folder), read within
/// `limits` without unpacking anything else.
pub fn describe(path: &Path, limits: &ArchiveLimits) -> Result<ModelInfo, FmuError> {
    read_description(path, limits).map(|(_, info)| info)
}

/// The platform folders of `binaries/` that hold the library `identifier` names
/// (`linux64`, `win64`, ...), in name order, read from the archive's directory (or the
/// folder) without unpacking anything.
pub fn binary_platforms(
    path: &Path,
    identifier: &str,
    limits: &ArchiveLimits,
) -> Result<Vec<String>, FmuError> {
    let names: Vec<String> = if path.is_dir() {
        let binaries = path.join("binaries");
        std::fs::read_dir(&binaries)
            .map(|entries| {
                entries
                    .flatten()
                    .flat_map(|platform| {
                        let folder = platform.file_name().to_string_lossy().to_string();
                        std::fs::read_dir(platform.path())
                            .into_iter()
                            .flatten()
                            .flatten()
                            .map(move |file| {
                                format!("binaries/{folder}/{}", file.file_name().to_string_lossy())
                            })
                    })
                    .collect()
            })
            .unwrap_or_default()
    } else {
        let archive = unpack::open_checked(path, limits)?;
        archive.file_names().map(str::to_string).collect()
    };
    let mut platforms: Vec<String> = names
        .iter()
        .filter_map(|name| {
            let rest = name.strip_prefix("binaries/")?;
            let (platform, file) = rest.split_once('/')?;
            let stem = file.rsplit_once('.').map_or(file, |(stem, _)| stem);
            (stem == identifier && !platform.is_empty()).then(|| platform.to_string())
        })
        .collect();
    platforms.sort();
    platforms.dedup();
    Ok(platforms)
}

/// Reads the model description of an archive or folder: its text and what it declares.
fn read_description(path: &Path, limits: &ArchiveLimits) -> Result<(String, ModelInfo), FmuError> {
    if !path.exists() {
        return Err(FmuError::NotFound {
            path: path.to_path_buf(),
        });
    }
    let is_system = || FmuError::IsSystem {
        path: path.to_path_buf(),
    };
    if path
        .extension()
        .is_some_and(|extension| extension.eq_ignore_ascii_case("ssd"))
    {
        return Err(is_system());
    }
    let xml = if path.is_dir() {
        if !path.join(unpack::MODEL_DESCRIPTION).is_file() {
            if path.join("SystemStructure.ssd").is_file() {
                return Err(is_system());
            }
            return Err(FmuError::NoModelDescription {
                path: path.to_path_buf(),
            });
        }
        unpack::read_description_file(path, limits)?
    } else {
        let mut archive = unpack::open_checked(path, limits)?;
        if archive.index_for_name(unpack::MODEL_DESCRIPTION).is_none()
            && archive.index_for_name("SystemStructure.ssd").is_some()
        {
            return Err(is_system());
        }
        unpack::read_description(path, &mut archive, limits)?
    };
    let info = parse(path, &xml)?;
    Ok((xml, info))
}

/// The Co-Simulation model identifier, which names the library: it must be a C identifier
/// (letters, digits and `_`, not starting with a digit; FMI 2.0 section 2.2.1), so it can
/// never be a path.
fn co_simulation_identifier(path: &Path, info: &ModelInfo) -> Result<String, FmuError> {
    let capabilities = info
        .co_simulation
        .as_ref()
        .ok_or_else(|| FmuError::NoCoSimulation {
            path: path.to_path_buf(),
        })?;
    let identifier = &capabilities.model_identifier;
    let mut characters = identifier.chars();
    let is_c_identifier = characters
        .next()
        .is_some_and(|first| first.is_ascii_alphabetic() || first == '_')
        && characters.all(|c| c.is_ascii_alphanumeric() || c == '_');
    if !is_c_identifier {
        return Err(FmuError::BadModelDescription {
            path: path.to_path_buf(),
            version: info.fmi_version.clone(),
            reason: format!(
                "modelIdentifier {identifier:?} is not a C identifier (letters, digits and _); \
                 it names the library and may not be a path"
            ),
        });
    }
    Ok(identifier.clone())
}

/// Reads the description as FMI 2.0 or FMI 3.0, by its `fmiVersion`, classifying what is
/// wrong.
fn parse(path: &Path, xml: &str) -> Result<ModelInfo, FmuError> {
    let bad = |version: &str, reason: String| FmuError::BadModelDescription {
        path: path.to_path_buf(),
        version: version.to_string(),
        reason,
    };
    let version = fmi_version(xml).map_err(|reason| bad("2.0 or 3.0", reason))?;
    if version.starts_with("3.") {
        return super::description_fmi3::model_info(xml).map_err(|reason| bad("3.0", reason));
    }
    if !version.starts_with("2.") {
        return Err(FmuError::UnsupportedVersion {
            path: path.to_path_buf(),
            version,
        });
    }
    let schema =
        Fmi2ModelDescription::from_str(xml).map_err(|error| bad("2.0", error.to_string()))?;
    ModelInfo::new(&schema, xml).map_err(|reason| bad("2.0", reason))
}

/// Copies an unpacked FMU into the temporary folder (symbolic links are not followed).
fn copy_folder(source: &Path, destination: &Path) -> std::io::Result<u64> {
    let mut copied = 0;
    for entry in std::fs::read_dir(source)? {
        let entry = entry?;
        let kind = entry.file_type()?;
        let target = destination.join(entry.file_name());
        if kind.is_dir() {
            std::fs::create_dir_all(&target)?;
            copied += copy_folder(&entry.path(), &target)?;
        } else if kind.is_file() {
            copied += std::fs::copy(entry.path(), &target)?;
        }
    }
    Ok(copied)
}
