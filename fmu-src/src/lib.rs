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
fmi2_export::export_fmi3!(crate::fmu::SeatFmu);

/// The names of the exported FMI 3.0 functions, for the tests.
pub use fmi2_export::fmi3::export_macro::EXPORTED_FUNCTIONS as EXPORTED_FMI3_FUNCTIONS;
/// The names of the exported functions, for the tests.
pub use fmi2_export::functions::EXPORTED_FUNCTIONS;

/// Each FMI 3.0 export against the header's function type: a signature drift is a compile
/// error.
#[cfg(test)]
#[allow(unused_imports)]
mod fmi3_signature_checks {
    use super::*;
    const _: fmi_sys::fmi3::fmi3GetVersionTYPE = Some(fmi3_exports::fmi3GetVersion);
    const _: fmi_sys::fmi3::fmi3SetDebugLoggingTYPE = Some(fmi3_exports::fmi3SetDebugLogging);
    const _: fmi_sys::fmi3::fmi3InstantiateCoSimulationTYPE =
        Some(fmi3_exports::fmi3InstantiateCoSimulation);
    const _: fmi_sys::fmi3::fmi3InstantiateModelExchangeTYPE =
        Some(fmi3_exports::fmi3InstantiateModelExchange);
    const _: fmi_sys::fmi3::fmi3InstantiateScheduledExecutionTYPE =
        Some(fmi3_exports::fmi3InstantiateScheduledExecution);
    const _: fmi_sys::fmi3::fmi3FreeInstanceTYPE = Some(fmi3_exports::fmi3FreeInstance);
    const _: fmi_sys::fmi3::fmi3EnterInitializationModeTYPE =
        Some(fmi3_exports::fmi3EnterInitializationMode);
    const _: fmi_sys::fmi3::fmi3ExitInitializationModeTYPE =
        Some(fmi3_exports::fmi3ExitInitializationMode);
    const _: fmi_sys::fmi3::fmi3TerminateTYPE = Some(fmi3_exports::fmi3Terminate);
    const _: fmi_sys::fmi3::fmi3ResetTYPE = Some(fmi3_exports::fmi3Reset);
    const _: fmi_sys::fmi3::fmi3GetFloat64TYPE = Some(fmi3_exports::fmi3GetFloat64);
    const _: fmi_sys::fmi3::fmi3SetFloat64TYPE = Some(fmi3_exports::fmi3SetFloat64);
    const _: fmi_sys::fmi3::fmi3GetInt32TYPE = Some(fmi3_exports::fmi3GetInt32);
    const _: fmi_sys::fmi3::fmi3SetInt32TYPE = Some(fmi3_exports::fmi3SetInt32);
    const _: fmi_sys::fmi3::fmi3GetInt64TYPE = Some(fmi3_exports::fmi3GetInt64);
    const _: fmi_sys::fmi3::fmi3SetInt64TYPE = Some(fmi3_exports::fmi3SetInt64);
    const _: fmi_sys::fmi3::fmi3GetBinaryTYPE = Some(fmi3_exports::fmi3GetBinary);
    const _: fmi_sys::fmi3::fmi3SetBinaryTYPE = Some(fmi3_exports::fmi3SetBinary);
    const _: fmi_sys::fmi3::fmi3GetClockTYPE = Some(fmi3_exports::fmi3GetClock);
    const _: fmi_sys::fmi3::fmi3SetClockTYPE = Some(fmi3_exports::fmi3SetClock);
    const _: fmi_sys::fmi3::fmi3GetNumberOfVariableDependenciesTYPE =
        Some(fmi3_exports::fmi3GetNumberOfVariableDependencies);
    const _: fmi_sys::fmi3::fmi3GetVariableDependenciesTYPE =
        Some(fmi3_exports::fmi3GetVariableDependencies);
    const _: fmi_sys::fmi3::fmi3GetFMUStateTYPE = Some(fmi3_exports::fmi3GetFMUState);
    const _: fmi_sys::fmi3::fmi3SetFMUStateTYPE = Some(fmi3_exports::fmi3SetFMUState);
    const _: fmi_sys::fmi3::fmi3FreeFMUStateTYPE = Some(fmi3_exports::fmi3FreeFMUState);
    const _: fmi_sys::fmi3::fmi3SerializedFMUStateSizeTYPE =
        Some(fmi3_exports::fmi3SerializedFMUStateSize);
    const _: fmi_sys::fmi3::fmi3SerializeFMUStateTYPE = Some(fmi3_exports::fmi3SerializeFMUState);
    const _: fmi_sys::fmi3::fmi3DeserializeFMUStateTYPE =
        Some(fmi3_exports::fmi3DeserializeFMUState);
    const _: fmi_sys::fmi3::fmi3DoStepTYPE = Some(fmi3_exports::fmi3DoStep);
    const _: fmi_sys::fmi3::fmi3EnterStepModeTYPE = Some(fmi3_exports::fmi3EnterStepMode);
    const _: fmi_sys::fmi3::fmi3GetOutputDerivativesTYPE =
        Some(fmi3_exports::fmi3GetOutputDerivatives);
    const _: fmi_sys::fmi3::fmi3GetFloat32TYPE = Some(fmi3_exports::fmi3GetFloat32);
    const _: fmi_sys::fmi3::fmi3SetFloat32TYPE = Some(fmi3_exports::fmi3SetFloat32);
    const _: fmi_sys::fmi3::fmi3GetInt8TYPE = Some(fmi3_exports::fmi3GetInt8);
    const _: fmi_sys::fmi3::fmi3SetInt8TYPE = Some(fmi3_exports::fmi3SetInt8);
    const _: fmi_sys::fmi3::fmi3GetUInt8TYPE = Some(fmi3_exports::fmi3GetUInt8);
    const _: fmi_sys::fmi3::fmi3SetUInt8TYPE = Some(fmi3_exports::fmi3SetUInt8);
    const _: fmi_sys::fmi3::fmi3GetInt16TYPE = Some(fmi3_exports::fmi3GetInt16);
    const _: fmi_sys::fmi3::fmi3SetInt16TYPE = Some(fmi3_exports::fmi3SetInt16);
    const _: fmi_sys::fmi3::fmi3GetUInt16TYPE = Some(fmi3_exports::fmi3GetUInt16);
    const _: fmi_sys::fmi3::fmi3SetUInt16TYPE = Some(fmi3_exports::fmi3SetUInt16);
    const _: fmi_sys::fmi3::fmi3GetUInt32TYPE = Some(fmi3_exports::fmi3GetUInt32);
    const _: fmi_sys::fmi3::fmi3SetUInt32TYPE = Some(fmi3_exports::fmi3SetUInt32);
    const _: fmi_sys::fmi3::fmi3GetUInt64TYPE = Some(fmi3_exports::fmi3GetUInt64);
    const _: fmi_sys::fmi3::fmi3SetUInt64TYPE = Some(fmi3_exports::fmi3SetUInt64);
    const _: fmi_sys::fmi3::fmi3GetBooleanTYPE = Some(fmi3_exports::fmi3GetBoolean);
    const _: fmi_sys::fmi3::fmi3SetBooleanTYPE = Some(fmi3_exports::fmi3SetBoolean);
    const _: fmi_sys::fmi3::fmi3GetStringTYPE = Some(fmi3_exports::fmi3GetString);
    const _: fmi_sys::fmi3::fmi3SetStringTYPE = Some(fmi3_exports::fmi3SetString);
    const _: fmi_sys::fmi3::fmi3GetDirectionalDerivativeTYPE =
        Some(fmi3_exports::fmi3GetDirectionalDerivative);
    const _: fmi_sys::fmi3::fmi3GetAdjointDerivativeTYPE =
        Some(fmi3_exports::fmi3GetAdjointDerivative);
    const _: fmi_sys::fmi3::fmi3EnterConfigurationModeTYPE =
        Some(fmi3_exports::fmi3EnterConfigurationMode);
    const _: fmi_sys::fmi3::fmi3ExitConfigurationModeTYPE =
        Some(fmi3_exports::fmi3ExitConfigurationMode);
    const _: fmi_sys::fmi3::fmi3GetIntervalDecimalTYPE = Some(fmi3_exports::fmi3GetIntervalDecimal);
    const _: fmi_sys::fmi3::fmi3GetIntervalFractionTYPE =
        Some(fmi3_exports::fmi3GetIntervalFraction);
    const _: fmi_sys::fmi3::fmi3GetShiftDecimalTYPE = Some(fmi3_exports::fmi3GetShiftDecimal);
    const _: fmi_sys::fmi3::fmi3GetShiftFractionTYPE = Some(fmi3_exports::fmi3GetShiftFraction);
    const _: fmi_sys::fmi3::fmi3SetIntervalDecimalTYPE = Some(fmi3_exports::fmi3SetIntervalDecimal);
    const _: fmi_sys::fmi3::fmi3SetIntervalFractionTYPE =
        Some(fmi3_exports::fmi3SetIntervalFraction);
    const _: fmi_sys::fmi3::fmi3SetShiftDecimalTYPE = Some(fmi3_exports::fmi3SetShiftDecimal);
    const _: fmi_sys::fmi3::fmi3SetShiftFractionTYPE = Some(fmi3_exports::fmi3SetShiftFraction);
    const _: fmi_sys::fmi3::fmi3EvaluateDiscreteStatesTYPE =
        Some(fmi3_exports::fmi3EvaluateDiscreteStates);
    const _: fmi_sys::fmi3::fmi3UpdateDiscreteStatesTYPE =
        Some(fmi3_exports::fmi3UpdateDiscreteStates);
    const _: fmi_sys::fmi3::fmi3EnterEventModeTYPE = Some(fmi3_exports::fmi3EnterEventMode);
    const _: fmi_sys::fmi3::fmi3EnterContinuousTimeModeTYPE =
        Some(fmi3_exports::fmi3EnterContinuousTimeMode);
    const _: fmi_sys::fmi3::fmi3CompletedIntegratorStepTYPE =
        Some(fmi3_exports::fmi3CompletedIntegratorStep);
    const _: fmi_sys::fmi3::fmi3SetTimeTYPE = Some(fmi3_exports::fmi3SetTime);
    const _: fmi_sys::fmi3::fmi3SetContinuousStatesTYPE =
        Some(fmi3_exports::fmi3SetContinuousStates);
    const _: fmi_sys::fmi3::fmi3GetContinuousStateDerivativesTYPE =
        Some(fmi3_exports::fmi3GetContinuousStateDerivatives);
    const _: fmi_sys::fmi3::fmi3GetEventIndicatorsTYPE = Some(fmi3_exports::fmi3GetEventIndicators);
    const _: fmi_sys::fmi3::fmi3GetContinuousStatesTYPE =
        Some(fmi3_exports::fmi3GetContinuousStates);
    const _: fmi_sys::fmi3::fmi3GetNominalsOfContinuousStatesTYPE =
        Some(fmi3_exports::fmi3GetNominalsOfContinuousStates);
    const _: fmi_sys::fmi3::fmi3GetNumberOfEventIndicatorsTYPE =
        Some(fmi3_exports::fmi3GetNumberOfEventIndicators);
    const _: fmi_sys::fmi3::fmi3GetNumberOfContinuousStatesTYPE =
        Some(fmi3_exports::fmi3GetNumberOfContinuousStates);
    const _: fmi_sys::fmi3::fmi3ActivateModelPartitionTYPE =
        Some(fmi3_exports::fmi3ActivateModelPartition);
}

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
