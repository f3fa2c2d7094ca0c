//! A co-simulation master for a system of FMI 2.0 Co-Simulation FMUs described in SSP 1.0:
//! [`ssp`] reads the description, [`system`] opens and checks it, [`master`] runs it with a fixed communication step
//! (Jacobi or Gauss–Seidel; see there for the exact order of the calls).

pub mod master;
pub mod ssp;
pub mod system;

pub use master::{Algorithm, CosimError, Master, Options, Setting};
pub use system::{load, Endpoint, Link, LoadedComponent, System};
