//! FMI 2.0 import (on the `fmi` crate) and the master that steps an FMU and records its
//! outputs.

pub mod archive;
pub mod csv_output;
pub mod description;
pub mod error;
pub mod master;
pub mod messages;
pub mod unpack;

pub use archive::{describe, open, open_with, Fmu};
pub use description::{ModelInfo, ValueType, VariableInfo};
pub use error::FmuError;
pub use master::{find_variable, simulate, Assignment, Experiment, Session, Trace, Value};
pub use unpack::ArchiveLimits;
