//! The 34 functions of FMI 2.0's `fmi2Functions.h` for Co-Simulation, generic over the
//! [`Model`]; [`crate::export_fmi2!`] exports them under their plain names for one model.
//! Each converts its C arguments and runs its body through [`guarded`], which checks the
//! instance pointer and the state, catches panics and logs errors.

#![allow(non_snake_case)]
#![allow(non_upper_case_globals)]
#![allow(clippy::missing_safety_doc)]

use std::ffi::{c_char, CStr, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};

use crate::types::*;

use crate::instance::{Instance, SavedState};
use crate::logger::Logger;
use crate::machine::{allowed, CallError, MachineState};
use crate::model::Model;
use crate::variable::VariableType;

const OK: fmi2Status = fmi2Status_fmi2OK;
const ERROR: fmi2Status = fmi2Status_fmi2Error;

/// Runs `body` on the instance behind `component` if `function` may be called in its
/// current state. A refused call changes nothing; an error from `body` (or a panic) is
/// logged and puts the instance in the Error state, as FMI 2.0 prescribes.
#[inline(always)]
pub(crate) unsafe fn guarded<M: Model>(
    component: fmi2Component,
    function: &str,
    allowed_states: u8,
    body: impl FnOnce(&mut Instance<M>) -> Result<(), CallError>,
) -> fmi2Status {
    if component.is_null() {
        return ERROR;
    }
    let instance_pointer = component as *mut Instance<M>;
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
fn refuse_in_state<M: Model>(instance: &Instance<M>, function: &str) {
    let message = format!(
        "{function} must not be called in state {}",
        instance.state.name()
    );
    instance.log_error(&message);
}

/// A call that failed: logged, and the instance is in the Error state.
#[cold]
#[inline(never)]
fn fail<M: Model>(instance: &mut Instance<M>, function: &str, error: CallError) {
    instance.log_error(&format!("{function}: {}", error.0));
    instance.state = MachineState::Error;
}

/// A call that panicked: the instance is in the Error state, and says so.
#[cold]
#[inline(never)]
unsafe fn recover_from_panic<M: Model>(instance_pointer: *mut Instance<M>, function: &str) {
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
pub(crate) unsafe fn slice<'a, T>(
    pointer: *const T,
    count: usize,
    what: &str,
) -> Result<&'a [T], CallError> {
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
pub(crate) unsafe fn slice_mut<'a, T>(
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

pub(crate) fn unsupported(what: &str) -> Result<(), CallError> {
    Err(CallError(format!("{what} is not supported by this FMU")))
}

// ---------------------------------------------------------------------------------------
// Inquire version numbers and platform

pub fn fmi2GetTypesPlatform() -> *const c_char {
    c"default".as_ptr()
}

pub fn fmi2GetVersion() -> *const c_char {
    c"2.0".as_ptr()
}

pub unsafe fn fmi2SetDebugLogging<M: Model>(
    c: fmi2Component,
    loggingOn: fmi2Boolean,
    nCategories: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    set_debug_logging::<M>(
        c,
        loggingOn != 0,
        nCategories,
        categories,
        "fmi2SetDebugLogging",
    )
}

/// `fmi2SetDebugLogging` and its FMI 3.0 twin, under the name `function`.
pub(crate) unsafe fn set_debug_logging<M: Model>(
    c: fmi2Component,
    logging_on: bool,
    nCategories: usize,
    categories: *const fmi2String,
    function: &str,
) -> fmi2Status {
    guarded::<M>(c, function, allowed::ANY, |instance| {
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
            .set_debug_logging(logging_on, &names)
            .map_err(CallError)
    })
}

// ---------------------------------------------------------------------------------------
// Creation and destruction of instances

pub unsafe fn fmi2Instantiate<M: Model>(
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
                crate::logger::Category::Error,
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
        let expected = M::guid();
        if given != expected {
            return refuse(&format!(
                "GUID {given} does not match this FMU's {expected}: the model description and \
                 the binary differ"
            ));
        }
        Box::into_raw(Box::new(Instance::<M>::new(logger))) as fmi2Component
    })
    .unwrap_or(std::ptr::null_mut())
}

pub unsafe fn fmi2FreeInstance<M: Model>(c: fmi2Component) {
    if c.is_null() {
        return;
    }
    let _ = catch_unwind(|| {
        // SAFETY: a pointer from fmi2Instantiate, freed once, as FMI requires.
        drop(unsafe { Box::from_raw(c as *mut Instance<M>) });
    });
}

// ---------------------------------------------------------------------------------------
// Enter and exit initialisation mode, terminate and reset

pub unsafe fn fmi2SetupExperiment<M: Model>(
    c: fmi2Component,
    _toleranceDefined: fmi2Boolean,
    _tolerance: fmi2Real,
    startTime: fmi2Real,
    stopTimeDefined: fmi2Boolean,
    stopTime: fmi2Real,
) -> fmi2Status {
    guarded::<M>(
        c,
        "fmi2SetupExperiment",
        allowed::INSTANTIATED,
        |instance| instance.setup_experiment(startTime, (stopTimeDefined != 0).then_some(stopTime)),
    )
}

pub unsafe fn fmi2EnterInitializationMode<M: Model>(c: fmi2Component) -> fmi2Status {
    guarded::<M>(
        c,
        "fmi2EnterInitializationMode",
        allowed::INSTANTIATED,
        |instance| {
            instance.enter_initialization_mode();
            Ok(())
        },
    )
}

pub unsafe fn fmi2ExitInitializationMode<M: Model>(c: fmi2Component) -> fmi2Status {
    guarded::<M>(
        c,
        "fmi2ExitInitializationMode",
        allowed::INITIALIZATION,
        Instance::<M>::exit_initialization_mode,
    )
}

pub unsafe fn fmi2Terminate<M: Model>(c: fmi2Component) -> fmi2Status {
    guarded::<M>(c, "fmi2Terminate", allowed::STEPPING, |instance| {
        instance.terminate();
        Ok(())
    })
}

pub unsafe fn fmi2Reset<M: Model>(c: fmi2Component) -> fmi2Status {
    guarded::<M>(c, "fmi2Reset", allowed::ANY, |instance| {
        instance.reset();
        Ok(())
    })
}

// ---------------------------------------------------------------------------------------
// Getting and setting variable values

pub unsafe fn fmi2GetReal<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Real,
) -> fmi2Status {
    guarded::<M>(c, "fmi2GetReal", allowed::GET, |instance| {
        let references = slice(vr, nvr, "vr")?;
        let values = slice_mut(value, nvr, "value")?;
        instance.get(references, VariableType::Real, values)
    })
}

pub unsafe fn fmi2GetInteger<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Integer,
) -> fmi2Status {
    guarded::<M>(c, "fmi2GetInteger", allowed::GET, |instance| {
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

pub unsafe fn fmi2GetBoolean<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    _value: *mut fmi2Boolean,
) -> fmi2Status {
    guarded::<M>(c, "fmi2GetBoolean", allowed::GET, |_| {
        no_variables_of_type(slice(vr, nvr, "vr")?, "Boolean")
    })
}

pub unsafe fn fmi2GetString<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    _value: *mut fmi2String,
) -> fmi2Status {
    guarded::<M>(c, "fmi2GetString", allowed::GET, |_| {
        no_variables_of_type(slice(vr, nvr, "vr")?, "String")
    })
}

pub unsafe fn fmi2SetReal<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Real,
) -> fmi2Status {
    guarded::<M>(c, "fmi2SetReal", allowed::SET, |instance| {
        let references = slice(vr, nvr, "vr")?;
        let values = slice(value, nvr, "value")?;
        instance.set(references, VariableType::Real, values)
    })
}

pub unsafe fn fmi2SetInteger<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Integer,
) -> fmi2Status {
    guarded::<M>(c, "fmi2SetInteger", allowed::SET, |instance| {
        let references = slice(vr, nvr, "vr")?;
        let values: Vec<f64> = slice(value, nvr, "value")?
            .iter()
            .map(|&value| f64::from(value))
            .collect();
        instance.set(references, VariableType::Integer, &values)
    })
}

pub unsafe fn fmi2SetBoolean<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    _value: *const fmi2Boolean,
) -> fmi2Status {
    guarded::<M>(c, "fmi2SetBoolean", allowed::SET, |_| {
        no_variables_of_type(slice(vr, nvr, "vr")?, "Boolean")
    })
}

pub unsafe fn fmi2SetString<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    _value: *const fmi2String,
) -> fmi2Status {
    guarded::<M>(c, "fmi2SetString", allowed::SET, |_| {
        no_variables_of_type(slice(vr, nvr, "vr")?, "String")
    })
}

// ---------------------------------------------------------------------------------------
// Getting and setting the FMU state

pub unsafe fn fmi2GetFMUstate<M: Model>(
    c: fmi2Component,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    get_fmu_state::<M>(c, FMUstate, "fmi2GetFMUstate")
}

/// `fmi2GetFMUstate` and its FMI 3.0 twin, under the name `function`.
pub(crate) unsafe fn get_fmu_state<M: Model>(
    c: fmi2Component,
    FMUstate: *mut fmi2FMUstate,
    function: &str,
) -> fmi2Status {
    guarded::<M>(c, function, allowed::ANY, |instance| {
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
                *(*FMUstate as *mut SavedState<M>) = saved;
            }
        }
        Ok(())
    })
}

pub unsafe fn fmi2SetFMUstate<M: Model>(c: fmi2Component, FMUstate: fmi2FMUstate) -> fmi2Status {
    set_fmu_state::<M>(c, FMUstate, "fmi2SetFMUstate")
}

/// `fmi2SetFMUstate` and its FMI 3.0 twin, under the name `function`.
pub(crate) unsafe fn set_fmu_state<M: Model>(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    function: &str,
) -> fmi2Status {
    guarded::<M>(c, function, allowed::ANY, |instance| {
        if FMUstate.is_null() {
            return Err(CallError("FMUstate is NULL".into()));
        }
        // SAFETY: a state allocated by fmi2GetFMUstate or fmi2DeSerializeFMUstate.
        let saved = unsafe { &*(FMUstate as *const SavedState<M>) };
        instance.restore(saved);
        Ok(())
    })
}

pub unsafe fn fmi2FreeFMUstate<M: Model>(
    c: fmi2Component,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    free_fmu_state::<M>(c, FMUstate, "fmi2FreeFMUstate")
}

/// `fmi2FreeFMUstate` and its FMI 3.0 twin, under the name `function`.
pub(crate) unsafe fn free_fmu_state<M: Model>(
    c: fmi2Component,
    FMUstate: *mut fmi2FMUstate,
    function: &str,
) -> fmi2Status {
    guarded::<M>(c, function, allowed::ANY, |_| {
        if FMUstate.is_null() {
            return Err(CallError("FMUstate is NULL".into()));
        }
        // SAFETY: the slot holds NULL or a state this FMU allocated; it is freed once.
        unsafe {
            if !(*FMUstate).is_null() {
                drop(Box::from_raw(*FMUstate as *mut SavedState<M>));
                *FMUstate = std::ptr::null_mut();
            }
        }
        Ok(())
    })
}

pub(crate) unsafe fn saved_state<'a, M: Model>(
    FMUstate: fmi2FMUstate,
) -> Result<&'a SavedState<M>, CallError> {
    if FMUstate.is_null() {
        return Err(CallError("FMUstate is NULL".into()));
    }
    // SAFETY: a state allocated by this FMU.
    Ok(unsafe { &*(FMUstate as *const SavedState<M>) })
}

pub unsafe fn fmi2SerializedFMUstateSize<M: Model>(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    serialized_fmu_state_size::<M>(c, FMUstate, size, "fmi2SerializedFMUstateSize")
}

/// `fmi2SerializedFMUstateSize` and its FMI 3.0 twin, under the name `function`.
pub(crate) unsafe fn serialized_fmu_state_size<M: Model>(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    size: *mut usize,
    function: &str,
) -> fmi2Status {
    guarded::<M>(c, function, allowed::ANY, |_| {
        let bytes = saved_state::<M>(FMUstate)?.to_bytes();
        if size.is_null() {
            return Err(CallError("size is NULL".into()));
        }
        // SAFETY: the importer's output slot.
        unsafe { *size = bytes.len() };
        Ok(())
    })
}

pub unsafe fn fmi2SerializeFMUstate<M: Model>(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    serializedState: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    serialize_fmu_state::<M>(c, FMUstate, serializedState, size, "fmi2SerializeFMUstate")
}

/// `fmi2SerializeFMUstate` and its FMI 3.0 twin, under the name `function`.
pub(crate) unsafe fn serialize_fmu_state<M: Model>(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    serializedState: *mut fmi2Byte,
    size: usize,
    function: &str,
) -> fmi2Status {
    guarded::<M>(c, function, allowed::ANY, |_| {
        let bytes = saved_state::<M>(FMUstate)?.to_bytes();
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

pub unsafe fn fmi2DeSerializeFMUstate<M: Model>(
    c: fmi2Component,
    serializedState: *const fmi2Byte,
    size: usize,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    deserialize_fmu_state::<M>(
        c,
        serializedState,
        size,
        FMUstate,
        "fmi2DeSerializeFMUstate",
    )
}

/// `fmi2DeSerializeFMUstate` and its FMI 3.0 twin, under the name `function`.
pub(crate) unsafe fn deserialize_fmu_state<M: Model>(
    c: fmi2Component,
    serializedState: *const fmi2Byte,
    size: usize,
    FMUstate: *mut fmi2FMUstate,
    function: &str,
) -> fmi2Status {
    guarded::<M>(c, function, allowed::ANY, |_| {
        if FMUstate.is_null() {
            return Err(CallError("FMUstate is NULL".into()));
        }
        let bytes = slice(serializedState as *const u8, size, "serializedState")?;
        let saved = SavedState::<M>::from_bytes(bytes)?;
        // SAFETY: the importer's output slot, as for fmi2GetFMUstate.
        unsafe {
            if (*FMUstate).is_null() {
                *FMUstate = Box::into_raw(Box::new(saved)) as fmi2FMUstate;
            } else {
                *(*FMUstate as *mut SavedState<M>) = saved;
            }
        }
        Ok(())
    })
}

pub unsafe fn fmi2GetDirectionalDerivative<M: Model>(
    c: fmi2Component,
    _vUnknown_ref: *const fmi2ValueReference,
    _nUnknown: usize,
    _vKnown_ref: *const fmi2ValueReference,
    _nKnown: usize,
    _dvKnown: *const fmi2Real,
    _dvUnknown: *mut fmi2Real,
) -> fmi2Status {
    guarded::<M>(c, "fmi2GetDirectionalDerivative", allowed::ANY, |_| {
        unsupported("fmi2GetDirectionalDerivative (providesDirectionalDerivative is false)")
    })
}

// ---------------------------------------------------------------------------------------
// Co-Simulation

pub unsafe fn fmi2SetRealInputDerivatives<M: Model>(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: usize,
    _order: *const fmi2Integer,
    _value: *const fmi2Real,
) -> fmi2Status {
    guarded::<M>(c, "fmi2SetRealInputDerivatives", allowed::ANY, |_| {
        unsupported(
            "fmi2SetRealInputDerivatives (canInterpolateInputs is false: inputs are held over each step)",
        )
    })
}

pub unsafe fn fmi2GetRealOutputDerivatives<M: Model>(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: usize,
    _order: *const fmi2Integer,
    _value: *mut fmi2Real,
) -> fmi2Status {
    guarded::<M>(c, "fmi2GetRealOutputDerivatives", allowed::ANY, |_| {
        unsupported("fmi2GetRealOutputDerivatives (maxOutputDerivativeOrder is 0)")
    })
}

pub unsafe fn fmi2DoStep<M: Model>(
    c: fmi2Component,
    currentCommunicationPoint: fmi2Real,
    communicationStepSize: fmi2Real,
    _noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
) -> fmi2Status {
    guarded::<M>(c, "fmi2DoStep", allowed::STEPPING, |instance| {
        instance.do_step(currentCommunicationPoint, communicationStepSize)
    })
}

pub unsafe fn fmi2CancelStep<M: Model>(c: fmi2Component) -> fmi2Status {
    guarded::<M>(c, "fmi2CancelStep", allowed::ANY, |_| {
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

pub unsafe fn fmi2GetStatus<M: Model>(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Status,
) -> fmi2Status {
    guarded::<M>(c, "fmi2GetStatus", allowed::STATUS, |_| match s {
        fmi2StatusKind_fmi2DoStepStatus => write_status(value, OK),
        _ => Err(CallError(format!(
            "status kind {s} is not available from fmi2GetStatus"
        ))),
    })
}

pub unsafe fn fmi2GetRealStatus<M: Model>(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Real,
) -> fmi2Status {
    guarded::<M>(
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

pub unsafe fn fmi2GetIntegerStatus<M: Model>(
    c: fmi2Component,
    s: fmi2StatusKind,
    _value: *mut fmi2Integer,
) -> fmi2Status {
    guarded::<M>(c, "fmi2GetIntegerStatus", allowed::STATUS, |_| {
        Err(CallError(format!(
            "status kind {s} is not available from fmi2GetIntegerStatus"
        )))
    })
}

pub unsafe fn fmi2GetBooleanStatus<M: Model>(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    guarded::<M>(c, "fmi2GetBooleanStatus", allowed::STATUS, |_| match s {
        // The FMU never ends a simulation by itself.
        fmi2StatusKind_fmi2Terminated => write_status(value, 0),
        _ => Err(CallError(format!(
            "status kind {s} is not available from fmi2GetBooleanStatus"
        ))),
    })
}

pub unsafe fn fmi2GetStringStatus<M: Model>(
    c: fmi2Component,
    s: fmi2StatusKind,
    _value: *mut fmi2String,
) -> fmi2Status {
    guarded::<M>(c, "fmi2GetStringStatus", allowed::STATUS, |_| {
        Err(CallError(format!(
            "status kind {s} is not available: fmi2DoStep never returns fmi2Pending"
        )))
    })
}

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
