//! The FMI 2.0 and FMI 3.0 Co-Simulation export layer: everything of an FMU that is not its
//! model.
//!
//! A model implements [`Model`] (its equations, its state as bytes) and gives its
//! [`ModelInfo`] (names, the variable table, units, enumerations, the default experiment);
//! [`export_fmi2!`] then exports the 34 `fmi2*` functions for it, and
//! [`description::generate`] writes its `modelDescription.xml`. As in the FMI project's
//! Reference FMUs (one shared `fmi2Functions.c`, a `model.c` per model), a second FMU takes
//! only its equations and its variable table.
//!
//! - [`types`]: the standard's C types;
//! - [`logger`]: the importer's logger and the declared categories;
//! - [`machine`]: the state machine and the calls each state allows;
//! - [`variable`]: the variable table;
//! - [`instance`]: one instance, its checks of every call, and the FMU-state framing;
//!   [`state_bytes`]: the pieces of a serialized state;
//! - [`functions`]: the 34 functions, generic over the model;
//! - [`description`] and [`guid`](mod@guid): the model description and its GUID;
//! - [`fmi3`]: the same for FMI 3.0 ([`export_fmi3!`] and [`fmi3::description::generate`]),
//!   over the same instance, state machine and logger.

pub mod description;
mod export_macro;
pub mod fmi3;
pub mod functions;
pub mod guid;
pub mod instance;
pub mod logger;
pub mod machine;
pub mod model;
pub mod state_bytes;
pub mod types;
pub mod variable;

pub use instance::{CheckedVariables, Instance, SavedState};
pub use logger::{Category, Logger};
pub use machine::{CallError, Experiment, MachineState};
pub use model::{DefaultExperiment, Model, ModelInfo, ToolAnnotation, Unit};
pub use variable::{Causality, Enumeration, Quantity, Variability, Variable, VariableType};
