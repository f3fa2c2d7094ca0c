/// Exports the 34 FMI 2.0 Co-Simulation functions under their plain names for `$model`, a
/// type implementing [`Model`](crate::model::Model). Invoke it once, in the FMU's `cdylib`.
#[macro_export]
macro_rules! export_fmi2 {
    ($model:ty) => {
        #[allow(non_snake_case, clippy::missing_safety_doc, unused_unsafe)]
        mod fmi2_exports {
            use super::*;
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetTypesPlatform() -> *const ::std::ffi::c_char {
                // SAFETY: the importer's arguments, passed on unchanged.
                unsafe { $crate::functions::fmi2GetTypesPlatform() }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetVersion() -> *const ::std::ffi::c_char {
                // SAFETY: the importer's arguments, passed on unchanged.
                unsafe { $crate::functions::fmi2GetVersion() }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetDebugLogging(
                c: $crate::types::fmi2Component,
                loggingOn: $crate::types::fmi2Boolean,
                nCategories: usize,
                categories: *const $crate::types::fmi2String,
            ) -> $crate::types::fmi2Status {
                // SAFETY: the importer's arguments, passed on unchanged.
                unsafe {
                    $crate::functions::fmi2SetDebugLogging::<$model>(
                        c,
                        loggingOn,
                        nCategories,
                        categories,
                    )
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2Instantiate(
                instanceName: $crate::types::fmi2String,
                fmuType: $crate::types::fmi2Type,
                fmuGUID: $crate::types::fmi2String,
                _fmuResourceLocation: $crate::types::fmi2String,
                functions: *const $crate::types::fmi2CallbackFunctions,
                _visible: $crate::types::fmi2Boolean,
                loggingOn: $crate::types::fmi2Boolean,
            ) -> $crate::types::fmi2Component {
                // SAFETY: the importer's arguments, passed on unchanged.
                unsafe {
                    $crate::functions::fmi2Instantiate::<$model>(
                        instanceName,
                        fmuType,
                        fmuGUID,
                        _fmuResourceLocation,
                        functions,
                        _visible,
                        loggingOn,
                    )
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2FreeInstance(c: $crate::types::fmi2Component) {
                // SAFETY: the importer's arguments, passed on unchanged.
                unsafe { $crate::functions::fmi2FreeInstance::<$model>(c) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetupExperiment(
                c: $crate::types::fmi2Component,
                _toleranceDefined: $crate::types::fmi2Boolean,
                _tolerance: $crate::types::fmi2Real,
                startTime: $crate::types::fmi2Real,
                stopTimeDefined: $crate::types::fmi2Boolean,
                stopTime: $crate::types::fmi2Real,
            ) -> $crate::types::fmi2Status {
                // SAFETY: the importer's arguments, passed on unchanged.
                unsafe {
                    $crate::functions::fmi2SetupExperiment::<$model>(
                        c,
                        _toleranceDefined,
                        _tolerance,
                        startTime,
                        stopTimeDefined,
                        stopTime,
                    )
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2EnterInitializationMode(
                c: $crate::types::fmi2Component,
            ) -> $crate::types::fmi2Status {
                // SAFETY: the importer's arguments, passed on unchanged.
                unsafe { $crate::functions::fmi2EnterInitializationMode::<$model>(c) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2ExitInitializationMode(
                c: $crate::types::fmi2Component,
            ) -> $crate::types::fmi2Status {
                // SAFETY: the importer's arguments, passed on unchanged.
                unsafe { $crate::functions::fmi2ExitInitializationMode::<$model>(c) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2Terminate(
                c: $crate::types::fmi2Component,
            ) -> $crate::types::fmi2Status {
                // SAFETY: the importer's arguments, passed on unchanged.
                unsafe { $crate::functions::fmi2Terminate::<$model>(c) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2Reset(
                c: $crate::types::fmi2Component,
            ) -> $crate::types::fmi2Status {
                // SAFETY: the importer's arguments, passed on unchanged.
                unsafe { $crate::functions::fmi2Reset::<$model>(c) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetReal(
                c: $crate::types::fmi2Component,
                vr: *const $crate::types::fmi2ValueReference,
                nvr: usize,
                value: *mut $crate::types::fmi2Real,
            ) -> $crate::types::fmi2Status {
                // SAFETY: the importer's arguments, passed on unchanged.
                unsafe { $crate::functions::fmi2GetReal::<$model>(c, vr, nvr, value) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetInteger(
                c: $crate::types::fmi2Component,
                vr: *const $crate::types::fmi2ValueReference,
                nvr: usize,
                value: *mut $crate::types::fmi2Integer,
            ) -> $crate::types::fmi2Status {
                // SAFETY: the importer's arguments, passed on unchanged.
                unsafe { $crate::functions::fmi2GetInteger::<$model>(c, vr, nvr, value) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetBoolean(
                c: $crate::types::fmi2Component,
                vr: *const $crate::types::fmi2ValueReference,
                nvr: usize,
                _value: *mut $crate::types::fmi2Boolean,
            ) -> $crate::types::fmi2Status {
                // SAFETY: the importer's arguments, passed on unchanged.
                unsafe { $crate::functions::fmi2GetBoolean::<$model>(c, vr, nvr, _value) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetString(
                c: $crate::types::fmi2Component,
                vr: *const $crate::types::fmi2ValueReference,
                nvr: usize,
                _value: *mut $crate::types::fmi2String,
            ) -> $crate::types::fmi2Status {
                // SAFETY: the importer's arguments, passed on unchanged.
                unsafe { $crate::functions::fmi2GetString::<$model>(c, vr, nvr, _value) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetReal(
                c: $crate::types::fmi2Component,
                vr: *const $crate::types::fmi2ValueReference,
                nvr: usize,
                value: *const $crate::types::fmi2Real,
            ) -> $crate::types::fmi2Status {
                // SAFETY: the importer's arguments, passed on unchanged.
                unsafe { $crate::functions::fmi2SetReal::<$model>(c, vr, nvr, value) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetInteger(
                c: $crate::types::fmi2Component,
                vr: *const $crate::types::fmi2ValueReference,
                nvr: usize,
                value: *const $crate::types::fmi2Integer,
            ) -> $crate::types::fmi2Status {
                // SAFETY: the importer's arguments, passed on unchanged.
                unsafe { $crate::functions::fmi2SetInteger::<$model>(c, vr, nvr, value) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetBoolean(
                c: $crate::types::fmi2Component,
                vr: *const $crate::types::fmi2ValueReference,
                nvr: usize,
                _value: *const $crate::types::fmi2Boolean,
            ) -> $crate::types::fmi2Status {
                // SAFETY: the importer's arguments, passed on unchanged.
                unsafe { $crate::functions::fmi2SetBoolean::<$model>(c, vr, nvr, _value) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetString(
                c: $crate::types::fmi2Component,
                vr: *const $crate::types::fmi2ValueReference,
                nvr: usize,
                _value: *const $crate::types::fmi2String,
            ) -> $crate::types::fmi2Status {
                // SAFETY: the importer's arguments, passed on unchanged.
                unsafe { $crate::functions::fmi2SetString::<$model>(c, vr, nvr, _value) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetFMUstate(
                c: $crate::types::fmi2Component,
                FMUstate: *mut $crate::types::fmi2FMUstate,
            ) -> $crate::types::fmi2Status {
                // SAFETY: the importer's arguments, passed on unchanged.
                unsafe { $crate::functions::fmi2GetFMUstate::<$model>(c, FMUstate) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetFMUstate(
                c: $crate::types::fmi2Component,
                FMUstate: $crate::types::fmi2FMUstate,
            ) -> $crate::types::fmi2Status {
                // SAFETY: the importer's arguments, passed on unchanged.
                unsafe { $crate::functions::fmi2SetFMUstate::<$model>(c, FMUstate) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2FreeFMUstate(
                c: $crate::types::fmi2Component,
                FMUstate: *mut $crate::types::fmi2FMUstate,
            ) -> $crate::types::fmi2Status {
                // SAFETY: the importer's arguments, passed on unchanged.
                unsafe { $crate::functions::fmi2FreeFMUstate::<$model>(c, FMUstate) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
                c: $crate::types::fmi2Component,
                FMUstate: $crate::types::fmi2FMUstate,
                size: *mut usize,
            ) -> $crate::types::fmi2Status {
                // SAFETY: the importer's arguments, passed on unchanged.
                unsafe {
                    $crate::functions::fmi2SerializedFMUstateSize::<$model>(c, FMUstate, size)
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SerializeFMUstate(
                c: $crate::types::fmi2Component,
                FMUstate: $crate::types::fmi2FMUstate,
                serializedState: *mut $crate::types::fmi2Byte,
                size: usize,
            ) -> $crate::types::fmi2Status {
                // SAFETY: the importer's arguments, passed on unchanged.
                unsafe {
                    $crate::functions::fmi2SerializeFMUstate::<$model>(
                        c,
                        FMUstate,
                        serializedState,
                        size,
                    )
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
                c: $crate::types::fmi2Component,
                serializedState: *const $crate::types::fmi2Byte,
                size: usize,
                FMUstate: *mut $crate::types::fmi2FMUstate,
            ) -> $crate::types::fmi2Status {
                // SAFETY: the importer's arguments, passed on unchanged.
                unsafe {
                    $crate::functions::fmi2DeSerializeFMUstate::<$model>(
                        c,
                        serializedState,
                        size,
                        FMUstate,
                    )
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
                c: $crate::types::fmi2Component,
                _vUnknown_ref: *const $crate::types::fmi2ValueReference,
                _nUnknown: usize,
                _vKnown_ref: *const $crate::types::fmi2ValueReference,
                _nKnown: usize,
                _dvKnown: *const $crate::types::fmi2Real,
                _dvUnknown: *mut $crate::types::fmi2Real,
            ) -> $crate::types::fmi2Status {
                // SAFETY: the importer's arguments, passed on unchanged.
                unsafe {
                    $crate::functions::fmi2GetDirectionalDerivative::<$model>(
                        c,
                        _vUnknown_ref,
                        _nUnknown,
                        _vKnown_ref,
                        _nKnown,
                        _dvKnown,
                        _dvUnknown,
                    )
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
                c: $crate::types::fmi2Component,
                _vr: *const $crate::types::fmi2ValueReference,
                _nvr: usize,
                _order: *const $crate::types::fmi2Integer,
                _value: *const $crate::types::fmi2Real,
            ) -> $crate::types::fmi2Status {
                // SAFETY: the importer's arguments, passed on unchanged.
                unsafe {
                    $crate::functions::fmi2SetRealInputDerivatives::<$model>(
                        c, _vr, _nvr, _order, _value,
                    )
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
                c: $crate::types::fmi2Component,
                _vr: *const $crate::types::fmi2ValueReference,
                _nvr: usize,
                _order: *const $crate::types::fmi2Integer,
                _value: *mut $crate::types::fmi2Real,
            ) -> $crate::types::fmi2Status {
                // SAFETY: the importer's arguments, passed on unchanged.
                unsafe {
                    $crate::functions::fmi2GetRealOutputDerivatives::<$model>(
                        c, _vr, _nvr, _order, _value,
                    )
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2DoStep(
                c: $crate::types::fmi2Component,
                currentCommunicationPoint: $crate::types::fmi2Real,
                communicationStepSize: $crate::types::fmi2Real,
                _noSetFMUStatePriorToCurrentPoint: $crate::types::fmi2Boolean,
            ) -> $crate::types::fmi2Status {
                // SAFETY: the importer's arguments, passed on unchanged.
                unsafe {
                    $crate::functions::fmi2DoStep::<$model>(
                        c,
                        currentCommunicationPoint,
                        communicationStepSize,
                        _noSetFMUStatePriorToCurrentPoint,
                    )
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2CancelStep(
                c: $crate::types::fmi2Component,
            ) -> $crate::types::fmi2Status {
                // SAFETY: the importer's arguments, passed on unchanged.
                unsafe { $crate::functions::fmi2CancelStep::<$model>(c) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetStatus(
                c: $crate::types::fmi2Component,
                s: $crate::types::fmi2StatusKind,
                value: *mut $crate::types::fmi2Status,
            ) -> $crate::types::fmi2Status {
                // SAFETY: the importer's arguments, passed on unchanged.
                unsafe { $crate::functions::fmi2GetStatus::<$model>(c, s, value) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetRealStatus(
                c: $crate::types::fmi2Component,
                s: $crate::types::fmi2StatusKind,
                value: *mut $crate::types::fmi2Real,
            ) -> $crate::types::fmi2Status {
                // SAFETY: the importer's arguments, passed on unchanged.
                unsafe { $crate::functions::fmi2GetRealStatus::<$model>(c, s, value) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetIntegerStatus(
                c: $crate::types::fmi2Component,
                s: $crate::types::fmi2StatusKind,
                _value: *mut $crate::types::fmi2Integer,
            ) -> $crate::types::fmi2Status {
                // SAFETY: the importer's arguments, passed on unchanged.
                unsafe { $crate::functions::fmi2GetIntegerStatus::<$model>(c, s, _value) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetBooleanStatus(
                c: $crate::types::fmi2Component,
                s: $crate::types::fmi2StatusKind,
                value: *mut $crate::types::fmi2Boolean,
            ) -> $crate::types::fmi2Status {
                // SAFETY: the importer's arguments, passed on unchanged.
                unsafe { $crate::functions::fmi2GetBooleanStatus::<$model>(c, s, value) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetStringStatus(
                c: $crate::types::fmi2Component,
                s: $crate::types::fmi2StatusKind,
                _value: *mut $crate::types::fmi2String,
            ) -> $crate::types::fmi2Status {
                // SAFETY: the importer's arguments, passed on unchanged.
                unsafe { $crate::functions::fmi2GetStringStatus::<$model>(c, s, _value) }
            }
        }
    };
}
