//! SSP 1.0 (System Structure and Parameterization, Modelica Association): reading a system
//! of FMUs from a `.ssp` archive, a folder or an `.ssd` file.
//!
//! - [`tree`]: the XML as elements with their lines;
//! - [`document`]: the system structure as data, and what is refused;
//! - [`package`]: opening an archive or a folder and resolving the files it names.

pub mod document;
pub mod package;
pub mod parameter_file;
pub mod tree;

pub use document::{
    Component, Connection, Connector, DefaultExperiment, Parameter, ParameterValue, SspError,
    SystemStructure,
};
pub use package::{open, Package, SYSTEM_STRUCTURE};
