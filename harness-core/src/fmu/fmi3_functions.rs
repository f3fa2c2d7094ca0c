//! The FMI 3.0 Co-Simulation functions the master calls, resolved by name from the FMU's
//! library.
//!
//! The signatures are the standard's (`fmi3Functions.h`) with one deliberate difference:
//! every `fmi3Boolean` the FMU writes (`fmi3GetBoolean`'s values, `fmi3DoStep`'s flags) is
//! read as a byte, since a C `bool` holding anything but 0 or 1 would be undefined behaviour
//! as a Rust `bool`; a byte is what the C type is on every platform FMI 3.0 names.

use std::ffi::{c_char, c_uint, c_void};
use std::path::Path;

use super::error::FmuError;

pub(crate) type Instance = *mut c_void;
pub(crate) type Status = c_uint;
pub(crate) type Reference = u32;

/// `fmi3LogMessageCallback`.
pub(crate) type LogMessage =
    unsafe extern "C" fn(*mut c_void, Status, *const c_char, *const c_char);

/// `fmi3DoStep`: the instance, the communication point and step,
/// noSetFMUStatePriorToCurrentPoint, and eventHandlingNeeded, terminateSimulation, earlyReturn
/// and lastSuccessfulTime, which the FMU writes.
pub(crate) type DoStep =
    unsafe extern "C" fn(Instance, f64, f64, u8, *mut u8, *mut u8, *mut u8, *mut f64) -> Status;

type Get<T> = unsafe extern "C" fn(Instance, *const Reference, usize, *mut T, usize) -> Status;
type Set<T> = unsafe extern "C" fn(Instance, *const Reference, usize, *const T, usize) -> Status;

/// The functions, resolved once.
#[derive(Clone, Copy)]
pub(crate) struct Fmi3Functions {
    #[allow(clippy::type_complexity)]
    pub instantiate_co_simulation: unsafe extern "C" fn(
        *const c_char,
        *const c_char,
        *const c_char,
        u8,
        u8,
        u8,
        u8,
        *const Reference,
        usize,
        *mut c_void,
        Option<LogMessage>,
        *const c_void,
    ) -> Instance,
    pub free_instance: unsafe extern "C" fn(Instance),
    pub enter_initialization_mode: unsafe extern "C" fn(Instance, u8, f64, f64, u8, f64) -> Status,
    pub exit_initialization_mode: unsafe extern "C" fn(Instance) -> Status,
    pub terminate: unsafe extern "C" fn(Instance) -> Status,
    pub reset: unsafe extern "C" fn(Instance) -> Status,
    #[allow(clippy::type_complexity)]
    pub do_step: DoStep,
    pub get_float64: Get<f64>,
    pub get_float32: Get<f32>,
    pub get_int8: Get<i8>,
    pub get_uint8: Get<u8>,
    pub get_int16: Get<i16>,
    pub get_uint16: Get<u16>,
    pub get_int32: Get<i32>,
    pub get_uint32: Get<u32>,
    pub get_int64: Get<i64>,
    pub get_uint64: Get<u64>,
    pub get_boolean: Get<u8>,
    pub set_float64: Set<f64>,
    pub set_float32: Set<f32>,
    pub set_int8: Set<i8>,
    pub set_uint8: Set<u8>,
    pub set_int16: Set<i16>,
    pub set_uint16: Set<u16>,
    pub set_int32: Set<i32>,
    pub set_uint32: Set<u32>,
    pub set_int64: Set<i64>,
    pub set_uint64: Set<u64>,
    pub set_boolean: Set<u8>,
    pub set_string: Set<*const c_char>,
}

/// Loads `library` (already checked to be a whole library of this machine) and resolves
/// every function; the error names every one that is missing.
pub(crate) fn load(
    fmu: &Path,
    library: &Path,
    shown_name: &str,
) -> Result<(Fmi3Functions, libloading::Library), FmuError> {
    let bad = |reason: String| FmuError::BadBinary {
        path: fmu.to_path_buf(),
        binary: shown_name.to_string(),
        reason,
    };
    // SAFETY: loading runs the library's initialisers; the file is the FMU's binary for this
    // platform and machine, which is what importing an FMU means.
    let loaded = unsafe { libloading::Library::new(library) }
        .map_err(|error| bad(format!("it cannot be loaded: {error}")))?;
    let mut missing: Vec<&str> = Vec::new();
    // Each function, or its name noted as missing (all are looked at, so the error names
    // every missing one). The pointer is given the type of the field it goes to by `typed`.
    macro_rules! resolve {
        ($name:literal) => {
            // SAFETY: the symbol is the standard's function of this name, and the field it
            // goes to has its signature (booleans read as bytes, see the module's note).
            match unsafe { loaded.get::<unsafe extern "C" fn()>(concat!($name, "\0").as_bytes()) } {
                Ok(symbol) => Some(*symbol),
                Err(_) => {
                    missing.push($name);
                    None
                }
            }
        };
    }
    let instantiate_co_simulation = resolve!("fmi3InstantiateCoSimulation");
    let free_instance = resolve!("fmi3FreeInstance");
    let enter_initialization_mode = resolve!("fmi3EnterInitializationMode");
    let exit_initialization_mode = resolve!("fmi3ExitInitializationMode");
    let terminate = resolve!("fmi3Terminate");
    let reset = resolve!("fmi3Reset");
    let do_step = resolve!("fmi3DoStep");
    let get_float64 = resolve!("fmi3GetFloat64");
    let get_float32 = resolve!("fmi3GetFloat32");
    let get_int8 = resolve!("fmi3GetInt8");
    let get_uint8 = resolve!("fmi3GetUInt8");
    let get_int16 = resolve!("fmi3GetInt16");
    let get_uint16 = resolve!("fmi3GetUInt16");
    let get_int32 = resolve!("fmi3GetInt32");
    let get_uint32 = resolve!("fmi3GetUInt32");
    let get_int64 = resolve!("fmi3GetInt64");
    let get_uint64 = resolve!("fmi3GetUInt64");
    let get_boolean = resolve!("fmi3GetBoolean");
    let set_float64 = resolve!("fmi3SetFloat64");
    let set_float32 = resolve!("fmi3SetFloat32");
    let set_int8 = resolve!("fmi3SetInt8");
    let set_uint8 = resolve!("fmi3SetUInt8");
    let set_int16 = resolve!("fmi3SetInt16");
    let set_uint16 = resolve!("fmi3SetUInt16");
    let set_int32 = resolve!("fmi3SetInt32");
    let set_uint32 = resolve!("fmi3SetUInt32");
    let set_int64 = resolve!("fmi3SetInt64");
    let set_uint64 = resolve!("fmi3SetUInt64");
    let set_boolean = resolve!("fmi3SetBoolean");
    let set_string = resolve!("fmi3SetString");
    let functions = (|| {
        Some(Fmi3Functions {
            // SAFETY: see `resolve!`.
            instantiate_co_simulation: unsafe { typed(instantiate_co_simulation?) },
            // SAFETY: see `resolve!`.
            free_instance: unsafe { typed(free_instance?) },
            // SAFETY: see `resolve!`.
            enter_initialization_mode: unsafe { typed(enter_initialization_mode?) },
            // SAFETY: see `resolve!`.
            exit_initialization_mode: unsafe { typed(exit_initialization_mode?) },
            // SAFETY: see `resolve!`.
            terminate: unsafe { typed(terminate?) },
            // SAFETY: see `resolve!`.
            reset: unsafe { typed(reset?) },
            // SAFETY: see `resolve!`.
            do_step: unsafe { typed(do_step?) },
            // SAFETY: see `resolve!`.
            get_float64: unsafe { typed(get_float64?) },
            // SAFETY: see `resolve!`.
            get_float32: unsafe { typed(get_float32?) },
            // SAFETY: see `resolve!`.
            get_int8: unsafe { typed(get_int8?) },
            // SAFETY: see `resolve!`.
            get_uint8: unsafe { typed(get_uint8?) },
            // SAFETY: see `resolve!`.
            get_int16: unsafe { typed(get_int16?) },
            // SAFETY: see `resolve!`.
            get_uint16: unsafe { typed(get_uint16?) },
            // SAFETY: see `resolve!`.
            get_int32: unsafe { typed(get_int32?) },
            // SAFETY: see `resolve!`.
            get_uint32: unsafe { typed(get_uint32?) },
            // SAFETY: see `resolve!`.
            get_int64: unsafe { typed(get_int64?) },
            // SAFETY: see `resolve!`.
            get_uint64: unsafe { typed(get_uint64?) },
            // SAFETY: see `resolve!`.
            get_boolean: unsafe { typed(get_boolean?) },
            // SAFETY: see `resolve!`.
            set_float64: unsafe { typed(set_float64?) },
            // SAFETY: see `resolve!`.
            set_float32: unsafe { typed(set_float32?) },
            // SAFETY: see `resolve!`.
            set_int8: unsafe { typed(set_int8?) },
            // SAFETY: see `resolve!`.
            set_uint8: unsafe { typed(set_uint8?) },
            // SAFETY: see `resolve!`.
            set_int16: unsafe { typed(set_int16?) },
            // SAFETY: see `resolve!`.
            set_uint16: unsafe { typed(set_uint16?) },
            // SAFETY: see `resolve!`.
            set_int32: unsafe { typed(set_int32?) },
            // SAFETY: see `resolve!`.
            set_uint32: unsafe { typed(set_uint32?) },
            // SAFETY: see `resolve!`.
            set_int64: unsafe { typed(set_int64?) },
            // SAFETY: see `resolve!`.
            set_uint64: unsafe { typed(set_uint64?) },
            // SAFETY: see `resolve!`.
            set_boolean: unsafe { typed(set_boolean?) },
            // SAFETY: see `resolve!`.
            set_string: unsafe { typed(set_string?) },
        })
    })();
    match functions {
        Some(functions) => Ok((functions, loaded)),
        None => Err(bad(format!(
            "it does not export the FMI 3.0 Co-Simulation functions {}",
            missing.join(", ")
        ))),
    }
}

/// A resolved function's pointer as the function-pointer type `T` of the field it goes to.
///
/// # Safety
/// `T` is the signature of the function `symbol` points to.
unsafe fn typed<T: Copy>(symbol: unsafe extern "C" fn()) -> T {
    assert_eq!(
        std::mem::size_of::<T>(),
        std::mem::size_of::<unsafe extern "C" fn()>()
    );
    // SAFETY: both are function pointers of the same size; the caller vouches for T.
    unsafe { std::mem::transmute_copy(&symbol) }
}
