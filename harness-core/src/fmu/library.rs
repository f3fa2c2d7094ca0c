//! Loading an FMU's shared library safely: its file format and CPU are checked before it is
//! loaded (a library for another machine can crash the loader), and every FMI 2.0 or FMI 3.0
//! Co-Simulation function the master calls must be present before any is called.

use std::path::Path;

use fmi::fmi2::binding::{self, Fmi2Binding};
use object::{Architecture, BinaryFormat, Object, ObjectSection, ObjectSegment};

use super::error::FmuError;

/// The functions of the library, by the FMI version its model description declares.
#[derive(Clone, Copy)]
pub(crate) enum Functions {
    Fmi2(Fmi2Functions),
    Fmi3(super::fmi3_functions::Fmi3Functions),
}

/// The FMI 2.0 functions the master calls, resolved once.
#[derive(Clone, Copy)]
pub(crate) struct Fmi2Functions {
    pub instantiate: unsafe extern "C" fn(
        binding::fmi2String,
        binding::fmi2Type,
        binding::fmi2String,
        binding::fmi2String,
        *const binding::fmi2CallbackFunctions,
        binding::fmi2Boolean,
        binding::fmi2Boolean,
    ) -> binding::fmi2Component,
    pub free_instance: unsafe extern "C" fn(binding::fmi2Component),
    pub setup_experiment: unsafe extern "C" fn(
        binding::fmi2Component,
        binding::fmi2Boolean,
        binding::fmi2Real,
        binding::fmi2Real,
        binding::fmi2Boolean,
        binding::fmi2Real,
    ) -> binding::fmi2Status,
    pub enter_initialization_mode:
        unsafe extern "C" fn(binding::fmi2Component) -> binding::fmi2Status,
    pub exit_initialization_mode:
        unsafe extern "C" fn(binding::fmi2Component) -> binding::fmi2Status,
    pub terminate: unsafe extern "C" fn(binding::fmi2Component) -> binding::fmi2Status,
    pub reset: unsafe extern "C" fn(binding::fmi2Component) -> binding::fmi2Status,
    pub get_real: unsafe extern "C" fn(
        binding::fmi2Component,
        *const binding::fmi2ValueReference,
        usize,
        *mut binding::fmi2Real,
    ) -> binding::fmi2Status,
    pub get_integer: unsafe extern "C" fn(
        binding::fmi2Component,
        *const binding::fmi2ValueReference,
        usize,
        *mut binding::fmi2Integer,
    ) -> binding::fmi2Status,
    pub get_boolean: unsafe extern "C" fn(
        binding::fmi2Component,
        *const binding::fmi2ValueReference,
        usize,
        *mut binding::fmi2Boolean,
    ) -> binding::fmi2Status,
    pub set_real: unsafe extern "C" fn(
        binding::fmi2Component,
        *const binding::fmi2ValueReference,
        usize,
        *const binding::fmi2Real,
    ) -> binding::fmi2Status,
    pub set_integer: unsafe extern "C" fn(
        binding::fmi2Component,
        *const binding::fmi2ValueReference,
        usize,
        *const binding::fmi2Integer,
    ) -> binding::fmi2Status,
    pub set_boolean: unsafe extern "C" fn(
        binding::fmi2Component,
        *const binding::fmi2ValueReference,
        usize,
        *const binding::fmi2Boolean,
    ) -> binding::fmi2Status,
    pub set_string: unsafe extern "C" fn(
        binding::fmi2Component,
        *const binding::fmi2ValueReference,
        usize,
        *const binding::fmi2String,
    ) -> binding::fmi2Status,
    pub do_step: unsafe extern "C" fn(
        binding::fmi2Component,
        binding::fmi2Real,
        binding::fmi2Real,
        binding::fmi2Boolean,
    ) -> binding::fmi2Status,
    /// Optional: asked after a Discard whether the FMU ended the simulation.
    pub get_boolean_status: Option<
        unsafe extern "C" fn(
            binding::fmi2Component,
            binding::fmi2StatusKind,
            *mut binding::fmi2Boolean,
        ) -> binding::fmi2Status,
    >,
    /// Optional: the last time the FMU reached before it ended the simulation.
    pub get_real_status: Option<
        unsafe extern "C" fn(
            binding::fmi2Component,
            binding::fmi2StatusKind,
            *mut binding::fmi2Real,
        ) -> binding::fmi2Status,
    >,
}

/// A loaded library and its functions; the library stays loaded while this lives.
pub(crate) struct Library {
    pub functions: Functions,
    _loaded: Loaded,
}

/// What keeps the library loaded.
enum Loaded {
    Fmi2(#[allow(dead_code)] Box<Fmi2Binding>),
    Fmi3(#[allow(dead_code)] libloading::Library),
}

impl std::fmt::Debug for Library {
    fn fmt(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        formatter.write_str("Library")
    }
}

/// Checks the file at `library` (inside the unpacked FMU `fmu`), loads it and resolves the
/// functions of FMI 3.0 (`fmi3`) or FMI 2.0.
pub(crate) fn load(
    fmu: &Path,
    library: &Path,
    shown_name: &str,
    fmi3: bool,
) -> Result<Library, FmuError> {
    check_machine(fmu, library, shown_name)?;
    if fmi3 {
        return super::fmi3_functions::load(fmu, library, shown_name).map(|(functions, loaded)| {
            Library {
                functions: Functions::Fmi3(functions),
                _loaded: Loaded::Fmi3(loaded),
            }
        });
    }
    // SAFETY: loading runs the library's initialisers; the file is the FMU's binary for this
    // platform and machine, which is what importing an FMU means.
    let binding = unsafe { Fmi2Binding::new(library) }.map_err(|error| FmuError::BadBinary {
        path: fmu.to_path_buf(),
        binary: shown_name.to_string(),
        reason: format!("it cannot be loaded: {error}"),
    })?;
    let mut missing = Vec::new();
    // Each required function, or its name noted as missing (all are looked at, so the error
    // names every missing one).
    macro_rules! required {
        ($field:ident) => {
            match binding.$field.as_ref() {
                Ok(function) => Some(*function),
                Err(_) => {
                    missing.push(stringify!($field));
                    None
                }
            }
        };
    }
    let instantiate = required!(fmi2Instantiate);
    let free_instance = required!(fmi2FreeInstance);
    let setup_experiment = required!(fmi2SetupExperiment);
    let enter_initialization_mode = required!(fmi2EnterInitializationMode);
    let exit_initialization_mode = required!(fmi2ExitInitializationMode);
    let terminate = required!(fmi2Terminate);
    let reset = required!(fmi2Reset);
    let get_real = required!(fmi2GetReal);
    let get_integer = required!(fmi2GetInteger);
    let get_boolean = required!(fmi2GetBoolean);
    let set_real = required!(fmi2SetReal);
    let set_integer = required!(fmi2SetInteger);
    let set_boolean = required!(fmi2SetBoolean);
    let set_string = required!(fmi2SetString);
    let do_step = required!(fmi2DoStep);
    let functions = (|| {
        Some(Fmi2Functions {
            instantiate: instantiate?,
            free_instance: free_instance?,
            setup_experiment: setup_experiment?,
            enter_initialization_mode: enter_initialization_mode?,
            exit_initialization_mode: exit_initialization_mode?,
            terminate: terminate?,
            reset: reset?,
            get_real: get_real?,
            get_integer: get_integer?,
            get_boolean: get_boolean?,
            set_real: set_real?,
            set_integer: set_integer?,
            set_boolean: set_boolean?,
            set_string: set_string?,
            do_step: do_step?,
            get_boolean_status: binding.fmi2GetBooleanStatus.as_ref().ok().copied(),
            get_real_status: binding.fmi2GetRealStatus.as_ref().ok().copied(),
        })
    })();
    match functions {
        Some(functions) => Ok(Library {
            functions: Functions::Fmi2(functions),
            _loaded: Loaded::Fmi2(Box::new(binding)),
        }),
        None => Err(FmuError::BadBinary {
            path: fmu.to_path_buf(),
            binary: shown_name.to_string(),
            reason: format!(
                "it does not export the FMI 2.0 Co-Simulation functions {}",
                missing.join(", ")
            ),
        }),
    }
}

/// Refuses a file that is not a whole shared library of this platform's format for this CPU:
/// it is parsed as ELF (Linux) or PE (Windows) by the `object` crate, and every segment and
/// section must lie within the file, since the loader maps them and a library cut short
/// would kill the process (SIGBUS) when a page beyond its end is touched.
fn check_machine(fmu: &Path, library: &Path, shown_name: &str) -> Result<(), FmuError> {
    let bad = |reason: String| FmuError::BadBinary {
        path: fmu.to_path_buf(),
        binary: shown_name.to_string(),
        reason,
    };
    let data =
        std::fs::read(library).map_err(|error| bad(format!("it cannot be read: {error}")))?;
    check_library(&data).map_err(bad)
}

/// What [`check_machine`] checks, on the file's bytes.
fn check_library(data: &[u8]) -> Result<(), String> {
    let (expected, kind) = if cfg!(target_os = "windows") {
        (BinaryFormat::Pe, "a Windows DLL")
    } else if cfg!(target_os = "linux") {
        (BinaryFormat::Elf, "a Linux shared library")
    } else {
        return Ok(());
    };
    let file = object::File::parse(data)
        .map_err(|error| format!("it is not {kind} (it cannot be read as one: {error})"))?;
    if file.format() != expected {
        return Err(format!(
            "it is not {kind}: it is a {:?} file",
            file.format()
        ));
    }
    let length = data.len() as u64;
    let beyond = |offset: u64, size: u64| offset.checked_add(size).is_none_or(|end| end > length);
    for segment in file.segments() {
        let (offset, size) = segment.file_range();
        if beyond(offset, size) {
            return Err(format!(
                "it is cut short: a segment lies at bytes {offset} to {} of a file of {length}                  bytes",
                offset.saturating_add(size)
            ));
        }
    }
    for section in file.sections() {
        if let Some((offset, size)) = section.file_range() {
            if beyond(offset, size) {
                return Err(format!(
                    "it is cut short: section {} lies at bytes {offset} to {} of a file of \
                     {length} bytes",
                    section.name().unwrap_or("?"),
                    offset.saturating_add(size)
                ));
            }
        }
    }
    let found = file.architecture();
    match host_architecture() {
        Some(host) if host != found => Err(format!(
            "it is built for {}, this machine is {}",
            describe(found),
            describe(host)
        )),
        _ => Ok(()),
    }
}

/// This build's CPU, as the `object` crate names it.
fn host_architecture() -> Option<Architecture> {
    match std::env::consts::ARCH {
        "x86_64" => Some(Architecture::X86_64),
        "x86" => Some(Architecture::I386),
        "aarch64" => Some(Architecture::Aarch64),
        _ => None,
    }
}

fn describe(architecture: Architecture) -> String {
    match architecture {
        Architecture::X86_64 => "x86-64".into(),
        Architecture::I386 => "32-bit x86".into(),
        Architecture::Aarch64 => "64-bit ARM".into(),
        other => format!("{other:?}"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// This test program is a whole ELF file of this machine (on Linux).
    fn own_executable() -> Vec<u8> {
        std::fs::read(std::env::current_exe().unwrap()).unwrap()
    }

    #[test]
    #[cfg(target_os = "linux")]
    fn a_whole_library_of_this_machine_passes() {
        assert_eq!(check_library(&own_executable()), Ok(()));
    }

    #[test]
    #[cfg(target_os = "linux")]
    fn a_library_cut_short_is_refused_before_it_is_mapped() {
        let whole = own_executable();
        for length in [4096, whole.len() / 2, whole.len() - 1] {
            let reason = check_library(&whole[..length]).unwrap_err();
            assert!(
                reason.contains("cut short") || reason.contains("cannot be read as one"),
                "{length}: {reason}"
            );
        }
    }

    #[test]
    #[cfg(all(target_os = "linux", target_arch = "x86_64"))]
    fn another_format_or_cpu_is_refused() {
        let mut other = own_executable();
        // e_machine 183: 64-bit ARM.
        other[18..20].copy_from_slice(&183u16.to_le_bytes());
        assert_eq!(
            check_library(&other),
            Err("it is built for 64-bit ARM, this machine is x86-64".to_string())
        );
        let reason = check_library(b"MZ this is not a library at all").unwrap_err();
        assert!(
            reason.starts_with("it is not a Linux shared library"),
            "{reason}"
        );
    }
}
