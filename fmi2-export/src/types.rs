//! The C types of the FMI 2.0 interface (`fmi2TypesPlatform.h`, `fmi2FunctionTypes.h` of the
//! standard), named as the standard names them.
//!
//! An FMU could take them from fmi-sys's bindings, as the harness does; but fmi-sys also
//! defines an unmangled `callback_log` (a helper of its importer-side logger), which a
//! `cdylib` linking it exports beside the 34 `fmi2*` functions. The FMU declares the types
//! itself and exports nothing else; a test checks them against fmi-sys's bindings, field by
//! field and value by value.
#![allow(non_camel_case_types, non_upper_case_globals, non_snake_case)]

use std::os::raw::{c_char, c_int, c_uint, c_void};

pub type fmi2Component = *mut c_void;
pub type fmi2ComponentEnvironment = *mut c_void;
pub type fmi2FMUstate = *mut c_void;
pub type fmi2ValueReference = c_uint;
pub type fmi2Real = f64;
pub type fmi2Integer = c_int;
pub type fmi2Boolean = c_int;
pub type fmi2Char = c_char;
pub type fmi2String = *const fmi2Char;
pub type fmi2Byte = c_char;

pub type fmi2Status = c_uint;
pub const fmi2Status_fmi2OK: fmi2Status = 0;
pub const fmi2Status_fmi2Warning: fmi2Status = 1;
pub const fmi2Status_fmi2Discard: fmi2Status = 2;
pub const fmi2Status_fmi2Error: fmi2Status = 3;
pub const fmi2Status_fmi2Fatal: fmi2Status = 4;
pub const fmi2Status_fmi2Pending: fmi2Status = 5;

pub type fmi2Type = c_uint;
pub const fmi2Type_fmi2ModelExchange: fmi2Type = 0;
pub const fmi2Type_fmi2CoSimulation: fmi2Type = 1;

pub type fmi2StatusKind = c_uint;
pub const fmi2StatusKind_fmi2DoStepStatus: fmi2StatusKind = 0;
pub const fmi2StatusKind_fmi2PendingStatus: fmi2StatusKind = 1;
pub const fmi2StatusKind_fmi2LastSuccessfulTime: fmi2StatusKind = 2;
pub const fmi2StatusKind_fmi2Terminated: fmi2StatusKind = 3;

pub type fmi2CallbackLogger = Option<
    unsafe extern "C" fn(
        componentEnvironment: fmi2ComponentEnvironment,
        instanceName: fmi2String,
        status: fmi2Status,
        category: fmi2String,
        message: fmi2String,
        ...
    ),
>;
pub type fmi2CallbackAllocateMemory =
    Option<unsafe extern "C" fn(nobj: usize, size: usize) -> *mut c_void>;
pub type fmi2CallbackFreeMemory = Option<unsafe extern "C" fn(obj: *mut c_void)>;
pub type fmi2StepFinished = Option<
    unsafe extern "C" fn(componentEnvironment: fmi2ComponentEnvironment, status: fmi2Status),
>;

#[repr(C)]
#[derive(Debug, Copy, Clone)]
pub struct fmi2CallbackFunctions {
    pub logger: fmi2CallbackLogger,
    pub allocateMemory: fmi2CallbackAllocateMemory,
    pub freeMemory: fmi2CallbackFreeMemory,
    pub stepFinished: fmi2StepFinished,
    pub componentEnvironment: fmi2ComponentEnvironment,
}

#[cfg(test)]
mod tests {
    use fmi_sys::fmi2 as bindings;
    use std::mem::{align_of, offset_of, size_of};

    #[test]
    fn the_types_are_those_of_the_standard_headers() {
        assert_eq!(super::fmi2Status_fmi2OK, bindings::fmi2Status_fmi2OK);
        assert_eq!(
            super::fmi2Status_fmi2Warning,
            bindings::fmi2Status_fmi2Warning
        );
        assert_eq!(
            super::fmi2Status_fmi2Discard,
            bindings::fmi2Status_fmi2Discard
        );
        assert_eq!(super::fmi2Status_fmi2Error, bindings::fmi2Status_fmi2Error);
        assert_eq!(super::fmi2Status_fmi2Fatal, bindings::fmi2Status_fmi2Fatal);
        assert_eq!(
            super::fmi2Status_fmi2Pending,
            bindings::fmi2Status_fmi2Pending
        );
        assert_eq!(
            super::fmi2Type_fmi2CoSimulation,
            bindings::fmi2Type_fmi2CoSimulation
        );
        assert_eq!(
            super::fmi2Type_fmi2ModelExchange,
            bindings::fmi2Type_fmi2ModelExchange
        );
        assert_eq!(
            super::fmi2StatusKind_fmi2DoStepStatus,
            bindings::fmi2StatusKind_fmi2DoStepStatus
        );
        assert_eq!(
            super::fmi2StatusKind_fmi2PendingStatus,
            bindings::fmi2StatusKind_fmi2PendingStatus
        );
        assert_eq!(
            super::fmi2StatusKind_fmi2LastSuccessfulTime,
            bindings::fmi2StatusKind_fmi2LastSuccessfulTime
        );
        assert_eq!(
            super::fmi2StatusKind_fmi2Terminated,
            bindings::fmi2StatusKind_fmi2Terminated
        );
        macro_rules! same_layout {
            ($($name:ident),*) => {$(
                assert_eq!(size_of::<super::$name>(), size_of::<bindings::$name>(), stringify!($name));
                assert_eq!(align_of::<super::$name>(), align_of::<bindings::$name>(), stringify!($name));
            )*};
        }
        same_layout!(
            fmi2Component,
            fmi2ComponentEnvironment,
            fmi2FMUstate,
            fmi2ValueReference,
            fmi2Real,
            fmi2Integer,
            fmi2Boolean,
            fmi2Char,
            fmi2String,
            fmi2Byte,
            fmi2Status,
            fmi2Type,
            fmi2StatusKind,
            fmi2CallbackLogger,
            fmi2CallbackAllocateMemory,
            fmi2CallbackFreeMemory,
            fmi2StepFinished,
            fmi2CallbackFunctions
        );
        macro_rules! same_offsets {
            ($($field:ident),*) => {$(
                assert_eq!(
                    offset_of!(super::fmi2CallbackFunctions, $field),
                    offset_of!(bindings::fmi2CallbackFunctions, $field),
                    stringify!($field)
                );
            )*};
        }
        same_offsets!(
            logger,
            allocateMemory,
            freeMemory,
            stepFinished,
            componentEnvironment
        );
    }
}
