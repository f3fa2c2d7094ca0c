//! The seat–harvester vibration model of "Vibration Analysis at the Operator's Seat of a
//! Purple Onion Harvester" as an FMI 2.0 Co-Simulation FMU.
//!
//! - [`model`]: the physics, with no FMI calls in it; its table of parameters also gives
//!   their rows of the variable table;
//! - [`variables`]: the one table of FMI variables, from which the model description, its
//!   GUID and the get/set code are derived;
//! - [`model_description`]: `modelDescription.xml`, generated from the table;
//! - [`guid`](mod@guid): its GUID, derived from the table;
//! - [`fmu`]: the model as a [`fmi2_export::Model`]; the export layer gives the C boundary.

pub mod fmu;
pub mod guid;
pub mod model;
pub mod model_description;
pub mod variables;

pub use guid::guid;

/// The FMI model identifier: the name of the shared library inside the `.fmu`.
pub const MODEL_IDENTIFIER: &str = "SeatHarvester";
/// The model name shown by importers.
pub const MODEL_NAME: &str = "SeatHarvester";

fmi2_export::export_fmi2!(crate::fmu::SeatFmu);

/// The names of the exported functions, for the tests.
pub use fmi2_export::functions::EXPORTED_FUNCTIONS;

/// Each export against the header's function type: a signature drift is a compile error.
#[cfg(test)]
#[allow(unused_imports)]
mod signature_checks {
    use super::*;
    const _: fmi_sys::fmi2::fmi2GetTypesPlatformTYPE = Some(fmi2_exports::fmi2GetTypesPlatform);
    const _: fmi_sys::fmi2::fmi2GetVersionTYPE = Some(fmi2_exports::fmi2GetVersion);
    const _: fmi_sys::fmi2::fmi2SetDebugLoggingTYPE = Some(fmi2_exports::fmi2SetDebugLogging);
    // fmi2Instantiate takes this crate's fmi2CallbackFunctions, a struct of its own whose
    // layout `types`'s test checks against fmi-sys's.
    const _: fmi_sys::fmi2::fmi2FreeInstanceTYPE = Some(fmi2_exports::fmi2FreeInstance);
    const _: fmi_sys::fmi2::fmi2SetupExperimentTYPE = Some(fmi2_exports::fmi2SetupExperiment);
    const _: fmi_sys::fmi2::fmi2EnterInitializationModeTYPE =
        Some(fmi2_exports::fmi2EnterInitializationMode);
    const _: fmi_sys::fmi2::fmi2ExitInitializationModeTYPE =
        Some(fmi2_exports::fmi2ExitInitializationMode);
    const _: fmi_sys::fmi2::fmi2TerminateTYPE = Some(fmi2_exports::fmi2Terminate);
    const _: fmi_sys::fmi2::fmi2ResetTYPE = Some(fmi2_exports::fmi2Reset);
    const _: fmi_sys::fmi2::fmi2GetRealTYPE = Some(fmi2_exports::fmi2GetReal);
    const _: fmi_sys::fmi2::fmi2GetIntegerTYPE = Some(fmi2_exports::fmi2GetInteger);
    const _: fmi_sys::fmi2::fmi2GetBooleanTYPE = Some(fmi2_exports::fmi2GetBoolean);
    const _: fmi_sys::fmi2::fmi2GetStringTYPE = Some(fmi2_exports::fmi2GetString);
    const _: fmi_sys::fmi2::fmi2SetRealTYPE = Some(fmi2_exports::fmi2SetReal);
    const _: fmi_sys::fmi2::fmi2SetIntegerTYPE = Some(fmi2_exports::fmi2SetInteger);
    const _: fmi_sys::fmi2::fmi2SetBooleanTYPE = Some(fmi2_exports::fmi2SetBoolean);
    const _: fmi_sys::fmi2::fmi2SetStringTYPE = Some(fmi2_exports::fmi2SetString);
    const _: fmi_sys::fmi2::fmi2GetFMUstateTYPE = Some(fmi2_exports::fmi2GetFMUstate);
    const _: fmi_sys::fmi2::fmi2SetFMUstateTYPE = Some(fmi2_exports::fmi2SetFMUstate);
    const _: fmi_sys::fmi2::fmi2FreeFMUstateTYPE = Some(fmi2_exports::fmi2FreeFMUstate);
    const _: fmi_sys::fmi2::fmi2SerializedFMUstateSizeTYPE =
        Some(fmi2_exports::fmi2SerializedFMUstateSize);
    const _: fmi_sys::fmi2::fmi2SerializeFMUstateTYPE = Some(fmi2_exports::fmi2SerializeFMUstate);
    const _: fmi_sys::fmi2::fmi2DeSerializeFMUstateTYPE =
        Some(fmi2_exports::fmi2DeSerializeFMUstate);
    const _: fmi_sys::fmi2::fmi2GetDirectionalDerivativeTYPE =
        Some(fmi2_exports::fmi2GetDirectionalDerivative);
    const _: fmi_sys::fmi2::fmi2SetRealInputDerivativesTYPE =
        Some(fmi2_exports::fmi2SetRealInputDerivatives);
    const _: fmi_sys::fmi2::fmi2GetRealOutputDerivativesTYPE =
        Some(fmi2_exports::fmi2GetRealOutputDerivatives);
    const _: fmi_sys::fmi2::fmi2DoStepTYPE = Some(fmi2_exports::fmi2DoStep);
    const _: fmi_sys::fmi2::fmi2CancelStepTYPE = Some(fmi2_exports::fmi2CancelStep);
    const _: fmi_sys::fmi2::fmi2GetStatusTYPE = Some(fmi2_exports::fmi2GetStatus);
    const _: fmi_sys::fmi2::fmi2GetRealStatusTYPE = Some(fmi2_exports::fmi2GetRealStatus);
    const _: fmi_sys::fmi2::fmi2GetIntegerStatusTYPE = Some(fmi2_exports::fmi2GetIntegerStatus);
    const _: fmi_sys::fmi2::fmi2GetBooleanStatusTYPE = Some(fmi2_exports::fmi2GetBooleanStatus);
    const _: fmi_sys::fmi2::fmi2GetStringStatusTYPE = Some(fmi2_exports::fmi2GetStringStatus);
}
