//! The 34 functions of FMI 2.0's `fmi2Functions.h` for Co-Simulation, exported under their
//! plain names. Each converts its C arguments and runs its body through [`guarded`], which
//! checks the instance pointer and the state, catches panics and logs errors.

#![allow(non_snake_case)]
#![allow(non_upper_case_globals)]
#![allow(clippy::missing_safety_doc)]

use std::ffi::{c_char, CStr, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};

use super::types::*;

use super::instance::{allowed, CallError, Instance, MachineState, SavedState};
use super::logger::Logger;
use crate::guid;
use crate::variables::VariableType;

const OK: fmi2Status = fmi2Status_fmi2OK;
const ERROR: fmi2Status = fmi2Status_fmi2Error;

/// Runs `body` on the instance behind `component` if `function` may be called in its
/// current state. A refused call changes nothing; an error from `body` (or a panic) is
/// logged and puts the instance in the Error state, as FMI 2.0 prescribes.
#[inline(always)]
unsafe fn guarded(
    component: fmi2Component,
    function: &str,
    allowed_states: u8,
    body: impl FnOnce(&mut Instance) -> Result<(), CallError>,
) -> fmi2Status {
    if component.is_null() {
        return ERROR;
    }
    let instance_pointer = component as *mut Instance;
    let outcome = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: a non-null component is a pointer returned by fmi2Instantiate and not
        // yet freed; FMI forbids concurrent calls on one instance.
        let instance = unsafe { &mut *instance_pointer };
        instance.log_call(function);
        if instance.state.bit() & allowed_states == 0 {
            refuse_in_state(instance, function);
            return ERROR;
        }
        match body(instance) {
            Ok(()) => OK,
            Err(error) => {
                fail(instance, function, error);
                ERROR
            }
        }
    }));
    match outcome {
        Ok(status) => status,
        Err(_) => {
            // SAFETY: as above.
            unsafe { recover_from_panic(instance_pointer, function) };
            ERROR
        }
    }
}

/// A call the current state does not allow: logged, nothing changes. Out of line, as are
/// the two below, so that the calls that succeed carry none of their code.
#[cold]
#[inline(never)]
fn refuse_in_state(instance: &Instance, function: &str) {
    let message = format!(
        "{function} must not be called in state {}",
        instance.state.name()
    );
    instance.log_error(&message);
}

/// A call that failed: logged, and the instance is in the Error state.
#[cold]
#[inline(never)]
fn fail(instance: &mut Instance, function: &str, error: CallError) {
    instance.log_error(&format!("{function}: {}", error.0));
    instance.state = MachineState::Error;
}

/// A call that panicked: the instance is in the Error state, and says so.
#[cold]
#[inline(never)]
unsafe fn recover_from_panic(instance_pointer: *mut Instance, function: &str) {
    let _ = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: the pointer of the call that panicked (see `guarded`).
        let instance = unsafe { &mut *instance_pointer };
        instance.state = MachineState::Error;
        instance.log_error(&format!(
            "{function}: internal error (panic); the instance is in the Error state"
        ));
    }));
}

/// A C array as a slice; `count == 0` allows a null pointer.
unsafe fn slice<'a, T>(pointer: *const T, count: usize, what: &str) -> Result<&'a [T], CallError> {
    if count == 0 {
        return Ok(&[]);
    }
    if pointer.is_null() {
        return Err(null_array(what, count));
    }
    // SAFETY: the importer promises `count` readable values at `pointer`.
    Ok(unsafe { std::slice::from_raw_parts(pointer, count) })
}

#[cold]
#[inline(never)]
fn null_array(what: &str, count: usize) -> CallError {
    CallError(format!("{what} is NULL but {count} values were announced"))
}

/// A writable C array as a slice; `count == 0` allows a null pointer.
unsafe fn slice_mut<'a, T>(
    pointer: *mut T,
    count: usize,
    what: &str,
) -> Result<&'a mut [T], CallError> {
    if count == 0 {
        return Ok(&mut []);
    }
    if pointer.is_null() {
        return Err(null_array(what, count));
    }
    // SAFETY: the importer promises `count` writable values at `pointer`.
    Ok(unsafe { std::slice::from_raw_parts_mut(pointer, count) })
}

fn unsupported(what: &str) -> Result<(), CallError> {
    Err(CallError(format!("{what} is not supported by this FMU")))
}

// ---------------------------------------------------------------------------------------
// Inquire version numbers and platform

#[no_mangle]
pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    c"default".as_ptr()
}

#[no_mangle]
pub extern "C" fn fmi2GetVersion() -> *const c_char {
    c"2.0".as_ptr()
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetDebugLogging(
    c: fmi2Component,
    loggingOn: fmi2Boolean,
    nCategories: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    guarded(c, "fmi2SetDebugLogging", allowed::ANY, |instance| {
        let pointers = slice(categories, nCategories, "categories")?;
        let mut names = Vec::with_capacity(pointers.len());
        for &pointer in pointers {
            if pointer.is_null() {
                return Err(CallError("a category name is NULL".into()));
            }
            // SAFETY: the importer passes NUL-terminated strings.
            names.push(
                unsafe { CStr::from_ptr(pointer) }
                    .to_string_lossy()
                    .into_owned(),
            );
        }
        // Only in a build for the tests (feature `panic-probe`, never packed): a panic here
        // shows that the unwinding of the toolchain is caught at the C boundary.
        #[cfg(feature = "panic-probe")]
        if names.iter().any(|name| name == "panic-probe") {
            panic!("panic probe");
        }
        instance
            .logger
            .set_debug_logging(loggingOn != 0, &names)
            .map_err(CallError)
    })
}

// ---------------------------------------------------------------------------------------
// Creation and destruction of instances

#[no_mangle]
pub unsafe extern "C" fn fmi2Instantiate(
    instanceName: fmi2String,
    fmuType: fmi2Type,
    fmuGUID: fmi2String,
    _fmuResourceLocation: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    loggingOn: fmi2Boolean,
) -> fmi2Component {
    catch_unwind(|| {
        if functions.is_null() {
            return std::ptr::null_mut();
        }
        // SAFETY: the importer passes a valid callback structure.
        let callbacks = unsafe { &*functions };
        let name = if instanceName.is_null() {
            None
        } else {
            // SAFETY: a NUL-terminated string from the importer.
            Some(unsafe { CStr::from_ptr(instanceName) }.to_owned())
        };
        let logger = Logger::new(
            callbacks.logger,
            callbacks.componentEnvironment,
            name.clone().unwrap_or_else(|| CString::from(c"(unnamed)")),
            loggingOn != 0,
        );
        let refuse = |message: &str| {
            logger.log(
                super::logger::Category::Error,
                &format!("fmi2Instantiate: {message}"),
            );
            std::ptr::null_mut()
        };
        if name.is_none() {
            return refuse("instanceName is NULL");
        }
        if fmuType != fmi2Type_fmi2CoSimulation {
            return refuse("this FMU supports only Co-Simulation (fmuType fmi2CoSimulation)");
        }
        if fmuGUID.is_null() {
            return refuse("fmuGUID is NULL");
        }
        // SAFETY: a NUL-terminated string from the importer.
        let given = unsafe { CStr::from_ptr(fmuGUID) }.to_string_lossy();
        let expected = guid();
        if given != expected {
            return refuse(&format!(
                "GUID {given} does not match this FMU's {expected}: the model description and \
                 the binary differ"
            ));
        }
        Box::into_raw(Box::new(Instance::new(logger))) as fmi2Component
    })
    .unwrap_or(std::ptr::null_mut())
}

#[no_mangle]
pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
    if c.is_null() {
        return;
    }
    let _ = catch_unwind(|| {
        // SAFETY: a pointer from fmi2Instantiate, freed once, as FMI requires.
        drop(unsafe { Box::from_raw(c as *mut Instance) });
    });
}

// ---------------------------------------------------------------------------------------
// Enter and exit initialisation mode, terminate and reset

#[no_mangle]
pub unsafe extern "C" fn fmi2SetupExperiment(
    c: fmi2Component,
    _toleranceDefined: fmi2Boolean,
    _tolerance: fmi2Real,
    startTime: fmi2Real,
    stopTimeDefined: fmi2Boolean,
    stopTime: fmi2Real,
) -> fmi2Status {
    guarded(
        c,
        "fmi2SetupExperiment",
        allowed::INSTANTIATED,
        |instance| instance.setup_experiment(startTime, (stopTimeDefined != 0).then_some(stopTime)),
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
    guarded(
        c,
        "fmi2EnterInitializationMode",
        allowed::INSTANTIATED,
        |instance| {
            instance.enter_initialization_mode();
            Ok(())
        },
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
    guarded(
        c,
        "fmi2ExitInitializationMode",
        allowed::INITIALIZATION,
        Instance::exit_initialization_mode,
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
    guarded(c, "fmi2Terminate", allowed::STEPPING, |instance| {
        instance.terminate();
        Ok(())
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
    guarded(c, "fmi2Reset", allowed::ANY, |instance| {
        instance.reset();
        Ok(())
    })
}

// ---------------------------------------------------------------------------------------
// Getting and setting variable values

#[no_mangle]
pub unsafe extern "C" fn fmi2GetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Real,
) -> fmi2Status {
    guarded(c, "fmi2GetReal", allowed::GET, |instance| {
        let references = slice(vr, nvr, "vr")?;
        let values = slice_mut(value, nvr, "value")?;
        instance.get(references, VariableType::Real, values)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Integer,
) -> fmi2Status {
    guarded(c, "fmi2GetInteger", allowed::GET, |instance| {
        let references = slice(vr, nvr, "vr")?;
        let values = slice_mut(value, nvr, "value")?;
        let mut reals = vec![0.0; nvr];
        instance.get(references, VariableType::Integer, &mut reals)?;
        for (slot, real) in values.iter_mut().zip(reals) {
            *slot = real as fmi2Integer;
        }
        Ok(())
    })
}

/// This FMU has no Boolean or String variables: any reference is unknown.
fn no_variables_of_type(
    references: &[fmi2ValueReference],
    type_name: &str,
) -> Result<(), CallError> {
    match references.first() {
        None => Ok(()),
        Some(reference) => Err(CallError(format!(
            "unknown value reference {reference}: this FMU has no {type_name} variables"
        ))),
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    _value: *mut fmi2Boolean,
) -> fmi2Status {
    guarded(c, "fmi2GetBoolean", allowed::GET, |_| {
        no_variables_of_type(slice(vr, nvr, "vr")?, "Boolean")
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    _value: *mut fmi2String,
) -> fmi2Status {
    guarded(c, "fmi2GetString", allowed::GET, |_| {
        no_variables_of_type(slice(vr, nvr, "vr")?, "String")
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Real,
) -> fmi2Status {
    guarded(c, "fmi2SetReal", allowed::SET, |instance| {
        let references = slice(vr, nvr, "vr")?;
        let values = slice(value, nvr, "value")?;
        instance.set(references, VariableType::Real, values)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Integer,
) -> fmi2Status {
    guarded(c, "fmi2SetInteger", allowed::SET, |instance| {
        let references = slice(vr, nvr, "vr")?;
        let values: Vec<f64> = slice(value, nvr, "value")?
            .iter()
            .map(|&value| f64::from(value))
            .collect();
        instance.set(references, VariableType::Integer, &values)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    _value: *const fmi2Boolean,
) -> fmi2Status {
    guarded(c, "fmi2SetBoolean", allowed::SET, |_| {
        no_variables_of_type(slice(vr, nvr, "vr")?, "Boolean")
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    _value: *const fmi2String,
) -> fmi2Status {
    guarded(c, "fmi2SetString", allowed::SET, |_| {
        no_variables_of_type(slice(vr, nvr, "vr")?, "String")
    })
}

// ---------------------------------------------------------------------------------------
// Getting and setting the FMU state

#[no_mangle]
pub unsafe extern "C" fn fmi2GetFMUstate(
    c: fmi2Component,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    guarded(c, "fmi2GetFMUstate", allowed::ANY, |instance| {
        if FMUstate.is_null() {
            return Err(CallError("FMUstate is NULL".into()));
        }
        let saved = instance.save();
        // SAFETY: FMUstate points to the importer's slot; a non-null slot holds a state this
        // FMU allocated, which is updated in place.
        unsafe {
            if (*FMUstate).is_null() {
                *FMUstate = Box::into_raw(Box::new(saved)) as fmi2FMUstate;
            } else {
                *(*FMUstate as *mut SavedState) = saved;
            }
        }
        Ok(())
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetFMUstate(c: fmi2Component, FMUstate: fmi2FMUstate) -> fmi2Status {
    guarded(c, "fmi2SetFMUstate", allowed::ANY, |instance| {
        if FMUstate.is_null() {
            return Err(CallError("FMUstate is NULL".into()));
        }
        // SAFETY: a state allocated by fmi2GetFMUstate or fmi2DeSerializeFMUstate.
        let saved = unsafe { &*(FMUstate as *const SavedState) };
        instance.restore(saved);
        Ok(())
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2FreeFMUstate(
    c: fmi2Component,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    guarded(c, "fmi2FreeFMUstate", allowed::ANY, |_| {
        if FMUstate.is_null() {
            return Err(CallError("FMUstate is NULL".into()));
        }
        // SAFETY: the slot holds NULL or a state this FMU allocated; it is freed once.
        unsafe {
            if !(*FMUstate).is_null() {
                drop(Box::from_raw(*FMUstate as *mut SavedState));
                *FMUstate = std::ptr::null_mut();
            }
        }
        Ok(())
    })
}

unsafe fn saved_state<'a>(FMUstate: fmi2FMUstate) -> Result<&'a SavedState, CallError> {
    if FMUstate.is_null() {
        return Err(CallError("FMUstate is NULL".into()));
    }
    // SAFETY: a state allocated by this FMU.
    Ok(unsafe { &*(FMUstate as *const SavedState) })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    guarded(c, "fmi2SerializedFMUstateSize", allowed::ANY, |_| {
        let bytes = saved_state(FMUstate)?.to_bytes();
        if size.is_null() {
            return Err(CallError("size is NULL".into()));
        }
        // SAFETY: the importer's output slot.
        unsafe { *size = bytes.len() };
        Ok(())
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SerializeFMUstate(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    serializedState: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    guarded(c, "fmi2SerializeFMUstate", allowed::ANY, |_| {
        let bytes = saved_state(FMUstate)?.to_bytes();
        if size < bytes.len() {
            return Err(CallError(format!(
                "the buffer has {size} bytes; the state needs {} (see fmi2SerializedFMUstateSize)",
                bytes.len()
            )));
        }
        let buffer = slice_mut(serializedState as *mut u8, bytes.len(), "serializedState")?;
        buffer.copy_from_slice(&bytes);
        Ok(())
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
    c: fmi2Component,
    serializedState: *const fmi2Byte,
    size: usize,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    guarded(c, "fmi2DeSerializeFMUstate", allowed::ANY, |_| {
        if FMUstate.is_null() {
            return Err(CallError("FMUstate is NULL".into()));
        }
        let bytes = slice(serializedState as *const u8, size, "serializedState")?;
        let saved = SavedState::from_bytes(bytes)?;
        // SAFETY: the importer's output slot, as for fmi2GetFMUstate.
        unsafe {
            if (*FMUstate).is_null() {
                *FMUstate = Box::into_raw(Box::new(saved)) as fmi2FMUstate;
            } else {
                *(*FMUstate as *mut SavedState) = saved;
            }
        }
        Ok(())
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
    c: fmi2Component,
    _vUnknown_ref: *const fmi2ValueReference,
    _nUnknown: usize,
    _vKnown_ref: *const fmi2ValueReference,
    _nKnown: usize,
    _dvKnown: *const fmi2Real,
    _dvUnknown: *mut fmi2Real,
) -> fmi2Status {
    guarded(c, "fmi2GetDirectionalDerivative", allowed::ANY, |_| {
        unsupported("fmi2GetDirectionalDerivative (providesDirectionalDerivative is false)")
    })
}

// ---------------------------------------------------------------------------------------
// Co-Simulation

#[no_mangle]
pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: usize,
    _order: *const fmi2Integer,
    _value: *const fmi2Real,
) -> fmi2Status {
    guarded(c, "fmi2SetRealInputDerivatives", allowed::ANY, |_| {
        unsupported(
            "fmi2SetRealInputDerivatives (the FMU has no inputs; canInterpolateInputs is false)",
        )
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: usize,
    _order: *const fmi2Integer,
    _value: *mut fmi2Real,
) -> fmi2Status {
    guarded(c, "fmi2GetRealOutputDerivatives", allowed::ANY, |_| {
        unsupported("fmi2GetRealOutputDerivatives (maxOutputDerivativeOrder is 0)")
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2DoStep(
    c: fmi2Component,
    currentCommunicationPoint: fmi2Real,
    communicationStepSize: fmi2Real,
    _noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
) -> fmi2Status {
    guarded(c, "fmi2DoStep", allowed::STEPPING, |instance| {
        instance.do_step(currentCommunicationPoint, communicationStepSize)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
    guarded(c, "fmi2CancelStep", allowed::ANY, |_| {
        unsupported("fmi2CancelStep (fmi2DoStep always completes before it returns)")
    })
}

unsafe fn write_status<T>(slot: *mut T, value: T) -> Result<(), CallError> {
    if slot.is_null() {
        return Err(CallError("value is NULL".into()));
    }
    // SAFETY: the importer's output slot.
    unsafe { *slot = value };
    Ok(())
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Status,
) -> fmi2Status {
    guarded(c, "fmi2GetStatus", allowed::STATUS, |_| match s {
        fmi2StatusKind_fmi2DoStepStatus => write_status(value, OK),
        _ => Err(CallError(format!(
            "status kind {s} is not available from fmi2GetStatus"
        ))),
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Real,
) -> fmi2Status {
    guarded(
        c,
        "fmi2GetRealStatus",
        allowed::STATUS,
        |instance| match s {
            fmi2StatusKind_fmi2LastSuccessfulTime => write_status(value, instance.time()),
            _ => Err(CallError(format!(
                "status kind {s} is not available from fmi2GetRealStatus"
            ))),
        },
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetIntegerStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    _value: *mut fmi2Integer,
) -> fmi2Status {
    guarded(c, "fmi2GetIntegerStatus", allowed::STATUS, |_| {
        Err(CallError(format!(
            "status kind {s} is not available from fmi2GetIntegerStatus"
        )))
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetBooleanStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    guarded(c, "fmi2GetBooleanStatus", allowed::STATUS, |_| match s {
        // The FMU never ends a simulation by itself.
        fmi2StatusKind_fmi2Terminated => write_status(value, 0),
        _ => Err(CallError(format!(
            "status kind {s} is not available from fmi2GetBooleanStatus"
        ))),
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetStringStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    _value: *mut fmi2String,
) -> fmi2Status {
    guarded(c, "fmi2GetStringStatus", allowed::STATUS, |_| {
        Err(CallError(format!(
            "status kind {s} is not available: fmi2DoStep never returns fmi2Pending"
        )))
    })
}

// ---------------------------------------------------------------------------------------
// Each export against the header's function type: a signature drift is a compile error.

const _: [(); 34] = [(); EXPORTED_FUNCTIONS.len()];

/// The names of the exported functions, for the tests.
pub const EXPORTED_FUNCTIONS: [&str; 34] = [
    "fmi2GetTypesPlatform",
    "fmi2GetVersion",
    "fmi2SetDebugLogging",
    "fmi2Instantiate",
    "fmi2FreeInstance",
    "fmi2SetupExperiment",
    "fmi2EnterInitializationMode",
    "fmi2ExitInitializationMode",
    "fmi2Terminate",
    "fmi2Reset",
    "fmi2GetReal",
    "fmi2GetInteger",
    "fmi2GetBoolean",
    "fmi2GetString",
    "fmi2SetReal",
    "fmi2SetInteger",
    "fmi2SetBoolean",
    "fmi2SetString",
    "fmi2GetFMUstate",
    "fmi2SetFMUstate",
    "fmi2FreeFMUstate",
    "fmi2SerializedFMUstateSize",
    "fmi2SerializeFMUstate",
    "fmi2DeSerializeFMUstate",
    "fmi2GetDirectionalDerivative",
    "fmi2SetRealInputDerivatives",
    "fmi2GetRealOutputDerivatives",
    "fmi2DoStep",
    "fmi2CancelStep",
    "fmi2GetStatus",
    "fmi2GetRealStatus",
    "fmi2GetIntegerStatus",
    "fmi2GetBooleanStatus",
    "fmi2GetStringStatus",
];

#[cfg(test)]
const _: fmi_sys::fmi2::fmi2GetTypesPlatformTYPE = Some(fmi2GetTypesPlatform);
#[cfg(test)]
const _: fmi_sys::fmi2::fmi2GetVersionTYPE = Some(fmi2GetVersion);
#[cfg(test)]
const _: fmi_sys::fmi2::fmi2SetDebugLoggingTYPE = Some(fmi2SetDebugLogging);
// fmi2Instantiate takes this crate's fmi2CallbackFunctions, a struct of its own whose
// layout `types`'s test checks against fmi-sys's.
#[cfg(test)]
const _: fmi_sys::fmi2::fmi2FreeInstanceTYPE = Some(fmi2FreeInstance);
#[cfg(test)]
const _: fmi_sys::fmi2::fmi2SetupExperimentTYPE = Some(fmi2SetupExperiment);
#[cfg(test)]
const _: fmi_sys::fmi2::fmi2EnterInitializationModeTYPE = Some(fmi2EnterInitializationMode);
#[cfg(test)]
const _: fmi_sys::fmi2::fmi2ExitInitializationModeTYPE = Some(fmi2ExitInitializationMode);
#[cfg(test)]
const _: fmi_sys::fmi2::fmi2TerminateTYPE = Some(fmi2Terminate);
#[cfg(test)]
const _: fmi_sys::fmi2::fmi2ResetTYPE = Some(fmi2Reset);
#[cfg(test)]
const _: fmi_sys::fmi2::fmi2GetRealTYPE = Some(fmi2GetReal);
#[cfg(test)]
const _: fmi_sys::fmi2::fmi2GetIntegerTYPE = Some(fmi2GetInteger);
#[cfg(test)]
const _: fmi_sys::fmi2::fmi2GetBooleanTYPE = Some(fmi2GetBoolean);
#[cfg(test)]
const _: fmi_sys::fmi2::fmi2GetStringTYPE = Some(fmi2GetString);
#[cfg(test)]
const _: fmi_sys::fmi2::fmi2SetRealTYPE = Some(fmi2SetReal);
#[cfg(test)]
const _: fmi_sys::fmi2::fmi2SetIntegerTYPE = Some(fmi2SetInteger);
#[cfg(test)]
const _: fmi_sys::fmi2::fmi2SetBooleanTYPE = Some(fmi2SetBoolean);
#[cfg(test)]
const _: fmi_sys::fmi2::fmi2SetStringTYPE = Some(fmi2SetString);
#[cfg(test)]
const _: fmi_sys::fmi2::fmi2GetFMUstateTYPE = Some(fmi2GetFMUstate);
#[cfg(test)]
const _: fmi_sys::fmi2::fmi2SetFMUstateTYPE = Some(fmi2SetFMUstate);
#[cfg(test)]
const _: fmi_sys::fmi2::fmi2FreeFMUstateTYPE = Some(fmi2FreeFMUstate);
#[cfg(test)]
const _: fmi_sys::fmi2::fmi2SerializedFMUstateSizeTYPE = Some(fmi2SerializedFMUstateSize);
#[cfg(test)]
const _: fmi_sys::fmi2::fmi2SerializeFMUstateTYPE = Some(fmi2SerializeFMUstate);
#[cfg(test)]
const _: fmi_sys::fmi2::fmi2DeSerializeFMUstateTYPE = Some(fmi2DeSerializeFMUstate);
#[cfg(test)]
const _: fmi_sys::fmi2::fmi2GetDirectionalDerivativeTYPE = Some(fmi2GetDirectionalDerivative);
#[cfg(test)]
const _: fmi_sys::fmi2::fmi2SetRealInputDerivativesTYPE = Some(fmi2SetRealInputDerivatives);
#[cfg(test)]
const _: fmi_sys::fmi2::fmi2GetRealOutputDerivativesTYPE = Some(fmi2GetRealOutputDerivatives);
#[cfg(test)]
const _: fmi_sys::fmi2::fmi2DoStepTYPE = Some(fmi2DoStep);
#[cfg(test)]
const _: fmi_sys::fmi2::fmi2CancelStepTYPE = Some(fmi2CancelStep);
#[cfg(test)]
const _: fmi_sys::fmi2::fmi2GetStatusTYPE = Some(fmi2GetStatus);
#[cfg(test)]
const _: fmi_sys::fmi2::fmi2GetRealStatusTYPE = Some(fmi2GetRealStatus);
#[cfg(test)]
const _: fmi_sys::fmi2::fmi2GetIntegerStatusTYPE = Some(fmi2GetIntegerStatus);
#[cfg(test)]
const _: fmi_sys::fmi2::fmi2GetBooleanStatusTYPE = Some(fmi2GetBooleanStatus);
#[cfg(test)]
const _: fmi_sys::fmi2::fmi2GetStringStatusTYPE = Some(fmi2GetStringStatus);
