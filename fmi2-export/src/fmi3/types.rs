//! The C types of FMI 3.0's `fmi3PlatformTypes.h` and `fmi3FunctionTypes.h` that the
//! Co-Simulation interface uses, checked against the standard's headers in the tests.

#![allow(non_camel_case_types, non_upper_case_globals, non_snake_case)]

use std::os::raw::{c_char, c_uint, c_void};

pub type fmi3Instance = *mut c_void;
pub type fmi3InstanceEnvironment = *mut c_void;
pub type fmi3FMUState = *mut c_void;
pub type fmi3ValueReference = u32;
pub type fmi3Float32 = f32;
pub type fmi3Float64 = f64;
pub type fmi3Int8 = i8;
pub type fmi3UInt8 = u8;
pub type fmi3Int16 = i16;
pub type fmi3UInt16 = u16;
pub type fmi3Int32 = i32;
pub type fmi3UInt32 = u32;
pub type fmi3Int64 = i64;
pub type fmi3UInt64 = u64;
/// C99's `bool`.
pub type fmi3Boolean = bool;
pub type fmi3Char = c_char;
pub type fmi3String = *const fmi3Char;
pub type fmi3Byte = u8;
pub type fmi3Binary = *const fmi3Byte;
/// C99's `bool`: a clock ticks or not.
pub type fmi3Clock = bool;

pub type fmi3Status = c_uint;
pub const fmi3Status_fmi3OK: fmi3Status = 0;
pub const fmi3Status_fmi3Warning: fmi3Status = 1;
pub const fmi3Status_fmi3Discard: fmi3Status = 2;
pub const fmi3Status_fmi3Error: fmi3Status = 3;
pub const fmi3Status_fmi3Fatal: fmi3Status = 4;

pub type fmi3DependencyKind = c_uint;
pub type fmi3IntervalQualifier = c_uint;

pub type fmi3LogMessageCallback = Option<
    unsafe extern "C" fn(
        instanceEnvironment: fmi3InstanceEnvironment,
        status: fmi3Status,
        category: fmi3String,
        message: fmi3String,
    ),
>;
pub type fmi3IntermediateUpdateCallback = Option<
    unsafe extern "C" fn(
        instanceEnvironment: fmi3InstanceEnvironment,
        intermediateUpdateTime: fmi3Float64,
        intermediateVariableSetRequested: fmi3Boolean,
        intermediateVariableGetAllowed: fmi3Boolean,
        intermediateStepFinished: fmi3Boolean,
        canReturnEarly: fmi3Boolean,
        earlyReturnRequested: *mut fmi3Boolean,
        earlyReturnTime: *mut fmi3Float64,
    ),
>;
pub type fmi3ClockUpdateCallback =
    Option<unsafe extern "C" fn(instanceEnvironment: fmi3InstanceEnvironment)>;
pub type fmi3LockPreemptionCallback = Option<unsafe extern "C" fn()>;
pub type fmi3UnlockPreemptionCallback = Option<unsafe extern "C" fn()>;

#[cfg(test)]
mod tests {
    use fmi_sys::fmi3 as bindings;
    use std::mem::{align_of, size_of};

    #[test]
    fn the_types_are_those_of_the_standard_headers() {
        assert_eq!(super::fmi3Status_fmi3OK, bindings::fmi3Status_fmi3OK);
        assert_eq!(
            super::fmi3Status_fmi3Warning,
            bindings::fmi3Status_fmi3Warning
        );
        assert_eq!(
            super::fmi3Status_fmi3Discard,
            bindings::fmi3Status_fmi3Discard
        );
        assert_eq!(super::fmi3Status_fmi3Error, bindings::fmi3Status_fmi3Error);
        assert_eq!(super::fmi3Status_fmi3Fatal, bindings::fmi3Status_fmi3Fatal);
        macro_rules! same_layout {
            ($($name:ident),*) => {$(
                assert_eq!(size_of::<super::$name>(), size_of::<bindings::$name>(), stringify!($name));
                assert_eq!(align_of::<super::$name>(), align_of::<bindings::$name>(), stringify!($name));
            )*};
        }
        same_layout!(
            fmi3Instance,
            fmi3InstanceEnvironment,
            fmi3FMUState,
            fmi3ValueReference,
            fmi3Float32,
            fmi3Float64,
            fmi3Int8,
            fmi3UInt8,
            fmi3Int16,
            fmi3UInt16,
            fmi3Int32,
            fmi3UInt32,
            fmi3Int64,
            fmi3UInt64,
            fmi3Boolean,
            fmi3Char,
            fmi3String,
            fmi3Byte,
            fmi3Binary,
            fmi3Clock,
            fmi3Status,
            fmi3DependencyKind,
            fmi3IntervalQualifier,
            fmi3LogMessageCallback,
            fmi3IntermediateUpdateCallback
        );
    }
}
