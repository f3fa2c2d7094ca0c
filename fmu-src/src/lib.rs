//! The seat–harvester vibration model of "Vibration Analysis at the Operator's Seat of a
//! Purple Onion Harvester" as an FMI 2.0 Co-Simulation FMU.
//!
//! - [`model`]: the physics, with no FMI calls in it; its table of parameters also gives
//!   their rows of the variable table;
//! - [`variables`]: the one table of FMI variables, from which the model description, its
//!   GUID and the get/set code are derived;
//! - [`model_description`]: `modelDescription.xml`, generated from the table;
//! - [`guid`](mod@guid): its GUID, derived from the table;
//! - [`fmi2`]: the C boundary only.

pub mod fmi2;
pub mod guid;
pub mod model;
pub mod model_description;
pub mod variables;

pub use guid::guid;

/// The FMI model identifier: the name of the shared library inside the `.fmu`.
pub const MODEL_IDENTIFIER: &str = "SeatHarvester";
/// The model name shown by importers.
pub const MODEL_NAME: &str = "SeatHarvester";
