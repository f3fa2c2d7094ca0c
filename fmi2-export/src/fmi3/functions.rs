//! The functions of FMI 3.0's `fmi3Functions.h`, generic over the [`Model`];
//! [`crate::export_fmi3!`] exports them under their plain names for one model.
//!
//! The FMU is a Co-Simulation FMU without event mode, intermediate updates or clocks. The
//! same [`Instance`] serves FMI 2.0 and FMI 3.0: its states map one to one
//! (StepComplete is 3.0's Step Mode), `fmi3EnterInitializationMode` is 2.0's
//! `fmi2SetupExperiment` and `fmi2EnterInitializationMode` in one call, and the variables
//! keep their value references. 3.0 wants an independent variable: the table's own, else
//! `time`, whose value reference is the one after the table's last (see [`time_reference`]). A real variable is
//! a `Float64`, an integer an `Int32` and an enumeration an `Int64`, as 3.0 types them;
//! every other type has no variables here. Model Exchange and Scheduled Execution are not
//! provided: their instantiation returns NULL with the reason logged, and every function
//! only they use returns `fmi3Error`.

#![allow(non_snake_case)]
#![allow(clippy::missing_safety_doc)]
#![allow(clippy::too_many_arguments)]

use std::ffi::{c_char, CStr, CString};
use std::panic::catch_unwind;

use super::types::*;
use crate::functions::{self as fmi2, guarded, slice, slice_mut, unsupported};
use crate::instance::Instance;
use crate::logger::{Category, Logger};
use crate::machine::{allowed, CallError};
use crate::model::Model;
use crate::variable::VariableType;

/// The value reference of the independent variable: the table's own, if it has one, else
/// the one after the table's last (the `time` the 3.0 description then adds).
pub fn time_reference<M: Model>() -> u32 {
    let table = M::info().variables;
    table
        .iter()
        .position(|variable| variable.causality == crate::variable::Causality::Independent)
        .unwrap_or(table.len()) as u32
}

/// Whether the 3.0 description adds `time`, the table having no independent variable.
pub fn adds_time<M: Model>() -> bool {
    time_reference::<M>() as usize == M::info().variables.len()
}

pub fn fmi3GetVersion() -> *const c_char {
    c"3.0".as_ptr()
}

pub unsafe fn fmi3SetDebugLogging<M: Model>(
    instance: fmi3Instance,
    loggingOn: fmi3Boolean,
    nCategories: usize,
    categories: *const fmi3String,
) -> fmi3Status {
    fmi2::set_debug_logging::<M>(
        instance,
        loggingOn,
        nCategories,
        categories,
        "fmi3SetDebugLogging",
    )
}

// ---------------------------------------------------------------------------------------
// Creation and destruction of instances

pub unsafe fn fmi3InstantiateCoSimulation<M: Model>(
    instanceName: fmi3String,
    instantiationToken: fmi3String,
    _resourcePath: fmi3String,
    _visible: fmi3Boolean,
    loggingOn: fmi3Boolean,
    eventModeUsed: fmi3Boolean,
    _earlyReturnAllowed: fmi3Boolean,
    _requiredIntermediateVariables: *const fmi3ValueReference,
    nRequiredIntermediateVariables: usize,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: fmi3LogMessageCallback,
    _intermediateUpdate: fmi3IntermediateUpdateCallback,
) -> fmi3Instance {
    catch_unwind(|| {
        let name = if instanceName.is_null() {
            None
        } else {
            // SAFETY: a NUL-terminated string from the importer.
            Some(unsafe { CStr::from_ptr(instanceName) }.to_owned())
        };
        let logger = Logger::for_fmi3(
            logMessage,
            instanceEnvironment,
            name.clone().unwrap_or_else(|| CString::from(c"(unnamed)")),
            loggingOn,
        );
        let refuse = |message: &str| {
            logger.log(
                Category::Error,
                &format!("fmi3InstantiateCoSimulation: {message}"),
            );
            std::ptr::null_mut()
        };
        if name.is_none() {
            return refuse("instanceName is NULL");
        }
        if eventModeUsed {
            return refuse(
                "this FMU has no event mode (hasEventMode is false): eventModeUsed must be false",
            );
        }
        if nRequiredIntermediateVariables != 0 {
            return refuse(
                "this FMU provides no intermediate updates (providesIntermediateUpdate is false)",
            );
        }
        if instantiationToken.is_null() {
            return refuse("instantiationToken is NULL");
        }
        // SAFETY: a NUL-terminated string from the importer.
        let given = unsafe { CStr::from_ptr(instantiationToken) }.to_string_lossy();
        let expected = M::guid();
        if given != expected {
            return refuse(&format!(
                "instantiationToken {given} does not match this FMU's {expected}: the model \
                 description and the binary differ"
            ));
        }
        Box::into_raw(Box::new(Instance::<M>::new(logger))) as fmi3Instance
    })
    .unwrap_or(std::ptr::null_mut())
}

/// Model Exchange is not provided: NULL, with the reason logged.
pub unsafe fn fmi3InstantiateModelExchange<M: Model>(
    instanceName: fmi3String,
    _instantiationToken: fmi3String,
    _resourcePath: fmi3String,
    _visible: fmi3Boolean,
    _loggingOn: fmi3Boolean,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: fmi3LogMessageCallback,
) -> fmi3Instance {
    refuse_interface(
        instanceName,
        instanceEnvironment,
        logMessage,
        "fmi3InstantiateModelExchange: this FMU is a Co-Simulation FMU only",
    )
}

/// Scheduled Execution is not provided: NULL, with the reason logged.
pub unsafe fn fmi3InstantiateScheduledExecution<M: Model>(
    instanceName: fmi3String,
    _instantiationToken: fmi3String,
    _resourcePath: fmi3String,
    _visible: fmi3Boolean,
    _loggingOn: fmi3Boolean,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: fmi3LogMessageCallback,
    _clockUpdate: fmi3ClockUpdateCallback,
    _lockPreemption: fmi3LockPreemptionCallback,
    _unlockPreemption: fmi3UnlockPreemptionCallback,
) -> fmi3Instance {
    refuse_interface(
        instanceName,
        instanceEnvironment,
        logMessage,
        "fmi3InstantiateScheduledExecution: this FMU is a Co-Simulation FMU only",
    )
}

unsafe fn refuse_interface(
    instanceName: fmi3String,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: fmi3LogMessageCallback,
    message: &str,
) -> fmi3Instance {
    let _ = catch_unwind(|| {
        let name = if instanceName.is_null() {
            CString::from(c"(unnamed)")
        } else {
            // SAFETY: a NUL-terminated string from the importer.
            unsafe { CStr::from_ptr(instanceName) }.to_owned()
        };
        Logger::for_fmi3(logMessage, instanceEnvironment, name, false)
            .log(Category::Error, message);
    });
    std::ptr::null_mut()
}

pub unsafe fn fmi3FreeInstance<M: Model>(instance: fmi3Instance) {
    fmi2::fmi2FreeInstance::<M>(instance)
}

// ---------------------------------------------------------------------------------------
// Initialisation, termination and reset

pub unsafe fn fmi3EnterInitializationMode<M: Model>(
    instance: fmi3Instance,
    _toleranceDefined: fmi3Boolean,
    _tolerance: fmi3Float64,
    startTime: fmi3Float64,
    stopTimeDefined: fmi3Boolean,
    stopTime: fmi3Float64,
) -> fmi3Status {
    guarded::<M>(
        instance,
        "fmi3EnterInitializationMode",
        allowed::INSTANTIATED,
        |instance| {
            instance.setup_experiment(startTime, stopTimeDefined.then_some(stopTime))?;
            instance.enter_initialization_mode();
            Ok(())
        },
    )
}

pub unsafe fn fmi3ExitInitializationMode<M: Model>(instance: fmi3Instance) -> fmi3Status {
    guarded::<M>(
        instance,
        "fmi3ExitInitializationMode",
        allowed::INITIALIZATION,
        Instance::<M>::exit_initialization_mode,
    )
}

pub unsafe fn fmi3Terminate<M: Model>(instance: fmi3Instance) -> fmi3Status {
    guarded::<M>(instance, "fmi3Terminate", allowed::STEPPING, |instance| {
        instance.terminate();
        Ok(())
    })
}

pub unsafe fn fmi3Reset<M: Model>(instance: fmi3Instance) -> fmi3Status {
    guarded::<M>(instance, "fmi3Reset", allowed::ANY, |instance| {
        instance.reset();
        Ok(())
    })
}

// ---------------------------------------------------------------------------------------
// Getting and setting variable values

/// The references of a call, checked: as many values as references (every variable here is
/// a scalar), and each reference of a variable of the call's type (`time` is a `Float64`).
fn checked_references<M: Model>(
    references: &[fmi3ValueReference],
    value_count: usize,
    call_type: Fmi3Type,
) -> Result<(), CallError> {
    if value_count != references.len() {
        return Err(CallError(format!(
            "nValues is {value_count} but {} value references were given: every variable of \
             this FMU is a scalar",
            references.len()
        )));
    }
    let table = M::info().variables;
    for &reference in references {
        let found = if reference == time_reference::<M>() {
            Some(Fmi3Type::Float64)
        } else {
            table
                .get(reference as usize)
                .map(|variable| Fmi3Type::of(variable.variable_type))
        };
        match found {
            Some(found) if found == call_type => {}
            Some(found) => {
                return Err(CallError(format!(
                    "value reference {reference} is of a {} variable, not {}",
                    found.name(),
                    call_type.name()
                )))
            }
            None => {
                return Err(CallError(format!(
                    "unknown value reference {reference}{}",
                    if call_type.has_variables() {
                        String::new()
                    } else {
                        format!(": this FMU has no {} variables", call_type.name())
                    }
                )))
            }
        }
    }
    Ok(())
}

/// The types of FMI 3.0 this FMU's variables take.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Fmi3Type {
    Float64,
    Int32,
    /// An enumeration, read and written as an `Int64`.
    Enumeration,
    /// Any type without variables here, by its name.
    Other(&'static str),
}

impl Fmi3Type {
    pub fn of(variable_type: VariableType) -> Fmi3Type {
        match variable_type {
            VariableType::Real => Fmi3Type::Float64,
            VariableType::Integer => Fmi3Type::Int32,
            VariableType::Enumeration(_) => Fmi3Type::Enumeration,
        }
    }

    pub fn name(self) -> &'static str {
        match self {
            Fmi3Type::Float64 => "Float64",
            Fmi3Type::Int32 => "Int32",
            Fmi3Type::Enumeration => "Enumeration (Int64)",
            Fmi3Type::Other(name) => name,
        }
    }

    fn has_variables(self) -> bool {
        !matches!(self, Fmi3Type::Other(_))
    }

    /// The layer's type of the values of a call of this type.
    fn layer_type(self) -> VariableType {
        match self {
            Fmi3Type::Float64 => VariableType::Real,
            _ => VariableType::Integer,
        }
    }
}

/// Gets the values of `references` as f64, `time` from the instance's clock.
fn get_values<M: Model>(
    instance: &mut Instance<M>,
    references: &[fmi3ValueReference],
    call_type: Fmi3Type,
    values: &mut [f64],
) -> Result<(), CallError> {
    let time = time_reference::<M>();
    if !references.contains(&time) {
        return instance.get(references, call_type.layer_type(), values);
    }
    let others: Vec<u32> = references.iter().copied().filter(|&r| r != time).collect();
    let mut other_values = vec![0.0; others.len()];
    instance.get(&others, call_type.layer_type(), &mut other_values)?;
    let mut other_values = other_values.into_iter();
    for (slot, &reference) in values.iter_mut().zip(references) {
        *slot = if reference == time {
            instance.time()
        } else {
            other_values.next().unwrap_or(f64::NAN)
        };
    }
    Ok(())
}

fn set_values<M: Model>(
    instance: &mut Instance<M>,
    references: &[fmi3ValueReference],
    call_type: Fmi3Type,
    values: &[f64],
) -> Result<(), CallError> {
    if references.contains(&time_reference::<M>()) {
        return Err(CallError(
            "time is the independent variable and cannot be set".into(),
        ));
    }
    instance.set(references, call_type.layer_type(), values)
}

pub unsafe fn fmi3GetFloat64<M: Model>(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3Float64,
    nValues: usize,
) -> fmi3Status {
    guarded::<M>(instance, "fmi3GetFloat64", allowed::GET, |instance| {
        let references = slice(valueReferences, nValueReferences, "valueReferences")?;
        checked_references::<M>(references, nValues, Fmi3Type::Float64)?;
        let values = slice_mut(values, nValues, "values")?;
        get_values(instance, references, Fmi3Type::Float64, values)
    })
}

pub unsafe fn fmi3SetFloat64<M: Model>(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3Float64,
    nValues: usize,
) -> fmi3Status {
    guarded::<M>(instance, "fmi3SetFloat64", allowed::SET, |instance| {
        let references = slice(valueReferences, nValueReferences, "valueReferences")?;
        checked_references::<M>(references, nValues, Fmi3Type::Float64)?;
        let values = slice(values, nValues, "values")?;
        set_values(instance, references, Fmi3Type::Float64, values)
    })
}

/// A get of integers of `call_type` into `values`, each converted from the layer's f64.
unsafe fn get_integers<M: Model, T: Copy>(
    instance: fmi3Instance,
    function: &str,
    call_type: Fmi3Type,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut T,
    nValues: usize,
    convert: fn(f64) -> T,
) -> fmi3Status {
    guarded::<M>(instance, function, allowed::GET, |instance| {
        let references = slice(valueReferences, nValueReferences, "valueReferences")?;
        checked_references::<M>(references, nValues, call_type)?;
        let values = slice_mut(values, nValues, "values")?;
        let mut reals = vec![0.0; references.len()];
        get_values(instance, references, call_type, &mut reals)?;
        for (slot, real) in values.iter_mut().zip(reals) {
            *slot = convert(real);
        }
        Ok(())
    })
}

unsafe fn set_integers<M: Model, T: Copy>(
    instance: fmi3Instance,
    function: &str,
    call_type: Fmi3Type,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const T,
    nValues: usize,
    convert: fn(T) -> f64,
) -> fmi3Status {
    guarded::<M>(instance, function, allowed::SET, |instance| {
        let references = slice(valueReferences, nValueReferences, "valueReferences")?;
        checked_references::<M>(references, nValues, call_type)?;
        let values: Vec<f64> = slice(values, nValues, "values")?
            .iter()
            .map(|&value| convert(value))
            .collect();
        set_values(instance, references, call_type, &values)
    })
}

pub unsafe fn fmi3GetInt32<M: Model>(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3Int32,
    nValues: usize,
) -> fmi3Status {
    get_integers::<M, fmi3Int32>(
        instance,
        "fmi3GetInt32",
        Fmi3Type::Int32,
        valueReferences,
        nValueReferences,
        values,
        nValues,
        |value| value as fmi3Int32,
    )
}

pub unsafe fn fmi3SetInt32<M: Model>(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3Int32,
    nValues: usize,
) -> fmi3Status {
    set_integers::<M, fmi3Int32>(
        instance,
        "fmi3SetInt32",
        Fmi3Type::Int32,
        valueReferences,
        nValueReferences,
        values,
        nValues,
        f64::from,
    )
}

pub unsafe fn fmi3GetInt64<M: Model>(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3Int64,
    nValues: usize,
) -> fmi3Status {
    get_integers::<M, fmi3Int64>(
        instance,
        "fmi3GetInt64",
        Fmi3Type::Enumeration,
        valueReferences,
        nValueReferences,
        values,
        nValues,
        |value| value as fmi3Int64,
    )
}

pub unsafe fn fmi3SetInt64<M: Model>(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3Int64,
    nValues: usize,
) -> fmi3Status {
    set_integers::<M, fmi3Int64>(
        instance,
        "fmi3SetInt64",
        Fmi3Type::Enumeration,
        valueReferences,
        nValueReferences,
        values,
        nValues,
        // An enumeration's values are those of its items, all within i32: a value beyond
        // is refused by the model as any value not an item is.
        |value| value as f64,
    )
}

/// A get or set of a type without variables here: only an empty call succeeds.
unsafe fn no_variables<M: Model>(
    instance: fmi3Instance,
    function: &str,
    allowed_states: u8,
    type_name: &'static str,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    nValues: usize,
) -> fmi3Status {
    guarded::<M>(instance, function, allowed_states, |_| {
        let references = slice(valueReferences, nValueReferences, "valueReferences")?;
        checked_references::<M>(references, nValues, Fmi3Type::Other(type_name))
    })
}

/// The getters and setters of the types without variables here.
macro_rules! without_variables {
    ($($get:ident, $set:ident, $type:ty, $name:literal;)*) => {$(
        pub unsafe fn $get<M: Model>(
            instance: fmi3Instance,
            valueReferences: *const fmi3ValueReference,
            nValueReferences: usize,
            _values: *mut $type,
            nValues: usize,
        ) -> fmi3Status {
            no_variables::<M>(instance, stringify!($get), allowed::GET, $name, valueReferences, nValueReferences, nValues)
        }

        pub unsafe fn $set<M: Model>(
            instance: fmi3Instance,
            valueReferences: *const fmi3ValueReference,
            nValueReferences: usize,
            _values: *const $type,
            nValues: usize,
        ) -> fmi3Status {
            no_variables::<M>(instance, stringify!($set), allowed::SET, $name, valueReferences, nValueReferences, nValues)
        }
    )*};
}

without_variables! {
    fmi3GetFloat32, fmi3SetFloat32, fmi3Float32, "Float32";
    fmi3GetInt8, fmi3SetInt8, fmi3Int8, "Int8";
    fmi3GetUInt8, fmi3SetUInt8, fmi3UInt8, "UInt8";
    fmi3GetInt16, fmi3SetInt16, fmi3Int16, "Int16";
    fmi3GetUInt16, fmi3SetUInt16, fmi3UInt16, "UInt16";
    fmi3GetUInt32, fmi3SetUInt32, fmi3UInt32, "UInt32";
    fmi3GetUInt64, fmi3SetUInt64, fmi3UInt64, "UInt64";
    fmi3GetBoolean, fmi3SetBoolean, fmi3Boolean, "Boolean";
    fmi3GetString, fmi3SetString, fmi3String, "String";
}

pub unsafe fn fmi3GetBinary<M: Model>(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    _valueSizes: *mut usize,
    _values: *mut fmi3Binary,
    nValues: usize,
) -> fmi3Status {
    no_variables::<M>(
        instance,
        "fmi3GetBinary",
        allowed::GET,
        "Binary",
        valueReferences,
        nValueReferences,
        nValues,
    )
}

pub unsafe fn fmi3SetBinary<M: Model>(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    _valueSizes: *const usize,
    _values: *const fmi3Binary,
    nValues: usize,
) -> fmi3Status {
    no_variables::<M>(
        instance,
        "fmi3SetBinary",
        allowed::SET,
        "Binary",
        valueReferences,
        nValueReferences,
        nValues,
    )
}

pub unsafe fn fmi3GetClock<M: Model>(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    _values: *mut fmi3Clock,
) -> fmi3Status {
    no_variables::<M>(
        instance,
        "fmi3GetClock",
        allowed::GET,
        "Clock",
        valueReferences,
        nValueReferences,
        nValueReferences,
    )
}

pub unsafe fn fmi3SetClock<M: Model>(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    _values: *const fmi3Clock,
) -> fmi3Status {
    no_variables::<M>(
        instance,
        "fmi3SetClock",
        allowed::SET,
        "Clock",
        valueReferences,
        nValueReferences,
        nValueReferences,
    )
}

// ---------------------------------------------------------------------------------------
// Variable dependencies: not provided (the model description gives them)

pub unsafe fn fmi3GetNumberOfVariableDependencies<M: Model>(
    instance: fmi3Instance,
    _valueReference: fmi3ValueReference,
    _nDependencies: *mut usize,
) -> fmi3Status {
    guarded::<M>(
        instance,
        "fmi3GetNumberOfVariableDependencies",
        allowed::ANY,
        |_| {
            unsupported("fmi3GetNumberOfVariableDependencies (the model description's ModelStructure gives the dependencies)")
        },
    )
}

pub unsafe fn fmi3GetVariableDependencies<M: Model>(
    instance: fmi3Instance,
    _dependent: fmi3ValueReference,
    _elementIndicesOfDependent: *mut usize,
    _independents: *mut fmi3ValueReference,
    _elementIndicesOfIndependents: *mut usize,
    _dependencyKinds: *mut fmi3DependencyKind,
    _nDependencies: usize,
) -> fmi3Status {
    guarded::<M>(
        instance,
        "fmi3GetVariableDependencies",
        allowed::ANY,
        |_| {
            unsupported("fmi3GetVariableDependencies (the model description's ModelStructure gives the dependencies)")
        },
    )
}

// ---------------------------------------------------------------------------------------
// The FMU state: as FMI 2.0's, under 3.0's names

pub unsafe fn fmi3GetFMUState<M: Model>(
    instance: fmi3Instance,
    FMUState: *mut fmi3FMUState,
) -> fmi3Status {
    fmi2::get_fmu_state::<M>(instance, FMUState, "fmi3GetFMUState")
}

pub unsafe fn fmi3SetFMUState<M: Model>(
    instance: fmi3Instance,
    FMUState: fmi3FMUState,
) -> fmi3Status {
    fmi2::set_fmu_state::<M>(instance, FMUState, "fmi3SetFMUState")
}

pub unsafe fn fmi3FreeFMUState<M: Model>(
    instance: fmi3Instance,
    FMUState: *mut fmi3FMUState,
) -> fmi3Status {
    fmi2::free_fmu_state::<M>(instance, FMUState, "fmi3FreeFMUState")
}

pub unsafe fn fmi3SerializedFMUStateSize<M: Model>(
    instance: fmi3Instance,
    FMUState: fmi3FMUState,
    size: *mut usize,
) -> fmi3Status {
    fmi2::serialized_fmu_state_size::<M>(instance, FMUState, size, "fmi3SerializedFMUStateSize")
}

pub unsafe fn fmi3SerializeFMUState<M: Model>(
    instance: fmi3Instance,
    FMUState: fmi3FMUState,
    serializedState: *mut fmi3Byte,
    size: usize,
) -> fmi3Status {
    fmi2::serialize_fmu_state::<M>(
        instance,
        FMUState,
        serializedState as *mut c_char,
        size,
        "fmi3SerializeFMUState",
    )
}

pub unsafe fn fmi3DeserializeFMUState<M: Model>(
    instance: fmi3Instance,
    serializedState: *const fmi3Byte,
    size: usize,
    FMUState: *mut fmi3FMUState,
) -> fmi3Status {
    fmi2::deserialize_fmu_state::<M>(
        instance,
        serializedState as *const c_char,
        size,
        FMUState,
        "fmi3DeserializeFMUState",
    )
}

// ---------------------------------------------------------------------------------------
// Co-Simulation

pub unsafe fn fmi3DoStep<M: Model>(
    instance: fmi3Instance,
    currentCommunicationPoint: fmi3Float64,
    communicationStepSize: fmi3Float64,
    _noSetFMUStatePriorToCurrentPoint: fmi3Boolean,
    eventHandlingNeeded: *mut fmi3Boolean,
    terminateSimulation: *mut fmi3Boolean,
    earlyReturn: *mut fmi3Boolean,
    lastSuccessfulTime: *mut fmi3Float64,
) -> fmi3Status {
    guarded::<M>(instance, "fmi3DoStep", allowed::STEPPING, |instance| {
        for (slot, name) in [
            (eventHandlingNeeded, "eventHandlingNeeded"),
            (terminateSimulation, "terminateSimulation"),
            (earlyReturn, "earlyReturn"),
        ] {
            if slot.is_null() {
                return Err(CallError(format!("{name} is NULL")));
            }
        }
        if lastSuccessfulTime.is_null() {
            return Err(CallError("lastSuccessfulTime is NULL".into()));
        }
        let outcome = instance.do_step(currentCommunicationPoint, communicationStepSize);
        // SAFETY: the importer's output slots, checked above.
        unsafe {
            *eventHandlingNeeded = false;
            *terminateSimulation = false;
            *earlyReturn = false;
            *lastSuccessfulTime = instance.time();
        }
        outcome
    })
}

pub unsafe fn fmi3EnterStepMode<M: Model>(instance: fmi3Instance) -> fmi3Status {
    guarded::<M>(instance, "fmi3EnterStepMode", allowed::ANY, |_| {
        unsupported("fmi3EnterStepMode (hasEventMode is false: the FMU is in Step Mode after fmi3ExitInitializationMode)")
    })
}

pub unsafe fn fmi3GetOutputDerivatives<M: Model>(
    instance: fmi3Instance,
    _valueReferences: *const fmi3ValueReference,
    _nValueReferences: usize,
    _orders: *const fmi3Int32,
    _values: *mut fmi3Float64,
    _nValues: usize,
) -> fmi3Status {
    guarded::<M>(instance, "fmi3GetOutputDerivatives", allowed::ANY, |_| {
        unsupported("fmi3GetOutputDerivatives (maxOutputDerivativeOrder is 0)")
    })
}

/// Functions of features this FMU does not provide: each is refused with the reason.
macro_rules! refused {
    ($($name:ident ( $($argument:ident : $type:ty),* ) $reason:literal;)*) => {$(
        pub unsafe fn $name<M: Model>(instance: fmi3Instance, $($argument: $type),*) -> fmi3Status {
            $(let _ = $argument;)*
            guarded::<M>(instance, stringify!($name), allowed::ANY, |_| {
                unsupported(concat!(stringify!($name), " (", $reason, ")"))
            })
        }
    )*};
}

refused! {
    fmi3GetDirectionalDerivative(
        unknowns: *const fmi3ValueReference, nUnknowns: usize,
        knowns: *const fmi3ValueReference, nKnowns: usize,
        seed: *const fmi3Float64, nSeed: usize,
        sensitivity: *mut fmi3Float64, nSensitivity: usize
    ) "providesDirectionalDerivatives is false";
    fmi3GetAdjointDerivative(
        unknowns: *const fmi3ValueReference, nUnknowns: usize,
        knowns: *const fmi3ValueReference, nKnowns: usize,
        seed: *const fmi3Float64, nSeed: usize,
        sensitivity: *mut fmi3Float64, nSensitivity: usize
    ) "providesAdjointDerivatives is false";
    fmi3EnterConfigurationMode() "this FMU has no structural parameters";
    fmi3ExitConfigurationMode() "this FMU has no structural parameters";
    fmi3GetIntervalDecimal(
        valueReferences: *const fmi3ValueReference, nValueReferences: usize,
        intervals: *mut fmi3Float64, qualifiers: *mut fmi3IntervalQualifier
    ) "this FMU has no clocks";
    fmi3GetIntervalFraction(
        valueReferences: *const fmi3ValueReference, nValueReferences: usize,
        counters: *mut fmi3UInt64, resolutions: *mut fmi3UInt64,
        qualifiers: *mut fmi3IntervalQualifier
    ) "this FMU has no clocks";
    fmi3GetShiftDecimal(
        valueReferences: *const fmi3ValueReference, nValueReferences: usize,
        shifts: *mut fmi3Float64
    ) "this FMU has no clocks";
    fmi3GetShiftFraction(
        valueReferences: *const fmi3ValueReference, nValueReferences: usize,
        counters: *mut fmi3UInt64, resolutions: *mut fmi3UInt64
    ) "this FMU has no clocks";
    fmi3SetIntervalDecimal(
        valueReferences: *const fmi3ValueReference, nValueReferences: usize,
        intervals: *const fmi3Float64
    ) "this FMU has no clocks";
    fmi3SetIntervalFraction(
        valueReferences: *const fmi3ValueReference, nValueReferences: usize,
        counters: *const fmi3UInt64, resolutions: *const fmi3UInt64
    ) "this FMU has no clocks";
    fmi3SetShiftDecimal(
        valueReferences: *const fmi3ValueReference, nValueReferences: usize,
        shifts: *const fmi3Float64
    ) "this FMU has no clocks";
    fmi3SetShiftFraction(
        valueReferences: *const fmi3ValueReference, nValueReferences: usize,
        counters: *const fmi3UInt64, resolutions: *const fmi3UInt64
    ) "this FMU has no clocks";
    fmi3EvaluateDiscreteStates() "hasEventMode is false";
    fmi3UpdateDiscreteStates(
        discreteStatesNeedUpdate: *mut fmi3Boolean, terminateSimulation: *mut fmi3Boolean,
        nominalsOfContinuousStatesChanged: *mut fmi3Boolean,
        valuesOfContinuousStatesChanged: *mut fmi3Boolean,
        nextEventTimeDefined: *mut fmi3Boolean, nextEventTime: *mut fmi3Float64
    ) "hasEventMode is false";
    fmi3EnterEventMode() "hasEventMode is false";
    fmi3EnterContinuousTimeMode() "Model Exchange is not provided";
    fmi3CompletedIntegratorStep(
        noSetFMUStatePriorToCurrentPoint: fmi3Boolean, enterEventMode: *mut fmi3Boolean,
        terminateSimulation: *mut fmi3Boolean
    ) "Model Exchange is not provided";
    fmi3SetTime(time: fmi3Float64) "Model Exchange is not provided";
    fmi3SetContinuousStates(continuousStates: *const fmi3Float64, nContinuousStates: usize)
        "Model Exchange is not provided";
    fmi3GetContinuousStateDerivatives(derivatives: *mut fmi3Float64, nContinuousStates: usize)
        "Model Exchange is not provided";
    fmi3GetEventIndicators(eventIndicators: *mut fmi3Float64, nEventIndicators: usize)
        "Model Exchange is not provided";
    fmi3GetContinuousStates(continuousStates: *mut fmi3Float64, nContinuousStates: usize)
        "Model Exchange is not provided";
    fmi3GetNominalsOfContinuousStates(nominals: *mut fmi3Float64, nContinuousStates: usize)
        "Model Exchange is not provided";
    fmi3GetNumberOfEventIndicators(nEventIndicators: *mut usize) "Model Exchange is not provided";
    fmi3GetNumberOfContinuousStates(nContinuousStates: *mut usize) "Model Exchange is not provided";
    fmi3ActivateModelPartition(clockReference: fmi3ValueReference, activationTime: fmi3Float64)
        "Scheduled Execution is not provided";
}
