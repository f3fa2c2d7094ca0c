//! The C boundary: FMI 2.0 Co-Simulation. `instance` holds the state machine, `logger` the
//! importer's callback, `exports` the 34 `fmi2*` functions, `types` the standard's C types.

pub mod exports;
pub mod instance;
pub mod logger;
pub mod types;
