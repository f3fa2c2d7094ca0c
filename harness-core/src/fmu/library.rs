//! Loading an FMU's shared library safely: its file format and CPU are checked before it is
//! loaded (a library for another machine can crash the loader), and every FMI 2.0
//! Co-Simulation function the master calls must be present before any is called.

use std::path::Path;

use fmi::fmi2::binding::{self, Fmi2Binding};

use super::error::FmuError;

/// The FMI 2.0 functions the master calls, resolved once.
#[derive(Clone, Copy)]
pub(crate) struct Functions {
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
    _binding: Fmi2Binding,
}

impl std::fmt::Debug for Library {
    fn fmt(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        formatter.write_str("Library")
    }
}

/// Checks the file at `library` (inside the unpacked FMU `fmu`), loads it and resolves the
/// functions.
pub(crate) fn load(fmu: &Path, library: &Path, shown_name: &str) -> Result<Library, FmuError> {
    check_machine(fmu, library, shown_name)?;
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
        Some(Functions {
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
            functions,
            _binding: binding,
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

/// The executable formats and CPUs this build can load.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Machine {
    X86_64,
    X86,
    Aarch64,
    Other(u16),
}

impl Machine {
    fn host() -> Option<Machine> {
        match std::env::consts::ARCH {
            "x86_64" => Some(Machine::X86_64),
            "x86" => Some(Machine::X86),
            "aarch64" => Some(Machine::Aarch64),
            _ => None,
        }
    }

    fn describe(self) -> String {
        match self {
            Machine::X86_64 => "x86-64".into(),
            Machine::X86 => "32-bit x86".into(),
            Machine::Aarch64 => "64-bit ARM".into(),
            Machine::Other(code) => format!("machine code {code:#x}"),
        }
    }
}

/// Refuses a file that is not a shared library of this platform's format for this CPU.
fn check_machine(fmu: &Path, library: &Path, shown_name: &str) -> Result<(), FmuError> {
    let bad = |reason: String| FmuError::BadBinary {
        path: fmu.to_path_buf(),
        binary: shown_name.to_string(),
        reason,
    };
    let mut header = [0u8; 512];
    let length = {
        use std::io::Read;
        let mut file = std::fs::File::open(library)
            .map_err(|error| bad(format!("it cannot be read: {error}")))?;
        let mut filled = 0;
        while filled < header.len() {
            match file.read(&mut header[filled..]) {
                Ok(0) => break,
                Ok(count) => filled += count,
                Err(error) => return Err(bad(format!("it cannot be read: {error}"))),
            }
        }
        filled
    };
    let header = &header[..length];
    let found = if cfg!(target_os = "windows") {
        pe_machine(header).ok_or_else(|| bad("it is not a Windows DLL (no PE header)".into()))?
    } else if cfg!(target_os = "linux") {
        elf_machine(header).ok_or_else(|| {
            bad("it is not a Linux shared library (no 64- or 32-bit ELF header)".into())
        })?
    } else {
        return Ok(());
    };
    match Machine::host() {
        Some(host) if host != found => Err(bad(format!(
            "it is built for {}, this machine is {}",
            found.describe(),
            host.describe()
        ))),
        _ => Ok(()),
    }
}

/// The CPU of an ELF file, from `e_machine` (with the class checked against it).
fn elf_machine(header: &[u8]) -> Option<Machine> {
    if header.len() < 20 || &header[..4] != b"\x7fELF" {
        return None;
    }
    let little_endian = header[5] == 1;
    let code = if little_endian {
        u16::from_le_bytes([header[18], header[19]])
    } else {
        u16::from_be_bytes([header[18], header[19]])
    };
    let class_64 = header[4] == 2;
    Some(match (code, class_64) {
        (62, true) => Machine::X86_64,
        (3, false) => Machine::X86,
        (183, true) => Machine::Aarch64,
        (code, _) => Machine::Other(code),
    })
}

/// The CPU of a PE file (a Windows DLL), from its COFF header.
fn pe_machine(header: &[u8]) -> Option<Machine> {
    if header.len() < 64 || &header[..2] != b"MZ" {
        return None;
    }
    let offset = u32::from_le_bytes([header[60], header[61], header[62], header[63]]) as usize;
    let signature = header.get(offset..offset + 6)?;
    if &signature[..4] != b"PE\0\0" {
        return None;
    }
    Some(match u16::from_le_bytes([signature[4], signature[5]]) {
        0x8664 => Machine::X86_64,
        0x014c => Machine::X86,
        0xaa64 => Machine::Aarch64,
        code => Machine::Other(code),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn elf_and_pe_machines_are_read() {
        let mut elf = vec![0u8; 64];
        elf[..4].copy_from_slice(b"\x7fELF");
        elf[4] = 2;
        elf[5] = 1;
        elf[18] = 62;
        assert_eq!(elf_machine(&elf), Some(Machine::X86_64));
        elf[18] = 183;
        assert_eq!(elf_machine(&elf), Some(Machine::Aarch64));
        assert_eq!(elf_machine(b"MZ not an elf file at all........"), None);

        let mut pe = vec![0u8; 128];
        pe[..2].copy_from_slice(b"MZ");
        pe[60] = 64;
        pe[64..68].copy_from_slice(b"PE\0\0");
        pe[68..70].copy_from_slice(&0x8664u16.to_le_bytes());
        assert_eq!(pe_machine(&pe), Some(Machine::X86_64));
        pe[68..70].copy_from_slice(&0xaa64u16.to_le_bytes());
        assert_eq!(pe_machine(&pe), Some(Machine::Aarch64));
    }
}
