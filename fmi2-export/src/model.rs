//! What a model gives the layer: its facts ([`ModelInfo`]: names, the variable table, units,
//! enumerations, the default experiment) and its behaviour ([`Model`]: values, a step, its
//! state as bytes). Everything else of FMI 2.0 the layer does.

use crate::instance::CheckedVariables;
use crate::logger::Logger;
use crate::machine::{CallError, Experiment, MachineState};
use crate::variable::{Enumeration, Quantity, Variable};

/// A unit of the model description, with its SI base-unit exponents (kg, m, s, rad).
pub type Unit = (&'static str, [i32; 4]);

/// The default experiment of the model description.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DefaultExperiment {
    pub start_time: f64,
    pub stop_time: f64,
    pub step_size: f64,
}

/// A `Tool` of the model description's `VendorAnnotations`: FMI 2.0's schema allows one
/// element in a `Tool`, so the entries are wrapped in one `wrapper` element, each an empty
/// `entry` element with its attributes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ToolAnnotation {
    pub tool: &'static str,
    pub wrapper: &'static str,
    pub entry: &'static str,
    pub entries: &'static [&'static [(&'static str, &'static str)]],
}

/// The fixed facts of a model, from which the model description and the GUID are made.
#[derive(Debug)]
pub struct ModelInfo<Q: 'static> {
    pub model_name: &'static str,
    /// The name of the shared library inside the `.fmu`.
    pub model_identifier: &'static str,
    pub description: &'static str,
    /// The version of the model, written into the model description.
    pub version: &'static str,
    /// Names the program that wrote the model description.
    pub generation_tool: &'static str,
    /// The namespace of the model's name-based GUID.
    pub guid_namespace: u128,
    /// The variable table: its index is the value reference.
    pub variables: &'static [Variable<Q>],
    pub enumerations: &'static [Enumeration],
    pub units: &'static [Unit],
    pub default_experiment: DefaultExperiment,
    pub annotations: &'static [ToolAnnotation],
}

/// The behaviour of a model. The layer has already checked, before any of these is called,
/// that the call is allowed in the current state, that every value reference exists and has
/// the type of the call, that only parameters and inputs are set and fixed parameters only
/// before initialisation ends, and that a step is finite, positive, starts at the model's
/// time and stays within the stop time.
pub trait Model: Clone + Sized + 'static {
    type Quantity: Quantity;

    /// The model's facts.
    fn info() -> &'static ModelInfo<Self::Quantity>;

    /// The GUID `fmi2Instantiate` requires ([`crate::guid::guid_of`] of [`Model::info`],
    /// computed once by the model).
    fn guid() -> &'static str;

    /// The model at its start values, as after `fmi2Instantiate`.
    fn new() -> Self;

    /// `fmi2Reset`: the model at its start values again. A model may keep what does not
    /// depend on them (a cache).
    fn reset(&mut self) {
        *self = Self::new();
    }

    /// The values of `variables`, in order; before initialisation ends, those of the
    /// model at its start time with the values set so far.
    fn get(
        &mut self,
        experiment: &Experiment,
        variables: &CheckedVariables<'_, Self::Quantity>,
        values: &mut [f64],
    ) -> Result<(), CallError>;

    /// Sets the values: either every one of them or, on an error, none. `stepping` says
    /// whether initialisation has ended.
    fn set(
        &mut self,
        changes: &[(&'static Variable<Self::Quantity>, f64)],
        stepping: bool,
    ) -> Result<(), CallError>;

    /// `fmi2ExitInitializationMode`: the run starts at the experiment's start time.
    fn initialize(&mut self, experiment: &Experiment) -> Result<(), CallError>;

    /// `fmi2DoStep` to `target`; warnings go to `logger`.
    fn do_step(&mut self, target: f64, logger: &Logger) -> Result<(), CallError>;

    /// The time of the running model, `None` before initialisation ends.
    fn time(&self) -> Option<f64>;

    /// Within how much two instants near `time` are the same: importers send communication
    /// points that differ from the model's by a few ULPs.
    fn time_tolerance(&self, time: f64) -> f64 {
        1e-9 * time.abs().max(1.0)
    }

    /// The tag that starts the model's serialized states.
    const STATE_TAG: [u8; 8];

    /// The model's part of a serialized FMU state.
    fn to_bytes(&self) -> Vec<u8>;

    /// The model saved in `bytes` by [`Model::to_bytes`], refused unless it is one it could
    /// have written in `machine_state` under `experiment`.
    fn from_bytes(
        bytes: &[u8],
        machine_state: MachineState,
        experiment: &Experiment,
    ) -> Result<Self, CallError>;
}
