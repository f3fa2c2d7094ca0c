//! Semi-active control of a seat damper as an FMI 2.0 Co-Simulation FMU: from the seat's
//! velocity and the velocity of the damper's lower end (the frame at the seat mounting), a
//! damping coefficient command within the damper's range.
//!
//! - [`laws`]: the control laws, with no FMI in them;
//! - [`variables`]: the variable table;
//! - [`fmu`]: the laws as a [`fmi2_export::Model`]; the export layer gives the C boundary
//!   and the model description.

pub mod fmu;
pub mod laws;
pub mod variables;

/// The FMI model identifier: the name of the shared library inside the `.fmu`.
pub const MODEL_IDENTIFIER: &str = "SeatController";

fmi2_export::export_fmi2!(crate::fmu::SeatController);
fmi2_export::export_fmi3!(crate::fmu::SeatController);

/// The model description as text.
pub fn model_description() -> String {
    fmi2_export::description::generate::<fmu::SeatController>()
}

/// FMI 3.0's model description as text.
pub fn model_description_fmi3() -> String {
    fmi2_export::fmi3::description::generate::<fmu::SeatController>()
}

/// The GUID `fmi2Instantiate` requires (and FMI 3.0's instantiation token).
pub fn guid() -> &'static str {
    <fmu::SeatController as fmi2_export::Model>::guid()
}
