//! FMI 2.0 and FMI 3.0 Co-Simulation import and the master that steps an FMU and records its
//! outputs. FMI 2.0's model description schema and library loading are the `fmi` and
//! `fmi-sys` crates'; FMI 3.0's description is read by `description_fmi3` and its functions
//! resolved by `fmi3_functions`. The calls into the FMU, its callbacks and the logger are this
//! module's own (see `instance`), so a misbehaving FMU's status values and messages are never
//! trusted.

pub mod archive;
pub mod assignment;
mod call_names;
pub mod csv_output;
pub mod description;
pub mod description_fmi3;
pub mod error;
pub mod experiment;
mod fmi3_functions;
mod instance;
mod library;
pub mod memory;
pub mod participant;
pub mod session;
pub mod stepping;
pub mod unpack;
pub mod watchdog;

pub use archive::{
    binary_platforms, describe, fmi3_platform, open, open_in_budget, open_with, Fmu,
};
pub use assignment::{find_variable, Assignment, Value};
pub use description::{Fmi3Type, ModelInfo, ValueType, VariableInfo};
pub use error::FmuError;
pub use experiment::Experiment;
pub use memory::{fits_in_memory, memory_limit};
pub use participant::Participant;
pub use session::{simulate, Session, Trace, TraceColumns};
pub use stepping::{drive, RunOutcome, StepOutcome, Stepper};
pub use unpack::ArchiveLimits;

/// Unpacks the zip archive `path` (an `.fmu` or an `.ssp`) into `destination`, with the
/// entry checks and within the limits of an FMU archive; returns the bytes it unpacked to.
pub fn unpack_archive(
    path: &std::path::Path,
    destination: &std::path::Path,
    limits: &ArchiveLimits,
) -> Result<u64, FmuError> {
    let mut archive = unpack::open_checked(path, limits)?;
    unpack::unpack(path, &mut archive, destination, limits, 0)
}
